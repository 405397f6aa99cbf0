"""The numba kernels: they import only numpy and numba, and read the flat arrays of pack.py."""
from . import fast_inline  # noqa: F401  (numba inlines faster: fast_inline.py)
