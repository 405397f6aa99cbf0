"""The BVH: a well-formed tree, and images identical to the plain loop over all spheres."""
import random

import numpy as np
import pytest

from rayscope.core.render.bvh import BVH_MIN_SPHERES, build
from rayscope.core.render.kernels.bvh import BX0, BX1, COUNT, ITEMS, SKIP
from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere
from rayscope.core.render.pack import pack
from rayscope.core.render.renderer import render


def random_scene(seed, n, density=24):
    rng = random.Random(seed)
    spheres = []
    for _ in range(n):
        finish = Finish(ka=rng.uniform(0, 0.3), kd=rng.uniform(0, 0.8), ks=rng.choice((0.0, 0.7)),
                        n=rng.uniform(5, 200), kt=rng.choice((0.0, 0.0, 0.8)), eta=rng.uniform(1.0, 1.8),
                        kr=rng.choice((0.0, 0.0, 0.6)))
        center = (rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-60, 10))
        O = (rng.random(), rng.random(), rng.random())
        spheres.append(Sphere(center, rng.uniform(0.5, 12.0), O, finish))
    if seed % 2:                                    # a ground sphere, as in scenes/cover_500.pov
        spheres.append(Sphere((0.0, -1e4 - 20.0, -30.0), 1e4, (0.5, 0.5, 0.5), Finish()))
    lights = tuple(Light((rng.uniform(-150, 150), rng.uniform(50, 150), rng.uniform(0, 150)), (0.8, 0.8, 0.8))
                   for _ in range(2))
    return Scene(camera=Camera((0.0, 0.0, 80.0), 60.0, density), Ia=(0.2, 0.2, 0.2), lights=lights,
                 spheres=tuple(spheres), background=(0.1, 0.2, 0.3))


def test_every_sphere_in_one_leaf_and_boxes_nest():
    rng = np.random.default_rng(3)
    centers, radii = rng.uniform(-50, 50, (200, 3)), rng.uniform(0.1, 5, 200)
    nodes = build(centers, radii)
    leaves = [int(k) for row in nodes if row[COUNT] > 0 for k in row[ITEMS:ITEMS + int(row[COUNT])]]
    assert sorted(leaves) == list(range(200))
    assert nodes[0, SKIP] == len(nodes)
    for i, row in enumerate(nodes):
        assert i < row[SKIP] <= len(nodes)
        for k in (int(k) for k in row[ITEMS:ITEMS + int(row[COUNT])]):
            assert np.all(row[BX0:BX0 + 3] <= centers[k] - radii[k])
            assert np.all(row[BX1:BX1 + 3] >= centers[k] + radii[k])
        for c in range(i + 1, int(row[SKIP])):      # the subtree lies inside its root's box
            assert np.all(nodes[c, BX0:BX0 + 3] >= row[BX0:BX0 + 3])
            assert np.all(nodes[c, BX1:BX1 + 3] <= row[BX1:BX1 + 3])


def test_below_threshold_no_tree():
    assert pack(random_scene(0, BVH_MIN_SPHERES - 1)).nodes.shape[0] == 0
    assert pack(random_scene(0, BVH_MIN_SPHERES)).nodes.shape[0] > 0


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("method,precision", [("robust", "float64"), ("naive", "float64"),
                                              ("robust", "float32")])
def test_bvh_image_equals_plain_loop(seed, method, precision):
    scene = random_scene(seed, 12 + 9 * seed)
    loop = render(scene, 1, method, precision, bvh=False).image
    tree = render(scene, 1, method, precision, bvh=True).image
    assert np.array_equal(loop, tree)


def test_bvh_same_rays_as_plain_loop():
    scene = random_scene(7, 30)
    assert render(scene, bvh=False).rays == render(scene, bvh=True).rays
