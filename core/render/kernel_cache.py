"""Where numba keeps the compiled kernels, and whether they are there yet.

The folder is named after a hash of the kernel sources: numba does not notice when a
kernel's callees in other files change, so a changed kernel gets a fresh cache of its
own, and the folders of older kernels are removed.
"""
import hashlib
import os
import shutil
from pathlib import Path

KERNELS = Path(__file__).parent / "kernels"


def cache_root():
    return Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "rayscope" / "numba"


def cache_dir():
    digest = hashlib.sha1()
    for path in sorted(KERNELS.glob("*.py")):
        digest.update(path.read_bytes())
    return cache_root() / digest.hexdigest()[:12]


def active_dir():
    """The folder numba writes to: NUMBA_CACHE_DIR (set by rayscope.core unless the user did)."""
    return Path(os.environ.get("NUMBA_CACHE_DIR", cache_dir()))


def is_cached(kernel):
    """Whether `kernel` (a function name in core/render/kernels, e.g. 'render_rows') has been
    compiled into the cache, so that starting it is a load, not a compile."""
    return any(active_dir().glob(f"**/*.{kernel}-*.nbi"))


def prune_stale(keep):
    """Remove the cache folders of kernel sources that no longer exist."""
    root = cache_root()
    if not root.is_dir():
        return
    for folder in root.iterdir():
        if folder.is_dir() and folder != keep:
            shutil.rmtree(folder, ignore_errors=True)
