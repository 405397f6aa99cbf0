"""A drag of a few spheres traces only the pixels that they can change (core/render/retrace.py),
and the image is the render's bit for bit; any other edit is never taken from the record."""
import dataclasses

import numpy as np
import pytest

from rayscope.core.render.kernels.retrace import near_light, near_segment
from rayscope.core.render.pack import pack
from rayscope.core.render.retrace import MOVED_MAX, Retrace, canvas_share, moved_spheres
from test_relight import random_scene, rendered


def full_image(retrace, packed, record=True):
    image = np.zeros((packed.density, packed.density, 3), np.uint8)
    return retrace.full_image(packed, image, record=record), image


def moved(scene, k, by=(0.0, 0.0, 0.0), radius=None, **finish):
    """The scene with sphere k moved by `by`, its radius and finish fields set where given."""
    s = scene.spheres[k]
    s = dataclasses.replace(s, center=tuple(np.add(s.center, by)), radius=s.radius if radius is None else radius,
                            finish=dataclasses.replace(s.finish, **finish))
    return dataclasses.replace(scene, spheres=scene.spheres[:k] + (s,) + scene.spheres[k + 1:])


def grounded(scene):
    """The scene standing on a large ground sphere (most pixels see it; shadows fall on it)."""
    ground = dataclasses.replace(scene.spheres[0], center=(0.0, -1040.0, -30.0), radius=1000.0)
    return dataclasses.replace(scene, spheres=scene.spheres + (ground,))


@pytest.mark.parametrize("scene", [random_scene(1), grounded(random_scene(2, lights=1)),
                                   grounded(random_scene(3, n=40, density=30))],
                         ids=["8 spheres", "1 light, a ground", "40 spheres (BVH), a ground"])
def test_a_drag_of_one_sphere_is_the_render_bit_for_bit(scene):
    rng = np.random.default_rng(5)
    retrace = Retrace()
    assert full_image(retrace, pack(scene))[0] is None          # nothing to compare with yet
    k = int(rng.integers(max(1, len(scene.spheres) - 1)))     # (not the ground, the last)
    by = rng.uniform(-4, 4, 3)
    step = lambda i: moved(scene, k, by=tuple(by * i))
    rays, image = full_image(retrace, pack(step(1)))            # recorded: traced
    assert rays > 0 and np.array_equal(image, rendered(pack(step(1))))
    fewer = 0
    for i in range(2, 8):
        edit = pack(step(i))
        rays, image = full_image(retrace, edit, record=False)   # from the record, the touched pixels traced
        assert rays is not None and np.array_equal(image, rendered(edit))
        fewer += retrace.traced < scene.camera.density ** 2
    assert fewer >= 3                                           # it kept pixels, not only traced them all


def test_a_sphere_moved_into_another_one_s_shadow_and_out_of_the_picture():
    scene = grounded(random_scene(4, n=6, density=32, lights=2))
    retrace = Retrace()
    full_image(retrace, pack(scene))
    L = np.array(scene.lights[0].P)
    for k, to in ((0, L + 0.3 * (np.array(scene.spheres[1].center) - L)),   # between light 0 and sphere 1
                  (0, (0.0, 0.0, 500.0)),                                    # behind the eye
                  (2, scene.spheres[2].center)):                             # and a second one, at once
        scene = moved(scene, k, by=tuple(np.subtract(to, scene.spheres[k].center)), radius=4.0, kr=0.5)
        rays, image = full_image(retrace, pack(scene))
        assert rays is not None and np.array_equal(image, rendered(pack(scene)))


def test_other_edits_are_rendered_as_usual():
    scene = random_scene(6)
    retrace = Retrace()
    full_image(retrace, pack(scene))
    full_image(retrace, pack(moved(scene, 0, by=(1.0, 0.0, 0.0))))           # recorded
    light = dataclasses.replace(scene.lights[0], P=(0.0, 100.0, 100.0))
    for other in (dataclasses.replace(scene, lights=(light,) + scene.lights[1:]),
                  dataclasses.replace(scene, Ia=(0.5, 0.5, 0.5)),
                  dataclasses.replace(scene, spheres=scene.spheres[1:]),
                  scene.with_density(scene.camera.density + 1)):
        assert moved_spheres(pack(scene), pack(other)) is None
    assert full_image(retrace, pack(dataclasses.replace(scene, Ia=(0.5, 0.5, 0.5))))[0] is None


def test_more_spheres_moved_than_the_record_serves():
    scene = random_scene(7, n=MOVED_MAX + 2)
    many = scene
    for k in range(MOVED_MAX + 1):
        many = moved(many, k, by=(0.5, 0.0, 0.0))
    assert moved_spheres(pack(scene), pack(many)) is None
    assert list(moved_spheres(pack(scene), pack(moved(scene, 3, by=(0.0, 1.0, 0.0))))) == [3]


