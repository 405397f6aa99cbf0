"""An exercise scene rendered with a student's functions in place of the lecture's: a ray tracer
made of the nine exercises (SPEC sections 2-4), each the student's where given, else the
lecture's. With none given it draws the numpy renderer's image (tests/test_exercises.py), so
that "theirs" differs from "the lecture's" only where a student's function does.

Where the student's local() is not given, the local color is summed from ambient, diffuse,
specular and reflect (the student's where given), so that each of those shows in the picture too.
A pixel at which a student's function raises or returns what cannot be used is ERROR.
"""
import math

import numpy as np

from rayscope.core.render.kernels.layout import FLOAT64
from rayscope.core.teaching.exercises.pixels import kernels, scene_of
from rayscope.core.teaching.exercises.reference import LECTURE

ERROR = (255, 0, 255)


class Tracer:
    def __init__(self, scene, fns):
        self.scene, self.f, self.given = scene, {**LECTURE, **fns}, set(fns)
        K = kernels()
        self.v, self.offset = K["vec"], K["hit"].offset_origin

    def nearest(self, o, d):
        best_k, best_t = -1, math.inf
        for k, sp in enumerate(self.scene.spheres):
            t = self.f["hit_sphere"](o, d, tuple(sp.center), float(sp.radius))
            if t is not None and 0 < t < best_t:
                best_k, best_t = k, float(t)
        return best_k, best_t

    def reaches(self, k, Q, N, P, inside):
        """S: no other sphere meets the shadow ray from Q (offset along N) before the light; from
        inside a sphere, a light outside it is hidden by the sphere itself (shading.py)."""
        v, sp = self.v, self.scene.spheres[k]
        if inside and v.dot(v.sub(P, sp.center), v.sub(P, sp.center)) > sp.radius * sp.radius:
            return 0
        o = self.offset(Q, N, self.scene.spheres[k].radius, 1.0, FLOAT64)
        Ls, dist = v.normalize(v.sub(P, o))
        for m, sp in enumerate(self.scene.spheres):
            if m != k:
                t = self.f["hit_sphere"](o, Ls, tuple(sp.center), float(sp.radius))
                if t is not None and 0 < t < dist:
                    return 0
        return 1

    def local(self, sp, N, V, lights):
        f, fin, O, Ia = self.f, sp.finish, tuple(sp.O), tuple(self.scene.Ia)
        if "local" in self.given:
            return f["local"](fin.ka, fin.kd, fin.ks, fin.n, O, Ia, N, V, lights)
        color = list(f["ambient"](fin.ka, Ia, O))
        for Ip, L, S in lights:
            if S and self.v.dot(N, L) > 0:
                R = tuple(f["reflect"](N, L))
                dif, spec = f["diffuse"](fin.kd, Ip, O, N, L), f["specular"](fin.ks, Ip, O, R, V, fin.n)
                for c in range(3):
                    color[c] += dif[c] + spec[c]
        return color

    def trace(self, o, d, w, depth):
        """The color seen along o + t·d (depth from 1, weight w for adc_bailout)."""
        v, sc = self.v, self.scene
        k, t = self.nearest(o, d)
        if k < 0:
            return tuple(sc.background)
        sp = sc.spheres[k]
        C, r = tuple(sp.center), float(sp.radius)
        N0 = tuple(self.f["normal"](v.add(o, v.scale(d, t)), C, r))
        Q = v.add(C, v.scale(N0, r))                     # pushed onto the sphere, as interaction() does
        inside = v.dot(d, N0) >= 0
        N = v.scale(N0, -1.0) if inside else N0
        V = v.scale(d, -1.0)
        lights = []
        for light in sc.lights:
            L, _ = v.normalize(v.sub(light.P, Q))
            lights.append((tuple(light.Ip), L, self.reaches(k, Q, N, tuple(light.P), inside)))
        color = [float(c) for c in self.local(sp, N, V, tuple(lights))]
        fin = sp.finish
        if fin.kt > 0 and w * fin.kt >= sc.adc_bailout and depth + 1 <= sc.max_trace_level:
            mu = fin.eta if inside else 1.0 / fin.eta
            T = self.f["refract"](d, N, mu)
            if T is None:                                # total internal reflection: the mirror direction
                cos_i = min(1.0, -v.dot(d, N))
                T, side = v.add(d, v.scale(N, 2.0 * cos_i)), 1.0
            else:
                T, side = tuple(T), -1.0
            seen = self.trace(self.offset(Q, N, r, side, FLOAT64), T, w * fin.kt, depth + 1)
            color = [color[c] + fin.kt * seen[c] for c in range(3)]
        if fin.kr > 0 and w * fin.kr >= sc.adc_bailout and depth + 1 <= sc.max_trace_level:
            M = v.sub(d, v.scale(N, 2.0 * v.dot(d, N)))
            seen = self.trace(self.offset(Q, N, r, 1.0, FLOAT64), M, w * fin.kr, depth + 1)
            color = [color[c] + fin.kr * seen[c] for c in range(3)]
        return color

    def pixel(self, i, j):
        c = self.scene.camera
        E, v = tuple(c.location), self.v
        x, y = self.f["canvas_point"](i, j, float(c.screen_size), int(c.density))
        d, _ = v.normalize((x - E[0], y - E[1], -E[2]))
        return self.trace(E, d, 1.0, 1)


def to_8bit(c):
    return int(math.floor(255.0 * min(1.0, max(0.0, c)) + 0.5))


def render_with(scene_name, fns):
    """uint8 (n, n, 3): the exercise scene drawn with the functions `fns` ({name: function}) in
    place of the lecture's; a pixel where one of them fails is ERROR."""
    scene = scene_of(scene_name)
    tracer = Tracer(scene, fns)
    n = scene.camera.density
    image = np.zeros((n, n, 3), np.uint8)
    for j in range(n):
        for i in range(n):
            try:
                color = tracer.pixel(i, j)
                image[j, i] = [to_8bit(float(c)) for c in color]
            except Exception:                            # the student's code: the pixel shows it
                image[j, i] = ERROR
    return image
