"""Rayscope's core: the scene language, the lighting model, the kernels and inspection.

No Qt here. Importing core points numba's on-disk cache at a folder outside the source
tree, named after a hash of the kernel sources: numba does not notice when a kernel's
callees in other files change, so a changed kernel gets a fresh cache of its own.
"""
import hashlib
import os
from pathlib import Path


def _kernel_cache_dir():
    digest = hashlib.sha1()
    for path in sorted((Path(__file__).parent / "kernels").glob("*.py")):
        digest.update(path.read_bytes())
    base = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "rayscope" / "numba"
    return str(base / digest.hexdigest()[:12])


os.environ.setdefault("NUMBA_CACHE_DIR", _kernel_cache_dir())
