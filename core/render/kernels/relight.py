"""A scene's rays recorded once, then shaded again for each edit that changes only shading.

A slider on ka, kd, ks, n, a color or a light's color changes no ray: every hit, normal, shadow
ray and verdict stays what it was, and only the sums of Phong's terms change. A slider on kt or
kr changes only the weights of the rays below (w = the product of the kt and kr factors on the
path), as long as no child's verdict changes (a weight crossing adc_bailout, a factor becoming
0). record_rows traces one centre sample per pixel with the inspector's recorder
(inspect_sample_in) and keeps, for each ray of a pixel's tree in the order it was taken: the
sphere hit (-1: the background), its parent ray and kind, the verdicts on its two children, and
for each light N·L and R·V where the light reaches the hit (-1 where it does not). shade_rows
then computes each ray's weight again, checks its children's verdicts, and sums ambient +
Σ (diffuse + specular) at each hit, w times that into the pixel, in trace_sample's order,
operation for operation: the image is the render's, bit for bit (tests/test_relight.py).
"""
import numpy as np
from numba import njit, prange

from .layout import IR, KA, KD, KR, KS, KT, L_LIGHT, L_NDOTL, L_RAY, L_RDOTV, L_STATUS, LREC_W, MIRROR, N, \
    NOT_NEEDED, OR, PRIMARY, R_KIND, R_M_STOP, R_PARENT, R_SPHERE, R_T_STOP, RAY_W, REACHES
from .borrow import borrowed, keep_alive
from .children import child_verdict
from .phong import light_term
from .records import RowRays, borrowed_scene
from .render import clamp01, inspect_sample_in, inspect_scratch, to_8bit

END = -2              # node_k past a pixel's last ray
OVERFLOW = -3         # rays_per_row[j] of a row with a tree larger than the record holds


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def record_rows(sc, method, precision, j0, j1, node_k, node_tree, reach, out, rays_per_row):
    """Rows j0 <= j < j1 of scene sc, one centre sample per pixel: the image into out (as render_rows at
    step 1, aa 1), each pixel's rays into node_k (density x density x cap), node_tree (the same
    x 4: parent, kind, the verdicts on the refracted and the mirror child) and reach (the same x
    lights x 2: N·L, R·V). rays_per_row[j]: the rays cast, or OVERFLOW where a tree had more
    than cap rays."""
    cap, density = node_k.shape[2], sc.density
    m_lights = sc.lights.shape[0]
    for j in prange(j0, j1):
        # working arrays once a row, and borrowed views (borrow.py) of every array passed: a call
        # per pixel would otherwise allocate its own and count references to its 13 arrays, a
        # quarter of the record's time (lecture at 300, one thread: 65 against 48 ms)
        rec_ = np.empty((cap + 1, RAY_W))
        rec_lights_ = np.empty(((cap + 1) * max(1, m_lights), LREC_W))
        work_ = inspect_scratch(sc.max_level)
        stack_, aux_, row_ = work_
        rec, rec_lights = borrowed(rec_), borrowed(rec_lights_)
        work = (borrowed(stack_), borrowed(aux_),
                RowRays(borrowed(row_.org), borrowed(row_.dirs), borrowed(row_.hits), borrowed(row_.lits)))
        scb = borrowed_scene(sc)
        rays, overflow = 0, False
        for i in range(density):
            r, g, b, nr, n_rec, n_lrec = inspect_sample_in(scb, method, precision, 1, i, j, 0, 0, rec, rec_lights, work)
            overflow = overflow or n_rec > cap
            rays += nr
            for m in range(cap):
                node_k[j, i, m] = int(rec[m, R_SPHERE]) if m < n_rec else END
                node_tree[j, i, m, 0] = int(rec[m, R_PARENT]) if m < n_rec else -1
                node_tree[j, i, m, 1] = int(rec[m, R_KIND]) if m < n_rec else PRIMARY
                node_tree[j, i, m, 2] = int(rec[m, R_T_STOP]) if m < n_rec else NOT_NEEDED
                node_tree[j, i, m, 3] = int(rec[m, R_M_STOP]) if m < n_rec else NOT_NEEDED
                for li in range(m_lights):
                    reach[j, i, m, li, 0] = -1.0
                    reach[j, i, m, li, 1] = 0.0
            for q in range(n_lrec):
                m, li = int(rec_lights[q, L_RAY]), int(rec_lights[q, L_LIGHT])
                if m < cap and rec_lights[q, L_STATUS] == REACHES:
                    reach[j, i, m, li, 0] = rec_lights[q, L_NDOTL]          # > 0 where the light reaches
                    reach[j, i, m, li, 1] = rec_lights[q, L_RDOTV]
            out[j, i, 0] = to_8bit((0.0 + clamp01(r)) / 1)
            out[j, i, 1] = to_8bit((0.0 + clamp01(g)) / 1)
            out[j, i, 2] = to_8bit((0.0 + clamp01(b)) / 1)
        rays_per_row[j] = OVERFLOW if overflow else rays
        keep_alive((rec_, rec_lights_, work_))


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def shade_rows(sc, node_k, node_tree, reach, j0, j1, out, changed):
    """Rows j0 <= j < j1 of out from a record (record_rows) and scene sc's shading now:
    trace_sample's weights (w·kt, w·kr) and sums, in its order (a miss adds w·bg; a hit
    w·(ambient + Σ diffuse + specular)). changed[j] = 1 where a child's verdict is no longer the
    recorded one (its weight crossed adc_bailout, its factor became or left 0): the row's tree
    is not this scene's, and out is not its image."""
    for j in prange(j0, j1):
        changed[j] = shade_row(sc, node_k, node_tree, reach, j, out)


