"""Material presets (issue 35): the shipped file, applying one to a sphere, the user's own, and the
commands `rayscope presets`, `render --preset` and `render --compare`."""
import argparse
import os

import numpy as np
import pytest
from PIL import Image

from rayscope.core import commands as cli
from rayscope.core.commands import presets as M
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.scene import presets as P
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.model import Finish, Sphere
from rayscope.core.scene.reader import read_scene

REQUIRED = ("glass", "water", "diamond", "mirror", "chrome", "chalk", "plastic", "lecture_green")

# A scene no preset was made on: two lights, a background, sphere 0 in front written in POV-Ray's
# short color form with a partial finish, spheres behind it and a ground to refract and reflect.
SCENE = """\
// sphere 0 in front of three others
camera { location <0, 5, 90>  screen_size 70  density 48 }
light_ambient { rgb <0.3, 0.3, 0.35> }
background { rgb <0.2, 0.3, 0.5> }
light_source { <-80, 120, 140>, rgb <1, 1, 1> }
light_source { <90, 40, 60> rgb <0.4, 0.3, 0.2> }
sphere { <0, 0, 0>, 16 SPHERE0 }
sphere { <-14, -6, -40>, 12 color { rgb <0.2, 0.8, 0.3> } finish { ambient 0.2 diffuse 0.7 } }
sphere { <22, 8, -30>, 10 color { rgb <0.9, 0.9, 0.2> } finish { specular 0.7 phong_size 30 } }
sphere { <0, -1030, 0>, 1000 color { rgb <0.6, 0.6, 0.6> } }
"""
OWN = "color rgb <0.9, 0.5, 0.1> finish { diffuse 0.3 specular 0.2 }"     # sphere 0 as written


def scene(sphere0=OWN):
    return SCENE.replace("SPHERE0", sphere0)


@pytest.fixture(autouse=True)
def own_data_folder(tmp_path, monkeypatch):
    """The user's presets file of every test is in its own folder, never the real one."""
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "data"))


@pytest.fixture(scope="module", autouse=True)
def kernels_compiled():
    from rayscope.core.render.renderer import warm_up
    warm_up()


def render(tmp_path, name, text, *flags):
    """The image `rayscope render` writes for the scene `text` (with `flags`)."""
    path = tmp_path / f"{name}.pov"
    path.write_text(text)
    out = tmp_path / f"{name}.png"
    assert cli.main(["render", str(path), "-o", str(out), *flags]) == 0
    return np.asarray(Image.open(out))


# -- the shipped file ---------------------------------------------------------------------------

def test_the_shipped_file_parses_with_every_required_preset_and_a_description_each():
    presets = P.read_presets_file(P.SHIPPED)
    names = [p.name for p in presets]
    assert set(REQUIRED) <= set(names) and len(names) == len(set(names))
    assert all(p.description and "\n" not in p.description for p in presets)
    assert P.SHIPPED.parent.name == "scenes" and P.SHIPPED.suffix == ".inc"     # package data, not an example


def test_the_indices_and_terms_are_the_materials_they_name():
    g = {name: P.get(name).finish for name in REQUIRED}
    assert abs(g["glass"].eta - 1.5) < 0.05 and g["water"].eta == 1.33 and g["diamond"].eta == 2.42
    assert all(g[n].kt > 0.5 for n in ("glass", "water", "diamond"))
    assert (g["mirror"].ka, g["mirror"].kd, g["mirror"].ks, g["mirror"].kr) == (0, 0, 0, 1)
    assert g["chrome"].kr > 0.5 and g["chrome"].ks > 0.5
    assert g["chalk"].ks == 0 and g["chalk"].kt == 0 and g["chalk"].kr == 0
    assert g["plastic"].ks > 0 and g["plastic"].kt == 0 and g["plastic"].kr == 0


def test_lecture_green_is_the_lecture_sphere():
    sphere = read_scene(LECTURE_TEXT).scene.spheres[0]
    preset = P.get("lecture_green")
    assert (preset.O, preset.finish) == (sphere.O, sphere.finish)


