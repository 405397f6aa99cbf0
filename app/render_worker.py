"""The one thread that runs the parallel render kernel: progressive passes in bands of rows.

The GUI posts a request (a packed scene); the worker renders an 8 x 8 mosaic first, refines to
full resolution, then adds antialiasing passes, and sends a copy of the image after each pass.
A newer request cancels the one in flight between two bands (the latest request wins).
Only this thread calls the parallel kernels (numba's default threading layer allows one at a time).
"""
import threading
import time
from dataclasses import dataclass

import numpy as np
from PySide6.QtCore import QThread, Signal

from core import render as R
from core.kernels.render import render_terms

BAND_SECONDS = 0.025        # a band takes about this long, so a new edit waits at most this
MIN_BAND_ROWS = 32          # fewer, larger kernel calls: each parallel launch costs a little
FAST_FULL_SECONDS = 0.040   # a full pass this fast follows the mosaic at once (no 4, 2 steps)
PARTIAL_EMIT_SECONDS = 0.1  # during a long pass, show the rows done so far this often
AA_BUDGET_SECONDS = 2.0     # antialiasing passes are added while they stay within this
FINISH_FULL_SECONDS = 0.15  # a full-resolution pass this short is finished before a newer request
                            # is taken, so a drag shows full images instead of only mosaics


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

    @property
    def label(self):
        what = f"mosaic {self.step}×{self.step}" if self.step > 1 else \
            ("full resolution" if self.aa == 1 else f"antialiasing {self.aa}×{self.aa}")
        return f"pass {self.index}/{self.count}: {what}"


