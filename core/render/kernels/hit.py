"""Which sphere a ray hits first, whether anything blocks a shadow ray, and the hit's
interaction record (pbrt's split: the cheap hit first, the full record only for the nearest)."""
import math

from numba import njit

from .bvh import ANY_HIT, bvh_walk, nearest_walk
from .intersect import sphere_roots
from .light_buffer import buffer_blocker
from .layout import CX, CY, CZ, FLOAT32, RADIUS
from .vec import add, dot, normalize, scale, sub

U64 = 2.0 ** -53
U32 = 2.0 ** -24
# Spawned rays start this many roundoffs (relative to the hit's magnitude) off the
# surface: far more than the error of the reprojected hit point and of c = f·f - r²
# (about 2u·r²), so a ray leaving the surface never sees it again (docs/accuracy.md).
OFFSET_ULPS = 64.0


@njit(cache=True, error_model="numpy", inline="always")
def center(spheres, k):
    return (spheres[k, CX], spheres[k, CY], spheres[k, CZ])


@njit(cache=True, error_model="numpy", inline="always")
def nearest_hit(spheres, nodes, o, d, method, precision):
    """(k, t) of the nearest hit with t > 0, or (-1, inf): through the BVH `nodes` where the
    scene has one, else over all spheres (the lowest k wins a tie either way)."""
    if nodes.shape[0] > 0:
        return nearest_walk(spheres, nodes, o, d, math.inf, -1, method, precision)
    best_k, best_t = -1, math.inf
    for k in range(spheres.shape[0]):
        t0, t1 = sphere_roots(o, d, center(spheres, k), spheres[k, RADIUS], method, precision)
        t = t0 if t0 > 0 else t1
        if 0 < t < best_t:
            best_k, best_t = k, t
    return best_k, best_t


@njit(cache=True, error_model="numpy", inline="always")
def occluder(sc, i, o, d, dist, method, precision):
    """The first sphere found that the shadow ray o + t·d to light i hits at 0 < t < dist, or -1:
    from the light's buffer where the scene has one, else through the BVH, else over all spheres."""
    spheres, nodes = sc.spheres, sc.nodes
    if sc.buffer_side > 0:
        return buffer_blocker(sc, i, o, d, dist, method, precision)
    if nodes.shape[0] > 0:
        return bvh_walk(spheres, nodes, o, d, dist, ANY_HIT, method, precision)[0]
    for k in range(spheres.shape[0]):
        t0, t1 = sphere_roots(o, d, center(spheres, k), spheres[k, RADIUS], method, precision)
        if (0 < t0 < dist) or (0 < t1 < dist):
            return k
    return -1


@njit(cache=True, error_model="numpy", inline="always")
def interaction(spheres, k, o, d, t):
    """The hit record: Q pushed back onto the sphere (o + t·d drifts off it by the error
    of t), the outward normal N0, the shading normal N facing the ray, and inside."""
    C = center(spheres, k)
    r = spheres[k, RADIUS]
    N0, _ = normalize(sub(add(o, scale(d, t)), C))
    Q = add(C, scale(N0, r))
    inside = dot(d, N0) >= 0
    N = scale(N0, -1.0) if inside else N0
    return Q, N0, N, inside


@njit(cache=True, error_model="numpy", inline="always")
def offset_origin(Q, N, r, side, precision):
    """Q moved off the surface along side·N by an error bound that scales with |Q| and r."""
    u = U32 if precision == FLOAT32 else U64
    delta = OFFSET_ULPS * u * (max(abs(Q[0]), abs(Q[1]), abs(Q[2])) + r)
    return add(Q, scale(N, side * delta))
