"""Rayscope's core: the scene language, the lighting model, the kernels and inspection.

No Qt here. Importing core points numba's on-disk cache at a folder outside the source
tree (see kernel_cache.py), unless NUMBA_CACHE_DIR is already set.
"""
import os
import sys

from rayscope.core.render import kernel_cache

if "NUMBA_CACHE_DIR" not in os.environ:
    _dir = kernel_cache.cache_dir()
    kernel_cache.prune_once()             # new kernel sources: this install's older entries are dead weight
    os.environ["NUMBA_CACHE_DIR"] = str(_dir)
    if "numba" in sys.modules:            # numba read its settings when imported, before this line: without
        # this, the kernels' cache would go to __pycache__ beside their sources, keyed by each file's own
        # time stamp, and a kernel whose callee in another file had changed would load stale code
        sys.modules["numba"].config.CACHE_DIR = str(_dir)
