"""`rayscope accuracy OUTDIR`: the exhaustive accuracy sweeps, drawn as PNG charts.

The kernels are measured as they are (core/render/kernels/intersect.py, hit.py, trace.py) against
the mpmath oracle (core/lab/oracle.py) fed with the same rounded inputs. The batch helpers here
(numba, over arrays of rays) are shared with tests/test_accuracy*.py, which run small
samples of the same sweeps in CI.

Charts (see docs/accuracy.md):
    t_error.png            relative error of t against D/r, method x precision, u(D/r)² and u(D/r) guides
    misclassified.png      hit/miss answers wrong (outside the tangent band) against D/r
    huge_sphere.png        relative error of t for a hit close to the origin on a huge sphere
    self_hits.png          spawned rays re-hitting their sphere against |centre|, per offset strategy
    refraction.png         relative error of the refracted cosine against the distance k to the critical angle
    phong.png              highlight overshoot of unclamped (R·V)^n, and the levels a highlight can take, against n
    ground_acne.png, ground_fixed.png   stress_ground.pov with shadow rays spawned by each offset strategy
"""
import math
import os

import numpy as np
from numba import njit

from rayscope.core.lab.output import output_folder
from rayscope.core.render.kernels.hit import U32, U64, interaction, offset_origin
from rayscope.core.render.kernels.intersect import sphere_roots
from rayscope.core.render.kernels.layout import (CX, CY, CZ, FLOAT32, FLOAT64, IR, KA, KD, NAIVE, OR, PX, PY, PZ,
                                                  RADIUS, ROBUST, SPHERE_W)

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
    sph = np.zeros((1, SPHERE_W))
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
            sph[0, CX], sph[0, CY], sph[0, CZ], sph[0, RADIUS] = c[0], c[1], c[2], r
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
def ground_self_hit_rate(R, patch, n_points, n_dirs, strategy, precision, seed):
    """The same test on a ground sphere: centre (0, -R, 0), so that the surface passes
    through the origin; hit points within `patch` of the origin, found by rays from 10 above.
    The hit point is small here but the centre is not: what the error of f = o - C scales with."""
    np.random.seed(seed)
    hits = 0
    total = 0
    c = (0.0, -R, 0.0)
    sph = np.zeros((1, SPHERE_W))
    sph[0, CY], sph[0, RADIUS] = -R, R
    for _ in range(n_points):
        o = (np.random.uniform(-patch, patch), 10.0, np.random.uniform(-patch, patch))
        a = np.random.normal(0.0, 1.0, 3)
        a[1] = -abs(a[1]) - 1.0
        a /= np.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2)
        d = (a[0], a[1], a[2])
        t0, t1 = sphere_roots(o, d, c, R, ROBUST, precision)
        if not t0 < math.inf:
            continue
        Q, N, _N, _in = interaction(sph, 0, o, d, t0)
        for _k in range(n_dirs):
            e = np.random.normal(0.0, 1.0, 3)
            e /= np.sqrt(e[0] ** 2 + e[1] ** 2 + e[2] ** 2)
            if e[0] * N[0] + e[1] * N[1] + e[2] * N[2] < 0:
                e = -e
            so = spawn(Q, N, R, 1.0, strategy, precision)
            s0, s1 = sphere_roots(so, (e[0], e[1], e[2]), c, R, ROBUST, precision)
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
    sph = np.zeros((1, SPHERE_W))
    sph[0, CX], sph[0, CY], sph[0, CZ], sph[0, RADIUS] = c[0], c[1], c[2], r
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


