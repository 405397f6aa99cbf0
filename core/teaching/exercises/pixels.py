"""What the renderer computes at each pixel of an exercise scene: the primary ray, its nearest hit
(Q, N0, N), each light's L, N·L, R, R·V and whether it reaches Q, and for a transparent sphere
the refracted ray through it. These are the inputs a student's function is called with, and the
lecture's answers it is compared to.

Every number comes from the kernels' own functions (kernels/render.py primary_direction,
intersect.py sphere_roots, hit.py interaction and offset_origin, children.py refract, vec.py),
run as plain Python (core/render/inspect_now.uncompiled: the same source, no compile), one ray
at a time as the inspector traces it; tests/test_exercises.py holds the colors summed from these
facts to the numpy renderer's image.
"""
import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Optional

from rayscope.core.render.inspect_now import uncompiled
from rayscope.core.render.kernels.layout import FLOAT64, ROBUST
from rayscope.core.render.pack import pack
from rayscope.core.scene.examples import SCENES
from rayscope.core.scene.reader import read_file

Vec = tuple


def kernels():
    """The kernel modules the facts come from, uncompiled."""
    return {name: uncompiled(name) for name in ("render", "intersect", "hit", "children", "vec")}


@dataclass(frozen=True)
class LightAt:
    """Light i at a hit: L toward it, N·L, R = 2N(N·L) - L, R·V, S (no other sphere on the way)."""
    index: int
    P: Vec
    Ip: Vec
    L: Vec
    NdotL: float
    R: Vec
    RdotV: float
    S: int                  # 1: no other sphere blocks the way from Q to the light, 0: one does
    reaches: bool           # N·L > 0 and S: the light counts at Q (slide 28)


@dataclass(frozen=True)
class HitAt:
    sphere: int
    C: Vec
    r: float
    t: float
    Q: Vec
    N0: Vec                 # (Q - C)/r, outward
    N: Vec                  # facing the ray
    inside: bool
    V: Vec                  # -d


@dataclass(frozen=True)
class Crossing:
    """A ray through a transparent sphere: entering at the primary hit (mu = 1/eta), the refracted
    ray T from the middle of its chord, and its way out at the far side (mu = eta), or None where
    the entering ray is totally reflected."""
    mu_in: float
    T: Optional[Vec]        # None: total internal reflection on entering
    middle: Optional[Vec]   # the middle of the chord, T's origin for hit_sphere
    exit_d: Optional[Vec]
    exit_N: Optional[Vec]   # facing the ray (inward: -N0 at the exit)
    mu_out: Optional[float]
    T_out: Optional[Vec]    # None: total internal reflection on leaving


@dataclass(frozen=True)
class PixelFacts:
    i: int
    j: int
    E: Vec
    d: Vec
    hit: Optional[HitAt]
    lights: tuple           # LightAt per light, at the hit
    crossing: Optional[Crossing]


def scene_path(name):
    return SCENES / f"{name}.pov"


@lru_cache(maxsize=None)
def scene_of(name):
    return read_file(scene_path(name)).scene


def nearest(K, spheres, o, d):
    """(k, t) of the nearest hit at t > 0 (hit.py nearest_hit's loop), or (-1, inf)."""
    best_k, best_t = -1, math.inf
    for k, sp in enumerate(spheres):
        t0, t1 = K["intersect"].sphere_roots(o, d, sp.center, sp.radius, ROBUST, FLOAT64)
        t = t0 if t0 > 0 else t1
        if 0 < t < best_t:
            best_k, best_t = k, t
    return best_k, best_t


def floats(v):
    return tuple(float(c) for c in v)


def hit_at(K, packed, spheres, k, o, d, t):
    Q, N0, N, inside = K["hit"].interaction(packed.spheres, k, o, d, t)
    sp = spheres[k]
    return HitAt(sphere=k, C=floats(sp.center), r=float(sp.radius), t=float(t), Q=floats(Q), N0=floats(N0),
                 N=floats(N), inside=bool(inside), V=floats(K["vec"].scale(d, -1.0)))


def blocked_by_other(K, spheres, k, Q, N, P):
    """Whether a sphere other than k meets the shadow ray from Q (offset along N, as the renderer
    starts it) to the light at P, before the light."""
    v = K["vec"]
    origin = K["hit"].offset_origin(Q, N, spheres[k].radius, 1.0, FLOAT64)
    Ls, dist = v.normalize(v.sub(P, origin))
    for m, sp in enumerate(spheres):
        if m == k:
            continue
        t0, t1 = K["intersect"].sphere_roots(origin, Ls, sp.center, sp.radius, ROBUST, FLOAT64)
        if (0 < t0 < dist) or (0 < t1 < dist):
            return True
    return False


def light_at(K, scene, h, index):
    v, light = K["vec"], scene.lights[index]
    L, dist = v.normalize(v.sub(light.P, h.Q))
    NdotL = v.dot(h.N, L)
    R = v.sub(v.scale(h.N, 2.0 * NdotL), L)            # R = 2N(N·L) - L, as shading.py computes it
    S = 0 if blocked_by_other(K, scene.spheres, h.sphere, h.Q, h.N, light.P) else 1
    return LightAt(index=index, P=floats(light.P), Ip=floats(light.Ip), L=floats(L), NdotL=float(NdotL),
                   R=floats(R), RdotV=float(v.dot(R, h.V)), S=S, reaches=bool(dist > 0 and NdotL > 0 and S))


def crossing(K, packed, spheres, h, d):
    """The refracted ray through the transparent sphere of hit h (children.py refract)."""
    eta = spheres[h.sphere].finish.eta
    T, tir, mu, _, _ = K["children"].refract(d, h.N, h.inside, eta)
    if tir:
        return Crossing(float(mu), None, None, None, None, None, None)
    T = floats(T)
    o = K["hit"].offset_origin(h.Q, h.N, h.r, -1.0, FLOAT64)
    t0, t1 = K["intersect"].sphere_roots(o, T, h.C, h.r, ROBUST, FLOAT64)
    chord = t0 if t0 > 0 else t1
    v = K["vec"]
    middle = floats(v.add(o, v.scale(T, chord / 2.0)))
    out = hit_at(K, packed, spheres, h.sphere, floats(o), T, chord)
    T_out, tir_out, mu_out, _, _ = K["children"].refract(T, out.N, out.inside, eta)
    return Crossing(float(mu), T, middle, T, out.N, float(mu_out), None if tir_out else floats(T_out))


def pixel_facts(K, scene, packed, i, j):
    c = scene.camera
    E = floats(c.location)
    d = floats(K["render"].primary_direction(E, float(c.screen_size), int(c.density), i, j, 1, 0, 0))
    k, t = nearest(K, scene.spheres, E, d)
    if k < 0:
        return PixelFacts(i, j, E, d, None, (), None)
    h = hit_at(K, packed, scene.spheres, k, E, d, t)
    lights = tuple(light_at(K, scene, h, m) for m in range(len(scene.lights)))
    cross = crossing(K, packed, scene.spheres, h, d) if scene.spheres[k].finish.kt > 0 else None
    return PixelFacts(i, j, E, d, h, lights, cross)


@lru_cache(maxsize=None)
def facts(name):
    """The PixelFacts of every pixel of the exercise scene `name`, row by row."""
    scene, K = scene_of(name), kernels()
    packed = pack(scene, bvh=False)
    n = scene.camera.density
    return tuple(pixel_facts(K, scene, packed, i, j) for j in range(n) for i in range(n))
