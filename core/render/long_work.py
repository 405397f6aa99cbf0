"""Big work announced, followed and stoppable: the estimate of a render before it starts, its
progress while it runs, and a cancel flag the render path honours between rows. Qt-free: the
command line prints it (commands/render.py, commands/sweep.py), and the window can call it:

    estimate = long_work.estimate(scene, aa, method, precision)     # after the kernel is ready
    if estimate.long:
        say(estimate.sentence())                  # "about 6 min on this machine ..." before it starts
    cancel = long_work.Cancel()                   # a Cancel button calls cancel.set() (any thread)
    result = long_work.render(scene, aa, method, precision, progress=on_progress, cancel=cancel)
    # on_progress(fraction, seconds, seconds_left) after each band of rows (on the render's
    # thread); result is None when cancelled (the rows not begun were skipped)

The estimate is measured, not guessed: a few full-width rows of the image itself, spread evenly
over it, rendered by the same kernel at one sample a pixel, each on one thread, and their time
scaled to every row, the samples the real render casts and the threads it shares them among.
Rows of the image, not a smaller image: a row's cost is not only its pixels (the row pass sets
up each row against every sphere), so a small image scaled by its pixels would overstate a large
scene's time many fold (100,000 spheres: 63 s said for a 10 s render). One thread: a parallel
launch wakes the other threads, which on a busy machine takes a time slice of the scheduler's
(20 ms here), more than the rows themselves; on one thread a launch costs 0.1 ms.
"""
import time
from dataclasses import dataclass

import numpy as np

from rayscope.core.render import limits

LONG_SECONDS = 10.0          # a render estimated to take longer is announced before it starts
PROBE_ROWS = 8               # the rows of the image the estimate renders (under 1 % of a 1000-row image)
BANDS = 100                  # a long render runs as this many bands of rows: progress and cancel


class Cancel:
    """A flag set from any thread (the window's Cancel, a signal handler); the kernel reads it
    between rows (stop[0]: rows not begun are skipped) and render() stops between bands."""

    def __init__(self):
        self.flag = np.zeros(1, np.int64)

    def set(self):
        self.flag[0] = 1

    def is_set(self):
        return bool(self.flag[0])


@dataclass(frozen=True)
class Estimate:
    seconds: float          # the render's estimated time on this machine, now
    bytes: int              # the memory its image takes (limits.BYTES_PER_PIXEL a pixel)
    density: int
    aa: int
    frames: int = 1

    @property
    def long(self):
        return self.seconds > LONG_SECONDS

    def sentence(self):
        frames = f"{self.frames} frames of " if self.frames > 1 else ""
        samples = f", {self.aa} x {self.aa} samples each" if self.aa > 1 else ""
        return (f"{frames}{self.density} x {self.density} pixels{samples}: about {duration(self.seconds)} "
                f"on this machine (measured on a small render of the same scene), "
                f"{self.bytes / 2**30:.1f} GiB of memory")


def duration(seconds):
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def estimate(scene, aa=1, method="robust", precision="float64", packed=None):
    """The Estimate of rendering `scene` at its density with aa x aa samples (the compiled kernel:
    call after it is ready). packed: the scene already packed (pack.pack), where the caller
    renders it next."""
    from rayscope.core.render.pack import pack
    density = scene.camera.density
    seconds = _image_seconds(pack(scene) if packed is None else packed, method, precision) * aa * aa
    return Estimate(seconds, density * density * limits.BYTES_PER_PIXEL, density, aa)


def _image_seconds(packed, method, precision, rows=PROBE_ROWS):
    """The kernel's time on the whole image at one sample a pixel: PROBE_ROWS of its rows, each
    in the middle of its share of the image, rendered one by one on one thread, their time
    scaled to all rows and divided among the render's threads."""
    import numba

    from rayscope.core.render import renderer as R
    density = packed.density
    rows = min(rows, density)
    image = np.zeros((density, density, 3), np.uint8)   # pages of zeros: only the rows drawn take memory
    threads = numba.get_num_threads()
    taken = 0.0
    numba.set_num_threads(1)
    try:
        for k in range(rows):
            j = (2 * k + 1) * density // (2 * rows)
            start = time.perf_counter()
            R.render_part(packed, image, j, j + 1, 1, 1, method, precision)
            taken += time.perf_counter() - start
    finally:
        numba.set_num_threads(threads)
    return taken * density / rows / threads


def total(estimates):
    """One Estimate for several renders (a sweep's frames)."""
    estimates = list(estimates)
    first = estimates[0]
    return Estimate(sum(e.seconds for e in estimates), max(e.bytes for e in estimates), first.density, first.aa,
                    len(estimates))


def render(scene, aa=1, method="robust", precision="float64", progress=None, cancel=None, bands=BANDS,
           packed=None):
    """renderer.render's Render of `scene`, in `bands` bands of rows: progress(fraction, seconds,
    seconds_left) after each; None when `cancel` (a Cancel) is set (between rows, then bands).
    packed: the scene already packed (as estimate() takes it)."""
    from rayscope.core.render import renderer as R
    from rayscope.core.render.pack import pack
    density = scene.camera.density
    limits.check_image_fits(density)
    if packed is None:
        packed = pack(scene)
    image = np.zeros((density, density, 3), dtype=np.uint8)
    rows = max(1, -(-density // bands))
    start, rays = time.perf_counter(), 0
    for j0 in range(0, density, rows):
        if cancel is not None and cancel.is_set():
            return None
        j1 = min(density, j0 + rows)
        rays += R.render_part(packed, image, j0, j1, 1, aa, method, precision,
                              stop=None if cancel is None else cancel.flag)
        if cancel is not None and cancel.is_set():
            return None
        if progress is not None:
            seconds = time.perf_counter() - start
            fraction = j1 / density
            progress(fraction, seconds, seconds / fraction - seconds)
    return R.Render(image, rays, time.perf_counter() - start)


class ProgressLine:
    """The command line's progress: one line rewritten in place on a terminal, else a line every
    10 %; `done()` ends it."""

    def __init__(self, out, what="render"):
        self.out, self.what, self.said = out, what, -1
        self.tty = hasattr(out, "isatty") and out.isatty()

    def __call__(self, fraction, seconds, left):
        line = f"rayscope: {self.what}: {fraction * 100:3.0f} %, {duration(seconds)} so far, about {duration(left)} left"
        if self.tty:
            print(f"\r{line}", end="", file=self.out, flush=True)
        elif int(fraction * 10) != self.said:
            self.said = int(fraction * 10)
            print(line, file=self.out, flush=True)

    def done(self):
        if self.tty:
            print(file=self.out, flush=True)
