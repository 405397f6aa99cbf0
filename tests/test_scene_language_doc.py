"""docs/scene-language.md is the reference: its examples read, its defaults are the model's, its
error table is what the reader says, and its paths are paths."""
import re
from pathlib import Path

import pytest

from rayscope.core.errors import SceneError
from rayscope.core.scene import keywords as kw, paths
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.model import Camera, Finish, Scene, Sphere
from rayscope.core.scene.reader import read_scene

DOC = (Path(__file__).resolve().parents[1] / "docs" / "scene-language.md").read_text()


def blocks():
    return re.findall(r"```\n(.*?)```", DOC, re.S)


def test_every_scene_example_reads():
    examples = [b for b in blocks() if b.split()[0] in kw.STATEMENTS + ("//",)]
    assert len(examples) >= 8
    for text in examples:
        read_scene(text)
    finish_lines = [line for b in blocks() for line in b.splitlines() if line.startswith("finish {")]
    for line in finish_lines:
        read_scene(f"sphere {{ <0, 0, 0>, 1 {line.split('//')[0]} }}")


def test_the_opening_scene_is_the_lecture_scene():
    assert read_scene(blocks()[0]).scene == read_scene(LECTURE_TEXT).scene


def test_the_finish_table_is_the_models_defaults():
    rows = re.findall(r"^\| `(\w+)` \| (\w+) \|.*\| ([\d.]+) \|$", DOC, re.M)
    assert [word for word, _, _ in rows] == list(kw.FINISH_FIELDS)
    for word, name, default in rows:
        attribute = kw.FINISH_FIELDS[word][0]
        assert attribute == name and getattr(Finish(), attribute) == float(default), word
    assert Camera() == Camera((0.0, 0.0, 80.0), 60.0, 300) and Sphere((0, 0, 0), 1).O == (1.0, 1.0, 1.0)
    assert (Scene().max_trace_level, Scene().adc_bailout) == (5, 1 / 255) and kw.MAX_DENSITY == 16384


def error_rows():
    section = DOC[DOC.index("## 3. Errors"):DOC.index("## 4.")]
    return re.findall(r"^\| `([^`]+)` \| `([^`]+)` \|$", section, re.M)


@pytest.mark.parametrize("text, message", error_rows())
def test_the_error_table_is_what_the_reader_says(text, message):
    if text.startswith("finish"):
        text = f"sphere {{ <0,0,0>, 1 {text} }}"
    elif text.startswith("rgb"):
        text = f"light_ambient {{ {text} }}"
    with pytest.raises(SceneError) as info:
        read_scene(text, "s.pov")
    assert str(info.value).endswith(message) and str(info.value).startswith("s.pov:1:")


def test_the_error_table_is_long():
    assert len(error_rows()) >= 20


def test_every_path_named_is_a_path():
    section = DOC[DOC.index("## 7. Parameter paths"):DOC.index("## 8.")]
    named = re.findall(r"`((?:camera|light_ambient|background|global_settings|light_source|sphere)[\w\[\].]*)`", section)
    assert len(named) > 20
    for text in named:
        text = text.replace("[i]", "[4]")
        assert str(paths.parse(text)) == text
    for line in re.findall(r"^no .*$", section, re.M):
        bad = re.search(r"'([^']+)'", line).group(1) if line.startswith("no parameter") else "sphere[3].finish.ambient"
        with pytest.raises(paths.PathError) as info:
            paths.value(read_scene(LECTURE_TEXT).scene, bad)
        assert str(info.value) == line
