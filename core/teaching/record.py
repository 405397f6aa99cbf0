"""A look of the window written as a lesson step: Lesson > Add this look as a step.

The step is appended to the lesson file in the lesson format (docs/lesson-format.md), every key
of the look that differs from a step's default written out, with title, do and point left for the
teacher to fill. Its scene is named as the window holds it: the built-in lecture (no `scene`
line), a bundled example or a file whose text is unchanged (its name), or else the text as it is
now, written to a scene file beside the lesson, so that opening the step gives the same scene.
"""
import os
import re

from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.files import write_whole
from rayscope.core.teaching.look import Look

DEFAULT = Look()
BLANK_TEXT = {"title": "A new step", "do": "(what to do)", "point": "(what to point out)"}


def yes_no(on):
    return "yes" if on else "no"


def state_lines(look):
    """The lesson's `key = value` lines of every part of `look` that is not a step's default."""
    lines = []
    if look.view != DEFAULT.view:
        lines.append(f"show = {look.view}")
    if look.normalize:
        lines.append("normalize = yes")
    if look.panel is not None:
        lines.append(f"view = {look.panel}")
        if look.panel == "algorithm" and look.algorithm_step is not None and look.pixel is not None:
            lines.append(f"step = {look.algorithm_step}")
    for key in ("method", "precision"):
        if getattr(look, key) != getattr(DEFAULT, key):
            lines.append(f"{key} = {getattr(look, key)}")
    if look.aa is not None:
        lines.append(f"aa = {look.aa}")
    for key in ("whole_tree", "vectors", "legend", "grid"):
        if getattr(look, key) != getattr(DEFAULT, key) and (key != "whole_tree" or look.pixel is not None):
            lines.append(f"{key} = {yes_no(getattr(look, key))}")
    if look.pixel is not None:
        lines.append(f"pixel = {look.pixel[0]} {look.pixel[1]}")
        if look.pin:
            lines.append("pin = yes")
    if look.presentation:
        lines.append("presentation = yes")
    return lines


def scene_line(scene, lesson_path, number):
    """The step's `scene = ...` line for the window's scene (None: the built-in lecture), writing the
    text beside the lesson where no file holds it as it is."""
    from rayscope.core.scene.examples import example_path
    from rayscope.core.scene.lecture import LECTURE_TEXT
    from rayscope.core.scene.reader import read_text
    if scene is None or scene.text == LECTURE_TEXT:
        return None
    folder = os.path.dirname(os.path.abspath(lesson_path))
    for path, word in ((scene.path, None), (example_path(scene.name) if scene.name else None, "example")):
        if path and os.path.isfile(path) and _same_text(read_text, path, scene.text):
            if word == "example":
                return f"scene = {os.path.splitext(os.path.basename(path))[0]}"
            return f"scene = {os.path.relpath(os.path.abspath(path), folder)}"
    stem = os.path.splitext(os.path.basename(lesson_path))[0]
    base = os.path.splitext(scene.name or "scene")[0]
    name = f"{stem}-step{number:02d}-{base}.pov"
    write_whole(os.path.join(folder, name), scene.text, "the step's scene")
    return f"scene = {name}"


def _same_text(read_text, path, text):
    try:
        return read_text(path) == text
    except (SceneError, RayscopeError, OSError):      # an unreadable file holds no text of ours
        return False


def step_text(look, scene_line_text=None, title=None, do=None, point=None):
    """The `[step]` section of a look, its text fields to fill."""
    lines = ["[step]", f"title = {title or BLANK_TEXT['title']}"]
    if scene_line_text:
        lines.append(scene_line_text)
    lines += state_lines(look)
    lines += [f"do = {do or BLANK_TEXT['do']}", f"point = {point or BLANK_TEXT['point']}"]
    return "\n".join(lines) + "\n"


def add_step(lesson_path, look, title=None, do=None, point=None):
    """Append `look` to the lesson at `lesson_path` (a new lesson file where there is none) and
    return the new step's number; the whole file is written or nothing (core/files.py)."""
    from rayscope.core.teaching.lesson import read_lesson_text
    text = ""
    if os.path.exists(lesson_path):
        try:
            with open(lesson_path, encoding="utf-8") as f:
                text = f.read()
        except (OSError, UnicodeDecodeError) as e:
            raise RayscopeError(f"{lesson_path}: cannot read the lesson: {e}") from None
    number = len(re.findall(r"^\[\s*step\s*\]", text, re.M)) + 1
    if not text.strip():
        text = "[lesson]\ntitle = A lesson\n"
    section = step_text(look, scene_line(look.scene, lesson_path, number), title, do, point)
    new = text.rstrip("\n") + "\n\n" + section
    read_lesson_text(new, lesson_path)         # what is written reads back (one line if it does not)
    write_whole(lesson_path, new, "the lesson")
    return number
