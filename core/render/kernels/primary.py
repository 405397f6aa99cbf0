"""A row's primary rays, all at once, and the rays they spawn first: their directions, their
nearest hits, the interaction records of those hits, and each light's L there.

The loops over a row's rays have no branches, so LLVM turns them into SIMD code: several
square roots and divisions in flight instead of one after another (a lane that has nothing to
compute computes anyway, and its result is not read). Every primary ray starts at the eye, so
per sphere f = E - C and c = f·f - r² are the same for the whole row, and a sphere is tested
only against the rays whose plane and canvas x can meet it, of those that its band lists
(bands.py). The arithmetic is that of normalize(), roots_robust(), interaction(), refract()
and offset_origin(), operation for operation, so that trace_sample() goes on from exactly what
it would have computed itself, and the inspector (which runs the one-ray path) shows the
renderer's numbers; tests/test_primary.py holds them to it.

Arrays: a ray set is org, dirs (3, n): origins and unit directions, one row per coordinate
(structure of arrays, so that loads and stores are SIMD). hit (HIT_W, n) and lit (lights,
LIGHT0_W, n) hold the hits' records (layout.py).

These functions are not inlined: inlined into the row loop, LLVM leaves their loops scalar.
A call costs a few ns a row (the caller passes borrowed views: no reference counts).
"""
import math

import numpy as np
from numba import njit

from .bands import PLANE_PAD, band_of, canvas_range
from .hit import interaction, offset_origin
from .layout import (CX, CY, CZ, ETA, FLOAT64, G_BLOCKER, G_DIST, G_L, G_NDOTL, H_INSIDE, H_K, H_N, H_N0, H_Q, H_R, H_SHADED,
                     H_T, KD, KR, KS, KT, NOT_SEARCHED, PX, PY, PZ, RADIUS, TRACED)
from .shadow import row_shadows
from .children import child_verdict, refract
from .vec import dot, normalize, scale, sub

@njit(cache=True, error_model="numpy", nogil=True)
def row_pass(sc, xs, y, children, row, child, work):
    """Generation 0 (scene sc's primary rays through canvas x = xs[m], height y) into row.org[0],
    dirs[0], hits[0], lits[0] (records.RowRays), with its shadow rays' verdicts (shadow.py; none
    in a one-sphere scene, where no shadow ray is cast); with `children`, generation 1 (each primary hit's next ray, see row_children) into
    org[1], ..., lits[1] at column child[m] (-1: none). work: (best_k, best_t, shadow_rays,
    blocked), the hit search's and the shadow pass's scratch (row_shadows). Returns (lo, hi): the
    columns from the first primary hit to the last; outside them, every sample misses, and of its
    records only hits[0]'s k and t are written (its other records would go unread: where a row
    sees mostly sky, they were most of the row pass's work)."""
    E, spheres, nodes, lights = sc.E, sc.spheres, sc.nodes, sc.lights
    org, dirs, hits, lits = row
    best_k, best_t, shadow_rays, blocked = work
    n = xs.shape[0]
    row_directions(E, xs, y, org[0], dirs[0])
    row_hits(sc, xs, y, dirs[0], best_k, best_t)
    lo, hi = hit_span(best_k, best_t, n, hits[0])
    row_interactions(spheres, org[0], dirs[0], lo, hi, best_k, best_t, hits[0])
    row_lights(lights, hits[0], lo, hi, lits[0])
    if spheres.shape[0] > 1:                         # best_k is free until row_children
        row_shadows(sc, hits[0], lo, hi, lits[0], shadow_rays, blocked, best_k)
    for m in range(n):
        child[m] = -1
    if not children:
        return lo, hi
    spawned = row_children(spheres, sc.max_level, sc.bailout, dirs[0], hits[0], lo, hi, child, org[1], dirs[1])
    hits_from_points(spheres, org[1], dirs[1], spawned, best_k, best_t)
    row_interactions(spheres, org[1], dirs[1], 0, spawned, best_k, best_t, hits[1])
    row_lights(lights, hits[1], 0, spawned, lits[1])
    return lo, hi


@njit(cache=True, error_model="numpy", nogil=True)
def hit_span(best_k, best_t, n, hit):
    """hit[H_K], hit[H_T] = best_k, best_t for every column m < n; returns (lo, hi), the columns
    from the first hit to the last ((0, 0): none)."""
    lo, hi = n, 0
    for m in range(n):
        hit[H_K, m], hit[H_T, m] = best_k[m], best_t[m]
        found = best_k[m] >= 0
        lo = min(lo, m) if found else lo
        hi = m + 1 if found else hi
    return min(lo, hi), hi


