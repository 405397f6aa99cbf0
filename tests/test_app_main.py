"""`rayscope [--screenshot OUT.png [--inspect I J]] [SCENE]`: arguments, errors, screenshots."""
import os
import subprocess
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from PIL import Image  # noqa: E402

from rayscope.app.main import run_app  # noqa: E402
from rayscope.app.window import DEFAULT_SIZE  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = "camera { density 40 }\nlight_source { <0, 50, 50>, rgb <1, 1, 1> }\nsphere { <0, 0, 0>, 20 }\n"


def rayscope(*args):
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    return subprocess.run([sys.executable, "-m", "rayscope", *args], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=300)


def test_screenshot_writes_a_png_of_the_window_size(tmp_path):
    scene = tmp_path / "s.pov"
    scene.write_text(SCENE)
    out = tmp_path / "shot.png"
    result = rayscope("--screenshot", str(out), str(scene))
    assert result.returncode == 0, result.stderr
    image = Image.open(out)
    assert image.size == DEFAULT_SIZE
    assert len(image.convert("L").getcolors(1 << 16) or ()) > 50         # a picture, not a blank


def test_errors_are_one_line_and_exit_2(tmp_path, capsys):
    assert run_app([str(tmp_path / "missing.pov")]) == 2
    err = capsys.readouterr().err
    assert "not a file nor an example" in err and err.count("\n") == 1
    bad = tmp_path / "bad.pov"
    bad.write_text("sphere { <0, 0, 0>, -1 }\n")
    assert run_app(["--screenshot", str(tmp_path / "x.png"), str(bad)]) == 2
    assert "radius must be > 0" in capsys.readouterr().err
    assert run_app(["--bogus"]) == 2
    assert "unrecognized arguments" in capsys.readouterr().err
    assert run_app(["--screenshot", str(tmp_path / "x.png"), "--inspect", "300", "0"]) == 2
    assert "outside the 300 x 300 image" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def test_a_missing_qt_library_is_named_with_its_package():
    from rayscope.app.platform_check import APT_LINE, missing_library_message
    line = missing_library_message(OSError("libxcb-icccm.so.4: cannot open shared object file: No such file"))
    assert "\n" not in line and "libxcb-icccm.so.4 is missing" in line and "libxcb-icccm4" in line
    assert APT_LINE in line and "libxcb-keysyms1" in APT_LINE and "libxcb-cursor0" in APT_LINE


def test_no_display_is_one_line_and_a_nonzero_exit(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    result = subprocess.run([sys.executable, "-m", "rayscope"], env=env, capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert result.stderr.strip().count("\n") == 0 and "no display" in result.stderr


def test_view_raises_each_panel_before_the_screenshot(tmp_path):
    import numpy as np
    scene = tmp_path / "s.pov"
    scene.write_text(SCENE)
    shots = {}
    for view in ("inspector", "side", "algorithm", "derivation", "profile", "lobe"):
        out = tmp_path / f"{view}.png"
        result = rayscope("--screenshot", str(out), "--inspect", "20", "20", "--view", view, str(scene))
        assert result.returncode == 0, result.stderr
        shots[view] = np.asarray(Image.open(out).convert("RGB"))
    names = list(shots)
    for a in names:                                   # each view gives its own picture
        for b in names[names.index(a) + 1:]:
            assert (shots[a] != shots[b]).any(axis=2).mean() > 0.01, (a, b)
    bad = rayscope("--screenshot", str(tmp_path / "x.png"), "--view", "derivations", str(scene))
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1
