"""A row's primary rays, all at once: their directions, their nearest hits, the interaction
records of those hits, and each light's L there.

The loops over a row's samples have no branches, so LLVM turns them into SIMD code: several
square roots and divisions in flight instead of one after another (a lane that has nothing to
compute computes anyway, and its result is not read). Every primary ray starts at the eye, so
per sphere f = E - C and c = f·f - r² are the same for the whole row. The arithmetic is that of
normalize(), roots_robust() and interaction(), operation for operation, so that trace_sample()
goes on from exactly what it would have computed itself, and the inspector (which runs the
one-ray path) shows the renderer's numbers; tests/test_primary.py holds them to it.

These functions are not inlined: inlined into the row loop, LLVM leaves their loops scalar.
A call costs a few ns a row (the caller passes borrowed views: no reference counts).
"""
import math

import numpy as np
from numba import njit

from .hit import interaction
from .layout import CX, CY, CZ, G_DIST, G_L, G_NDOTL, H_INSIDE, H_K, H_N, H_N0, H_Q, H_T, PX, PY, PZ, RADIUS
from .vec import dot, normalize

# A sphere farther than this share of (r + |C - E|) beyond the plane of a row's rays is hit
# by none of them: far more than the rounding of the directions, so the cull is exact.
PLANE_PAD = 1e-6


@njit(cache=True, error_model="numpy", nogil=True)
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


