"""The arbitrary-precision oracle (mpmath) for the accuracy tests and charts.

Every function takes the *same rounded inputs* as the kernels (Python floats, or float32
values already rounded by the caller) and computes with them exactly enough (DPS decimal
digits, default 60) that its answer is the true one for those inputs. That keeps the two
errors apart that docs/accuracy.md talks about: the algorithm's (kernel against the
oracle on the same inputs) and the representation's (inputs rounded at all).

    roots(o, d, C, r)            -> (t0, t1) or None: exact roots of |o + t·d - C|² = r²
    nearest(o, d, C, r)          -> the smallest t > 0, or None
    ambiguity(o, d, C, r)        -> (r² - l²)/r², how far inside the tangent band a ray is
    hit_point / normal           -> Q = o + t·d and N0 = (Q - C)/r
    refract(d, N, inside, eta)   -> (direction, tir, k): docs/scene-language.md, section 5
    shade_pixel(scene, i, j)     -> one sample's unclamped colour, the lighting model in full

No offsets in the oracle: a secondary ray that leaves sphere k from its surface is known
analytically (outward: it cannot see k again, sphere k being convex; inward: it meets k at the
chord t = -2·r·(d·N0)/(d·d)), so the oracle needs no self-intersection strategy at all.
"""
import math

import mpmath
from mpmath import mp, mpf

DPS = 60


def _m(x):
    return mpf(float(x)) if not isinstance(x, mpf) else x


def vec(v):
    return tuple(_m(x) for x in v)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def norm(a):
    return mpmath.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    if n == 0:
        return (mpf(0), mpf(0), mpf(0)), n
    return scale(a, 1 / n), n


class workprec:
    """`with workprec():` raises mpmath's precision to DPS digits for the block."""

    def __init__(self, dps=DPS):
        self.dps = dps

    def __enter__(self):
        self.saved = mp.dps
        mp.dps = self.dps

    def __exit__(self, *exc):
        mp.dps = self.saved


def roots(o, d, C, r):
    """Exact roots t0 <= t1 of |o + t·d - C|² = r² for the given (rounded) o, d, C, r,
    with a = d·d taken as it is (d need not be exactly unit); None on a miss."""
    with workprec():
        o, d, C, r = vec(o), vec(d), vec(C), _m(r)
        f = sub(o, C)
        a = dot(d, d)
        b = dot(f, d)
        c = dot(f, f) - r * r
        disc = b * b - a * c
        if disc < 0:
            return None
        s = mpmath.sqrt(disc)
        return ((-b - s) / a, (-b + s) / a)


def nearest(o, d, C, r):
    """The smallest root t > 0, or None."""
    with workprec():
        rt = roots(o, d, C, r)
        if rt is None:
            return None
        for t in rt:
            if t > 0:
                return t
        return None


def ambiguity(o, d, C, r):
    """(r² - l²)/r² with l the line's distance from C: 1 through the centre, 0 tangent,
    negative on a miss. Rays with |value| below the band are near-tangent; either answer is right."""
    with workprec():
        o, d, C, r = vec(o), vec(d), vec(C), _m(r)
        f = sub(o, C)
        a = dot(d, d)
        b = dot(f, d)
        l2 = dot(f, f) - b * b / a
        return (r * r - l2) / (r * r)


def hit_point(o, d, t):
    with workprec():
        return add(vec(o), scale(vec(d), _m(t)))


def normal(Q, C, r):
    with workprec():
        return scale(sub(vec(Q), vec(C)), 1 / _m(r))


def surface_residual(Q, C, r):
    """| |Q - C| - r |: how far the point Q lies off the sphere."""
    with workprec():
        return abs(norm(sub(vec(Q), vec(C))) - _m(r))


def refract(d, N, inside, eta):
    """Refraction as docs/scene-language.md (section 5) states it, N facing the incoming ray.
    Returns (direction (unit), tir, k)."""
    with workprec():
        d, N = unit(vec(d))[0], unit(vec(N))[0]
        eta = _m(eta)
        cos_i = -dot(d, N)
        mu = eta if inside else 1 / eta
        k = 1 - mu * mu * (1 - cos_i * cos_i)
        if k < 0:
            return add(d, scale(N, 2 * cos_i)), True, k
        T = add(scale(d, mu), scale(N, mu * cos_i - mpmath.sqrt(k)))
        return unit(T)[0], False, k