@njit(cache=True, error_model="numpy", nogil=True)
def row_directions(E, xs, y, org, dirs):
    """org[:, m] = E, dirs[:, m] = normalize((xs[m], y, 0) - E)."""
    ay, az = y - E[1], -E[2]
    guarded = 0
    for m in range(xs.shape[0]):
        ax = xs[m] - E[0]
        a2 = ax * ax + ay * ay + az * az
        la = math.sqrt(a2)
        inv = 1.0 / la
        dirs[0, m], dirs[1, m], dirs[2, m] = ax * inv, ay * inv, az * inv
        org[0, m], org[1, m], org[2, m] = E[0], E[1], E[2]
        guarded += not 1e-290 < a2 < 1e290
    if guarded == 0:
        return
    for m in range(xs.shape[0]):                     # normalize()'s guarded form where the direct one is not
        ax = xs[m] - E[0]
        a2 = ax * ax + ay * ay + az * az
        if not 1e-290 < a2 < 1e290:
            (dirs[0, m], dirs[1, m], dirs[2, m]), _ = normalize((ax, ay, az))


@njit(cache=True, error_model="numpy", inline="always")
def nearer(fx, fy, fz, c, r, dx, dy, dz, best_t):
    """(hit, t): roots_robust() for f = o - C, c = f·f - r², unit d, and whether its nearest
    positive root is below best_t, without branches."""
    b = fx * dx + fy * dy + fz * dz
    lx, ly, lz = fx - b * dx, fy - b * dy, fz - b * dz
    disc = r * r - (lx * lx + ly * ly + lz * lz)
    root = math.sqrt(disc)                            # nan on a miss; the lane is masked below
    q = -(b + root) if b >= 0 else -(b - root)
    t0 = c / q
    lo, hi = (t0, q) if t0 <= q else (q, t0)
    t = lo if lo > 0 else hi
    return (not (c > 0 and b > 0)) and disc >= 0 and q != 0 and t0 == t0 and 0 < t < best_t, t