@njit(cache=True, error_model="numpy", nogil=True)
def row_hits(E, xs, y, spheres, dx, dy, dz, best_k, best_t):
    """best_k, best_t[m]: the nearest hit of the ray E + t·d[m] (-1, inf on a miss), lowest k on
    a tie. xs[m], ascending: the canvas x of sample m, at canvas height y."""
    n = dx.shape[0]
    for m in range(n):
        best_k[m], best_t[m] = -1, math.inf
    # the plane through E that holds the row's rays: spanned by x and (0, y - Ey, -Ez)
    nrm_y, nrm_z = E[2], y - E[1]
    nrm = math.sqrt(nrm_y * nrm_y + nrm_z * nrm_z)
    spacing = (xs[-1] - xs[0]) / max(n - 1, 1)
    for k in range(spheres.shape[0]):
        r = spheres[k, RADIUS]
        C = (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
        fx, fy, fz = E[0] - C[0], E[1] - C[1], E[2] - C[2]
        ff = fx * fx + fy * fy + fz * fz
        if abs(fy * nrm_y + fz * nrm_z) > (r + PLANE_PAD * (r + math.sqrt(ff))) * nrm:
            continue                                  # the row's plane passes clear of sphere k
        m0, m1 = 0, n
        x_lo, x_hi = canvas_x_range(E, C, r)
        if x_lo <= x_hi:                              # only the samples whose x can see sphere k
            pad = 2 * spacing + PLANE_PAD * (abs(x_lo) + abs(x_hi) + abs(xs[0]) + abs(xs[-1]))
            m0, m1 = np.searchsorted(xs, x_lo - pad), np.searchsorted(xs, x_hi + pad)
        hits_from_eye(fx, fy, fz, r, ff - r * r, k, dx, dy, dz, best_k, best_t, m0, m1)


@njit(cache=True, error_model="numpy", inline="always")
def canvas_x_range(E, C, r):
    """(lo, hi): the canvas x of the rays from E through sphere (C, r), from its box; (1, 0) when
    the box reaches the plane z = Ez (no central projection onto the canvas then). A box point
    (X, Z) is seen at canvas x = Ex + (X - Ex)·Ez/(Ez - Z), monotone in X and in Z: the corners bound it."""
    if E[2] > 0:
        z_near, z_far, gap = C[2] + r, C[2] - r, E[2] - (C[2] + r)
    else:
        z_near, z_far, gap = C[2] - r, C[2] + r, (C[2] - r) - E[2]
    if not gap > PLANE_PAD * (abs(E[2]) + abs(C[2]) + r):   # also E on the canvas plane: no projection
        return 1.0, 0.0
    lo, hi = math.inf, -math.inf
    for X in (C[0] - r, C[0] + r):
        for Z in (z_near, z_far):
            x = E[0] + (X - E[0]) * E[2] / (E[2] - Z)
            lo, hi = min(lo, x), max(hi, x)
    return lo, hi


# A function of its own, called once per sphere and row: LLVM vectorizes the loop only so.
@njit(cache=True, error_model="numpy", nogil=True)
def hits_from_eye(fx, fy, fz, r, c, k, dx, dy, dz, best_k, best_t, m0, m1):
    """Sphere k (f = E - C, c = f·f - r²) against the rays E + t·d[m], m0 <= m < m1: where it is
    hit nearer than best_t[m]."""
    for m in range(m0, m1):
        b = fx * dx[m] + fy * dy[m] + fz * dz[m]
        lx, ly, lz = fx - b * dx[m], fy - b * dy[m], fz - b * dz[m]
        disc = r * r - (lx * lx + ly * ly + lz * lz)
        root = math.sqrt(disc)                        # nan on a miss; the lane is masked below
        q = -(b + root) if b >= 0 else -(b - root)
        t0 = c / q
        lo, hi = (t0, q) if t0 <= q else (q, t0)
        t = lo if lo > 0 else hi
        hit = (not (c > 0 and b > 0)) and disc >= 0 and q != 0 and t0 == t0 and 0 < t < best_t[m]
        best_t[m] = t if hit else best_t[m]
        best_k[m] = k if hit else best_k[m]


@njit(cache=True, error_model="numpy", nogil=True)
def row_interactions(E, spheres, dx, dy, dz, best_k, best_t, hit0):
    """hit0[:, m]: k, t, Q, N0, N and inside of sample m's hit, as interaction() gives them."""
    for m in range(dx.shape[0]):                     # each hit's sphere (a miss: sphere 0, unread)
        k = max(best_k[m], 0)
        hit0[H_K, m], hit0[H_T, m] = best_k[m], best_t[m]
        hit0[H_Q, m], hit0[H_Q + 1, m], hit0[H_Q + 2, m] = spheres[k, CX], spheres[k, CY], spheres[k, CZ]
        hit0[H_INSIDE, m] = spheres[k, RADIUS]
    interactions_from_eye(E, dx, dy, dz, hit0)
    for m in range(dx.shape[0]):                     # where normalize() takes its guarded form
        k = best_k[m]
        if k >= 0:
            t = best_t[m]
            a = ((E[0] + dx[m] * t) - spheres[k, CX], (E[1] + dy[m] * t) - spheres[k, CY],
                 (E[2] + dz[m] * t) - spheres[k, CZ])
            if not 1e-290 < dot(a, a) < 1e290:
                Q, N0, N, inside = interaction(spheres, k, (E[0], E[1], E[2]), (dx[m], dy[m], dz[m]), t)
                for c in range(3):
                    hit0[H_Q + c, m], hit0[H_N0 + c, m], hit0[H_N + c, m] = Q[c], N0[c], N[c]
                hit0[H_INSIDE, m] = inside


@njit(cache=True, error_model="numpy", nogil=True)
def interactions_from_eye(E, dx, dy, dz, hit0):
    """interaction()'s arithmetic on each sample, its sphere's C and r taken from the Q and
    inside rows of hit0 (where row_interactions put them) and replaced by the results."""
    for m in range(dx.shape[0]):
        cx, cy, cz, r, t = hit0[H_Q, m], hit0[H_Q + 1, m], hit0[H_Q + 2, m], hit0[H_INSIDE, m], hit0[H_T, m]
        ax, ay, az = (E[0] + dx[m] * t) - cx, (E[1] + dy[m] * t) - cy, (E[2] + dz[m] * t) - cz
        inv = 1.0 / math.sqrt(ax * ax + ay * ay + az * az)
        n0x, n0y, n0z = ax * inv, ay * inv, az * inv
        inside = dx[m] * n0x + dy[m] * n0y + dz[m] * n0z >= 0
        s = -1.0 if inside else 1.0
        hit0[H_INSIDE, m] = 1.0 if inside else 0.0
        hit0[H_Q, m], hit0[H_Q + 1, m], hit0[H_Q + 2, m] = cx + n0x * r, cy + n0y * r, cz + n0z * r
        hit0[H_N0, m], hit0[H_N0 + 1, m], hit0[H_N0 + 2, m] = n0x, n0y, n0z
        hit0[H_N, m], hit0[H_N + 1, m], hit0[H_N + 2, m] = n0x * s, n0y * s, n0z * s


@njit(cache=True, error_model="numpy", nogil=True)
def row_lights(lights, hit0, light0):
    """light0[i, :, m]: L, |P - Q| and N·L of light i at sample m's hit."""
    for i in range(lights.shape[0]):
        px, py, pz = lights[i, PX], lights[i, PY], lights[i, PZ]
        for m in range(hit0.shape[1]):
            ax, ay, az = px - hit0[H_Q, m], py - hit0[H_Q + 1, m], pz - hit0[H_Q + 2, m]
            la = math.sqrt(ax * ax + ay * ay + az * az)
            inv = 1.0 / la
            lx, ly, lz = ax * inv, ay * inv, az * inv
            light0[i, G_L, m], light0[i, G_L + 1, m], light0[i, G_L + 2, m] = lx, ly, lz
            light0[i, G_DIST, m] = la
            light0[i, G_NDOTL, m] = hit0[H_N, m] * lx + hit0[H_N + 1, m] * ly + hit0[H_N + 2, m] * lz
        for m in range(hit0.shape[1]):
            if hit0[H_K, m] >= 0:
                a = (px - hit0[H_Q, m], py - hit0[H_Q + 1, m], pz - hit0[H_Q + 2, m])
                if not 1e-290 < dot(a, a) < 1e290:
                    L, dist = normalize(a)
                    for c in range(3):
                        light0[i, G_L + c, m] = L[c]
                    light0[i, G_DIST, m] = dist
                    light0[i, G_NDOTL, m] = (hit0[H_N, m] * L[0] + hit0[H_N + 1, m] * L[1]
                                             + hit0[H_N + 2, m] * L[2])
