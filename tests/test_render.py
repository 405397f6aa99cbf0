"""Pixel values of small scenes, each computed here by hand from SPEC sections 2 to 4.

The camera is at (0, 0, 80) with a 60-wide window and density 3, so the centre pixel
(1, 1) looks straight down -z through the canvas origin: d = (0, 0, -1).
"""
import math

import numpy as np
import pytest

from rayscope.core.render import limits
from rayscope.core.errors import RayscopeError
from rayscope.core.scene.reader import read_scene
from rayscope.core.render.renderer import render

CAMERA = "camera { location <0, 0, 80> screen_size 60 density 3 }\n"


def pixel(text, i=1, j=1, aa=1):
    return tuple(int(c) for c in render(read_scene(text).scene, aa=aa).image[j, i])


def to8(v):
    return tuple(math.floor(255 * min(1.0, max(0.0, c)) + 0.5) for c in v)


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


# A sphere of radius 10 at the origin: the centre ray hits Q = (0, 0, 10), N = V = (0, 0, 1).
# A light at (0, 30, 50): P - Q = (0, 30, 40), so L = (0, 0.6, 0.8), N·L = 0.8,
# R = 2N(N·L) - L = (0, -0.6, 0.8), R·V = 0.8.
LIGHT = "light_source { <0, 30, 50>, rgb <1, 0.5, 0.25> }\n"
IA = (0.2, 0.4, 0.6)
IP = (1, 0.5, 0.25)
O = (0.5, 1, 0.25)
SPHERE = "sphere { <0, 0, 0>, 10 color { rgb <0.5, 1, 0.25> } finish { %s } }\n"


def scene(finish, extra="", lights=LIGHT):
    return CAMERA + "light_ambient { rgb <0.2, 0.4, 0.6> }\n" + lights + SPHERE % finish + extra


def test_background_where_nothing_is_hit():
    assert pixel(CAMERA + "background { rgb <0.25, 0.5, 1> }") == to8((0.25, 0.5, 1))


def test_ambient_only_pixel_is_ka_Ia_O():
    ka = 0.7
    assert pixel(scene("ambient 0.7 diffuse 0", lights="")) == to8([ka * IA[c] * O[c] for c in range(3)])


def test_diffuse_pixel_adds_kd_Ip_O_NdotL():
    ka, kd, NdotL = 0.1, 0.6, 0.8
    expected = [ka * IA[c] * O[c] + kd * IP[c] * O[c] * NdotL for c in range(3)]
    assert pixel(scene("ambient 0.1 diffuse 0.6")) == to8(expected)


def test_highlight_pixel_adds_ks_Ip_O_RdotV_to_the_n():
    ka, kd, ks, n, RdotV, NdotL = 0.1, 0.3, 0.9, 3.5, 0.8, 0.8
    expected = [ka * IA[c] * O[c] + kd * IP[c] * O[c] * NdotL + ks * IP[c] * O[c] * RdotV ** n for c in range(3)]
    assert pixel(scene("ambient 0.1 diffuse 0.3 specular 0.9 phong_size 3.5")) == to8(expected)


def test_shadowed_pixel_keeps_only_the_ambient_term():
    # a small sphere on the segment from Q = (0, 0, 10) to the light, off the primary ray
    blocker = "sphere { <0, 15, 30>, 2 }\n"
    ka = 0.1
    lit = pixel(scene("ambient 0.1 diffuse 0.6"))
    shadowed = pixel(scene("ambient 0.1 diffuse 0.6", blocker))
    assert shadowed == to8([ka * IA[c] * O[c] for c in range(3)])
    assert shadowed != lit


def test_a_light_behind_the_surface_gives_nothing():
    behind = "light_source { <0, 0, -50>, rgb <1, 1, 1> }\n"
    assert pixel(scene("ambient 0.1 diffuse 0.6", lights=behind)) == to8([0.1 * IA[c] * O[c] for c in range(3)])


def test_transparent_spheres_block_light_too():
    glass = "sphere { <0, 15, 30>, 2 finish { transparent 1 index 1 } }\n"
    assert pixel(scene("ambient 0.1 diffuse 0.6", glass)) == to8([0.1 * IA[c] * O[c] for c in range(3)])


def refract(d, N, mu):
    cos_i = -np.dot(d, N)
    k = 1 - mu * mu * (1 - cos_i * cos_i)
    return unit(mu * d + (mu * cos_i - math.sqrt(k)) * N)


