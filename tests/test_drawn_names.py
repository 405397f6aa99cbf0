"""What the drawings call what they draw, and the stepper's steps 5 and 8, from the ray tree."""
import math
import re

from rayscope.app.widgets.overlay import LEGEND, arrows, light_of_view, ray_key
from rayscope.app.widgets.tradeoff import point_name
from rayscope.core.explain.constructions import ray_name, secondary_sum, steps
from rayscope.core.explain.pixel_tree import RayKind
from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.scene.examples import scene_path
from rayscope.core.scene.reader import read_scene, read_text


def scene(name, density=40):
    return read_scene(re.sub(r"density\s+\d+", f"density {density}", read_text(scene_path(name)))).scene


def first(sc, wanted):
    d = sc.camera.density
    return next(t for j in range(0, d, 2) for i in range(0, d, 2) if wanted(t := inspect_pixel(sc, i, j)))


def test_light_k_alone_draws_only_light_ks_vectors():
    sc = scene("lights")
    tree = first(sc, lambda t: t.ray.hit is not None and sum(lt.reaches for lt in t.ray.lights) >= 2)
    every = {name for name, _, _ in arrows(sc, tree)}
    assert {"L0", "L1"} <= every
    assert light_of_view("light 1 alone") == 1 and light_of_view("full image") is None
    assert light_of_view("diffuse term") is None
    only = {name for name, _, _ in arrows(sc, tree, light=1)}
    assert only == {n for n in every if n in ("N", "V") or n.endswith("1")}


def test_a_totally_reflected_ray_is_called_so():
    sc = scene("total_internal_reflection")
    tree = first(sc, lambda t: any(r.kind is RayKind.TOTAL_INTERNAL_REFLECTION for r in t.ray.walk()))
    kinds = {r.kind for r in tree.ray.walk()}
    assert RayKind.TOTAL_INTERNAL_REFLECTION in kinds
    key = ray_key(RayKind.TOTAL_INTERNAL_REFLECTION)
    assert "totally reflected" in dict(LEGEND)[key] and key != ray_key(RayKind.REFRACTED)
    assert ray_name(RayKind.TOTAL_INTERNAL_REFLECTION).startswith("totally reflected ray")
    step8 = next(text for line, text, _ in steps(sc, tree) if line == 7)
    if any(c.kind is RayKind.TOTAL_INTERNAL_REFLECTION for c in tree.ray.children):
        assert "totally reflected ray" in step8 and "refracted ray" not in step8


def test_step_5_names_each_lights_shadow_ray_reaching_or_blocked():
    sc = scene("shadows")
    for wanted in (lambda lt: lt.reaches, lambda lt: lt.blocked_by is not None):
        tree = first(sc, lambda t: t.ray.hit is not None and any(wanted(lt) for lt in t.ray.lights))
        light = next(lt for lt in tree.ray.lights if wanted(lt))
        step = next(s for s in steps(sc, tree) if s[0] == 4 and s[1].startswith(f"light {light.light} "))
        assert f"shadow{light.light}" in step[2]                     # its shadow ray is drawn either way
        assert ("reaches" in step[1]) == light.reaches
        if not light.reaches:
            assert f"blocked by sphere {light.blocked_by}" in step[1]


def test_step_8_gives_each_secondary_rays_color_and_weight_and_their_sum():
    sc = scene("lecture")
    tree = first(sc, lambda t: t.ray.hit is not None and t.ray.children)
    ray = tree.ray
    parts = secondary_sum(ray)
    assert parts and all(k == (ray.hit.finish.kr if c.kind is RayKind.MIRROR else ray.hit.finish.kt)
                         for c, k, _, _ in parts)
    lit = [sum(lt.diffuse[c] + lt.specular[c] for lt in ray.lights) for c in range(3)]
    total = [ray.ambient[c] + lit[c] + sum(w[c] for _, _, _, w in parts) for c in range(3)]
    assert all(math.isclose(total[c], ray.total[c], rel_tol=1e-9, abs_tol=1e-12) for c in range(3))
    text = next(t for line, t, _ in steps(sc, tree) if line == 7)
    for child, k, color, weighted in parts:
        assert ray_name(child.kind) in text and "returns" in text
    assert text.count("×") == len(parts) and "sum = " in text


def test_the_speed_charts_points_are_named_as_the_method_menu_names_them():
    assert point_name("float32 naive") == "textbook float32"
    assert point_name("float64 robust") == "robust float64"
    assert point_name("aa 4x4") == "aa 4x4"
