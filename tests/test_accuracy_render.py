"""Whole images where methods fail: the stress scenes (scenes/stress_*.pov) rendered by the
kernels against an independent slow float64 ray tracer written here from the lighting model
(docs/scene-language.md, section 5; plain Python, recursive, calling no kernel), no NaN reaching any image in any method and
precision, the textbook float32 quadratic breaking up the far sphere, and the failure
points of the shading one by one against the mpmath oracle (core/lab/oracle.py).
"""
import glob
import math
import os

import numpy as np
import pytest

from rayscope.core.lab import oracle
from rayscope.core.explain.ray_tree import inspect_pixel as inspect_record
from rayscope.core.render.kernels import layout
from rayscope.core.render.kernels.layout import A_LIGHTS
from rayscope.core.render.kernels.render import render_terms
from rayscope.core.render.pack import pack
from rayscope.core.scene.reader import read_file, read_scene
from rayscope.core.render.renderer import render

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = sorted(glob.glob(os.path.join(HERE, "..", "scenes", "stress_*.pov")))
DENSITY = 40


from reference_tracer import Reference  # noqa: E402  (tests/ is on the path)


def load(path, density=DENSITY):
    return read_file(path).scene.with_density(density)


def agreement(a, b):
    """Share of pixels whose every channel is within 1/255."""
    return float((np.abs(a.astype(int) - b.astype(int)).max(axis=2) <= 1).mean())


# ---------------------------------------------------------------------------------------

def test_stress_scenes_exist_and_say_what_they_show():
    names = {os.path.basename(p) for p in SCENES}
    assert {"stress_ground.pov", "stress_far.pov", "stress_grazing.pov", "stress_nested.pov"} <= names
    for p in SCENES:
        with open(p) as fh:
            assert fh.readline().startswith("// Stress:"), p


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_robust_float64_agrees_with_independent_reference(path):
    scene = load(path)
    ref = Reference(scene).image()
    img = render(scene).image
    assert agreement(img, ref) >= 0.999, agreement(img, ref)


@pytest.mark.parametrize("path", SCENES, ids=os.path.basename)
def test_no_nan_in_any_method_or_precision(path):
    """Every term of every pixel finite, in each method x precision: no NaN reaches an image."""
    scene = load(path, 32)
    packed = pack(scene)
    for m in (layout.ROBUST, layout.NAIVE):
        for p in (layout.FLOAT64, layout.FLOAT32):
            n = packed.density
            terms = np.zeros((n, n, A_LIGHTS + packed.lights.shape[0], 3), np.float32)
            render_terms(packed, m, p, 0, n, terms)
            assert np.isfinite(terms).all(), (path, m, p)


def test_textbook_float32_breaks_up_the_far_sphere():
    """At 4100 radii the float32 textbook quadratic loses hits and misses; the robust float32
    render stays close to the reference."""
    scene = load(os.path.join(HERE, "..", "scenes", "stress_far.pov"))
    ref = render(scene).image
    broken = render(scene, method="naive", precision="float32").image
    robust32 = render(scene, method="robust", precision="float32").image
    assert agreement(broken, ref) < 0.95
    assert agreement(robust32, ref) >= 0.99


def test_ground_sphere_robust_float32_has_no_acne():
    scene = load(os.path.join(HERE, "..", "scenes", "stress_ground.pov"))
    ref = render(scene).image
    assert agreement(render(scene, precision="float32").image, ref) >= 0.99


# ---------------------------------------------------------------------------------------
# The shading's failure points, pixel by pixel against the mpmath oracle

def scene_of(body, density=21, camera="location <0, 0, 80>  screen_size 4"):
    return read_scene(f"camera {{ {camera}  density {density} }}\n{body}").scene


def inspect_pixel(scene, i, j):
    """The pixel's ray tree as `rayscope inspect --json` prints it (docs/inspect-json.md)."""
    return inspect_record(scene, i, j).to_json_dict()


def pixel_agrees(scene, i, j, tol=1e-9):
    kern = inspect_pixel(scene, i, j)["unclamped"]
    ora, _ = oracle.shade_pixel(scene, i, j)
    assert all(math.isfinite(x) for x in kern)
    assert max(abs(a - b) for a, b in zip(kern, ora)) <= tol, (i, j, kern, ora)


def all_rays(tree):
    stack = [tree["ray"]] if "ray" in tree else [tree]
    while stack:
        ray = stack.pop()
        yield ray
        stack.extend(ray.get("children", []))


