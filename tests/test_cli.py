"""The command line as a user meets it: exit codes, one line on stderr, never a traceback."""
import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from rayscope.core.commands import COMMANDS, main


@pytest.fixture(autouse=True, scope="module")
def kernels_compiled():
    """These tests check the kernels' output: compile (or load) them first, so that no command
    here takes the numpy path of a first run (tests/test_first_start.py covers that)."""
    from rayscope.core.render.renderer import warm_up
    warm_up()


def run(*args):
    """Run `rayscope ARGS` in a fresh process, as a user would."""
    return subprocess.run([sys.executable, "-m", "rayscope", *args], capture_output=True, text=True, timeout=300)


def test_render_default_writes_the_lecture_png_and_stats(tmp_path):
    out = tmp_path / "lecture.png"
    result = run("render", "--default", "-o", str(out), "--stats", "--density", "60")
    assert result.returncode == 0, result.stderr
    image = np.asarray(Image.open(out))
    assert image.shape == (60, 60, 3) and image.dtype == np.uint8
    assert image[30, 30, 1] > 0 and image[30, 30, 0] == 0         # a green sphere in the middle
    line = result.stdout.strip()
    assert "\n" not in line and line.startswith("60x60 pixels, 1 samples/pixel,") and "ms" in line and "Mrays/s" in line


