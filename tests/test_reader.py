"""The scene language (docs/scene-language.md): what it accepts, every error with its exact message,
the spans the GUI edits through, and the writer's round trip."""
import math

import pytest

from rayscope.core.errors import SceneError
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.lexer import END, Source, tokenize
from rayscope.core.scene.model import Finish
from rayscope.core.scene.reader import read_file, read_scene
from rayscope.core.scene.writer import write_scene

LECTURE = "../scenes/lecture.pov"


def error_of(text, filename="lesson.pov"):
    with pytest.raises(SceneError) as info:
        read_scene(text, filename)
    return str(info.value)


def test_the_lecture_scene_reads_as_the_slide_says():
    scene = read_scene(LECTURE_TEXT).scene
    assert scene.camera.location == (0, 0, 80)
    assert scene.camera.screen_size == 60 and scene.camera.density == 300
    assert scene.Ia == (0.2, 0.1, 0.1)
    assert scene.lights[0].P == (-100, 125, 150) and scene.lights[0].Ip == (1, 1, 1)
    sphere = scene.spheres[0]
    assert sphere.center == (10, 0, -20) and sphere.radius == 35 and sphere.O == (0, 1, 0)
    assert sphere.finish == Finish(ka=0.2, kd=0.4, ks=0.8, n=90, kt=0.9, eta=1.33, kr=0)


def test_the_built_in_lecture_scene_is_the_file_in_scenes(pytestconfig):
    path = pytestconfig.rootpath / "scenes" / "lecture.pov"
    assert path.read_text() == LECTURE_TEXT


def test_defaults_when_statements_and_fields_are_absent():
    scene = read_scene("sphere { <0, 0, 0>, 1 }").scene
    assert scene.camera.location == (0, 0, 80) and scene.camera.screen_size == 60 and scene.camera.density == 300
    assert scene.Ia == (0, 0, 0) and scene.background == (0, 0, 0) and scene.lights == ()
    assert scene.max_trace_level == 5 and scene.adc_bailout == 1 / 255
    assert scene.spheres[0].O == (1, 1, 1)
    assert scene.spheres[0].finish == Finish(0.1, 0.6, 0.0, 40.0, 0.0, 1.0, 0.0)


def test_fields_in_any_order_comments_and_number_forms():
    text = """/* block
    comment */ camera { density 40 screen_size .5e2 // line comment
        location <+1, -2.5, 3E1> }
    sphere { <0,0,0> 2 finish { reflection 0.25 ambient 1. } color { rgb <1, 0, .5> } }
    global_settings { adc_bailout 0 max_trace_level 3 }"""
    scene = read_scene(text).scene
    assert scene.camera.density == 40 and scene.camera.screen_size == 50 and scene.camera.location == (1, -2.5, 30)
    assert scene.spheres[0].finish.kr == 0.25 and scene.spheres[0].finish.ka == 1.0
    assert scene.spheres[0].O == (1, 0, 0.5)
    assert scene.max_trace_level == 3 and scene.adc_bailout == 0


