"""One light's term at a hit it reaches (docs/scene-language.md, section 5), for every kernel
that shades:

    kd·Ip·O·(N·L)  +  ks·Ip·O·max(R·V, 0)^n

The tracer (trace.py, through shading.py), the row pass's local shading (local.py) and the
shading of a record (relight.py) all call light_term, so that their sums are the same to the
bit; the numpy renderer's vectorised copy is numpy_renderer.light_terms (tests/test_light_term.py
holds them equal).
"""
from numba import njit

# s < d·2**-54 lies under half an ulp of d > 0 (d < 2**(e+1), its ulp is 2**(e-52)): d + s rounds to d
UNDER_HALF_ULP = 2.0 ** -54


@njit(cache=True, error_model="numpy", inline="always")
def light_term(kd, ks, n, Ip, O, NdotL, RdotV, exact):
    """(diffuse, specular), each per channel: kd·Ip·O·(N·L) and ks·Ip·O·max(R·V, 0)^n (n > 0).
    Unless `exact` (the inspector and the term views show the specular term however small),
    pow() is not called where it cannot change diffuse + specular (phong_adds_nothing): the
    specular term is 0 there, and the sum the same."""
    diffuse = (kd * Ip[0] * O[0] * NdotL, kd * Ip[1] * O[1] * NdotL, kd * Ip[2] * O[2] * NdotL)
    a = (ks * Ip[0] * O[0], ks * Ip[1] * O[1], ks * Ip[2] * O[2])
    x = min(1.0, RdotV)                             # R·V <= 1 but for rounding
    if not RdotV > 0 or (not exact and phong_adds_nothing(x, n, a, diffuse)):
        phong = 0.0
    else:
        phong = x ** n
    return diffuse, (a[0] * phong, a[1] * phong, a[2] * phong)


@njit(cache=True, error_model="numpy", inline="always")
def phong_adds_nothing(x, n, a, diffuse):
    """Whether diffuse[c] + a[c]·pow(x, n) rounds to diffuse[c] in every channel (x = min(1, R·V)
    in (0, 1]; a[c] = ks·Ip·O, the specular term's factor), so that the sum is the same without
    calling pow() (libm's pow is 6-9 % of a render). For x <= 1 and n >= 1, x^n <= x^k <= B with
    k = floor(min(n, 1024)): B from square-and-multiply on k (relative error under 2100 roundings,
    2.4e-13, inside the 1e-12 of slack; 1e-300 more for underflow), and pow() lies within an ulp of
    x^n. |a·pow(x, n)| then rounds no higher than |a|·B does."""
    if not n >= 1.0:
        return False
    k, y, base = int(min(n, 1024.0)), 1.0, x
    while k > 0:
        if k & 1:
            y *= base
        base *= base
        k >>= 1
    B = (y + 1e-300) * (1.0 + 1e-12)
    for c in range(3):
        if a[c] != 0 and not abs(a[c]) * B < diffuse[c] * UNDER_HALF_ULP:
            return False
    return True
