"""docs/lesson.md: every picture is made by the command above it, and every command is one the
app takes (the pictures themselves: `python docs/make_lesson.py`)."""
import importlib.util
import os

import pytest

from rayscope.app.main import parse_args
from rayscope.core.explain.term_views import resolve_view
from rayscope.core.scene.examples import scene_path
from rayscope.core.scene.reader import read_file

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
spec = importlib.util.spec_from_file_location("make_lesson", os.path.join(ROOT, "docs", "make_lesson.py"))
make_lesson = importlib.util.module_from_spec(spec)
spec.loader.exec_module(make_lesson)
TEXT = open(os.path.join(ROOT, "docs", "lesson.md"), encoding="utf-8").read()
COMMANDS = make_lesson.check(TEXT)


def test_the_guide_walks_the_lecture_with_a_picture_per_step():
    assert len(COMMANDS) >= 12
    for slide in ("slide 8", "slides 9-10", "slides 11-14", "slides 15-19", "slides 22-23", "slide 25",
                  "slide 26", "slides 27-28"):
        assert f"({slide})" in TEXT


def test_a_picture_without_its_command_is_an_error():
    with pytest.raises(SystemExit, match="pictures without a command"):
        make_lesson.check(TEXT + "\n![stray](lesson/stray.png)\n")


@pytest.mark.parametrize("argv,out", COMMANDS, ids=[out for _, out in COMMANDS])
def test_each_command_is_one_the_app_takes(argv, out):
    args = parse_args(argv)
    assert args.screenshot == out and os.path.isfile(os.path.join(ROOT, out))
    path = scene_path(args.scene) if args.scene else os.path.join(ROOT, "scenes", "lecture.pov")
    scene = read_file(path).scene
    if args.inspect:
        assert all(0 <= c < scene.camera.density for c in args.inspect)
    if args.show:
        resolve_view(args.show, len(scene.lights))
