"""The exercises (docs/exercises.md): a file of right functions checks, each typical mistake is
reported with a pixel, each kind of broken student code is one line naming the student's file and
line, and the lecture's answers are the renderer's own."""
import os
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from rayscope.core.teaching.exercises.catalogue import EXERCISES
from rayscope.core.teaching.exercises.pixels import facts, kernels, scene_of
from rayscope.core.teaching.exercises.reference import LECTURE
from rayscope.core.teaching.exercises.runner import check_in_process

RIGHT = '''\
import math


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def canvas_point(i, j, screen_size, density):
    s = screen_size
    return (-s / 2 + (i + 0.5) * s / density, s / 2 - (j + 0.5) * s / density)


def hit_sphere(origin, d, center, r):
    f = [origin[k] - center[k] for k in range(3)]
    b = dot(f, d)
    disc = b * b - (dot(f, f) - r * r)
    if disc < 0:
        return None
    for t in (-b - math.sqrt(disc), -b + math.sqrt(disc)):
        if t > 0:
            return t
    return None


def normal(Q, center, r):
    return tuple((Q[k] - center[k]) / r for k in range(3))


def ambient(ka, Ia, O):
    return tuple(ka * Ia[c] * O[c] for c in range(3))


def diffuse(kd, Ip, O, N, L):
    return tuple(kd * Ip[c] * O[c] * dot(N, L) for c in range(3))


def specular(ks, Ip, O, R, V, n):
    return tuple(ks * Ip[c] * O[c] * max(dot(R, V), 0) ** n for c in range(3))


def reflect(N, L):
    return tuple(2 * N[k] * dot(N, L) - L[k] for k in range(3))


def refract(d, N, mu):
    cos_i = -dot(d, N)
    k = 1 - mu * mu * (1 - cos_i * cos_i)
    if k < 0:
        return None
    return tuple(mu * d[c] + (mu * cos_i - math.sqrt(k)) * N[c] for c in range(3))


def local(ka, kd, ks, n, O, Ia, N, V, lights):
    I = list(ambient(ka, Ia, O))
    for Ip, L, S in lights:
        if S and dot(N, L) > 0:
            d, s = diffuse(kd, Ip, O, N, L), specular(ks, Ip, O, reflect(N, L), V, n)
            I = [I[c] + d[c] + s[c] for c in range(3)]
    return tuple(I)
'''

# One typical mistake per exercise: (the right line, the wrong one)
MISTAKES = {
    "canvas_point": ("s / 2 - (j + 0.5) * s / density)", "-s / 2 + (j + 0.5) * s / density)"),    # j flipped
    "hit_sphere": ("for t in (-b - math.sqrt(disc), -b + math.sqrt(disc)):",
                   "for t in (-b + math.sqrt(disc),):"),                                      # the far root
    "normal": ("(Q[k] - center[k]) / r for", "(Q[k] - center[k]) for"),                       # not divided by r
    "ambient": ("ka * Ia[c] * O[c] for", "ka * Ia[c] for"),                                   # O forgotten
    "diffuse": ("kd * Ip[c] * O[c] * dot(N, L)", "kd * Ip[c] * O[c] * abs(dot(N, L)) * 0.5"),
    "specular": ("max(dot(R, V), 0) ** n", "dot(R, V) ** n"),                                 # max missing
    "reflect": ("2 * N[k] * dot(N, L) - L[k]", "L[k] - 2 * N[k] * dot(N, L)"),                 # sign
    "refract": ("    if k < 0:\n        return None\n", "    k = abs(k)\n"),                    # TIR missing
    "local": ("if S and dot(N, L) > 0:", "if dot(N, L) > 0:"),                                # shadows ignored
}


def write(tmp_path, text, name="mine.py"):
    path = tmp_path / name
    path.write_text(textwrap.dedent(text))
    return path


def rayscope(*words, cwd):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    return subprocess.run([sys.executable, "-m", "rayscope", *words], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=300)


