"""Lessons: the lecture's lesson file reads and every step's scene, settings and state are valid;
a mistake in a lesson file is one line file:line:col; docs/lesson.md is what the file makes
(`python docs/make_lesson.py --check`); `rayscope lesson` lists the steps."""
import dataclasses
import importlib.util
import os
import re
import subprocess
import sys

import pytest

from rayscope.app.main import VIEWS as WINDOW_VIEWS, parse_args
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.explain.term_views import view_names
from rayscope.core.teaching.lesson import (LECTURE_LESSON, STEP_KEYS, VIEWS, read_lesson, read_lesson_text, screenshot_argv,
                                  step_scene_text)
from rayscope.core.scene import paths
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.reader import read_scene

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
spec = importlib.util.spec_from_file_location("make_lesson", os.path.join(ROOT, "docs", "make_lesson.py"))
make_lesson = importlib.util.module_from_spec(spec)
spec.loader.exec_module(make_lesson)
LESSON = read_lesson(LECTURE_LESSON)
GUIDE = open(os.path.join(ROOT, "docs", "lesson.md"), encoding="utf-8").read()
FORMAT = open(os.path.join(ROOT, "docs", "lesson-format.md"), encoding="utf-8").read()


def rayscope(*argv):
    """`rayscope ARGV` in this process: its exit code."""
    from rayscope.core import commands as cli
    return cli.main(list(argv))


# -- the lecture's lesson ---------------------------------------------------------------------

def test_the_lecture_lesson_walks_the_lecture():
    assert len(LESSON.steps) >= 12
    assert [s.number for s in LESSON.steps] == list(range(1, len(LESSON.steps) + 1))
    assert all(s.title and s.do and s.point for s in LESSON.steps)
    slides = {s.slides for s in LESSON.steps}
    for slide in ("8", "9-10", "11-14", "15-19", "22-23", "25", "26", "27-28"):
        assert slide in slides


def test_the_lesson_ships_with_the_package():
    assert LECTURE_LESSON.startswith(os.path.join(ROOT, "scenes")) and os.path.isfile(LECTURE_LESSON)
    pyproject = open(os.path.join(ROOT, "pyproject.toml"), encoding="utf-8").read()
    assert '"scenes/*.lesson"' in pyproject


@pytest.mark.parametrize("step", LESSON.steps, ids=[str(s.number) for s in LESSON.steps])
def test_every_step_opens_a_valid_scene_in_a_valid_state(step):
    text, name, path = step_scene_text(step)
    scene = read_scene(text, name).scene
    if not step.scene:
        assert (text, path) == (LECTURE_TEXT, "")
    else:
        assert os.path.isfile(path) and text == open(path, encoding="utf-8").read()
    if step.show:
        assert step.show in view_names(len(scene.lights))
    if step.view:
        assert step.view in VIEWS
    if step.pixel:
        assert all(0 <= c < scene.camera.density for c in step.pixel)
    if step.algorithm_step is not None:
        from rayscope.core.explain.constructions import steps
        from rayscope.core.explain.ray_tree import inspect_pixel
        tree = inspect_pixel(scene, *step.pixel)
        assert 1 <= step.algorithm_step <= len(steps(scene, tree))
    args = parse_args(screenshot_argv(step, "out.png"))          # a command the window takes
    assert args.screenshot == "out.png" and tuple(args.inspect or ()) == (step.pixel or ())
    assert (args.show, args.view, args.step, args.presentation, args.aa, args.whole_tree, args.pin) == \
        (step.show, step.view, step.algorithm_step, step.presentation, step.aa, step.whole_tree, step.pin)


def test_no_two_steps_give_the_same_picture():
    states = [tuple(screenshot_argv(s, "out.png")) for s in LESSON.steps]
    assert len(set(states)) == len(states)
    pictures = [make_lesson.picture(s) for s in LESSON.steps]
    assert len(set(pictures)) == len(pictures)


def test_the_lesson_panels_are_the_windows():
    assert set(VIEWS) == set(WINDOW_VIEWS)


# -- a teacher's own lesson -------------------------------------------------------------------