def test_total_internal_reflection_no_nan_and_mirror_direction():
    """The eye inside a diamond sphere: rays meeting the surface beyond the critical angle
    (24 degrees) continue in the mirror direction d + 2·cos_i·N; the pixels match the oracle."""
    scene = scene_of("light_source { <0, 5, 5>, rgb <1, 1, 1> }\nbackground { rgb <0.3, 0.5, 0.8> }\n"
                     "global_settings { max_trace_level 6 }\n"
                     "sphere { <0, 0, 0>, 10 finish { ambient 0.1 diffuse 0.2 transparent 0.9 index 2.42 } }",
                     density=15, camera="location <6, 0, 5>  screen_size 12")
    seen = 0
    for i in range(15):
        tree = inspect_pixel(scene, i, 7)
        for ray in all_rays(tree):
            assert all(math.isfinite(x) for x in ray["direction"])
            for child in ray.get("children", []):
                if child["kind"] == "total internal reflection":
                    seen += 1
                    d, N = ray["direction"], ray["hit"]["N"]
                    cos_i = -sum(a * b for a, b in zip(d, N))
                    M = [a + 2 * cos_i * b for a, b in zip(d, N)]
                    assert max(abs(a - b) for a, b in zip(M, child["direction"])) <= 1e-15
        pixel_agrees(scene, i, 7, tol=1e-7)
    assert seen > 0


def test_normal_and_grazing_incidence_on_glass():
    scene = scene_of("light_source { <10, 10, 50>, rgb <1, 1, 1> }\nbackground { rgb <0.2, 0.6, 0.3> }\n"
                     "sphere { <0, 0, 0>, 1.9 finish { ambient 0.1 diffuse 0.5 specular 0.5 transparent 0.8 index 1.5 } }",
                     density=41)
    pixel_agrees(scene, 20, 20)                       # the centre: d = -N to rounding
    for i in range(0, 41):                            # across the silhouette: grazing
        kern = inspect_pixel(scene, i, 20)["unclamped"]
        assert all(math.isfinite(x) for x in kern)
    for i in (1, 2, 38, 39):
        pixel_agrees(scene, i, 20, tol=1e-6)


@pytest.mark.parametrize("n", [1, 10, 10.5, 1e3, 1e5, 1e6])
def test_phong_any_exponent_in_range(n):
    """R·V < 0 with fractional n gives no NaN (max(R·V, 0)^n), huge n no overshoot: the
    specular term lies in [0, ks·Ip·O] and the pixel matches the oracle."""
    scene = scene_of("light_source { <0, 0, 80>, rgb <1, 1, 1> }\nlight_source { <-60, 10, -5>, rgb <1, 1, 1> }\n"
                     f"sphere {{ <0, 0, 0>, 1.9 finish {{ ambient 0 diffuse 0 specular 0.9 phong_size {n} }} }}",
                     density=21)
    negative = 0
    for i in range(21):
        tree = inspect_pixel(scene, i, 10)
        for light in tree["ray"]["lights"]:
            negative += light["status"] == "reaches" and light["RdotV"] < 0
            for c in light["specular"]:
                assert 0.0 <= c <= 0.9
        pixel_agrees(scene, i, 10, tol=1e-6 if n < 1e5 else 1e-4)
    assert negative > 0                                # the R·V < 0 case did occur


def test_light_just_above_the_surface_lights_it():
    """A light an ulp above the hit point: N·L = 1, lit; the kernel must not go negative."""
    scene = scene_of("light_ambient { rgb <1, 1, 1> }\nlight_source { <0, 0, 1.0000000000000002>, rgb <1, 1, 1> }\n"
                     "sphere { <0, 0, 0>, 1 finish { ambient 0.5 diffuse 0.4 } }", density=41)
    pixel_agrees(scene, 20, 20)


def test_light_on_the_surface_no_nan():
    """A light exactly on the sphere: Q = P at the centre pixel (the zero-length L case),
    faces away elsewhere (a chord lies inside); finite, as the oracle."""
    scene = scene_of("light_ambient { rgb <1, 1, 1> }\nlight_source { <0, 0, 1>, rgb <1, 1, 1> }\n"
                     "sphere { <0, 0, 0>, 1 finish { ambient 0.5 diffuse 0.4 specular 0.3 } }", density=41)
    for i in range(12, 29):
        pixel_agrees(scene, i, 20)


def test_eye_inside_a_sphere():
    scene = scene_of("light_source { <0, 3, 1>, rgb <1, 1, 1> }\n"
                     "sphere { <0, 0, 0>, 10 finish { ambient 0.2 diffuse 0.6 specular 0.4 } }\n"
                     "sphere { <2, 0, -5>, 1 finish { transparent 0.5 index 1.3 } }",
                     density=15, camera="location <0, 0, 5>  screen_size 8")
    for j in (0, 7, 14):
        for i in range(0, 15, 2):
            pixel_agrees(scene, i, j, tol=1e-8)