@pytest.mark.parametrize("name", P.names())
def test_show_text_reads_back_as_a_sphere_of_that_preset(name):
    preset = P.get(name)
    text = P.preset_text(name)
    assert len(text.splitlines()) == 2 and "//" not in text
    read = read_scene(f"sphere {{ <0, 0, 0>, 1 {text} }}").scene.spheres[0]
    assert (read.O, read.finish) == (preset.O, preset.finish)


# -- applying one -------------------------------------------------------------------------------

@pytest.mark.parametrize("sphere0", [OWN, "", "finish { reflection 0.3 } color { rgb <0.1, 0.2, 0.9> }"],
                         ids=["short-color", "no-blocks", "finish-first"])
def test_apply_changes_only_that_spheres_color_and_finish(sphere0):
    text = scene(sphere0)
    parsed = read_scene(text)
    new = P.apply(parsed, 0, "glass")
    again = read_scene(new)
    glass = P.get("glass")
    assert (again.scene.spheres[0].O, again.scene.spheres[0].finish) == (glass.O, glass.finish)
    assert again.scene.spheres[1:] == parsed.scene.spheres[1:]
    start, end = parsed.spans["sphere[0]"]
    assert new[:start] == text[:start] and new[len(new) - (len(text) - end):] == text[end:]
    assert glass.color_text() in new and glass.finish_text() in new
    assert P.apply(new, 0, "glass") == new                          # applying it again changes nothing


def test_apply_to_a_sphere_the_scene_lacks_names_the_nearest():
    with pytest.raises(RayscopeError) as e:
        P.apply(scene(), 7, "glass")
    assert str(e.value) == "no sphere[7] in the scene (it has 4 spheres; did you mean 'sphere[3]'?)"


@pytest.mark.parametrize("name", P.names())
def test_apply_renders_as_the_show_text_written_into_sphere_0(tmp_path, name):
    """The text route, with the render command as it is: the scene with the preset applied renders
    pixel for pixel as the scene with `presets --show NAME`'s text written into sphere 0."""
    applied = render(tmp_path, "applied", M.apply_presets(scene(), [f"sphere[0]={name}"]))
    shown = render(tmp_path, "shown", scene(P.preset_text(name)))
    assert np.array_equal(applied, shown)
    assert not np.array_equal(shown, render(tmp_path, "own", scene()))   # the preset did change the image


@pytest.mark.parametrize("name", P.names())
def test_render_preset_equals_the_show_text_written_into_sphere_0(tmp_path, capsys, name):
    assert cli.main(["presets", "--show", name]) == 0
    shown_text = capsys.readouterr().out
    flagged = render(tmp_path, "flagged", scene(), "--preset", f"sphere[0]={name}")
    shown = render(tmp_path, "shown", scene(shown_text))
    assert np.array_equal(flagged, shown)
    assert not np.array_equal(flagged, render(tmp_path, "own", scene()))


def test_render_preset_is_repeatable_for_several_spheres(tmp_path):
    flagged = render(tmp_path, "two", scene(), "--preset", "sphere[0]=mirror", "--preset", "sphere[2]=chalk")
    by_text = P.apply(P.apply(scene(), 0, "mirror"), 2, "chalk")
    assert np.array_equal(flagged, render(tmp_path, "text", by_text))


# -- bad names and paths: one line, the nearest valid one ---------------------------------------

