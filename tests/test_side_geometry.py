"""The side view's geometry (core/explain/side_geometry.py), without a widget: the plane through the
eye, the view axis and the clicked pixel's ray; what projects where on it; the frame; the framing
into the view's pixels and back."""
import numpy as np
import pytest

from rayscope.core.explain.pixel_tree import RayKind
from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.explain.side_geometry import (Framing, frame, framing, from_plane, plane_axes, plane_normal,
                                                 projector, side_geometry)
from rayscope.core.scene.reader import read_scene

SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-60, 80, 60>, rgb <1, 1, 1> }
light_source { <60, 20, 40>, rgb <0.5, 0.5, 0.8> }
sphere { <0, 0, 0>, 14  color { rgb <1, 1, 1> }
  finish { ambient 0.1 diffuse 0.3 specular 0.8 phong_size 60 transparent 0.6 index 1.4 reflection 0.2 } }
sphere { <-14, 12, -30>, 10  color { rgb <1, 0.2, 0.2> } }
sphere { <-25, 30, 45>, 3 }
"""


@pytest.fixture
def scene():
    return read_scene(SCENE).scene


def test_the_plane_holds_the_view_axis_and_the_ray_and_b_points_toward_the_pixel():
    d = np.array([0.3, -0.4, -0.866])
    u, w = map(np.array, plane_axes(d))
    assert tuple(u) == (0.0, 0.0, -1.0)                        # depth to the right
    assert w @ u == pytest.approx(0) and np.linalg.norm(w) == pytest.approx(1)
    assert w @ d > 0                                           # up is toward the pixel
    assert np.array(plane_normal((u, w))) @ d == pytest.approx(0, abs=1e-12)     # the ray lies in the plane
    assert plane_axes((0.0, 0.0, -1.0))[1] == (0.0, 1.0, 0.0)  # the centre pixel: up is y


def test_the_eye_the_hit_and_the_lights_project_where_they_are(scene):
    tree = inspect_pixel(scene, 25, 14)
    g = side_geometry(scene, tree)
    E, Q = np.array(scene.camera.location), np.array(tree.ray.hit.Q)
    u, w = map(np.array, plane_axes(tree.ray.direction))
    n = np.array(plane_normal((u, w)))
    assert g["eye"] == (0.0, 0.0)
    kind, start, end, hit = g["segments"][0]
    assert kind is RayKind.PRIMARY and hit and start == pytest.approx((0.0, 0.0), abs=1e-9)
    assert end == pytest.approx((E[2] - Q[2], (Q - E) @ w))           # Q at its depth and its height
    assert n @ (Q - E) == pytest.approx(0.0, abs=1e-9)                 # and in the plane
    k, centre, r = next(c for c in g["circles"] if c[0] == tree.ray.hit.sphere)
    assert np.hypot(end[0] - centre[0], end[1] - centre[1]) == pytest.approx(r)   # Q on the cut circle
    for i, at, off in g["lights"]:                                     # each light: its depth, height, offset
        P = np.array(scene.lights[i].P)
        assert at == pytest.approx((E[2] - P[2], (P - E) @ w)) and off == pytest.approx(n @ (P - E))
    assert len(g["segments"]) > 2                                      # refracted and mirror rays follow
    N = next(v for v in g["vectors"] if v[0] == "N")
    assert N[1] == pytest.approx(end) and N[2] == pytest.approx((-tree.ray.hit.N[2], np.array(tree.ray.hit.N) @ w))


def test_the_canvas_is_upright_at_z_0_and_the_frame_holds_eye_canvas_circles_and_lights(scene):
    g = side_geometry(scene, inspect_pixel(scene, 25, 14))
    E = scene.camera.location
    (a0, b0), (a1, b1) = g["canvas"]
    assert a0 == a1 == pytest.approx(E[2])                              # upright, at z = 0, as slide 5
    assert b1 - b0 > 0
    (lo_a, hi_a, lo_b, hi_b), near = frame(g)
    for _, (a, b), radius in g["circles"]:                              # every cut sphere whole in view
        assert lo_a <= a - radius and a + radius <= hi_a and lo_b <= b - radius and b + radius <= hi_b
    assert lo_a <= 0 <= hi_a and lo_a <= a0 <= hi_a and lo_b <= b0 and b1 <= hi_b
    assert {i for i, _, _ in g["lights"]} == near                       # the lights of this scene are near
    for i, (a, b), _ in g["lights"]:
        assert lo_a <= a <= hi_a and lo_b <= b <= hi_b
    assert g["shadows"] and all(len(v[2]) == 2 for v in g["vectors"])


def test_a_light_far_away_stays_out_of_the_frame(scene):
    far = read_scene(SCENE.replace("<-60, 80, 60>", "<-6000, 8000, 6000>")).scene
    g = side_geometry(far, inspect_pixel(far, 20, 20))
    (lo_a, hi_a, lo_b, hi_b), near = frame(g)
    assert 0 not in near and 1 in near and hi_a - lo_a < 500


def test_the_quadratic_marks_both_roots_or_how_far_a_miss_passes(scene):
    tree = inspect_pixel(scene, 20, 20)
    q = side_geometry(scene, tree)["quadratic"]
    (n0, p0, t0), (n1, p1, t1) = q["roots"]
    assert (n0, n1) == ("t0", "t1") and (t0, t1) == tree.ray.hit.roots
    E, d = np.array(scene.camera.location), np.array(tree.ray.direction)
    for point, t in ((p0, t0), (p1, t1)):                 # on the drawn ray, at distance t from the eye
        X = E + t * d
        assert point == pytest.approx((E[2] - X[2], np.hypot(X[0] - E[0], X[1] - E[1])), abs=1e-9)
    assert "takes t0" in q["text"]
    miss = side_geometry(scene, inspect_pixel(scene, 0, 39))["quadratic"]
    assert miss["roots"] == [] and miss["text"].startswith("misses: passes") and "< 0" in miss["text"]


def test_the_framing_shows_the_frame_whole_inside_the_margins_and_maps_back(scene):
    g = side_geometry(scene, inspect_pixel(scene, 25, 14))
    box, _ = frame(g)
    area, margin = (10, 40, 300, 200), 20
    f = framing(box, area, margin)
    lo_a, hi_a, lo_b, hi_b = box
    corners = [f.to_view(a, b) for a in (lo_a, hi_a) for b in (lo_b, hi_b)]
    xs, ys = [c[0] for c in corners], [c[1] for c in corners]
    assert min(xs) >= 10 + margin - 1e-9 and max(xs) <= 310 - margin + 1e-9
    assert min(ys) >= 40 + margin - 1e-9 and max(ys) <= 240 - margin + 1e-9
    assert max(xs) - min(xs) == pytest.approx(300 - 2 * margin) or max(ys) - min(ys) == pytest.approx(200 - 2 * margin)
    assert f.to_view(lo_a, hi_b)[1] < f.to_view(lo_a, lo_b)[1]          # b upward on screen
    eye = f.to_view(0, 0)
    assert f.to_plane(*eye) == pytest.approx((0, 0), abs=1e-9)
    assert Framing(0, 0, 2, 1, 1).to_view(2, 0) == (2, 2)


def test_a_drag_in_the_plane_moves_the_point_under_the_pointer(scene):
    tree = inspect_pixel(scene, 25, 14)
    axes = plane_axes(tree.ray.direction)
    to2 = projector(scene.camera.location, axes)
    C = scene.spheres[0].center
    moved = from_plane(C, 5.0, -3.0, axes)
    a, b = to2(C)
    assert to2(moved) == pytest.approx((a + 5.0, b - 3.0))
    assert np.array(plane_normal(axes)) @ (np.array(moved) - C) == pytest.approx(0, abs=1e-12)   # still as far off the plane
