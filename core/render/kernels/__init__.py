"""The numba kernels: they import only numpy and numba, and read the flat arrays of pack.py."""