@pytest.mark.parametrize("spec, message", [
    ("sphere[0]=glas", "rayscope: --preset 'sphere[0]=glas': no preset 'glas' (did you mean 'glass'? "
                       "`rayscope presets` lists them)"),
    ("sphere[9]=glass", "rayscope: --preset 'sphere[9]=glass': no sphere[9] in the scene (it has 4 spheres; "
                        "did you mean 'sphere[3]'?)"),
    ("sphre[0]=glass", "rayscope: --preset 'sphre[0]=glass': no parameter path 'sphre[0]' (did you mean 'sphere[0]'?)"),
    ("sphere[0].finish=glass", "rayscope: --preset 'sphere[0].finish=glass': 'sphere[0].finish' is not a sphere "
                               "(name one as 'sphere[0]')"),
    ("glass", "rayscope: --preset 'glass': write it as 'sphere[K]=NAME' (as in 'sphere[0]=glass')"),
])
def test_a_bad_preset_spec_is_one_line_with_the_nearest(spec, message):
    with pytest.raises(RayscopeError) as e:
        M.apply_presets(scene(), [spec])
    assert f"rayscope: {e.value}" == message


def test_bad_names_through_the_commands_are_one_line(tmp_path, capsys):
    path = tmp_path / "s.pov"
    path.write_text(scene())
    assert cli.main(["render", str(path), "--preset", "sphere[0]=diamnd", "-o", str(tmp_path / "x.png")]) == 2
    assert capsys.readouterr().err == ("rayscope: --preset 'sphere[0]=diamnd': no preset 'diamnd' (did you mean "
                                       "'diamond'? `rayscope presets` lists them)\n")
    assert not (tmp_path / "x.png").exists()
    assert cli.main(["presets", "--show", "chrom"]) == 2
    assert capsys.readouterr().err == "rayscope: no preset 'chrom' (did you mean 'chrome'? `rayscope presets` lists them)\n"


@pytest.mark.parametrize("text, where", [
    ("preset glass2 { color { rgb <1, 1, 1> } finsh { } }", "1:41: unknown preset part 'finsh' (did you mean 'finish'?)"),
    ("preset a { finish { phong_sise 3 } }", "1:21: unknown finish field 'phong_sise' (did you mean 'phong_size'?)"),
    ("preset a { finish { index 0 } }", "1:27: index must be > 0, found 0"),
    ("// one\npreset a { }\n// two\npreset a { }", "4:8: duplicate preset 'a' (first given at line 2)"),
    ("prest a { }", "1:1: expected 'preset', found 'prest' (did you mean 'preset'?)"),
    ("preset { }", "1:8: expected the preset's name (one word), found '{'"),
    ("preset a { color { rgb <1, -1, 0> } }", "1:28: color components must be >= 0, found -1"),
    ("// mine\npreset glass { }", "2:8: preset 'glass' is a shipped preset's name: give yours another"),
])
def test_a_mistake_in_a_presets_file_is_file_line_col(tmp_path, text, where):
    path = tmp_path / "mine.inc"
    path.write_text(text)
    with pytest.raises(SceneError) as e:
        P.load(path)
    assert str(e.value) == f"{path}:{where}"


def test_a_broken_user_file_is_one_warning_line_and_blocks_nothing(capsys):
    own = P.user_path()
    own.parent.mkdir(parents=True)
    own.write_text("// mine\npreset a { color { rgb <1, 1, 1> } finish { ambient -1 } }\n"
                   "// good\npreset b { color { rgb <0, 0, 1> } }\n")
    M.cmd_presets(argparse.Namespace(show=None))
    out, err = capsys.readouterr()
    assert err == f"rayscope: warning: {own}:2:53: ambient must be >= 0, found -1 (that preset is left out; the others are read)\n"
    names = [line.split()[0] for line in out.splitlines()]
    assert names == P.names() + ["b"]


BROKEN = """\
// red
preset red_one { color { rgb <1, 0, 0> } }
preset bad { color { rgb <1, 1, 1> } finish { ambient -1 } }
preset open_one { color { rgb <0, 1, 0> }
preset odd { color { rgb <0, 1, @> } }
preset blue_one { color { rgb <0, 0, 1> } finish { phong_size 10 } }
preset glass { }
prest typo { }
preset last { finish { diffuse 0.5 } }
"""


