"""The inspector's kernel as the explain layer calls it (core/explain/ray_tree.py).

One name for the one-sample recorder, so that how it is run is decided here and nowhere else:
compiled where numba has it in its cache (or this process has it loaded), else the kernel's own
Python code run uncompiled, so that a click on a first start is answered at once (a few tenths
of a second for a pixel of the lecture scene) instead of after a compile of a minute or more.

The uncompiled code is the same source files: kernels/*.py executed a second time as plain
Python, with `numba.njit` as a decorator that returns the function itself (what numba does under
NUMBA_DISABLE_JIT, but for these modules only: the process's compiled kernels and any compile
under way are untouched). Only what is called on the inspector's path runs there: it calls no
intrinsic (kernels/atomic.py, borrow.py), which has no Python form. Its numbers are the
compiled kernel's, bit for bit (tests/test_inspect_now.py): the kernels use no fastmath, so the
compiled code rounds every operation as Python does.
"""
import builtins
import threading
import types
from pathlib import Path

from rayscope.core.render import kernel_cache
from rayscope.core.render.kernels import render as _compiled

KERNELS = Path(_compiled.__file__).parent
UNCOMPILED = "rayscope.core.render.kernels_uncompiled"     # the second copy's package name
_lock = threading.Lock()


def _njit(*args, **options):
    """numba.njit for the uncompiled copy: @njit and @njit(...) leave the function as it is."""
    if len(args) == 1 and callable(args[0]) and not options:
        return args[0]
    return lambda f: f


_FAKE_NUMBA = types.SimpleNamespace(njit=_njit, jit=_njit, prange=range)


class _Uncompiled:
    """kernels/*.py loaded again as plain Python, with `from numba import njit, prange` bound to
    _njit and range; every other import (numpy, math, numba.core, numba.extending) as usual."""

    def __init__(self):
        self.modules = {}
        self.builtins = dict(builtins.__dict__, __import__=self._import)

    def module(self, name):
        if name in self.modules:
            return self.modules[name]
        path = KERNELS / f"{name}.py"
        mod = types.ModuleType(f"{UNCOMPILED}.{name}")
        mod.__file__, mod.__package__, mod.__builtins__ = str(path), UNCOMPILED, self.builtins
        self.modules[name] = mod          # before it runs: a module that imports it back finds it
        try:
            exec(compile(path.read_text(encoding="utf-8"), str(path), "exec"), mod.__dict__)
        except BaseException:
            del self.modules[name]
            raise
        return mod

    def _import(self, name, globals=None, locals=None, fromlist=(), level=0):
        if level == 1 and name:                        # from .trace import trace_sample
            return self.module(name)
        if level == 1:                                 # from . import layout
            return types.SimpleNamespace(**{n: self.module(n) for n in fromlist})
        if level == 0 and name == "numba" and fromlist:
            return _FAKE_NUMBA
        return builtins.__import__(name, globals, locals, fromlist, level)


_uncompiled = None


def uncompiled(name="render"):
    """The uncompiled copy of kernels/`name`.py (made once, then kept)."""
    global _uncompiled
    with _lock:
        if _uncompiled is None:
            _uncompiled = _Uncompiled()
        return _uncompiled.module(name)


def compiled_ready():
    """Whether the compiled inspector runs without a compile: loaded in this process already,
    or in numba's cache for this source, Python and numba (kernel_cache.is_cached)."""
    return bool(_compiled.inspect_sample.signatures) or kernel_cache.is_cached("inspect_sample")


def inspect_sample(packed, method, precision, aa, i, j, p, q, rec, rec_lights):
    """kernels/render.py's inspect_sample: compiled when that needs no compile, else uncompiled."""
    kernel = _compiled.inspect_sample if compiled_ready() else uncompiled().inspect_sample
    return kernel(packed, method, precision, aa, i, j, p, q, rec, rec_lights)


__all__ = ["inspect_sample", "compiled_ready", "uncompiled"]