def test_a_teachers_lesson_with_its_own_scene_and_settings(tmp_path):
    scene = tmp_path / "two.pov"
    scene.write_text("camera { density 50 }\nlight_source { <0, 100, 100>, rgb <1, 1, 1> }\n"
                     "sphere { <0, 0, 0>, 10  color { rgb <1, 0, 0> }  finish { diffuse 0.6 } }\n"
                     "sphere { <20, 0, 0>, 5 }\n")
    before = scene.read_text()
    lesson = tmp_path / "mine.lesson"
    lesson.write_text("[lesson]\ntitle = Mine\nintro = First line\n    goes on.\n\n    A second paragraph.\n"
                      "[step]\ntitle = Glossy\nscene = two.pov\nsphere[0].finish.phong_size = 5\n"
                      "sphere[1].center[1] = 7.5\nlight_source[0].rgb = <1, 0.5, 0.25>\n"
                      "show = light0\npixel = 25 25\npin = yes\naa = 2\nview = algorithm\nstep = 2\n"
                      "method = naive\nprecision = float32\nwhole_tree = yes\npresentation = no\n"
                      "do = Drag n.\npoint = It shrinks\n    as n grows.\n"
                      "[step]\ntitle = The lecture again\n")
    got = read_lesson(lesson)
    assert got.title == "Mine" and got.intro == "First line goes on.\n\nA second paragraph."
    first, second = got.steps
    assert (first.show, first.pixel, first.pin, first.aa, first.view, first.algorithm_step) == \
        ("light 0 alone", (25, 25), True, 2, "algorithm", 2)
    assert (first.method, first.precision, first.whole_tree, first.presentation) == ("naive", "float32", True, False)
    assert first.point == "It shrinks as n grows."
    text, name, path = step_scene_text(first)
    assert (name, path) == ("two.pov", str(scene))
    s = read_scene(text, name).scene
    assert paths.value(s, "sphere[0].finish.phong_size") == 5
    assert paths.value(s, "sphere[1].center") == (20, 7.5, 0)
    assert paths.value(s, "light_source[0].rgb") == (1, 0.5, 0.25)
    assert text.replace("phong_size 5 ", "") != before and scene.read_text() == before     # the file is untouched
    assert step_scene_text(second) == (LECTURE_TEXT, "lecture.pov", "")
    argv = screenshot_argv(first, "x.png")                      # its scene is no file: the window's lesson option
    assert argv == ["--screenshot", "x.png", "--lesson-file", str(lesson), "--lesson", "1"]
    args = parse_args(argv)
    assert (args.lesson_file, args.lesson) == (str(lesson), 1)


