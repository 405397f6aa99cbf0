"""Inspection (SPEC section 6): the tree behind each pixel is the renderer's own arithmetic."""
from dataclasses import replace

import numpy as np
import pytest

from rayscope.core.explain.board import format_tree, num, vec
from rayscope.core.explain.pixel_tree import LightStatus, RayKind
from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.render.kernels.render import ROW_CHUNK
from rayscope.core.scene.reader import read_file
from rayscope.core.render.renderer import render

SCENES = ["shadows", "refraction", "total_internal_reflection", "mirror", "lights", "lecture"]


def small(name, density=16):
    return read_file(f"scenes/{name}.pov").scene.with_density(density)


def test_rows_wider_than_the_row_pass_chunk_match_too():
    """A sub-row of more samples than ROW_CHUNK is traced a chunk at a time (the last one reaching
    past the row): the pixels around the chunks' seam and the row's end match the inspector."""
    density, aa = 401, 3          # 1203 samples a sub-row: chunks of 602, pixel 200 on the seam
    assert ROW_CHUNK < density * aa <= 2 * ROW_CHUNK
    scene = small("refraction", density)
    image = render(scene, aa=aa).image
    for j in (density // 2, density // 2 + 37):
        for i in list(range(190, 210)) + list(range(density - 10, density)):
            assert list(inspect_pixel(scene, i, j, aa=aa).rgb8) == image[j, i].tolist(), (i, j)


@pytest.mark.parametrize("name", SCENES)
def test_every_pixels_tree_matches_the_rendered_image(name):
    scene = small(name)
    image = render(scene).image
    for j in range(scene.camera.density):
        for i in range(scene.camera.density):
            tree = inspect_pixel(scene, i, j)
            assert list(tree.rgb8) == image[j, i].tolist(), (i, j)
            # the tree's own sum (local + kt·T + kr·M, recursively) is the kernel's total
            np.testing.assert_allclose(tree.ray.total, tree.unclamped, rtol=1e-12, atol=1e-15)


@pytest.mark.parametrize("name", SCENES)
def test_vectors_are_unit_and_R_is_the_mirror_of_L(name):
    scene = small(name, 12)
    seen = 0
    for j in range(12):
        for i in range(12):
            for ray in inspect_pixel(scene, i, j).ray.walk():
                assert abs(np.linalg.norm(ray.direction) - 1) < 1e-12
                if ray.hit is None:
                    continue
                N = np.array(ray.hit.N)
                assert abs(np.linalg.norm(N) - 1) < 1e-12
                assert np.dot(N, ray.direction) <= 0          # N faces the ray
                for light in ray.lights:
                    if light.status is LightStatus.LIGHT_AT_Q:
                        assert light.L is light.R is light.RdotV is None
                        continue
                    seen += 1
                    L, R, V = (np.array(v) for v in (light.L, light.R, light.V))
                    for v in (L, R, V):
                        assert abs(np.linalg.norm(v) - 1) < 1e-12
                    np.testing.assert_allclose(R, 2 * N * np.dot(N, L) - L, atol=1e-14)
                    assert light.NdotL == pytest.approx(np.dot(N, L), abs=1e-15)
                    assert light.RdotV == pytest.approx(np.dot(R, V), abs=1e-15)
    assert seen > 0


def test_a_refracting_pixel_shows_its_children_and_the_snell_numbers():
    scene = read_file("scenes/lecture.pov").scene
    tree = inspect_pixel(scene, 150, 150)
    primary = tree.ray
    assert primary.kind is RayKind.PRIMARY and primary.depth == 1 and primary.weight == 1
    t = primary.transmission
    assert t.mu == pytest.approx(1 / 1.33) and not t.tir
    refracted = primary.children[0]
    assert refracted.kind is RayKind.REFRACTED and refracted.depth == 2 and refracted.weight == pytest.approx(0.9)
    assert refracted.hit.inside and refracted.transmission.mu == pytest.approx(1.33)
    assert refracted.lights[0].blocked_by == 0 and not refracted.lights[0].reaches
    exit_ray = refracted.children[0]
    assert exit_ray.hit is None and exit_ray.stop == "miss: the background"
    # Snell: sin_t = mu·sin_i at the entry point
    d, N = np.array(primary.direction), np.array(primary.hit.N)
    cos_i = -np.dot(d, N)
    cos_t = -np.dot(refracted.direction, N)
    assert np.sqrt(1 - cos_t ** 2) == pytest.approx(np.sqrt(1 - cos_i ** 2) / 1.33, rel=1e-12)


def test_the_board_writes_the_normal_from_c_and_r_and_explains_a_shadow_under_glass():
    scene = read_file("scenes/lecture.pov").scene
    tree = inspect_pixel(scene, 150, 150)
    hit = tree.ray.hit
    C, r = np.array(hit.C), hit.r
    assert (C, r) == (pytest.approx(scene.spheres[0].center), scene.spheres[0].radius)
    assert np.array(hit.N0) == pytest.approx((np.array(hit.Q) - C) / r, abs=1e-15)
    text = format_tree(tree)
    assert f"N0 = (Q - C) / r = ({vec(hit.Q)} - {vec(hit.C)}) / {num(r)} = {vec(hit.N0)}" in text
    # inside the glass sphere its own surface blocks the light: the board says why that is right
    assert "is transparent, kt = 0.900, but in this model every sphere blocks light" in text
    opaque = read_file("scenes/shadows.pov").scene
    lines = [format_tree(inspect_pixel(opaque, i, opaque.camera.density // 2)) for i in range(0, opaque.camera.density, 10)]
    assert any("is blocked by sphere" in t for t in lines) and not any("is transparent" in t for t in lines)


def test_r_is_given_for_lights_that_do_not_reach_and_the_board_says_why():
    scene = read_file("scenes/shadows.pov").scene
    d = scene.camera.density
    statuses = {}
    for j in range(0, d, 7):
        for i in range(0, d, 7):
            tree = inspect_pixel(scene, i, j)
            hit = tree.ray.hit
            if hit is None:
                continue
            light = tree.ray.lights[0]
            N, L, R = (np.array(v) for v in (hit.N, light.L, light.R))
            np.testing.assert_allclose(R, 2 * N * np.dot(N, L) - L, atol=1e-14)
            assert light.RdotV == pytest.approx(np.dot(R, hit.V), abs=1e-15)
            if not light.reaches:
                assert not any(light.diffuse) and not any(light.specular)
                statuses.setdefault(light.status, format_tree(tree))
    assert set(statuses) == {LightStatus.BLOCKED, LightStatus.FACES_AWAY}
    assert "diffuse = specular = 0: it faces away (N·L <= 0)" in statuses[LightStatus.FACES_AWAY]
    assert "diffuse = specular = 0: the shadow ray from Q toward light 0 is blocked by sphere 1" in \
        statuses[LightStatus.BLOCKED]
    assert "R = 2N(N·L) - L = (" in statuses[LightStatus.BLOCKED]


def stops(scene):
    found = set()
    for j in range(scene.camera.density):
        for i in range(scene.camera.density):
            found |= {ray.stop for ray in inspect_pixel(scene, i, j).ray.walk() if ray.stop}
    return found


def test_stops_are_named():
    scene = read_file("scenes/mirror.pov").scene.with_density(16)
    assert {"miss: the background", "nothing to trace (kt = kr = 0)"} <= stops(scene)
    assert "mirror ray not traced: depth 2 > max_trace_level 1" in stops(replace(scene, max_trace_level=1))
    assert "mirror ray not traced: weight 0.85 < adc_bailout 0.9" in stops(replace(scene, adc_bailout=0.9))


def test_each_antialiasing_sample_has_its_tree():
    scene = small("shadows")
    image = render(scene, aa=3).image
    tree = inspect_pixel(scene, 7, 8, aa=3)
    assert len(tree.samples) == 9
    assert list(tree.rgb8) == image[8, 7].tolist()


def test_both_roots_of_slide_22_agree_with_an_independent_solve():
    import mpmath
    scene = read_file("scenes/lecture.pov").scene
    tree = inspect_pixel(scene, 150, 150)
    for ray in (tree.ray, tree.ray.children[0]):      # entering, then inside the sphere
        hit = ray.hit
        sphere = scene.spheres[hit.sphere]
        o, d, C = (mpmath.matrix(v) for v in (ray.origin, ray.direction, sphere.center))
        mpmath.mp.dps = 40
        f = o - C
        a, b, c = (d.T * d)[0], 2 * (f.T * d)[0], (f.T * f)[0] - sphere.radius ** 2
        root = mpmath.sqrt(b * b - 4 * a * c)
        expected = sorted([(-b - root) / (2 * a), (-b + root) / (2 * a)])
        for got, want in zip(hit.roots, expected):
            assert abs(got - float(want)) <= 1e-9 * max(1.0, abs(float(want)))
        assert hit.discriminant == pytest.approx(float((b * b - 4 * a * c) / 4), rel=1e-9)
        taken = hit.roots[0] if hit.roots[0] > 0 else hit.roots[1]
        assert hit.t == taken
    assert tree.ray.hit.root_taken == "t0"
    inside = tree.ray.children[0].hit
    assert inside.root_taken == "t1" and inside.roots[0] <= 1e-9       # it starts on the surface
    assert tree.ray.hit.reference is None
    assert "slide 22: |O + t·d - C|² = r²" in format_tree(tree)


def test_another_method_shows_the_reference_roots_and_its_error():
    scene = read_file("scenes/stress_far2000.pov").scene
    hit = inspect_pixel(scene, 20, 20, method="naive", precision="float32").ray.hit
    reference = inspect_pixel(scene, 20, 20).ray.hit
    assert hit.reference.roots == reference.roots
    assert hit.roots != reference.roots
    assert hit.reference.error_radii == pytest.approx((hit.t - reference.t) / scene.spheres[hit.sphere].radius)
    far = read_file("scenes/stress_far.pov").scene              # there it hits what float64 robust misses
    text = format_tree(inspect_pixel(far, 20, 20, method="naive", precision="float32"))
    assert "float64 robust: discriminant" in text and "this hit is the method's error" in text
