"""The row pass (core/kernels/primary.py) gives, bit for bit, what the one-ray path computes:
the primary rays' directions, nearest hits, interaction records and lights' L, and the whole
sample traced from there, including where its culls are closest to wrong."""
import math

import numpy as np
import pytest
from numba import njit

from rayscope.core.render.kernels.hit import interaction, nearest_hit, occluder, offset_origin
from rayscope.core.render.kernels.layout import (CX, CZ, ETA, FLOAT64, G_BLOCKER, G_DIST, G_L, G_NDOTL, H_INSIDE, H_K, H_N, H_N0, H_Q, H_T, HIT_W, KA, KD, KR, KS, KT, LIGHT0_W, LIGHT_W, LREC_W, N, OR, PX, RADIUS, RAY_W, ROBUST, SPHERE_W, STACK_W)
from rayscope.core.render.bvh import build
from rayscope.core.render.kernels.local import LC_B, LC_DONE, LC_G, LC_R, LC_RAYS, LOCAL_W, row_local
from rayscope.core.render.kernels.primary import row_pass
from rayscope.core.render.kernels.records import RowRays, Tape
from rayscope.core.render.kernels.layout import SHADOW_W
from rayscope.core.render.kernels.packets import PACKET
from rayscope.core.render.light_buffer import light_buffer
from rayscope.core.render.pack import packed

BUFFER_FIELDS = ("buffer_start", "buffer_spheres", "buffer_near", "buffer_side", "buffer_moved")
from rayscope.core.render.kernels.trace import trace_sample
from rayscope.core.render.kernels.vec import dot, normalize, sub

NO_BVH = np.zeros((0, 12))


def row_xs(s, density, aa):
    return np.array([-s / 2 + (i + (p + 0.5) / aa) * s / density for i in range(density) for p in range(aa)])


def spheres_array(rows, rng=None):
    """Geometry from rows; with rng, random finishes, a third glass, a third mirrors."""
    spheres = np.zeros((len(rows), SPHERE_W))
    for k, (C, r) in enumerate(rows):
        spheres[k, CX:CZ + 1], spheres[k, RADIUS] = C, r
        spheres[k, OR:OR + 3], spheres[k, KA], spheres[k, KD], spheres[k, KS], spheres[k, N] = 0.7, 0.1, 0.6, 0.5, 40
        spheres[k, ETA] = 1.0
        if rng is not None:
            kind = rng.integers(3)
            spheres[k, KT], spheres[k, ETA] = (0.8, rng.uniform(1.1, 2.4)) if kind == 1 else (0.0, 1.0)
            spheres[k, KR] = 0.6 if kind == 2 else 0.0
    return spheres


def lights_array(points):
    lights = np.zeros((len(points), LIGHT_W))
    lights[:, PX:PX + 3] = points
    lights[:, PX + 3:] = 1.0
    return lights


@njit
def both_paths(sc, xs, y, colors, done):
    """Each sample of the row traced from the row pass (colors[0]) and by the one-ray path (colors[1]),
    both through sc.nodes (a BVH, or none); where row_local() shades it (done), its color in colors[2].
    Returns (child, how many hits lie outside the span of columns that row_pass() returns)."""
    n = xs.shape[0]
    E = sc.E
    org, dirs = np.empty((2, 3, n)), np.empty((2, 3, n))
    hits, lits = np.empty((2, HIT_W, n)), np.empty((2, sc.lights.shape[0], LIGHT0_W, n))
    row = RowRays(org, dirs, hits, lits)
    child, best_k, best_t = np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n)
    shadow_rays, blocked = np.empty((SHADOW_W, n)), np.empty(PACKET, np.int64)
    # generation 1 in the row pass only without a tree, as render_row() does
    lo, hi = row_pass(sc, xs, y, sc.nodes.shape[0] == 0, row, child, (best_k, best_t, shadow_rays, blocked))
    stack = np.empty((sc.max_level + 2, STACK_W))
    tape = Tape(np.empty((1, RAY_W)), np.empty((1, LREC_W)), False, np.empty((1, 3)), False)
    local = np.empty((LOCAL_W, n))
    row_local(sc, dirs[0], hits[0], lits[0], lo, hi, local)
    outside = 0                                       # hits outside the span (lo, hi) row_pass() returns
    for m in range(n):
        outside += (m < lo or m >= hi) and hits[0, H_K, m] >= 0
        done[m] = lo <= m < hi and local[LC_DONE, m] > 0
        if done[m]:                                   # the local color where the tree ends at the hit
            colors[2, m, 0], colors[2, m, 1], colors[2, m, 2] = local[LC_R, m], local[LC_G, m], local[LC_B, m]
            colors[2, m, 3] = local[LC_RAYS, m]
        for path in range(2):
            m0, j1 = (m, child[m]) if path == 0 else (-1, -1)
            d = (dirs[0, 0, m], dirs[0, 1, m], dirs[0, 2, m])
            r, g, b, rays, _, _ = trace_sample(E, d, sc, 0, 0, stack, tape, row, m0, j1)
            colors[path, m, 0], colors[path, m, 1], colors[path, m, 2], colors[path, m, 3] = r, g, b, rays
    return child, outside