def test_the_segment_test_grows_the_sphere_a_little_and_no_more():
    C, r = (0.0, 1.0, 0.0), 1.0
    assert near_segment.py_func(-5.0, 0.0, 0.0, 1.0, 0.0, 0.0, np.inf, C, r)       # grazes it
    assert near_segment.py_func(-5.0, 0.0, 0.0, 1.0, 0.0, 0.0, np.inf, (0.0, 1.00005, 0.0), r)
    assert not near_segment.py_func(-5.0, 0.0, 0.0, 1.0, 0.0, 0.0, np.inf, (0.0, 1.001, 0.0), r)
    assert not near_segment.py_func(-5.0, 0.0, 0.0, 1.0, 0.0, 0.0, 4.0, (0.0, 0.5, 0.0), r)  # ends before it
    assert not near_segment.py_func(-5.0, 0.0, 0.0, -1.0, 0.0, 0.0, np.inf, (0.0, 0.5, 0.0), r)  # behind it
    assert near_segment.py_func(0.0, 0.0, 0.0, 1.0, 0.0, 0.0, np.inf, (0.0, 0.0, 0.0), 1e300)  # overflows: near


def test_the_shadow_segment_test_stops_at_the_hit_and_at_the_light():
    Q, light = (0.0, 0.0, 0.0), (10.0, 0.0, 0.0)
    near = lambda C, r: near_light.py_func(*Q, *np.subtract(light, Q), C, r)
    assert near((5.0, 1.0, 0.0), 1.0)                    # grazes it halfway
    assert not near((5.0, 1.001, 0.0), 1.0)
    assert not near((-1.5, 0.0, 0.0), 1.0)               # behind the hit
    assert not near((11.5, 0.0, 0.0), 1.0)               # beyond the light
    assert near((10.5, 0.0, 0.0), 1.0) and near((-0.5, 0.0, 0.0), 1.0)   # around the light, around Q
    with np.errstate(over="ignore"):
        assert near((5.0, 0.0, 0.0), 1e300)              # overflows: near


def test_a_sphere_whose_moves_trace_most_of_the_image_is_rendered_as_usual():
    scene = random_scene(8, n=5, density=24, lights=1)
    wall = dataclasses.replace(scene.spheres[0], center=(0.0, 0.0, -400.0), radius=300.0)   # behind all, filling the view
    light = dataclasses.replace(scene.lights[0], P=(0.0, 200.0, 0.0))
    shade = dataclasses.replace(scene.spheres[1], center=(0.0, 150.0, -50.0), radius=30.0)   # out of view, under the light
    scene = dataclasses.replace(scene, spheres=(shade,) + scene.spheres[1:] + (wall,), lights=(light,))
    k = len(scene.spheres) - 1
    retrace = Retrace()
    full_image(retrace, pack(scene))
    for y in (1.0, 2.0):                        # the wall fills the canvas: never recorded
        assert full_image(retrace, pack(moved(scene, k, by=(0.0, y, 0.0))))[0] is None
    # the sphere under the light is small on the canvas, its shadow is not: recorded, and after
    # one edit that traces most of the image, dragged as usual
    full_image(retrace, pack(scene))
    assert full_image(retrace, pack(moved(scene, 0, by=(1.0, 0.0, 0.0))))[0] is not None and retrace.traced is None
    rays, image = full_image(retrace, pack(moved(scene, 0, by=(2.0, 0.0, 0.0))))
    assert retrace.traced > 0.5 * 24 * 24 and np.array_equal(image, rendered(pack(moved(scene, 0, by=(2.0, 0.0, 0.0)))))
    for x in (3.0, 4.0):
        assert full_image(retrace, pack(moved(scene, 0, by=(x, 0.0, 0.0))))[0] is None
    full_image(retrace, pack(scene))
    full_image(retrace, pack(moved(scene, 2, by=(1.0, 0.0, 0.0))))                 # another sphere: recorded
    assert full_image(retrace, pack(moved(scene, 2, by=(2.0, 0.0, 0.0))))[0] is not None


def test_the_canvas_share_of_a_sphere():
    scene = pack(random_scene(9, n=3, density=24))
    spheres = scene.spheres.copy()
    spheres[0, :4] = (0.0, 0.0, 0.0, 1.0)           # the canvas is 60 wide at z = 0, seen from z = 80
    spheres[1, :4] = (0.0, 0.0, 79.5, 1.0)          # around the eye
    spheres[2, :4] = (500.0, 0.0, 0.0, 1.0)         # beside the picture
    scene = scene._replace(spheres=np.vstack([spheres, spheres[:1]]))
    scene.spheres[3, :4] = (0.0, 0.0, 90.0, 5.0)    # behind the eye
    assert canvas_share(scene, 0) == pytest.approx((2 * 80 / 79 / 60) ** 2, rel=1e-3)   # its near side at z = 1
    assert canvas_share(scene, 1) == 1.0 and canvas_share(scene, 2) == 0.0 and canvas_share(scene, 3) == 0.0
