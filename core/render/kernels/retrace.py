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

from .borrow import borrowed, keep_alive
from .layout import CX, LREC_W, PX, R_D, R_O, R_Q, R_T, RADIUS, RAY_W
from .records import RowRays, borrowed_scene
from .render import clamp01, inspect_sample_in, inspect_scratch, to_8bit

P_O, P_D, P_T, P_Q, PATH_W = 0, 3, 6, 7, 10   # paths[j, i, m, :]: ray m's origin, direction, hit t (inf: a miss), hit point
OVERFLOW = -1                          # count[j, i] of a pixel whose tree had more rays than the record holds
PAD = 1e-5                             # a sphere's radius grown by this much of the segment's scale


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def record_paths(sc, method, precision, j0, j1, paths, count, out, rays_per_row):
    """Rows j0 <= j < j1 of scene sc, one centre sample per pixel: the image into out (as render_rows
    at step 1, aa 1), each pixel's rays into paths (density x density x cap x PATH_W) and their
    number into count (OVERFLOW where the tree had more than cap rays). rays_per_row[j]: rays cast."""
    cap, density = paths.shape[2], sc.density
    for j in prange(j0, j1):
        rec_ = np.empty((cap + 1, RAY_W))
        rec_lights_ = np.empty(((cap + 1) * max(1, sc.lights.shape[0]), LREC_W))
        work_ = inspect_scratch(sc.max_level)
        stack_, aux_, row_ = work_
        rec, rec_lights = borrowed(rec_), borrowed(rec_lights_)
        work = (borrowed(stack_), borrowed(aux_),
                RowRays(borrowed(row_.org), borrowed(row_.dirs), borrowed(row_.hits), borrowed(row_.lits)))
        scb = borrowed_scene(sc)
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
            out[j, i, 0] = to_8bit((0.0 + clamp01(r)) / 1)
            out[j, i, 1] = to_8bit((0.0 + clamp01(g)) / 1)
            out[j, i, 2] = to_8bit((0.0 + clamp01(b)) / 1)
        rays_per_row[j] = rays
        keep_alive((rec_, rec_lights_, work_))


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
def near_probes(ox, oy, oz, dx, dy, dz, t, probes):
    """near_segment for any of probes[1:]; probes[0] holds them all (most segments pass clear of it)."""
    for p in range(probes.shape[0]):
        C, r = (probes[p, CX], probes[p, CX + 1], probes[p, CX + 2]), probes[p, RADIUS]
        near = near_segment(ox, oy, oz, dx, dy, dz, t, C, r)
        if p == 0 and not near:
            return False
        if p > 0 and near:
            return True
    return False


@njit(cache=True, error_model="numpy", nogil=True)
def touched(paths, count, lights, probes, j, i):
    """Whether pixel (j, i)'s recorded rays, or the shadow rays from their hits to the lights,
    come near one of the spheres probes[p] = (C, r), p >= 1 (probes[0]: a sphere around them all)."""
    if count[j, i] < 0:
        return True
    for m in range(count[j, i]):
        ox, oy, oz = paths[j, i, m, P_O], paths[j, i, m, P_O + 1], paths[j, i, m, P_O + 2]
        dx, dy, dz = paths[j, i, m, P_D], paths[j, i, m, P_D + 1], paths[j, i, m, P_D + 2]
        t = np.float64(paths[j, i, m, P_T])
        if near_probes(ox, oy, oz, dx, dy, dz, t, probes):
            return True
        if not t < math.inf:
            continue
        Qx, Qy, Qz = paths[j, i, m, P_Q], paths[j, i, m, P_Q + 1], paths[j, i, m, P_Q + 2]
        for li in range(lights.shape[0]):         # (every light: where one was not cast, a test more)
            Lx, Ly, Lz = lights[li, PX] - Qx, lights[li, PX + 1] - Qy, lights[li, PX + 2] - Qz
            dist = math.sqrt(Lx * Lx + Ly * Ly + Lz * Lz)       # (0: a light at the hit, nan below: traced)
            if near_probes(Qx, Qy, Qz, Lx / dist, Ly / dist, Lz / dist, dist, probes):
                return True
    return False


@njit(cache=True, error_model="numpy", parallel=True, nogil=True)
def retrace_rows(sc, method, precision, paths, count, probes, base, j0, j1, out, rays_per_row, traced_per_row):
    """Rows j0 <= j < j1 of scene sc's full image into out: base's pixel (the recorded scene's
    image) where touched() says no moved sphere can change it, else traced again. probes: a
    sphere around them all, then each one's C and r before and after (columns as in spheres). rays_per_row[j]: rays cast;
    traced_per_row[j]: pixels traced."""
    density, lights = sc.density, sc.lights
    for j in prange(j0, j1):
        rec_ = np.empty((1, RAY_W))
        rec_lights_ = np.empty((max(1, lights.shape[0]), LREC_W))
        work_ = inspect_scratch(sc.max_level)
        stack_, aux_, row_ = work_
        rec, rec_lights = borrowed(rec_), borrowed(rec_lights_)
        work = (borrowed(stack_), borrowed(aux_),
                RowRays(borrowed(row_.org), borrowed(row_.dirs), borrowed(row_.hits), borrowed(row_.lits)))
        scb = borrowed_scene(sc)
        rays = traced = 0
        for i in range(density):
            if not touched(paths, count, lights, probes, j, i):
                out[j, i, 0], out[j, i, 1], out[j, i, 2] = base[j, i, 0], base[j, i, 1], base[j, i, 2]
                continue
            r, g, b, nr, _, _ = inspect_sample_in(scb, method, precision, 1, i, j, 0, 0, rec, rec_lights, work)
            rays += nr
            traced += 1
            out[j, i, 0] = to_8bit((0.0 + clamp01(r)) / 1)
            out[j, i, 1] = to_8bit((0.0 + clamp01(g)) / 1)
            out[j, i, 2] = to_8bit((0.0 + clamp01(b)) / 1)
        rays_per_row[j], traced_per_row[j] = rays, traced
        keep_alive((rec_, rec_lights_, work_))
