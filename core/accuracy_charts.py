"""`rayscope accuracy OUTDIR`: the exhaustive accuracy sweeps, drawn as PNG charts.

The kernels are measured as they are (core/kernels/intersect.py, hit.py, trace.py) against
the mpmath oracle (core/oracle.py) fed with the same rounded inputs. The batch helpers here
(numba, over arrays of rays) are shared with tests/test_accuracy*.py, which run small
samples of the same sweeps in CI.

Charts (see docs/accuracy.md):
    t_error.png            relative error of t against D/r, method x precision, u(D/r)² and u(D/r) guides
    misclassified.png      hit/miss answers wrong (outside the tangent band) against D/r
    huge_sphere.png        relative error of t for a hit close to the origin on a huge sphere
    self_hits.png          spawned rays re-hitting their sphere against |centre|, per offset strategy
    refraction.png         relative error of the refracted cosine against the distance k to the critical angle
    phong.png              highlight overshoot of unclamped (R·V)^n, and the levels a highlight can take, against n
"""
import math
import os

import numpy as np
from numba import njit

from .kernels.hit import OFFSET_ULPS, U32, U64, interaction, offset_origin
from .kernels.intersect import sphere_roots
from .kernels.layout import FLOAT32, FLOAT64, NAIVE, ROBUST

METHODS = (("robust", ROBUST), ("naive", NAIVE))
PRECISIONS = (("float64", FLOAT64), ("float32", FLOAT32))
UNIT = {FLOAT64: U64, FLOAT32: U32}

# offset strategies for spawned rays
NONE, FIXED, INT_ULP, ERROR_BOUND = 0, 1, 2, 3
STRATEGIES = (("none", NONE), ("fixed 1e-4", FIXED), ("integer ulp (RTG ch. 6)", INT_ULP),
              ("error bound (ours)", ERROR_BOUND))


# --------------------------------------------------------------------------------------
# batch helpers (numba)

@njit(cache=True, error_model="numpy")
def batch_roots(O, D, C, r, method, precision):
    """The kernel's (t0, t1) for rays O[i] + t·D[i] against one sphere (C, r)."""
    n = O.shape[0]
    out = np.empty((n, 2))
    c = (C[0], C[1], C[2])
    for i in range(n):
        t0, t1 = sphere_roots((O[i, 0], O[i, 1], O[i, 2]), (D[i, 0], D[i, 1], D[i, 2]), c, r,
                              method, precision)
        out[i, 0], out[i, 1] = t0, t1
    return out


@njit(cache=True, error_model="numpy", inline="always")
def _bits_offset64(x, n):
    """x moved n ulps away from zero (the integer-ulp offset, float64)."""
    a = np.empty(1, np.float64)
    a[0] = x
    b = a.view(np.int64)
    b[0] = b[0] + (n if x >= 0 else -n)
    return a[0]


@njit(cache=True, error_model="numpy", inline="always")
def _bits_offset32(x, n):
    a = np.empty(1, np.float32)
    a[0] = np.float32(x)
    b = a.view(np.int32)
    b[0] = b[0] + np.int32(n if x >= 0 else -n)
    return float(a[0])


@njit(cache=True, error_model="numpy", inline="always")
def int_ulp_offset(p, n, precision):
    """Ray Tracing Gems ch. 6 (Wächter and Binder), offset_ray: move each coordinate by
    int_scale·n_i ulps, or by float_scale·n_i close to the origin. The constants are the
    paper's float32 ones; in float64 the same count of ulps (256) and the thresholds scaled."""
    origin = 1.0 / 32.0
    float_scale = 1.0 / 65536.0 if precision == FLOAT32 else 2.0 ** -45
    int_scale = 256.0
    out = [0.0, 0.0, 0.0]
    for i in range(3):
        k = int(int_scale * n[i])                  # bits + (p < 0 ? -k : k): always along n
        moved = _bits_offset32(p[i], k) if precision == FLOAT32 else _bits_offset64(p[i], k)
        out[i] = p[i] + float_scale * n[i] if abs(p[i]) < origin else moved
    return (out[0], out[1], out[2])


@njit(cache=True, error_model="numpy", inline="always")
def spawn(Q, N, r, side, strategy, precision):
    """Q moved off the surface along side·N by the given strategy."""
    if strategy == NONE:
        return Q
    if strategy == FIXED:
        e = 1e-4 * side
        return (Q[0] + e * N[0], Q[1] + e * N[1], Q[2] + e * N[2])
    if strategy == INT_ULP:
        return int_ulp_offset(Q, (side * N[0], side * N[1], side * N[2]), precision)
    return offset_origin(Q, N, r, side, precision)


