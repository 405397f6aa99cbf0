"""3-vectors as tuples, so that kernels read like the formulas and allocate nothing."""
import math

from numba import njit


@njit(cache=True, error_model="numpy", inline="always")
def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


@njit(cache=True, error_model="numpy", inline="always")
def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


@njit(cache=True, error_model="numpy", inline="always")
def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


@njit(cache=True, error_model="numpy", inline="always")
def mul(a, b):
    return (a[0] * b[0], a[1] * b[1], a[2] * b[2])


@njit(cache=True, error_model="numpy", inline="always")
def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@njit(cache=True, error_model="numpy", inline="always")
def length(a):
    return math.sqrt(dot(a, a))


@njit(cache=True, error_model="numpy", inline="always")
def normalize(a):
    """a / |a|, dividing by the largest component first so that tiny and huge vectors
    neither underflow nor overflow. Returns (unit vector, |a|); a zero vector gives
    ((0, 0, 0), 0) and the caller treats it as the degenerate case it is."""
    a2 = dot(a, a)
    if 1e-290 < a2 < 1e290:              # no under- or overflow: the direct form is exact enough
        la = math.sqrt(a2)
        inv = 1.0 / la
        return (a[0] * inv, a[1] * inv, a[2] * inv), la
    m = max(abs(a[0]), abs(a[1]), abs(a[2]))
    if m == 0.0 or not math.isfinite(m):
        return (0.0, 0.0, 0.0), 0.0
    b = (a[0] / m, a[1] / m, a[2] / m)          # not a·(1/m): 1/m overflows for a subnormal m
    lb = math.sqrt(dot(b, b))
    inv_lb = 1.0 / lb
    return (b[0] * inv_lb, b[1] * inv_lb, b[2] * inv_lb), lb * m
