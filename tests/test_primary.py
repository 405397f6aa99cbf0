"""The row pass for primary rays (core/kernels/primary.py) gives, bit for bit, the directions,
nearest hits, interaction records and lights' L of the one-ray path, including where its
plane cull is closest to wrong."""
import math

import numpy as np
import pytest

from core.kernels.hit import interaction, nearest_hit
from core.kernels.layout import (CX, CY, CZ, FLOAT64, G_DIST, G_L, G_NDOTL, H_INSIDE, H_K, H_N, H_N0, H_Q,
                                 H_T, HIT_W, LIGHT0_W, LIGHT_W, PX, RADIUS, ROBUST, SPHERE_W)
from core.kernels.primary import row_directions, row_hits, row_interactions, row_lights
from core.kernels.vec import dot, normalize

NO_BVH = np.zeros((0, 12))


def row_xs(s, density, aa):
    return np.array([-s / 2 + (i + (p + 0.5) / aa) * s / density for i in range(density) for p in range(aa)])


def spheres_array(rows):
    spheres = np.zeros((len(rows), SPHERE_W))
    for k, (C, r) in enumerate(rows):
        spheres[k, CX:CZ + 1], spheres[k, RADIUS] = C, r
    return spheres


def check_row(E, s, density, aa, y, spheres, light_points=((-100.0, 125.0, 150.0),)):
    E = np.asarray(E, dtype=float)
    lights = np.zeros((len(light_points), LIGHT_W))
    lights[:, PX:PX + 3] = light_points
    xs = row_xs(s, density, aa)
    n = len(xs)
    dx, dy, dz, best_k, best_t = np.empty(n), np.empty(n), np.empty(n), np.empty(n, np.int64), np.empty(n)
    hit0, light0 = np.empty((HIT_W, n)), np.empty((len(lights), LIGHT0_W, n))
    row_directions(E, xs, y, dx, dy, dz)
    row_hits(E, xs, y, spheres, dx, dy, dz, best_k, best_t)
    row_interactions(E, spheres, dx, dy, dz, best_k, best_t, hit0)
    row_lights(lights, hit0, light0)
    hits = 0
    for m in range(n):
        o = (E[0], E[1], E[2])
        d, _ = normalize((xs[m] - E[0], y - E[1], -E[2]))
        assert (dx[m], dy[m], dz[m]) == d
        k, t = nearest_hit(spheres, NO_BVH, o, d, ROBUST, FLOAT64)
        assert (best_k[m], best_t[m]) == (k, t), f"sample {m}"
        if k < 0:
            continue
        hits += 1
        Q, N0, N, inside = interaction(spheres, k, o, d, t)
        assert (hit0[H_K, m], hit0[H_T, m], hit0[H_INSIDE, m]) == (k, t, inside)
        for row, v in ((H_Q, Q), (H_N0, N0), (H_N, N)):
            assert tuple(hit0[row:row + 3, m]) == v
        for i, P in enumerate(light_points):
            L, dist = normalize((P[0] - Q[0], P[1] - Q[1], P[2] - Q[2]))
            assert tuple(light0[i, G_L:G_L + 3, m]) == L
            assert (light0[i, G_DIST, m], light0[i, G_NDOTL, m]) == (dist, dot(N, L))
    return hits


@pytest.mark.parametrize("seed", range(8))
def test_random_rows_match_the_one_ray_path(seed):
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
    spheres = spheres_array(rows)
    lights = [tuple(rng.uniform(-150, 150, 3)) for _ in range(2)] + [rows[0][0], (1e150, 0.0, 0.0)]
    # (one at a centre; one so far that normalize() takes its guarded form)
    hits = sum(check_row(E, 60.0, 40, 2, y, spheres, lights) for y in np.linspace(-29, 29, 15))
    assert hits > 0


@pytest.mark.parametrize("side", [1 - 1e-9, 1.0, 1 + 1e-9])
def test_sphere_touching_the_rows_plane(side):
    """A sphere at distance r·side from the plane of row y's rays, next to sample 120's ray:
    grazed by it, or just missed."""
    E, y, s, density = np.array([3.0, -2.0, 80.0]), 7.5, 60.0, 200
    normal = np.array([0.0, E[2], y - E[1]]) / math.hypot(E[2], y - E[1])
    d, _ = normalize((row_xs(s, density, 1)[120] - E[0], y - E[1], -E[2]))
    r = 4.0
    C = E + 90.0 * np.array(d) + normal * r * side
    hits = check_row(E, s, density, 1, y, spheres_array([(tuple(C), r)]))
    assert (hits > 0) == (side < 1)


def test_eye_on_the_canvas_plane():
    """E on z = 0: every direction of a row through the eye's height is degenerate, or nearly."""
    spheres = spheres_array([((0.0, 0.0, 0.0), 5.0), ((20.0, 0.0, 0.0), 2.0)])
    for y in (0.0, 1e-300, 3.0):
        check_row((-40.0, 0.0, 0.0), 60.0, 30, 1, y, spheres)