@njit(cache=True, error_model="numpy")
def refract32(d, N, inside, eta):
    """trace.refract's formula, every operation in float32 (the kernel's is float64 only)."""
    f = np.float32
    dx, dy, dz = f(d[0]), f(d[1]), f(d[2])
    nx, ny, nz = f(N[0]), f(N[1]), f(N[2])
    cos_i = min(f(1.0), -(dx * nx + dy * ny + dz * nz))
    mu = f(eta) if inside else f(1.0) / f(eta)
    k = f(1.0) - mu * mu * (f(1.0) - cos_i * cos_i)
    if k < 0:
        return (float(dx + f(2.0) * cos_i * nx), float(dy + f(2.0) * cos_i * ny),
                float(dz + f(2.0) * cos_i * nz)), True, float(k)
    g = mu * cos_i - np.sqrt(k)
    tx, ty, tz = mu * dx + g * nx, mu * dy + g * ny, mu * dz + g * nz
    inv = f(1.0) / np.sqrt(tx * tx + ty * ty + tz * tz)
    return (float(tx * inv), float(ty * inv), float(tz * inv)), False, float(k)


@njit(cache=True, error_model="numpy")
def demo_render(spheres, lights, E, s, density, Ia, bg, method, precision, strategy):
    """Ambient + diffuse with shadows only, for the acne figures: the kernels' own
    intersection (sphere_roots) and hit record (interaction), the shadow ray spawned by
    `strategy` (NONE, FIXED, INT_ULP, ERROR_BOUND). Returns a float image."""
    out = np.zeros((density, density, 3))
    for j in range(density):
        for i in range(density):
            x = -s / 2 + (i + 0.5) * s / density
            y = s / 2 - (j + 0.5) * s / density
            v = (x - E[0], y - E[1], -E[2])
            lv = math.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
            d = (v[0] / lv, v[1] / lv, v[2] / lv)
            o = (E[0], E[1], E[2])
            best_k, best_t = -1, math.inf
            for k in range(spheres.shape[0]):
                t0, t1 = sphere_roots(o, d, (spheres[k, CX], spheres[k, CY], spheres[k, CZ]), spheres[k, RADIUS],
                                      method, precision)
                t = t0 if t0 > 0 else t1
                if 0 < t < best_t:
                    best_k, best_t = k, t
            if best_k < 0:
                out[j, i, 0], out[j, i, 1], out[j, i, 2] = bg[0], bg[1], bg[2]
                continue
            k = best_k
            Q, N0, N, inside = interaction(spheres, k, o, d, best_t)
            r = spheres[k, RADIUS]
            col = np.zeros(3)
            for c in range(3):
                col[c] = spheres[k, KA] * Ia[c] * spheres[k, OR + c]
            for li in range(lights.shape[0]):
                P = (lights[li, PX], lights[li, PY], lights[li, PZ])
                w = (P[0] - Q[0], P[1] - Q[1], P[2] - Q[2])
                dist = math.sqrt(w[0] ** 2 + w[1] ** 2 + w[2] ** 2)
                L = (w[0] / dist, w[1] / dist, w[2] / dist)
                NL = N[0] * L[0] + N[1] * L[1] + N[2] * L[2]
                if NL <= 0:
                    continue
                so = spawn(Q, N, r, 1.0, strategy, precision)
                blocked = False
                for m in range(spheres.shape[0]):
                    s0, s1 = sphere_roots(so, L, (spheres[m, CX], spheres[m, CY], spheres[m, CZ]), spheres[m, RADIUS],
                                          method, precision)
                    if (0 < s0 < dist) or (0 < s1 < dist):
                        blocked = True
                        break
                if not blocked:
                    for c in range(3):
                        col[c] += spheres[k, KD] * lights[li, IR + c] * spheres[k, OR + c] * NL
            for c in range(3):
                out[j, i, c] = col[c]
    return out


# --------------------------------------------------------------------------------------
# the sweeps

def _oracle_t(dr, Cr, r, which=0):
    from rayscope.core.lab import oracle
    out = np.full(len(dr), np.nan)
    for i in range(len(dr)):
        rt = oracle.roots((0.0, 0.0, 0.0), dr[i], Cr, r)
        if rt is not None:
            out[i] = float(rt[which])
    return out


