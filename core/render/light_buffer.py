"""Build the light buffers of kernels/light_buffer.py (compiled; outside kernels/, which only
read them): for each light, each cell of the cube of directions around it lists the spheres
that may be seen in its directions, nearest to the light first."""
import math
from collections import OrderedDict

import numpy as np
from numba import njit

from rayscope.core.render.kernels.bvh import PAD_REL
from rayscope.core.render.kernels.layout import CX, CY, CZ, PX, PY, PZ, RADIUS
from rayscope.core.render.kernels.light_buffer import FACES, cell_index, face_axes

LIGHT_BUFFER_SPHERES = 2000  # from this many spheres on (below, packets through the BVH are faster)
SIDE_MAX = 256           # cells along a face's edge, at most (about 2·sqrt(spheres) below that)
START_BYTES = 64e6       # and so few that the lists' bounds of all lights take at most this
BIG_SHARE = 1 / 8        # a sphere that covers more than this share of a face goes in every ray's list
ALWAYS_MAX = 32          # with more such spheres for a light, or more than
ENTRIES_PER_SPHERE = 48  # this many cells a sphere on average, the shadow rays walk the BVH instead
CACHED = 2
MOVED_MAX = 8            # spheres moved (a drag) that the newest buffers take in buffer_moved

_buffers = OrderedDict()   # (geometry bytes, lights bytes) -> (the geometry built for, buffers), the newest last


NOTHING_MOVED = np.zeros(0, np.int32)


def no_buffer():
    return np.zeros((0, 2), np.int32), np.zeros(0, np.int32), np.zeros(0), 0, NOTHING_MOVED


def light_buffer(spheres, lights):
    """The scene's light buffers (PackedScene's buffer_start, buffer_spheres, buffer_near,
    buffer_side, buffer_moved), or no_buffer() where they would be no faster than the BVH; kept
    for the last CACHED geometries and lights (a slider on a color or a finish packs the scene
    again). Where at most MOVED_MAX spheres moved from the geometry the newest buffers were built
    for (a drag), those buffers serve, with the moved spheres in buffer_moved."""
    geometry = np.ascontiguousarray(spheres[:, :4])
    key = (geometry.tobytes(), np.ascontiguousarray(lights[:, :3]).tobytes())
    if key in _buffers:
        _buffers.move_to_end(key)
        return _buffers[key][1]
    buffers = None
    if _buffers:
        base, last = next(reversed(_buffers.values()))
        if last[3] > 0 and key[1] == next(reversed(_buffers))[1] and base.shape == geometry.shape:
            moved = np.flatnonzero((base != geometry).any(axis=1))
            if len(moved) <= MOVED_MAX:
                buffers = (*last[:4], moved.astype(np.int32))
    if buffers is None:
        base, buffers = geometry, built(spheres, lights)
    _buffers[key] = (base, buffers)
    while len(_buffers) > CACHED:
        _buffers.popitem(last=False)
    return buffers


def built(spheres, lights):
    """The buffers at about 2·sqrt(spheres) cells along a face's edge (at most SIDE_MAX)."""
    n = spheres.shape[0]
    side = min(SIDE_MAX, max(8, 2 * math.ceil(math.sqrt(n))))
    while side > 8 and len(lights) * (FACES * side * side + 2) * 4 > START_BYTES:
        side //= 2
    start, items, near = build(spheres, lights, side, ALWAYS_MAX, ENTRIES_PER_SPHERE * n)
    return (start, items, near, side, NOTHING_MOVED) if len(items) else no_buffer()


@njit(cache=True, error_model="numpy", inline="always")
def gap(lo, hi):
    """The least |x| over lo <= x <= hi."""
    return 0.0 if lo <= 0.0 <= hi else min(abs(lo), abs(hi))


@njit(cache=True, error_model="numpy", inline="always")
def face_cells(lo, hi, face, side):
    """(u0, u1, v0, v1): the cells of `face` where the box lo..hi (relative to the light, not
    holding it) may be seen; u0 > u1 where it is not seen on that face. A point x of the face's
    directions has s·x[axis] >= |x[u]|, |x[v]| (s the face's sign), so s·x[axis] is at least m
    over the box's points seen there, and x[u] / (s·x[axis]) is bounded at the box's corners."""
    axis, sign = face // 2, 1.0 if face % 2 == 0 else -1.0
    ua, va = face_axes(axis)
    a0, a1 = (lo[axis], hi[axis]) if sign > 0 else (-hi[axis], -lo[axis])
    m = max(a0, gap(lo[ua], hi[ua]), gap(lo[va], hi[va]))
    if not a1 > 0 or m > a1:
        return 1, 0, 1, 0
    if not m > 0:                                     # the box reaches the face's centre line
        return 0, side - 1, 0, side - 1
    return (cell_index(min(lo[ua] / m, lo[ua] / a1), side), cell_index(max(hi[ua] / m, hi[ua] / a1), side),
            cell_index(min(lo[va] / m, lo[va] / a1), side), cell_index(max(hi[va] / m, hi[va] / a1), side))