@pytest.mark.parametrize("content, where", [
    ("sphere { <0,0,0>, -1 }", ":1:19: sphere radius must be > 0, found -1"),
    ("sphere { <0,0,0>, 1 finish { phong_sise 9 } }", ":1:30: unknown finish field 'phong_sise' (did you mean 'phong_size'?)"),
    ("camera { density nan }", ":1:18: expected an integer, found 'nan' (numbers must be finite)"),
])
def test_a_bad_scene_is_one_line_with_its_place(tmp_path, capsys, content, where):
    scene = tmp_path / "bad.pov"
    scene.write_text(content)
    assert main(["render", str(scene), "-o", str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err
    assert err == f"{scene}{where}\n"
    assert not (tmp_path / "x.png").exists()


@pytest.mark.parametrize("args, message", [
    (["render", "nothere.pov", "-o", "x.png"], "rayscope: nothere.pov: not a file nor an example ("),
    (["render", "lectur", "-o", "x.png"], "rayscope: lectur: not a file nor an example (did you mean 'lecture'? "
                                          "`rayscope examples` lists the examples)"),
    (["inspect", "mirorr", "1", "1"], "rayscope: mirorr: not a file nor an example (did you mean 'mirror'?"),
    (["render", "--default", "-o", "/nonexistent-dir/x.png"], "rayscope: /nonexistent-dir/x.png: cannot write the image: no such folder /nonexistent-dir"),
    (["render", "--default", "-o", "afile/x.png"], "rayscope: afile/x.png: cannot write the image: "),
    (["render", "--default", "-o", "."], "rayscope: .: cannot write the image: it is a folder"),
    (["render", "--default", "-o", ""], "rayscope: cannot write the image: the output's name is empty"),
    (["render", "--default", "-o", "/proc/x.png"], "rayscope: /proc/x.png: cannot write the image: no file can be made in /proc"),
    (["render", "--default", "-o", "x.png", "--density", "0"], "rayscope: --density must be an integer from 1 to 16384, found 0"),
    (["render", "--default", "-o", "x.png", "--aa", "0"], "rayscope: antialiasing must be from 1 to 16"),
    (["render", "--default", "-o", "x.png", "--method", "quick"], "rayscope: unknown method 'quick'"),
    (["render", "--default"], "rayscope: the following arguments are required: -o/--output"),
    (["inspect", "--default", "300", "5"], "rayscope: pixel (300, 5) is outside the 300 x 300 image"),
    (["inspect", "--default", "5"], "rayscope: inspect needs a pixel"),
])
def test_other_errors_are_one_line_and_non_zero(tmp_path, monkeypatch, capsys, args, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("not a folder")
    assert main(args) != 0
    err = capsys.readouterr().err
    assert err.startswith(message) and err.count("\n") == 1 and "Traceback" not in err
    assert not list(tmp_path.glob("*.png"))


def test_an_output_under_a_file_says_that_file_is_not_a_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("")
    assert main(["render", "--default", "-o", "afile/x.png"]) == 2
    assert capsys.readouterr().err.rstrip().endswith(f"{tmp_path / 'afile'} is a file, not a folder")


def test_help_lists_the_windows_options_and_prepare(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for option in ("--show", "--view", "--step", "--method", "--precision", "--presentation", "--inspect",
                   "--screenshot", "prepare"):
        assert option in out, option


def test_examples_keeps_each_line_short_and_names_the_folder_once(capsys):
    from rayscope.core.scene.examples import SCENES, examples
    assert main(["examples"]) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert max(len(line) for line in lines if str(SCENES) not in line) <= 120
    assert out.count(str(SCENES)) == 1
    for _, name, _, _ in examples():
        assert any(line.split()[:1] == [name] for line in lines), name


def test_prepare_says_where_the_kernels_are_when_they_are_compiled(capsys):
    from rayscope.core.render import kernel_cache, prepare
    for kernel in prepare.KERNELS:
        prepare.compile_kernel(kernel)                    # (loads them, mostly)
    assert main(["prepare"]) == 0
    err = capsys.readouterr().err
    assert "every kernel is compiled already" in err and str(kernel_cache.own_dir()) in err


def test_a_huge_density_is_refused_with_the_figure(tmp_path, monkeypatch, capsys):
    from rayscope.core.render import limits
    monkeypatch.setattr(limits, "available_memory", lambda: 2**30)
    assert main(["render", "--default", "-o", str(tmp_path / "x.png"), "--density", "16000"]) == 2
    assert "16000 x 16000 pixels needs 2.1 GiB, but only 1.0 GiB" in capsys.readouterr().err


def test_inspect_json_matches_the_rendered_pixel(tmp_path, capsys):
    scene = tmp_path / "s.pov"
    scene.write_text(open("scenes/lecture.pov").read().replace("density 300", "density 40"))
    out = tmp_path / "s.png"
    assert main(["render", str(scene), "-o", str(out)]) == 0
    image = np.asarray(Image.open(out))
    capsys.readouterr()
    for i, j in [(20, 20), (3, 3), (14, 9)]:
        assert main(["inspect", str(scene), str(i), str(j), "--json"]) == 0
        tree = json.loads(capsys.readouterr().out)
        assert tree["pixel"] == [i, j]
        assert tree["rgb8"] == image[j, i].tolist()


def test_inspect_prints_the_board(capsys):
    assert main(["inspect", "--default", "150", "150"]) == 0
    out = capsys.readouterr().out
    assert "diffuse = kd·Ip·O·(N·L) = 0.400 × (1.000, 1.000, 1.000) × (0, 1.000, 0) × 0.755 = (0, 0.302, 0)" in out
    assert "blocked by sphere 0" in out              # inside the glass, the light is behind its own wall
    assert out.strip().splitlines()[-1] == "color: unclamped (0, 0.340, 0), clamped (0, 0.340, 0), 8-bit (0, 87, 0)"


FAR = """\
camera { location <0, 0, 4000>  screen_size 1.2  density 24 }
light_source { <3000, 3000, 4000>, rgb <1, 1, 1> }
sphere { <0.1, -0.05, -100>, 0.3  color { rgb <1, 0.6, 0.2> }  finish { diffuse 0.8 } }
"""


def test_render_show_difference_counts_the_pixels_a_method_gets_wrong(tmp_path, capsys):
    """A small sphere about 4100 radii from the eye: the textbook float32 quadratic loses it."""
    scene = tmp_path / "far.pov"
    scene.write_text(FAR)
    out = tmp_path / "d.png"
    assert main(["render", str(scene), "--show", "difference", "--stats", "-o", str(out)]) == 0
    assert capsys.readouterr().out.startswith("pixels off by more than 1/255: 0 of 576")
    assert not np.asarray(Image.open(out)).any()                      # float64 robust: black
    assert main(["render", str(scene), "--show", "difference", "--stats", "-o", str(out),
                 "--method", "naive", "--precision", "float32"]) == 0
    n, total = capsys.readouterr().out.split(": ")[1].split(" (")[0].split(" of ")
    assert int(total) == 576 and int(n) > 0.05 * 576
    assert np.asarray(Image.open(out)).any()


def test_render_show_writes_the_term_views_of_the_window(tmp_path):
    from rayscope.core.explain.term_views import terms_of, view
    from rayscope.core.scene.lecture import LECTURE_TEXT
    from rayscope.core.scene.reader import read_scene
    scene = read_scene(LECTURE_TEXT).scene.with_density(32)
    terms = terms_of(scene)
    for name, window_name in (("diffuse", "diffuse term"), ("light0", "light 0 alone"), ("shadows", "shadow mask"),
                              ("normals", "normals N"), ("depth", "depth reached")):
        out = tmp_path / f"{name}.png"
        assert main(["render", "--default", "--density", "32", "--show", name, "-o", str(out)]) == 0
        assert np.array_equal(np.asarray(Image.open(out)), view(terms, window_name, scene.max_trace_level)), name
    assert main(["render", "--default", "--show", "speculr", "-o", str(tmp_path / "x.png")]) == 2


@pytest.mark.parametrize("command", COMMANDS)
def test_every_subcommands_help_begins_with_its_own_usage_and_describes_each_option(command, capsys):
    import argparse

    from rayscope.core.commands import parser
    with pytest.raises(SystemExit) as e:
        main([command, "--help"])
    assert e.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith(f"usage: rayscope {command} "), out.splitlines()[0]
    sub = next(a for a in parser()._actions if isinstance(a, argparse._SubParsersAction)).choices[command]
    assert sub.description and " ".join(sub.description.split())[:40] in " ".join(out.split())
    for action in sub._actions:
        if isinstance(action, argparse._SubParsersAction):     # its commands, each described
            assert all(choice.help and choice.dest in out for choice in action._choices_actions), command
            continue
        assert action.help, f"{command}: {action.option_strings or action.dest} has no help"
        shown = action.option_strings[0] if action.option_strings else (action.metavar or action.dest)
        assert shown in out