class RenderWorker(QThread):
    ready = Signal(float)                    # warm-up seconds
    preparing = Signal(int, int, str)        # warm-up step, of steps, what
    passDone = Signal(object, object)        # image (uint8 copy), PassInfo
    termsDone = Signal(int, object)          # generation, terms (float32 density x density x k x 3)
    failed = Signal(str)

    def __init__(self, parent=None):
        super().__init__(parent)
        self._cv = threading.Condition()
        self._pending = None                 # (generation, packed, want_terms)
        self._stop = False
        self.sample_seconds = None           # measured seconds per primary sample (aa 1)
        self.interrupted = False             # the last render was cancelled by a newer request

    # -- GUI thread -----------------------------------------------------------------
    def request(self, generation, packed, want_terms=False):
        with self._cv:
            self._pending = (generation, packed, want_terms)
            self._cv.notify()

    def stop(self):
        with self._cv:
            self._stop = True
            self._cv.notify()
        self.wait()

    # -- worker thread --------------------------------------------------------------
    def run(self):
        start = time.perf_counter()
        before = _threads()
        try:
            warm_up(lambda k, n, what: self.preparing.emit(k, n, what))
        except Exception as e:                # a broken install: say so in the window
            self.failed.emit(f"the renderer could not start: {e}")
            return
        # The render threads (this one and the kernel's pool, born in warm_up) yield to the GUI
        # thread: on two cores they would otherwise slow every paint and slider event.
        _lower_priority((_threads() - before) | {threading.get_native_id()})
        self.ready.emit(time.perf_counter() - start)
        while True:
            with self._cv:
                while self._pending is None and not self._stop:
                    self._cv.wait()
                if self._stop:
                    return
                job, self._pending = self._pending, None
            try:
                self.interrupted = not self._render(*job, interrupted=self.interrupted)
            except Exception as e:
                self.failed.emit(f"render failed: {e}")

    def _cancelled(self):
        return self._pending is not None or self._stop

    def plan(self, density, interrupted=False):
        """(step, aa) passes: the mosaic, the refinements, then what antialiasing fits the budget.
        Right after an interrupted render (a slider being dragged), a fast scene goes straight to
        full resolution: otherwise a stream of edits would only ever show mosaics."""
        full = self.sample_seconds * density * density if self.sample_seconds else None
        if interrupted and full is not None and full < FINISH_FULL_SECONDS:
            return [(1, 1)] + self.aa_passes(density)
        passes = [(8, 1)] if density > 8 else []
        if full is not None and full < FAST_FULL_SECONDS:
            passes.append((1, 1))
        else:
            passes += [(s, 1) for s in (4, 2) if s < density] + [(1, 1)]
        return passes + self.aa_passes(density)

    def aa_passes(self, density):
        if not self.sample_seconds:
            return []
        full = self.sample_seconds * density * density
        return [(1, aa) for aa in (2, 3) if full * aa * aa <= AA_BUDGET_SECONDS]

    def _render(self, generation, packed, want_terms, interrupted=False):
        """Render every planned pass; False when a newer request cancelled it."""
        d = packed.density
        image = np.zeros((d, d, 3), np.uint8)
        rays_per_row = np.zeros(d, np.int64)
        passes = self.plan(d, interrupted)
        index = 0
        while index < len(passes):
            step, aa = passes[index]
            index += 1
            t0 = time.perf_counter()
            last_emit, rays, j = t0, 0, 0
            finish = (step, aa) == (1, 1) and self.sample_seconds is not None \
                and self.sample_seconds * d * d < FINISH_FULL_SECONDS
            while j < d:
                j1 = min(d, j + self._band_rows(d, step, aa))
                rays += R.render_part(packed, image, j, j1, step, aa, rays_per_row=rays_per_row)
                j = j1
                if not finish and self._cancelled():
                    return False
                now = time.perf_counter()
                if now - last_emit > PARTIAL_EMIT_SECONDS and j < d:
                    last_emit = now
                    self.passDone.emit(image.copy(), PassInfo(generation, index, len(passes), step, aa,
                                                              now - t0, rays, False, j / d))
            seconds = time.perf_counter() - t0
            if step == 1 and seconds > 0:
                self.sample_seconds = seconds / (d * d * aa * aa)
            if (step, aa) == (1, 1) and index == len(passes):
                passes += self.aa_passes(d)      # the first measurement decides the antialiasing
            self.passDone.emit(image.copy(), PassInfo(generation, index, len(passes), step, aa, seconds,
                                                      rays, index == len(passes)))
            if (step, aa) == (1, 1) and want_terms:
                self._terms(generation, packed)
            if index < len(passes) and self._cancelled():
                return False
        return True

    def _band_rows(self, d, step, aa):
        if not self.sample_seconds:
            return d if step > 1 else 4 * MIN_BAND_ROWS
        per_row = self.sample_seconds * d * aa * aa / step
        rows = int(BAND_SECONDS / per_row) if per_row > 0 else d
        rows = max(MIN_BAND_ROWS, rows)
        return max(step, rows - rows % step)

    def _terms(self, generation, packed):
        m, p = R.options("robust", "float64")
        d = packed.density
        terms = np.zeros((d, d, 8 + packed.lights.shape[0], 3), np.float32)
        render_terms(*packed, m, p, 0, d, terms)
        self.termsDone.emit(generation, terms)


RENDER_NICE = 5


def _threads():
    try:
        import os
        return {int(t) for t in os.listdir("/proc/self/task")}
    except OSError:                  # not Linux: leave the priorities alone
        return set()


def _lower_priority(tids):
    import os
    for tid in tids:
        try:
            os.setpriority(os.PRIO_PROCESS, tid, RENDER_NICE)
        except (OSError, AttributeError):
            pass


def warm_up(progress=lambda step, steps, what: None):
    """Compile or load every kernel the app calls: the render, the terms and the inspector."""
    from core.inspect import inspect_pixel
    from core.model import Camera, Light, Scene, Sphere
    from core.pack import pack
    progress(1, 3, "the render kernel")
    R.warm_up()
    scene = Scene(Camera(density=1), lights=(Light((0.0, 10.0, 10.0), (1.0, 1.0, 1.0)),),
                  spheres=(Sphere((0.0, 0.0, 0.0), 1.0),))
    m, p = R.options("robust", "float64")
    progress(2, 3, "the term views' kernel")
    render_terms(*pack(scene), m, p, 0, 1, np.zeros((1, 1, 9, 3), np.float32))
    progress(3, 3, "the inspector's kernel")
    inspect_pixel(scene, 0, 0)