def test_a_broken_file_read_leniently_keeps_its_good_presets_and_says_each_mistake_once(tmp_path):
    path = tmp_path / "mine.inc"
    path.write_text(BROKEN)
    lib = P.load(path, lenient=True)
    assert [p.name for p in lib if p.user] == ["red_one", "blue_one", "last"]
    assert lib.names()[:len(P.names())] == P.names()
    assert [str(e) for e in lib.problems] == [
        f"{path}:3:55: ambient must be >= 0, found -1",
        f"{path}:5:1: expected '}}' to close preset 'open_one', found 'preset'",
        f"{path}:5:33: unexpected character '@'",
        f"{path}:8:1: expected 'preset', found 'prest' (did you mean 'preset'?)",
        f"{path}:7:8: preset 'glass' is a shipped preset's name: give yours another",
    ]
    assert lib.get("blue_one").finish.n == 10 and lib.get("red_one").O == (1, 0, 0)
    with pytest.raises(SceneError, match=r":5:33: unexpected character '@'$"):    # strict: the first
        P.load(path)


def test_an_unreadable_user_file_still_gives_the_shipped_presets(tmp_path):
    path = tmp_path / "mine.inc"
    path.write_bytes(b"preset a { }\xff")
    lib = P.load(path, lenient=True)
    assert lib.names() == P.names() and len(lib.problems) == 1
    assert str(lib.problems[0]).startswith(f"{path}:1:13: not UTF-8 text: byte 0xff (offset 12)")   # at the byte


# -- the user's own -----------------------------------------------------------------------------

def test_a_saved_preset_reads_back_after_the_shipped_ones(tmp_path):
    path = tmp_path / "folder" / "presets.inc"
    sphere = Sphere((0, 0, 0), 1, (0.25, 0.5, 1 / 3), Finish(0.15, 0.55, 0.45, 17.5, 0.2, 1.1, 0.05))
    saved = P.save_user_preset(path, "sky_blue", "a soft blue, a little glassy", sphere)
    lib = P.load(path)
    assert lib.names()[:len(P.names())] == P.names() and lib.names()[-1] == "sky_blue"
    got = lib.get("sky_blue")
    assert (got.O, got.finish, got.description, got.user) == (sphere.O, sphere.finish, "a soft blue, a little glassy", True)
    assert saved == got
    new = lib.apply(LECTURE_TEXT, 0, "sky_blue")
    assert (read_scene(new).scene.spheres[0].O, read_scene(new).scene.spheres[0].finish) == (sphere.O, sphere.finish)


def test_saving_more_keeps_what_the_file_had(tmp_path):
    path = tmp_path / "presets.inc"
    path.write_text("// my class's set\n\n// first\npreset first { color { rgb <1, 0, 0> } }\n")
    before = path.read_text()
    P.save_user_preset(path, "second", "from the lecture", read_scene(LECTURE_TEXT).scene.spheres[0])
    after = path.read_text()
    assert after.startswith(before) and [p.name for p in P.read_presets_file(path)] == ["first", "second"]
    with pytest.raises(RayscopeError) as e:                              # the same name again: refused
        P.save_user_preset(path, "first", "", Sphere((0, 0, 0), 1))
    assert str(e.value) == f"{path}:4: a preset 'first' is there already (replace it, or give another name)"
    assert path.read_text() == after
    P.save_user_preset(path, "first", "now green", Sphere((0, 0, 0), 1, (0, 1, 0)), replace=True)
    again = P.read_presets_file(path)
    assert [p.name for p in again] == ["first", "second"] and again[0].O == (0, 1, 0)
    second = P.read_presets(after, str(path))[1]
    assert again[0].description == "now green"
    assert (again[1].O, again[1].finish, again[1].description) == (second.O, second.finish, "from the lecture")


@pytest.mark.parametrize("name, message", [
    ("glass", "'glass' is a shipped preset's name: give yours another"),
    ("two words", "preset name 'two words' must be one word (letters, digits and _, not starting with a digit)"),
    ("9lives", "preset name '9lives' must be one word (letters, digits and _, not starting with a digit)"),
])
def test_a_bad_name_to_save_is_refused_and_nothing_written(tmp_path, name, message):
    path = tmp_path / "presets.inc"
    with pytest.raises(RayscopeError) as e:
        P.save_user_preset(path, name, "x", Sphere((0, 0, 0), 1))
    assert str(e.value) == message and not path.exists()