def first_hit(o, d, C, r):
    f = o - C
    b = np.dot(f, d)
    disc = b * b - (np.dot(f, f) - r * r)
    if disc < 0:
        return None
    for t in (-b - math.sqrt(disc), -b + math.sqrt(disc)):
        if t > 1e-9:
            return t
    return None


def test_a_ray_refracted_through_a_glass_sphere_bends_by_snell():
    # Column 0 of a 3-wide image looks at x = -20 on the canvas; a clear glass ball
    # (eta 1.5, kt 1, no local light) bends that ray; behind it, two walls of color.
    eta = 1.5
    text = (CAMERA + "light_ambient { rgb <1, 1, 1> }\n"
            "sphere { <-12, 0, 20>, 9 finish { ambient 0 diffuse 0 transparent 1 index 1.5 } }\n"
            "sphere { <-1015, 0, -200>, 985 color { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }\n"
            "sphere { <955, 0, -200>, 985 color { rgb <0, 1, 0> } finish { ambient 1 diffuse 0 } }\n"
            "background { rgb <0, 0, 1> }\n")
    E = np.array([0.0, 0.0, 80.0])
    d = unit(np.array([-20.0, 0.0, 0.0]) - E)
    glass, r = np.array([-12.0, 0.0, 20.0]), 9.0
    t = first_hit(E, d, glass, r)
    Q = E + t * d
    N = (Q - glass) / r
    inside_d = refract(d, N, 1 / eta)
    t2 = first_hit(Q, inside_d, glass, r)
    Q2 = Q + t2 * inside_d
    N2 = -(Q2 - glass) / r                   # facing the ray, which is inside
    out_d = refract(inside_d, N2, eta)
    walls = {(1, 0, 0): np.array([-1015.0, 0, -200]), (0, 1, 0): np.array([955.0, 0, -200])}
    hits = {color: first_hit(Q2, out_d, C, 985.0) for color, C in walls.items()}
    hits = {color: t for color, t in hits.items() if t is not None}
    expected = min(hits, key=hits.get) if hits else (0, 0, 1)
    straight = {color: first_hit(E, d, C, 985.0) for color, C in walls.items()}
    straight = {color: t for color, t in straight.items() if t is not None}
    straight_color = min(straight, key=straight.get) if straight else (0, 0, 1)
    assert expected != straight_color        # the test tells bending from no bending
    assert pixel(text, i=0, j=1) == to8(expected)


def test_total_internal_reflection_continues_in_the_mirror_direction():
    # The eye sits inside a glass sphere (centre (0, 8, 75), r 10). The centre ray meets the
    # wall at Q = (0, 0, 69) with cos_i = 0.6: k = 1 - 1.5²(1 - 0.36) < 0, so it reflects and
    # hits the wall again (local ka·Ia·O = 0.2); had it refracted, it would see the blue background.
    text = ("camera { location <0, 0, 80> screen_size 60 density 3 }\n"
            "light_ambient { rgb <0.2, 0.2, 0.2> } background { rgb <0, 0, 1> }\n"
            "global_settings { max_trace_level 2 }\n"
            "sphere { <0, 8, 75>, 10 finish { ambient 1 diffuse 0 transparent 0.5 index 1.5 } }\n")
    assert 1 - 1.5 ** 2 * (1 - 0.6 ** 2) < 0
    assert pixel(text) == to8((0.2 + 0.5 * 0.2,) * 3)


# The eye at (0, 0, 40), a red ball behind it (centre z 60, r 15), looks down -z at a gray
# mirror ball: the centre ray hits it at (0, 0, 10), M = (0, 0, 1) goes back up the axis
# and meets the red ball: I = 1·1·0.2 + 0.5·(1·1·(1, 0, 0)).
MIRROR_PAIR = ("camera { location <0, 0, 40> screen_size 60 density 3 }\n"
               "light_ambient { rgb <1, 1, 1> } background { rgb <0, 0, 1> }\n"
               "sphere { <0, 0, 0>, 10 color { rgb <0.2, 0.2, 0.2> } finish { ambient 1 diffuse 0 reflection 0.5 } }\n"
               "sphere { <0, 0, 60>, 15 color { rgb <1, 0, 0> } finish { ambient 1 diffuse 0 } }\n")