def test_a_file_of_all_nine_right_functions_checks_in_20_s(tmp_path):
    write(tmp_path, RIGHT)
    start = time.perf_counter()
    out = rayscope("exercise", "check", "mine.py", cwd=tmp_path)
    seconds = time.perf_counter() - start
    assert out.returncode == 0, out.stdout + out.stderr
    for e in EXERCISES:
        line = next(x for x in out.stdout.splitlines() if x.startswith(f"{e.name}: "))
        agree, total = line.split(": ")[1].split(" pixels")[0].split(" of ")
        assert agree == total and int(total) > 100, line
    assert "9 of 9 functions agree at every pixel" in out.stdout
    assert seconds <= 20, f"{seconds:.1f} s"


def test_each_typical_mistake_is_reported_with_a_pixel(tmp_path):
    text = RIGHT
    for right, wrong in MISTAKES.values():
        assert right in text
        text = text.replace(right, wrong)
    write(tmp_path, text)
    result = check_in_process(tmp_path / "mine.py", "mine.py")
    assert [r.name for r in result.results] == [e.name for e in EXERCISES]
    for r in result.results:
        assert r.error is None and not r.ok and r.first is not None, (r.name, r.error)
        assert r.agree < r.total and r.first.pixel in r.wrong
    out = rayscope("exercise", "check", "mine.py", cwd=tmp_path)
    assert out.returncode == 1
    assert out.stdout.count("first disagreeing pixel") == 9 and "Traceback" not in out.stdout + out.stderr
    reflect = out.stdout.split("reflect: ")[1].splitlines()
    assert "inputs:    N = (" in reflect[2] and "yours:" in reflect[3] and "lecture's:" in reflect[4]


def test_the_mistake_shows_where_it_matters():
    """Each scene is chosen so that its mistakes show: lit pixels where R·V < 0 (specular's max), a
    shadow from another sphere on a lit side (local's S), total internal reflection (refract), rays
    from inside a sphere and a sphere behind the eye (hit_sphere)."""
    shading, glass = facts("exercise_shading"), facts("exercise_glass")
    lit = [light for px in shading if px.hit for light in px.lights]
    assert sum(light.reaches and light.RdotV < 0 for light in lit) >= 20
    assert sum(light.NdotL > 0 and light.S == 0 for light in lit) >= 20
    crossings = [px.crossing for px in glass if px.crossing]
    assert sum(c.T is None for c in crossings) >= 10 and sum(c.T is not None for c in crossings) >= 50
    behind = scene_of("exercise_glass").spheres[3]
    assert sum(LECTURE["hit_sphere"](px.E, px.d, behind.center, behind.radius) is None for px in glass) == len(glass)


def test_the_lecture_s_local_color_is_the_renderer_s_image():
    """The reference's local sum over the scene's facts, clamped and rounded, is the numpy
    renderer's image (the shading scene has no kt, no kr: the local color is the pixel)."""
    from rayscope.core.render.numpy_renderer import render_numpy
    scene = scene_of("exercise_shading")
    n = scene.camera.density
    ours = np.zeros((n, n, 3), np.uint8)
    for px in facts("exercise_shading"):
        if px.hit:
            f = scene.spheres[px.hit.sphere].finish
            color = LECTURE["local"](f.ka, f.kd, f.ks, f.n, scene.spheres[px.hit.sphere].O, scene.Ia, px.hit.N,
                                     px.hit.V, [(light.Ip, light.L, light.S) for light in px.lights])
            ours[px.j, px.i] = [np.floor(255 * min(1.0, max(0.0, c)) + 0.5) for c in color]
    assert np.array_equal(ours, render_numpy(scene))
    assert ours.any()