ERRORS = [
    ("[step]\ntitle = A\nscene = mirror\nshwo = diffuse\n", "my.lesson:4:1: unknown step field 'shwo' (did you mean 'show'?)"),
    ("[lesson]\ntitle = L\n[stpe]\n", "my.lesson:3:2: unknown section '[stpe]' (did you mean '[step]'?)"),
    ("[step]\ntitle = A\ntitle = B\n", "my.lesson:3:1: 'title' is given twice in this step (first on line 2)"),
    ("[step]\ntitle = A\nscene = mirorr\n",
     "my.lesson:3:9: no scene 'mirorr': not a file nor an example (did you mean 'mirror'? `rayscope examples` lists them)"),
    ("[step]\ntitle = A\nview = inspektor\n", "my.lesson:3:8: no panel 'inspektor' (did you mean 'inspector'?); "
     "the panels: inspector, side, algorithm, derivation, profile, lobe, speed"),
    ("[step]\ntitle = A\npixel = 400 10\n",
     "my.lesson:3:9: pixel (400, 10) is outside the 300 x 300 image (columns and rows run from 0 to 299)"),
    ("[step]\ntitle = A\npresentation = maybe\n", "my.lesson:3:16: presentation is yes or no, found 'maybe'"),
    ("[step]\ntitle = A\nsphere[0].finish.kd = 3\n",
     "my.lesson:3:1: no parameter path 'sphere[0].finish.kd' (did you mean 'sphere[0].finish.diffuse'?)"),
    ("[step]\ntitle = A\nsphere[3].radius = 2\n",
     "my.lesson:3:1: no sphere[3] in the scene (it has 1 sphere; did you mean 'sphere[0].radius'?)"),
    ("[step]\ntitle = A\nsphere[0].finish.phong_size = -5\n",
     "my.lesson:3:31: sphere[0].finish.phong_size = -5: phong_size must be > 0, found -5"),
    ("[step]\ntitle = A\nlight_source[0].rgb = 1 2\n",
     "my.lesson:3:23: light_source[0].rgb is a vector: write it as <x, y, z>, found '1 2'"),
    ("[step]\ntitle = A\nshow = specularr\n", "my.lesson:3:8: show: no single view called 'specularr'"),
    ("[step]\ntitle = A\npixel = 1 1\nstep = 3\n", "my.lesson:4:1: step K is a step of the algorithm panel"),
    ("[step]\ntitle = A\npin = yes\n", "my.lesson:3:1: pin needs a pixel to click"),
    ("[step]\ntitle = A\naa = 5\n", "my.lesson:3:6: aa is a whole number from 1 to 4, found '5'"),
    ("[step]\ntitle = A\nmethod = fast\n", "my.lesson:3:10: unknown method 'fast' (choose robust or naive)"),
    ("[step]\ntitle = A\ncamera.density = 2.5\n", "my.lesson:3:18: camera.density is an integer, found '2.5'"),
    ("  title = A\n", "my.lesson:1:3: an indented line continues nothing"),
    ("title = A\n", "my.lesson:1:1: 'title' before the first [step]"),
    ("[step]\nscene = mirror\n", "my.lesson:1:1: a step needs a title"),
    ("[step]\ntitle = A\n[lesson]\ntitle = B\n", "my.lesson:3:1: [lesson] comes once, before the first [step]"),
    ("[step]\ntitle = A\nthis is not a key\n", "my.lesson:3:1: expected 'key = value'"),
    ("# only a comment\n", "my.lesson:1:1: a lesson needs at least one [step]"),
]


@pytest.mark.parametrize("text,expected", ERRORS, ids=[e.split(": ", 1)[1][:30] for _, e in ERRORS])
def test_a_mistake_is_one_line_with_its_place(text, expected):
    with pytest.raises(SceneError) as caught:
        read_lesson_text(text, "my.lesson")
    line = str(caught.value)
    assert "\n" not in line and line.startswith(expected)
    assert re.match(r"my\.lesson:\d+:\d+: ", line)


def test_a_broken_scene_beside_the_lesson_is_named_at_the_scene_line(tmp_path):
    (tmp_path / "bad.pov").write_text("sphere { <0, 0, 0>, -1 }\n")
    (tmp_path / "my.lesson").write_text("[step]\ntitle = A\nscene = bad.pov\n")
    with pytest.raises(SceneError) as caught:
        read_lesson(tmp_path / "my.lesson")
    assert str(caught.value) == (f"{tmp_path / 'my.lesson'}:3:9: scene 'bad.pov' does not read: "
                                 "bad.pov:1:21: sphere radius must be > 0, found -1")


def test_an_unreadable_lesson_is_one_line(tmp_path):
    with pytest.raises(RayscopeError, match=r"nope\.lesson: cannot read the lesson: no such file"):
        read_lesson(tmp_path / "nope.lesson")
    (tmp_path / "latin.lesson").write_bytes(b"[step]\ntitle = caf\xe9\n")
    with pytest.raises(RayscopeError, match="not UTF-8"):
        read_lesson(tmp_path / "latin.lesson")


def test_the_format_page_lists_every_key_and_its_errors_are_real():
    for key in STEP_KEYS:
        assert f"| `{key}` |" in FORMAT
    block = FORMAT.split("## Errors", 1)[1].split("```")[1]
    shown = [line for line in block.splitlines() if line.startswith("my.lesson:")]
    assert shown and set(shown) <= {expected for _, expected in ERRORS}


