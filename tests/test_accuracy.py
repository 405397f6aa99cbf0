"""Accuracy where methods fail (docs/accuracy.md).

The kernels against the mpmath oracle (core/lab/oracle.py), fed with the same rounded inputs:
hypothesis sweeps of radius 1e-4..1e6, distance 1e-2..1e9 and incidence up to grazing for
the robust intersection in both precisions; the textbook float32 quadratic failing where
the notes say; pbrt's re-intersection test; and the other failure points one by one
(refraction, Phong, normalization, the reader). Images: tests/test_accuracy_render.py.
The exhaustive sweeps are in `rayscope accuracy OUTDIR` (core/lab/accuracy_charts.py).
"""
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from rayscope.core.lab import oracle
from rayscope.core.lab.accuracy_charts import (ERROR_BOUND, FIXED, INT_ULP, NONE, UNIT, batch_roots, far_sphere_rays, ground_self_hit_rate, inward_chords, rounded, self_hit_rate)
from rayscope.core.render.kernels.hit import OFFSET_ULPS, interaction
from rayscope.core.render.kernels.intersect import sphere_roots
from rayscope.core.render.kernels.layout import FLOAT32, FLOAT64, NAIVE, ROBUST
from rayscope.core.render.kernels.children import refract
from rayscope.core.render.kernels.vec import normalize

SWEEP = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
PRECISION = st.sampled_from([FLOAT64, FLOAT32])


def unit_vec(rng):
    v = rng.normal(size=3)
    return v / np.linalg.norm(v)


# ---------------------------------------------------------------------------------------
# 1. The robust intersection against the oracle, both precisions

def ray_case(log_r, log_D, rho, seed, precision):
    """A sphere of radius r at distance D from the origin along a random axis, and a ray
    from a point o near the origin aimed at C + ρ·r·p̂ (ρ = 1: tangent). Returns the
    inputs exactly as the kernel sees them in `precision`."""
    rng = np.random.default_rng(seed)
    r, D = 10.0 ** log_r, 10.0 ** log_D
    u = unit_vec(rng)
    p = unit_vec(rng)
    p -= (p @ u) * u
    p /= np.linalg.norm(p)
    o = rng.uniform(-1, 1, 3) * min(1.0, D / 10)
    C = D * u
    target = C + rho * r * p
    d = (target - o) / np.linalg.norm(target - o)
    return rounded(o, precision), rounded(d, precision), rounded(C, precision), float(rounded(r, precision))


def kernel_roots(o, d, C, r, method, precision):
    return sphere_roots(tuple(o), tuple(d), tuple(C), r, method, precision)


def tangent_band(o, d, C, r, u):
    """Rays within this distance of tangency may be classified either way: |r - l| <= 16u(|f| + r)."""
    with oracle.workprec():
        f = np.abs(np.asarray(o) - np.asarray(C)).max() * math.sqrt(3)
        l2 = (1 - oracle.ambiguity(o, d, C, r)) * oracle.mpf(r) ** 2
        l = float(oracle.mpmath.sqrt(max(l2, 0)))
        return abs(r - l) <= 16 * u * (f + r), l, f


@SWEEP
@given(log_r=st.floats(-4, 6), log_D=st.floats(-2, 9), rho=st.floats(0, 1.2),
       seed=st.integers(0, 2 ** 32 - 1), precision=PRECISION)
def test_robust_hit_or_miss_and_t_within_bounds(log_r, log_D, rho, seed, precision):
    """Outside the tangent band the robust method says hit or miss as the oracle does, and
    its t is within 16u(|t*| + |f|) plus the tangent's own conditioning, (8u·r|f| + u·r²)/sqrt(r² - l²)."""
    u = UNIT[precision]
    o, d, C, r = ray_case(log_r, log_D, rho, seed, precision)
    t0, t1 = kernel_roots(o, d, C, r, ROBUST, precision)
    band, l, f = tangent_band(o, d, C, r, u)
    exact = oracle.roots(o, d, C, r)
    if not band:
        assert (exact is not None) == (t0 < math.inf), (exact, t0)
    if exact is not None and t0 < math.inf:
        half = math.sqrt(max(r * r - l * l, 0.0))
        for t, ts in ((t0, exact[0]), (t1, exact[1])):
            ts = float(ts)
            bound = 16 * u * (abs(ts) + f) + (8 * u * (r * f + r * r)) / max(half, 1e-300)
            assert abs(t - ts) <= bound, (t, ts, bound)


