"""The progressive passes of an interactive render: an 8 x 8 mosaic first, then finer passes,
then antialiasing. A newer request stops the pass in flight within a row (the kernel looks at
a stop flag before each row); a long pass is cut into bands so that the rows done so far are shown.

`progressive` is a generator: the window's worker thread runs it and shows what it yields.
The band renderer is a parameter: the numba kernels (renderer.render_part), or the numpy
renderer while the kernels are being compiled on a first start (numpy_renderer.render_part).
"""
import math
import time
from dataclasses import dataclass

import numpy as np

BAND_SECONDS = 0.1          # a band takes about this long: the rows done are shown this often
PREVIEW_BAND_SECONDS = 0.025   # the numpy preview has no stop flag: a newer edit waits for its band
MIN_BAND_ROWS = 32          # fewer, larger kernel calls: each parallel launch costs a little
PREVIEW_MIN_BAND_ROWS = 4   # the numpy preview's bands may be short: it has no stop flag
FAST_FULL_SECONDS = 0.040   # a full pass this fast follows the mosaic at once (no 4, 2 steps)
PARTIAL_EMIT_SECONDS = 0.1  # during a long pass, show the rows done so far at most this often
AA_BUDGET_SECONDS = 2.0     # antialiasing passes are added while they stay within this
FINISH_FULL_SECONDS = 0.15  # a full-resolution pass this short is finished before a newer request
                            # is taken, so a drag shows full images instead of only mosaics
PREVIEW_PASS_SECONDS = 4.0  # the numpy preview's mosaics finer than 8 x 8 while predicted this short
RECORD_FULL_SECONDS = 0.05  # while a slider is dragged, the rays of a scene whose full pass takes less
                            # may be recorded (4-7 times the pass, once, not stopped) and shaded
                            # again for each edit of shading alone (relight.py)
RETRACE_FULL_SECONDS = 0.15  # and for a drag of a few spheres, recorded and only the pixels they
                            # change traced again (retrace.py; the record takes 4-8 times the pass)
SETTLE_SECONDS = 0.06       # while a slider is dragged, antialiasing waits this long for the next
                            # edit: started at once, it would only be stopped, and take the cores
                            # from the window's own work meanwhile


@dataclass
class PassInfo:
    generation: int
    index: int          # 1-based pass number
    count: int          # passes planned
    step: int
    aa: int
    seconds: float
    rays: int
    final: bool
    fraction: float = 1.0   # rows done, for a partial update
    preview: bool = False   # from the numpy renderer, while the kernels are prepared
    relight: str = ""       # "recorded": traced, its rays kept; "shaded": shaded again from them,
                            # none cast (relight.py); "retraced": the record's image with the pixels
                            # that moved spheres change traced again (retrace.py)

    @property
    def shaded(self):
        return self.relight == "shaded"

    @property
    def label(self):
        what = f"mosaic {self.step}×{self.step}" if self.step > 1 else \
            ("full resolution" if self.aa == 1 else f"antialiasing {self.aa}×{self.aa}")
        where = " (numpy preview)" if self.preview else \
            {"shaded": " (shaded again)", "retraced": " (traced where moved)"}.get(self.relight, "")
        return f"pass {self.index}/{self.count}: {what}{where}"


class Schedule:
    """Which passes to render and how many rows a band holds, from the measured seconds per
    primary sample of the band renderer (none yet: a first guess)."""

    def __init__(self, preview=False):
        self.preview = preview
        self.sample_seconds = None
        self.aa = None              # None: as the budget allows (up to 3x3); 1: off; n: n x n

    def plan(self, density, interrupted=False):
        """(step, aa) passes: the mosaic, the refinements, then what antialiasing fits the budget.
        Right after an interrupted render (a slider being dragged), a fast scene goes straight to
        full resolution: otherwise a stream of edits would only ever show mosaics."""
        if self.preview:
            return self.preview_plan(density)
        full = self.full_seconds(density)
        if interrupted and full < FINISH_FULL_SECONDS:
            return [(1, 1)] + self.aa_passes(density)
        passes = [(8, 1)] if density > 8 else []
        if full < FAST_FULL_SECONDS:
            passes.append((1, 1))
        else:
            passes += [(s, 1) for s in (4, 2) if s < density] + [(1, 1)]
        return passes + self.aa_passes(density)

    def preview_plan(self, density):
        """The coarsest mosaic, the finer ones predicted short enough, and always the full pass
        (in short bands, so that a newer edit stops it): every edit ends on the full image. No
        antialiasing. (A mosaic's time per sample, its fixed costs spread over few samples, is
        more than the full pass's: planned from it alone, the full pass was left out after a
        drag, and never measured again.)"""
        mosaics = [s for s in (8, 4, 2) if s < density]
        if self.sample_seconds is not None:
            mosaics = mosaics[:1] + [s for s in mosaics[1:]
                                     if self.sample_seconds * (density / s) ** 2 <= PREVIEW_PASS_SECONDS]
        return [(s, 1) for s in mosaics] + [(1, 1)]

    def aa_passes(self, density):
        if self.preview:
            return []
        if self.aa is not None:
            return [(1, self.aa)] if self.aa > 1 else []
        full = self.full_seconds(density)             # (inf before a measurement: none)
        return [(1, aa) for aa in (2, 3) if full * aa * aa <= AA_BUDGET_SECONDS]

    def full_seconds(self, density):
        """The full pass's predicted seconds (inf before a first measurement)."""
        return self.sample_seconds * density * density if self.sample_seconds else math.inf

    def finishes(self, density, step, aa):
        """Whether this pass is rendered to its end even when a newer request comes."""
        return (step, aa) == (1, 1) and self.full_seconds(density) < FINISH_FULL_SECONDS

    def band_rows(self, density, step, aa):
        if not self.sample_seconds:
            return density if step > 1 else 4 * MIN_BAND_ROWS
        per_row = self.sample_seconds * density * aa * aa / step
        band = PREVIEW_BAND_SECONDS if self.preview else BAND_SECONDS
        rows = int(band / per_row) if per_row > 0 else density
        rows = max(PREVIEW_MIN_BAND_ROWS if self.preview else MIN_BAND_ROWS, rows)
        return max(step, rows - rows % step)

    def measured(self, density, step, aa, seconds):
        if seconds > 0:
            self.sample_seconds = seconds / ((density / step) ** 2 * aa * aa)