def test_the_format_pages_example_reads(tmp_path):
    example = FORMAT.split("## An example", 1)[1].split("```")[1]
    (tmp_path / "my_scene.pov").write_text("sphere { <0, 0, 0>, 20 }\nlight_source { <0, 100, 100>, rgb <1, 1, 1> }\n")
    (tmp_path / "phong.lesson").write_text(example)
    got = read_lesson(tmp_path / "phong.lesson")
    assert [s.title for s in got.steps] == ["A broad highlight", "A sharp highlight", "My own scene"]
    assert got.steps[1].settings[0].path == "sphere[0].finish.phong_size"


# -- docs/lesson.md is made from the file -----------------------------------------------------

def test_the_guide_is_what_the_lesson_file_makes():
    assert make_lesson.check(LESSON) == []
    done = subprocess.run([sys.executable, os.path.join(ROOT, "docs", "make_lesson.py"), "--check"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_a_guide_that_drifted_from_the_file_is_caught():
    changed = dataclasses.replace(LESSON, steps=(dataclasses.replace(LESSON.steps[0], title="Another title"),)
                                  + LESSON.steps[1:])
    problems = make_lesson.check(changed)
    assert problems and "is not what" in problems[0]
    assert make_lesson.guide(changed) != GUIDE


def test_the_guide_has_every_steps_text_and_picture():
    for step in LESSON.steps:
        assert f"## {step.number}. {step.heading}\n" in GUIDE
        assert f"    $ rayscope --screenshot {make_lesson.picture(step)}" in GUIDE
        assert f"]({os.path.relpath(make_lesson.picture(step), 'docs')})" in GUIDE
        words = step.point.split()[:6]
        assert " ".join(words) in " ".join(GUIDE.split())


# -- rayscope lesson --------------------------------------------------------------------------

def test_rayscope_lesson_lists_the_steps(capsys):
    assert rayscope("lesson") == 0
    out = capsys.readouterr().out
    rows = [line for line in out.splitlines() if re.match(r"\s*\d+  ", line)]
    assert len(rows) == len(LESSON.steps) >= 12
    for row, step in zip(rows, LESSON.steps):
        assert row.split()[0] == str(step.number) and step.title in row and row.endswith(step.scene_label)
        assert step.slides in row


def test_rayscope_lesson_file_lists_a_teachers_lesson_and_refuses_a_broken_one(tmp_path, capsys):
    mine = tmp_path / "mine.lesson"
    mine.write_text("[step]\ntitle = Mirrors\nscene = mirror\nslides = 30\n")
    assert rayscope("lesson", "--file", str(mine)) == 0
    out = capsys.readouterr().out
    assert re.search(r"^\s+1  30\s+Mirrors\s+mirror$", out, re.M)
    mine.write_text("[step]\ntitle = Mirrors\nscene = mirror\nshwo = diffuse\n")
    assert rayscope("lesson", "--file", str(mine)) == 2
    err = capsys.readouterr().err
    assert err == f"{mine}:4:1: unknown step field 'shwo' (did you mean 'show'?)\n"


def test_comments_continuations_and_line_ends():
    text = ("# a comment\r\n[step]\r\ntitle = A\r\npoint = one\r\n    # not a comment: text\r\n\r\n"
            "    two\r\n# a comment again\r\ndo = x\r\n")
    step, = read_lesson_text(text, "my.lesson").steps
    assert step.point == "one # not a comment: text\n\ntwo" and step.do == "x"


def test_a_lesson_and_its_scene_with_a_byte_order_mark_and_crlf_read(tmp_path):
    """What Windows Notepad writes (issue 41.3), in the lesson and in the scene it names."""
    (tmp_path / "s.pov").write_bytes(b"\xef\xbb\xbfsphere { <0, 0, 0>, 3 }\r\n")
    (tmp_path / "my.lesson").write_bytes(b"\xef\xbb\xbf[step]\r\ntitle = A\r\nscene = s.pov\r\n")
    lesson = read_lesson(tmp_path / "my.lesson")
    assert lesson.steps[0].title == "A"
