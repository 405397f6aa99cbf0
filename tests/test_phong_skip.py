"""phong.phong_adds_nothing: where it says the specular term cannot change the sum, pow() is not
called; the sum must then be exactly what it is with pow() (libm's, the one the kernels call)."""
import math

from hypothesis import given, settings, strategies as st

from rayscope.core.render.kernels.phong import phong_adds_nothing

unit = st.floats(min_value=5e-324, max_value=1.0)
exponent = st.floats(min_value=0.01, max_value=1e5)
factor = st.floats(min_value=-50.0, max_value=50.0)


@settings(max_examples=3000, deadline=None)
@given(unit, exponent, st.tuples(factor, factor, factor), st.tuples(factor, factor, factor))
def test_where_pow_is_skipped_the_sum_is_the_same(x, n, a, diffuse):
    if phong_adds_nothing(x, n, a, diffuse):
        for c in range(3):
            assert diffuse[c] + a[c] * x ** n == diffuse[c]


@settings(max_examples=2000, deadline=None)
@given(st.floats(min_value=0.9, max_value=1.0), st.floats(min_value=1.0, max_value=2000.0),
       st.floats(min_value=1e-3, max_value=1.0))
def test_where_the_specular_term_shows_pow_is_called(x, n, ks):
    """The largest term that may be skipped is under half an ulp of the diffuse one."""
    diffuse = 0.5
    a = (ks, ks, ks)
    if diffuse + ks * x ** n != diffuse:
        assert not phong_adds_nothing(x, n, a, (diffuse,) * 3)


def test_the_lecture_spheres_dim_side_skips_and_its_highlight_does_not():
    a, diffuse = (0.0, 0.8, 0.0), (0.0, 0.2, 0.0)        # ks·Ip·O and kd·Ip·O·(N·L), a green sphere
    assert phong_adds_nothing(0.3, 90.0, a, diffuse)        # 0.3^90: 1e-47
    assert not phong_adds_nothing(0.95, 90.0, a, diffuse)   # 0.95^90: 0.01
    assert not phong_adds_nothing(0.3, 0.5, a, diffuse)     # n < 1: x^n is no longer below x^floor(n)
    assert not phong_adds_nothing(0.3, 90.0, a, (0.0, 0.0, 0.0))   # nothing to hide it under
    assert not phong_adds_nothing(0.3, 90.0, a, (0.0, math.nan, 0.0))
    assert phong_adds_nothing(0.9, 1e5, a, diffuse)         # beyond 1024 the bound is 0.9^1024: 1e-47