def test_the_lecture_s_answers_are_the_inspector_s_numbers():
    """At a few pixels the inspector's ray tree (the renderer's own arithmetic) gives the same t, N0,
    R, diffuse, specular and refracted direction as the reference functions."""
    from rayscope.core.explain.ray_tree import inspect_pixel
    statuses = set()
    for name, (i, j) in (("exercise_shading", (11, 7)), ("exercise_shading", (16, 16)), ("exercise_glass", (8, 14))):
        scene = scene_of(name)
        ray = inspect_pixel(scene, i, j).samples[0].ray
        hit = ray.hit
        assert LECTURE["hit_sphere"](ray.origin, ray.direction, hit.C, hit.r) == hit.t
        assert np.allclose(LECTURE["normal"](hit.Q, hit.C, hit.r), hit.N0, rtol=0, atol=1e-15)
        x, y = LECTURE["canvas_point"](i, j, scene.camera.screen_size, scene.camera.density)
        v = kernels()["vec"]
        assert v.normalize(v.sub((x, y, 0.0), ray.origin))[0] == ray.direction
        assert LECTURE["ambient"](hit.finish.ka, hit.Ia, hit.O) == ray.ambient
        lights = [(light.Ip, light.L, 0 if light.status.value == "blocked" else 1) for light in ray.lights]
        statuses |= {light.status.value for light in ray.lights}
        f = hit.finish
        assert LECTURE["local"](f.ka, f.kd, f.ks, f.n, hit.O, hit.Ia, hit.N, hit.V, lights) == ray.local
        for light in ray.lights:
            assert LECTURE["reflect"](hit.N, light.L) == light.R
            if light.status.value == "reaches":
                assert LECTURE["diffuse"](hit.finish.kd, light.Ip, hit.O, hit.N, light.L) == light.diffuse
                assert LECTURE["specular"](f.ks, light.Ip, hit.O, light.R, hit.V, f.n) == light.specular
        if hit.finish.kt > 0:
            child = ray.children[0]
            assert LECTURE["refract"](ray.direction, hit.N, ray.transmission.mu) == child.direction
            assert ray.transmission.k > 0
    assert {"reaches", "blocked"} <= statuses          # the local sum was held to a shadow too


BROKEN = '''\
import math


def normal(Q, center, r):
    return (Q[0] - center[0]) / r


def ambient(ka, Ia, O):
    return (ka * Ia[0], ka * Ia[1])


def diffuse(kd, Ip, O, N, L):
    x = kd * Ip[0]


def specular(ks, Ip, O, R, V, n):
    a = float("nan")
    return (a, a, a)


def reflect(N, L):
    nl = N[0] * L[0]
    return tuple(2 * N[k] / (nl - nl) for k in range(3))


def local(ka, kd, ks, n, O, Ia, N, V, lights):
    while True:
        pass
'''


def test_broken_functions_each_give_one_line_with_the_student_s_file_and_line(tmp_path):
    write(tmp_path, BROKEN)
    out = rayscope("exercise", "check", "mine.py", "--time-limit", "1", cwd=tmp_path)
    assert out.returncode == 1
    text = out.stdout + out.stderr
    assert "Traceback" not in text and "rayscope/core" not in text and "site-packages" not in text
    line = {x.split(": ")[1].split(" at pixel")[0]: x for x in out.stdout.splitlines()[1:-1]}
    assert line["normal"].startswith("mine.py:5: normal at pixel (")
    assert "a number; it should return a vector" in line["normal"]
    assert line["ambient"].startswith("mine.py:9: ambient at pixel (") and "2 components" in line["ambient"]
    assert line["diffuse"].startswith("mine.py:13: diffuse at pixel (") and "returned None" in line["diffuse"]
    assert line["specular"].startswith("mine.py:18: specular at pixel (") and "is nan" in line["specular"]
    assert line["reflect"].startswith("mine.py:23: reflect at pixel (") and "ZeroDivisionError" in line["reflect"]
    assert line["local"].startswith("mine.py:27: local at pixel (") and "stopped after 1 s" in line["local"]