def sweep_far_sphere(ratios, n=200, seed=0):
    """The 90th percentile of |t - t*|/r (hits) and the share of hit/miss answers wrong outside the tangent
    band, for each method x precision, against D/r (r = 1)."""
    from rayscope.core.lab import oracle
    err = {(m, p): [] for _, m in METHODS for _, p in PRECISIONS}
    wrong = {(m, p): [] for _, m in METHODS for _, p in PRECISIONS}
    for D in ratios:
        for _, p in PRECISIONS:
            C, d = far_sphere_rays(D, n, seed, rho_max=0.9)
            Cr, dr = rounded(C, p), rounded(d, p)
            ts = _oracle_t(dr, Cr, 1.0)
            C2, d2 = far_sphere_rays(D, n, seed + 1, rho_max=1.2)
            Cr2, dr2 = rounded(C2, p), rounded(d2, p)
            band = np.array([abs(oracle.ambiguity((0, 0, 0), dr2[i], Cr2, 1.0)) < math.sqrt(UNIT[p]) for i in range(n)])
            truth = ~np.isnan(_oracle_t(dr2, Cr2, 1.0))
            for _, m in METHODS:
                t = batch_roots(np.zeros((n, 3)), d, C, 1.0, m, p)[:, 0]
                e = np.where(np.isfinite(t), np.abs(t - ts), np.inf)
                sel = np.minimum(e[np.isfinite(ts)], 10.0)   # a lost hit counts as 10 r
                # (float32 rounding of d can itself miss a far sphere: no hits to measure)
                err[(m, p)].append(float(np.percentile(sel, 90)) if len(sel) else np.nan)
                hit = batch_roots(np.zeros((n, 3)), d2, C2, 1.0, m, p)[:, 0] < np.inf
                wrong[(m, p)].append(float(((hit != truth) & ~band).sum() / max(1, (~band).sum())))
    return err, wrong


def sweep_huge_sphere(Rs, h=0.01, n=60, seed=0):
    """Relative error of t for a ray from height h above a ground sphere of radius R."""
    from rayscope.core.lab import oracle
    rng = np.random.default_rng(seed)
    err = {(m, p): [] for _, m in METHODS for _, p in PRECISIONS}
    for R in Rs:
        for _, p in PRECISIONS:
            C = rounded(np.array([0.0, -R, 0.0]), p)
            Rr = float(rounded(R, p))
            cos = rng.uniform(0.1, 1.0, n)
            d = np.stack([np.sqrt(1 - cos ** 2), -cos, np.zeros(n)], axis=1)
            O = np.tile([0.0, h, 0.0], (n, 1))
            Or, dr = rounded(O, p), rounded(d, p)
            ts = np.array([float(oracle.nearest(Or[i], dr[i], C, Rr) or np.nan) for i in range(n)])
            for _, m in METHODS:
                t = batch_roots(Or, dr, C, Rr, m, p)
                t = np.where(t[:, 0] > 0, t[:, 0], t[:, 1])
                e = np.abs(t - ts) / ts
                err[(m, p)].append(float(np.median(np.where(np.isfinite(e), e, 1.0))))
    return err


def sweep_self_hits(distances, r=1.0, n_points=200, n_dirs=20):
    rates = {}
    for _, p in PRECISIONS:
        for _, st in STRATEGIES:
            rates[(st, p)] = [self_hit_rate(np.array([0.6 * s, 0.8 * s, 0.0]), r, n_points, n_dirs, st, p, True, 1)
                              for s in distances]
    return rates


@njit(cache=True, error_model="numpy")
def offset_size(C, r, n_points, strategy, precision, seed):
    """Mean distance |spawned origin - Q| / r of the strategy's offset over n_points points of the sphere."""
    np.random.seed(seed)
    total = 0.0
    for _ in range(n_points):
        a = np.random.normal(0.0, 1.0, 3)
        a /= np.sqrt(a[0] ** 2 + a[1] ** 2 + a[2] ** 2)
        N = (a[0], a[1], a[2])
        Q = (C[0] + r * a[0], C[1] + r * a[1], C[2] + r * a[2])
        so = spawn(Q, N, r, 1.0, strategy, precision)
        total += math.sqrt((so[0] - Q[0]) ** 2 + (so[1] - Q[1]) ** 2 + (so[2] - Q[2]) ** 2) / r
    return total / n_points


