"""Ray-sphere intersection: the robust form (default) and the textbook quadratic.

Both solve |f + t·d|² = r² for unit d, with f = origin - C, b = f·d, c = f·f - r²,
and return (t0, t1) with t0 <= t1, or (inf, inf) on a miss. The precision flag
computes f and the roots in float32 instead of float64, to show what float32 costs.
"""
import math

import numpy as np
from numba import njit

from .layout import FLOAT32, NAIVE

MISS = (math.inf, math.inf)


@njit(cache=True, error_model="numpy", inline="always")
def roots_robust(f, d, r):
    """Ray Tracing Gems ch. 7: the discriminant as r² - |f - b·d|² (no b² - c cancellation
    for a small sphere far away) and the roots as q = -(b + sign(b)·sqrt(disc)), c/q
    (no -b + sqrt(disc) cancellation for a hit close to the origin)."""
    b = f[0] * d[0] + f[1] * d[1] + f[2] * d[2]
    c = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) - r * r
    if c > 0 and b > 0:          # outside and heading away: no hit (and no self-hit)
        return MISS
    lx, ly, lz = f[0] - b * d[0], f[1] - b * d[1], f[2] - b * d[2]
    disc = r * r - (lx * lx + ly * ly + lz * lz)
    if not disc >= 0:            # a miss, or NaN from coordinates beyond the precision's range
        return MISS
    root = np.sqrt(disc)
    q = -(b + root) if b >= 0 else -(b - root)
    if q == 0:                   # tangent at the origin itself
        return (0.0, 0.0)
    t0, t1 = float(c / q), float(q)
    if t0 != t0:                 # c/q = inf/inf: a sphere whose r² overflows
        return MISS
    return (t0, t1) if t0 <= t1 else (t1, t0)


@njit(cache=True, error_model="numpy", inline="always")
def roots_naive(f, d, r):
    """The textbook quadratic (slide 22) in its half-b form: disc = b² - c, t = -b ± sqrt(disc)."""
    b = f[0] * d[0] + f[1] * d[1] + f[2] * d[2]
    c = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]) - r * r
    disc = b * b - c
    if not disc >= 0:
        return MISS
    root = np.sqrt(disc)
    return (float(-b - root), float(-b + root))


@njit(cache=True, error_model="numpy", inline="always")
def sphere_roots(o, d, C, r, method, precision):
    if precision == FLOAT32:
        f = (np.float32(o[0]) - np.float32(C[0]), np.float32(o[1]) - np.float32(C[1]),
             np.float32(o[2]) - np.float32(C[2]))
        d32 = (np.float32(d[0]), np.float32(d[1]), np.float32(d[2]))
        if method == NAIVE:
            return roots_naive(f, d32, np.float32(r))
        return roots_robust(f, d32, np.float32(r))
    f = (o[0] - C[0], o[1] - C[1], o[2] - C[2])
    if method == NAIVE:
        return roots_naive(f, d, r)
    return roots_robust(f, d, r)
