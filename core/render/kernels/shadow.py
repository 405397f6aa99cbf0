"""A row's shadow rays, found in packets: for every hit of a generation that the row pass has
found (primary.py), and every light, whether a sphere blocks the shadow ray, as occluder()
would find it one ray at a time.

A packet is PACKET shadow rays to the same light from neighbouring samples, nearly parallel and
starting close together. They walk the BVH together: all of them end at the light, so one cone
from the light holds them all, and a node is entered when its box may meet that cone (one
scalar test for the packet); a leaf's spheres that the cone may meet are tested against all of
the packet's rays at once, in branch-free loops that LLVM turns into SIMD code (the roots of
many rays in flight instead of one after another). A ray of the packet that misses a box is
tested against that box's spheres anyway: its answer cannot change, since the box holds all of
their hits, and skipping it would cost a branch per ray.

Only for scenes with a BVH: without one, a packet would meet every sphere in full, where the
one-ray loop drops most of them after a dot product (a sphere behind the ray); bench_20's
shadow rays took 120 ns each in packets against 65 ns one by one (docs/performance.md).

The answer is exact: a ray is blocked when some sphere has a root 0 < t < dist, computed with
roots_robust()'s arithmetic, operation for operation, and every sphere that could block a ray is
tested against it. Which blocker is named can differ from occluder()'s (the inspector, which
shows the blocker, runs the one-ray path); whether there is one cannot.
"""
import math

import numpy as np
from numba import njit

from .bvh import BX0, BX1, COUNT, ITEMS, PAD_REL, SKIP
from .hit import OFFSET_ULPS, U64
from .layout import (CX, CY, CZ, G_BLOCKER, G_DIST, G_NDOTL, H_INSIDE, H_K, H_N, H_Q, H_R, H_SHADED, KD, KS,
                     PX, PY, PZ, RADIUS)
from .vec import dot, normalize, sub

PACKET = 16
# rays[:, c]: the c-th shadow ray cast to one light: origin (3), direction (3), dist (-1: not
# cast after all), and the column j of the hit it leaves.
# Only the hits that cast a ray get a column, in the row's order, so that a packet is PACKET
# neighbouring rays however many samples see the sky between them. Its loops index the columns
# with unsigned integers, so that their loads are contiguous vectors (with a signed index numba
# wraps negative ones around, and LLVM gathered the loads one by one).
SO, SD, SDIST, SJ = 0, 3, 6, 7
# and, while the rays are set up, the hit's Q, N and radius
SQ, SN, SR, SHADOW_W = 8, 11, 14, 15


@njit(cache=True, error_model="numpy", nogil=True)
def row_shadows(spheres, nodes, lights, hit, count, lit, rays, blocked):
    """lit[i, G_BLOCKER, j], j < count: a sphere that blocks light i's shadow ray from hit j, or
    -1 (also where trace_sample() casts no shadow ray through occluder(): see casts()).
    rays (SHADOW_W, count) and blocked (PACKET) are scratch."""
    for i in range(lights.shape[0]):
        for j in range(count):
            lit[i, G_BLOCKER, j] = -1
        cast = every_shadow_ray(spheres, lights, i, hit, lit, count, rays)
        P = (lights[i, PX], lights[i, PY], lights[i, PZ])
        for start in range(0, cast, PACKET):
            size = min(PACKET, cast - start)
            packet_walk(spheres, nodes, P, rays, start, size, blocked)
            for m in range(size):
                lit[i, G_BLOCKER, int(rays[SJ, start + m])] = blocked[m]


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
def every_shadow_ray(spheres, lights, i, hit, lit, count, rays):
    """Into rays[:, c]: the shadow rays from the hits j < count to light i, as trace_sample()
    computes them (offset_origin(), normalize()), one column for each hit where trace_sample()
    may cast one, with dist -1 where it casts none after all. Returns how many columns."""
    if spheres.shape[0] < 2:                         # alone, Q's own sphere blocks nothing: no ray cast
        return 0
    cast = 0
    for j in range(count):                           # a hit on a sphere with kd or ks, the light not at Q nor behind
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


@njit(cache=True, error_model="numpy", inline="always")
def discriminant(fx, fy, fz, r, dx, dy, dz):
    """roots_robust()'s b, c and discriminant for f = o - C and unit d."""
    b = fx * dx + fy * dy + fz * dz
    c = (fx * fx + fy * fy + fz * fz) - r * r
    lx, ly, lz = fx - b * dx, fy - b * dy, fz - b * dz
    return b, c, r * r - (lx * lx + ly * ly + lz * lz)


@njit(cache=True, error_model="numpy", inline="always")
def blocks(b, c, disc, dist):
    """roots_robust() without branches: whether a root lies in (0, dist)."""
    root = math.sqrt(disc)                            # nan on a miss; the lane is masked below
    q = -(b + root) if b >= 0 else -(b - root)
    t0 = c / q
    return ((not (c > 0 and b > 0)) and disc >= 0 and q != 0 and t0 == t0
            and ((0 < t0 < dist) or (0 < q < dist)))


