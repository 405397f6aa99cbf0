"""The lecture's lesson shows what it says: each built-in step's claim, computed from the step's
own scene (scenes/lecture.lesson, its `PATH = VALUE` lines written in) and its own pixel, with the
inspector's ray tree (core.explain.ray_tree.inspect_pixel). A step whose pixel is moved off what
its text speaks of (the refraction step back to the ball's centre, where nothing bends; the
shadow step out of the shadow) fails here.

Each test inspects a few pixels of a small scene: the inspector's kernel runs compiled when numba
has it cached, else uncompiled (core/render/inspect_now.py), a few milliseconds a pixel."""
import math
import re

import pytest

from rayscope.core.explain.board import format_tree
from rayscope.core.explain.constructions import CODE, steps as algorithm_steps
from rayscope.core.explain.pixel_tree import LightStatus, RayKind
from rayscope.core.explain.projection import canvas_point, pixel_of_canvas, pixel_now, sphere_outline, to_pixel
from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.scene.edit import set_value
from rayscope.core.scene.reader import read_scene
from rayscope.core.teaching.lesson import LECTURE_LESSON, read_lesson, step_scene_text

LESSON = read_lesson(LECTURE_LESSON)
BY_TITLE = {s.title: s for s in LESSON.steps}


def step(title):
    """The lesson's step of that title (found by title, so that the tests follow a reordering)."""
    assert title in BY_TITLE, f"no step {title!r} in {LECTURE_LESSON}"
    return BY_TITLE[title]


def scene_of(s, *settings):
    """The step's scene as the window opens it, then each (path, value) of `settings` written in
    as a slider would write it."""
    text, name, _ = step_scene_text(s)
    parsed = read_scene(text, name)
    for path, value in settings:
        parsed = read_scene(set_value(parsed, path, value), name)
    return parsed.scene


def ray_at(scene, pixel):
    return inspect_pixel(scene, *pixel).ray


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def unit(v):
    n = math.sqrt(dot(v, v))
    return tuple(x / n for x in v)


def degrees_between(u, v):
    return math.degrees(math.acos(max(-1.0, min(1.0, dot(unit(u), unit(v))))))


def close(a, b, tol=1e-9):
    return all(abs(x - y) <= tol for x, y in zip(a, b))


def centre_pixel(scene, sphere):
    """The pixel that sees the sphere's centre (its disc's middle)."""
    return pixel_of_canvas(scene.camera, *to_pixel(scene.camera, scene.spheres[sphere].center))


def pixel_seeing(scene, X):
    """The pixel whose ray goes toward the point X."""
    return pixel_of_canvas(scene.camera, *to_pixel(scene.camera, X))


def ends_on(ray):
    """The spheres other than the first hit's that the ray's tree meets, parents first."""
    first = ray.hit.sphere
    return [r.hit.sphere for r in ray.walk() if r.hit is not None and r.hit.sphere != first]


# -- 1. the lecture's scene -------------------------------------------------------------------

def test_the_lecture_scene_is_one_green_glossy_transparent_sphere_under_one_white_light():
    s = step("The scene of slide 24")
    scene = scene_of(s)
    assert len(scene.spheres) == 1 and len(scene.lights) == 1
    sphere, light = scene.spheres[0], scene.lights[0]
    assert sphere.O == (0.0, 1.0, 0.0) and light.Ip == (1.0, 1.0, 1.0)
    # the finish the point text quotes is the scene's, keyword for keyword
    quoted = re.search(r"`(ambient [^`]*)`", s.point).group(1).split()
    said = dict(zip(quoted[::2], map(float, quoted[1::2])))
    f = sphere.finish
    assert said == {"ambient": f.ka, "diffuse": f.kd, "specular": f.ks, "phong_size": f.n,
                    "transparent": f.kt, "index": f.eta}
    assert f.ks > 0 and f.kt > 0                     # glossy and transparent


# -- 2. one ray, one pixel; 15. the same in presentation mode ----------------------------------

@pytest.mark.parametrize("title", ["One ray, one pixel", "In front of the class"])
def test_the_clicked_pixel_is_on_the_sphere_with_N_V_L_and_R_to_draw(title):
    s = step(title)
    scene = scene_of(s)
    ray = ray_at(scene, s.pixel)
    assert ray.hit is not None and ray.hit.sphere == 0 and not ray.hit.inside
    light = ray.lights[0]
    assert light.status is LightStatus.REACHES and light.NdotL > 0.1      # L and R are drawn, lit
    # V points back at the eye: seen from the eye, end-on
    assert close(ray.hit.V, unit(sub(scene.camera.location, ray.hit.Q)), 1e-9)
    assert s.presentation == (title == "In front of the class")


