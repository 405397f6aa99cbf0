"""The BVH: a well-formed tree, and images identical to the plain loop over all spheres."""
import math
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


def test_a_walk_from_inside_a_sphere_with_its_exit_in_hand_finds_the_plain_loops_hit():
    """trace.py starts the walk of a ray inside sphere k with k's far side as the hit in hand: every
    sphere that overlaps or touches k, nearer than that exit, must still win, ties to the lower index."""
    from rayscope.core.render.kernels.bvh import bvh_walk, nearest_walk
    from rayscope.core.render.kernels.hit import nearest_hit
    from rayscope.core.render.kernels.intersect import sphere_roots
    from rayscope.core.render.kernels.layout import FLOAT64, ROBUST
    rng = np.random.default_rng(11)
    scene = random_scene(3, 40)
    packed = pack(scene, bvh=True)
    spheres = packed.spheres.copy()
    spheres[5, :3] = spheres[4, :3] + [spheres[4, 3] + spheres[5, 3], 0, 0]   # 5 touches 4
    spheres[6, :4] = [*spheres[4, :3], spheres[4, 3] * 0.5]                    # 6 nested in 4
    nodes = build(spheres[:, :3], spheres[:, 3])
    no_tree = np.zeros((0, nodes.shape[1]))
    inside_hits_elsewhere = 0
    for trial in range(3000):
        k = int(rng.integers(0, len(spheres)))
        C, r = spheres[k, :3], spheres[k, 3]
        o = tuple(C + rng.uniform(-1, 1, 3) * r / 2)
        d = rng.normal(size=3)
        d = tuple(d / np.linalg.norm(d))
        t0, t1 = sphere_roots(o, d, tuple(C), r, ROBUST, FLOAT64)
        t_exit = t0 if t0 > 0 else t1
        expected = nearest_hit(spheres, no_tree, o, d, ROBUST, FLOAT64)
        assert bvh_walk(spheres, nodes, o, d, t_exit, k, ROBUST, FLOAT64) == expected
        assert nearest_walk(spheres, nodes, o, d, t_exit, k, ROBUST, FLOAT64) == expected
        inside_hits_elsewhere += expected[0] != k
    assert inside_hits_elsewhere > 100          # the overlapping spheres were put to the test


def test_the_nearer_box_first_walk_finds_the_loops_hit():
    """nearest_walk on random rays through a cluster, ties included (a sphere twice): the loop's
    (k, t), lowest k on a tie; with every sphere strung on one line, a tree deeper than its
    waiting list (the threaded walk finishes then)."""
    from rayscope.core.render.kernels.bvh import WALK_DEPTH, nearest_walk
    from rayscope.core.render.kernels.hit import nearest_hit
    from rayscope.core.render.kernels.layout import FLOAT64, ROBUST
    rng = np.random.default_rng(5)
    centers = rng.normal(0, 4, (400, 3))
    radii = rng.uniform(0.1, 1.0, 400)
    centers[7], radii[7] = centers[3], radii[3]                           # a tie
    centers[:50] = np.outer(64.0 ** np.arange(50), (1, 0, 0))          # a split for each: deeper than the list
    spheres = np.zeros((400, 14))
    spheres[:, :3], spheres[:, 3] = centers, radii
    nodes = build(centers, radii)
    no_tree = np.zeros((0, nodes.shape[1]))
    depth = max(depth_of(nodes))
    assert depth > WALK_DEPTH
    hits = 0
    for trial in range(3000):
        o = tuple(rng.normal(0, 8, 3))
        d = rng.normal(size=3)
        if trial % 3 == 0:                                               # aimed at a sphere
            d = centers[rng.integers(50, 400)] - o
        if trial % 7 == 0:                                               # along the string
            o, d = (-10.0, rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05)), np.array([1.0, 0.0, 0.0])
        d = tuple(d / np.linalg.norm(d))
        expected = nearest_hit(spheres, no_tree, o, d, ROBUST, FLOAT64)
        assert nearest_walk(spheres, nodes, o, d, math.inf, -1, ROBUST, FLOAT64) == expected
        hits += expected[0] >= 0
    assert hits > 1000


def depth_of(nodes):
    """Each node's depth in the tree (the root 0)."""
    depth = [0] * len(nodes)
    for i, row in enumerate(nodes):
        if row[COUNT] == 0:
            depth[i + 1] = depth[int(nodes[i + 1, SKIP])] = depth[i] + 1
    return depth


