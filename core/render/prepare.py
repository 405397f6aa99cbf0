"""Compile the kernels in other processes, so that a first start shows images at once.

numba compiles a kernel in the process that first calls it and holds the interpreter while it
does. Run here in child processes, the compile keeps the window's event loop free and the
window's seven kernels compile in two children; the children write numba's on-disk cache
(kernel_cache.py), from which the caller then loads the kernels in about a second.
`python -m rayscope.core.render.prepare KERNEL...` is the child; `rayscope prepare` (run())
compiles every kernel in the foreground with a progress line.

No child is left as a zombie or leaves its lock file: a thread of the parent waits for each child
(and then removes its lock), the child removes its own lock when it ends (also on SIGTERM), and a
lock whose process is gone is removed by whoever finds it. end_children() ends this process's
children (the window calls it when it closes). What a compile takes is not a fixed figure: each
child writes how long its kernels took (COMPILE_TIMES, in the cache folder) and the messages say
that as the estimate, beside the kernels ready and the seconds so far.
"""
import json
import os
import signal
import subprocess
import sys
import threading
import time

from rayscope.core.render import kernel_cache

RENDER, TERMS, INSPECT = "render_rows", "render_terms", "inspect_sample"
RECORD, SHADE = "record_rows", "shade_rows"          # relight.py (after INSPECT: the record calls it)
PATHS, RETRACE = "record_paths", "retrace_rows"      # retrace.py (so do these)
KERNELS = (RENDER, TERMS, INSPECT, RECORD, SHADE, PATHS, RETRACE)
WHAT = {RENDER: "the render kernel", TERMS: "the term views' kernel", INSPECT: "the inspector's kernel",
        RECORD: "the shading record's kernel", SHADE: "the shading kernel", PATHS: "the rays' record kernel",
        RETRACE: "the moved spheres' kernel"}
# The two children's shares: the render kernel alone, the others together (they share callees,
# compiled once in a process)
GROUPS = ((RENDER,), (TERMS, INSPECT, RECORD, SHADE, PATHS, RETRACE))
CHILD_NICE = 10          # the compiling children yield the cores to the window
STALE_SECONDS = 900      # a compile takes one to three minutes
POLL_SECONDS = 0.5
COMPILE_TIMES = "compile-seconds.json"      # in kernel_cache.active_dir(): each group's last compile
_OWN = []                                   # (child, its lock file) started by this process


def missing(kernels=KERNELS):
    """The kernels that numba would compile rather than load (kernel_cache.is_cached)."""
    return [k for k in kernels if not kernel_cache.is_cached(k)]


def groups_of(kernels):
    """The kernels split as GROUPS, each in its order, empty groups left out."""
    return [g for g in ([k for k in group if k in kernels] for group in GROUPS) if g]


def start(groups, detached=False, nice=True, locks=None):
    """One child process for each group of kernel names (compiled in order), at low priority.
    detached: the child outlives the caller (a command that prepares the next run). Each child is
    waited for by a thread of this process (no zombie), which then removes its lock (of `locks`)."""
    out = subprocess.DEVNULL
    env = dict(os.environ, RAYSCOPE_PREPARE_NICE=str(CHILD_NICE if nice else 0))
    children = []
    for k, group in enumerate(g for g in groups if g):
        child = subprocess.Popen([sys.executable, "-m", "rayscope.core.render.prepare", *group],
                                 stdin=subprocess.DEVNULL, stdout=out, stderr=out, env=env,
                                 start_new_session=detached)
        lock = None if locks is None else locks[k]
        _OWN.append((child, lock))
        threading.Thread(target=_reap, args=(child, lock), name="prepare-reaper", daemon=True).start()
        children.append(child)
    return children


def _reap(child, lock):
    child.wait()
    if lock is not None:
        remove_lock(lock, child.pid)


def remove_lock(lock, pid):
    """Remove `lock` when it is `pid`'s (a later child's lock of the same kernels stays)."""
    try:
        if int(lock.read_text()) == pid:
            lock.unlink()
    except (OSError, ValueError):
        pass


def end_children():
    """End every compiling child this process started (killed, waited for, its lock removed):
    the window closing leaves no compile behind."""
    for child, lock in _OWN:
        if child.poll() is None:
            child.kill()
            try:
                child.wait(timeout=10)
            except subprocess.TimeoutExpired:
                pass
        if lock is not None:
            remove_lock(lock, child.pid)
    _OWN.clear()


def lock_file(kernels):
    """Where a child compiling `kernels` leaves its pid: a file in this install's folder of the
    cache, named for this Python (another install or Python compiles its own kernels)."""
    return kernel_cache.own_dir() / f"prepare-{kernel_cache.PY_TAG}-{'-'.join(kernels)}.lock"


