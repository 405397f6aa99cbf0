"""Every scene shipped in scenes/ reads, says what it shows, and renders as an independent
float64 implementation of SPEC.md does (the check the issue names: 99.9 % of pixels within 1)."""
import glob
import os

import numpy as np
import pytest

from rayscope.core.scene.reader import read_file
from rayscope.core.render.renderer import render
from reference_tracer import Reference

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = sorted(glob.glob(os.path.join(HERE, "..", "scenes", "*.pov")))
BIG = {"cover_500.pov": 12, "cover_wide.pov": 12, "bench_100.pov": 16}        # the plain-Python tracer is slow


def test_the_classroom_set_is_there():
    names = {os.path.basename(p) for p in SCENES}
    assert {"lecture.pov", "ambient.pov", "diffuse.pov", "specular_small_n.pov", "specular_large_n.pov",
            "lights.pov", "shadows.pov", "refraction.pov", "total_internal_reflection.pov", "mirror.pov"} <= names


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_each_scene_starts_with_a_comment_and_reads(path):
    with open(path) as f:
        assert f.readline().startswith("//")
    assert read_file(path).scene.camera.density >= 1


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_each_scene_agrees_with_the_independent_tracer(path):
    scene = read_file(path).scene.with_density(BIG.get(os.path.basename(path), 32))
    ours = render(scene).image.astype(int)
    reference = Reference(scene).image().astype(int)
    agree = (np.abs(ours - reference).max(axis=2) <= 1).mean()
    assert agree >= 0.999, f"{agree:.4%} of pixels agree"
    assert ours.any()                                  # not a black image agreeing with a black image


def test_the_total_internal_reflection_scene_reflects_totally_at_the_rim():
    """Its rim (grazing incidence into the bubble, past the critical angle) totally reflects a ball
    outside the view; nearer the middle the same ray is refracted through the bubble."""
    from rayscope.core.explain.pixel_tree import RayKind
    from rayscope.core.explain.ray_tree import inspect_pixel
    scene = read_file(os.path.join(HERE, "..", "scenes", "total_internal_reflection.pov")).scene
    d = scene.camera.density
    kinds = [[c.kind for c in inspect_pixel(scene, i, d // 2).ray.children] for i in range(0, d, 6)]
    tir = [i for i, k in enumerate(kinds) if RayKind.TOTAL_INTERNAL_REFLECTION in k]
    assert len(tir) >= 6 and any(RayKind.REFRACTED in k for k in kinds)
    rim = inspect_pixel(scene, d * 40 // 300, d // 2).ray
    assert rim.transmission.tir and rim.transmission.k < 0
    reflected = rim.children[0]
    assert reflected.kind is RayKind.TOTAL_INTERNAL_REFLECTION and reflected.hit.sphere == 1