# -- 3. the ambient term ----------------------------------------------------------------------

def test_with_no_light_every_sphere_is_a_flat_disc_of_ka_Ia_O():
    s = step("The ambient term")
    scene = scene_of(s)
    assert scene.lights == () and len(scene.spheres) >= 2
    for k, sphere in enumerate(scene.spheres):
        middle = centre_pixel(scene, k)
        rim = sphere_outline(scene.camera, sphere)[0]
        near_rim = pixel_of_canvas(scene.camera, *[m + 0.5 + 0.85 * (r - m - 0.5) for m, r in zip(middle, rim)])
        expected = tuple(sphere.finish.ka * ia * o for ia, o in zip(scene.Ia, sphere.O))
        for pixel in (middle, near_rim):
            ray = ray_at(scene, pixel)
            assert ray.hit.sphere == k
            assert close(ray.total, expected, 1e-12)                        # no shading, no depth
        # dragging ka brightens the disc evenly: the color is ka times a fixed color
        half = scene_of(s, (f"sphere[{k}].finish.ambient", sphere.finish.ka / 2))
        assert close(ray_at(half, near_rim).total, tuple(c / 2 for c in expected), 1e-12)


# -- 4. the diffuse term ----------------------------------------------------------------------

def test_the_diffuse_term_is_kd_Ip_O_NdotL_and_does_not_move_with_the_viewer():
    s = step("The diffuse term")
    assert s.show == "diffuse term"
    scene = scene_of(s)
    ray = ray_at(scene, s.pixel)
    assert ray.hit.sphere == 0
    light = ray.lights[0]
    f, O = ray.hit.finish, ray.hit.O
    assert light.reaches and light.NdotL > 0
    assert close(light.diffuse, tuple(f.kd * ip * o * light.NdotL for ip, o in zip(light.Ip, O)), 1e-12)
    # beyond the terminator (the side away from the light) N·L < 0 and the term is 0
    C, r = scene.spheres[0].center, scene.spheres[0].radius
    away = unit((-(light.P[0] - C[0]), -(light.P[1] - C[1]), 0.3 * r))
    dark = ray_at(scene, pixel_seeing(scene, tuple(c + r * a for c, a in zip(C, away))))
    assert dark.hit.sphere == 0 and dark.lights[0].status is LightStatus.FACES_AWAY
    assert dark.lights[0].NdotL < 0 and dark.lights[0].diffuse == (0.0, 0.0, 0.0)
    # the camera's location z dragged, the same surface point Q (pinned) keeps its diffuse shade
    for z in (120.0, 60.0):
        moved = scene_of(s, ("camera.location[2]", z))
        there = ray_at(moved, pixel_now(scene.camera, moved.camera, s.pixel, ray.hit.Q))
        assert math.dist(there.hit.Q, ray.hit.Q) < 0.3
        assert close(there.lights[0].diffuse, light.diffuse, 2e-3)


# -- 5 and 6. the specular term, small and large n --------------------------------------------

def specular(ray):
    return max(ray.lights[0].specular)


def test_a_small_n_gives_a_broad_highlight_and_a_large_n_a_sharp_one():
    small, large = step("The specular term, small n"), step("The specular term, large n")
    assert small.show == large.show == "specular term"
    a, b = scene_of(small), scene_of(large)
    assert a.spheres[0].finish.n == 5 and b.spheres[0].finish.n == 300
    # the same sphere, light and eye: the highlight is at the same pixel, the large n step's
    assert (a.camera, a.lights, a.spheres[0].center, a.spheres[0].radius) == \
        (b.camera, b.lights, b.spheres[0].center, b.spheres[0].radius)
    i, j = large.pixel
    off = (i + 20, j + 20)                                # 20 pixels down and right of the highlight
    assert ray_at(a, large.pixel).lights[0].RdotV > 0.999
    assert specular(ray_at(a, off)) > 0.5 * specular(ray_at(a, large.pixel))     # n = 5: falls off slowly
    assert specular(ray_at(b, off)) < 1e-3 * specular(ray_at(b, large.pixel))    # n = 300: fast


def test_the_large_n_step_clicks_the_highlight():
    s = step("The specular term, large n")
    scene = scene_of(s)
    here = ray_at(scene, s.pixel)
    assert here.hit.sphere == 0 and here.lights[0].reaches
    assert here.lights[0].RdotV > 0.999                                   # R·V close to 1
    i, j = s.pixel
    around = [(i + di, j + dj) for di in (-3, 0, 3) for dj in (-3, 0, 3) if (di, dj) != (0, 0)]
    assert all(ray_at(scene, p).lights[0].RdotV < here.lights[0].RdotV for p in around)
    # (R·V)^n falls off fast around it: 10 pixels away the term is under a twentieth of it
    for p in ((i + 10, j), (i - 10, j), (i, j + 10), (i, j - 10)):
        assert specular(ray_at(scene, p)) < 0.05 * specular(here)


