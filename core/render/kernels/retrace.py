"""A drag of a few spheres: the rays of a scene recorded once, then only the pixels that a moved
sphere can change traced again.

A pixel's color is a function of its ray tree: each ray's nearest hit and each hit's shadow
rays' verdicts. Where a sphere moves from C0 to C1 (or changes its radius or finish), a ray's
nearest hit can change only if the sphere meets that ray before its hit (at C1) or was what it
hit (at C0), and a verdict only if the sphere meets the shadow ray's segment from the hit to the
light (at either place). So a pixel whose recorded segments all pass clear of the moved spheres,
at their old and their new places, keeps its recorded color; the others are traced again with
the scene as it is now. record_paths traces one centre sample per pixel with the inspector's
recorder (inspect_sample_in, as relight.record_rows) and keeps each ray's origin, direction,
hit t (inf: a miss) and hit point; retrace_rows tests every pixel's segments and traces again
the pixels they touch. The image is the render's, bit for bit (tests/test_retrace.py).

The segments are kept in float32: a test grows each sphere by PAD of the segment's scale, far
more than float32's rounding of o, d, t and Q and than the offset of a secondary or shadow
ray's origin from its hit point, so a pixel is traced again rather than kept wherever a sphere
comes near one of its rays.
"""
import math

import numpy as np
from numba import njit, prange

from .atomic import fetch_add
from .borrow import borrowed, keep_alive
from .layout import CX, PX, R_D, R_O, R_Q, R_T, RADIUS, RAY_W, LREC_W
from .records import RowRays, borrowed_scene
from .render import clamp01, inspect_sample_in, inspect_scratch, to_8bit

P_O, P_D, P_T, P_Q, PATH_W = 0, 3, 6, 7, 10   # paths[j, i, m, :]: ray m's origin, direction, hit t (inf: a miss), hit point
OVERFLOW = -1                          # count[j, i] of a pixel whose tree had more rays than the record holds
PAD = 1e-5                             # a sphere's radius grown by this much of the segment's scale


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def record_paths(sc, method, precision, paths, count, out, rays_per_row, threads):
    """Scene sc, one centre sample per pixel: the image into out (as render_rows at step 1, aa 1),
    each pixel's rays into paths (density x density x cap x PATH_W) and their number into count
    (OVERFLOW where the tree had more than cap rays). rays_per_row[j]: rays cast. threads:
    numba.get_num_threads(); each takes the next row left (render.render_rows)."""
    taken = np.zeros(1, np.int64)
    for _ in prange(threads):
        record_rows_taken(sc, method, precision, paths, count, out, rays_per_row, taken)


@njit(cache=True, error_model="numpy", nogil=True)
def record_rows_taken(sc, method, precision, paths, count, out, rays_per_row, taken):
    cap, density = paths.shape[2], sc.density
    arrays = recorder_arrays(sc, cap + 1)
    rec, rec_lights, work = borrowed_recorder(arrays)
    scb = borrowed_scene(sc)
    while True:
        j = fetch_add(taken)
        if j >= density:
            break
        rays = 0
        for i in range(density):
            r, g, b, nr, n_rec, _ = inspect_sample_in(scb, method, precision, 1, i, j, 0, 0, rec, rec_lights, work)
            rays += nr
            count[j, i] = OVERFLOW if n_rec > cap else n_rec
            for m in range(min(n_rec, cap)):
                for c in range(3):
                    paths[j, i, m, P_O + c] = rec[m, R_O + c]
                    paths[j, i, m, P_D + c] = rec[m, R_D + c]
                    paths[j, i, m, P_Q + c] = rec[m, R_Q + c]
                paths[j, i, m, P_T] = rec[m, R_T]
            put_pixel(out, j, i, r, g, b)
        rays_per_row[j] = rays
    keep_alive(arrays)


@njit(cache=True, error_model="numpy", nogil=True)
def recorder_arrays(sc, rays):
    """inspect_sample_in's working arrays, room for `rays` rays: (rec, rec_lights, work), the
    caller's to keep alive (keep_alive) while it uses borrowed_recorder's views of them."""
    return np.empty((rays, RAY_W)), np.empty((rays * max(1, sc.lights.shape[0]), LREC_W)), inspect_scratch(sc.max_level)


@njit(cache=True, error_model="numpy", inline="always")
def borrowed_recorder(arrays):
    """Borrowed views (borrow.py) of recorder_arrays' arrays: a call per pixel would count
    references to each."""
    rec, rec_lights, (stack, aux, row) = arrays
    return borrowed(rec), borrowed(rec_lights), \
        (borrowed(stack), borrowed(aux), RowRays(borrowed(row.org), borrowed(row.dirs), borrowed(row.hits), borrowed(row.lits)))


@njit(cache=True, error_model="numpy", inline="always")
def put_pixel(out, j, i, r, g, b):
    """A centre sample's color as render_rows writes it at aa 1."""
    out[j, i, 0] = to_8bit((0.0 + clamp01(r)) / 1)
    out[j, i, 1] = to_8bit((0.0 + clamp01(g)) / 1)
    out[j, i, 2] = to_8bit((0.0 + clamp01(b)) / 1)


@njit(cache=True, error_model="numpy", inline="always")
def near_segment(ox, oy, oz, dx, dy, dz, t, C, r):
    """Whether the sphere (C, r), grown by PAD of the scale (|o|, |C - o|, r and the distance along),
    comes near the points o + s·d, 0 <= s <= t (d a unit vector; t = inf: the whole ray). True
    also where the arithmetic overflows."""
    fx, fy, fz = C[0] - ox, C[1] - oy, C[2] - oz
    along = fx * dx + fy * dy + fz * dz
    s = min(max(along, 0.0), t)
    ax, ay, az = fx - s * dx, fy - s * dy, fz - s * dz
    scale = max(abs(ox), abs(oy), abs(oz)) + abs(fx) + abs(fy) + abs(fz) + r + s
    reach = r + PAD * scale
    return not (ax * ax + ay * ay + az * az > reach * reach)


