"""Build the kernels' BVH (core/kernels/bvh.py) over a scene's spheres: surface area
heuristic, top down, nodes written in depth-first order with their skip links.

Below BVH_MIN_SPHERES the kernels loop over all spheres instead (an empty node array):
docs/performance.md gives the measured crossover. Primary rays never walk it: the row pass
(core/kernels/primary.py) culls by the row's plane instead; the tree serves the rest.
"""
from functools import lru_cache

import numpy as np

from rayscope.core.render.kernels.bvh import COUNT, ITEMS, MAX_LEAF, NODE_W, PAD_REL, SKIP
from rayscope.core.render.kernels.layout import CX, RADIUS

BVH_MIN_SPHERES = 24     # even with the loop at 20 spheres, faster from 24 on (one thread)
TRAVERSAL_COST = 4.0     # a box test, in units of a sphere test (measured: larger leaves pay)


def no_bvh():
    return np.zeros((0, NODE_W))


def bvh_nodes(spheres):
    """The node array for a packed sphere array (n, SPHERE_W), or an empty one below the threshold."""
    if spheres.shape[0] < BVH_MIN_SPHERES:
        return no_bvh()
    geometry = np.ascontiguousarray(spheres[:, :4])
    return _cached_build(geometry.tobytes(), geometry.shape[0]).copy()


@lru_cache(maxsize=8)
def _cached_build(geometry_bytes, n):
    """Built once per geometry: a change of color or finish keeps the tree."""
    geometry = np.frombuffer(geometry_bytes, dtype=np.float64).reshape(n, 4)
    return build(geometry[:, CX:CX + 3], geometry[:, RADIUS])


def build(centers, radii):
    centers = np.asarray(centers, dtype=np.float64)
    radii = np.asarray(radii, dtype=np.float64)
    pad = PAD_REL * (radii + np.abs(centers).max(axis=1))
    lo = centers - (radii + pad)[:, None]
    hi = centers + (radii + pad)[:, None]
    rows, children = [], []
    pending = [np.arange(len(radii))]
    slots = [None]                       # (parent row, 0 left / 1 right) of each pending set
    while pending:
        idx, slot = pending.pop(), slots.pop()
        me = len(rows)
        row = np.zeros(NODE_W)
        row[0:3], row[3:6] = lo[idx].min(axis=0), hi[idx].max(axis=0)
        rows.append(row)
        children.append([-1, -1])
        if slot is not None:
            children[slot[0]][slot[1]] = me
        split = best_split(idx, lo, hi, centers)
        if split is None:
            row[COUNT] = len(idx)
            row[ITEMS:ITEMS + len(idx)] = np.sort(idx)
            continue
        left, right = split
        pending += [right, left]         # left is popped first: it follows its parent
        slots += [(me, 1), (me, 0)]
    nodes = np.array(rows)
    nodes[0, SKIP] = len(rows)
    for i, (left, right) in enumerate(children):   # parents come before their children
        if left >= 0:
            nodes[left, SKIP] = right
            nodes[right, SKIP] = nodes[i, SKIP]
    return nodes


def area(lo, hi):
    e = np.maximum(hi - lo, 0.0)
    return 2.0 * (e[..., 0] * e[..., 1] + e[..., 1] * e[..., 2] + e[..., 2] * e[..., 0])


def best_split(idx, lo, hi, centers):
    """(left, right) index sets of the cheapest split by the surface area heuristic, or None
    where a leaf is cheaper (only for at most MAX_LEAF spheres)."""
    n = len(idx)
    if n == 1:
        return None
    parent = area(lo[idx].min(axis=0), hi[idx].max(axis=0))
    best = (np.inf, None, None)
    for axis in range(3):
        order = idx[np.argsort(centers[idx, axis], kind="stable")]
        left_a = area(np.minimum.accumulate(lo[order]), np.maximum.accumulate(hi[order]))
        right_a = area(np.minimum.accumulate(lo[order][::-1]), np.maximum.accumulate(hi[order][::-1]))[::-1]
        counts = np.arange(1, n)
        cost = TRAVERSAL_COST + (left_a[:-1] * counts + right_a[1:] * (n - counts)) / max(parent, 1e-300)
        m = int(np.argmin(cost))
        if cost[m] < best[0]:
            best = (cost[m], order, m + 1)
    cost, order, m = best
    if n <= MAX_LEAF and n <= cost:
        return None
    return order[:m], order[m:]