def test_with_Q_pinned_the_highlight_moves_with_the_eye_and_the_diffuse_term_stays():
    s = step("The specular term, large n")
    assert "Pin Q" in s.do and "location x" in s.do
    scene = scene_of(s)
    before = ray_at(scene, s.pixel)
    moved = scene_of(s, ("camera.location[0]", 20.0))
    pixel = pixel_now(scene.camera, moved.camera, s.pixel, before.hit.Q)
    after = ray_at(moved, pixel)
    assert math.dist(after.hit.Q, before.hit.Q) < 0.3                   # the same surface point
    assert abs(after.lights[0].NdotL - before.lights[0].NdotL) < 2e-3
    assert close(after.lights[0].diffuse, before.lights[0].diffuse, 2e-3)
    assert after.lights[0].RdotV < before.lights[0].RdotV - 0.02          # R·V changes
    assert specular(after) < 0.01 * specular(before)                      # the highlight has moved on


# -- 7. computing R ---------------------------------------------------------------------------

def test_R_is_2N_NdotL_minus_L_and_the_inspector_writes_it_between_NdotL_and_the_specular_term():
    s = step("Computing R")
    scene = scene_of(s)
    tree = inspect_pixel(scene, *s.pixel)
    ray = tree.ray
    assert ray.hit.sphere == 0
    light, N = ray.lights[0], ray.hit.N
    assert light.reaches
    assert close(light.R, tuple(2 * n * light.NdotL - l for n, l in zip(N, light.L)), 1e-12)
    # the mirror image of L about N: the same angle to N on the other side, in the plane of N and L
    assert abs(dot(light.R, N) - dot(light.L, N)) < 1e-12
    lines = format_tree(tree).splitlines()
    r_line = next(k for k, line in enumerate(lines) if "R = 2N(N·L) - L = (" in line)
    ndotl_line = next(k for k, line in enumerate(lines) if "N·L = " in line and "light 0: L = " in line)
    assert ndotl_line < r_line
    assert "R·V = " in lines[r_line]
    assert lines[r_line + 1].strip().startswith("specular = ks·Ip·O·max(R·V, 0)^n")


# -- 8. the roots and the normal --------------------------------------------------------------

def test_the_ray_takes_the_smaller_positive_root_and_N_is_Q_minus_C_over_r():
    s = step("The ray meets the sphere; its normal")
    scene = scene_of(s)
    tree = inspect_pixel(scene, *s.pixel)
    ray, hit = tree.ray, tree.ray.hit
    sphere = scene.spheres[hit.sphere]
    t0, t1 = hit.roots
    assert 0 < t0 < t1 and hit.root_taken == "t0" and hit.t == t0
    for t in (t0, t1):                                     # both are roots of slide 22's quadratic
        X = tuple(o + t * d for o, d in zip(ray.origin, ray.direction))
        assert abs(math.dist(X, sphere.center) - sphere.radius) < 1e-9
    assert close(hit.Q, tuple(e + t0 * d for e, d in zip(scene.camera.location, ray.direction)), 1e-9)
    assert close(hit.N, tuple((q - c) / sphere.radius for q, c in zip(hit.Q, sphere.center)), 1e-12)
    # the step opens the algorithm at "find intersection point Q", and the next step is the normal
    walk = algorithm_steps(scene, tree)
    assert s.view == "algorithm"
    line = walk[s.algorithm_step - 1][0]
    assert "find intersection point Q" in CODE[line] and "normal N" in CODE[walk[s.algorithm_step][0]]


@pytest.mark.parametrize("title", ["The ray meets the sphere; its normal", "Transparency and refraction"])
def test_a_refracted_ray_starts_inside_takes_the_other_root_and_flips_the_normal(title):
    s = step(title)
    ray = ray_at(scene_of(s), s.pixel)
    inner = ray.children[0]
    assert inner.kind is RayKind.REFRACTED and inner.hit.sphere == ray.hit.sphere
    assert inner.hit.inside and inner.hit.root_taken == "t1" and inner.hit.roots[0] <= 0
    assert close(inner.hit.N, tuple(-c for c in inner.hit.N0), 0.0)


# -- 9. pixels and the window -----------------------------------------------------------------

