"""A slider on shading alone, shown without tracing a ray.

ka, kd, ks, n, the objects' and the lights' colors, Ia and the background change the sums of
the lighting formula, not its rays: every hit, N, L, R, V and shadow stays as it was. kt and kr
change only the weights of the rays they spawn, as long as no child's verdict changes (a weight
crossing adc_bailout, a factor becoming or leaving 0: the kernel checks). While such a slider
is dragged, the window records the rays of the scene once (at the slider's press, or with the
first edit's full image; traced with the inspector's recorder) and from then on shades the
record again for each edit (kernels/relight.py), in a few milliseconds where the render takes
tens; the image is the render's, bit for bit. Any other edit (a position, eta, the camera, a sphere more) renders as
usual and drops the record.
"""
import time

import numpy as np

from rayscope.core.render.kernels.layout import IR, KA, KD, KR, KS, KT, LIGHT_W, N, OR, SPHERE_W
from rayscope.core.render.kernels.relight import OVERFLOW, kept, record_rows, shade_rows
from rayscope.core.render.renderer import KERNEL_LOCK, options

RAYS_PER_PIXEL = 8        # a pixel's tree is recorded up to this many rays (the lecture's has 3)
MAX_BYTES = 64 << 20      # the largest record kept: the window's classroom sizes (300 x 300: 20 MB)
SPHERE_SHADING = np.zeros(SPHERE_W, bool)
SPHERE_SHADING[[OR, OR + 1, OR + 2, KA, KD, KS, N, KT, KR]] = True
LIGHT_SHADING = np.zeros(LIGHT_W, bool)
LIGHT_SHADING[[IR, IR + 1, IR + 2]] = True


def shading_only(a, b):
    """Whether packed scenes a and b cast the same rays, but for their weights: they differ at
    most in what SPHERE_SHADING and LIGHT_SHADING name, Ia and the background; a sphere with
    kd = ks = 0 in one (no shadow rays cast from it) has them in the other, and one with kt or kr
    0 (no such child) has it 0 in the other. (Whether a weight crosses adc_bailout, only the
    record tells: shade_rows checks.)"""
    if (a.density, a.s, a.max_level, a.bailout) != (b.density, b.s, b.max_level, b.bailout) \
            or a.spheres.shape != b.spheres.shape or a.lights.shape != b.lights.shape \
            or not np.array_equal(a.E, b.E) or not np.array_equal(a.nodes, b.nodes):
        return False
    unlit = lambda p: (p.spheres[:, KD] == 0) & (p.spheres[:, KS] == 0)
    spawns = lambda p: p.spheres[:, [KT, KR]] > 0
    return np.array_equal(a.spheres[:, ~SPHERE_SHADING], b.spheres[:, ~SPHERE_SHADING]) \
        and np.array_equal(a.lights[:, ~LIGHT_SHADING], b.lights[:, ~LIGHT_SHADING]) \
        and np.array_equal(unlit(a), unlit(b)) and np.array_equal(spawns(a), spawns(b))


def record_bytes(packed):
    return packed.density ** 2 * RAYS_PER_PIXEL * (4 + 4 + 16 * packed.lights.shape[0])


class Relight:
    """The record of the scene last recorded, and the scene last asked for (the window's worker
    thread holds one)."""

    def __init__(self):
        self._record = None        # (packed, method, node_k, node_tree, reach)
        self._last = None          # (packed, method) of the last full image asked for
        self._refused = None       # (packed, method) whose trees did not fit the record
        self.record_seconds = None  # how long the last record took (for app/bench_gui.py)

    def full_image(self, packed, out, record=True, method=("robust", "float64")):
        """The full image (one sample a pixel) of `packed` into `out`, shaded from the record where
        its rays are this scene's; else, with `record` (a slider being dragged), traced and
        recorded when it differs from the last scene asked for in shading only. Returns the
        rays cast (0: shaded from the record), or None where neither applies: render as usual."""
        last, self._last = self._last, (packed, method)
        held = self._record
        if self._same_rays(held, packed, method):
            changed = np.zeros(packed.density, np.int64)
            with KERNEL_LOCK:
                shade_rows(packed, *held[2:5], 0, packed.density, out, changed)
            if not changed.any():
                return 0
            last = None             # a weight crossed adc_bailout: traced, and recorded at the next edit
        self._record = None
        if not (record and self._same_rays(last, packed, method)):
            return None
        return self._recorded(packed, out, method)

    def record_ahead(self, packed, method=("robust", "float64")):
        """Record packed's rays now, unless the record held serves it already: a slider on shading
        was pressed, and its first move comes next."""
        if not self._same_rays(self._record, packed, method):
            d = packed.density
            self._recorded(packed, np.empty((d, d, 3), np.uint8), method)

    def _recorded(self, packed, out, method):
        """packed's full image into out, traced and its rays recorded: the rays cast, or None where
        the record would not fit (no image then)."""
        if record_bytes(packed) > MAX_BYTES or self._same_rays(self._refused, packed, method):
            return None
        d = packed.density
        node_k = np.empty((d, d, RAYS_PER_PIXEL), np.int32)
        node_tree = np.empty((d, d, RAYS_PER_PIXEL, 4), np.int8)
        reach = np.empty((d, d, RAYS_PER_PIXEL, packed.lights.shape[0], 2))
        rays_per_row = np.zeros(d, np.int64)
        t0 = time.perf_counter()
        with KERNEL_LOCK:
            record_rows(packed, *options(*method), 0, d, node_k, node_tree, reach, out, rays_per_row)
        if (rays_per_row == OVERFLOW).any():
            self._refused = (packed, method)
            return None
        rays = int(rays_per_row.sum())
        self._record = (packed, method, *kept(node_k, node_tree, reach))
        self.record_seconds = time.perf_counter() - t0
        return rays

    @staticmethod
    def _same_rays(held, packed, method):
        return held is not None and held[1] == method and shading_only(held[0], packed)