def test_a_syntax_error_is_one_line_file_line_col(tmp_path):
    write(tmp_path, "def reflect(N, L)\n    return L\n")
    out = rayscope("exercise", "check", "mine.py", cwd=tmp_path)
    assert out.returncode == 2
    assert out.stderr.strip() == "mine.py:1:18: SyntaxError: expected ':'" and out.stdout == ""


def test_a_file_that_raises_as_it_loads_or_ends_the_process(tmp_path):
    write(tmp_path, "import math\nx = 1 / 0\n")
    result = check_in_process(tmp_path / "mine.py", "mine.py")
    assert result.error == "mine.py:2:1: ZeroDivisionError: division by zero (while the file loads)"
    write(tmp_path, "import os\n\n\ndef reflect(N, L):\n    os._exit(3)\n", "ends.py")
    out = rayscope("exercise", "check", "ends.py", cwd=tmp_path)
    assert out.returncode == 2 and out.stderr.startswith("ends.py:4: reflect ended the check's process (exit code 3)")


def test_start_writes_a_file_to_fill_in_and_never_overwrites(tmp_path):
    out = rayscope("exercise", "start", "all", "mine.py", cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    text = (tmp_path / "mine.py").read_text()
    for e in EXERCISES:
        assert f"def {e.signature}:" in text
    assert text.count("\n    raise NotImplementedError\n") == 9
    out = rayscope("exercise", "start", "reflect", "mine.py", cwd=tmp_path)
    assert out.returncode == 2 and out.stderr.count("\n") == 1 and "already exists" in out.stderr
    result = check_in_process(tmp_path / "mine.py", "mine.py")
    assert not result.ok and all("is not written yet" in r.error for r in result.results)
    out = rayscope("exercise", "start", "reflct", cwd=tmp_path)
    assert out.returncode == 2 and "did you mean 'reflect'?" in out.stderr and not (tmp_path / "reflct.py").exists()


def test_list_names_every_exercise_once(tmp_path):
    out = rayscope("exercise", "list", cwd=tmp_path)
    assert out.returncode == 0
    assert [x.split("(")[0] for x in out.stdout.splitlines()] == [e.name for e in EXERCISES]


def test_the_api_on_a_right_and_a_wrong_reflect():
    import rayscope.exercise as ex

    def reflect(N, L):
        nl = N[0] * L[0] + N[1] * L[1] + N[2] * L[2]
        return (2 * N[0] * nl - L[0], 2 * N[1] * nl - L[1], 2 * N[2] * nl - L[2])
    right = ex.check(reflect)
    assert right.ok and right.agree == right.total > 100 and right.worst is None

    def mirror(N, L):
        nl = N[0] * L[0] + N[1] * L[1] + N[2] * L[2]
        return (L[0] - 2 * N[0] * nl, L[1] - 2 * N[1] * nl, L[2] - 2 * N[2] * nl)
    wrong = ex.check(mirror, exercise="reflect")
    assert not wrong.ok and wrong.agree < wrong.total
    assert wrong.worst.pixel in wrong.wrong and wrong.worst.yours == tuple(-c for c in wrong.worst.lecture)
    html = wrong._repr_html_()
    assert "<table>" in html and html.count("data:image/png;base64,") == 2 and "does not agree" in html


def test_the_top_level_scene_and_image_show_in_a_notebook():
    import rayscope
    scene = rayscope.load("exercise_shading")
    image = rayscope.render(scene)
    assert image.shape == (32, 32, 3) and image.pixels.any()
    assert image._repr_png_().startswith(b"\x89PNG") and scene._repr_png_().startswith(b"\x89PNG")


@pytest.mark.parametrize("name", ["exercise_shading", "exercise_glass"])
def test_the_scenes_drawn_with_the_lecture_s_functions_are_the_renderer_s_images(name):
    """compose.py's tracer, made of the nine exercises, draws the numpy renderer's image with the
    lecture's functions, and another with a student's wrong one: 'theirs' differs only by theirs."""
    from rayscope.core.render.numpy_renderer import render_numpy
    from rayscope.core.teaching.exercises.compose import render_with
    lecture = render_with(name, {})
    assert np.array_equal(lecture, render_numpy(scene_of(name))) and lecture.any()
    wrong = {"exercise_shading": {"reflect": lambda N, L: tuple(-c for c in LECTURE["reflect"](N, L))},
             "exercise_glass": {"refract": lambda d, N, mu: LECTURE["refract"](d, N, 1.0 / mu)}}[name]
    assert (render_with(name, wrong) != lecture).any(axis=2).sum() >= 20


def test_the_exercise_window_checks_in_the_background_and_again_at_each_save(qtbot, tmp_path):
    """The view over an ExerciseCheck: the check does not hold the event loop; theirs, the
    lecture's and the difference are shown; a click shows a pixel's values side by side; saving
    the file checks it again."""
    from rayscope.app.exercise_check import ExerciseCheck
    from rayscope.app.widgets.exercise_view import ExerciseView
    from rayscope.core.teaching.exercises.images import MARK
    path = write(tmp_path, RIGHT.replace(*MISTAKES["reflect"]))
    check = ExerciseCheck()
    view = ExerciseView(check)
    qtbot.addWidget(view)
    results = []
    check.checked.connect(results.append)
    check.open(str(path))
    assert results == [] and "checking" in view.file_label.text()       # it returned before the check did
    qtbot.waitUntil(lambda: len(results) == 1, timeout=60000)
    assert view.functions.count() == 9
    reflect = [view.functions.item(k).text() for k in range(9)].index("✗ reflect: 0 of 448 pixels agree")
    view.functions.setCurrentRow(reflect)
    shown = {}
    for k in range(3):
        view.buttons.button(k).click()
        shown[k] = view.image.array().copy()
    assert (shown[2] == MARK).all(axis=2).sum() == 448                  # difference: every lit pixel marked
    assert (shown[0] != shown[1]).any() and not (shown[1] == MARK).all(axis=2).any()
    view.clicked(11.5, 7.5)
    assert "pixel (11, 7)" in view.text.toHtml() and "the lecture's" in view.text.toHtml()
    path.write_text(RIGHT)
    qtbot.waitUntil(lambda: len(results) == 2, timeout=60000)
    assert view.functions.item(reflect).text() == "✓ reflect: 448 of 448 pixels agree" and results[-1].ok


def test_a_function_that_raises_at_some_pixels_is_counted_there_and_checked_at_the_others(tmp_path):
    """Total internal reflection forgotten the other way: math.sqrt(k) raises where k < 0; the
    pixels where it does not are still checked, and agree."""
    path = write(tmp_path, RIGHT.replace("    if k < 0:\n        return None\n", ""))
    sqrt = "    return tuple(mu * d[c] + (mu * cos_i - math.sqrt(k)) * N[c] for c in range(3))"
    line = path.read_text().splitlines().index(sqrt) + 1
    refract = check_in_process(tmp_path / "mine.py", "mine.py").results[7]
    assert refract.name == "refract" and not refract.ok and refract.first is None
    assert 0 < refract.agree < refract.total and len(refract.wrong) == refract.total - refract.agree
    assert refract.error.startswith(f"mine.py:{line}: refract at pixel (")
    assert "ValueError: math domain error" in refract.error
    assert f"(and at {refract.total - refract.agree - 1} more pixels)" in refract.error


def test_values_of_the_wrong_kind_are_named():
    from rayscope.core.teaching.exercises.values import BadValue, read
    assert read("point", [1, 2]) == (1.0, 2.0) and read("point", (1, 2, 0)) == (1.0, 2.0)
    assert read("t", None) is None and read("vector or None", None) is None and read("t", np.float64(2)) == 2.0
    for kind, value, says in (("vector", 0.5, "a number"), ("vector", (1, 2), "2 components"),
                              ("rgb", None, "returned None"), ("t", (1.0,), "a sequence"),
                              ("rgb", (1, float("nan"), 0), "component 1 is nan"), ("vector", "abc", "a str"),
                              ("rgb", (1, 2j, 0), "complex"), ("t", float("inf"), "is inf")):
        with pytest.raises(BadValue, match=says):
            read(kind, value)


def test_the_exercise_menu_starts_a_file_and_opens_it(qtbot, tmp_path):
    from PySide6.QtWidgets import QMenuBar, QWidget
    from rayscope.app.exercise_menu import exercise_menu
    owner = QWidget()
    qtbot.addWidget(owner)
    bar = QMenuBar(owner)
    menu = exercise_menu(bar, owner)
    assert [a.text() for a in bar.actions()] == ["E&xercise"]
    menu.save_name = lambda: str(tmp_path / "class.py")
    results = []
    menu.check.checked.connect(results.append)
    menu.ask_start()
    assert "def local(ka, kd, ks, n, O, Ia, N, V, lights):" in (tmp_path / "class.py").read_text()
    assert menu.view.isVisible()
    qtbot.waitUntil(lambda: len(results) == 1, timeout=60000)
    assert not results[0].ok and all("not written yet" in r.error for r in results[0].results)
    assert menu.view.functions.count() == 9


def test_the_time_limit_holds_after_a_bad_value_s_line_was_looked_up():
    """return_line calls the function again under a limit of its own; the function's limit goes on
    after it, so a loop at a later pixel is still stopped, in this process (the notebook's case)."""
    from rayscope.core.teaching.exercises.checker import check_function
    calls = []

    def reflect(N, L):
        calls.append(1)
        if len(calls) == 1:
            return (1.0, 2.0)
        while True:
            pass
    start = time.perf_counter()
    result = check_function(reflect, seconds=1.5)
    assert time.perf_counter() - start < 5 and "stopped after 1.5 s" in result.error and not result.ok


def test_an_endless_loop_at_the_file_s_top_level_is_stopped_with_its_line(tmp_path, monkeypatch):
    from rayscope.core.teaching.exercises import student
    monkeypatch.setattr(student, "LOAD_LIMIT", 1.0)
    write(tmp_path, "import math\n\nwhile True:\n    pass\n")
    result = check_in_process(tmp_path / "mine.py", "mine.py")
    assert result.error.startswith("mine.py:3:1: stopped after 1 s while the file loads")


def test_nine_endless_loops_are_stopped_within_the_file_s_time(tmp_path, monkeypatch):
    from rayscope.core.teaching.exercises import runner
    monkeypatch.setattr(runner, "FILE_LIMIT", 2.0)
    write(tmp_path, "\n".join(f"def {e.signature}:\n    while True:\n        pass\n\n" for e in EXERCISES))
    start = time.perf_counter()
    result = check_in_process(tmp_path / "mine.py", "mine.py", seconds=1.0)
    assert time.perf_counter() - start < 10 and not result.ok
    assert "stopped after 1 s" in result.results[0].error
    assert result.results[-1].error == "mine.py:41: local was not checked: the file's 2 s ran out"


def test_a_function_named_near_an_exercise_is_said_not_to_be_checked(tmp_path):
    write(tmp_path, "def hitSphere(o, d, c, r):\n    return None\n\n\ndef ambient(ka, Ia, O):\n"
                    "    return tuple(ka * Ia[c] * O[c] for c in range(3))\n")
    result = check_in_process(tmp_path / "mine.py", "mine.py")
    assert [r.name for r in result.results] == ["ambient"] and result.ok
    assert result.notes == ("mine.py:1: hitSphere is not checked: no exercise has that name (did you mean 'hit_sphere'?)",)