def test_a_broken_file_is_not_saved_into(tmp_path):
    path = tmp_path / "presets.inc"
    path.write_text("preset a { finish { diffuse } }\n")
    with pytest.raises(SceneError) as e:
        P.save_user_preset(path, "b", "x", Sphere((0, 0, 0), 1))
    assert str(e.value) == f"{path}:1:29: expected a number, found '}}'"
    assert path.read_text() == "preset a { finish { diffuse } }\n"


def test_the_user_file_is_where_the_app_keeps_its_data():
    """presets.user_path() is presets.inc in the folder Qt gives the app (AppDataLocation for
    organization and application 'Rayscope', as app/main.py names them)."""
    from PySide6.QtCore import QCoreApplication, QStandardPaths
    names = QCoreApplication.organizationName(), QCoreApplication.applicationName()
    QStandardPaths.setTestModeEnabled(False)
    try:
        QCoreApplication.setOrganizationName("Rayscope")
        QCoreApplication.setApplicationName("Rayscope")
        qt = QStandardPaths.writableLocation(QStandardPaths.AppDataLocation)
    finally:
        QStandardPaths.setTestModeEnabled(True)
        QCoreApplication.setOrganizationName(names[0])
        QCoreApplication.setApplicationName(names[1])
    assert P.user_path() == P.Path(qt) / "presets.inc"
    assert str(P.user_path()).startswith(os.environ["XDG_DATA_HOME"])


# -- rayscope presets ---------------------------------------------------------------------------

def test_presets_lists_one_a_line_name_first(capsys):
    M.cmd_presets(argparse.Namespace(show=None))
    lines = capsys.readouterr().out.splitlines()
    assert [line.split()[0] for line in lines] == P.names()
    for line, name in zip(lines, P.names()):
        assert line[len(name):].strip() == P.get(name).description


def test_presets_lists_the_users_own_after_the_shipped(capsys):
    P.save_user_preset(P.user_path(), "sky", "my blue", Sphere((0, 0, 0), 1, (0.2, 0.4, 1)))
    M.cmd_presets(argparse.Namespace(show=None))
    lines = capsys.readouterr().out.splitlines()
    assert lines[-1].split() == ["sky", "my", "blue", "(your", "own)"] and len(lines) == len(P.names()) + 1
    M.cmd_presets(argparse.Namespace(show="sky"))
    assert capsys.readouterr().out == P.load(P.user_path()).preset_text("sky") + "\n"


# -- compare ------------------------------------------------------------------------------------

def test_compare_image_is_a_left_of_the_line_and_b_right_of_it():
    rng = np.random.default_rng(1)
    a, b = (rng.integers(0, 256, (50, 60, 3), dtype=np.uint8) for _ in range(2))
    for split in (0.5, 0.2, 0.0, 1.0):
        out = M.compare_image(a, b, split)
        c0, c1 = M.split_columns(60, split)
        assert c1 - c0 == 1 and c0 == min(59, round(split * 60))
        assert np.array_equal(out[:, :c0], a[:, :c0]) and np.array_equal(out[:, c1:], b[:, c1:])
        line = out[:, c0]
        assert set(np.unique(line)) == {0, 255} and (line == line[:, :1]).all()    # white and black by turns
    assert M.split_columns(1000, 0.5) == (499, 502)                     # thin, but seen on a large image


@pytest.mark.parametrize("split", ["1.5", "-0.1", "nan", "half"])
def test_a_bad_split_is_one_line(split):
    with pytest.raises(RayscopeError) as e:
        M.check_split(split)
    assert str(e.value) == f"--split must be a fraction of the width from 0 to 1, found {split}"