def sweep_refraction(ks, eta=1.5):
    """Relative error of the refracted cosine -T·N leaving glass (mu = eta) at distance k
    from the critical angle, float64 kernel and float32 formula, against the oracle."""
    from rayscope.core.lab import oracle
    from rayscope.core.render.kernels.children import refract
    err = {FLOAT64: [], FLOAT32: []}
    N = (0.0, 0.0, 1.0)
    rng = np.random.default_rng(0)
    for k in ks:
        e64, e32 = [], []
        for _ in range(20):
            kk = min(1.0, k * rng.uniform(0.9, 1.1))
            cos_i = math.sqrt(1 - (1 - kk) / (eta * eta))
            phi = rng.uniform(0, 2 * math.pi)
            s = math.sqrt(1 - cos_i * cos_i)
            d = (s * math.cos(phi), s * math.sin(phi), -cos_i)
            To, tir_o, ko = oracle.refract(d, N, True, eta)
            if tir_o:
                continue
            ct = float(-To[2])
            T, tir, *_ = refract(d, N, True, eta)
            e64.append(1.0 if tir else abs(-T[2] - ct) / ct)
            d32 = tuple(float(np.float32(x)) for x in d)
            To32, tir32o, _ = oracle.refract(d32, N, True, float(np.float32(eta)))
            T32, tir32, _ = refract32(d, N, True, eta)
            if not tir32o:
                c32 = float(-To32[2])
                e32.append(1.0 if tir32 else abs(-T32[2] - c32) / c32)
        err[FLOAT64].append(float(np.median(e64)) if e64 else np.nan)
        err[FLOAT32].append(float(np.median(e32)) if e32 else np.nan)
    return err


def phong_levels(n, dtype):
    """How many of the 256 8-bit levels floor(255·x^n + 0.5) the highlight can take when
    x = R·V runs over every value of `dtype` in [x0, 1] (x0 where it falls below half a level)."""
    x0 = (0.5 / 255.0) ** (1.0 / n)
    one = dtype(1.0)
    eps = float(one - np.nextafter(one, dtype(0)))
    count = (1.0 - x0) / eps
    if count > 3e6:
        return 256
    x = np.arange(int(count) + 2) * eps
    x = 1.0 - x
    x = x[x >= x0 - eps]
    return len(np.unique(np.floor(255.0 * x.astype(np.float64) ** n + 0.5)))


def phong_overshoot(n, dtype):
    """(1 + ulp)^n - 1: the highlight's overshoot if R·V, one ulp above 1, were not clamped."""
    one = dtype(1.0)
    x = float(np.nextafter(one, dtype(2)))
    return x ** n - 1.0


# --------------------------------------------------------------------------------------
# the charts

def _fig():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


STYLE = {(ROBUST, FLOAT64): ("tab:blue", "-", "robust float64"), (NAIVE, FLOAT64): ("tab:orange", "-", "textbook float64"),
         (ROBUST, FLOAT32): ("tab:blue", "--", "robust float32"), (NAIVE, FLOAT32): ("tab:orange", "--", "textbook float32")}


def _save(fig, outdir, name):
    import matplotlib.pyplot as plt
    fig.tight_layout()
    fig.savefig(os.path.join(outdir, name), dpi=110)
    plt.close(fig)