def progressive(packed, schedule, render_band, generation, cancelled, interrupted=False, stop=None,
                settle=lambda seconds: False, full_image=None):
    """Yield (image copy, PassInfo) after each pass, and for a partial update during a long one.
    render_band(packed, out, j0, j1, step, aa, rays_per_row, stop) renders rows j0..j1 and returns
    the rays cast; it skips the rows left once stop[0] is set (by whoever sets `cancelled`; stop
    None: a pass that is finished whatever comes).
    settle(seconds): waits up to `seconds` for a newer request, and says whether one came.
    full_image(packed, out, full_seconds): the full-resolution image at once as (rays, how: the
    PassInfo's relight), or None where it cannot be had so (relight.py: an edit of shading
    alone; retrace.py: of a few spheres; full_seconds: the full pass's predicted time, which
    decides whether its rays may be recorded); when it can, the mosaics before it are left
    out, and its time is not taken as the render's.
    Returns True when every planned pass was rendered, False when `cancelled()` said a newer
    request is waiting."""
    d = packed.density
    image = np.zeros((d, d, 3), np.uint8)
    rays_per_row = np.zeros(d, np.int64)
    passes = schedule.plan(d, interrupted)
    index = 0
    at_once = None
    if full_image is not None and (1, 1) in passes:
        t0 = time.perf_counter()
        at_once = full_image(packed, image, schedule.full_seconds(d))
        if at_once is not None:
            passes = passes[passes.index((1, 1)):]
    while index < len(passes):
        step, aa = passes[index]
        index += 1
        if at_once is not None and index == 1:
            (rays, how), seconds = at_once, time.perf_counter() - t0
        else:
            t0 = time.perf_counter()
            last_emit, rays, j = t0, 0, 0
            finish = schedule.finishes(d, step, aa)
            while j < d:
                j1 = min(d, j + schedule.band_rows(d, step, aa))
                rays += render_band(packed, image, j, j1, step, aa, rays_per_row, None if finish else stop)
                j = j1
                if not finish and cancelled():
                    return False
                now = time.perf_counter()
                if now - last_emit > PARTIAL_EMIT_SECONDS and j < d:
                    last_emit = now
                    yield image.copy(), PassInfo(generation, index, len(passes), step, aa, now - t0, rays,
                                                 False, j / d, schedule.preview)
            seconds = time.perf_counter() - t0
            if step == 1 or schedule.preview:
                schedule.measured(d, step, aa, seconds)
        if (step, aa) == (1, 1) and index == len(passes):
            passes += schedule.aa_passes(d)      # the first measurement decides the antialiasing
        yield image.copy(), PassInfo(generation, index, len(passes), step, aa, seconds, rays,
                                     index == len(passes), 1.0, schedule.preview,
                                     how if at_once is not None and index == 1 else "")
        if index < len(passes) and cancelled():
            return False
        if interrupted and (step, aa) == (1, 1) and index < len(passes) and settle(SETTLE_SECONDS):
            return False
    return True


def from_records(relight, retrace, dragging, method):
    """progressive()'s full_image for the window: while a slider is dragged (`dragging`) and the
    full pass is short, an edit of shading alone is shaded from the rays recorded (relight.py)
    and an edit of a few spheres traces only the pixels they change (retrace.py); the first such
    edit records."""
    def full_image(packed, out, full_seconds):
        rays = relight.full_image(packed, out, dragging and full_seconds < RECORD_FULL_SECONDS, method)
        if rays is not None:
            return rays, ("recorded" if rays else "shaded")
        rays = retrace.full_image(packed, out, dragging and full_seconds < RETRACE_FULL_SECONDS, method)
        if rays is not None:
            return rays, ("retraced" if retrace.traced is not None else "recorded")
        return None
    return full_image
