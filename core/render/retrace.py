"""A slider on a sphere's position or size, shown by tracing only the pixels that it changes.

While a slider moves one sphere (or a few: its radius, its finish too), most of the image
stays what it was: a pixel changes only where its rays, or its shadow rays, come near the
sphere at its old or its new place. At the slider's press (or with the drag's first full
image) the window records every pixel's rays once (kernels/retrace.py, traced with the
inspector's recorder), and from then on each edit traces again only the pixels whose recorded
rays pass near a moved sphere and keeps the recorded image elsewhere: the image is the
render's, bit for bit. An edit of anything else (a light, the camera, a sphere more, more than
MOVED_MAX spheres at once) renders as usual and drops the record, and so does a drag of a
sphere that covers half of the canvas or whose moves trace half of the image: there the record
would not pay.
"""
import time
from typing import NamedTuple

import numba
import numpy as np

from rayscope.core.render.bands import canvas_y_range
from rayscope.core.render.kernels.layout import CX, RADIUS
from rayscope.core.render.kernels.retrace import PAD, PATH_W, record_paths, retrace_rows
from rayscope.core.render.renderer import KERNEL_LOCK, options

RAYS_PER_PIXEL = 8        # a pixel's rays recorded up to this many (more: the pixel is traced at every edit)
MAX_BYTES = 64 << 20      # the largest record kept (300 x 300: 29 MB)
MOVED_MAX = 8             # more spheres changed at once than this: rendered as usual
TRACED_MAX = 0.5          # an edit that traces more of the image than this (a ground sphere moved): the
                          # record does not pay for those spheres; their drag renders as usual


class Record(NamedTuple):
    packed: object        # the scene recorded
    method: tuple
    paths: np.ndarray     # density x density x rays x PATH_W, float32 (kernels/retrace.py)
    count: np.ndarray     # density x density: rays recorded, or OVERFLOW
    image: np.ndarray     # its full image


def moved_spheres(a, b):
    """The indices of the spheres that differ between packed scenes a and b where nothing else
    does (camera, lights, Ia, background, depth, bailout, the number of spheres) and at most
    MOVED_MAX spheres do; else None."""
    if (a.density, a.s, a.max_level, a.bailout) != (b.density, b.s, b.max_level, b.bailout) \
            or a.spheres.shape != b.spheres.shape or not np.array_equal(a.lights, b.lights) \
            or not (np.array_equal(a.E, b.E) and np.array_equal(a.Ia, b.Ia) and np.array_equal(a.bg, b.bg)):
        return None
    moved = np.flatnonzero((a.spheres != b.spheres).any(axis=1))
    return moved if len(moved) <= MOVED_MAX else None


def around(centers, radii):
    """(C, r): a sphere that holds the spheres given, grown by 4·PAD: then a segment near one of
    them, as near_segment grows it, is near this one as near_segment grows this."""
    with np.errstate(all="ignore"):           # (radii of 1e300: inf, which holds everything)
        lo, hi = (centers - radii[:, None]).min(axis=0), (centers + radii[:, None]).max(axis=0)
        C = (lo + hi) / 2
        r = (np.sqrt(((centers - C) ** 2).sum(axis=1)) + radii).max()
    return np.append(C, r * (1 + 4 * PAD) if np.isfinite(r) else np.inf)


def canvas_share(packed, k):
    """The share of the canvas that the box of sphere k's projection covers: 0 for a sphere wholly
    behind the eye's plane, 1 for one that reaches it (it has no projection)."""
    E, C, r = packed.E, packed.spheres[k:k + 1, CX:CX + 3], packed.spheres[k:k + 1, RADIUS]
    if (C[0, 2] - r[0] > E[2]) if E[2] > 0 else (C[0, 2] + r[0] < E[2]):
        return 0.0
    swap = [1, 0, 2]                          # canvas_y_range of the axes swapped: the x range
    (y0, y1), (x0, x1) = canvas_y_range(E, C, r), canvas_y_range(E[swap], C[:, swap], r)
    if not (y0[0] <= y1[0] and x0[0] <= x1[0]):
        return 1.0
    side = lambda lo, hi: min(hi, packed.s / 2) - max(lo, -packed.s / 2)
    return max(0.0, side(y0[0], y1[0])) * max(0.0, side(x0[0], x1[0])) / packed.s ** 2


