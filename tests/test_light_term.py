"""One light's term, kd·Ip·O·(N·L) + ks·Ip·O·max(R·V, 0)^n, is written once for the kernels
(phong.light_term: the tracer, the row pass's local shading and the shading of a record call it)
and once vectorised for the numpy renderer (numpy_renderer.light_terms): the two give the same
sums, with pow() skipped or not."""
import numpy as np
import pytest

from rayscope.core.render.kernels.phong import light_term
from rayscope.core.render.numpy_renderer import light_terms


def hits(seed, count=4000):
    rng = np.random.default_rng(seed)
    kd, ks = rng.uniform(0, 1.5, count), rng.uniform(0, 1.5, count)
    kd[::7], ks[::11] = 0.0, 0.0                       # a term left out
    n = np.concatenate([rng.uniform(0.2, 2.0, count // 4), rng.uniform(1.0, 2000.0, count - count // 4)])
    O = rng.uniform(0, 1.2, (count, 3))
    NdotL = rng.uniform(1e-6, 1.0, count)
    RdotV = rng.uniform(-1.0, 1.0, count)
    RdotV[::13] = 1.0 + 2e-16                           # R·V above 1 by rounding
    RdotV[::17] = 0.0
    return kd, ks, n, rng.uniform(0, 1.0, 3), O, NdotL, RdotV


@pytest.mark.parametrize("seed", range(3))
def test_the_numpy_copy_sums_as_the_kernels_term(seed):
    kd, ks, n, Ip, O, NdotL, RdotV = hits(seed)
    numpy_sum = light_terms(kd, ks, n, Ip, O, NdotL, RdotV)
    for exact in (False, True):
        kernel_sum = np.empty_like(numpy_sum)
        for m in range(len(kd)):
            diffuse, specular = light_term(kd[m], ks[m], n[m], Ip, O[m], NdotL[m], RdotV[m], exact)
            kernel_sum[m] = [diffuse[c] + specular[c] for c in range(3)]
        np.testing.assert_array_equal(kernel_sum, numpy_sum)


def test_the_skip_leaves_the_sum_and_only_the_sum():
    """With pow() skipped (not exact), the specular term is 0 where it could not change the sum;
    exact (the inspector's, the term views'), it is the term itself."""
    diffuse, specular = light_term(0.6, 0.5, 90.0, (1.0, 1.0, 1.0), (0.7, 0.7, 0.7), 0.8, 0.3, False)
    assert specular == (0.0, 0.0, 0.0)
    d_exact, s_exact = light_term(0.6, 0.5, 90.0, (1.0, 1.0, 1.0), (0.7, 0.7, 0.7), 0.8, 0.3, True)
    assert d_exact == diffuse and 0 < s_exact[0] < 1e-40
    assert all(diffuse[c] + s_exact[c] == diffuse[c] for c in range(3))
    assert light_term(0.6, 0.5, 90.0, (1.0, 1.0, 1.0), (0.7, 0.7, 0.7), 0.8, -0.2, True)[1] == (0.0, 0.0, 0.0)