@SWEEP
@given(log_r=st.floats(-4, 6), log_D=st.floats(-2, 9), rho=st.floats(0, 0.999),
       seed=st.integers(0, 2 ** 32 - 1), precision=PRECISION)
def test_hit_point_on_the_surface(log_r, log_D, rho, seed, precision):
    """The kernel's hit record (hit.interaction reprojects Q onto the sphere) lies on the
    surface within 4u64·(|C| + r) whatever the precision of t, and its normal is unit."""
    o, d, C, r = ray_case(log_r, log_D, rho, seed, precision)
    t0, t1 = kernel_roots(o, d, C, r, ROBUST, precision)
    if not t0 < math.inf:
        return
    t = t0 if t0 > 0 else t1
    if not t > 0:
        return
    spheres = np.zeros((1, 14))
    spheres[0, :4] = (*C, r)
    Q, N0, N, inside = interaction(spheres, 0, tuple(o), tuple(d), t)
    res = float(oracle.surface_residual(Q, C, r))
    assert res <= 4 * UNIT[FLOAT64] * (np.abs(C).max() * math.sqrt(3) + r), res
    assert abs(math.sqrt(sum(x * x for x in N0)) - 1) <= 4 * UNIT[FLOAT64]


@SWEEP
@given(log_R=st.floats(2, 6), h=st.sampled_from([1.0, 0.1, 0.01]), cos=st.floats(0.05, 1.0),
       seed=st.integers(0, 2 ** 32 - 1), precision=PRECISION)
def test_huge_sphere_hit_close_to_the_origin(log_R, h, cos, seed, precision):
    """A ground sphere of radius R, the origin at height h above it, a ray down at cos to
    the normal: the robust t > 0 and within 16u·R/h (relative) of the oracle, wherever that
    bound is below 1 (float32 cannot tell h = 0.01 from 0 at R = 1e6: ulp(R) = 0.06)."""
    rng = np.random.default_rng(seed)
    R = 10.0 ** log_R
    up = unit_vec(rng)
    side = unit_vec(rng)
    side -= (side @ up) * up
    side /= np.linalg.norm(side)
    C = -R * up
    o = h * up
    d = -cos * up + math.sqrt(1 - cos * cos) * side
    o, d, C, R = rounded(o, precision), rounded(d, precision), rounded(C, precision), float(rounded(R, precision))
    t0, t1 = kernel_roots(o, d, C, R, ROBUST, precision)
    ts = oracle.nearest(o, d, C, R)
    if ts is None:                  # a grazing ray can pass over a curved ground
        return
    bound = 16 * UNIT[precision] * R / h
    assert not (math.isnan(t0) or math.isnan(t1))
    if bound < 1:                   # else h is below the precision's resolution at R: no promise
        assert t0 > 0
        ts = float(ts)
        assert abs(t0 - ts) / ts <= bound, (t0, ts)


# ---------------------------------------------------------------------------------------
# 2. The textbook quadratic fails where the notes say it does

def misclassified(D, method, precision, n=400, seed=0):
    C, d = far_sphere_rays(D, n, seed)
    O = np.zeros((n, 3))
    t = batch_roots(O, d, C, 1.0, method, precision)
    Cr, dr = rounded(C, precision), rounded(d, precision)
    wrong = counted = 0
    for i in range(n):
        if abs(oracle.ambiguity((0, 0, 0), dr[i], Cr, 1.0)) < math.sqrt(UNIT[precision]):
            continue                                   # the tangent band: either answer is right
        counted += 1
        wrong += (t[i, 0] < math.inf) != (oracle.nearest((0, 0, 0), dr[i], Cr, 1.0) is not None)
    return wrong / counted


def test_textbook_float32_fails_at_4100_radii():
    """Notes, failure 1: at D = 4100 r the float32 textbook quadratic gets more than 1% of
    hit/miss answers wrong (b² - c has lost r entirely); the robust form none."""
    assert misclassified(4100.0, NAIVE, FLOAT32) > 0.01
    assert misclassified(4100.0, ROBUST, FLOAT32) == 0.0