@pytest.mark.parametrize("text, message", [
    ("sphear { <0,0,0>, 1 }", "lesson.pov:1:1: unknown statement 'sphear' (did you mean 'sphere'?)"),
    ("sphere { <0,0,0>, 1\n  finish { phong_sise 3 } }",
     "lesson.pov:2:12: unknown finish field 'phong_sise' (did you mean 'phong_size'?)"),
    ("camera { dencity 3 }", "lesson.pov:1:10: unknown camera field 'dencity' (did you mean 'density'?)"),
    ("sphere { <0,0,0>, 1 colour { rgb <1,1,1> } }",
     "lesson.pov:1:21: unknown sphere part 'colour' (did you mean 'color'?)"),
    ("sphere { <0,0,0>, -3 }", "lesson.pov:1:19: sphere radius must be > 0, found -3"),
    ("sphere { <0,0,0>, 0 }", "lesson.pov:1:19: sphere radius must be > 0, found 0"),
    ("camera { density 0 }", "lesson.pov:1:18: density must be an integer from 1 to 16384, found 0"),
    ("camera { density 16385 }", "lesson.pov:1:18: density must be an integer from 1 to 16384, found 16385"),
    ("camera { density 2.5 }", "lesson.pov:1:18: expected an integer, found 2.5"),
    ("camera { screen_size 0 }", "lesson.pov:1:22: screen_size must be > 0, found 0"),
    ("camera { location <0, 0, 0> }",
     "lesson.pov:1:26: the eye must not lie in the canvas plane (location z must not be 0)"),
    ("camera { density nan }", "lesson.pov:1:18: expected an integer, found 'nan' (numbers must be finite)"),
    ("sphere { <0, inf, 0>, 1 }", "lesson.pov:1:14: expected a number (vector component), found 'inf' (numbers must be finite)"),
    ("sphere { <0,0,0>, 1e999 }", "lesson.pov:1:19: number 1e999 is too large to be finite"),
    ("sphere { <0,0,0>, 1 finish { ambient -0.5 } }", "lesson.pov:1:38: ambient must be >= 0, found -0.5"),
    ("sphere { <0,0,0>, 1 finish { phong_size 0 } }", "lesson.pov:1:41: phong_size must be > 0, found 0"),
    ("sphere { <0,0,0>, 1 finish { index -1 } }", "lesson.pov:1:36: index must be > 0, found -1"),
    ("light_source { <0,0,0>, rgb <1,-1,1> }", "lesson.pov:1:32: color components must be >= 0, found -1"),
    ("light_ambient { rgb <1, 1> }", "lesson.pov:1:26: expected ',' between vector components, found '>'"),
    ("light_source { <0,0,0> }", "lesson.pov:1:24: expected 'rgb', found '}'"),
    ("sphere { <0,0,0>, 1", "lesson.pov:1:20: expected 'color', 'finish' or '}' in sphere, found end of file"),
    ("camera { density 3 density 4 }",
     "lesson.pov:1:20: duplicate camera field 'density' (first given at line 1)"),
    ("camera { }\ncamera { }", "lesson.pov:2:1: duplicate 'camera' statement (first given at line 1)"),
    ("sphere { <0,0,0>, 1 finish { } finish { } }",
     "lesson.pov:1:32: duplicate 'finish' in sphere (first given at line 1)"),
    ("global_settings { max_trace_level 0 }", "lesson.pov:1:35: max_trace_level must be an integer >= 1, found 0"),
    ("global_settings { adc_bailout -1 }", "lesson.pov:1:31: adc_bailout must be >= 0, found -1"),
    ("camera { density 3 } /* never closed", "lesson.pov:1:22: unterminated comment '/*' (expected '*/' before the end of the file)"),
    ("camera { density 3 } ;", "lesson.pov:1:22: unexpected character ';'"),
    ("{ }", "lesson.pov:1:1: expected a statement (camera, light_ambient, light_source, sphere, background, global_settings), found '{'"),
    ("camera density 3", "lesson.pov:1:8: expected '{', found 'density'"),
])
def test_every_error_names_its_place_and_what_was_expected(text, message):
    assert error_of(text) == message


def test_error_offset_points_at_the_offending_text():
    text = "sphere { <0,0,0>, 1\n  finish { phong_sise 3 } }"
    with pytest.raises(SceneError) as info:
        read_scene(text)
    e = info.value
    assert text[e.offset:e.offset + e.length] == "phong_sise"


def test_a_missing_file_is_an_error_with_its_name(tmp_path):
    with pytest.raises(SceneError) as info:
        read_file(tmp_path / "nothere.pov")
    assert str(info.value) == f"{tmp_path / 'nothere.pov'}:1:1: no such file"


def test_spans_cover_each_number_and_block():
    text = LECTURE_TEXT
    parsed = read_scene(text)
    spans = parsed.spans
    def at(path):
        start, end = spans[path]
        return text[start:end]
    assert at("sphere[0].finish.phong_size") == "90"
    assert at("sphere[0].finish.index") == "1.33"
    assert at("camera.location[2]") == "80"
    assert at("light_source[0].position") == "<-100, 125, 150>"
    assert at("sphere[0].finish").startswith("finish {") and at("sphere[0].finish").endswith("}")
    assert at("sphere[0]").startswith("sphere {") and at("sphere[0]").endswith("}")
    assert "sphere[0].finish.reflection" not in spans


