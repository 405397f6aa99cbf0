"""The canvas cut into horizontal bands, each listing the spheres that a row of primary rays
in it may meet (built once per scene and camera, core/render/bands.py): the row pass
(primary.py) tests a row's rays against its band's spheres instead of every sphere, which
made the row pass grow with the scene (100,000 spheres: 100,000 plane tests a row).

A band lists, in ascending index, every sphere whose padded box's projection onto the canvas
reaches the band's heights, and every sphere that has no such projection (a box that reaches
the eye's plane z = Ez): the row pass then runs the same tests in the same order as over all
spheres, and finds the same hits, bit for bit.
"""
import math

from numba import njit

BANDS = 1024
# A sphere farther than this share of (r + |C - E|) beyond the plane of a row's rays is hit
# by none of them: far more than the rounding of the directions, so the cull is exact.
PLANE_PAD = 1e-6


@njit(cache=True, error_model="numpy", inline="always")
def band_of(s, y, bands):
    """The band of canvas height y (of -s/2 .. s/2; beyond them the first or the last):
    monotone in y, as each rounded operation is."""
    return int(math.floor(min(max((s / 2 - y) / s * bands, 0.0), bands - 1.0)))


@njit(cache=True, error_model="numpy", inline="always")
def canvas_range(E, C, r, axis):
    """(lo, hi): the canvas coordinate `axis` (0: x, 1: y) of the rays from E through the box
    of sphere (C, r); (1, 0) when the box reaches the plane z = Ez (no central projection onto
    the canvas then). A box point (X, Z) is seen at canvas x = Ex + (X - Ex)·Ez/(Ez - Z),
    monotone in X and in Z: the corners bound it."""
    if E[2] > 0:
        z_near, z_far, gap = C[2] + r, C[2] - r, E[2] - (C[2] + r)
    else:
        z_near, z_far, gap = C[2] - r, C[2] + r, (C[2] - r) - E[2]
    if not gap > PLANE_PAD * (abs(E[2]) + abs(C[2]) + r):   # also E on the canvas plane: no projection
        return 1.0, 0.0
    lo, hi = math.inf, -math.inf
    for X in (C[axis] - r, C[axis] + r):
        for Z in (z_near, z_far):
            x = E[axis] + (X - E[axis]) * E[2] / (E[2] - Z)
            lo, hi = min(lo, x), max(hi, x)
    return lo, hi
