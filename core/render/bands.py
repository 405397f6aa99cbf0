"""Build the canvas bands of kernels/bands.py for a scene's spheres and camera (compiled;
outside kernels/, which only read them)."""
import math

import numpy as np
from numba import njit

from rayscope.core.render.kernels.bands import BANDS, PLANE_PAD, band_of, canvas_range
from rayscope.core.render.kernels.layout import CX, CY, CZ, RADIUS


@njit(cache=True, error_model="numpy", nogil=True)
def build_bands(E, s, spheres):
    """(start, items): band b lists spheres items[start[b]:start[b + 1]], in ascending index.
    A sphere is listed where its box, grown by twice the row pass's plane pad, projects (the
    plane test passes only where the plane meets that box, and a point of the box in a row's
    plane is seen at that row's height); everywhere where the box has no projection."""
    n = spheres.shape[0]
    first = np.empty(n, np.int64)
    last = np.empty(n, np.int64)
    start = np.zeros(BANDS + 1, np.int64)
    for k in range(n):
        C = (spheres[k, CX], spheres[k, CY], spheres[k, CZ])
        r = spheres[k, RADIUS]
        f = math.sqrt((E[0] - C[0]) ** 2 + (E[1] - C[1]) ** 2 + (E[2] - C[2]) ** 2)
        lo, hi = canvas_range(E, C, r + 2 * PLANE_PAD * (r + f), 1)
        if lo <= hi:                                  # canvas y falls as the band's index grows
            first[k], last[k] = band_of(s, hi, BANDS), band_of(s, lo, BANDS)
        else:
            first[k], last[k] = 0, BANDS - 1
        for b in range(first[k], last[k] + 1):
            start[b + 1] += 1
    for b in range(BANDS):
        start[b + 1] += start[b]
    items = np.empty(start[BANDS], np.int32)
    fill = start[:BANDS].copy()
    for k in range(n):
        for b in range(first[k], last[k] + 1):
            items[fill[b]] = k
            fill[b] += 1
    return start, items