def test_at_density_40_the_top_left_ray_goes_through_the_centre_of_its_1_5_square():
    s = step("Pixels and the window")
    scene = scene_of(s)
    camera = scene.camera
    assert (camera.screen_size, camera.density) == (60, 40) and s.pixel == (0, 0)
    assert camera.screen_size / camera.density == 1.5                      # Δw
    ray = ray_at(scene, s.pixel)
    t = -ray.origin[2] / ray.direction[2]                                   # where it crosses z = 0
    through = tuple(o + t * d for o, d in zip(ray.origin, ray.direction))
    assert close(through, (-29.25, 29.25, 0.0), 1e-9)
    assert close(canvas_point(camera, *s.pixel), (-29.25, 29.25, 0.0), 1e-12)
    assert "(-29.25, 29.25, 0)" in s.point


# -- 10. several lights -----------------------------------------------------------------------

def test_each_light_has_its_own_NdotL_and_RdotV_and_the_lights_colors_add():
    s = step("Several lights")
    scene = scene_of(s)
    assert s.show == "light 0 alone" and len(scene.lights) == 3
    assert s.pixel is None                                   # "click a pixel": the disc's middle here
    ray = ray_at(scene, centre_pixel(scene, 0))
    assert [lt.light for lt in ray.lights] == [0, 1, 2] and all(lt.reaches for lt in ray.lights)
    assert len({round(lt.NdotL, 6) for lt in ray.lights}) == 3
    assert len({round(lt.RdotV, 6) for lt in ray.lights}) == 3
    # a light alone: its diffuse and specular terms, in its own color (red, green, blue)
    for lt in ray.lights:
        assert all((c == 0) == (ip == 0) for c, ip in zip(lt.diffuse, lt.Ip))
    # the full image: the ambient term plus the lights' terms, added
    summed = tuple(a + sum(lt.diffuse[c] + lt.specular[c] for lt in ray.lights) for c, a in enumerate(ray.ambient))
    assert close(ray.total, summed, 1e-12)
    assert all(ray.total[c] > ray.ambient[c] + 0.1 for c in range(3))      # all three are seen there


# -- 11. shadows ------------------------------------------------------------------------------

def test_the_shadow_step_clicks_a_point_whose_shadow_ray_the_small_sphere_blocks():
    s = step("Shadows")
    scene = scene_of(s)
    tree = inspect_pixel(scene, *s.pixel)
    ray = tree.ray
    assert ray.hit.sphere == 0                                              # on the large sphere
    light = ray.lights[0]
    assert light.status is LightStatus.BLOCKED and light.blocked_by == 1 and light.NdotL > 0
    assert light.diffuse == light.specular == (0.0, 0.0, 0.0)
    small = scene.spheres[1]
    assert abs(math.dist(light.blocked_at, small.center) - small.radius) < 1e-9
    assert "blocked by sphere 1" in format_tree(tree)


def test_on_the_large_spheres_far_side_the_light_faces_away():
    s = step("Shadows")
    scene = scene_of(s)
    big, P = scene.spheres[0], scene.lights[0].P
    away = unit((-(P[0] - big.center[0]), -(P[1] - big.center[1]), 0.3 * big.radius))
    ray = ray_at(scene, pixel_seeing(scene, tuple(c + big.radius * a for c, a in zip(big.center, away))))
    assert ray.hit.sphere == 0
    assert ray.lights[0].status is LightStatus.FACES_AWAY and ray.lights[0].NdotL < 0


# -- 12. transparency and refraction ----------------------------------------------------------

def refracted_direction(s, eta):
    ray = ray_at(scene_of(s, ("sphere[0].finish.index", eta)), s.pixel)
    assert ray.hit.sphere == 0 and ray.children and ray.children[0].kind is RayKind.REFRACTED
    return ray.direction, ray.children[0].direction


def test_the_refraction_step_clicks_where_the_ray_bends():
    s = step("Transparency and refraction")
    _, at_133 = refracted_direction(s, 1.33)
    _, at_16 = refracted_direction(s, 1.6)
    assert degrees_between(at_133, at_16) >= 5.0
    # at eta = 1 nothing bends: the refracted ray goes on along the primary ray
    primary, at_1 = refracted_direction(s, 1.0)
    assert degrees_between(primary, at_1) < 1e-6