def chart_t_error(outdir, quick=False):
    plt = _fig()
    ratios = np.logspace(1, 9, 9 if quick else 33)
    err, wrong = sweep_far_sphere(ratios, n=60 if quick else 1000)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, (c, ls, label) in STYLE.items():
        y = np.clip(np.array(err[key]), 1e-20, 10)
        ax.loglog(ratios, y, color=c, ls=ls, marker="o", ms=3, label=label)
    for p, u in ((FLOAT64, U64), (FLOAT32, U32)):
        ax.loglog(ratios, u * ratios ** 2, color="gray", ls=":" if p == FLOAT64 else "-.", lw=1,
                  label=f"u·(D/r)², u = 2^{-53 if p == FLOAT64 else -24}")
        ax.loglog(ratios, u * ratios, color="black", ls=":" if p == FLOAT64 else "-.", lw=1,
                  label=f"u·(D/r), u = 2^{-53 if p == FLOAT64 else -24}")
    ax.set_ylim(1e-18, 10)
    ax.set_xlabel("D / r (distance of a sphere of radius r = 1)")
    ax.set_ylabel("|t - t*| / r, 90th percentile (10: a lost hit)")
    ax.set_title("Error of the hit distance: textbook quadratic vs robust (RTG ch. 7)")
    ax.legend(fontsize=7, ncol=2)
    _save(fig, outdir, "t_error.png")

    fig, ax = plt.subplots(figsize=(7, 4))
    for key, (c, ls, label) in STYLE.items():
        ax.semilogx(ratios, 100 * np.array(wrong[key]), color=c, ls=ls, marker="o", ms=3, label=label)
    ax.axvline(4096, color="gray", lw=0.8)
    ax.text(4096, 45, " 1/sqrt(u32) = 4096", fontsize=7)
    ax.set_xlabel("D / r")
    ax.set_ylabel("hit/miss answers wrong, % (outside the tangent band)")
    ax.set_title("Hit or miss misclassified: rays aimed within 1.2 r of the centre")
    ax.legend(fontsize=8)
    _save(fig, outdir, "misclassified.png")
    return {"ratios": ratios.tolist(), "err": {f"{k}": v for k, v in err.items()},
            "wrong": {f"{k}": v for k, v in wrong.items()}}


def chart_huge_sphere(outdir, quick=False):
    plt = _fig()
    Rs = np.logspace(2, 6, 5 if quick else 17)
    h = 0.01
    err = sweep_huge_sphere(Rs, h, n=20 if quick else 300)
    fig, ax = plt.subplots(figsize=(7, 4))
    for key, (c, ls, label) in STYLE.items():
        ax.loglog(Rs / h, np.clip(err[key], 1e-18, 10), color=c, ls=ls, marker="o", ms=3, label=label)
    ax.loglog(Rs / h, U64 * Rs / h, color="black", ls=":", lw=1, label="u64·R/h")
    ax.loglog(Rs / h, U32 * Rs / h, color="black", ls="-.", lw=1, label="u32·R/h")
    ax.set_xlabel("R / h (ground sphere of radius R, ray origin at height h = 0.01)")
    ax.set_ylabel("median relative error of t")
    ax.set_title("A hit close to the origin on a huge sphere")
    ax.legend(fontsize=8)
    _save(fig, outdir, "huge_sphere.png")
    return {"R_over_h": (Rs / h).tolist(), "err": {f"{k}": v for k, v in err.items()}}


