"""A row's shadow rays: for every hit of a generation that the row pass has found
(primary.py), and every light, whether a sphere blocks the shadow ray, as occluder() would find
it one ray at a time. The rays are set up for the whole row at once, in branch-free loops that
LLVM turns into SIMD code, then answered from the light's buffer one by one (light_buffer.py)
where the scene has one, else in packets through the BVH (packets.py), else (a scene below
BVH_MIN_SPHERES) one sphere at a time against all of the row's rays (row_blockers): one long
SIMD loop a sphere, where the one-ray loop over the spheres branches on every one of them.
"""
import math

import numpy as np
from numba import njit

from .hit import OFFSET_ULPS, U64
from .layout import (CX, CY, CZ, FLOAT64, G_BLOCKER, G_DIST, G_NDOTL, H_INSIDE, H_K, H_N, H_Q, H_R, H_SHADED, KD,
                     KS, PX, PY, PZ, RADIUS, ROBUST, SD, SDIST, SJ, SN, SO, SQ, SR)
from .light_buffer import buffer_blocker
from .packets import PACKET, packet_walk, test_sphere
from .vec import dot, normalize, sub



@njit(cache=True, error_model="numpy", nogil=True)
def row_shadows(sc, hit, lo, hi, lit, rays, blocked, verdicts):
    """lit[i, G_BLOCKER, j], lo <= j < hi: a sphere that blocks light i's shadow ray from hit j,
    or -1 (also where trace_sample() casts no shadow ray through occluder(): see casts()).
    rays (SHADOW_W, hi - lo), blocked (PACKET) and verdicts (hi - lo, int64) are scratch."""
    for i in range(sc.lights.shape[0]):
        for j in range(lo, hi):
            lit[i, G_BLOCKER, j] = -1
        cast = every_shadow_ray(sc.spheres, sc.lights, i, hit, lit, lo, hi, rays)
        if sc.buffer_side > 0:
            for c in range(cast):
                if rays[SDIST, c] > 0:
                    o = (rays[SO, c], rays[SO + 1, c], rays[SO + 2, c])
                    d = (rays[SD, c], rays[SD + 1, c], rays[SD + 2, c])
                    lit[i, G_BLOCKER, int(rays[SJ, c])] = buffer_blocker(sc, i, o, d, rays[SDIST, c], ROBUST, FLOAT64)
            continue
        if sc.nodes.shape[0] == 0:
            row_blockers(sc.spheres, rays, cast, verdicts)
            for c in range(cast):
                lit[i, G_BLOCKER, int(rays[SJ, c])] = verdicts[c]
            continue
        P = (sc.lights[i, PX], sc.lights[i, PY], sc.lights[i, PZ])
        for start in range(0, cast, PACKET):
            size = min(PACKET, cast - start)
            packet_walk(sc.spheres, sc.nodes, P, rays, start, size, blocked)
            for m in range(size):
                lit[i, G_BLOCKER, int(rays[SJ, start + m])] = blocked[m]


@njit(cache=True, error_model="numpy", nogil=True)
def row_blockers(spheres, rays, cast, blocked):
    """blocked[c], c < cast: the lowest k whose sphere blocks shadow ray c (occluder()'s answer
    over all spheres, in the same order), or -1. Each sphere is tested against all the rays at
    once (packets.test_sphere: a square root only where some ray's line meets it ahead), until
    every ray cast is blocked."""
    left = 0
    for c in range(cast):
        blocked[c] = -1
        left += rays[SDIST, c] > 0
    for k in range(spheres.shape[0]):
        if left == 0:
            return
        left -= test_sphere(spheres, k, rays, 0, cast, blocked)


@njit(cache=True, error_model="numpy", inline="always")
def casts(spheres, k, P, hit, lit, i, j, Ls):
    """Whether trace_sample() asks occluder() about light i at hit j (its ray's direction Ls): a hit,
    a light that matters, not hidden by Q's own sphere, not at Q, not behind the surface, another
    sphere in the scene, and the offset origin still in front of the surface. No branches."""
    kk = max(k, 0)
    r = spheres[kk, RADIUS]
    fx, fy, fz = P[0] - spheres[kk, CX], P[1] - spheres[kk, CY], P[2] - spheres[kk, CZ]
    # & and | rather than `and` and `or`, which branch
    hidden = (hit[H_INSIDE, j] > 0) & (fx * fx + fy * fy + fz * fz > r * r)
    matters = (spheres[kk, KD] != 0) | (spheres[kk, KS] != 0)
    front = hit[H_N, j] * Ls[0] + hit[H_N + 1, j] * Ls[1] + hit[H_N + 2, j] * Ls[2] > 0
    return ((k >= 0) & (spheres.shape[0] > 1) & matters & (not hidden) & (lit[i, G_DIST, j] != 0)
            & (not lit[i, G_NDOTL, j] <= 0) & front)


