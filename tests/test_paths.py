"""core.scene.paths: one parser for parameter paths, its text, its value in a scene, its errors."""
import pytest
from hypothesis import given, settings, strategies as st

from rayscope.core.errors import RayscopeError
from rayscope.core.scene import paths
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere
from rayscope.core.scene.reader import read_scene
from rayscope.core.scene.writer import write_scene

LECTURE = read_scene(LECTURE_TEXT).scene


@pytest.mark.parametrize("text, record", [
    ("sphere[2].finish.diffuse", paths.Path("sphere", 2, "finish.diffuse")),
    ("sphere[0].finish.index", paths.Path("sphere", 0, "finish.index")),
    ("sphere[1].center[0]", paths.Path("sphere", 1, "center", 0)),
    ("light_source[0].position[1]", paths.Path("light_source", 0, "position", 1)),
    ("camera.location[2]", paths.Path("camera", None, "location", 2)),
    ("light_ambient.rgb[0]", paths.Path("light_ambient", None, "rgb", 0)),
    ("sphere[0].color.rgb[1]", paths.Path("sphere", 0, "color.rgb", 1)),
    ("sphere[12]", paths.Path("sphere", 12)),
    ("global_settings.adc_bailout", paths.Path("global_settings", None, "adc_bailout")),
])
def test_a_path_parses_into_its_record_and_formats_back(text, record):
    assert paths.parse(text) == record
    assert paths.format(record) == str(record) == text
    assert paths.parse(record) is record


def test_the_record_says_what_it_names():
    p = paths.parse("sphere[3].finish.phong_size")
    assert (p.key, p.type, p.block, p.keyword, p.vector) == ("sphere[3]", paths.NUMBER, "finish", "phong_size", None)
    c = paths.parse("light_source[1].rgb[2]")
    assert c.vector == paths.parse("light_source[1].rgb") and c.vector.type == paths.VECTOR
    assert c.vector.component_path(0) == paths.parse("light_source[1].rgb[0]")
    assert paths.parse("camera.density").type == paths.INTEGER
    assert paths.parse("sphere[0].finish").type == paths.BLOCK and paths.parse("camera").type == paths.OBJECT


def test_values_are_the_models():
    s = LECTURE
    assert paths.value(s, "sphere[0].finish.index") == s.spheres[0].finish.eta == 1.33
    assert paths.value(s, "sphere[0].finish.diffuse") == s.spheres[0].finish.kd
    assert paths.value(s, "sphere[0].center[0]") == s.spheres[0].center[0] == 10
    assert paths.value(s, "light_source[0].position[1]") == s.lights[0].P[1] == 125
    assert paths.value(s, "camera.location[2]") == s.camera.location[2] == 80
    assert paths.value(s, "light_ambient.rgb[0]") == s.Ia[0] == 0.2
    assert paths.value(s, "sphere[0].color.rgb[1]") == s.spheres[0].O[1] == 1.0
    assert paths.value(s, "sphere[0].color.rgb") == s.spheres[0].O
    assert paths.value(s, "global_settings.max_trace_level") == s.max_trace_level
    assert paths.value(s, "sphere[0]") is s.spheres[0] and paths.value(s, "camera") is s.camera
    # an absent field reads as its default
    assert paths.value(Scene(), "background.rgb") == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("bad, nearest", [
    ("sphere[0].finish.difuse", "sphere[0].finish.diffuse"),
    ("sphere[0].finish.kd", "sphere[0].finish.diffuse"),          # the lecture's names lead to the keywords
    ("sphere[2].kd", "sphere[2].finish.diffuse"),
    ("sphere[0].finish.eta", "sphere[0].finish.index"),
    ("light_source[1].P[1]", "light_source[1].position[1]"),
    ("sphere[0].O", "sphere[0].color.rgb"),
    ("sphre[1].center", "sphere[1].center"),
    ("camera[0].location", "camera.location"),
    ("sphere.radius", "sphere[0].radius"),
    ("sphere[0].radius[1]", "sphere[0].radius"),
    ("light_source[0].rgb[3]", "light_source[0].rgb[2]"),
    ("sphere[01].center", "sphere[1].center"),
    ("camera.location.x", "camera.location"),
    ("", "camera"),
])
def test_a_bad_path_is_one_line_naming_the_nearest_valid_one(bad, nearest):
    with pytest.raises(paths.PathError) as info:
        paths.parse(bad)
    message = str(info.value)
    assert "\n" not in message and message == f"no parameter path {bad!r} (did you mean '{nearest}'?)"
    assert isinstance(info.value, RayscopeError)          # the CLI prints it as one line