def test_textbook_float32_fine_close_and_float64_breaks_far():
    assert misclassified(100.0, NAIVE, FLOAT32) == 0.0
    assert misclassified(1e5, NAIVE, FLOAT64) == 0.0
    assert misclassified(1e9, NAIVE, FLOAT64) > 0.01
    assert misclassified(1e9, ROBUST, FLOAT64) == 0.0


def test_textbook_float32_t_error_grows_as_D_over_r_squared():
    """Median error of t in units of r: robust about u·(D/r) (the rounding of t itself),
    textbook about u·(D/r)² (the discriminant's cancellation)."""
    for D in (300.0, 3000.0):
        C, d = far_sphere_rays(D, 200, 1, rho_max=0.9)
        O = np.zeros((200, 3))
        Cr, dr = rounded(C, FLOAT32), rounded(d, FLOAT32)
        ts = np.array([float(oracle.nearest((0, 0, 0), dr[i], Cr, 1.0)) for i in range(200)])
        err = {m: np.median(np.abs(batch_roots(O, d, C, 1.0, m, FLOAT32)[:, 0] - ts)) for m in (ROBUST, NAIVE)}
        assert err[ROBUST] <= 4 * UNIT[FLOAT32] * D
        assert err[NAIVE] >= 0.05 * UNIT[FLOAT32] * D * D
        assert err[NAIVE] >= 30 * err[ROBUST]


# ---------------------------------------------------------------------------------------
# 3. Self-intersection: pbrt's re-intersection test

@pytest.mark.parametrize("precision", [FLOAT64, FLOAT32])
@pytest.mark.parametrize("s", [1.0, 1e2, 1e3, 1e4, 1e5])
def test_no_rehits_of_spawned_rays(s, precision):
    """Centres s·(0.6, 0.8, 0), radii 1e-3..1e3: outward rays spawned with the kernel's
    offset (hit.offset_origin, from hit.interaction's record) never see their sphere again."""
    C = np.array([0.6 * s, 0.8 * s, 0.0])
    for r in (1e-3, 1e-1, 1.0, 1e1, 1e3):
        if precision == FLOAT32 and 2 * OFFSET_ULPS * UNIT[FLOAT32] * (s + r) > r:
            continue              # float32 cannot place such a sphere at such a distance at all
        assert self_hit_rate(C, r, 60, 16, ERROR_BOUND, precision, True, 7) == 0.0, r
        assert self_hit_rate(C, r, 60, 16, INT_ULP, precision, True, 7) == 0.0, r


@pytest.mark.parametrize("precision", [FLOAT64, FLOAT32])
def test_ground_sphere_through_the_origin_no_rehits(precision):
    """A ground sphere, centre (0, -R, 0): hit points near the origin, centre far from it.
    The kernel's offset scales with max|Q| + r and never re-hits; the integer-ulp offset
    (RTG ch. 6) scales with the hit point's coordinates only and does (the reason we chose
    the error bound, docs/accuracy.md)."""
    for R in (1e2, 1e3, 1e4, 1e5, 1e6):
        assert ground_self_hit_rate(R, 10.0, 60, 10, ERROR_BOUND, precision, 5) == 0.0, R
    assert ground_self_hit_rate(1e4, 10.0, 60, 10, INT_ULP, precision, 5) > 0.05


def test_without_offset_rays_rehit_and_fixed_epsilon_fails_far_out():
    """Notes, failure 5: no offset re-hits about half the time; a fixed 1e-4 is fine near
    the origin but fails in float32 at 1e4 and beyond."""
    C4 = np.array([0.6e4, 0.8e4, 0.0])
    assert self_hit_rate(np.array([0.6, 0.8, 0.0]), 1.0, 60, 16, NONE, FLOAT32, True, 3) > 0.2
    assert self_hit_rate(C4, 1.0, 60, 16, NONE, FLOAT64, True, 3) > 0.2
    assert self_hit_rate(np.array([0.6, 0.8, 0.0]), 1.0, 60, 16, FIXED, FLOAT32, True, 3) == 0.0
    assert self_hit_rate(C4, 1.0, 60, 16, FIXED, FLOAT32, True, 3) > 0.05


