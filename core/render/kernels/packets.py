"""A row's shadow rays to one light, walked through the BVH in packets (shadow.py sets them up).

A packet is PACKET shadow rays to the same light from neighbouring samples, nearly parallel and
starting close together. They walk the BVH together: all of them end at the light, so one cone
from the light holds them all, and a node is entered when its box may meet that cone (one
scalar test for the packet); a leaf's spheres that the cone may meet are tested against all of
the packet's rays at once, in branch-free loops that LLVM turns into SIMD code (the roots of
many rays in flight instead of one after another). A ray of the packet that misses a box is
tested against that box's spheres anyway: its answer cannot change, since the box holds all of
their hits, and skipping it would cost a branch per ray.

For the scenes below LIGHT_BUFFER_SPHERES (core/render/light_buffer.py): in a large scene a
packet's cone meets many boxes that none of its rays meets, and the light buffer answers each
ray for less (docs/performance.md). The answer is exact: a ray is blocked when some sphere has a
root 0 < t < dist, computed with roots_robust()'s arithmetic, operation for operation, and every
sphere that could block a ray is tested against it. Which blocker is named can differ from
occluder()'s (the inspector, which shows the blocker, runs the one-ray path); whether there is
one cannot.
"""
import math

import numpy as np
from numba import njit

from .bvh import BX0, BX1, COUNT, ITEMS, PAD_REL, SKIP
from .layout import CX, CY, CZ, RADIUS, SD, SDIST, SO

PACKET = 16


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
    # & and | rather than `and` and `or`, which branch (and keep the loops scalar)
    return (~((c > 0) & (b > 0)) & (disc >= 0) & (q != 0) & (t0 == t0)
            & (((0 < t0) & (t0 < dist)) | ((0 < q) & (q < dist))))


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
        ahead += ~((c > 0) & (b > 0)) & (disc >= 0) & (blocked[m] < 0)
    if ahead == 0:
        return 0
    newly = 0
    for m in range(np.uint64(size)):
        j = first + m
        b, c, disc = discriminant(rays[SO, j] - cx, rays[SO + 1, j] - cy, rays[SO + 2, j] - cz, r,
                                  rays[SD, j], rays[SD + 1, j], rays[SD + 2, j])
        hit = blocks(b, c, disc, rays[SDIST, j]) & (blocked[m] < 0)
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
