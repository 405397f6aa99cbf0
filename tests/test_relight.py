"""A record of a scene's rays, shaded again after an edit of shading alone (or of kt and kr,
which change only weights), gives the render's image bit for bit (core/render/relight.py);
edits that change a ray are never shaded from it."""
import dataclasses

import numpy as np
import pytest

from rayscope.core.render.pack import pack
from rayscope.core.render.relight import Relight, shading_only
from rayscope.core.render.renderer import render_part
from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT
from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere
from rayscope.core.scene.reader import read_scene


def lecture(density=40):
    return read_scene(LECTURE_TEXT, LECTURE_NAME).scene.with_density(density)


def random_scene(seed, n=8, density=36, lights=2):
    """n spheres in view, a third glass, a third mirrors (none both: trees stay under 8 rays
    at max_trace_level 3)."""
    rng = np.random.default_rng(seed)
    spheres = []
    for k in range(n):
        kind = rng.integers(3)
        f = Finish(ka=0.1, kd=0.6, ks=0.5, n=40.0, kt=0.8 if kind == 1 else 0.0, eta=1.5 if kind == 1 else 1.0,
                   kr=0.6 if kind == 2 else 0.0)
        C = (rng.uniform(-25, 25), rng.uniform(-25, 25), rng.uniform(-50, -5))
        spheres.append(Sphere(C, rng.uniform(3, 9), tuple(rng.uniform(0.2, 1.0, 3)), f))
    return Scene(camera=Camera((0.0, 0.0, 80.0), 60.0, density), Ia=(0.2, 0.2, 0.2),
                 lights=tuple(Light((rng.uniform(-150, 150), 125.0, 150.0), (1.0, 0.9, 0.8)) for _ in range(lights)),
                 spheres=tuple(spheres), max_trace_level=3)


def shading_edit(scene, rng):
    """The scene with random ka, kd, ks, n, colors, light colors, Ia and background (kd and ks
    never both 0 where they were not), and kt and kr from 0.1 to 1 where they are not 0 (no
    weight below adc_bailout 1/255 at max_trace_level 3)."""
    def finish(f):
        kd, ks = rng.choice([0.0, rng.uniform(0, 1)]), rng.uniform(0.05, 1)
        kt, kr = (rng.uniform(0.1, 1) if k > 0 else 0.0 for k in (f.kt, f.kr))
        return dataclasses.replace(f, ka=rng.uniform(0, 1), kd=kd, ks=ks, n=float(rng.choice([1.0, 7.5, 90.0, 2e4])),
                                   kt=kt, kr=kr)
    spheres = tuple(dataclasses.replace(s, O=tuple(rng.uniform(0, 1, 3)), finish=finish(s.finish)) for s in scene.spheres)
    lights = tuple(dataclasses.replace(l, Ip=tuple(rng.uniform(0, 1.5, 3))) for l in scene.lights)
    return dataclasses.replace(scene, spheres=spheres, lights=lights, Ia=tuple(rng.uniform(0, 0.5, 3)),
                               background=tuple(rng.uniform(0, 1, 3)))


def rendered(packed):
    image = np.zeros((packed.density, packed.density, 3), np.uint8)
    render_part(packed, image, 0, packed.density)
    return image


def full_image(relight, packed, record=True):
    image = np.zeros((packed.density, packed.density, 3), np.uint8)
    return relight.full_image(packed, image, record=record), image


@pytest.mark.parametrize("scene", [lecture(), random_scene(1), random_scene(2, lights=1),
                                   random_scene(3, n=40, density=30)],
                         ids=["lecture", "8 spheres", "1 light", "40 spheres (BVH)"])
def test_edits_of_shading_are_shaded_from_the_record_bit_for_bit(scene):
    rng = np.random.default_rng(7)
    relight = Relight()
    assert full_image(relight, pack(scene))[0] is None          # nothing to compare with yet
    first = pack(shading_edit(scene, rng))
    rays, image = full_image(relight, first)                    # recorded: traced
    assert rays >= first.density ** 2
    assert np.array_equal(image, rendered(first))
    for _ in range(4):
        edited = pack(shading_edit(scene, rng))
        cast, image = full_image(relight, edited, record=False)   # shaded from the record
        assert cast == 0
        expected = rendered(edited)
        assert np.array_equal(image, expected), f"{np.count_nonzero((image != expected).any(axis=2))} pixels differ"