def test_the_glass_shows_the_spheres_behind_it_upside_down():
    s = step("Transparency and refraction")
    scene = scene_of(s)
    glass = centre_pixel(scene, 0)
    side = [math.copysign(1, p - g) for p, g in zip(s.pixel, glass)]       # where on the glass
    behind = {k for k, sp in enumerate(scene.spheres) if sp.center[2] < scene.spheres[0].center[2]}

    def quadrant(k):
        return [math.copysign(1, p - g) for p, g in zip(centre_pixel(scene, k), glass)]

    seen = ends_on(ray_at(scene, s.pixel))
    assert seen and seen[-1] in behind
    assert quadrant(seen[-1]) == [-x for x in side]                        # the opposite corner
    assert "green" in s.point and scene.spheres[seen[-1]].O[1] == max(scene.spheres[seen[-1]].O)
    straight = ends_on(ray_at(scene_of(s, ("sphere[0].finish.index", 1.0)), s.pixel))
    assert straight and quadrant(straight[-1]) == side                      # at eta = 1, the right way up


def test_the_inspector_shows_mu_entering_and_leaving_snells_k_and_kt_weighing_the_refracted_ray():
    s = step("Transparency and refraction")
    ray = ray_at(scene_of(s), s.pixel)
    t, inner = ray.transmission, ray.children[0]
    eta = ray.hit.finish.eta
    assert t.kt == ray.hit.finish.kt > 0
    assert abs(t.mu - 1 / eta) < 1e-12 and abs(inner.transmission.mu - eta) < 1e-12
    assert abs(t.k - (1 - t.mu ** 2 * (1 - t.cos_i ** 2))) < 1e-12 and not t.tir
    assert close(t.color, tuple(t.kt * c for c in inner.total), 1e-12)


# -- 13. total internal reflection ------------------------------------------------------------

def test_the_bubbles_rim_is_totally_reflected_toward_a_ball_outside_the_view():
    s = step("Total internal reflection")
    scene = scene_of(s)
    tree = inspect_pixel(scene, *s.pixel)
    ray = tree.ray
    assert ray.hit.sphere == 0 and ray.hit.finish.eta == 0.67 and "0.67" in s.do
    assert ray.transmission.tir and ray.transmission.k < 0
    bounced = ray.children[0]
    assert bounced.kind is RayKind.TOTAL_INTERNAL_REFLECTION
    assert bounced.hit is not None and bounced.hit.sphere in (1, 2)         # the image of a ball
    lit = bounced.lights[0]
    assert lit.reaches and lit.NdotL > 0.3                                 # its lit side: a bright image
    assert ray.total[0] > 3 * scene.background[0]                           # orange, well above the blue around
    assert "orange" in s.point and scene.spheres[bounced.hit.sphere].O[0] == max(scene.spheres[bounced.hit.sphere].O)
    assert "< 0: total internal reflection" in format_tree(tree)
    # the two balls are outside the view: their silhouettes lie wholly off the image
    d = scene.camera.density
    for k in (1, 2):
        outline = sphere_outline(scene.camera, scene.spheres[k])
        assert outline and all(not (0 <= x <= d and 0 <= y <= d) for x, y in outline)
        assert all(ray_at(scene, (i, d // 2)).hit is None for i in (0, d - 1))   # the image's edges


# -- 14. mirrors ------------------------------------------------------------------------------

def test_the_mirror_step_clicks_a_mirror_ray_that_meets_the_green_sphere():
    s = step("Mirrors (kr)")
    scene = scene_of(s)
    ray = ray_at(scene, s.pixel)
    assert ray.hit.sphere == 0 and ray.hit.finish.kr > 0                     # the middle sphere
    mirror = [c for c in ray.children if c.kind is RayKind.MIRROR]
    assert len(mirror) == 1
    m = mirror[0]
    d, N = ray.direction, ray.hit.N
    assert close(m.direction, tuple(x - 2 * dot(d, N) * n for x, n in zip(d, N)), 1e-9)
    green = m.hit.sphere
    O = scene.spheres[green].O
    assert green != 0 and "green" in s.do and O[1] > max(O[0], O[2])
    assert m.lights[0].reaches and m.lights[0].NdotL > 0.3                 # its lit side: the image shows
    assert close(ray.reflection.color, tuple(ray.hit.finish.kr * c for c in m.total), 1e-12)
    # the small spheres are no mirrors: the tree stops at them, well before max_trace_level
    assert m.hit.finish.kr == 0 and m.children == () and scene.max_trace_level > 2


# -- every step ------------------------------------------------------------------------------

def test_every_step_is_checked_here():
    checked = {"The scene of slide 24", "One ray, one pixel", "The ambient term", "The diffuse term",
               "The specular term, small n", "The specular term, large n", "Computing R",
               "The ray meets the sphere; its normal", "Pixels and the window", "Several lights", "Shadows",
               "Transparency and refraction", "Total internal reflection", "Mirrors (kr)", "In front of the class"}
    assert set(BY_TITLE) == checked