def chart_self_hits(outdir, quick=False):
    plt = _fig()
    dist = np.logspace(0, 6, 7 if quick else 13)
    rates = sweep_self_hits(dist, n_points=60 if quick else 1000, n_dirs=10 if quick else 50)
    Rs = np.logspace(0, 6, 7 if quick else 13)
    ground = {(st, p): [ground_self_hit_rate(R, 10.0, 60 if quick else 1000, 10 if quick else 50, st, p, 1) for R in Rs]
              for _, p in PRECISIONS for _, st in STRATEGIES}
    fig, axes = plt.subplots(1, 3, figsize=(14, 4), sharey=True)
    colors = ("tab:red", "tab:orange", "tab:green", "tab:blue")
    for ax, (pname, p) in zip(axes, PRECISIONS):
        for (sname, st), c in zip(STRATEGIES, colors):
            ax.semilogx(dist, 100 * np.array(rates[(st, p)]), color=c, marker="o", ms=3, label=sname,
                        ls="-" if st != INT_ULP else "--")
        ax.set_title(f"{pname}: shadow rays re-hitting their sphere (r = 1)", fontsize=9)
        ax.set_xlabel("|centre| (centre at s·(0.6, 0.8, 0))")
    for (sname, st), c in zip(STRATEGIES, colors):
        for pname, p in PRECISIONS:
            axes[2].semilogx(Rs, 100 * np.array(ground[(st, p)]), color=c, marker="o" if p == FLOAT64 else "s", ms=3,
                             ls="-" if p == FLOAT64 else "--", label=f"{sname}, {pname}")
    axes[2].set_title("ground sphere through the origin: centre (0, -R, 0)", fontsize=9)
    axes[2].set_xlabel("R (hit points within 10 of the origin)")
    axes[2].legend(fontsize=6)
    axes[0].set_ylabel("self-hit rate, % of spawned rays")
    axes[0].legend(fontsize=8)
    _save(fig, outdir, "self_hits.png")

    # what each offset costs: how far it moves the origin, against the radius
    sizes = {}
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, (pname, p) in zip(axes, PRECISIONS):
        for r, mk in ((1e-3, "s"), (1.0, "o")):
            for (sname, st), c in zip(STRATEGIES[1:], colors[1:]):
                y = [offset_size(np.array([0.6 * s, 0.8 * s, 0.0]), r, 200, st, p, 2) for s in dist]
                sizes[(st, p, r)] = y
                ax.loglog(dist, y, color=c, marker=mk, ms=3, label=f"{sname}, r = {r:g}")
        ax.axhline(1.0, color="gray", lw=0.8)
        ax.set_title(f"{pname}: offset distance / r")
        ax.set_xlabel("|centre|")
    axes[0].set_ylabel("mean |spawned origin - Q| / r")
    axes[0].legend(fontsize=7)
    _save(fig, outdir, "offset_size.png")
    return {"distances": dist.tolist(), "rates": {f"{k}": v for k, v in rates.items()},
            "ground_R": Rs.tolist(), "ground_rates": {f"{k}": v for k, v in ground.items()},
            "offset_over_r": {f"{k}": v for k, v in sizes.items()}}


def chart_refraction(outdir, quick=False):
    plt = _fig()
    ks = np.logspace(-10, 0, 11 if quick else 31)
    err = sweep_refraction(ks)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.loglog(ks, np.clip(err[FLOAT64], 1e-18, 10), marker="o", ms=3, label="float64 (trace.refract)")
    ax.loglog(ks, np.clip(err[FLOAT32], 1e-18, 10), marker="o", ms=3, ls="--", label="float32, same formula")
    ax.loglog(ks, U64 / ks, color="black", ls=":", lw=1, label="u64 / k")
    ax.loglog(ks, U32 / ks, color="black", ls="-.", lw=1, label="u32 / k")
    ax.set_xlabel("k = 1 - mu²(1 - cos_i²)  (0: the critical angle), leaving glass of index 1.5")
    ax.set_ylabel("median relative error of cos_t")
    ax.set_title("Refraction near the critical angle")
    ax.legend(fontsize=8)
    _save(fig, outdir, "refraction.png")
    return {"k": ks.tolist(), "err64": err[FLOAT64], "err32": err[FLOAT32]}


def chart_phong(outdir, quick=False):
    plt = _fig()
    ns = np.logspace(0, 8, 17 if quick else 33)
    over32 = [phong_overshoot(n, np.float32) for n in ns]
    over64 = [phong_overshoot(n, np.float64) for n in ns]
    lev32 = [phong_levels(n, np.float32) for n in ns]
    lev64 = [phong_levels(n, np.float64) for n in ns]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    axes[0].loglog(ns, np.clip(over32, 1e-18, 1e6), marker="o", ms=3, label="float32: (1 + ulp)^n - 1")
    axes[0].loglog(ns, np.clip(over64, 1e-18, 1e6), marker="o", ms=3, label="float64: (1 + ulp)^n - 1")
    axes[0].axhline(1 / 255, color="gray", lw=0.8)
    axes[0].text(1, 1 / 255 * 1.5, "1/255", fontsize=7)
    axes[0].set_xlabel("phong_size n")
    axes[0].set_ylabel("highlight overshoot without the clamp R·V <= 1")
    axes[0].set_title("Overshoot of (R·V)^n at R·V = 1 + ulp")
    axes[0].legend(fontsize=8)
    axes[1].semilogx(ns, lev32, marker="o", ms=3, label="float32 R·V")
    axes[1].semilogx(ns, lev64, marker="o", ms=3, label="float64 R·V")
    axes[1].set_ylim(0, 270)
    axes[1].set_xlabel("phong_size n")
    axes[1].set_ylabel("distinct 8-bit levels of the highlight")
    axes[1].set_title("Banding: levels a highlight can take")
    axes[1].legend(fontsize=8)
    _save(fig, outdir, "phong.png")
    return {"n": ns.tolist(), "overshoot32": over32, "overshoot64": over64, "levels32": lev32, "levels64": lev64}