# A function of its own, called once a row: in the parallel loop's body, parfors' array analysis
# takes light_term's tuples for array shapes, and fails.
@njit(cache=True, error_model="numpy", nogil=True)
def shade_row(sc, node_k, node_tree, reach, j, out):
    """Row j of shade_rows: 1 where a child's verdict changed, else 0."""
    density, cap = node_k.shape[1], node_k.shape[2]
    ws_, depths_ = np.empty(cap), np.empty(cap, np.int64)  # each ray's weight and depth, as trace_sample carries them
    ws, depths = borrowed(ws_), borrowed(depths_)
    sc, node_k, node_tree, reach = borrowed_scene(sc), borrowed(node_k), borrowed(node_tree), borrowed(reach)
    spheres, bg = sc.spheres, sc.bg
    changed = 0
    for i in range(density):
        cr = cg = cb = 0.0
        for m in range(cap):
            k = node_k[j, i, m]
            if k == END:
                break
            up, kind = node_tree[j, i, m, 0], node_tree[j, i, m, 1]
            if kind == PRIMARY:
                w, depth = 1.0, 1
            else:
                w = ws[up] * (spheres[node_k[j, i, up], KR] if kind == MIRROR else spheres[node_k[j, i, up], KT])
                depth = depths[up] + 1
            ws[m], depths[m] = w, depth
            if k < 0:
                cr += w * bg[0]
                cg += w * bg[1]
                cb += w * bg[2]
                continue
            kt, kr = spheres[k, KT], spheres[k, KR]
            if (child_verdict(w * kt, depth + 1, sc.max_level, sc.bailout) if kt > 0 else NOT_NEEDED) != node_tree[j, i, m, 2] \
                    or (child_verdict(w * kr, depth + 1, sc.max_level, sc.bailout) if kr > 0 else NOT_NEEDED) != node_tree[j, i, m, 3]:
                changed = 1
            lr, lg, lb = recorded_local(sc, k, reach, j, i, m)
            cr += w * lr
            cg += w * lg
            cb += w * lb
        out[j, i, 0] = to_8bit((0.0 + clamp01(cr)) / 1)
        out[j, i, 1] = to_8bit((0.0 + clamp01(cg)) / 1)
        out[j, i, 2] = to_8bit((0.0 + clamp01(cb)) / 1)
    keep_alive((ws_, depths_))
    return changed


@njit(cache=True, error_model="numpy", inline="always")
def recorded_local(sc, k, reach, j, i, m):
    """The local color at ray m's hit on sphere k: ambient + Σ light_term over the lights that the
    record says reach it, with their recorded N·L and R·V."""
    spheres, lights, Ia = sc.spheres, sc.lights, sc.Ia
    O = (spheres[k, OR], spheres[k, OR + 1], spheres[k, OR + 2])
    ka, kd, ks, n = spheres[k, KA], spheres[k, KD], spheres[k, KS], spheres[k, N]
    lr, lg, lb = ka * Ia[0] * O[0], ka * Ia[1] * O[1], ka * Ia[2] * O[2]
    for li in range(lights.shape[0]):
        NdotL = reach[j, i, m, li, 0]
        if not NdotL > 0:
            continue
        RdotV = reach[j, i, m, li, 1]
        Ip = (lights[li, IR], lights[li, IR + 1], lights[li, IR + 2])
        diffuse, specular = light_term(kd, ks, n, Ip, O, NdotL, RdotV, False)
        lr += diffuse[0] + specular[0]
        lg += diffuse[1] + specular[1]
        lb += diffuse[2] + specular[2]
    return lr, lg, lb


@njit(cache=True, error_model="numpy", nogil=True)
def kept(node_k, node_tree, reach):
    """The record cut to as many rays a pixel as its largest tree has: shading reads no more.
    (Here and not in numpy: the copy takes milliseconds, which would hold the GIL from the window.)"""
    used = 1
    for j in range(node_k.shape[0]):
        for i in range(node_k.shape[1]):
            m = 0
            while m < node_k.shape[2] and node_k[j, i, m] != END:
                m += 1
            used = max(used, m)
    return node_k[:, :, :used].copy(), node_tree[:, :, :used].copy(), reach[:, :, :used].copy()