def test_an_object_the_scene_lacks_names_its_last_one():
    with pytest.raises(paths.PathError, match=r"^no sphere\[3\] in the scene \(it has 1 sphere; "
                                              r"did you mean 'sphere\[0\]\.finish\.ambient'\?\)$"):
        paths.value(LECTURE, "sphere[3].finish.ambient")
    with pytest.raises(paths.PathError, match=r"^no light_source\[0\] in the scene \(it has no light_source\)$"):
        paths.check(Scene(), "light_source[0].rgb")
    assert paths.exists(LECTURE, "sphere[0]") and not paths.exists(LECTURE, "sphere[1]")
    assert not paths.exists(LECTURE, "sphere[0].finish.difuse")


def test_objects_are_listed_in_the_windows_order():
    assert paths.objects(LECTURE) == ["camera", "light_ambient", "background", "global_settings",
                                      "light_source[0]", "sphere[0]"]


# -- every path of random scenes -------------------------------------------------------------

finite = st.floats(-1e6, 1e6, allow_nan=False)
positive = st.floats(1e-3, 1e3)
vec = st.tuples(finite, finite, finite)
rgb = st.tuples(positive, positive, positive)
finishes = st.builds(Finish, ka=positive, kd=positive, ks=positive, n=positive, kt=positive, eta=positive, kr=positive)
spheres = st.builds(Sphere, center=vec, radius=positive, O=rgb, finish=finishes)
lights = st.builds(Light, P=vec, Ip=rgb)
cameras = st.builds(Camera, location=st.tuples(finite, finite, positive), screen_size=positive,
                    density=st.integers(1, 2000))
scenes = st.builds(Scene, camera=cameras, Ia=rgb, lights=st.lists(lights, max_size=3).map(tuple),
                   spheres=st.lists(spheres, max_size=4).map(tuple), background=rgb,
                   max_trace_level=st.integers(1, 20), adc_bailout=positive)


@settings(max_examples=60, deadline=None)
@given(scenes)
def test_every_path_of_a_scene_parses_formats_back_and_reads_the_number_in_the_text(scene):
    text = write_scene(scene)
    parsed = read_scene(text)
    listed = paths.all_paths(scene)
    assert len(listed) == len(set(listed))
    assert set(listed) == set(parsed.spans)          # the reader's spans name the same paths
    for p in listed:
        record = paths.parse(p)
        assert paths.format(record) == p
        if record.type in (paths.NUMBER, paths.INTEGER):
            start, end = parsed.spans[p]
            assert float(text[start:end]) == paths.value(scene, p), p


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet="sphere[]0123.finshdu_camerltoxyzgb", max_size=30))
def test_whatever_parses_formats_back_to_the_same_text(text):
    try:
        record = paths.parse(text)
    except paths.PathError as e:
        assert "\n" not in str(e) and "did you mean" in str(e)
        return
    assert str(record) == text


def test_every_control_of_the_window_names_a_path_and_reads_the_same_value():
    from rayscope.app.widgets import params           # the controls' table (no Qt)
    scene = read_scene("camera { density 30 }\nlight_source { <1, 2, 3>, rgb <0.5, 0.25, 1> }\n"
                       "sphere { <1, 2, 3>, 4 color rgb <0.1, 0.2, 0.3> finish { diffuse 0.7 index 1.5 } }\n"
                       "sphere { <5, 6, 7>, 8 }\n").scene
    checked = 0
    for key in paths.objects(scene):
        for param in params.TABLE[paths.parse(key).kind]:
            p = paths.parse(f"{key}.{param.field}")
            assert p.type in (paths.NUMBER, paths.INTEGER, paths.VECTOR), p
            assert (p.type == paths.INTEGER) == param.integer, p
            assert paths.value(scene, p) == params.value_at(scene, str(p)), p
            checked += 1
    assert checked == 52          # camera 5, Ia 4, background 4, global 2, the light 7, two spheres 15 each


def test_the_lecture_names_the_fields_as_the_sliders_label_them():
    from rayscope.app.widgets.params import TABLE
    names = {f"sphere[0].{p.field}": p.label for p in TABLE["sphere"]}
    for word, symbol in (("ambient", "ka"), ("diffuse", "kd"), ("specular", "ks"), ("phong_size", "n"),
                         ("transparent", "kt"), ("index", "η"), ("reflection", "kr")):
        path = f"sphere[0].finish.{word}"
        assert paths.symbol(path) == paths.lecture_name(path) == symbol
        assert names[path] == f"{symbol}  {word}"                  # the slider's label, from the same table
    assert paths.lecture_name("camera.location[2]") == "E z" and paths.symbol("camera.location[2]") == "E"
    assert paths.lecture_name("sphere[1].color.rgb[1]") == "O G"
    assert paths.lecture_name("sphere[0].center[0]") == "center x" and paths.symbol("sphere[0].center") is None
    assert paths.lecture_name("background.rgb[2]") == "background B"
    assert paths.lecture_name("global_settings.max_trace_level") == "max_trace_level"