# Functions of their own, not inlined (as in primary.py): LLVM vectorizes their loops only so.
@njit(cache=True, error_model="numpy", nogil=True)
def test_sphere(spheres, k, rays, start, size, blocked):
    """Sphere k against the packet's rays; returns how many it newly blocks. The square root and
    the division are taken only when some unblocked ray's line meets the sphere ahead."""
    cx, cy, cz, r = spheres[k, CX], spheres[k, CY], spheres[k, CZ], spheres[k, RADIUS]
    first = np.uint64(start)
    ahead = 0
    for m in range(np.uint64(size)):
        j = first + m
        b, c, disc = discriminant(rays[SO, j] - cx, rays[SO + 1, j] - cy, rays[SO + 2, j] - cz, r,
                                  rays[SD, j], rays[SD + 1, j], rays[SD + 2, j])
        ahead += (not (c > 0 and b > 0)) and disc >= 0 and blocked[m] < 0
    if ahead == 0:
        return 0
    newly = 0
    for m in range(np.uint64(size)):
        j = first + m
        b, c, disc = discriminant(rays[SO, j] - cx, rays[SO + 1, j] - cy, rays[SO + 2, j] - cz, r,
                                  rays[SD, j], rays[SD + 1, j], rays[SD + 2, j])
        hit = blocks(b, c, disc, rays[SDIST, j]) and blocked[m] < 0
        blocked[m] = k if hit else blocked[m]
        newly += hit
    return newly


@njit(cache=True, error_model="numpy", nogil=True)
def packet_walk(spheres, nodes, P, rays, start, size, blocked):
    """blocked[m]: a sphere that blocks ray start + m, or -1. A node's spheres are tested when its
    box may meet the segment of some ray of the packet that nothing has blocked yet: every ray
    of the packet ends at the light P, so all of them lie in one cone from P (packet_cone), and
    a box is entered unless it lies outside that cone (cone_meets_box: one scalar test for the
    packet, where a slab test per ray took 16). The cone holds every ray, so the spheres of each
    box that some ray meets are tested against all of the packet's rays, which finds every blocker."""
    left = 0
    for m in range(size):
        blocked[m] = -1
        left += rays[SDIST, start + m] > 0            # the rays cast (the others have dist -1)
    cone = packet_cone(rays, start, size, blocked, P)
    i = 0 if left > 0 else nodes.shape[0]
    while i < nodes.shape[0]:
        # the root's box holds every ray's origin (a ray leaves a sphere's surface by far less than
        # the boxes' pad), so the root is entered without its test
        if i == 0 or cone_meets_box(nodes[i, BX0], nodes[i, BX1], nodes[i, BX0 + 1], nodes[i, BX1 + 1],
                                    nodes[i, BX0 + 2], nodes[i, BX1 + 2], P, cone):
            count = int(nodes[i, COUNT])
            if count == 0:
                i += 1
                continue
            for c in range(count):
                k = int(nodes[i, ITEMS + c])
                # the sphere's own box (padded at least as much as the nodes' are) tried first:
                # one scalar test against a call that tests 16 rays
                r, cx, cy, cz = spheres[k, RADIUS], spheres[k, CX], spheres[k, CY], spheres[k, CZ]
                e = r + PAD_REL * (r + abs(cx) + abs(cy) + abs(cz))
                if not cone_meets_box(cx - e, cx + e, cy - e, cy + e, cz - e, cz + e, P, cone):
                    continue
                newly = test_sphere(spheres, k, rays, start, size, blocked)
                if newly > 0:
                    left -= newly
                    if left == 0:
                        return
                    cone = packet_cone(rays, start, size, blocked, P)     # narrower without them
        i = int(nodes[i, SKIP])


@njit(cache=True, error_model="numpy", inline="always")
def packet_cone(rays, start, size, blocked, P):
    """The rays of the packet still unblocked, as seen from the light P: ray m runs from P + u·a_m
    (u = 0, the light) to its origin (u = 1), a_m = origin - P. Returns the box of the a_m
    (x lo, x hi, y lo, y hi, z lo, z hi): the cone {P + u·a : 0 <= u <= 1, a in that box}
    holds every such ray."""
    x0 = y0 = z0 = math.inf
    x1 = y1 = z1 = -math.inf
    for m in range(size):
        j = start + m
        if rays[SDIST, j] > 0 and blocked[m] < 0:
            ax, ay, az = rays[SO, j] - P[0], rays[SO + 1, j] - P[1], rays[SO + 2, j] - P[2]
            x0, x1, y0, y1, z0, z1 = min(x0, ax), max(x1, ax), min(y0, ay), max(y1, ay), min(z0, az), max(z1, az)
    return (x0, x1, y0, y1, z0, z1)


@njit(cache=True, error_model="numpy", inline="always")
def cone_meets_box(x0, x1, y0, y1, z0, z1, P, cone):
    """Whether the box [x0, x1] x [y0, y1] x [z0, z1] may meet the cone of packet_cone(): some
    0 <= u <= 1 for which, on every axis, u·a lies within the box (relative to P) for some a of
    the cone's interval. The intervals of u, one axis at a time (interval arithmetic; its
    roundoff, some ulps, is far below the boxes' pad)."""
    box = (x0, x1, y0, y1, z0, z1)
    u0, u1 = 0.0, 1.0
    for axis in range(3):
        L, H = box[2 * axis] - P[axis], box[2 * axis + 1] - P[axis]
        A0, A1 = cone[2 * axis], cone[2 * axis + 1]
        if A0 > 0:                                    # u·A0 <= H
            u1 = min(u1, H / A0)
        elif A0 < 0:
            u0 = max(u0, H / A0)
        elif H < 0:
            return False
        if A1 > 0:                                    # u·A1 >= L
            u0 = max(u0, L / A1)
        elif A1 < 0:
            u1 = min(u1, L / A1)
        elif L > 0:
            return False
    return u0 <= u1
