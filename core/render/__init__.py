"""Rendering: the model packed once into flat arrays (pack, bvh), the numba kernels (kernels/),
the image a whole scene at a time or in progressive passes, and the PNG it is written to."""
