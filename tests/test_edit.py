"""core.scene.edit: one value changes in the text, everything else stays as written."""
import pytest

from rayscope.core.scene.edit import set_value
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.reader import read_scene


def edit(text, path, value):
    new = set_value(read_scene(text), path, value)
    return new, read_scene(new).scene


def test_present_number_is_replaced_in_place_and_nothing_else_changes():
    new, scene = edit(LECTURE_TEXT, "sphere[0].finish.phong_size", 120.5)
    assert scene.spheres[0].finish.n == 120.5
    assert new == LECTURE_TEXT.replace("phong_size 90", "phong_size 120.5")


def test_vector_component_keeps_the_other_components_as_written():
    new, scene = edit(LECTURE_TEXT, "light_source[0].rgb[1]", 0.25)
    assert "rgb <1.0, 0.25, 1.0>" in new
    assert scene.lights[0].Ip == (1.0, 0.25, 1.0)


def test_whole_vector_and_integer_fields():
    new, scene = edit(LECTURE_TEXT, "sphere[0].color.rgb", (1.0, 0.5, 0.0))
    assert scene.spheres[0].O == (1.0, 0.5, 0.0)
    assert new.count("\n") == LECTURE_TEXT.count("\n")
    new, scene = edit(LECTURE_TEXT, "camera.density", 40.0)
    assert "density 40 " in new and scene.camera.density == 40


def test_absent_finish_field_goes_into_the_finish_block():
    new, scene = edit(LECTURE_TEXT, "sphere[0].finish.reflection", 0.3)
    assert "index 1.33 reflection 0.3 }" in new
    assert scene.spheres[0].finish.kr == 0.3


def test_absent_finish_block_is_created_on_its_own_line():
    text = "// a comment\nsphere { <0, 0, 0>, 5\n  color { rgb <1, 0, 0> }\n}\n"
    new, scene = edit(text, "sphere[0].finish.specular", 0.5)
    assert new == "// a comment\nsphere { <0, 0, 0>, 5\n  color { rgb <1, 0, 0> }\n  finish { specular 0.5 }\n}\n"
    assert scene.spheres[0].finish.ks == 0.5


def test_one_line_sphere_gets_the_block_inline():
    new, scene = edit("sphere { <0, 0, 0>, 5 } // keep me\n", "sphere[0].finish.ambient", 0.7)
    assert new == "sphere { <0, 0, 0>, 5 finish { ambient 0.7 } } // keep me\n"
    new, scene = edit("sphere { <0, 0, 0>, 5 }\n", "sphere[0].color.rgb", (0.0, 0.0, 1.0))
    assert scene.spheres[0].O == (0.0, 0.0, 1.0) and "// " not in new


def test_absent_statements_are_created():
    text = "camera { density 50 }\nsphere { <0, 0, 0>, 5 }\n"
    new, scene = edit(text, "global_settings.max_trace_level", 3)
    assert new.splitlines()[1] == "global_settings { max_trace_level 3 }"
    assert scene.max_trace_level == 3
    new, scene = edit(text, "background.rgb[2]", 0.5)
    assert scene.background == (0.0, 0.0, 0.5)
    new, scene = edit(text, "camera.screen_size", 30)
    assert new.startswith("camera { density 50 screen_size 30 }")
    new, scene = edit("sphere { <0, 0, 0>, 5 }\n", "camera.location[2]", 50)
    assert new.startswith("camera { location <0, 0, 50> }\nsphere")
    assert scene.camera.location == (0.0, 0.0, 50.0)


def test_unknown_object_is_a_user_error():
    with pytest.raises(RayscopeError, match=r"^no sphere\[3\] in the scene .*'sphere\[0\]\.finish\.ambient'"):
        set_value(read_scene(LECTURE_TEXT), "sphere[3].finish.ambient", 0.1)
    with pytest.raises(RayscopeError, match="did you mean 'sphere\\[0\\].finish.phong_size'"):
        set_value(read_scene(LECTURE_TEXT), "sphere[0].finish.phong", 3)


def test_a_block_or_an_object_is_not_a_value_and_its_text_stays():
    parsed = read_scene(LECTURE_TEXT)
    for path in ("sphere[0].finish", "sphere[0].color", "sphere[0]", "camera"):
        with pytest.raises(RayscopeError, match="is not a value"):
            set_value(parsed, path, 1.0)


def test_the_model_side_of_the_app_never_imports_qt():
    import subprocess
    import sys
    code = ("import sys, rayscope.core.scene.edit, rayscope.app.widgets.params, rayscope.core.explain.projection, "
            "rayscope.core.explain.term_views; "
            "sys.exit('PySide6' in sys.modules)")
    assert subprocess.run([sys.executable, "-c", code], cwd=__file__.rsplit("/tests/", 1)[0]).returncode == 0


