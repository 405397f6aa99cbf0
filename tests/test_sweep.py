"""rayscope sweep: one frame per value of a parameter path, each exactly what `rayscope render`
writes for the scene with that value written in; the GIF and the filmstrip; the values of
--from/--to/--steps/--log; a bad PARAM or value is one line before anything is rendered."""
import math
import os

import numpy as np
import pytest
from PIL import Image

from rayscope.core import commands as cli
from rayscope.core.teaching import sweep
from rayscope.core.errors import RayscopeError
from rayscope.core.scene import paths
from rayscope.core.scene.edit import set_value
from rayscope.core.scene.reader import read_file, read_scene

# a scene none of the shipped files is: two spheres, two lights, the swept one not the first in the text
SCENE = """\
camera { location <0, 5, 90>  screen_size 50  density 300 }
light_ambient { rgb <0.1, 0.1, 0.15> }
light_source { <-80, 120, 140>, rgb <1, 0.9, 0.8> }
light_source { <90, 40, 60>, rgb <0.3, 0.3, 0.6> }
sphere { <12, -3, -10>, 14  color { rgb <0.9, 0.3, 0.2> }  finish { ambient 0.2 diffuse 0.5 specular 0.9 } }
sphere { <-14, 4, -25>, 11  color { rgb <0.2, 0.4, 0.9> }  finish { diffuse 0.6 specular 0.7 phong_size 20 reflection 0.3 } }
"""


def rayscope(*argv):
    """`rayscope ARGV` in this process: its exit code."""
    return cli.main(list(argv))


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "unseen.pov"
    path.write_text(SCENE)
    return path


def test_frames_are_what_rayscope_render_writes_and_the_gif_has_one_frame_each(tmp_path, scene_file, capsys):
    values = [3, 12, 60, 700]
    frames, gif = tmp_path / "frames", tmp_path / "n.gif"
    assert rayscope("sweep", str(scene_file), "sphere[0].finish.phong_size", "--values", "3,12,60,700",
                    "--density", "40", "--frames", str(frames), "-o", str(gif)) == 0
    err = capsys.readouterr().err
    assert "frame 4 of 4" in err                                   # progress on stderr
    assert sorted(os.listdir(frames)) == [f"frame-{k:03d}.png" for k in range(4)]
    images = []
    for k, v in enumerate(values):
        written = tmp_path / f"n{v}.pov"
        written.write_text(set_value(read_file(str(scene_file)), "sphere[0].finish.phong_size", v))
        assert f"phong_size {v} }}" in written.read_text()
        out = tmp_path / f"render{v}.png"
        assert cli.main(["render", str(written), "-o", str(out), "--density", "40"]) == 0
        frame = frames / f"frame-{k:03d}.png"
        assert frame.read_bytes() == out.read_bytes()
        image = np.asarray(Image.open(frame).convert("RGB"))
        assert image.shape == (40, 40, 3)
        assert np.array_equal(image, np.asarray(Image.open(out).convert("RGB")))
        images.append(image)
    assert not np.array_equal(images[0], images[-1])               # the value did change the picture
    with Image.open(gif) as g:
        assert g.format == "GIF" and g.n_frames == 4
        assert g.size[0] == 40 and g.size[1] > 40                  # the value's strip under the image


def test_a_filmstrip_puts_the_frames_side_by_side_with_their_values(tmp_path, scene_file):
    out = tmp_path / "strip.png"
    assert rayscope("sweep", str(scene_file), "sphere[0].finish.phong_size", "--values", "3,12,60,700",
                    "--density", "40", "-o", str(out)) == 0
    with Image.open(out) as strip:
        assert strip.width > 4 * 40 and strip.height > 40
    many = tmp_path / "many.png"
    assert rayscope("sweep", str(scene_file), "sphere[1].center[0]", "--from", "-20", "--to", "0", "--steps", "12",
                    "--density", "40", "-o", str(many)) == 0
    with Image.open(many) as strip:
        assert 6 * 40 < strip.width < 7 * 40 + 8 * 8 and strip.height > 2 * 40     # 6 a row, in 2 rows


def test_the_filmstrips_rows():
    assert sweep.filmstrip_layout(4) == (4, 1)
    assert sweep.filmstrip_layout(8) == (4, 2)
    assert sweep.filmstrip_layout(13) == (5, 3)
    assert sweep.filmstrip_layout(8, columns=3) == (3, 3)