def test_tangent_rays_hit_or_miss_finite():
    """A sphere whose silhouette passes exactly through pixel centres (ray tangent)."""
    # pixel centres at x = -2 + (i + 0.5)·0.2; the sphere's edge at x = 0.9 seen from far
    scene = scene_of("light_source { <5, 5, 80>, rgb <1, 1, 1> }\n"
                     "sphere { <0, 0, -1e6>, 12500.0 finish { ambient 0.2 diffuse 0.6 specular 0.4 } }",
                     density=20, camera="location <0, 0, 8e6>  screen_size 4")
    for i in range(20):
        kern = inspect_pixel(scene, i, 10)["unclamped"]
        assert all(math.isfinite(x) for x in kern)


@pytest.mark.parametrize("path", SCENES + [os.path.join(HERE, "..", "scenes", "lecture.pov")], ids=os.path.basename)
def test_whole_pixel_shading_matches_the_oracle(path):
    """The lighting model in full (shadows, transmission, total internal reflection, mirror, depth
    and weight rules): the kernel's unclamped sample equals the mpmath oracle's on the same
    rounded primary ray, for 30 pixels of each stress scene."""
    scene = load(path)
    rng = np.random.default_rng(7)
    for _ in range(30):
        i, j = (int(x) for x in rng.integers(0, DENSITY, 2))
        pixel_agrees(scene, i, j, tol=1e-9)


def test_eye_on_the_canvas_plane_is_refused():
    from rayscope.core.errors import SceneError
    with pytest.raises(SceneError):
        read_scene("camera { location <0, 0, 0> }")


def random_scene(seed, density=24):
    """A random scene of the stress kind: a ground sphere of radius 1e2..1e6 with up to five
    spheres of radius 1e-3..3 touching it (or sunk, or floating), glass and mirrors among them,
    lights grazing the ground, high up, or a hair above a sphere's top."""
    from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere
    rng = np.random.default_rng(seed)
    R = 10 ** rng.uniform(2, 6)
    spheres = [Sphere((0.0, -R, 0.0), float(R), (0.8, 0.8, 0.6),
                      Finish(ka=0.3, kd=0.7, ks=float(rng.uniform(0, 1)), n=float(10 ** rng.uniform(0, 3)),
                             kr=float(rng.choice([0, 0.3]))))]
    for _ in range(rng.integers(1, 6)):
        r = float(10 ** rng.uniform(-3, 0.5))
        x, z = rng.uniform(-4, 4), rng.uniform(-12, 2)
        y = math.sqrt((R + r) ** 2 - x * x - z * z) - R
        if rng.uniform() < 0.3:
            y += r * rng.uniform(-0.5, 0.5)
        f = Finish(ka=0.2, kd=float(rng.uniform(0, 1)), ks=float(rng.uniform(0, 1)), n=float(10 ** rng.uniform(0, 5)),
                   kt=float(rng.choice([0, 0.7])), eta=float(rng.choice([1.0, 1.33, 1.5, 2.42])),
                   kr=float(rng.choice([0, 0.5])))
        spheres.append(Sphere((float(x), float(y), float(z)), r, tuple(float(v) for v in rng.uniform(0, 1, 3)), f))
    lights = []
    for _ in range(rng.integers(1, 4)):
        kind = rng.integers(0, 3)
        if kind == 0:
            P = (float(rng.uniform(-1, 1) * 1e3), float(rng.uniform(0, 1)), float(rng.uniform(-1, 1) * 1e3))
        elif kind == 1:
            P = tuple(float(v) for v in rng.normal(0, 20, 3))
            P = (P[0], abs(P[1]), P[2])
        else:
            s = spheres[rng.integers(1, len(spheres))]
            P = (s.center[0], s.center[1] + s.radius * (1 + float(rng.choice([1e-6, 1e-3, 0.1]))), s.center[2])
        lights.append(Light(P, tuple(float(v) for v in rng.uniform(0.3, 1, 3))))
    cam = Camera((0.0, float(rng.uniform(0.2, 5)), float(rng.uniform(10, 40))), float(rng.uniform(4, 20)), density)
    return Scene(cam, (0.2, 0.2, 0.2), tuple(lights), tuple(spheres), (0.1, 0.2, 0.3), 5, 1 / 255)


@pytest.mark.parametrize("seed", range(20))
def test_random_stress_scenes_agree_with_independent_reference(seed):
    """200 such scenes agreed in every pixel when this test was written; 20 run in CI."""
    scene = random_scene(seed)
    assert agreement(render(scene).image, Reference(scene).image()) >= 0.999
