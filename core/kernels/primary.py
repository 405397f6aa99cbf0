"""A row's primary rays, all at once: their directions and their nearest hits.

Every primary ray starts at the eye, so per sphere f = E - C and c = f·f - r² are the same
for the whole row, and the loops over the row's samples have no branches: LLVM turns them
into SIMD code, several square roots and divisions in flight instead of one after another.
The arithmetic is that of normalize() and roots_robust(), operation for operation, so each
(k, t) is exactly what nearest_hit() gives for the same ray (the tests hold them to it).
"""
import math

from numba import njit

from .layout import CX, CY, CZ, RADIUS
from .vec import normalize

# A sphere farther than this share of (r + |C - E|) beyond the plane of a row's rays is hit
# by none of them: far more than the rounding of the directions, so the cull is exact.
PLANE_PAD = 1e-6


@njit(cache=True, error_model="numpy", inline="always")
def row_directions(E, xs, y, dx, dy, dz):
    """dx, dy, dz[m] = normalize((xs[m], y, 0) - E)."""
    ay, az = y - E[1], -E[2]
    for m in range(xs.shape[0]):
        ax = xs[m] - E[0]
        la = math.sqrt(ax * ax + ay * ay + az * az)
        inv = 1.0 / la
        dx[m], dy[m], dz[m] = ax * inv, ay * inv, az * inv
    for m in range(xs.shape[0]):                     # normalize()'s guarded form where the direct one is not
        ax = xs[m] - E[0]
        a2 = ax * ax + ay * ay + az * az
        if not 1e-290 < a2 < 1e290:
            (dx[m], dy[m], dz[m]), _ = normalize((ax, ay, az))


@njit(cache=True, error_model="numpy", inline="always")
def row_hits(E, y, spheres, dx, dy, dz, best_k, best_t):
    """best_k, best_t[m]: the nearest hit of the ray E + t·d[m] (-1, inf on a miss), lowest k on a tie."""
    for m in range(dx.shape[0]):
        best_k[m], best_t[m] = -1, math.inf
    # the plane through E that holds the row's rays: spanned by x and (0, y - Ey, -Ez)
    nrm_y, nrm_z = E[2], y - E[1]
    nrm = math.sqrt(nrm_y * nrm_y + nrm_z * nrm_z)
    for k in range(spheres.shape[0]):
        r = spheres[k, RADIUS]
        fx, fy, fz = E[0] - spheres[k, CX], E[1] - spheres[k, CY], E[2] - spheres[k, CZ]
        ff = fx * fx + fy * fy + fz * fz
        if abs(fy * nrm_y + fz * nrm_z) > (r + PLANE_PAD * (r + math.sqrt(ff))) * nrm:
            continue                                  # the row's plane passes clear of sphere k
        c = ff - r * r
        for m in range(dx.shape[0]):
            b = fx * dx[m] + fy * dy[m] + fz * dz[m]
            lx, ly, lz = fx - b * dx[m], fy - b * dy[m], fz - b * dz[m]
            disc = r * r - (lx * lx + ly * ly + lz * lz)
            root = math.sqrt(disc)                    # nan on a miss; the lane is masked below
            q = -(b + root) if b >= 0 else -(b - root)
            t0 = c / q
            lo, hi = (t0, q) if t0 <= q else (q, t0)
            t = lo if lo > 0 else hi
            hit = (not (c > 0 and b > 0)) and disc >= 0 and q != 0 and t0 == t0 and 0 < t < best_t[m]
            best_t[m] = t if hit else best_t[m]
            best_k[m] = k if hit else best_k[m]