def test_the_writer_round_trips_exactly():
    text = """camera { location <0.1, -1e-300, 7e5> screen_size 0.30000000000000004 density 17 }
    light_ambient { rgb <0.2, 0.1, 0.1> } background { rgb <1e-9, 0, 3> }
    global_settings { max_trace_level 9 adc_bailout 0.0001 }
    light_source { <-100, 125, 150>, rgb <1, 2, 3> } light_source { <1, 2, 3>, rgb <0, 0, 0> }
    sphere { <10, 0, -20>, 35 color { rgb <0, 1, 0> }
      finish { ambient 0.2 diffuse 0.4 specular 0.8 phong_size 90.5 transparent 0.9 index 1.33 reflection 0.125 } }
    sphere { <1, 2, 3>, 1.0000000000000002 }"""
    scene = read_scene(text).scene
    again = read_scene(write_scene(scene)).scene
    assert again == scene
    assert again.camera.location[1] == -1e-300 and again.spheres[1].radius == 1.0000000000000002
    assert math.copysign(1, again.camera.location[1]) == -1


def test_tokens_know_their_place_after_comments_and_blank_lines():
    text = "/* two\nlines */ camera // a note\n\n\t{ density 3 }\n  sphere{<1,-2.5e1,.5>,1}"
    tokens = tokenize(Source(text))
    assert [t.text for t in tokens[:5]] == ["camera", "{", "density", "3", "}"]
    assert [t.text for t in tokens[5:-1]] == ["sphere", "{", "<", "1", ",", "-2.5e1", ",", ".5", ">", ",", "1", "}"]
    assert tokens[-1].kind == END and tokens[-1].start == len(text)
    for t in tokens:
        line = text.count("\n", 0, t.start) + 1
        col = t.start - (text.rfind("\n", 0, t.start) + 1) + 1
        assert (t.line, t.col) == (line, col) and text[t.start:t.end] == t.text, t


@pytest.mark.parametrize("data", [b"\xef\xbb\xbfsphere { <0, 0, 0>, 2 }\r\ncamera { density 40 }\r\n",
                                  b"sphere { <0, 0, 0>, 2 }\r\ncamera { density 40 }\r\n",
                                  b"\xef\xbb\xbfsphere { <0, 0, 0>, 2 }\ncamera { density 40 }\n"])
def test_a_byte_order_mark_and_crlf_line_ends_are_read(tmp_path, data):
    """What Windows Notepad writes (issue 41.3): its errors keep their line and column too."""
    path = tmp_path / "notepad.pov"
    path.write_bytes(data)
    scene = read_file(path).scene
    assert scene.spheres[0].radius == 2 and scene.camera.density == 40
    path.write_bytes(data.replace(b"density 40", b"density 4O"))
    with pytest.raises(SceneError) as info:
        read_file(path)
    assert (info.value.line, info.value.col) == (2, 19)          # the byte-order mark takes no column


def test_a_latin_1_file_is_named_with_its_byte_and_place(tmp_path):
    path = tmp_path / "povray_sample.pov"
    path.write_bytes(b"// a sample\n// Caf\xe9 scene\nsphere { <0, 0, 0>, 1 }\n")
    with pytest.raises(SceneError) as info:
        read_file(path)
    message = str(info.value)
    assert message.startswith(f"{path}:2:7: not UTF-8 text: byte 0xe9 (offset 18)") and "\n" not in message


@pytest.mark.parametrize("text,where,name", [("#version 3.7;\nsphere { <0, 0, 0>, 1 }", "1:1", "#version"),
                                             ('camera { }\n  #include "colors.inc"', "2:3", "#include"),
                                             ("#declare R = 3;", "1:1", "#declare"),
                                             ("sphere { <0, 0, 0>, 1 }\n# ", "2:1", None)])
def test_a_povray_directive_is_named_as_one(text, where, name):
    message = error_of(text)
    assert message.startswith(f"lesson.pov:{where}: ")
    assert (f"'{name}' is a POV-Ray directive" if name else "'#' starts a POV-Ray directive") in message
    assert "docs/scene-language.md" in message and "\n" not in message