@njit(cache=True, error_model="numpy")
def self_hit_rate(C, r, n_points, n_dirs, strategy, precision, reproject, seed):
    """pbrt's re-intersection test: n_points hit points on the sphere (C, r), found by
    intersecting rays from random outside points, then n_dirs random outward directions
    from each, spawned with the strategy. Returns the share of spawned rays whose
    intersection with their own sphere (in `precision`) has a root t > 0."""
    np.random.seed(seed)
    hits = 0
    total = 0
    c = (C[0], C[1], C[2])
    sph = np.zeros((1, 14))
    for _ in range(n_points):
        # a random point outside, aimed at a random point of the sphere
        a = np.random.normal(0.0, 1.0, 3)
        a /= np.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2)
        o = (c[0] + 4.0 * r * a[0], c[1] + 4.0 * r * a[1], c[2] + 4.0 * r * a[2])
        b = np.random.normal(0.0, 1.0, 3)
        b /= np.sqrt(b[0] ** 2 + b[1] ** 2 + b[2] ** 2)
        if b[0] * a[0] + b[1] * a[1] + b[2] * a[2] < 0:
            b = -b
        target = (c[0] + r * b[0], c[1] + r * b[1], c[2] + r * b[2])
        v = (target[0] - o[0], target[1] - o[1], target[2] - o[2])
        lv = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
        d = (v[0] / lv, v[1] / lv, v[2] / lv)
        t0, t1 = sphere_roots(o, d, c, r, ROBUST, precision)
        if not t0 < math.inf:
            continue
        if reproject:                       # the kernel's own hit record (hit.interaction)
            sph[0, 0], sph[0, 1], sph[0, 2], sph[0, 3] = c[0], c[1], c[2], r
            Q, N, _N, _in = interaction(sph, 0, o, d, t0)
        else:                               # Q = o + t·d as it comes
            Q = (o[0] + t0 * d[0], o[1] + t0 * d[1], o[2] + t0 * d[2])
            w = (Q[0] - c[0], Q[1] - c[1], Q[2] - c[2])
            lw = math.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
            N = (w[0] / lw, w[1] / lw, w[2] / lw)
        for _k in range(n_dirs):
            e = np.random.normal(0.0, 1.0, 3)
            e /= np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
            en = e[0] * N[0] + e[1] * N[1] + e[2] * N[2]
            if en < 0:
                e = -e
            dd = (e[0], e[1], e[2])
            so = spawn(Q, N, r, 1.0, strategy, precision)
            s0, s1 = sphere_roots(so, dd, c, r, ROBUST, precision)
            total += 1
            if (0 < s0 < math.inf) or (0 < s1 < math.inf):
                hits += 1
    return hits / max(1, total)


@njit(cache=True, error_model="numpy")
def inward_chords(C, r, n_points, precision, seed):
    """Refracted rays: from n_points hit points (the kernel's record), one random inward
    direction each, spawned with the kernel's offset (side -1). Returns (n, 2): the nearest
    t > 0 found on the sphere, and the exact chord 2·r·|cos θ| (NaN when no hit)."""
    np.random.seed(seed)
    out = np.full((n_points, 2), np.nan)
    c = (C[0], C[1], C[2])
    sph = np.zeros((1, 14))
    sph[0, 0], sph[0, 1], sph[0, 2], sph[0, 3] = c[0], c[1], c[2], r
    for m in range(n_points):
        a = np.random.normal(0.0, 1.0, 3)
        a /= np.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2)
        o = (c[0] + 4.0 * r * a[0], c[1] + 4.0 * r * a[1], c[2] + 4.0 * r * a[2])
        d = (-a[0], -a[1], -a[2])
        t0, t1 = sphere_roots(o, d, c, r, ROBUST, precision)
        if not t0 < math.inf:
            continue
        Q, N, _N, _in = interaction(sph, 0, o, d, t0)
        e = np.random.normal(0.0, 1.0, 3)
        e /= np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
        en = e[0] * N[0] + e[1] * N[1] + e[2] * N[2]
        if en > 0:
            e = -e
            en = -en
        so = offset_origin(Q, N, r, -1.0, precision)
        s0, s1 = sphere_roots(so, (e[0], e[1], e[2]), c, r, ROBUST, precision)
        t = s0 if s0 > 0 else s1
        out[m, 0] = t if t < math.inf else np.nan
        out[m, 1] = -2.0 * r * en
    return out


def far_sphere_rays(D, n, seed, rho_max=1.2):
    """The notes' far-sphere recipe: r = 1, centre at D·û, rays from the origin aimed at
    centre + ρ·p̂ (ρ uniform in [0, rho_max], p̂ ⟂ û). Returns (C, directions (n, 3))."""
    rng = np.random.default_rng(seed)
    u = rng.normal(size=3)
    u /= np.linalg.norm(u)
    C = D * u
    p = rng.normal(size=(n, 3))
    p -= np.outer(p @ u, u)
    p /= np.linalg.norm(p, axis=1)[:, None]
    rho = rng.uniform(0.0, rho_max, n)
    target = C[None, :] + rho[:, None] * p
    d = target / np.linalg.norm(target, axis=1)[:, None]
    return C, d


def rounded(x, precision):
    """The inputs as the kernel sees them in `precision` (float32 rounds them first)."""
    a = np.asarray(x, dtype=np.float64)
    return a.astype(np.float32).astype(np.float64) if precision == FLOAT32 else a
