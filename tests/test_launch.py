"""Before the window starts: an unwritable screenshot refused before rendering, an X display
with no server behind it one line, Qt's plugin noise kept off the terminal."""
import os
import subprocess
import sys

from rayscope.app import launch
from rayscope.app.platform_check import x_server_problem


def test_a_screenshot_that_cannot_be_written_is_refused_at_once(tmp_path, capsys):
    (tmp_path / "afile").write_text("")
    assert launch.main(["--screenshot", str(tmp_path / "nosuch" / "x.png")]) == 2
    assert capsys.readouterr().err == (f"rayscope: {tmp_path / 'nosuch' / 'x.png'}: cannot write the screenshot: "
                                       f"no such folder {tmp_path / 'nosuch'}\n")
    assert launch.main([f"--screenshot={tmp_path / 'afile' / 'x.png'}"]) == 2
    assert capsys.readouterr().err.endswith(f"{tmp_path / 'afile'} is a file, not a folder\n")
    assert launch.main(["--screenshot", str(tmp_path / "x.png"), "--labels", "/proc/x.json"]) == 2
    assert capsys.readouterr().err == "rayscope: /proc/x.json: cannot write the labels: no file can be made in /proc\n"
    assert launch.main(["--screenshot", ""]) == 2
    assert capsys.readouterr().err == "rayscope: cannot write the screenshot: the output's name is empty\n"
    assert not (tmp_path / "x.png").exists()


def test_a_display_with_no_server_is_one_line():
    line = x_server_problem(":97")
    assert line.startswith("rayscope: no X server answers at DISPLAY=:97") and "\n" not in line


def test_qt_plugin_noise_is_dropped_and_other_messages_kept(capfd):
    from PySide6.QtCore import QtMsgType
    handler = launch.quiet_qt()
    handler(QtMsgType.QtWarningMsg, None, "This plugin does not support propagateSizeHints()")
    handler(QtMsgType.QtWarningMsg, None, "something a user should see")
    err = capfd.readouterr().err
    assert "propagateSizeHints" not in err and "something a user should see" in err


def test_a_screenshot_prints_no_qt_noise(tmp_path):
    out = tmp_path / "w.png"
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    env.pop("DISPLAY", None)
    result = subprocess.run([sys.executable, "-m", "rayscope", "--screenshot", str(out), "lecture_40"],
                            env=env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    assert "propagateSizeHints" not in result.stderr and "plugin" not in result.stderr
    assert out.stat().st_size > 0
