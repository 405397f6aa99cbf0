"""Build the kernels' BVH (core/kernels/bvh.py) over a scene's spheres: binned surface area
heuristic, top down, compiled (bvh_build.py), nodes written in depth-first order with
their skip links.

Below BVH_MIN_SPHERES the kernels loop over all spheres instead (an empty node array):
docs/performance.md gives the measured crossover. Primary rays never walk it: the row pass
(core/kernels/primary.py) takes its canvas band's spheres instead (core/render/bands.py), and in
large scenes the shadow rays ask the light buffers (core/render/light_buffer.py); the tree
serves the rest.
"""
from collections import OrderedDict

import numpy as np

from rayscope.core.render.kernels.bvh import NODE_W, PAD_REL
from rayscope.core.render.bvh_build import build_nodes, refit_nodes
from rayscope.core.render.kernels.layout import CX, RADIUS

BVH_MIN_SPHERES = 24     # even with the loop at 20 spheres, faster from 24 on (one thread)
TRAVERSAL_COST = 4.0     # a box test, in units of a sphere test (measured: larger leaves pay)
REFIT_MAX = 8            # a new geometry that moves at most this many spheres of the last one
                         # (a drag) refits the last tree instead of building one
CACHED = 8               # trees kept, by geometry: a change of color or finish keeps the tree
CACHED_BYTES = 64e6      # and at most this much of them (the newest always)
BIG = np.finfo(np.float64).max

_trees = OrderedDict()   # geometry bytes -> (geometry, nodes, lo, hi: the spheres' boxes), the newest last


def no_bvh():
    return np.zeros((0, NODE_W))


def boxes(centers, radii):
    """Each sphere's padded box (lo, hi), clamped to the largest float: finite for any finite sphere."""
    centers = np.asarray(centers, dtype=np.float64)
    radii = np.asarray(radii, dtype=np.float64)
    with np.errstate(over="ignore"):
        reach = radii + PAD_REL * (radii + np.abs(centers).max(axis=1))
        lo = np.clip(centers - reach[:, None], -BIG, BIG)
        hi = np.clip(centers + reach[:, None], -BIG, BIG)
    return lo, hi


def build(centers, radii):
    lo, hi = boxes(centers, radii)
    if len(lo) == 0:
        return no_bvh()
    return build_nodes(lo, hi, TRAVERSAL_COST)


def refit(nodes, centers, radii):
    """`nodes` (a copy) with every box made again for the moved spheres: the same tree."""
    lo, hi = boxes(centers, radii)
    return refit_nodes(nodes.copy(), lo, hi)


def bvh_nodes(spheres):
    """The node array for a packed sphere array (n, SPHERE_W), or an empty one below the threshold."""
    if spheres.shape[0] < BVH_MIN_SPHERES:
        return no_bvh()
    geometry = np.ascontiguousarray(spheres[:, :4])
    key = geometry.tobytes()
    if key in _trees:
        _trees.move_to_end(key)
        return _trees[key][1].copy()
    tree = None
    if _trees:
        last, last_nodes, lo, hi = next(reversed(_trees.values()))
        if last.shape == geometry.shape:
            moved = np.flatnonzero((last != geometry).any(axis=1))
            if len(moved) <= REFIT_MAX:             # only the moved spheres' boxes made again
                lo, hi = lo.copy(), hi.copy()
                lo[moved], hi[moved] = boxes(geometry[moved, CX:CX + 3], geometry[moved, RADIUS])
                tree = refit_nodes(last_nodes.copy(), lo, hi), lo, hi
    if tree is None:
        lo, hi = boxes(geometry[:, CX:CX + 3], geometry[:, RADIUS])
        tree = build_nodes(lo, hi, TRAVERSAL_COST), lo, hi
    _trees[key] = (geometry, *tree)
    while len(_trees) > CACHED or (len(_trees) > 1 and sum(sum(a.nbytes for a in t) for t in _trees.values()) > CACHED_BYTES):
        _trees.popitem(last=False)
    return tree[0].copy()
