"""Every command in README.md's table runs, as a user would type it after the README's install."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from PIL import Image

ROOT = Path(__file__).parent.parent
README = (ROOT / "README.md").read_text()
# the table's commands, by their first word after `rayscope` ("" for the window)
LISTED = sorted({(m.group(1) or "") for m in re.finditer(r"^\| `rayscope(?: ([\w-]+))?[^`]*` \|", README, re.M)})


def runs(tmp):
    """For each listed command: the words to run it with (small sizes), and what it must leave."""
    return {
        "": (["--screenshot", str(tmp / "window.png"), "mirror"], tmp / "window.png"),
        "render": (["render", "mirror", "-o", str(tmp / "mirror.png"), "--density", "24"], tmp / "mirror.png"),
        "inspect": (["inspect", "--default", "150", "150", "--json"], None),
        "accuracy": (["accuracy", str(tmp / "acc"), "--quick"], tmp / "acc" / "t_error.png"),
        "bench": (["bench", "--quick", "--out", str(tmp / "bench")], tmp / "bench" / "bench.png"),
        "export-pov": (["export-pov", "--default", str(tmp / "lecture.pov")], tmp / "lecture.pov"),
        "examples": (["examples"], None),
        "prepare": (["prepare"], None),
        "lesson": (["lesson"], None),
        "sweep": (["sweep", "mirror", "sphere[0].finish.phong_size", "--values", "5,50", "--density", "24",
                   "-o", str(tmp / "sweep.gif")], tmp / "sweep.gif"),
        "presets": (["presets"], None),
        "exercise": (["exercise", "list"], None),
    }


def test_the_readme_lists_the_commands_this_test_runs(tmp_path):
    assert LISTED == sorted(runs(tmp_path))


@pytest.mark.parametrize("command", LISTED)
def test_a_readme_command_runs(command, tmp_path):
    words, leaves = runs(tmp_path)[command]
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    result = subprocess.run([sys.executable, "-m", "rayscope", *words], cwd=tmp_path, env=env,
                            capture_output=True, text=True, timeout=900)
    assert result.returncode == 0, result.stderr[-2000:]
    assert "Traceback" not in result.stderr
    if leaves is not None:
        assert leaves.stat().st_size > 0
        if leaves.suffix in (".png", ".gif"):
            Image.open(leaves).verify()
    if command == "examples":
        assert len(result.stdout.splitlines()) >= 20 and "lecture" in result.stdout
    if command == "lesson":
        assert len(result.stdout.splitlines()) >= 12 + 2 and "lecture" in result.stdout
    if command == "presets":
        assert {"glass", "water", "diamond", "mirror", "chrome"} <= {line.split()[0] for line in result.stdout.splitlines()}
    if command == "exercise":
        assert [line.split("(")[0] for line in result.stdout.splitlines()][:2] == ["canvas_point", "hit_sphere"]
    if command == "inspect":
        assert '"ray"' in result.stdout


def test_version_and_python_m(tmp_path):
    from rayscope import __version__
    for cmd in (["rayscope", "--version"], [sys.executable, "-m", "rayscope", "--version"]):
        exe = [str(Path(sys.executable).with_name(cmd[0]))] + cmd[1:] if cmd[0] == "rayscope" else cmd
        out = subprocess.run(exe, capture_output=True, text=True, timeout=60)
        assert out.returncode == 0 and out.stdout.strip() == f"rayscope {__version__}"


def test_the_wheel_holds_one_package_with_the_scenes(tmp_path):
    """site-packages gets rayscope/ and its dist-info: nothing named core, app or scenes."""
    import zipfile
    out = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(tmp_path), str(ROOT)],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    wheel, = tmp_path.glob("rayscope-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert {n.split("/")[0] for n in names} == {"rayscope", wheel.name.split("-py3")[0] + ".dist-info"}
    from rayscope.core.scene.examples import examples
    assert {f"rayscope/scenes/{name}.pov" for _, name, _, _ in examples()} <= set(names)
    assert "rayscope/core/render/kernels/trace.py" in names and "rayscope/app/widgets/overlay.py" in names
    assert "rayscope/core/teaching/exercises/checker.py" in names and "rayscope/exercise.py" in names
    assert not [n for n in names if n.startswith(("rayscope/tests/", "rayscope/docs/"))]
