"""An independent, slow float64 Whitted ray tracer written from SPEC section 3 in plain Python:
recursive, its own intersection by closest approach, no offsets, calling no kernel. The
tests hold the numba renderer to it (at least 99.9 % of pixels within 1/255)."""
import math

import numpy as np


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _unit(a):
    m = max(abs(a[0]), abs(a[1]), abs(a[2]))
    if m == 0:
        return (0.0, 0.0, 0.0), 0.0
    b = (a[0] / m, a[1] / m, a[2] / m)
    n = math.sqrt(_dot(b, b))
    return (b[0] / n, b[1] / n, b[2] / n), n * m


def _sphere_t(o, d, C, r):
    """Nearest t > 0 by closest approach: t_ca along the ray, half-chord from the distance
    of closest approach (computed as a vector, not as |f|² - t_ca²), near root as c/(far root)."""
    f = (o[0] - C[0], o[1] - C[1], o[2] - C[2])
    t_ca = -_dot(f, d)
    p = (f[0] + t_ca * d[0], f[1] + t_ca * d[1], f[2] + t_ca * d[2])
    h2 = r * r - _dot(p, p)
    if h2 < 0:
        return None
    h = math.sqrt(h2)
    c = _dot(f, f) - r * r
    far = t_ca + h if t_ca >= 0 else t_ca - h
    if far == 0:
        return None
    near = c / far
    lo, hi = min(near, far), max(near, far)
    if lo > 0:
        return lo
    if hi > 0:
        return hi
    return None


class Reference:
    """A slow, independent float64 Whitted tracer. Self-intersection is avoided with no offset
    at all: a ray leaving sphere k from its surface skips k going outward (a sphere is convex)
    and meets it at the chord -2r(d·N0) going inward."""

    def __init__(self, scene):
        self.s = scene
        self.sph = [(tuple(map(float, sp.center)), float(sp.radius), sp) for sp in scene.spheres]

    def first(self, o, d, own=None, N0=None):
        best, bt = None, math.inf
        for k, (C, r, _sp) in enumerate(self.sph):
            if k == own:
                dn = _dot(d, N0)
                if dn >= 0:
                    continue
                t = -2.0 * r * dn
            else:
                t = _sphere_t(o, d, C, r)
                if t is None:
                    continue
            if t < bt:
                best, bt = k, t
        return best, bt

    def trace(self, o, d, depth=1, w=1.0, own=None, N0own=None):
        s = self.s
        k, t = self.first(o, d, own, N0own)
        if k is None:
            return list(s.background)
        C, r, sp = self.sph[k]
        f = sp.finish
        Q = (o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2])
        N0, _ = _unit((Q[0] - C[0], Q[1] - C[1], Q[2] - C[2]))
        inside = _dot(d, N0) >= 0
        N = (-N0[0], -N0[1], -N0[2]) if inside else N0
        V = (-d[0], -d[1], -d[2])
        I = [f.ka * s.Ia[c] * sp.O[c] for c in range(3)]
        if f.kd != 0 or f.ks != 0:
            for light in s.lights:
                L, dist = _unit((light.P[0] - Q[0], light.P[1] - Q[1], light.P[2] - Q[2]))
                NL = _dot(N, L)
                if dist == 0 or NL <= 0:
                    continue
                kb, tb = self.first(Q, L, k, N0)
                if kb is not None and tb < dist:
                    continue
                R = (2 * NL * N[0] - L[0], 2 * NL * N[1] - L[1], 2 * NL * N[2] - L[2])
                RV = min(1.0, _dot(R, V))
                ph = RV ** f.n if RV > 0 else 0.0
                for c in range(3):
                    I[c] += f.kd * light.Ip[c] * sp.O[c] * NL + f.ks * light.Ip[c] * sp.O[c] * ph
        if f.kt > 0 and depth + 1 <= s.max_trace_level and w * f.kt >= s.adc_bailout:
            cos_i = min(1.0, -_dot(d, N))
            mu = f.eta if inside else 1.0 / f.eta
            kk = 1.0 - mu * mu * (1.0 - cos_i * cos_i)
            if kk < 0:
                T = (d[0] + 2 * cos_i * N[0], d[1] + 2 * cos_i * N[1], d[2] + 2 * cos_i * N[2])
            else:
                g = mu * cos_i - math.sqrt(kk)
                T, _ = _unit((mu * d[0] + g * N[0], mu * d[1] + g * N[1], mu * d[2] + g * N[2]))
            Tc = self.trace(Q, T, depth + 1, w * f.kt, k, N0)
            for c in range(3):
                I[c] += f.kt * Tc[c]
        if f.kr > 0 and depth + 1 <= s.max_trace_level and w * f.kr >= s.adc_bailout:
            dn = 2 * _dot(d, N)
            M = (d[0] - dn * N[0], d[1] - dn * N[1], d[2] - dn * N[2])
            Mc = self.trace(Q, M, depth + 1, w * f.kr, k, N0)
            for c in range(3):
                I[c] += f.kr * Mc[c]
        return I

    def image(self):
        cam = self.s.camera
        n, sz, E = cam.density, float(cam.screen_size), tuple(map(float, cam.location))
        out = np.zeros((n, n, 3), np.uint8)
        for j in range(n):
            for i in range(n):
                P = (-sz / 2 + (i + 0.5) * sz / n, sz / 2 - (j + 0.5) * sz / n, 0.0)
                d, _ = _unit((P[0] - E[0], P[1] - E[1], P[2] - E[2]))
                I = self.trace(E, d)
                for c in range(3):
                    out[j, i, c] = math.floor(255.0 * min(1.0, max(0.0, I[c])) + 0.5)
        return out
