"""The rays a hit spawns (docs/scene-language.md, section 5): the transmitted one, kt·T (refracted,
or totally reflected), and the mirror one, kr·M, each where its factor is not 0 and it is traced (depth and
adc_bailout). A ray here is a records.Ray, as trace.py walks it; a hit, a records.Hit.
"""
import math

from numba import njit

from .hit import offset_origin
from .layout import (A_MIRROR, A_TRANSMITTED, ADC_BAILOUT, ETA, KR, KT, MAX_TRACE_LEVEL, MIRROR, RADIUS,
                     R_COS_I, R_ETA, R_K, R_M_STOP, R_MU, R_T_STOP, REFRACTED, S_BRANCH, S_D, S_DEPTH, S_KIND,
                     S_O, S_PARENT, S_W, TIR, TRACED)
from .records import Ray, col3, put3
from .vec import add, dot, normalize, scale, sub

UNIT_SLACK = 2.0 ** -50        # |T|² - 1 beyond this (8 roundoffs) is drift, not rounding


@njit(cache=True, error_model="numpy", inline="always")
def child_verdict(w, depth, max_level, bailout):
    """Whether a child ray of weight w and depth `depth` is traced (max_trace_level, adc_bailout)."""
    if depth > max_level:
        return MAX_TRACE_LEVEL
    if w < bailout:
        return ADC_BAILOUT
    return TRACED


@njit(cache=True, error_model="numpy", inline="always")
def snell(d, N, inside, eta):
    """(mu, cos_i, k) at the surface: k < 0 is total internal reflection. N faces the incoming ray."""
    cos_i = min(1.0, -dot(d, N))            # |d·N| can exceed 1 by an ulp
    mu = eta if inside else 1.0 / eta       # leaving: eta/1; entering: 1/eta
    return mu, cos_i, 1.0 - mu * mu * (1.0 - cos_i * cos_i)


@njit(cache=True, error_model="numpy", inline="always")
def refract(d, N, inside, eta):
    """Snell at the surface: (direction, is_tir, mu, cos_i, k). N faces the incoming ray."""
    mu, cos_i, k = snell(d, N, inside, eta)
    if k < 0:                                # total internal reflection: the mirror direction
        return add(d, scale(N, 2.0 * cos_i)), True, mu, cos_i, k
    T = add(scale(d, mu), scale(N, mu * cos_i - math.sqrt(k)))
    # The lecture's formula is unit to rounding, except where mu·d and mu·cos_i·N cancel (a large mu, or
    # cos_t = sqrt(k) near the critical angle): renormalized only there, as normalize() costs 15 %
    # of the lecture scene's time
    if abs(dot(T, T) - 1.0) > UNIT_SLACK:
        T, _ = normalize(T)
    return T, False, mu, cos_i, k


@njit(cache=True, error_model="numpy", inline="always")
def push(stack, top, ray):
    """The ray onto the stack of rays waiting; the new top."""
    put3(stack, top, S_O, ray.o)
    put3(stack, top, S_D, ray.d)
    stack[top, S_W], stack[top, S_DEPTH], stack[top, S_KIND] = ray.w, ray.depth, ray.kind
    stack[top, S_PARENT], stack[top, S_BRANCH] = ray.parent, ray.branch
    return top + 1


@njit(cache=True, error_model="numpy", inline="always")
def transmitted(sc, ray, hit, row, at, me, precision):
    """The transmitted child at the hit: (verdict, the ray (kind -1 where not traced), Snell's
    eta, mu, cos_i, k for the recorder). at >= 0: the row pass spawned it already (row_children),
    at column `at` of generation 1: taken from there, not computed a second time."""
    d, w, depth, branch = ray.d, ray.w, ray.depth, ray.branch
    k, Q, Nn, inside = hit.k, hit.Q, hit.N, hit.inside
    spheres = sc.spheres
    kt, eta = spheres[k, KT], spheres[k, ETA]
    verdict = child_verdict(w * kt, depth + 1, sc.max_level, sc.bailout)
    o1, d1, kind, mu, cos_i, kk = Q, d, -1, 0.0, 0.0, 0.0
    if verdict == TRACED and at >= 0:
        mu, cos_i, kk = snell(d, Nn, inside, eta)
        o1, d1, kind = col3(row.org, 1, 0, at), col3(row.dirs, 1, 0, at), TIR if kk < 0 else REFRACTED
    elif verdict == TRACED or me >= 0:
        T, tir, mu, cos_i, kk = refract(d, Nn, inside, eta)
        if verdict == TRACED:                # a refracted ray crosses the surface
            o1 = offset_origin(Q, Nn, spheres[k, RADIUS], 1.0 if tir else -1.0, precision)
            d1, kind = T, TIR if tir else REFRACTED
    child = Ray(o1, d1, w * kt, depth + 1, kind, me, A_TRANSMITTED if branch < 0 else branch)
    return verdict, child, (eta, mu, cos_i, kk)


@njit(cache=True, error_model="numpy", inline="always")
def mirrored(sc, ray, hit, me, precision):
    """The mirror child at the hit, along d - 2(d·N)N: (verdict, the ray (kind -1 where not traced))."""
    d, w, depth, branch = ray.d, ray.w, ray.depth, ray.branch
    k, Q, Nn = hit.k, hit.Q, hit.N
    kr = sc.spheres[k, KR]
    verdict = child_verdict(w * kr, depth + 1, sc.max_level, sc.bailout)
    o1, d1, kind = Q, d, -1
    if verdict == TRACED:
        o1 = offset_origin(Q, Nn, sc.spheres[k, RADIUS], 1.0, precision)
        d1, kind = sub(d, scale(Nn, 2.0 * dot(d, Nn))), MIRROR
    return verdict, Ray(o1, d1, w * kr, depth + 1, kind, me, A_MIRROR if branch < 0 else branch)


@njit(cache=True, error_model="numpy", inline="always")
def children(sc, ray, hit, row, at, stack, top, rec, me, precision):
    """The hit's children: the first traced one (the transmitted one first) comes back to be
    taken in hand next, with the sphere it starts inside (-1: none); a second one waits on the
    stack. Returns (top, next ray (kind -1: none), within). Their verdicts go to rec[me] (me >= 0)."""
    k, inside = hit.k, hit.inside
    kt, kr = sc.spheres[k, KT], sc.spheres[k, KR]
    nxt = Ray(hit.Q, ray.d, 0.0, 0, -1, -1, -1)     # none
    if kt > 0:                    # transmission, or total internal reflection
        verdict, nxt, snell_numbers = transmitted(sc, ray, hit, row, at, me, precision)
        if me >= 0:
            eta, mu, cos_i, kk = snell_numbers
            rec[me, R_T_STOP], rec[me, R_ETA], rec[me, R_MU] = verdict, eta, mu
            rec[me, R_COS_I], rec[me, R_K] = cos_i, kk
    if kr > 0:                                   # mirror
        verdict, mirror = mirrored(sc, ray, hit, me, precision)
        if mirror.kind >= 0 and nxt.kind >= 0:   # the transmitted ray goes first
            top = push(stack, top, mirror)
        elif mirror.kind >= 0:
            nxt = mirror
        if me >= 0:
            rec[me, R_M_STOP] = verdict
    # a refracted ray crosses the surface; a reflected one stays on the side it came from
    within = k if nxt.kind >= 0 and (nxt.kind == REFRACTED) != inside else -1
    return top, nxt, within
