"""The model packed once into the flat float64 arrays that the kernels read."""
from typing import NamedTuple

import numpy as np

from rayscope.core.render.bvh import build, bvh_nodes, no_bvh
from rayscope.core.render.kernels.layout import CX, LIGHT_W, RADIUS, SPHERE_W

# The stack of pending rays is allocated per row with max_trace_level + 2 entries; a
# deeper tree than this could not finish anyway (POV-Ray caps the level at 256).
MAX_TRACE_LEVEL_CAP = 1000


class PackedScene(NamedTuple):
    """E (3,), s, density, spheres (n, SPHERE_W), nodes (BVH nodes, NODE_W columns; none
    below BVH_MIN_SPHERES), lights (m, LIGHT_W), Ia (3,), bg (3,), max_level, bailout:
    the kernels' scene arguments, in their order."""
    E: np.ndarray
    s: float
    density: int
    spheres: np.ndarray
    nodes: np.ndarray
    lights: np.ndarray
    Ia: np.ndarray
    bg: np.ndarray
    max_level: int
    bailout: float


def pack(scene, bvh=None):
    """bvh: None uses the BVH from BVH_MIN_SPHERES spheres on; True or False forces it on or off."""
    spheres = np.zeros((len(scene.spheres), SPHERE_W))
    for k, sp in enumerate(scene.spheres):
        f = sp.finish
        spheres[k] = (*sp.center, sp.radius, *sp.O, f.ka, f.kd, f.ks, f.n, f.kt, f.eta, f.kr)
    lights = np.zeros((len(scene.lights), LIGHT_W))
    for i, light in enumerate(scene.lights):
        lights[i] = (*light.P, *light.Ip)
    if bvh is None:
        nodes = bvh_nodes(spheres)
    else:
        nodes = build(spheres[:, CX:CX + 3], spheres[:, RADIUS]) if bvh and len(spheres) else no_bvh()
    c = scene.camera
    return PackedScene(np.array(c.location, dtype=np.float64), float(c.screen_size), int(c.density),
                       spheres, nodes, lights, np.array(scene.Ia, dtype=np.float64),
                       np.array(scene.background, dtype=np.float64),
                       min(int(scene.max_trace_level), MAX_TRACE_LEVEL_CAP), float(scene.adc_bailout))