def check_row(E, s, density, aa, y, spheres, light_points=((-100.0, 125.0, 150.0),), max_level=5, nodes=NO_BVH,
              buffered=False):
    """buffered: the shadow rays answered from light buffers (built above LIGHT_BUFFER_SPHERES)."""
    E = np.asarray(E, dtype=float)
    lights = lights_array(light_points)
    xs = row_xs(s, density, aa)
    n = len(xs)
    org, dirs = np.empty((2, 3, n)), np.empty((2, 3, n))
    hits, lits = np.empty((2, HIT_W, n)), np.empty((2, len(lights), LIGHT0_W, n))
    child, best_k, best_t = np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n)
    sc = packed(E, s, density, spheres, nodes, lights, np.array([0.2, 0.2, 0.2]), np.array([0.1, 0.2, 0.3]),
                max_level, 1 / 255)
    if buffered:
        sc = sc._replace(**dict(zip(BUFFER_FIELDS, light_buffer(spheres, lights))))
        assert sc.buffer_side > 0
    every_sphere = packed(E, s, density, spheres, NO_BVH, lights, sc.Ia, sc.bg, max_level, 1 / 255)   # occluder()'s loop
    row_pass(sc, xs, y, False, RowRays(org, dirs, hits, lits), child,
             (best_k, best_t, np.empty((SHADOW_W, n)), np.empty(PACKET, np.int64)))
    hit_count, shadows = 0, [0, 0]           # shadow rays unblocked, blocked
    for m in range(n):
        o = (E[0], E[1], E[2])
        d, _ = normalize((xs[m] - E[0], y - E[1], -E[2]))
        assert tuple(dirs[0, :, m]) == d
        k, t = nearest_hit(spheres, NO_BVH, o, d, ROBUST, FLOAT64)
        assert (hits[0, H_K, m], hits[0, H_T, m]) == (k, t), f"sample {m}"
        if k < 0:
            continue
        hit_count += 1
        Q, N0, Nn, inside = interaction(spheres, k, o, d, t)
        C, r = tuple(spheres[k, CX:CZ + 1]), spheres[k, RADIUS]
        assert hits[0, H_INSIDE, m] == inside
        for row, v in ((H_Q, Q), (H_N0, N0), (H_N, Nn)):
            assert tuple(hits[0, row:row + 3, m]) == v
        for i, P in enumerate(light_points):
            L, dist = normalize((P[0] - Q[0], P[1] - Q[1], P[2] - Q[2]))
            assert tuple(lits[0, i, G_L:G_L + 3, m]) == L
            assert (lits[0, i, G_DIST, m], lits[0, i, G_NDOTL, m]) == (dist, dot(Nn, L))
            # the shadow pass: blocked exactly where the loop over all spheres finds a blocker;
            # without a tree (shadow.row_blockers), by the same sphere
            if (len(spheres) > 1 and dist > 0 and dot(Nn, L) > 0
                    and not (inside and dot(sub(P, C), sub(P, C)) > r * r)):
                origin = offset_origin(Q, Nn, r, 1.0, FLOAT64)
                Ls, dist_s = normalize(sub(P, origin))
                if dot(Nn, Ls) > 0:
                    blocker = occluder(every_sphere, i, origin, Ls, dist_s, ROBUST, FLOAT64)
                    assert (lits[0, i, G_BLOCKER, m] >= 0) == (blocker >= 0), f"sample {m}, light {i}"
                    if not len(nodes):
                        assert lits[0, i, G_BLOCKER, m] == blocker, f"sample {m}, light {i}"
                    shadows[blocker >= 0] += 1
    colors, done = np.empty((3, n, 4)), np.zeros(n, np.bool_)
    child, outside = both_paths(sc, xs, y, colors, done)
    assert outside == 0
    np.testing.assert_array_equal(colors[0], colors[1])       # bit for bit, and the same rays cast
    np.testing.assert_array_equal(colors[2][done], colors[1][done])
    assert not (done & (child >= 0)).any()                    # only trees that end at the hit
    return hit_count, int((child >= 0).sum()), shadows, int(done.sum())


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("tree", ["none", "bvh", "buffer"])
def test_random_rows_match_the_one_ray_path(seed, tree):
    rng = np.random.default_rng(seed)
    E = (rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(20, 120))
    rows = [((rng.uniform(-40, 40), rng.uniform(-40, 40), rng.uniform(-80, 10)), rng.uniform(0.5, 15))
            for _ in range(12)]
    rows += [((rng.uniform(-40, 40), rng.uniform(-40, 40), E[2] + rng.uniform(-3, 3)), 2.0),   # across
             ((rng.uniform(-40, 40), rng.uniform(-40, 40), E[2] + 20), 5.0)]                    # the eye plane, behind
    if seed % 2:                                                  # the eye on the other side of the canvas
        E = (E[0], E[1], -E[2])
        rows = [((x, y, -z), r) for (x, y, z), r in rows]
    rows.append(((0.0, -1e4 - 20, -30.0), 1e4))                  # a ground sphere
    rows.append(((0.0, 0.0, -1e7), 3.0))                          # small and far away
    rows.append(rows[3])                                          # a tie: the lower index wins
    spheres = spheres_array(rows, rng)
    lights = [tuple(rng.uniform(-150, 150, 3)) for _ in range(2)] + [rows[0][0], (1e150, 0.0, 0.0)]
    # (one at a centre; one so far that normalize() takes its guarded form)
    nodes = build(spheres[:, CX:CZ + 1], spheres[:, RADIUS]) if tree != "none" else NO_BVH
    counts = [check_row(E, 60.0, 40, 2, y, spheres, lights, nodes=nodes, buffered=tree == "buffer")
              for y in np.linspace(-29, 29, 15)]
    assert sum(h for h, _, _, _ in counts) > 0 and (tree != "none" or sum(c for _, c, _, _ in counts) > 0)
    assert sum(d for _, _, _, d in counts) > 0                    # samples shaded by row_local()
    assert min(sum(s[b] for _, _, s, _ in counts) for b in (0, 1)) > 0


