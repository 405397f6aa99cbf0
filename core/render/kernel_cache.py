"""Where numba keeps the compiled kernels, and whether it would load them from there.

The folder is named after a hash of the kernel sources: numba does not notice when a
kernel's callees in other files change, so a changed kernel gets a fresh cache of its
own. Inside it numba keeps one subfolder per source folder (so per install: a clone, an
editable install and a `pip install .` each have their own) and one index per kernel and
Python version, which it reads only if it was written by the same numba for the same source.

"Cached" here means what numba itself would load: is_cached reads that index with numba's
own reader and looks for an entry for this source's bytecode and this machine's CPU. Pruning
removes only this install's and this Python's entries of older kernel sources.
"""
import hashlib
import importlib
import os
import sys
from pathlib import Path

KERNELS = Path(__file__).parent / "kernels"
PACKAGE = "rayscope.core.render.kernels"
# the module of each kernel that is compiled on its own (prepare.py's names)
MODULES = {"render_rows": "render", "render_terms": "render", "inspect_sample": "render",
           "record_rows": "relight", "shade_rows": "relight", "record_paths": "retrace", "retrace_rows": "retrace"}
PY_TAG = f"py{sys.version_info[0]}{sys.version_info[1]}"       # numba's tag in its cache files' names


def cache_root():
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "rayscope" / "numba"


def source_hash():
    digest = hashlib.sha1()
    for path in sorted(KERNELS.glob("*.py")):
        digest.update(path.read_bytes())
    return digest.hexdigest()[:12]


def cache_dir():
    return cache_root() / source_hash()


def active_dir():
    """The folder numba writes to: NUMBA_CACHE_DIR (set by rayscope.core unless the user did)."""
    return Path(os.environ.get("NUMBA_CACHE_DIR", cache_dir()))


def install_subdir():
    """numba's subfolder for this install's kernels (its get_suitable_cache_subpath)."""
    folder = os.path.abspath(KERNELS)
    return f"{os.path.basename(folder)}_{hashlib.sha1(folder.encode()).hexdigest()}"


def own_dir():
    """This install's folder of numba's cache: where its kernels, and its compile locks, are."""
    return active_dir() / install_subdir()


def _dispatcher(kernel):
    if kernel not in MODULES:
        raise ValueError(f"no kernel {kernel!r}")
    return getattr(importlib.import_module(f"{PACKAGE}.{MODULES[kernel]}"), kernel)


def is_cached(kernel):
    """Whether numba would load `kernel` (a name of MODULES) from the cache rather than compile
    it: an index in this install's folder of active_dir(), for this Python, written by this numba
    for this source (numba's own reader checks the last two), holding an entry for the kernel's
    bytecode on this CPU. Anything unexpected (another numba's internals) counts as not cached:
    the caller then takes the path that does not wait for a compile."""
    try:
        from numba.core.caching import IndexDataCacheFile
        from numba.core.registry import cpu_target
        cache = _dispatcher(kernel)._cache
        locator = cache._impl.locator
        index = IndexDataCacheFile(str(active_dir() / locator.get_suitable_cache_subpath(locator._py_file)),
                                   cache._impl.filename_base, locator.get_source_stamp())._load_index()
        if not index:
            return False
        magic = cpu_target.target_context.codegen().magic_tuple()
        code = hashlib.sha256(cache._py_func.__code__.co_code).hexdigest()
        return any(key[1] == magic and key[2][0] == code for key in index)
    except Exception:
        return False


def prune_stale(keep):
    """Remove this install's cache files for this Python from the folders of kernel sources
    other than `keep` (older sources of this install). Another install's subfolder, and another
    Python's files, are left alone: they may be in use."""
    root, own = cache_root(), install_subdir()
    if not root.is_dir():
        return
    for folder in root.iterdir():
        mine = folder / own
        if folder == keep or not mine.is_dir():
            continue
        for f in mine.iterdir():
            if f".{PY_TAG}." in f.name or f.name.startswith(f"prepare-{PY_TAG}-"):
                f.unlink(missing_ok=True)
        for empty in (mine, folder):
            try:
                empty.rmdir()                 # only when nothing else is left in it
            except OSError:
                break


def prune_once():
    """Prune on the first start of new kernel sources in this install (core/__init__.py)."""
    keep = cache_dir()
    if not (keep / install_subdir()).is_dir():
        prune_stale(keep)

