"""The one thread that runs the parallel render kernel: rayscope.core.render.passes in a QThread.

The GUI posts a request (a scene); the worker packs it and renders its progressive passes, and sends a
copy of the image after each one. A newer request cancels the one in flight between two bands
(the latest request wins). Only this thread calls the parallel kernels (numba's default
threading layer allows one at a time).

On a first start the kernels are compiled in child processes (core/render/prepare.py) while
this thread answers requests with the numpy renderer, so the window has images at once.

Its signals are emitted by a second Python thread (the poster), in order: an emit waits for the
GIL while the GUI thread holds it (painting, a slider's edit), 2.5-3.5 ms at the 90th percentile
of a drag's passes, and the next pass need not wait with it.
"""
import queue
import threading
import time
from collections import namedtuple

import numpy as np
from PySide6.QtCore import QThread, Signal

from rayscope.core.render import numpy_renderer, prepare
from rayscope.core.render import renderer as R
from rayscope.core.render.pack import pack
from rayscope.core.render.relight import Relight, shading_only
from rayscope.core.render.retrace import Retrace, moved_spheres
from rayscope.core.explain.term_views import packed_terms
from rayscope.core.render.passes import RECORD_FULL_SECONDS, RETRACE_FULL_SECONDS, Schedule, from_records, progressive

KERNELS = prepare.KERNELS
Ahead = namedtuple("Ahead", "scene step")      # a record_ahead: the scene, and the scene after the first step
POLL_SECONDS = 0.25          # how often the compiling children are looked at while idle


