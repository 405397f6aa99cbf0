"""The BVH of kernels/bvh.py built and refitted in compiled code (outside kernels/: the kernels do not call it, and a change here
recompiles only it): binned surface area heuristic,
top down, nodes in depth-first order with their skip links (the layout bvh.py walks).

Every sphere's box lo, hi is finite (core/render/bvh.py clamps it to the largest float), and every
size is taken as a half (hi/2 - lo/2), so no extent overflows and no area is inf or nan, however
far or large a sphere is: a finite scene always gets a tree.
"""
import numpy as np
from numba import njit

from rayscope.core.render.kernels.bvh import COUNT, ITEMS, MAX_LEAF, NODE_W, SKIP

BINS = 32                # bins per axis: the split lies on a bin's edge


@njit(cache=True, error_model="numpy", inline="always")
def half_area(lo, hi, scale):
    """A box's surface area over 8·scale² (scale: the parent's largest half extent), from half extents."""
    x = (hi[0] * 0.5 - lo[0] * 0.5) / scale
    y = (hi[1] * 0.5 - lo[1] * 0.5) / scale
    z = (hi[2] * 0.5 - lo[2] * 0.5) / scale
    return x * y + y * z + z * x


@njit(cache=True, error_model="numpy", nogil=True)
def build_nodes(lo, hi, traversal_cost):
    """The node array over the spheres' boxes lo, hi (n, 3): a leaf holds at most MAX_LEAF spheres
    (any set that small is a leaf: its test costs no more than TRAVERSAL_COST box tests); a larger
    set is split where the binned SAH cost TRAVERSAL_COST + (A_left·n_left + A_right·n_right)/A is
    least, and in half where the centres do not spread. The sets are ranges of `order`, and the
    boxes are kept in the same order (box[m] is sphere order[m]'s), so every pass reads memory in turn."""
    n = lo.shape[0]
    order = np.arange(n)
    box = np.empty((n, 9))                # lo (3), hi (3), centre (3, as halves: none overflows)
    for k in range(n):
        for a in range(3):
            box[k, a] = lo[k, a]
            box[k, 3 + a] = hi[k, a]
            box[k, 6 + a] = lo[k, a] * 0.5 + hi[k, a] * 0.5
    bins = np.empty((n, 3), np.int64)     # box[m]'s bin on each axis, in the set being split
    nodes = np.zeros((max(2 * n - 1, 1), NODE_W))
    children = np.full((nodes.shape[0], 2), -1, np.int64)
    # pending sets: order[start:end], the parent's row and which child (0 left, 1 right)
    stack = np.empty((2 * n + 2, 4), np.int64)
    stack[0] = (0, n, -1, 0)
    top, rows = 1, 0
    bin_count = np.zeros((3, BINS), np.int64)
    bin_box = np.empty((3, BINS, 6))
    left = np.empty(6)
    right = np.empty(6)
    right_area = np.empty(BINS)
    c_lo = np.empty(3)
    c_hi = np.empty(3)
    to_bin = np.empty(3)
    while top > 0:
        top -= 1
        start, end, parent, side = stack[top]
        me = rows
        rows += 1
        if parent >= 0:
            children[parent, side] = me
        count = end - start
        for a in range(3):
            nodes[me, a] = np.inf
            nodes[me, 3 + a] = -np.inf
            c_lo[a] = np.inf
            c_hi[a] = -np.inf
        for m in range(start, end):
            for a in range(3):
                nodes[me, a] = min(nodes[me, a], box[m, a])
                nodes[me, 3 + a] = max(nodes[me, 3 + a], box[m, 3 + a])
                c_lo[a] = min(c_lo[a], box[m, 6 + a])
                c_hi[a] = max(c_hi[a], box[m, 6 + a])
        if count <= MAX_LEAF:
            nodes[me, COUNT] = count
            for m in range(start + 1, end):       # the leaf's spheres in index order
                k, j = order[m], m
                while j > start and order[j - 1] > k:
                    order[j] = order[j - 1]
                    j -= 1
                order[j] = k
            for m in range(count):
                nodes[me, ITEMS + m] = order[start + m]
            continue
        scale = 0.0
        for a in range(3):
            scale = max(scale, nodes[me, 3 + a] * 0.5 - nodes[me, a] * 0.5)
        if not scale > 0.0:
            scale = 1.0
        parent_area = max(half_area(nodes[me, 0:3], nodes[me, 3:6], scale), 1e-300)
        # the centres into BINS bins per axis, each bin's count and box
        for a in range(3):
            extent = c_hi[a] * 0.5 - c_lo[a] * 0.5
            to_bin[a] = BINS / extent if extent > 0.0 else 0.0
        bin_count[:] = 0
        bin_box[:, :, 0:3] = np.inf
        bin_box[:, :, 3:6] = -np.inf
        for m in range(start, end):
            for a in range(3):
                b = min(int((box[m, 6 + a] * 0.5 - c_lo[a] * 0.5) * to_bin[a]), BINS - 1)
                bins[m, a] = b
                bin_count[a, b] += 1
                for c in range(3):
                    bin_box[a, b, c] = min(bin_box[a, b, c], box[m, c])
                    bin_box[a, b, 3 + c] = max(bin_box[a, b, 3 + c], box[m, 3 + c])
        best_cost, best_axis, best_bin = np.inf, -1, 0
        for a in range(3):
            if to_bin[a] == 0.0:
                continue
            right[0:3] = np.inf
            right[3:6] = -np.inf
            right_n = 0
            for b in range(BINS - 1, 0, -1):      # right_area[b]: bins b.. together, times their count
                for c in range(3):
                    right[c] = min(right[c], bin_box[a, b, c])
                    right[3 + c] = max(right[3 + c], bin_box[a, b, 3 + c])
                right_n += bin_count[a, b]
                right_area[b] = half_area(right[0:3], right[3:6], scale) * right_n if right_n else 0.0
            left[0:3] = np.inf
            left[3:6] = -np.inf
            left_n = 0
            for b in range(BINS - 1):             # the split after bin b
                for c in range(3):
                    left[c] = min(left[c], bin_box[a, b, c])
                    left[3 + c] = max(left[3 + c], bin_box[a, b, 3 + c])
                left_n += bin_count[a, b]
                if left_n == 0 or left_n == count:
                    continue
                cost = traversal_cost + (half_area(left[0:3], left[3:6], scale) * left_n + right_area[b + 1]) / parent_area
                if cost < best_cost:
                    best_cost, best_axis, best_bin = cost, a, b
        split = start + count // 2
        if best_axis >= 0:                        # partition: the bins up to best_bin first
            i, j = start, end - 1
            while i <= j:
                if bins[i, best_axis] <= best_bin:
                    i += 1
                else:
                    order[i], order[j] = order[j], order[i]
                    for c in range(9):
                        box[i, c], box[j, c] = box[j, c], box[i, c]
                    for c in range(3):
                        bins[i, c], bins[j, c] = bins[j, c], bins[i, c]
                    j -= 1
            split = i
        stack[top] = (split, end, me, 1)          # the right set waits: the left follows its parent
        stack[top + 1] = (start, split, me, 0)
        top += 2
    nodes = nodes[:rows].copy()
    nodes[0, SKIP] = rows
    for i in range(rows):                         # parents come before their children
        l, r = children[i, 0], children[i, 1]
        if l >= 0:
            nodes[l, SKIP] = r
            nodes[r, SKIP] = nodes[i, SKIP]
    return nodes


@njit(cache=True, error_model="numpy", nogil=True)
def refit_nodes(nodes, lo, hi):
    """Every box of `nodes` made again from the spheres' boxes lo, hi, the tree kept: children
    follow their parents, so one pass from the last node back sees each child before its parent
    (an inner node's children are i + 1 and the skip of i + 1)."""
    for i in range(nodes.shape[0] - 1, -1, -1):
        count = int(nodes[i, COUNT])
        for a in range(3):
            nodes[i, a] = np.inf
            nodes[i, 3 + a] = -np.inf
        if count:
            for m in range(count):
                k = int(nodes[i, ITEMS + m])
                for a in range(3):
                    nodes[i, a] = min(nodes[i, a], lo[k, a])
                    nodes[i, 3 + a] = max(nodes[i, 3 + a], hi[k, a])
        else:
            for child in (i + 1, int(nodes[i + 1, SKIP])):
                for a in range(3):
                    nodes[i, a] = min(nodes[i, a], nodes[child, a])
                    nodes[i, 3 + a] = max(nodes[i, 3 + a], nodes[child, 3 + a])
    return nodes
