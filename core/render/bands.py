"""Build the canvas bands of kernels/bands.py for a scene's spheres and camera, in numpy: no
compile before a first image (the numpy renderer's, while the kernels compile, packs the scene
too). The same arithmetic as kernels/bands.canvas_range and band_of, each operation correctly
rounded as there.

A drag packs the scene again at every step: the bands of the last geometry are kept, and where
at most MOVED_MAX spheres moved, only their entries are taken out and put in where they are now
(the same lists as a build's)."""
import numpy as np

from rayscope.core.render.kernels.bands import BANDS, PLANE_PAD
from rayscope.core.render.kernels.layout import CX, CZ, RADIUS


MOVED_MAX = 8             # spheres moved since the last bands (a drag) that are moved in them

_last = None              # (E, s, geometry, first, last, start, items) of the last bands made


def bands(E, s, spheres):
    """build_bands(E, s, spheres), from the last bands where at most MOVED_MAX spheres moved."""
    global _last
    geometry = spheres[:, CX:RADIUS + 1]
    held = _last
    if held is not None and np.array_equal(held[0], E) and held[1] == s and held[2].shape == geometry.shape:
        moved = np.flatnonzero((held[2] != geometry).any(axis=1))
        if len(moved) <= MOVED_MAX:
            first, last, start, items = held[3].copy(), held[4].copy(), held[5], held[6]
            first[moved], last[moved] = sphere_bands(E, s, spheres[moved])
            for k in moved:
                start, items = moved_in(start, items, int(k), (held[3][k], held[4][k]), (first[k], last[k]))
            _last = (E.copy(), s, geometry.copy(), first, last, start, items)
            return start, items
    first, last = sphere_bands(E, s, spheres)
    start, items = listed(first, last)
    _last = (E.copy(), s, geometry.copy(), first, last, start, items)
    return start, items


def moved_in(start, items, k, was, now):
    """The lists with sphere k taken out of bands was[0]..was[1] and put in now[0]..now[1], each
    list in ascending index as a build makes it."""
    if was == now:
        return start, items
    old, new = set(range(was[0], was[1] + 1)), set(range(now[0], now[1] + 1))
    gone, came = (np.array(sorted(b), np.int64) for b in (old - new, new - old))
    at = lambda bs: np.array([start[b] + np.searchsorted(items[start[b]:start[b + 1]], k) for b in bs], np.int64)
    change = np.zeros(BANDS + 1, np.int64)
    items = np.delete(items, at(gone))                  # (k's place in each band it leaves)
    change[gone + 1] -= 1
    start = start + np.cumsum(change)
    items = np.insert(items, at(came), k)               # (and where it goes in each it reaches)
    change[:] = 0
    change[came + 1] += 1
    return start + np.cumsum(change), items


def build_bands(E, s, spheres):
    """(start, items): band b lists spheres items[start[b]:start[b + 1]], in ascending index.
    A sphere is listed where its box, grown by twice the row pass's plane pad, projects (the
    plane test passes only where the plane meets that box, and a point of the box in a row's
    plane is seen at that row's height); everywhere where the box has no projection."""
    return listed(*sphere_bands(E, s, spheres))


def sphere_bands(E, s, spheres):
    """(first, last): the bands each sphere is listed in."""
    with np.errstate(all="ignore"):                 # a sphere of radius 1e300: inf, then every band
        C, r = spheres[:, CX:CZ + 1], spheres[:, RADIUS]
        f = np.sqrt((E[0] - C[:, 0]) ** 2 + (E[1] - C[:, 1]) ** 2 + (E[2] - C[:, 2]) ** 2)
        lo, hi = canvas_y_range(E, C, r + 2 * PLANE_PAD * (r + f))
        seen = lo <= hi
        first = np.where(seen, band_of(s, hi), 0)
        last = np.where(seen, band_of(s, lo), BANDS - 1)
    return first, last


def listed(first, last):
    """build_bands' lists from each sphere's first and last band."""
    # each sphere's bands, in index order; a stable sort by band keeps the index order in each
    counts = last - first + 1
    sphere = np.repeat(np.arange(len(first), dtype=np.int32), counts)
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