class RenderWorker(QThread):
    ready = Signal(float)                    # warm-up seconds
    preparing = Signal(int, int, str, bool)  # kernels ready, of kernels, what is being prepared, compiling or not
    passDone = Signal(object, object)        # image (uint8 copy), PassInfo
    termsDone = Signal(int, object)          # generation, terms (float32 density x density x k x 3)
    differenceDone = Signal(int, object, object)   # generation, the method's full image, float64 robust's
    failed = Signal(str)

    def __init__(self, parent=None):
        super().__init__(parent)
        self._cv = threading.Condition()
        self._pending = None                 # (generation, scene, want_terms, want_difference, dragging)
        self._ahead = None                   # a scene to record the rays of while no render waits (record_ahead)
        self._stop = False
        self._dropped = False                # the render in hand cancelled (until the next request)
        self._stop_pass = np.zeros(1, np.int64)   # set with each request: the kernel drops the rest of its pass
        self._children = []
        self.schedule = Schedule()
        self.preview_schedule = Schedule(preview=True)
        self.interrupted = False             # the last render was cancelled by a newer request
        self.method = R.REFERENCE            # (intersection, precision), set from the GUI thread
        self._reference = None               # (packed, image): float64 robust's image of that scene
        self.relight = Relight()             # a slider on shading alone: the image without tracing
        self.retrace = Retrace()             # a slider on a sphere: only the pixels it changes traced
        self._outbox = queue.SimpleQueue()   # (signal, args) for the poster thread; None: stop
        self._poster = threading.Thread(target=self._post, name="RenderPoster", daemon=True)
        self._poster.start()

    # -- GUI thread -----------------------------------------------------------------
    def request(self, generation, scene, want_terms=False, want_difference=False, dragging=False):
        """dragging: a slider is held down (its edits of shading alone are shaded from recorded rays,
        of a few spheres traced where they moved). The scene is packed here, in the worker's thread,
        only for the request it takes: the latest."""
        with self._cv:
            self._pending = (generation, scene, want_terms, want_difference, dragging)
            self._stop_pass[0] = 1
            self._cv.notify()

    def record_ahead(self, scene, step):
        """A slider was pressed; `step`: the scene after its first step. Where that step changes
        shading only (relight.py) or a few spheres (retrace.py), record scene's rays as soon as no
        render waits, so that the drag's first move is shaded from them, or traced only where
        the spheres moved."""
        with self._cv:
            self._ahead = Ahead(scene, step)
            self._cv.notify()

    def cancel(self):
        """Drop the render in hand (the window's Cancel of a long render); the next request renders."""
        with self._cv:
            self._dropped = True
            self._stop_pass[0] = 1

    def stop(self):
        with self._cv:
            self._stop = True
            self._stop_pass[0] = 1
            self._cv.notify()
        self.wait()
        prepare.end_children()      # no compile left behind when the window closes (nor a zombie, nor a lock)
        self._outbox.put(None)
        self._poster.join(timeout=5)

    # -- the poster thread ----------------------------------------------------------
    def _post(self):
        while (item := self._outbox.get()) is not None:
            signal, args = item
            signal.emit(*args)

    def _send(self, signal, *args):
        """Emit signal(*args) from the poster thread, after everything sent before it."""
        self._outbox.put((signal, args))

    # -- worker thread --------------------------------------------------------------
    def run(self):
        start = time.perf_counter()
        before = _threads()
        try:
            self._prepare()
            if self._stop:
                return
            for k, kernel in enumerate(KERNELS, 1):      # loads from the cache, or compiles here
                self._send(self.preparing, k - 1, len(KERNELS), f"loading {prepare.WHAT[kernel]}", False)
                prepare.compile_kernel(kernel)
        except Exception as e:                # a broken install: say so in the window
            self._send(self.failed, f"the renderer could not start: {e}")
            return
        # The render threads (this one and the kernel's pool, born in warm-up) yield to the GUI
        # thread: on two cores they would otherwise slow every paint and slider event.
        _lower_priority((_threads() - before) | {threading.get_native_id()})
        self._send(self.ready, time.perf_counter() - start)
        while (job := self._next_job(ahead=True)) is not None:
            if isinstance(job, Ahead):
                self._record_ahead(*job)
            else:
                self._render(*job)

    def _record_ahead(self, scene, step):
        try:
            packed, stepped = pack(scene), pack(step)
        except Exception:          # (the render of the first step says why)
            return
        full = self.schedule.full_seconds(packed.density)
        if shading_only(packed, stepped):
            if full < RECORD_FULL_SECONDS:
                self.relight.record_ahead(packed, self.method)
        elif (moved := moved_spheres(packed, stepped)) is not None and full < RETRACE_FULL_SECONDS:
            self.retrace.record_ahead(packed, moved, self.method)

    def _prepare(self):
        """Compile the missing kernels in two children (prepare.GROUPS), unless a window or a
        command started before is compiling them still; until they are in the cache, answer
        requests with numpy previews. Children that end without the kernels (killed) are started
        again, twice at most; after that the kernels are compiled here."""
        said, starts, began, told = None, 0, time.perf_counter(), 0.0
        estimate = prepare.estimate_text()
        while not self._stop:
            left = prepare.missing(KERNELS)
            seconds = time.perf_counter() - began
            if left != said or (left and seconds - told >= 5):      # what is measured: kernels, seconds
                said, told = left, seconds
                self._send(self.preparing, len(KERNELS) - len(left), len(KERNELS),
                           f"compiling, {seconds:.0f} s so far ({estimate})" if left else "loading them", bool(left))
            if not left:
                return
            running = [c for c in self._children if c.poll() is None] or \
                [g for g in prepare.groups_of(left) if prepare.compiling(g)]
            if not running:
                if starts == 3:
                    return
                starts += 1
                self._children += prepare.start_missing()
            job = self._next_job(timeout=POLL_SECONDS)
            if job is not None:
                self._render(*job, preview=True)

    def _next_job(self, timeout=None, ahead=False):
        """The latest request (None at stop, or when `timeout` passes with none); with `ahead`
        (the kernels ready), a scene to record ahead where no request waits."""
        with self._cv:
            if self._pending is None and not (ahead and self._ahead is not None) and not self._stop:
                self._cv.wait(timeout)
            if self._stop:
                return None
            if ahead and self._pending is None and self._ahead is not None:
                job, self._ahead = self._ahead, None
                return job
            job, self._pending = self._pending, None
            self._stop_pass[0] = 0
            self._dropped = False
            return job

    def _cancelled(self):
        return self._pending is not None or self._stop or self._dropped

    def _settle(self, seconds):
        """Wait up to `seconds` for a newer request; whether one is waiting."""
        with self._cv:
            if self._pending is None and not self._stop:
                self._cv.wait(seconds)
        return self._cancelled()

    def _render(self, generation, scene, want_terms, want_difference=False, dragging=False, preview=False):
        method = R.REFERENCE if preview else self.method      # the same for every pass of a render
        try:
            packed = pack(scene)
        except Exception as e:   # a scene the renderer cannot take: said on the message line, not stderr
            self._send(self.failed, f"render failed: {e}")
            return

        def kernel_band(packed, out, j0, j1, step, aa, rays_per_row, stop):
            return R.render_part(packed, out, j0, j1, step, aa, *method, rays_per_row=rays_per_row, stop=stop)
        schedule, band = (self.preview_schedule, numpy_renderer.render_part) if preview else \
            (self.schedule, kernel_band)
        try:
            passes = progressive(packed, schedule, band, generation, self._cancelled, self.interrupted, self._stop_pass,
                                 self._settle, None if preview else from_records(self.relight, self.retrace, dragging, method))
            while True:
                try:
                    image, info = next(passes)
                except StopIteration as end:
                    self.interrupted = not end.value
                    return
                self._send(self.passDone, image, info)
                if (info.step, info.aa, info.fraction) == (1, 1, 1.0) and not preview:
                    if want_terms:
                        self._terms(generation, packed, method)
                    if want_difference:
                        self._send(self.differenceDone, generation, image, self._reference_image(packed, method, image))
        except Exception as e:
            self._send(self.failed, f"render failed: {e}")

    def _reference_image(self, packed, method, image):
        """float64 robust's full image of this scene: the one just rendered when that is the
        method, else rendered once and kept while the user switches methods."""
        if method == R.REFERENCE:
            return image
        if self._reference is None or not _same(self._reference[0], packed):
            reference = np.zeros_like(image)
            R.render_part(packed, reference, 0, packed.density)
            self._reference = (packed, reference)
        return self._reference[1]

    def _terms(self, generation, packed, method):
        self._send(self.termsDone, generation, packed_terms(packed, *method))


RENDER_NICE = 5


def _same(a, b):
    """Whether two packed scenes are the same scene."""
    return all(np.array_equal(x, y) for x, y in zip(a, b))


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