@njit(cache=True, error_model="numpy", inline="always")
def sphere_box(spheres, k, P):
    """Sphere k's box relative to P, grown as the BVH's boxes are, and its least distance from P
    (less the same pad and a share of |P|: a lower bound whatever the rounding)."""
    r, C = spheres[k, RADIUS], (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
    e = r + PAD_REL * (r + abs(C[0]) + abs(C[1]) + abs(C[2]))
    lo = (C[0] - e - P[0], C[1] - e - P[1], C[2] - e - P[2])
    hi = (C[0] + e - P[0], C[1] + e - P[1], C[2] + e - P[2])
    dist = math.sqrt((C[0] - P[0]) ** 2 + (C[1] - P[1]) ** 2 + (C[2] - P[2]) ** 2)
    return lo, hi, dist - e - PAD_REL * (abs(P[0]) + abs(P[1]) + abs(P[2]))


@njit(cache=True, error_model="numpy", inline="always")
def cover(lo, hi, side, big, rects):
    """rects[face] = face_cells() for each face; returns how many cells the box lo..hi covers, or
    -1 where it goes in every ray's list (it holds the light, or covers more than `big` cells)."""
    if lo[0] <= 0.0 <= hi[0] and lo[1] <= 0.0 <= hi[1] and lo[2] <= 0.0 <= hi[2]:
        return -1
    cells = 0
    for face in range(FACES):
        u0, u1, v0, v1 = face_cells(lo, hi, face, side)
        rects[face, 0], rects[face, 1], rects[face, 2], rects[face, 3] = u0, u1, v0, v1
        if u0 <= u1 and v0 <= v1:
            cells += (u1 - u0 + 1) * (v1 - v0 + 1)
    return -1 if cells > big else cells


@njit(cache=True, error_model="numpy", inline="always")
def add_cells(rects, side, fill, items, near, k, least, put):
    """Each cell c of the faces' rectangles rects: fill[c] += 1, and with `put` sphere k (its least
    distance `least`) written at the old fill[c]."""
    for face in range(FACES):
        u0, u1, v0, v1 = rects[face, 0], rects[face, 1], rects[face, 2], rects[face, 3]
        for v in range(v0, v1 + 1):
            for u in range(u0, u1 + 1):
                c = (face * side + v) * side + u
                if put:
                    items[fill[c]], near[fill[c]] = k, least
                fill[c] += 1


@njit(cache=True, error_model="numpy", nogil=True)
def build(spheres, lights, side, always_max, entries_max):
    """(start, items, near) of kernels/light_buffer.py, or empty items where some light has more
    than always_max spheres for every ray, or the lists would hold more than entries_max. For each
    light: each sphere's cells (rects) and least distance, the lists' lengths and bounds; then the
    lists, filled in the order of that distance."""
    n, cells = spheres.shape[0], FACES * side * side
    big = int(BIG_SHARE * side * side)
    start = np.zeros((lights.shape[0], cells + 2), np.int32)
    rects = np.empty((lights.shape[0], n, FACES, 4), np.int32)     # u0 > u1: not on that face
    always = np.zeros((lights.shape[0], n), np.bool_)               # in every ray's list
    least = np.empty((lights.shape[0], n))
    count = np.zeros(cells + 1, np.int64)
    no_items, no_near = np.zeros(0, np.int32), np.zeros(0)
    total = 0
    for i in range(lights.shape[0]):
        P = (lights[i, PX], lights[i, PY], lights[i, PZ])
        count[:] = 0
        for k in range(n):
            lo, hi, least[i, k] = sphere_box(spheres, k, P)
            always[i, k] = cover(lo, hi, side, big, rects[i, k]) < 0
            if always[i, k]:
                count[cells] += 1
            else:
                add_cells(rects[i, k], side, count, no_items, no_near, k, 0.0, False)
        if count[cells] > always_max:
            return start, no_items, no_near
        start[i, 0] = total
        for c in range(cells + 1):
            total += count[c]
            start[i, c + 1] = total
        if total > entries_max:
            return start, no_items, no_near
    items, near = np.empty(total, np.int32), np.empty(total)
    for i in range(lights.shape[0]):
        fill = start[i, :cells + 1].astype(np.int64)
        for k in np.argsort(least[i]):
            if always[i, k]:
                items[fill[cells]], near[fill[cells]] = k, least[i, k]
                fill[cells] += 1
            else:
                add_cells(rects[i, k], side, fill, items, near, k, least[i, k], True)
    return start, items, near
