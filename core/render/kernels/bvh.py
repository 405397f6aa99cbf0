"""A bounding volume hierarchy over the spheres: built once per scene geometry (core/pack.py),
walked without a stack (each node stores where to go when its box is missed: a "threaded" BVH),
or for the nearest hit, the nearer child first with the other waiting (nearest_walk).

nodes[i, :] in depth-first order: the box (padded), SKIP (the next node after i's subtree),
COUNT (0: an inner node, whose first child is i + 1; else a leaf of COUNT spheres) and the
leaf's sphere indices. The walk gives, for the nearest hit and for a blocker alike, exactly what
the plain loop over all spheres gives: the same sphere_roots call on the same sphere yields the
same t, the pad keeps every hit of a sphere inside its box, and ties in t go to the lower sphere
index, as in the loop.
"""
import math

import numpy as np
from numba import njit

from .intersect import sphere_roots
from .layout import CX, CY, CZ, RADIUS

BX0, BX1 = 0, 3          # box min (x, y, z), box max (x, y, z)
SKIP, COUNT, ITEMS = 6, 7, 8
MAX_LEAF = 4
NODE_W = ITEMS + MAX_LEAF
# Each box is the sphere's box grown by this share of its size and distance from the origin:
# far more than the error of a float32 hit point, so no box ever cuts off a hit of its sphere.
PAD_REL = 1e-4
ANY_HIT = -2             # bvh_walk()'s k_max for the shadow question
HUGE = 1e300             # stands in for 1/d where d is 0: no nan from 0·inf in the slab test


@njit(cache=True, error_model="numpy", inline="always")
def inverse(d):
    return (1.0 / d[0] if abs(d[0]) > 1e-300 else math.copysign(HUGE, d[0]),
            1.0 / d[1] if abs(d[1]) > 1e-300 else math.copysign(HUGE, d[1]),
            1.0 / d[2] if abs(d[2]) > 1e-300 else math.copysign(HUGE, d[2]))


@njit(cache=True, error_model="numpy", inline="always")
def box_hit(nodes, i, o, inv, t_max):
    """Whether o + t·d meets node i's box for some 0 <= t <= t_max (the slab test)."""
    t_lo, t_hi = -math.inf, t_max
    for a in range(3):
        t1 = (nodes[i, BX0 + a] - o[a]) * inv[a]
        t2 = (nodes[i, BX1 + a] - o[a]) * inv[a]
        if t1 > t2:
            t1, t2 = t2, t1
        if t1 > t_lo:
            t_lo = t1
        if t2 < t_hi:
            t_hi = t2
    return t_lo <= t_hi and t_hi >= 0


# Not inlined, unlike the plain loop: one compiled copy keeps the kernels' compile time as it
# was, and a call costs a few ns against a walk of many boxes (the callers pass borrowed views,
# so the call takes no reference counts).
@njit(cache=True, error_model="numpy", nogil=True)
def bvh_walk(spheres, nodes, o, d, t_max, k_max, method, precision):
    """The walk for both questions. k_max = ANY_HIT: (k, 0) for a sphere that the shadow ray o + t·d
    hits at 0 < t < t_max, or (-1, t_max). Else (k, t) of the nearest hit, as the plain loop finds it:
    pass t_max = inf and k_max = -1, or a hit (k_max, t_max) already known, which the walk then keeps
    unless a nearer one (or one as near of a lower k) turns up: it skips every box beyond t_max."""
    any_hit = k_max == ANY_HIT
    inv = inverse(d)
    best_k, best_t = (-1 if any_hit else k_max), t_max
    i = 0
    while i < nodes.shape[0]:
        if box_hit(nodes, i, o, inv, best_t):
            count = int(nodes[i, COUNT])
            if count == 0:
                i += 1
                continue
            for m in range(count):
                k = int(nodes[i, ITEMS + m])
                C = (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
                t0, t1 = sphere_roots(o, d, C, spheres[k, RADIUS], method, precision)
                if any_hit:
                    if (0 < t0 < t_max) or (0 < t1 < t_max):
                        return k, 0.0
                    continue
                t = t0 if t0 > 0 else t1
                if 0 < t and (t < best_t or (t == best_t and k < best_k)):
                    best_k, best_t = k, t
        i = int(nodes[i, SKIP])
    return best_k, best_t


WALK_DEPTH = 32          # boxes waiting in nearest_walk(), at most; a deeper tree finishes with bvh_walk()


@njit(cache=True, error_model="numpy", inline="always")
def box_entry(nodes, i, o, inv, t_max):
    """The t at which o + t·d enters node i's box within 0 <= t <= t_max, or inf where it does
    not meet the box there (box_hit()'s test)."""
    t_lo, t_hi = 0.0, t_max
    for a in range(3):
        t1 = (nodes[i, BX0 + a] - o[a]) * inv[a]
        t2 = (nodes[i, BX1 + a] - o[a]) * inv[a]
        if t1 > t2:
            t1, t2 = t2, t1
        if t1 > t_lo:
            t_lo = t1
        if t2 < t_hi:
            t_hi = t2
    return t_lo if t_lo <= t_hi else math.inf


@njit(cache=True, error_model="numpy", nogil=True)
def nearest_walk(spheres, nodes, o, d, t_max, k_max, method, precision):
    """bvh_walk()'s nearest hit (k_max = -1, t_max = inf, or a hit already known), found by
    entering the nearer child box first: a hit found early skips every box beyond it, where the
    fixed order of the skip links walked whole subtrees behind it (mirror rays inside clusters
    of spheres: about half the time). A box waits with the t at which the ray enters it, and is
    dropped if that is beyond the nearest hit found by the time it is taken up (not if equal:
    a hit as near of a lower index wins)."""
    inv = inverse(d)
    best_k, best_t = k_max, t_max
    if box_entry(nodes, 0, o, inv, best_t) == math.inf:
        return best_k, best_t
    waiting = np.empty(2 * WALK_DEPTH)               # node, entry t; node, entry t; ...
    top, i = 0, 0
    while True:
        count = int(nodes[i, COUNT])
        if count == 0:                                # an inner node: children i + 1 and its skip
            near, far = i + 1, int(nodes[i + 1, SKIP])
            t_near, t_far = box_entry(nodes, near, o, inv, best_t), box_entry(nodes, far, o, inv, best_t)
            if t_far < t_near:
                near, far, t_near, t_far = far, near, t_far, t_near
            if t_near < math.inf:
                if t_far < math.inf:
                    if top == 2 * WALK_DEPTH:
                        return bvh_walk(spheres, nodes, o, d, t_max, k_max, method, precision)
                    waiting[top], waiting[top + 1] = far, t_far
                    top += 2
                i = near
                continue
        for m in range(count):
            k = int(nodes[i, ITEMS + m])
            C = (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
            t0, t1 = sphere_roots(o, d, C, spheres[k, RADIUS], method, precision)
            t = t0 if t0 > 0 else t1
            if 0 < t and (t < best_t or (t == best_t and k < best_k)):
                best_k, best_t = k, t
        while top > 0 and waiting[top - 1] > best_t:
            top -= 2
        if top == 0:
            return best_k, best_t
        top -= 2
        i = int(waiting[top])
