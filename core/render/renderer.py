"""Render a scene (or a part of it) with the numba kernels: the Python side validates and
prepares, the kernels only compute."""
import threading
import time
from dataclasses import dataclass

import numba
import numpy as np

from rayscope.core.errors import RayscopeError
from rayscope.core.numba_loads import quick_loads
from rayscope.core.render.kernels import layout
from rayscope.core.render.kernels.render import render_rows
from rayscope.core.render.limits import check_image_fits
from rayscope.core.render.pack import pack

quick_loads()              # the kernels loaded from numba's cache without its registries' refresh

METHODS = {"robust": layout.ROBUST, "naive": layout.NAIVE}
PRECISIONS = {"float64": layout.FLOAT64, "float32": layout.FLOAT32}
REFERENCE = ("robust", "float64")      # the default method, and the one every other is measured against


@dataclass
class Render:
    image: np.ndarray     # uint8, density x density x 3, row 0 at the top
    rays: int             # primary, shadow and secondary rays cast
    seconds: float        # kernel time


def options(method, precision):
    """The kernels' codes for a method and a precision named by the user; the one check of the names
    on every path to the kernels (render_part's callers in the window pass them unchecked)."""
    if method not in METHODS:
        raise RayscopeError(f"unknown method {method!r} (choose {' or '.join(METHODS)})")
    if precision not in PRECISIONS:
        raise RayscopeError(f"unknown precision {precision!r} (choose {' or '.join(PRECISIONS)})")
    return METHODS[method], PRECISIONS[precision]


def check_aa(aa):
    """At the edge (the command line, the sweep): the kernels take aa as it comes."""
    if not 1 <= aa <= 16:
        raise RayscopeError(f"antialiasing must be from 1 to 16 samples per axis, found {aa}")


# One parallel kernel launch at a time: numba's workqueue threading layer (the one left when
# neither TBB nor OpenMP is installed) aborts on launches from two threads at once, and the window
# has two (the render thread and the speed chart's measurements).
KERNEL_LOCK = threading.Lock()
NEVER = np.zeros(1, np.int64)          # a stop flag that nobody sets


def render_part(packed, out, j0, j1, step=1, aa=1, method="robust", precision="float64", rays_per_row=None,
                stop=None):
    """Render rows j0..j1 of `out` at one pixel per step x step block; return the rays cast.
    stop: an int64 array of one; rows not yet begun are skipped once another thread sets it to 1."""
    m, p = options(method, precision)
    if rays_per_row is None:
        rays_per_row = np.zeros(packed.density, dtype=np.int64)
    rays_per_row[j0:j1] = 0
    with KERNEL_LOCK:
        render_rows(packed, m, p, aa, j0, j1, step, out, rays_per_row, NEVER if stop is None else stop,
                    numba.get_num_threads())
    return int(rays_per_row[j0:j1].sum())


def tiny_scene():
    """One pixel, one sphere, one light: what a kernel is compiled (or loaded) on."""
    from rayscope.core.scene.model import Camera, Light, Scene, Sphere
    return Scene(Camera(density=1), lights=(Light((0.0, 10.0, 10.0), (1.0, 1.0, 1.0)),),
                 spheres=(Sphere((0.0, 0.0, 0.0), 1.0),))


def warm_up(method="robust", precision="float64"):
    """Compile (or load from the cache) the render kernel on a one-pixel image."""
    render_part(pack(tiny_scene()), np.zeros((1, 1, 3), np.uint8), 0, 1, 1, 1, method, precision)


def render(scene, aa=1, method="robust", precision="float64", bvh=None):
    """The whole image of `scene` at its camera's density. aa as its callers checked it (check_aa:
    the command line and the sweep do); method and precision are checked by render_part. bvh: see
    pack()."""
    check_image_fits(scene.camera.density)
    return render_packed(pack(scene, bvh), aa, method, precision)


def render_packed(packed, aa=1, method="robust", precision="float64"):
    """render() of a scene already packed, its image's memory checked (`rayscope render` packs
    once for the estimate and the render)."""
    density = packed.density
    image = np.zeros((density, density, 3), dtype=np.uint8)
    start = time.perf_counter()
    rays = render_part(packed, image, 0, density, 1, aa, method, precision)
    return Render(image, rays, time.perf_counter() - start)