@njit(cache=True, error_model="numpy", nogil=True)
def row_hits(sc, xs, y, dirs, best_k, best_t):
    """best_k, best_t[m]: the nearest hit of the ray E + t·dirs[:, m] (-1, inf on a miss), lowest
    k on a tie. xs[m], ascending: the canvas x of sample m, at canvas height y. The spheres
    tried are those of y's band (bands.py), in ascending index."""
    E, spheres, items = sc.E, sc.spheres, sc.band_spheres
    n = dirs.shape[1]
    for m in range(n):
        best_k[m], best_t[m] = -1, math.inf
    # the plane through E that holds the row's rays: spanned by x and (0, y - Ey, -Ez)
    nrm_y, nrm_z = E[2], y - E[1]
    nrm = math.sqrt(nrm_y * nrm_y + nrm_z * nrm_z)
    spacing = (xs[-1] - xs[0]) / max(n - 1, 1)
    band = band_of(sc.s, y, sc.bands.shape[0] - 1)
    for e in range(sc.bands[band], sc.bands[band + 1]):
        k = int(items[e])
        r = spheres[k, RADIUS]
        C = (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
        fx, fy, fz = E[0] - C[0], E[1] - C[1], E[2] - C[2]
        ff = fx * fx + fy * fy + fz * fz
        if abs(fy * nrm_y + fz * nrm_z) > (r + PLANE_PAD * (r + math.sqrt(ff))) * nrm:
            continue                                  # the row's plane passes clear of sphere k
        m0, m1 = 0, n
        x_lo, x_hi = canvas_range(E, C, r, 0)
        if x_lo <= x_hi:                              # only the samples whose x can see sphere k
            pad = 2 * spacing + PLANE_PAD * (abs(x_lo) + abs(x_hi) + abs(xs[0]) + abs(xs[-1]))
            m0, m1 = np.searchsorted(xs, x_lo - pad), np.searchsorted(xs, x_hi + pad)
        hits_from_eye(fx, fy, fz, r, ff - r * r, k, dirs, best_k, best_t, m0, m1)


# A function of its own, called once per sphere and row: LLVM vectorizes the loop only so.
@njit(cache=True, error_model="numpy", nogil=True)
def hits_from_eye(fx, fy, fz, r, c, k, dirs, best_k, best_t, m0, m1):
    """Sphere k (f = E - C, c = f·f - r²) against the rays E + t·dirs[:, m], m0 <= m < m1."""
    # an unsigned index: with a signed one, numba wraps a negative m around, and LLVM then keeps
    # the loop scalar
    for m in range(np.uint64(m0), np.uint64(m1)):
        hit, t = nearer(fx, fy, fz, c, r, dirs[0, m], dirs[1, m], dirs[2, m], best_t[m])
        best_t[m] = t if hit else best_t[m]
        best_k[m] = k if hit else best_k[m]


@njit(cache=True, error_model="numpy", nogil=True)
def hits_from_points(spheres, org, dirs, count, best_k, best_t):
    """best_k, best_t[j], j < count: the nearest hit of the ray org[:, j] + t·dirs[:, j], as nearest_hit()
    finds it over all spheres."""
    for j in range(count):
        best_k[j], best_t[j] = -1, math.inf
    for k in range(spheres.shape[0]):
        hits_along(spheres[k, CX], spheres[k, CY], spheres[k, CZ], spheres[k, RADIUS], k, org, dirs, count,
                   best_k, best_t)


@njit(cache=True, error_model="numpy", nogil=True)
def hits_along(cx, cy, cz, r, k, org, dirs, count, best_k, best_t):
    for j in range(count):
        fx, fy, fz = org[0, j] - cx, org[1, j] - cy, org[2, j] - cz
        c = (fx * fx + fy * fy + fz * fz) - r * r
        hit, t = nearer(fx, fy, fz, c, r, dirs[0, j], dirs[1, j], dirs[2, j], best_t[j])
        best_t[j] = t if hit else best_t[j]
        best_k[j] = k if hit else best_k[j]


@njit(cache=True, error_model="numpy", nogil=True)
def row_interactions(spheres, org, dirs, lo, hi, best_k, best_t, hit):
    """hit[:, j], lo <= j < hi: k, t, Q, N0, N and inside of ray j's hit, as interaction() gives them."""
    for j in range(lo, hi):                          # each hit's sphere (a miss: sphere 0, unread)
        k = max(best_k[j], 0)
        hit[H_K, j], hit[H_T, j] = best_k[j], best_t[j]
        hit[H_Q, j], hit[H_Q + 1, j], hit[H_Q + 2, j] = spheres[k, CX], spheres[k, CY], spheres[k, CZ]
        hit[H_INSIDE, j] = hit[H_R, j] = spheres[k, RADIUS]
        hit[H_SHADED, j] = 1.0 if spheres[k, KD] != 0 or spheres[k, KS] != 0 else 0.0
    if interactions_along(org, dirs, lo, hi, hit) == 0:
        return
    for j in range(lo, hi):                          # where normalize() takes its guarded form
        k = best_k[j]
        if k >= 0:
            t = best_t[j]
            o, d = (org[0, j], org[1, j], org[2, j]), (dirs[0, j], dirs[1, j], dirs[2, j])
            a = ((o[0] + d[0] * t) - spheres[k, CX], (o[1] + d[1] * t) - spheres[k, CY],
                 (o[2] + d[2] * t) - spheres[k, CZ])
            if not 1e-290 < dot(a, a) < 1e290:
                Q, N0, N, inside = interaction(spheres, k, o, d, t)
                for c in range(3):
                    hit[H_Q + c, j], hit[H_N0 + c, j], hit[H_N + c, j] = Q[c], N0[c], N[c]
                hit[H_INSIDE, j] = inside


@njit(cache=True, error_model="numpy", nogil=True)
def interactions_along(org, dirs, lo, hi, hit):
    """interaction()'s arithmetic on each ray, its sphere's C and r taken from the Q and inside
    rows of hit (where row_interactions put them) and replaced by the results. Returns how many
    hits need normalize()'s guarded form instead (|o + t·d - C|² out of 1e-290..1e290)."""
    guarded = 0
    for j in range(np.uint64(lo), np.uint64(hi)):    # unsigned: see hits_from_eye
        cx, cy, cz, r, t = hit[H_Q, j], hit[H_Q + 1, j], hit[H_Q + 2, j], hit[H_INSIDE, j], hit[H_T, j]
        dx, dy, dz = dirs[0, j], dirs[1, j], dirs[2, j]
        ax, ay, az = (org[0, j] + dx * t) - cx, (org[1, j] + dy * t) - cy, (org[2, j] + dz * t) - cz
        a2 = ax * ax + ay * ay + az * az
        inv = 1.0 / math.sqrt(a2)
        guarded += (hit[H_K, j] >= 0) & (not 1e-290 < a2 < 1e290)
        n0x, n0y, n0z = ax * inv, ay * inv, az * inv
        inside = dx * n0x + dy * n0y + dz * n0z >= 0
        s = -1.0 if inside else 1.0
        hit[H_INSIDE, j] = 1.0 if inside else 0.0
        hit[H_Q, j], hit[H_Q + 1, j], hit[H_Q + 2, j] = cx + n0x * r, cy + n0y * r, cz + n0z * r
        hit[H_N0, j], hit[H_N0 + 1, j], hit[H_N0 + 2, j] = n0x, n0y, n0z
        hit[H_N, j], hit[H_N + 1, j], hit[H_N + 2, j] = n0x * s, n0y * s, n0z * s
    return guarded


@njit(cache=True, error_model="numpy", nogil=True)
def row_lights(lights, hit, lo, hi, lit):
    """lit[i, :, j], lo <= j < hi: L, |P - Q| and N·L of light i at ray j's hit."""
    for i in range(lights.shape[0]):
        px, py, pz = lights[i, PX], lights[i, PY], lights[i, PZ]
        guarded = 0
        for j in range(np.uint64(lo), np.uint64(hi)):
            ax, ay, az = px - hit[H_Q, j], py - hit[H_Q + 1, j], pz - hit[H_Q + 2, j]
            a2 = ax * ax + ay * ay + az * az
            la = math.sqrt(a2)
            inv = 1.0 / la
            lx, ly, lz = ax * inv, ay * inv, az * inv
            lit[i, G_L, j], lit[i, G_L + 1, j], lit[i, G_L + 2, j] = lx, ly, lz
            lit[i, G_DIST, j], lit[i, G_BLOCKER, j] = la, NOT_SEARCHED
            lit[i, G_NDOTL, j] = hit[H_N, j] * lx + hit[H_N + 1, j] * ly + hit[H_N + 2, j] * lz
            guarded += (hit[H_K, j] >= 0) & (not 1e-290 < a2 < 1e290)
        if guarded == 0:
            continue
        for j in range(lo, hi):
            if hit[H_K, j] >= 0:
                a = (px - hit[H_Q, j], py - hit[H_Q + 1, j], pz - hit[H_Q + 2, j])
                if not 1e-290 < dot(a, a) < 1e290:
                    L, dist = normalize(a)
                    for c in range(3):
                        lit[i, G_L + c, j] = L[c]
                    lit[i, G_DIST, j] = dist
                    lit[i, G_NDOTL, j] = hit[H_N, j] * L[0] + hit[H_N + 1, j] * L[1] + hit[H_N + 2, j] * L[2]


@njit(cache=True, error_model="numpy", nogil=True)
def row_children(spheres, max_level, bailout, dirs, hit, lo, hi, child, org1, dirs1):
    """The ray that trace_sample() takes in hand after each primary hit m, lo <= m < hi: the
    transmitted one (or the totally reflected one) where kt > 0 and it is traced, else the
    mirror ray where kr > 0 and it is traced. child[m] = its column in org1, dirs1 (left as it is,
    -1, where none). Returns how many."""
    count = 0
    for m in range(lo, hi):
        k = int(hit[H_K, m])
        if k < 0:
            continue
        kt, kr, r = spheres[k, KT], spheres[k, KR], spheres[k, RADIUS]
        d = (dirs[0, m], dirs[1, m], dirs[2, m])
        Q = (hit[H_Q, m], hit[H_Q + 1, m], hit[H_Q + 2, m])
        N = (hit[H_N, m], hit[H_N + 1, m], hit[H_N + 2, m])
        if kt > 0 and child_verdict(kt, 2, max_level, bailout) == TRACED:
            T, tir, _, _, _ = refract(d, N, hit[H_INSIDE, m] > 0, spheres[k, ETA])
            o, d1 = offset_origin(Q, N, r, 1.0 if tir else -1.0, FLOAT64), T
        elif kr > 0 and child_verdict(kr, 2, max_level, bailout) == TRACED:
            o, d1 = offset_origin(Q, N, r, 1.0, FLOAT64), sub(d, scale(N, 2.0 * dot(d, N)))
        else:
            continue
        child[m] = count
        org1[0, count], org1[1, count], org1[2, count] = o
        dirs1[0, count], dirs1[1, count], dirs1[2, count] = d1
        count += 1
    return count
