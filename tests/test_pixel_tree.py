"""The explained pixel's records: `rayscope inspect --json` is written from them, key for key as
docs/inspect-json.md documents it, with the enums as the documented strings."""
import json
import os
import re

import pytest

from rayscope.core.explain.pixel_tree import LightStatus, PixelTree, Ray, RayKind
from rayscope.core.explain.ray_tree import inspect_pixel, tree_to_json
from rayscope.core.scene.reader import read_file, read_scene

DOC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "inspect-json.md")
# a glass mirror (both children), a light sitting on Q at the centre pixel, and a light behind a ball
SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 3 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <0, 0, 10>, rgb <1, 1, 1> }
light_source { <60, 80, 90>, rgb <1, 1, 1> }
sphere { <0, 0, 0>, 10  color { rgb <1, 0.5, 0.5> }
  finish { ambient 0.2 diffuse 0.6 specular 0.4 phong_size 20 transparent 0.5 index 1.5 reflection 0.3 } }
sphere { <20, 26, 30>, 3 }
sphere { <0, 0, -40>, 15  finish { diffuse 0 specular 0 } }
"""


def documented():
    """{section title: [keys of its table's first column]} and {key: `values` its meaning names}."""
    keys, values, section = {}, {}, None
    with open(DOC) as f:
        for line in f:
            if line.startswith("## "):
                section = line[3:].strip()
                keys[section] = []
            elif section and line.startswith("| `"):
                first, meaning = line.split("|")[1:3]
                names = re.findall(r"`([^`]+)`", first)
                keys[section] += names
                for name in names:
                    values[name] = re.findall(r"`([^`]+)`", meaning)
    return keys, values


def json_rays(ray):
    yield ray
    for child in ray["children"]:
        yield from json_rays(child)


@pytest.fixture(scope="module")
def trees():
    scene = read_scene(SCENE).scene
    out = [inspect_pixel(scene, i, j) for j in range(3) for i in range(3)]
    out.append(inspect_pixel(scene, 1, 1, aa=2))
    out.append(inspect_pixel(scene, 1, 1, method="naive", precision="float32"))
    far = read_file("scenes/stress_far.pov").scene          # float64 robust misses what this hits
    out.append(inspect_pixel(far, 20, 20, method="naive", precision="float32"))
    return out


def test_the_json_has_every_documented_key_and_no_other(trees):
    keys, _ = documented()
    top, ray_keys = set(keys["Top level"]), set(keys["A ray"])
    hit_keys = set(next(v for k, v in keys.items() if k.startswith("The hit record")))
    light_keys = set(keys["A light at a hit (`lights[k]`)"]) | {"P", "Ip"}     # named in `light`'s row
    reference = {"reference_roots", "reference_discriminant", "root_error_radii"}
    assert reference <= hit_keys and {"transmission", "reflection"} <= ray_keys
    seen = set()
    for tree in trees:
        out = json.loads(tree_to_json(tree))
        assert set(out) == top
        assert set(out["samples"][0]) == {"sample", "unclamped", "clamped", "rays", "truncated", "ray"}
        for sample in out["samples"]:
            for ray in json_rays(sample["ray"]):
                hit = ray["hit"]
                optional = {"transmission", "reflection"} - set(ray)
                assert set(ray) == ray_keys - optional
                if hit is None:
                    assert optional == {"transmission", "reflection"} and ray["lights"] == []
                    continue
                assert ("transmission" in ray) == (hit["finish"]["kt"] > 0)
                assert ("reflection" in ray) == (hit["finish"]["kr"] > 0)
                robust64 = (out["method"], out["precision"]) == ("robust", "float64")
                assert set(hit) == (hit_keys - reference if robust64 else hit_keys)
                assert set(hit["finish"]) == {"ka", "kd", "ks", "n", "kt", "eta", "kr"}
                for light in ray["lights"]:
                    assert set(light) == light_keys
                    seen.add(light["status"])
                seen |= {"hit"} | {part for part in ("transmission", "reflection") if part in ray}
    assert {"hit", "transmission", "reflection", "reaches", "blocked", "light at Q", "not needed (kd = ks = 0)"} <= seen


def test_the_enums_are_the_documented_strings(trees):
    _, values = documented()
    assert [kind.value for kind in RayKind] == values["kind"]
    assert [status.value for status in LightStatus] == values["status"]
    for tree in trees:
        out = tree.to_json_dict()
        for ray, data in zip(tree.ray.walk(), json_rays(out["ray"])):
            assert data["kind"] == ray.kind.value
            for light, light_data in zip(ray.lights, data["lights"]):
                assert light_data["status"] == light.status.value
                assert light_data["reaches"] is (light.status is LightStatus.REACHES) is light.reaches


def test_records_and_json_say_the_same(trees):
    for tree in trees:
        assert isinstance(tree, PixelTree) and tree.ray is tree.samples[0].ray
        out = json.loads(tree_to_json(tree))
        assert out["ray"] == out["samples"][0]["ray"]
        assert out["pixel"] == list(tree.pixel) and out["rgb8"] == list(tree.rgb8) and out["aa"] == tree.aa
        assert len(out["samples"]) == tree.aa ** 2
        for ray, data in zip(tree.ray.walk(), json_rays(out["ray"])):
            assert isinstance(ray, Ray) and len(data["children"]) == len(ray.children)
            assert data["total"] == list(ray.total) and data["direction"] == list(ray.direction)
            for key in ("origin", "direction", "ambient", "local", "total"):
                assert len(data[key]) == 3 and all(isinstance(c, float) for c in data[key])
            if ray.hit is None:
                assert data["hit"] is None and ray.stop == data["stop"] == "miss: the background"
                continue
            assert data["hit"]["Q"] == list(ray.hit.Q) and data["hit"]["root_taken"] == ray.hit.root_taken
            for light, light_data in zip(ray.lights, data["lights"]):
                if light.status is LightStatus.LIGHT_AT_Q:         # no direction: null in the JSON
                    assert light.L is light.R is light.NdotL is light.RdotV is None
                    assert light_data["L"] is light_data["R"] is light_data["NdotL"] is None
                else:
                    assert light_data["L"] == list(light.L) and light_data["NdotL"] == light.NdotL
                assert light_data["blocked_by"] == light.blocked_by
                assert (light.blocked_by is None) == (light.blocked_at is None) == (light_data["blocked_at"] is None)
            reference = ray.hit.reference
            if reference is not None:
                assert data["hit"]["reference_roots"] == (None if reference.roots is None else list(reference.roots))


def test_children_come_transmitted_first_and_their_colors_add_up(trees):
    both = 0
    for tree in trees:
        for ray in tree.ray.walk():
            kinds = [child.kind for child in ray.children]
            assert kinds == sorted(kinds, key=lambda kind: kind is RayKind.MIRROR)
            assert len(kinds) == len(set(kinds))
            if ray.hit is None:
                continue
            total = list(ray.local)
            for child in ray.children:
                part = ray.reflection if child.kind is RayKind.MIRROR else ray.transmission
                factor = ray.hit.finish.kr if child.kind is RayKind.MIRROR else ray.hit.finish.kt
                assert part.color == tuple(factor * c for c in child.total)
                total = [a + b for a, b in zip(total, part.color)]
            assert total == pytest.approx(ray.total, abs=1e-15)
            both += kinds[:1] != [RayKind.MIRROR] and kinds[-1:] == [RayKind.MIRROR] and len(kinds) == 2
            data = ray.to_json_dict()
            assert [child["kind"] for child in data["children"]] == [kind.value for kind in kinds]
    assert both > 0


def test_a_hit_beside_the_reference_keeps_null_where_the_reference_misses(trees):
    hit = trees[-1].ray.hit
    assert hit.reference is not None and hit.reference.roots is None and hit.reference.error_radii is None
    assert hit.reference.discriminant < 0
    data = hit.to_json_dict()
    assert data["reference_roots"] is None and data["root_error_radii"] is None