def test_mirror_reflection_adds_kr_M():
    assert pixel(MIRROR_PAIR) == to8((0.2 + 0.5, 0.2, 0.2))


def test_max_trace_level_1_stops_every_secondary_ray():
    assert pixel(MIRROR_PAIR + "global_settings { max_trace_level 1 }") == to8((0.2, 0.2, 0.2))


def test_adc_bailout_stops_a_ray_whose_weight_is_too_small():
    base = MIRROR_PAIR
    assert pixel(base + "global_settings { adc_bailout 0.6 }") == to8((0.2, 0.2, 0.2))   # 0.5 < 0.6
    assert pixel(base + "global_settings { adc_bailout 0.5 }") == to8((0.7, 0.2, 0.2))   # 0.5 >= 0.5


def test_antialiasing_averages_clamped_samples():
    # density 1, aa 2: samples aim at (±15, ±15, 0). Only the top-left one hits an
    # over-bright sphere (ka·Ia·O = 2 per channel, clamped to 1); three see the background 0.2.
    text = ("camera { location <0, 0, 80> screen_size 60 density 1 }\n"
            "light_ambient { rgb <2, 2, 2> } background { rgb <0.2, 0.2, 0.2> }\n"
            "sphere { <-15, 15, 0>, 3 finish { ambient 1 diffuse 0 } }\n")
    mean_of_clamped = (1 + 3 * 0.2) / 4
    assert pixel(text, 0, 0, aa=2) == to8((mean_of_clamped,) * 3)
    assert to8(((2 + 3 * 0.2) / 4,) * 3) != to8((mean_of_clamped,) * 3)   # clamping first matters


@pytest.mark.parametrize("v", [0.3, 0.7, 0.5 / 255, 1.5 / 255, 0.999, 1e-9])
def test_8bit_is_floor_of_255v_plus_half(v):
    text = CAMERA + f"background {{ rgb <{v!r}, {v!r}, {v!r}> }}"
    assert pixel(text) == (math.floor(255 * v + 0.5),) * 3


def test_8bit_rounding_differs_from_truncation_somewhere():
    assert any(math.floor(255 * v + 0.5) != int(255 * v) for v in (0.3, 0.7, 1.5 / 255))


def test_primary_rays_see_objects_between_the_eye_and_the_canvas():
    text = CAMERA + "light_ambient { rgb <1, 1, 1> }\nsphere { <0, 0, 40>, 5 finish { ambient 1 diffuse 0 } }\n"
    assert pixel(text) == (255, 255, 255)


def test_pixel_centres_follow_the_spec_formula():
    # density 4, screen 8: pixel (3, 0) has its centre at (-4 + 3.5·2, 4 - 0.5·2, 0) = (3, 3, 0);
    # a small sphere there is seen by that pixel alone.
    text = ("camera { location <0, 0, 80> screen_size 8 density 4 }\n"
            "light_ambient { rgb <1, 1, 1> }\nsphere { <3, 3, 0>, 0.3 finish { ambient 1 diffuse 0 } }\n")
    image = render(read_scene(text).scene).image
    lit = np.argwhere(image[:, :, 0] > 0)
    assert lit.tolist() == [[0, 3]]


def test_too_large_an_image_is_refused_with_its_figure_before_allocating(monkeypatch):
    monkeypatch.setattr(limits, "available_memory", lambda: 10 * 2**20)
    monkeypatch.setattr(np, "zeros", lambda *a, **k: pytest.fail("allocated before checking"))
    scene = read_scene("camera { density 16384 }").scene
    with pytest.raises(RayscopeError, match=r"16384 x 16384 pixels needs 2\.2 GiB, but only 0\.0 GiB"):
        render(scene)


def test_no_work_the_scene_does_not_need():
    # kd = ks = 0: no shadow rays; kt = kr = 0: no secondary rays. One ray per pixel.
    text = (CAMERA + LIGHT + "light_ambient { rgb <1, 1, 1> }\n"
            "sphere { <0, 0, 0>, 10 finish { ambient 1 diffuse 0 specular 0 } }\n")
    assert render(read_scene(text).scene).rays == 9
    lit = CAMERA + LIGHT + "sphere { <0, 0, 0>, 10 }\n"
    assert render(read_scene(lit).scene).rays == 9 + 1     # one shadow ray, from the one hit pixel
