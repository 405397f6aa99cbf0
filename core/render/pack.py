"""The model packed once into the flat float64 arrays that the kernels read."""
import numpy as np

from rayscope.core.render.bands import bands as canvas_bands
from rayscope.core.render.bvh import build, bvh_nodes, no_bvh
from rayscope.core.render.light_buffer import LIGHT_BUFFER_SPHERES, light_buffer, no_buffer
from rayscope.core.render.kernels.layout import CX, LIGHT_W, RADIUS, SPHERE_W
from rayscope.core.render.kernels.records import PackedScene

__all__ = ["MAX_TRACE_LEVEL_CAP", "PackedScene", "pack", "packed"]

# The stack of pending rays is allocated per row with max_trace_level + 2 entries; a
# deeper tree than this could not finish anyway (POV-Ray caps the level at 256).
MAX_TRACE_LEVEL_CAP = 1000


def pack(scene, bvh=None):
    """The kernels' one scene argument (records.PackedScene). bvh: None uses the BVH from BVH_MIN_SPHERES spheres on; True or False forces it on or off."""
    spheres = getattr(scene.spheres, "packed", None)     # the reader's (fast_reader.Spheres)
    if spheres is not None:
        spheres = spheres.copy()          # the kernels' own: the scene's stays as it was read
    else:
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
    return packed(np.array(c.location, dtype=np.float64), float(c.screen_size), int(c.density),
                  spheres, nodes, lights, np.array(scene.Ia, dtype=np.float64),
                  np.array(scene.background, dtype=np.float64),
                  min(int(scene.max_trace_level), MAX_TRACE_LEVEL_CAP), float(scene.adc_bailout))


def packed(E, s, density, spheres, nodes, lights, Ia, bg, max_level, bailout):
    """The PackedScene of these arrays, with what the kernels derive from them: the canvas bands
    of the row pass, and in a scene of LIGHT_BUFFER_SPHERES or more (with a BVH), the lights'
    buffers for the shadow rays."""
    bands, band_spheres = canvas_bands(E, s, spheres)
    large = nodes.shape[0] and len(spheres) >= LIGHT_BUFFER_SPHERES
    buffer = light_buffer(spheres, lights) if large else no_buffer()
    return PackedScene(E, s, density, spheres, nodes, lights, Ia, bg, max_level, bailout, bands, band_spheres, *buffer)