def test_a_record_is_made_only_while_editing_shading():
    scene = random_scene(4)
    relight = Relight()
    full_image(relight, pack(scene))
    moved = dataclasses.replace(scene, spheres=(dataclasses.replace(scene.spheres[0], radius=2.0),) + scene.spheres[1:])
    assert full_image(relight, pack(moved))[0] is None           # a ray changed: no record
    assert full_image(relight, pack(shading_edit(moved, np.random.default_rng(1))), record=False)[0] is None
    assert full_image(relight, pack(shading_edit(moved, np.random.default_rng(2))))[0] is not None


def edits_that_change_rays(scene):
    s0, f0, l0 = scene.spheres[0], scene.spheres[0].finish, scene.lights[0]
    sphere = lambda **kw: dataclasses.replace(scene, spheres=(dataclasses.replace(s0, **kw),) + scene.spheres[1:])
    yield sphere(center=(s0.center[0] + 0.5, *s0.center[1:]))
    yield sphere(finish=dataclasses.replace(f0, kt=0.0 if f0.kt > 0 else 0.3))    # a child more or less
    yield sphere(finish=dataclasses.replace(f0, eta=1.9))
    yield sphere(finish=dataclasses.replace(f0, kr=0.0 if f0.kr > 0 else 0.4))
    yield sphere(finish=dataclasses.replace(f0, kd=0.0, ks=0.0))    # its shadow rays are no longer cast
    yield dataclasses.replace(scene, lights=(dataclasses.replace(l0, P=(0.0, 0.0, 200.0)),) + scene.lights[1:])
    yield scene.with_density(scene.camera.density + 1)
    yield dataclasses.replace(scene, max_trace_level=2)
    yield dataclasses.replace(scene, spheres=scene.spheres[1:])


@pytest.mark.parametrize("k", range(9))
def test_edits_that_change_a_ray_are_not_shading_only(k):
    scene = random_scene(5)
    edited = list(edits_that_change_rays(scene))[k]
    assert not shading_only(pack(scene), pack(edited))
    assert shading_only(pack(scene), pack(shading_edit(scene, np.random.default_rng(k))))


def test_a_record_made_ahead_shades_the_first_edit():
    scene = random_scene(8)
    relight = Relight()
    relight.record_ahead(pack(scene))                           # a slider pressed, not yet moved
    held = relight._record
    relight.record_ahead(pack(shading_edit(scene, np.random.default_rng(1))))
    assert relight._record is held                              # it serves that scene too: kept
    edited = pack(shading_edit(scene, np.random.default_rng(2)))
    cast, image = full_image(relight, edited)
    assert cast == 0 and np.array_equal(image, rendered(edited))


def test_a_weight_crossing_adc_bailout_is_traced_then_recorded_again():
    """The lecture's tree is 3 rays deep (primary, inside, leaving) with weights 1, kt, kt²: at
    kt = 0.05 the third falls under adc_bailout (1/255), so the recorded tree is not the scene's."""
    scene = lecture(30)
    with_kt = lambda kt: pack(dataclasses.replace(scene, spheres=(dataclasses.replace(
        scene.spheres[0], finish=dataclasses.replace(scene.spheres[0].finish, kt=kt)),)))
    relight = Relight()
    full_image(relight, with_kt(0.9))
    assert full_image(relight, with_kt(0.8))[0] > 0                 # recorded
    cast, image = full_image(relight, with_kt(0.5))
    assert cast == 0 and np.array_equal(image, rendered(with_kt(0.5)))
    assert full_image(relight, with_kt(0.05))[0] is None            # the third ray is not traced now
    assert full_image(relight, with_kt(0.04))[0] > 0                # recorded again, without it
    cast, image = full_image(relight, with_kt(0.03))
    assert cast == 0 and np.array_equal(image, rendered(with_kt(0.03)))
    assert full_image(relight, with_kt(0.5))[0] is None             # and back over it: traced


def test_trees_larger_than_the_record_are_rendered_as_usual():
    glass = Finish(ka=0.1, kd=0.3, ks=0.5, n=40.0, kt=0.7, eta=1.5, kr=0.5)   # both children: 2^depth rays
    scene = dataclasses.replace(random_scene(6, density=20), max_trace_level=5,
                                spheres=tuple(dataclasses.replace(s, finish=glass) for s in random_scene(6).spheres))
    relight = Relight()
    full_image(relight, pack(scene))
    edited = pack(shading_edit(scene, np.random.default_rng(3)))
    rays, image = full_image(relight, edited)
    assert rays is None
    assert np.array_equal(image, rendered(edited))              # traced all the same