# -- whole objects ------------------------------------------------------------------------------

def test_add_duplicate_and_delete_write_the_text_as_a_person_would():
    from rayscope.core.scene.edit import add_object, delete_object, duplicate_object
    from rayscope.core.scene.lecture import LECTURE_TEXT
    parsed = read_scene(LECTURE_TEXT)
    text, key = add_object(parsed, "sphere")
    added = read_scene(text)
    assert key == "sphere[1]" and len(added.scene.spheres) == 2
    assert added.scene.spheres[0] == parsed.scene.spheres[0] and text.startswith(LECTURE_TEXT.rstrip("\n"))
    text, key = add_object(parsed, "light_source")
    assert key == "light_source[1]" and len(read_scene(text).scene.lights) == 2
    text, copy = duplicate_object(parsed, "sphere[0]")
    twins = read_scene(text).scene.spheres
    assert copy == "sphere[1]" and twins[1].finish == twins[0].finish and twins[1].radius == twins[0].radius
    assert twins[1].center == (twins[0].center[0] + twins[0].radius,) + twins[0].center[1:]
    text = delete_object(read_scene(text), "sphere[0]")
    assert read_scene(text).scene.spheres == (twins[1],)
    assert text.count("\n") == LECTURE_TEXT.count("\n")        # its lines went with it, no blank left
    text, copy = duplicate_object(parsed, "light_source[0]")
    lights = read_scene(text).scene.lights
    assert copy == "light_source[1]" and lights[1].P[0] == lights[0].P[0] + 20


def test_adding_to_a_scene_without_that_kind_and_deleting_a_one_line_object():
    from rayscope.core.scene.edit import add_object, delete_object
    text = "camera { location <0, 0, 80> screen_size 60 density 10 }  sphere { <0, 0, 0>, 5 }"
    text, key = add_object(read_scene(text), "light_source")
    assert key == "light_source[0]" and len(read_scene(text).scene.lights) == 1
    text = delete_object(read_scene(text), "sphere[0]")
    assert read_scene(text).scene.spheres == () and text.startswith("camera { location <0, 0, 80>")


# A slider's edit, read again statement by statement (reader.reread): the same Parsed as the whole text read.
MIXED = """// every kind of statement, some fields absent
camera { location <0, 5, 80> screen_size 60 density 40 }
light_ambient { rgb <0.2, 0.1, 0.1> }
background { rgb <0, 0, 0.1> }
global_settings { max_trace_level 4 }
light_source { <-100, 125, 150>, rgb <1, 1, 1> }
light_source { <50, 80, 20>, rgb <0.5, 0.5, 0.4> }
sphere { <10, 0, -20>, 35 color { rgb <0, 1, 0> } finish { ambient 0.2 diffuse 0.4 specular 0.8 phong_size 90 } }
sphere { <-20, 5, -40>, 10  // one line, no finish
}
sphere { <0, -1e3, -40>, 1e3 color rgb <0.5, 0.5, 0.5> finish { reflection 0.3 } }
"""


def test_a_statement_read_again_alone_is_the_whole_text_read():
    import random
    from rayscope.core.scene.reader import reread
    rng = random.Random(5)
    parsed = read_scene(MIXED)
    from rayscope.core.scene import paths as P
    paths = [p for p in parsed.spans if P.parse(p).type != P.BLOCK and "." in p] + [  # absent ones: inserted
        "sphere[1].finish.phong_size", "sphere[1].color.rgb", "sphere[2].finish.diffuse", "camera.screen_size"]
    alone = refused = 0
    for path in paths * 3:
        v = rng.choice([0.5, 2.0, 37.25, 1e-3, 0.0, -1.0])   # some out of range: the reader refuses them
        vector = P.parse(path).type == P.VECTOR
        text = set_value(parsed, path, (v, v, v) if vector else v)
        try:
            whole = read_scene(text)
        except SceneError:
            whole = None
        quick = reread(parsed, text, P.parse(path).key)
        if whole is None:
            assert quick is None, path                        # an error is left to the whole read
            refused += 1
        else:
            assert quick == whole, path                       # scene, every span and the text
            alone += 1
    assert alone > 50 and refused > 5
    assert reread(parsed, MIXED.replace("35 color", "35 } color"), "sphere[0]") is None    # a brace: no
    assert reread(parsed, MIXED.replace("density 40", "density 41"), "sphere[0]") is None  # elsewhere: no
