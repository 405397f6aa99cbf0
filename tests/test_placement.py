"""+ Sphere and + Light put the new object where the user sees it (core/scene/placement.py)."""
import math

import pytest

from rayscope.core.explain.projection import to_pixel
from rayscope.core.scene.edit import add_object
from rayscope.core.scene.examples import examples, scene_path
from rayscope.core.scene.reader import read_file, read_scene


def first_hit(E, d, spheres):
    """The index of the first sphere the ray E + t·d (t > 0) meets, by the textbook quadratic."""
    best = (math.inf, None)
    for k, s in enumerate(spheres):
        f = [E[i] - s.center[i] for i in range(3)]
        b = sum(f[i] * d[i] for i in range(3))
        c = sum(x * x for x in f) - s.radius ** 2
        disc = b * b - c
        if disc >= 0:
            for t in (-b - math.sqrt(disc), -b + math.sqrt(disc)):
                if t > 1e-9:
                    best = min(best, (t, k))
                    break
    return best[1]


NAMES = [name for _, name, _, _ in examples() if not name.startswith("stress")]


@pytest.mark.parametrize("name", NAMES)
def test_a_new_sphere_is_seen_at_once_and_clear_of_the_others(name):
    parsed = read_file(scene_path(name))
    text, key = add_object(parsed, "sphere")
    scene = read_scene(text, name).scene
    new, others = scene.spheres[-1], scene.spheres[:-1]
    assert key == f"sphere[{len(others)}]"
    assert all(math.dist(new.center, s.center) > new.radius + s.radius for s in others)
    x, y = to_pixel(scene.camera, new.center)
    d = scene.camera.density
    assert 0 <= x < d and 0 <= y < d                       # in the picture
    E = scene.camera.location
    ray = [new.center[i] - E[i] for i in range(3)]
    n = math.sqrt(sum(c * c for c in ray))
    assert first_hit(E, [c / n for c in ray], scene.spheres) == len(others)     # nothing in front of it
    assert new.radius / scene.camera.screen_size > 0.01                         # large enough to see


@pytest.mark.parametrize("name", ["lecture", "lights", "cover_500"])
def test_a_new_light_lights_what_the_eye_sees(name):
    parsed = read_file(scene_path(name))
    text, key = add_object(parsed, "light_source")
    scene = read_scene(text, name).scene
    P, E = scene.lights[-1].P, scene.camera.location
    assert 0 < P[2] < E[2]                                 # between the canvas and the eye
    x, y = to_pixel(scene.camera, P)
    assert 0 <= x < scene.camera.density and 0 <= y < scene.camera.density
