"""Shadow rays answered from a light buffer (Haines and Greenberg, 1986): the directions
around each light cut into cells on the six faces of a cube centred on it, a cell listing
every sphere that may lie in its directions, the nearest to the light first
(core/render/light_buffer.py builds it once per scene).

A sphere blocks the shadow ray from o to the light P where the segment runs through it; every
point of the segment is seen from P in the direction of o - P, no farther from P than |o - P|.
So only the spheres of o's cell can block it, and of those only the ones that begin nearer to
P than o does: the list is read until a sphere begins beyond o. One more list, after the last
cell, holds the spheres that every ray tries: one around the light, or one so near or so large
that it would fill many cells. Every ray also tries the spheres moved since the buffer was built
(buffer_moved, a drag): their old entries stay, tried for nothing, or cutting a list short only
where every sphere after them begins beyond o too. Every sphere that may block a ray is tried with the same sphere_roots() as
the loop over all spheres, so the verdict is the loop's (which blocker is named can differ: the
first found).
"""
import math

from numba import njit

from .intersect import sphere_roots
from .layout import CX, CY, CZ, PX, PY, PZ, RADIUS

FACES = 6


@njit(cache=True, error_model="numpy", inline="always")
def cell_index(u, side):
    """The cell along a face's edge where u (-1 .. 1 across the face) falls: monotone in u."""
    return int(math.floor(min(max((u + 1.0) * 0.5 * side, 0.0), side - 1.0)))


@njit(cache=True, error_model="numpy", inline="always")
def face_axes(axis):
    """The face's own axes (u, v) for the cube face across `axis`."""
    return (1, 2) if axis == 0 else ((0, 2) if axis == 1 else (0, 1))


@njit(cache=True, error_model="numpy", inline="always")
def cell_of(a, side):
    """The cell of direction a from the light: the cube face across a's largest component (2·axis
    for its positive side, 2·axis + 1 for the negative), and where a meets that face. The list of
    every ray (the last) where a is 0."""
    axis = 0 if abs(a[0]) >= abs(a[1]) and abs(a[0]) >= abs(a[2]) else (1 if abs(a[1]) >= abs(a[2]) else 2)
    m = abs(a[axis])
    if not m > 0:
        return FACES * side * side
    face = 2 * axis + (0 if a[axis] > 0 else 1)
    ua, va = face_axes(axis)
    return (face * side + cell_index(a[va] / m, side)) * side + cell_index(a[ua] / m, side)


# Inlined: called, it took 3 times as long a ray (265 against 144 ns, most rays try 3 spheres): the
# call's arguments, and the method's and precision's branches, which the callers' constants prune.
@njit(cache=True, error_model="numpy", inline="always")
def buffer_blocker(sc, i, o, d, dist, method, precision):
    """A sphere that the shadow ray o + t·d hits at 0 < t < dist (d: unit, towards light i, at
    dist), from light i's buffer, or -1."""
    spheres, start, side = sc.spheres, sc.buffer_start, sc.buffer_side
    a = (o[0] - sc.lights[i, PX], o[1] - sc.lights[i, PY], o[2] - sc.lights[i, PZ])
    for cell in (FACES * side * side, cell_of(a, side)):
        for e in range(start[i, cell], start[i, cell + 1]):
            if sc.buffer_near[e] >= dist:             # this sphere and the rest begin beyond o
                break
            k = int(sc.buffer_spheres[e])
            if blocks(spheres, k, o, d, dist, method, precision):
                return k
    for e in range(sc.buffer_moved.shape[0]):
        k = int(sc.buffer_moved[e])
        if blocks(spheres, k, o, d, dist, method, precision):
            return k
    return -1


@njit(cache=True, error_model="numpy", inline="always")
def blocks(spheres, k, o, d, dist, method, precision):
    """Whether sphere k has a root 0 < t < dist on the ray o + t·d."""
    C = (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
    t0, t1 = sphere_roots(o, d, C, spheres[k, RADIUS], method, precision)
    return (0 < t0 < dist) or (0 < t1 < dist)