@pytest.mark.parametrize("precision", [FLOAT64, FLOAT32])
def test_inward_rays_meet_the_far_side_at_the_chord(precision):
    """Refracted rays (spawned inward) hit the sphere's far side at 2r|cos θ|, never at the
    near side: the chord is right to the offset's size over |cos θ|."""
    u = UNIT[precision]
    for s in (1.0, 1e2, 1e4, 1e5):
        C = np.array([0.6 * s, 0.8 * s, 0.0])
        for r in (1e-3, 1.0, 1e3):
            delta = OFFSET_ULPS * u * (s + 2 * r)
            if precision == FLOAT32 and 4 * delta > r:
                continue
            ch = inward_chords(C, r, 100, precision, 11)
            assert not np.isnan(ch[:, 0]).any()
            cos = ch[:, 1] / (2 * r)
            err = np.abs(ch[:, 0] - ch[:, 1])
            assert (err <= 2 * delta / cos + 64 * u * (s + r)).all(), (s, r, err.max())


# ---------------------------------------------------------------------------------------
# 4. Refraction (trace.refract) against the oracle

def refraction_case(cos_i, eta, inside):
    N = (0.0, 0.0, 1.0)
    sin_i = math.sqrt(max(0.0, 1 - cos_i * cos_i))
    d = (sin_i, 0.0, -cos_i)
    return d, N


@settings(max_examples=150, deadline=None)
@given(eta=st.sampled_from([1.5, 1 / 1.5, 1.0, 2.42]), inside=st.booleans(),
       cos_i=st.one_of(st.floats(0, 1), st.sampled_from([0.0, 1.0, 1e-300, 1 - 2 ** -53])),
       near=st.floats(-1e-6, 1e-6))
def test_refraction_against_oracle(eta, inside, cos_i, near):
    """No NaN, unit length within 8u, Snell within 1e-12, TIR as the oracle unless |k| <= 8u;
    dense near the critical angle (cos_i = cos_c + near)."""
    mu = eta if inside else 1 / eta
    if mu > 1 and near != 0:
        cos_c = math.sqrt(1 - 1 / (mu * mu))
        cos_i = min(1.0, max(0.0, cos_c + near))
    d, N = refraction_case(cos_i, eta, inside)
    T, tir, mu_k, cos_k, k = refract(d, N, inside, eta)
    assert all(math.isfinite(x) for x in T)
    assert abs(math.sqrt(sum(x * x for x in T)) - 1) <= 8 * UNIT[FLOAT64]
    To, tir_o, ko = oracle.refract(d, N, inside, eta)
    if abs(float(ko)) > 8 * UNIT[FLOAT64]:
        assert tir == tir_o
    if tir:
        M = (d[0] + 2 * cos_k * N[0], d[1] + 2 * cos_k * N[1], d[2] + 2 * cos_k * N[2])
        assert T == M                           # continues in the mirror direction
    else:
        sin_i = math.hypot(d[0], d[1])
        sin_t = math.hypot(T[0], T[1])
        assert abs(sin_t - mu * sin_i) <= 1e-12
        assert T[2] <= 0                        # it crosses the surface


def test_refraction_normal_incidence_exact():
    """d = -N exactly: the ray goes straight on, no NaN from sqrt(1 - cos²) with cos > 1."""
    for N in ((0.0, 0.0, 1.0), tuple(normalize((0.3, -0.4, 0.5))[0])):
        d = (-N[0], -N[1], -N[2])
        for eta in (1.5, 1 / 1.5, 2.42, 1e6):
            for inside in (False, True):
                T, tir, *_ = refract(d, N, inside, eta)
                assert all(math.isfinite(x) for x in T)
                assert not tir
                # d and N are unit only to rounding; Snell magnifies that sin_i ~ u by mu
                mu = eta if inside else 1 / eta
                To = oracle.refract(d, N, inside, eta)[0]
                assert max(abs(a - float(b)) for a, b in zip(T, To)) <= 8 * UNIT[FLOAT64] * max(1.0, mu)
                assert max(abs(a - b) for a, b in zip(T, d)) <= 8 * UNIT[FLOAT64] * max(1.0, mu)


def test_refracted_cosine_near_critical_angle_is_renormalized():
    """Notes, failure 7: near the critical angle cos_t = sqrt(k) is ill-conditioned; the kernel
    renormalizes, so the direction stays unit and cos_t's error stays below u/k."""
    eta = 1.5
    cos_c = math.sqrt(1 - 1 / (eta * eta))
    for dk in (1e-4, 1e-6, 1e-8):
        cos_i = math.sqrt(cos_c * cos_c + dk / (eta * eta))
        d, N = refraction_case(cos_i, eta, True)
        T, tir, *_ = refract(d, N, True, eta)
        To, tir_o, ko = oracle.refract(d, N, True, eta)
        assert not tir and not tir_o
        rel = abs(-T[2] - float(-To[2])) / float(-To[2])
        assert rel <= 8 * UNIT[FLOAT64] / float(ko), (dk, rel)