@pytest.mark.parametrize("side", [1 - 1e-9, 1.0, 1 + 1e-9])
def test_sphere_touching_the_rows_plane(side):
    """A sphere at distance r·side from the plane of row y's rays, next to sample 120's ray:
    grazed by it, or just missed."""
    E, y, s, density = np.array([3.0, -2.0, 80.0]), 7.5, 60.0, 200
    normal = np.array([0.0, E[2], y - E[1]]) / math.hypot(E[2], y - E[1])
    d, _ = normalize((row_xs(s, density, 1)[120] - E[0], y - E[1], -E[2]))
    r = 4.0
    C = E + 90.0 * np.array(d) + normal * r * side
    hits, _, _, _ = check_row(E, s, density, 1, y, spheres_array([(tuple(C), r)]))
    assert (hits > 0) == (side < 1)


def test_hits_on_spheres_too_small_for_the_direct_normal():
    """|Q - C|² below 1e-290: the row pass must take normalize()'s guarded form for these hits
    (and only these), as interaction() does, next to hits that need none."""
    x_mid = row_xs(2.0, 11, 1)[5]                  # the ray through the middle sample, along -z
    spheres = spheres_array([((x_mid, 0.0, -5.0), 1e-150), ((x_mid, 0.0, -8.0), 1e-200), ((0.6, 0.0, -9.0), 1.0)])
    check_row((x_mid, 0.0, 10.0), 2.0, 11, 1, 0.0, spheres)


def test_eye_on_the_canvas_plane():
    """E on z = 0: every direction of a row through the eye's height is degenerate, or nearly."""
    spheres = spheres_array([((0.0, 0.0, 0.0), 5.0), ((20.0, 0.0, 0.0), 2.0)])
    for y in (0.0, 1e-300, 3.0):
        check_row((-40.0, 0.0, 0.0), 60.0, 30, 1, y, spheres)