def record_bytes(packed):
    return packed.density ** 2 * RAYS_PER_PIXEL * PATH_W * 4


class Retrace:
    """The record of the scene last recorded, and the scene last asked for (the window's worker
    thread holds one)."""

    def __init__(self):
        self._record = None          # Record
        self._last = None            # (packed, method) of the last full image asked for
        self._refused = set()        # spheres seen over, or whose moves traced, more than TRACED_MAX
                                     # of the canvas (by index, for the window's session)
        self.traced = None           # pixels traced again at the last edit; None: it was recorded
        self.record_seconds = None

    def full_image(self, packed, out, record=True, method=("robust", "float64")):
        """The full image (one sample a pixel) of `packed` into `out`, from the record with the
        pixels that moved spheres change traced again, where the record is of this scene but for
        a few spheres; else, with `record` (a slider being dragged), traced and recorded where
        it differs so from the last scene asked for. Returns the rays cast, or None where
        neither applies: render as usual."""
        last, self._last = self._last, (packed, method)
        held = self._record
        moved = self._moved(held, packed, method)
        self.traced = None
        if moved is not None:
            return self._retraced(held, packed, moved, out)
        self._record = None
        moved = self._moved(last, packed, method) if record else None
        if moved is None or not self._pays(packed, moved):
            return None
        return self._recorded(packed, out, method)

    def record_ahead(self, packed, moved, method=("robust", "float64")):
        """Record packed's rays now, unless the record held serves it: a slider on the spheres
        `moved` was pressed, and its first move comes next."""
        if self._moved(self._record, packed, method) is None and self._pays(packed, moved):
            d = packed.density
            self._recorded(packed, np.empty((d, d, 3), np.uint8), method)

    def _pays(self, packed, moved):
        """Whether a record may pay for a drag of these spheres: none of them refused, and none
        seen over more than TRACED_MAX of the canvas (then refused at once)."""
        moved = set(moved.tolist())
        if moved <= self._refused:
            return False
        large = {k for k in moved if canvas_share(packed, k) > TRACED_MAX}
        self._refused |= large
        return not large

    def _retraced(self, held, packed, moved, out):
        if len(moved) == 0:                   # the same scene again
            out[:] = held.image
            self.traced = 0
            return 0
        # each moved sphere as it was and as it is (C, r), after a sphere around them all: a pixel
        # whose rays come near none keeps its color
        probes = np.concatenate([held.packed.spheres[moved], packed.spheres[moved]])[:, CX:RADIUS + 1]
        probes = np.concatenate([around(probes[:, CX:CX + 3], probes[:, RADIUS])[None, :], probes])
        d = packed.density
        rays, traced = np.zeros(d, np.int64), np.zeros(d, np.int64)
        with KERNEL_LOCK:
            retrace_rows(packed, *options(*held.method), held.paths, held.count, probes, held.image,
                         out, rays, traced, numba.get_num_threads())
        self.traced = int(traced.sum())
        if self.traced > TRACED_MAX * d * d:
            self._record, self._refused = None, self._refused | set(moved.tolist())
        return int(rays.sum())

    def _recorded(self, packed, out, method):
        """packed's full image into out, traced and its rays recorded: the rays cast, or None where
        the record would not fit (no image then)."""
        if record_bytes(packed) > MAX_BYTES:
            return None
        d = packed.density
        paths = np.empty((d, d, RAYS_PER_PIXEL, PATH_W), np.float32)
        count = np.empty((d, d), np.int8)
        rays = np.zeros(d, np.int64)
        t0 = time.perf_counter()
        with KERNEL_LOCK:
            record_paths(packed, *options(*method), paths, count, out, rays, numba.get_num_threads())
        used = max(1, int(count.max()))
        self._record = Record(packed, method, paths[:, :, :used].copy(), count, out.copy())
        self.record_seconds = time.perf_counter() - t0
        return int(rays.sum())

    @staticmethod
    def _moved(held, packed, method):
        return moved_spheres(held[0], packed) if held is not None and held[1] == method else None