# ---------------------------------------------------------------------------------------
# 5. Normalization of tiny and huge vectors; the reader's NaN and infinity

@pytest.mark.parametrize("m", [1e-320, 1e-300, 1e-200, 1e-162, 1e-20, 1.0, 1e20, 1e154, 1e200, 1e300, 1.7e308])
def test_normalize_tiny_and_huge(m):
    for v in ((1.0, 2.0, -2.0), (1.0, 0.0, 0.0), (0.5, 1e-3, 0.25)):
        a = tuple(m * x for x in v)
        if not all(math.isfinite(x) for x in a) or max(abs(x) for x in a) == 0:
            continue
        n, length = normalize(a)
        assert all(math.isfinite(x) for x in n)
        assert abs(math.sqrt(sum(x * x for x in n)) - 1) <= 4 * UNIT[FLOAT64], (m, v, n)
        exact = float(oracle.norm(oracle.vec(a)))
        tol = 4 * UNIT[FLOAT64] if m > 1e-300 else 1e-3           # subnormal inputs carry fewer digits
        assert abs(length - exact) <= tol * exact


def test_normalize_zero_and_nonfinite_are_the_degenerate_case():
    assert normalize((0.0, 0.0, 0.0)) == ((0.0, 0.0, 0.0), 0.0)
    assert normalize((-0.0, 0.0, -0.0))[1] == 0.0
    assert normalize((math.inf, 0.0, 0.0))[1] == 0.0
    assert normalize((math.nan, 1.0, 0.0))[1] == 0.0


@pytest.mark.parametrize("bad", ["nan", "inf", "-inf", "1e999", "-1e400", "infinity", "NaN"])
def test_reader_rejects_nan_and_infinity(bad):
    from rayscope.core.errors import SceneError
    from rayscope.core.scene.reader import read_scene
    for text in (f"sphere {{ <0, 0, 0>, {bad} }}", f"light_source {{ <{bad}, 0, 0>, rgb <1, 1, 1> }}",
                 f"sphere {{ <0, 0, 0>, 1 finish {{ phong_size {bad} }} }}"):
        with pytest.raises(SceneError):
            read_scene(text)


def test_sphere_roots_never_nan_on_extreme_input():
    """Radii and distances at the ends of the float range: a hit or (inf, inf), never NaN."""
    for r in (1e-300, 1e-100, 1e100, 1e150, 1e200):
        for D in (0.0, 1e-300, 1.0, 1e150, 1e300):
            for prec in (FLOAT64, FLOAT32):
                for m in (ROBUST, NAIVE):
                    t0, t1 = sphere_roots((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, D), r, m, prec)
                    assert not (math.isnan(t0) or math.isnan(t1)), (r, D, prec, m, t0, t1)


def test_accuracy_command_draws_every_chart(tmp_path):
    """`rayscope accuracy OUTDIR` (coarse sweeps here; the full ones in the command)."""
    from rayscope.core.lab.accuracy_charts import run
    figures = run(str(tmp_path), quick=True)
    for name in ("t_error", "misclassified", "huge_sphere", "self_hits", "offset_size", "refraction", "phong"):
        assert (tmp_path / f"{name}.png").stat().st_size > 5000, name
    for name in ("ground_acne", "ground_fixed"):
        assert (tmp_path / f"{name}.png").stat().st_size > 2000, name
    acne = figures["acne"]["acne"]           # the ground's acne without an offset, none with the error bound
    assert acne["none, float64"] > 0.1 and acne["none, float32"] > 0.1 and acne["error bound (ours), float32"] == 0
    assert (tmp_path / "measurements.json").exists()
    wrong = figures["t_error"]["wrong"][str((NAIVE, FLOAT32))]
    assert max(wrong) > 0.01                  # the chart shows a real failure, not a flat line
    assert max(figures["t_error"]["wrong"][str((ROBUST, FLOAT64))]) == 0.0