@njit(cache=True, error_model="numpy", nogil=True)
def every_shadow_ray(spheres, lights, i, hit, lit, lo, hi, rays):
    """Into rays[:, c]: the shadow rays from the hits lo <= j < hi to light i, as trace_sample()
    computes them (offset_origin(), normalize()), one column for each hit where trace_sample()
    may cast one, with dist -1 where it casts none after all. Returns how many columns."""
    if spheres.shape[0] < 2:                         # alone, Q's own sphere blocks nothing: no ray cast
        return 0
    cast = 0
    for j in range(lo, hi):                          # a hit on a sphere with kd or ks, the light not at Q nor behind
        NdotL = lit[i, G_NDOTL, j]                   # (N·L <= 0 faces away; nan does not)
        rays[SJ, cast] = j
        cast += ((hit[H_K, j] >= 0) & (hit[H_SHADED, j] > 0) & (lit[i, G_DIST, j] != 0)
                 & ((NdotL > 0) | (NdotL != NdotL)))
    inside = 0
    for c in range(cast):                            # the hits' Q, N and radius into the ray's columns:
        j = int(rays[SJ, c])                         # loads by index, which LLVM does one by one,
        for a in range(3):                           # so they are kept out of the arithmetic's loop
            rays[SQ + a, c], rays[SN + a, c] = hit[H_Q + a, j], hit[H_N + a, j]
        rays[SR, c] = hit[H_R, j]
        inside += hit[H_INSIDE, j] > 0
    P = (lights[i, PX], lights[i, PY], lights[i, PZ])
    guarded = set_up_rays(P, rays, cast)
    if guarded + inside == 0:
        return cast
    for c in range(cast):                            # the rare rays that need casts() itself
        j = int(rays[SJ, c])
        o = (rays[SO, c], rays[SO + 1, c], rays[SO + 2, c])
        a = sub(P, o)
        if not 1e-290 < dot(a, a) < 1e290:
            Ls, dist = normalize(a)
            put_ray(rays, c, o, Ls, dist if casts(spheres, int(hit[H_K, j]), P, hit, lit, i, j, Ls) else -1.0)
        elif hit[H_INSIDE, j] > 0 and rays[SDIST, c] > 0:
            Ls = (rays[SD, c], rays[SD + 1, c], rays[SD + 2, c])
            rays[SDIST, c] = rays[SDIST, c] if casts(spheres, int(hit[H_K, j]), P, hit, lit, i, j, Ls) else -1.0
    return cast


# A function of its own, not inlined, on contiguous columns: LLVM vectorizes its loop only so.
@njit(cache=True, error_model="numpy", nogil=True)
def set_up_rays(P, rays, cast):
    """rays[:, c] for c < cast from the hit's Q, N and radius in rows SQ, SN, SR: offset_origin(),
    then normalize() of P - origin; dist -1 where the origin is no longer in front of the surface.
    Returns how many rays need normalize()'s guarded form (P - origin out of 1e-290..1e290)."""
    guarded = 0
    for c in range(np.uint64(cast)):
        qx, qy, qz = rays[SQ, c], rays[SQ + 1, c], rays[SQ + 2, c]
        nx, ny, nz = rays[SN, c], rays[SN + 1, c], rays[SN + 2, c]
        delta = OFFSET_ULPS * U64 * (max(abs(qx), abs(qy), abs(qz)) + rays[SR, c])
        ox, oy, oz = qx + nx * delta, qy + ny * delta, qz + nz * delta
        ax, ay, az = P[0] - ox, P[1] - oy, P[2] - oz
        a2 = ax * ax + ay * ay + az * az
        la = math.sqrt(a2)
        inv = 1.0 / la
        dx, dy, dz = ax * inv, ay * inv, az * inv
        guarded += not 1e-290 < a2 < 1e290
        front = nx * dx + ny * dy + nz * dz          # the offset origin still in front of the surface
        put_ray(rays, c, (ox, oy, oz), (dx, dy, dz), la if front > 0 else -1.0)
    return guarded


@njit(cache=True, error_model="numpy", inline="always")
def put_ray(rays, j, o, d, dist):
    for c in range(3):
        rays[SO + c, j], rays[SD + c, j] = o[c], d[c]
    rays[SDIST, j] = dist