@pytest.mark.parametrize("split", [None, "0.5", "0.3"])
def test_render_compare_is_each_scenes_own_render_either_side(tmp_path, split):
    a_text, b_text = scene(), M.apply_presets(scene(), ["sphere[0]=chrome"])
    a, b = render(tmp_path, "a", a_text), render(tmp_path, "b", b_text)
    (tmp_path / "b_file.pov").write_text(b_text)
    flags = ["--compare", str(tmp_path / "b_file.pov")] + ([] if split is None else ["--split", split])
    out = render(tmp_path, "a_file", a_text, *flags)
    c0, c1 = M.split_columns(48, 0.5 if split is None else float(split))
    assert c0 == round((0.5 if split is None else float(split)) * 48)
    assert np.array_equal(out[:, :c0], a[:, :c0]) and np.array_equal(out[:, c1:], b[:, c1:])
    assert not np.array_equal(a[:, c1:], b[:, c1:])                     # the two sides do differ


def test_compare_with_another_density_is_one_line(tmp_path, capsys):
    (tmp_path / "a.pov").write_text(scene())
    (tmp_path / "b.pov").write_text(scene().replace("density 48", "density 40"))
    out = tmp_path / "c.png"
    assert cli.main(["render", str(tmp_path / "a.pov"), "--compare", str(tmp_path / "b.pov"), "-o", str(out)]) == 2
    assert capsys.readouterr().err == (f"rayscope: --compare: {tmp_path / 'a.pov'} is 48 x 48 pixels and "
                                       f"{tmp_path / 'b.pov'} is 40 x 40: both need the same density "
                                       f"(--density D renders both at D)\n")
    assert not out.exists()
    assert cli.main(["render", str(tmp_path / "a.pov"), "--compare", str(tmp_path / "b.pov"), "--density", "40",
                     "-o", str(out)]) == 0
    assert np.asarray(Image.open(out)).shape == (40, 40, 3)


def test_the_presets_file_is_package_data():
    """pyproject's package-data ships it beside the scenes (a wheel would hold it)."""
    import fnmatch
    tomllib = pytest.importorskip("tomllib")          # Python 3.11 on
    data = tomllib.loads((P.SHIPPED.parent.parent / "pyproject.toml").read_text())
    patterns = data["tool"]["setuptools"]["package-data"]["rayscope"]
    assert any(fnmatch.fnmatch("scenes/presets.inc", pattern) for pattern in patterns)


def test_the_docs_table_is_the_shipped_file():
    """docs/presets.md lists every shipped preset with its values and description, as the file has them."""
    import re
    from rayscope.core.scene.writer import number, vector
    doc = (P.SHIPPED.parent.parent / "docs" / "presets.md").read_text()
    rows = re.findall(r"^\| `(\w+)` \| `(<[^`]*>)` \| (.*) \|$", doc, re.M)
    expected = []
    for p in P.shipped():
        f = p.finish
        values = " | ".join(number(x) for x in (f.ka, f.kd, f.ks, f.n, f.kt, f.eta, f.kr))
        expected.append((p.name, vector(p.O), f"{values} | {p.description}"))
    assert rows == expected


def test_the_docs_example_of_ones_own_reads():
    import re
    doc = (P.SHIPPED.parent.parent / "docs" / "presets.md").read_text()
    example = re.search(r"```\n(// what the preset shows.*?)```", doc, re.S).group(1)
    preset, = P.read_presets(example, "docs/presets.md")
    assert preset.name == "sea_glass" and preset.description.startswith("what the preset shows")


def test_every_swatch_is_its_preset_on_the_standard_ball_and_they_differ():
    from rayscope.core.render.renderer import render as render_scene
    images = {}
    for name in P.names():
        parsed = read_scene(P.swatch_text(name, density=40), "<swatch>")
        ball = parsed.scene.spheres[0]
        assert (ball.O, ball.finish) == (P.get(name).O, P.get(name).finish) and parsed.scene.camera.density == 40
        images[name] = render_scene(parsed.scene).image
    names = list(images)
    assert all(not np.array_equal(images[a], images[b]) for i, a in enumerate(names) for b in names[i + 1:])
