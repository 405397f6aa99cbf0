"""Build the canvas bands of kernels/bands.py for a scene's spheres and camera, in numpy: no
compile before a first image (the numpy renderer's, while the kernels compile, packs the scene
too). The same arithmetic as kernels/bands.canvas_range and band_of, each operation correctly
rounded as there."""
import numpy as np

from rayscope.core.render.kernels.bands import BANDS, PLANE_PAD
from rayscope.core.render.kernels.layout import CX, CY, CZ, RADIUS


def build_bands(E, s, spheres):
    """(start, items): band b lists spheres items[start[b]:start[b + 1]], in ascending index.
    A sphere is listed where its box, grown by twice the row pass's plane pad, projects (the
    plane test passes only where the plane meets that box, and a point of the box in a row's
    plane is seen at that row's height); everywhere where the box has no projection."""
    with np.errstate(all="ignore"):                 # a sphere of radius 1e300: inf, then every band
        C, r = spheres[:, CX:CZ + 1], spheres[:, RADIUS]
        f = np.sqrt((E[0] - C[:, 0]) ** 2 + (E[1] - C[:, 1]) ** 2 + (E[2] - C[:, 2]) ** 2)
        lo, hi = canvas_y_range(E, C, r + 2 * PLANE_PAD * (r + f))
        seen = lo <= hi
        first = np.where(seen, band_of(s, hi), 0)
        last = np.where(seen, band_of(s, lo), BANDS - 1)
    # each sphere's bands, in index order; a stable sort by band keeps the index order in each
    counts = last - first + 1
    sphere = np.repeat(np.arange(len(r), dtype=np.int32), counts)
    band = np.repeat(first, counts) + np.arange(counts.sum()) - np.repeat(np.cumsum(counts) - counts, counts)
    start = np.zeros(BANDS + 1, np.int64)
    np.cumsum(np.bincount(band, minlength=BANDS), out=start[1:])
    # (as 16-bit integers numpy's stable sort is a radix sort)
    return start, sphere[np.argsort(band.astype(np.int16), kind="stable")]


def canvas_y_range(E, C, r):
    """kernels/bands.canvas_range(E, C, r, 1) of every sphere: (lo, hi), lo > hi where none."""
    if E[2] > 0:
        z_near, z_far, gap = C[:, 2] + r, C[:, 2] - r, E[2] - (C[:, 2] + r)
    else:
        z_near, z_far, gap = C[:, 2] - r, C[:, 2] + r, (C[:, 2] - r) - E[2]
    ys = [E[1] + (Y - E[1]) * E[2] / (E[2] - Z) for Y in (C[:, 1] - r, C[:, 1] + r) for Z in (z_near, z_far)]
    lo, hi = np.minimum.reduce(ys), np.maximum.reduce(ys)
    none = ~(gap > PLANE_PAD * (abs(E[2]) + np.abs(C[:, 2]) + r))
    return np.where(none, 1.0, lo), np.where(none, 0.0, hi)


def band_of(s, y):
    """kernels/bands.band_of for an array of heights."""
    return np.floor(np.minimum(np.maximum((s / 2 - y) / s * BANDS, 0.0), BANDS - 1.0)).astype(np.int64)