def test_from_to_steps_and_log_values():
    assert sweep.sweep_values(start=0, stop=1, steps=5) == [0, 0.25, 0.5, 0.75, 1]
    logged = sweep.sweep_values(start=3, stop=700, steps=8, log=True)
    assert logged[0] == 3 and logged[-1] == 700 and len(logged) == 8
    ratios = [b / a for a, b in zip(logged, logged[1:])]
    assert max(ratios) / min(ratios) < 1.001 and math.isclose(ratios[0], (700 / 3) ** (1 / 7), rel_tol=1e-3)
    assert sweep.sweep_values("3, 12,60,700") == [3, 12, 60, 700]
    assert sweep.sweep_values(start=2, stop=9, steps=1) == [2]


@pytest.mark.parametrize("kwargs,message", [
    (dict(values="3,x"), "--values: 'x' is not a number"),
    (dict(values="3,nan"), "--values: 'nan' is not a number"),
    (dict(values=""), "--values needs at least one value"),
    (dict(start=0, stop=1, steps=5, log=True), "--log needs --from and --to above 0"),
    (dict(start=0, stop=1), "missing --steps"),
    (dict(values="1,2", start=0), "either --values or --from"),
    (dict(start=0, stop=1, steps=0), "--steps must be from 1"),
])
def test_bad_values_are_one_line(kwargs, message):
    with pytest.raises(RayscopeError, match=message.replace("(", r"\(")):
        sweep.sweep_values(**kwargs)


@pytest.mark.parametrize("param,values,message", [
    ("sphere[0].finish.kd", "1,2", "no parameter path 'sphere[0].finish.kd' (did you mean 'sphere[0].finish.diffuse'?)"),
    ("sphere[5].radius", "1,2", "no sphere[5] in the scene (it has 2 spheres; did you mean 'sphere[1].radius'?)"),
    ("sphere[0].center", "1,2", "sphere[0].center is a vector: sweep one component, as in 'sphere[0].center[0]'"),
    ("sphere[0].finish.phong_size", "3,-1", "sphere[0].finish.phong_size = -1: phong_size must be > 0, found -1"),
    ("camera.density", "10,12.5", "camera.density is a whole number: 12.5 is not one"),
])
def test_a_bad_param_or_value_is_one_line_and_nothing_is_written(tmp_path, scene_file, capsys, param, values, message):
    out = tmp_path / "x.gif"
    assert rayscope("sweep", str(scene_file), param, "--values", values, "-o", str(out),
                    "--frames", str(tmp_path / "f")) == 2
    err = capsys.readouterr().err
    assert err == f"rayscope: {message}\n"
    assert not out.exists() and not (tmp_path / "f").exists()


def test_one_unwritable_output_of_several_is_found_before_rendering_and_nothing_is_written(tmp_path, scene_file,
                                                                                           capsys, monkeypatch):
    from rayscope.core.teaching import sweep
    monkeypatch.setattr(sweep, "render_frames", lambda *a, **k: pytest.fail("rendered before the outputs were checked"))
    ok = tmp_path / "ok.gif"
    assert rayscope("sweep", str(scene_file), "sphere[0].radius", "--values", "5,6", "-o", str(ok), "-o", "/proc/x.png") == 2
    assert capsys.readouterr().err == "rayscope: /proc/x.png: cannot write the filmstrip: no file can be made in /proc\n"
    assert rayscope("sweep", str(scene_file), "sphere[0].radius", "--values", "5,6", "-o", str(ok), "-o", "") == 2
    assert capsys.readouterr().err == "rayscope: cannot write the sweep's output: the output's name is empty\n"
    assert not ok.exists() and os.listdir(tmp_path) == [scene_file.name]


def test_outputs_are_checked_before_rendering(tmp_path, scene_file, capsys):
    assert rayscope("sweep", str(scene_file), "sphere[0].radius", "--values", "5", "-o", str(tmp_path / "x.jpg")) == 2
    assert "-o needs OUT.gif" in capsys.readouterr().err
    assert rayscope("sweep", str(scene_file), "sphere[0].radius", "--values", "5",
                    "-o", str(tmp_path / "no" / "x.gif")) == 2
    assert "no such folder" in capsys.readouterr().err
    assert rayscope("sweep", str(scene_file), "sphere[0].radius", "--values", "5") == 2
    assert "needs an output" in capsys.readouterr().err
    (tmp_path / "file").write_text("")
    assert rayscope("sweep", str(scene_file), "sphere[0].radius", "--values", "5", "--frames", str(tmp_path / "file")) == 2
    assert "is a file, not a folder" in capsys.readouterr().err