@njit(cache=True, error_model="numpy", inline="always")
def near_light(Qx, Qy, Qz, vx, vy, vz, C, r):
    """Whether the sphere (C, r), grown by PAD of the scale, comes near the segment from Q to
    Q + v (a light), without a square root: a hit point has one such segment per light."""
    fx, fy, fz = C[0] - Qx, C[1] - Qy, C[2] - Qz
    ff, fv, vv = fx * fx + fy * fy + fz * fz, fx * vx + fy * vy + fz * vz, vx * vx + vy * vy + vz * vz
    if fv <= 0:                                   # nearest to Q
        d2 = ff
    elif fv >= vv:                                # nearest to the light
        d2 = (fx - vx) ** 2 + (fy - vy) ** 2 + (fz - vz) ** 2
    else:
        d2 = ff - fv * fv / vv
    scale = max(abs(Qx), abs(Qy), abs(Qz)) + abs(fx) + abs(fy) + abs(fz) + abs(vx) + abs(vy) + abs(vz) + r
    reach = r + PAD * scale
    return not (d2 > reach * reach)


@njit(cache=True, error_model="numpy", inline="always")
def near_probes(o, d, t, probes, shadow):
    """near_segment (shadow: near_light, d the segment to the light) for any of probes[1:];
    probes[0] holds them all (most segments pass clear of it)."""
    for p in range(probes.shape[0]):
        C, r = (probes[p, CX], probes[p, CX + 1], probes[p, CX + 2]), probes[p, RADIUS]
        if shadow:
            near = near_light(o[0], o[1], o[2], d[0], d[1], d[2], C, r)
        else:
            near = near_segment(o[0], o[1], o[2], d[0], d[1], d[2], t, C, r)
        if p == 0 and not near:
            return False
        if p > 0 and near:
            return True
    return False


@njit(cache=True, error_model="numpy", inline="always")
def touched(paths, count, lights, probes, j, i):
    """Whether pixel (j, i)'s recorded rays, or the shadow rays from their hits to the lights,
    come near one of the spheres probes[p] = (C, r), p >= 1 (probes[0]: a sphere around them all).
    (Every test made, none returned early: LLVM keeps the loop simpler, 1.5 times as fast.)"""
    rays = count[j, i]
    near = rays < 0
    for m in range(max(rays, 0)):
        o = (np.float64(paths[j, i, m, P_O]), np.float64(paths[j, i, m, P_O + 1]), np.float64(paths[j, i, m, P_O + 2]))
        d = (np.float64(paths[j, i, m, P_D]), np.float64(paths[j, i, m, P_D + 1]), np.float64(paths[j, i, m, P_D + 2]))
        t = np.float64(paths[j, i, m, P_T])
        near |= near_probes(o, d, t, probes, False)
        if t < math.inf:
            Q = (np.float64(paths[j, i, m, P_Q]), np.float64(paths[j, i, m, P_Q + 1]), np.float64(paths[j, i, m, P_Q + 2]))
            for li in range(lights.shape[0]):     # (every light: where one was not cast, a test more)
                v = (lights[li, PX] - Q[0], lights[li, PX + 1] - Q[1], lights[li, PX + 2] - Q[2])
                near |= near_probes(Q, v, 1.0, probes, True)
    return near


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def retrace_rows(sc, method, precision, paths, count, probes, base, out, rays_per_row, traced_per_row, threads):
    """Scene sc's full image into out: base's pixel (the recorded scene's image) where touched()
    says no moved sphere can change it, else traced again. probes: a sphere around them all,
    then each one's C and r before and after (columns as in spheres). rays_per_row[j]: rays
    cast; traced_per_row[j]: pixels traced. Rows taken as in record_paths: the pixels to trace
    gather in a few rows."""
    taken = np.zeros(1, np.int64)
    for _ in prange(threads):
        retrace_rows_taken(sc, method, precision, paths, count, probes, base, out, rays_per_row, traced_per_row, taken)


@njit(cache=True, error_model="numpy", nogil=True)
def retrace_rows_taken(sc, method, precision, paths, count, probes, base, out, rays_per_row, traced_per_row, taken):
    # borrowed views (borrow.py): a pixel's test binds them again, and counting references to
    # them took most of its time
    paths, count, probes, base, out = borrowed(paths), borrowed(count), borrowed(probes), borrowed(base), borrowed(out)
    density, lights = sc.density, borrowed(sc.lights)
    arrays = recorder_arrays(sc, 1)                 # (the traced pixels' rays are not kept)
    rec, rec_lights, work = borrowed_recorder(arrays)
    scb = borrowed_scene(sc)
    while True:
        j = fetch_add(taken)
        if j >= density:
            break
        rays = traced = 0
        for i in range(density):
            if not touched(paths, count, lights, probes, j, i):
                out[j, i, 0], out[j, i, 1], out[j, i, 2] = base[j, i, 0], base[j, i, 1], base[j, i, 2]
                continue
            r, g, b, nr, _, _ = inspect_sample_in(scb, method, precision, 1, i, j, 0, 0, rec, rec_lights, work)
            rays += nr
            traced += 1
            put_pixel(out, j, i, r, g, b)
        rays_per_row[j], traced_per_row[j] = rays, traced
    keep_alive(arrays)