def compiling(kernels):
    """Whether a child, of this process or of another (a window opened before), is compiling
    `kernels` now. A lock older than STALE_SECONDS is taken for a dead one whose pid was reused;
    a lock whose process is gone is removed."""
    lock = lock_file(kernels)
    try:
        if time.time() - lock.stat().st_mtime > STALE_SECONDS:
            return False
        pid = int(lock.read_text())
    except (OSError, ValueError):
        return False                         # no lock
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        remove_lock(lock, pid)               # its process is gone: the lock is left over
        return False
    except OSError:
        return False
    return not _is_zombie(pid)


def _is_zombie(pid):
    """A child of another process that ended but was not waited for still answers kill(pid, 0)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] == "Z"
    except (OSError, IndexError):
        return False


def start_once_in_background(kernels, detached=True, nice=True):
    """Compile `kernels` in a child unless one is doing it already; the child, or None."""
    if compiling(kernels):
        return None
    lock = lock_file(kernels)
    lock.parent.mkdir(parents=True, exist_ok=True)
    child, = start([kernels], detached=detached, nice=nice, locks=[lock])
    lock.write_text(str(child.pid))
    if child.poll() is not None:             # done before the lock was written (loaded from the cache)
        remove_lock(lock, child.pid)
    return child


def start_missing(detached=True):
    """Compile every missing kernel in the background (GROUPS' children), unless a child is at
    it already; the children started."""
    return [c for c in map(start_once_in_background, groups_of(missing())) if c is not None]


# -- what a compile takes on this machine ---------------------------------------------------------

def _times_file():
    return kernel_cache.active_dir() / COMPILE_TIMES


def record_compile(kernels, seconds):
    """Keep how long the child compiling `kernels` took (its group's entry in COMPILE_TIMES)."""
    path = _times_file()
    try:
        times = json.loads(path.read_text())
    except (OSError, ValueError):
        times = {}
    times["-".join(kernels)] = round(seconds, 1)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        temporary = path.with_name(f".{path.name}.{os.getpid()}")
        temporary.write_text(json.dumps(times, indent=1))
        os.replace(temporary, path)
    except OSError:
        pass


def last_compile_seconds():
    """The seconds every kernel took on this machine's last compile (the groups compile side by
    side: the longest of them), or None where none was measured here yet."""
    try:
        times = json.loads(_times_file().read_text())
    except (OSError, ValueError):
        return None
    known = [times.get("-".join(group)) for group in GROUPS]
    known = [t for t in known if isinstance(t, (int, float))]
    return max(known) if known else None


def estimate_text():
    """The compile's estimate as the messages say it: from this machine's last compile, or that it
    is not known yet (then the messages say what is measured: kernels ready, seconds so far)."""
    seconds = last_compile_seconds()
    if seconds is None:
        return "its time on this machine not measured yet"
    return f"about {seconds:.0f} s, as the last compile on this machine took"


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
        from rayscope.core.render.light_buffer import light_buffer   # and the large scenes' light buffers
        light_buffer(packed.spheres, packed.lights)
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
    elif name in (PATHS, RETRACE):
        from rayscope.core.render.retrace import Retrace
        from rayscope.core.render.kernels.layout import CX, RADIUS
        retrace, out = Retrace(), np.zeros((1, 1, 3), np.uint8)
        speck = packed.spheres.copy()
        speck[:, RADIUS] = 1e-3                   # (a sphere that covers the canvas is not recorded)
        packed = packed._replace(spheres=speck)
        retrace.full_image(packed, out, record=False)
        moved = speck.copy()
        moved[:, CX] += 1e-3
        moved = packed._replace(spheres=moved)
        retrace.full_image(moved, out)                                      # recorded
        if name == RETRACE:
            retrace.full_image(packed, out)                                 # retraced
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
    estimate = estimate_text()
    children = [c for c in (start_once_in_background(g, detached=detached, nice=False) for g in groups) if c]
    said = None
    try:
        while True:
            running = [c for c in children if c.poll() is None] or [g for g in groups if compiling(g)]
            left = missing()
            ready, seconds = total - len(left), time.perf_counter() - start_time
            bar = "#" * (4 * ready) + "." * (4 * (total - ready))
            line = f"rayscope: [{bar}] {progress_line(ready, total)}, {seconds:.0f} s so far ({estimate})"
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


def _child(kernels):
    """The child: compile `kernels` (or load them), keep how long a real compile took, and remove
    its own lock when it ends, however it ends (SIGTERM included)."""
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    began, todo = time.perf_counter(), missing(kernels)
    try:
        for kernel in kernels:
            compile_kernel(kernel)
        if todo:
            record_compile(kernels, time.perf_counter() - began)
    finally:
        remove_lock(lock_file(kernels), os.getpid())


if __name__ == "__main__":
    try:
        os.nice(int(os.environ.get("RAYSCOPE_PREPARE_NICE", CHILD_NICE)))
    except (OSError, AttributeError, ValueError):
        pass
    _child(sys.argv[1:])