# ---------------------------------------------------------------------------------------
# One whole sample, the lighting model of docs/scene-language.md (section 5) to the letter.

def _first_hit(spheres, o, d, own=None, own_N0=None):
    """(k, t) of the nearest hit with t > 0. `own` is the sphere the ray leaves from its
    surface (own_N0 the outward normal there): it is met again only going inward, at the chord."""
    best_k, best_t = -1, None
    for k, (C, r) in enumerate(spheres):
        if k == own:
            dn = dot(d, own_N0)
            if dn >= 0:
                continue
            t = -2 * r * dn / dot(d, d)
        else:
            rt = roots(o, d, C, r)
            if rt is None:
                continue
            t = rt[0] if rt[0] > 0 else rt[1]
            if not t > 0:
                continue
        if best_t is None or t < best_t:
            best_k, best_t = k, t
    return best_k, best_t


def _geometry(scene):
    return [(vec(s.center), _m(s.radius)) for s in scene.spheres]


def trace(scene, o, d, depth=1, w=1, own=None, own_N0=None, geo=None):
    """The unclamped colour (3 mpf) seen along o + t·d, recursively (docs/scene-language.md, section 5)."""
    with workprec():
        geo = geo if geo is not None else _geometry(scene)
        o, d = vec(o), unit(vec(d))[0]
        k, t = _first_hit(geo, o, d, own, own_N0)
        if k < 0:
            return vec(scene.background)
        sp = scene.spheres[k]
        C, r = geo[k]
        fin = sp.finish
        Q = add(o, scale(d, t))
        N0 = scale(sub(Q, C), 1 / r)
        inside = dot(d, N0) >= 0
        N = scale(N0, -1) if inside else N0
        V = scale(d, -1)
        O = vec(sp.O)
        ka, kd, ks, n, kt, eta, kr = (_m(x) for x in (fin.ka, fin.kd, fin.ks, fin.n, fin.kt, fin.eta, fin.kr))
        I = [ka * _m(scene.Ia[c]) * O[c] for c in range(3)]
        if kd != 0 or ks != 0:
            for light in scene.lights:
                P, Ip = vec(light.P), vec(light.Ip)
                L, dist = unit(sub(P, Q))
                if dist == 0:
                    continue
                NL = dot(N, L)
                if NL <= 0:
                    continue
                kb, tb = _first_hit(geo, Q, L, k, N0)
                if kb >= 0 and tb < dist:
                    continue
                R = sub(scale(N, 2 * NL), L)
                RV = dot(R, V)
                phong = mpmath.power(RV, n) if RV > 0 else mpf(0)
                for c in range(3):
                    I[c] += kd * Ip[c] * O[c] * NL + ks * Ip[c] * O[c] * phong
        max_level = scene.max_trace_level
        bail = _m(scene.adc_bailout)
        if kt > 0 and depth + 1 <= max_level and w * kt >= bail:
            T, tir, _ = refract(d, N, inside, eta)
            Tc = trace(scene, Q, T, depth + 1, w * kt, k, N0, geo)
            for c in range(3):
                I[c] += kt * Tc[c]
        if kr > 0 and depth + 1 <= max_level and w * kr >= bail:
            M = sub(d, scale(N, 2 * dot(d, N)))
            Mc = trace(scene, Q, M, depth + 1, w * kr, k, N0, geo)
            for c in range(3):
                I[c] += kr * Mc[c]
        return tuple(I)


def primary_direction(scene, i, j, aa=1, p=0, q=0):
    """The kernel's own float64 primary direction for sample (p, q) of pixel (i, j):
    the oracle is fed the same rounded ray as the renderer."""
    E = scene.camera.location
    s = float(scene.camera.screen_size)
    density = scene.camera.density
    x = -s / 2 + (i + (p + 0.5) / aa) * s / density
    y = s / 2 - (j + (q + 0.5) / aa) * s / density
    v = (x - E[0], y - E[1], -E[2])
    inv = 1.0 / math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])   # as vec.normalize
    return (v[0] * inv, v[1] * inv, v[2] * inv)


def shade_pixel(scene, i, j):
    """One centre sample of pixel (i, j): (unclamped colour as floats, 8-bit colour)."""
    with workprec():
        d = primary_direction(scene, i, j)
        I = trace(scene, scene.camera.location, d)
        un = tuple(float(x) for x in I)
        rgb8 = tuple(int(math.floor(255.0 * min(1.0, max(0.0, x)) + 0.5)) for x in un)
        return un, rgb8
