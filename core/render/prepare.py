"""Compile the kernels in other processes, so that a first start shows images at once.

numba compiles a kernel in the process that first calls it and holds the interpreter while it
does (about 45 s for the render kernel on 2 cores). Run here in child processes, the compile
keeps the window's event loop free and the window's five kernels compile in two children; the
children write numba's on-disk cache (kernel_cache.py), from which the caller then loads the
kernels in about a second. `python -m rayscope.core.render.prepare KERNEL...` is the child.
"""
import os
import subprocess
import sys
import time

from rayscope.core.render import kernel_cache

RENDER, TERMS, INSPECT = "render_rows", "render_terms", "inspect_sample"
RECORD, SHADE = "record_rows", "shade_rows"          # relight.py (after INSPECT: the record calls it)
WHAT = {RENDER: "the render kernel", TERMS: "the term views' kernel", INSPECT: "the inspector's kernel",
        RECORD: "the shading record's kernel", SHADE: "the shading kernel"}
CHILD_NICE = 10          # the compiling children yield the cores to the window
STALE_SECONDS = 900      # a compile takes one to three minutes


def missing(kernels):
    """The kernels that are not in the cache yet."""
    return [k for k in kernels if not kernel_cache.is_cached(k)]


def start(groups, detached=False):
    """One child process for each group of kernel names (compiled in order), at low priority.
    detached: the child outlives the caller (a command that prepares the next run)."""
    out = subprocess.DEVNULL
    return [subprocess.Popen([sys.executable, "-m", "rayscope.core.render.prepare", *group],
                             stdin=subprocess.DEVNULL, stdout=out, stderr=out,
                             start_new_session=detached)
            for group in groups if group]


def lock_file(kernels):
    """Where a child compiling `kernels` leaves its pid: a file in the cache folder."""
    return kernel_cache.active_dir() / f"prepare-{'-'.join(kernels)}.lock"


def compiling(kernels):
    """Whether a child, of this process or of another (a window opened before), is compiling
    `kernels` now. A lock older than STALE_SECONDS is taken for a dead one whose pid was reused."""
    lock = lock_file(kernels)
    try:
        if time.time() - lock.stat().st_mtime > STALE_SECONDS:
            return False
        os.kill(int(lock.read_text()), 0)
        return True
    except (OSError, ValueError):
        return False                         # no lock, or its process is gone


def start_once_in_background(kernels):
    """Compile `kernels` in a detached child unless one is doing it already; the child, or None."""
    if compiling(kernels):
        return None
    lock = lock_file(kernels)
    lock.parent.mkdir(parents=True, exist_ok=True)
    child, = start([kernels], detached=True)
    lock.write_text(str(child.pid))
    return child


def compile_kernel(name):
    """Call kernel `name` once on a one-pixel scene: numba compiles it (or loads it)."""
    import numpy as np

    from rayscope.core.render import renderer
    from rayscope.core.render.kernels.layout import A_LIGHTS, RAY_W, LREC_W
    from rayscope.core.render.kernels.render import inspect_sample, render_terms
    from rayscope.core.render.pack import pack
    packed = pack(renderer.tiny_scene())
    m, p = renderer.options("robust", "float64")
    if name == RENDER:
        renderer.warm_up()
    elif name == TERMS:
        render_terms(*packed, m, p, 0, 1, np.zeros((1, 1, A_LIGHTS + 1, 3), np.float32))
    elif name == INSPECT:
        inspect_sample(*packed, m, p, 1, 0, 0, 0, 0, np.zeros((8, RAY_W)), np.zeros((8, LREC_W)))
    elif name in (RECORD, SHADE):
        from rayscope.core.render.relight import Relight
        relight, out = Relight(), np.zeros((1, 1, 3), np.uint8)
        relight.full_image(packed, out, record=False)
        relight.full_image(packed._replace(Ia=packed.Ia + 0.5), out)      # recorded
        if name == SHADE:
            relight.full_image(packed, out)                                 # shaded
    else:
        raise ValueError(f"no kernel {name!r}")


if __name__ == "__main__":
    try:
        os.nice(CHILD_NICE)
    except (OSError, AttributeError):
        pass
    for kernel in sys.argv[1:]:
        compile_kernel(kernel)