def test_each_value_is_written_into_the_text_and_read_again(scene_file):
    parsed = read_file(str(scene_file))
    swept = sweep.sweep_scenes(parsed, "light_source[1].position[1]", [0, 55.5])
    assert [paths.value(s, "light_source[1].position") for _, _, s in swept] == [(90, 0, 60), (90, 55.5, 60)]
    for _, text, s in swept:
        assert read_scene(text).scene == s
        assert text.count("\n") == SCENE.count("\n")              # one number changed, nothing else


def test_a_density_sweep_shows_every_frame_at_one_size(tmp_path, scene_file):
    out = tmp_path / "d.gif"
    assert rayscope("sweep", str(scene_file), "camera.density", "--from", "10", "--to", "40", "--steps", "3",
                    "-o", str(out), "-o", str(tmp_path / "d.png")) == 0
    with Image.open(out) as g:
        assert g.n_frames == 3 and g.width == 40


def test_the_windows_sweep_from_its_text_can_be_cancelled(tmp_path):
    parsed = read_scene(SCENE, "unseen.pov")
    seen = []
    out = tmp_path / "w.gif"
    written = sweep.make_sweep(parsed, "sphere[0].finish.ambient", [0, 0.5, 1], [str(out)], density=20,
                               progress=lambda k, n, t, label: seen.append((k, n, label)))
    assert written == [str(out)] and seen[-1] == (3, 3, "ka = 1")
    stopped = tmp_path / "stopped.gif"
    assert sweep.make_sweep(parsed, "sphere[0].finish.ambient", [0, 0.5, 1], [str(stopped)], density=20,
                            cancelled=lambda: True) is None
    assert not stopped.exists()


def test_frame_labels_name_the_parameter_as_the_lecture_does_with_rounded_values():
    assert sweep.frame_labels("sphere[0].finish.index", [1.3300000000000001, 1.6]) == ["η = 1.33", "η = 1.6"]
    assert sweep.frame_labels("sphere[1].finish.diffuse", [0, 0.25, 1]) == ["kd = 0", "kd = 0.25", "kd = 1"]
    logged = sweep.sweep_values(start=3, stop=700, steps=4, log=True)
    assert sweep.frame_labels("sphere[0].finish.phong_size", logged) == ["n = 3", "n = 18.5", "n = 114", "n = 700"]
    assert sweep.frame_labels("camera.location[2]", [80, 80.001]) == ["E z = 80", "E z = 80.001"]   # told apart
    assert sweep.frame_labels("light_source[0].rgb[1]", [0.5]) == ["Ip G = 0.5"]
    assert sweep.frame_labels("camera.density", [10, 40]) == ["density = 10", "density = 40"]
    assert [sweep.rounded(v) for v in (1e-5, 0.000123456, 12345.6, -0.25)] == ["1e-5", "0.000123", "12346", "-0.25"]
    assert sweep.sweep_title("sphere[0].finish.index") == "η: sphere[0].finish.index"


def test_a_sweep_renders_at_the_antialiasing_and_density_it_is_given(tmp_path):
    from rayscope.core.render import renderer as R
    parsed = read_scene(SCENE, "unseen.pov")
    frames = tmp_path / "f"
    labels = []
    sweep.make_sweep(parsed, "sphere[0].finish.index", [1.3300000000000001], frames=str(frames), aa=2, density=24,
                     progress=lambda k, n, t, label: labels.append(label))
    swept = sweep.sweep_scenes(parsed, "sphere[0].finish.index", [1.3300000000000001])[0][2].with_density(24)
    image = np.asarray(Image.open(frames / "frame-000.png").convert("RGB"))
    assert image.shape == (24, 24, 3) and labels == ["η = 1.33"]
    assert np.array_equal(image, R.render(swept, 2).image)
    assert not np.array_equal(image, R.render(swept, 1).image)       # antialiased: not the one-sample image
