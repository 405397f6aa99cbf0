"""Compile the kernels in other processes, so that a first start shows images at once.

numba compiles a kernel in the process that first calls it and holds the interpreter while it
does. Run here in child processes, the compile keeps the window's event loop free and the
window's five kernels compile in two children; the children write numba's on-disk cache
(kernel_cache.py), from which the caller then loads the kernels in about a second.
`python -m rayscope.core.render.prepare KERNEL...` is the child; `rayscope prepare` (run())
compiles every kernel in the foreground with a progress line.
"""
import os
import subprocess
import sys
import time

from rayscope.core.render import kernel_cache

RENDER, TERMS, INSPECT = "render_rows", "render_terms", "inspect_sample"
RECORD, SHADE = "record_rows", "shade_rows"          # relight.py (after INSPECT: the record calls it)
KERNELS = (RENDER, TERMS, INSPECT, RECORD, SHADE)
WHAT = {RENDER: "the render kernel", TERMS: "the term views' kernel", INSPECT: "the inspector's kernel",
        RECORD: "the shading record's kernel", SHADE: "the shading kernel"}
# The two children's shares: the render kernel alone, the others together (they share callees,
# compiled once in a process)
GROUPS = ((RENDER,), (TERMS, INSPECT, RECORD, SHADE))
CHILD_NICE = 10          # the compiling children yield the cores to the window
STALE_SECONDS = 900      # a compile takes one to three minutes
# The first compile of every kernel, measured on an idle 2-core machine (docs/performance.md):
# what the README, the status bar and the command line say
FIRST_COMPILE = "about 80 s"
POLL_SECONDS = 0.5


def missing(kernels=KERNELS):
    """The kernels that numba would compile rather than load (kernel_cache.is_cached)."""
    return [k for k in kernels if not kernel_cache.is_cached(k)]


def groups_of(kernels):
    """The kernels split as GROUPS, each in its order, empty groups left out."""
    return [g for g in ([k for k in group if k in kernels] for group in GROUPS) if g]


def start(groups, detached=False, nice=True):
    """One child process for each group of kernel names (compiled in order), at low priority.
    detached: the child outlives the caller (a command that prepares the next run)."""
    out = subprocess.DEVNULL
    env = dict(os.environ, RAYSCOPE_PREPARE_NICE=str(CHILD_NICE if nice else 0))
    return [subprocess.Popen([sys.executable, "-m", "rayscope.core.render.prepare", *group],
                             stdin=subprocess.DEVNULL, stdout=out, stderr=out, env=env,
                             start_new_session=detached)
            for group in groups if group]


def lock_file(kernels):
    """Where a child compiling `kernels` leaves its pid: a file in this install's folder of the
    cache, named for this Python (another install or Python compiles its own kernels)."""
    return kernel_cache.own_dir() / f"prepare-{kernel_cache.PY_TAG}-{'-'.join(kernels)}.lock"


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


def start_once_in_background(kernels, detached=True, nice=True):
    """Compile `kernels` in a child unless one is doing it already; the child, or None."""
    if compiling(kernels):
        return None
    lock = lock_file(kernels)
    lock.parent.mkdir(parents=True, exist_ok=True)
    child, = start([kernels], detached=detached, nice=nice)
    lock.write_text(str(child.pid))
    return child


def start_missing(detached=True):
    """Compile every missing kernel in the background (GROUPS' children), unless a child is at
    it already; the children started."""
    return [c for c in map(start_once_in_background, groups_of(missing())) if c is not None]


def progress_line(ready, total=len(KERNELS)):
    return f"compiling: {ready} of {total} kernels ready"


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
        from rayscope.core.render.bvh import build, refit      # the BVH's build, compiled beside it
        refit(build(np.zeros((1, 3)), np.ones(1)), np.zeros((1, 3)), np.ones(1))
        from rayscope.core.scene.fast_reader import read_fast  # and the large scenes' reader
        from rayscope.core.scene.lexer import Source
        read_fast(Source("sphere { <0, 0, 0>, 1 }"))
    elif name == TERMS:
        render_terms(packed, m, p, 0, 1, np.zeros((1, 1, A_LIGHTS + 1, 3), np.float32))
    elif name == INSPECT:
        inspect_sample(packed, m, p, 1, 0, 0, 0, 0, np.zeros((8, RAY_W)), np.zeros((8, LREC_W)))
    elif name in (RECORD, SHADE):
        from rayscope.core.render.relight import Relight
        relight, out = Relight(), np.zeros((1, 1, 3), np.uint8)
        relight.full_image(packed, out, record=False)
        relight.full_image(packed._replace(Ia=packed.Ia + 0.5), out)      # recorded
        if name == SHADE:
            relight.full_image(packed, out)                                 # shaded
    else:
        raise ValueError(f"no kernel {name!r}")


def wait_for(kernels=KERNELS, out=None, detached=True):
    """Compile every missing kernel in GROUPS' children at full priority (or let the children a
    window or an earlier command started go on), and wait until `kernels` are ready, with a
    progress line on `out` (stderr); returns the seconds waited. detached: the children go on
    if the caller is stopped (their work is the next run's)."""
    from rayscope.core.errors import RayscopeError
    out = out or sys.stderr
    start_time = time.perf_counter()
    total, tty = len(KERNELS), out.isatty()
    groups = groups_of(missing())
    children = [c for c in (start_once_in_background(g, detached=detached, nice=False) for g in groups) if c]
    said = None
    try:
        while True:
            running = [c for c in children if c.poll() is None] or [g for g in groups if compiling(g)]
            left = missing()
            ready, seconds = total - len(left), time.perf_counter() - start_time
            bar = "#" * (4 * ready) + "." * (4 * (total - ready))
            line = f"rayscope: [{bar}] {progress_line(ready, total)}, {seconds:.0f} s ({FIRST_COMPILE} in all)"
            if tty:
                print(f"\r{line}", end="", file=out, flush=True)
            elif ready != said:
                print(line, file=out, flush=True)
            said = ready
            if not any(k in left for k in kernels) or not running:
                break
            time.sleep(POLL_SECONDS)
    except KeyboardInterrupt:
        if not detached:
            for c in children:
                c.kill()
        raise
    finally:
        if tty:
            print(file=out, flush=True)
    failed = [k for k in kernels if k in left]
    if failed:
        raise RayscopeError(f"could not compile {', '.join(WHAT[k] for k in failed)} "
                            f"(python -m rayscope.core.render.prepare {' '.join(failed)} shows why)")
    return time.perf_counter() - start_time


def run(out=None):
    """`rayscope prepare`: every kernel compiled now, in the foreground, with a progress line;
    says how long it took and where the kernels are. Returns the seconds."""
    out = out or sys.stderr
    if not missing():
        print(f"rayscope: every kernel is compiled already, in {kernel_cache.own_dir()}", file=out)
        return 0.0
    seconds = wait_for(KERNELS, out, detached=False)
    print(f"rayscope: {len(KERNELS)} kernels compiled in {seconds:.0f} s, into {kernel_cache.own_dir()}", file=out)
    return seconds


if __name__ == "__main__":
    try:
        os.nice(int(os.environ.get("RAYSCOPE_PREPARE_NICE", CHILD_NICE)))
    except (OSError, AttributeError, ValueError):
        pass
    for kernel in sys.argv[1:]:
        compile_kernel(kernel)