def chart_acne(outdir, quick=False):
    """ground_acne.png and ground_fixed.png: scenes/stress_ground.pov by the renderer beside
    demo_render's images, whose shadow rays start with each offset strategy (docs/accuracy.md,
    section 5). Returns each strategy's acne: the share of pixels darker by more than 1/255 than
    with the error bound in float64."""
    from rayscope.core.render.pack import pack
    from rayscope.core.render.renderer import render
    from rayscope.core.scene.examples import SCENES
    from rayscope.core.scene.reader import read_file
    scene = read_file(SCENES / "stress_ground.pov").scene.with_density(40 if quick else 200)
    pk = pack(scene)

    def demo(strategy, precision):
        im = demo_render(pk.spheres, pk.lights, pk.E, pk.s, pk.density, pk.Ia, pk.bg, ROBUST, precision, strategy)
        return np.floor(255.0 * np.clip(im, 0.0, 1.0) + 0.5).astype(np.uint8)

    panels = {"ground_acne.png": [(render(scene).image, "robust float64 (renderer)"),
                                  (demo(NONE, FLOAT64), "no offset, float64"), (demo(NONE, FLOAT32), "no offset, float32"),
                                  (demo(FIXED, FLOAT32), "fixed 1e-4, float32")],
              "ground_fixed.png": [(render(scene, method="naive", precision="float32").image, "textbook float32 (renderer)"),
                                   (demo(INT_ULP, FLOAT32), "integer ulp, float32"),
                                   (demo(ERROR_BOUND, FLOAT32), "error bound, float32")]}
    for name, images in panels.items():
        side_by_side([im for im, _ in images], [label for _, label in images], os.path.join(outdir, name))
    clean = demo(ERROR_BOUND, FLOAT64).astype(int)
    acne = {f"{sname}, {pname}": float(np.mean((demo(st, p).astype(int) < clean - 1).any(axis=2)))
            for sname, st in STRATEGIES for pname, p in PRECISIONS}
    return {"density": scene.camera.density, "acne": acne}


def side_by_side(images, labels, path):
    """Images (same height) next to each other with a label above each, as one PNG."""
    from PIL import Image, ImageDraw
    h = max(im.shape[0] for im in images)
    w = sum(im.shape[1] for im in images) + 4 * (len(images) - 1)
    canvas = np.full((h + 16, w, 3), 255, np.uint8)
    x = 0
    for im in images:
        canvas[16:16 + im.shape[0], x:x + im.shape[1]] = im
        x += im.shape[1] + 4
    pil = Image.fromarray(canvas)
    draw = ImageDraw.Draw(pil)
    x = 0
    for im, label in zip(images, labels):
        draw.text((x + 3, 2), label, fill=(0, 0, 0))
        x += im.shape[1] + 4
    pil.save(path)


CHARTS = (chart_t_error, chart_huge_sphere, chart_self_hits, chart_refraction, chart_phong, chart_acne)


def run(outdir, quick=False):
    """Draw every chart into outdir (created if needed); also write the measured figures
    as measurements.json. quick=True draws coarse sweeps (for the tests)."""
    import json
    import time
    output_folder(outdir, "the accuracy charts")
    figures = {}
    for chart in CHARTS:
        start = time.perf_counter()
        figures[chart.__name__[6:]] = chart(outdir, quick)
        print(f"{chart.__name__[6:]}: {time.perf_counter() - start:.1f} s", flush=True)
    with open(os.path.join(outdir, "measurements.json"), "w") as fh:
        json.dump(figures, fh, indent=1, default=float)
    return figures