def well_formed(nodes, centers, radii):
    """Every sphere in exactly one leaf, inside its box; every subtree inside its root's box."""
    leaves = [int(k) for row in nodes if row[COUNT] > 0 for k in row[ITEMS:ITEMS + int(row[COUNT])]]
    assert sorted(leaves) == list(range(len(radii)))
    assert nodes[0, SKIP] == len(nodes)
    big = np.finfo(float).max
    for i, row in enumerate(nodes):
        assert i < row[SKIP] <= len(nodes)
        for k in (int(k) for k in row[ITEMS:ITEMS + int(row[COUNT])]):
            with np.errstate(over="ignore"):
                assert np.all(row[BX0:BX0 + 3] <= np.maximum(centers[k] - radii[k], -big))
                assert np.all(row[BX1:BX1 + 3] >= np.minimum(centers[k] + radii[k], big))
        for c in range(i + 1, int(row[SKIP])):
            assert np.all(nodes[c, BX0:BX0 + 3] >= row[BX0:BX0 + 3])
            assert np.all(nodes[c, BX1:BX1 + 3] <= row[BX1:BX1 + 3])


HUGE_SCENE = """camera { location <0, 0, 80> screen_size 60 density 24 }
light_source { <-100, 125, 150>, rgb <1, 1, 1> }
sphere { <1e160, 0, -1e161>, 1e160 }
sphere { <0, -1e200, 0>, 1e200 }
""" + "".join(f"sphere {{ <{i - 15}, {i % 5 - 2}, {-i}>, 1 }}\n" for i in range(30))


def test_a_scene_with_spheres_of_1e160_and_more_builds_and_renders():
    """Issue 41.1: areas of 1e160 overflowed to inf, every split cost was nan and the build failed."""
    from rayscope.core.scene.reader import read_scene
    scene = read_scene(HUGE_SCENE, "huge.pov").scene
    packed = pack(scene, bvh=True)
    well_formed(packed.nodes, packed.spheres[:, :3], packed.spheres[:, 3])
    assert np.array_equal(render(scene, bvh=True).image, render(scene, bvh=False).image)


def test_the_largest_finite_spheres_get_a_tree():
    big = np.finfo(float).max
    rng = np.random.default_rng(5)
    centers, radii = rng.uniform(-10, 10, (40, 3)), rng.uniform(0.5, 2, 40)
    centers[3], radii[3] = (big, -big, big / 2), big
    centers[7], radii[7] = (-big, 0, 0), 1e300
    centers[9:20] = centers[9]                      # centres that do not spread: split in half
    well_formed(build(centers, radii), centers, radii)


@pytest.mark.parametrize("file,density", [("cover_500.pov", 40), ("bench_100.pov", 40), ("cover_wide.pov", 40)])
def test_reference_scenes_render_as_with_the_plain_loop(file, density):
    """The compiled build gives the images of the plain loop (so of the Python build it replaced)."""
    from rayscope.core.scene.examples import SCENES
    from rayscope.core.scene.reader import read_file
    scene = read_file(SCENES / file).scene.with_density(density)
    assert np.array_equal(render(scene, bvh=True).image, render(scene, bvh=False).image)


def test_moving_one_sphere_refits_the_last_tree():
    """A drag moves one sphere: its tree is refitted (the same rows, new boxes), not built again."""
    from rayscope.core.render import bvh
    scene = random_scene(4, 60)
    first = pack(scene).nodes
    spheres = list(scene.spheres)
    spheres[10] = Sphere((25.0, -20.0, -50.0), 4.0, spheres[10].O, spheres[10].finish)
    moved = Scene(scene.camera, scene.Ia, scene.lights, tuple(spheres), scene.background)
    packed = pack(moved)
    assert np.array_equal(packed.nodes[:, COUNT:], first[:, COUNT:])        # the same tree
    assert np.array_equal(packed.nodes[:, SKIP], first[:, SKIP])
    well_formed(packed.nodes, packed.spheres[:, :3], packed.spheres[:, 3])
    fresh = bvh.build(packed.spheres[:, :3], packed.spheres[:, 3])      # what a rebuild would give
    assert fresh.shape != first.shape or not np.array_equal(fresh[:, COUNT:], first[:, COUNT:])
    assert np.array_equal(render(moved, bvh=None).image, render(moved, bvh=False).image)
