"""Presentation mode shows a lesson step whole, on a 1280 x 800 and a 1600 x 1000 screen: the
step's title, do and point text and the clicked pixel's board without a scroll bar or a cut
line, the image at least 640 and 820 px, and the toolbar in one row (no overflow button)."""
import json
import os
import subprocess
import sys

import pytest

HERE = os.path.dirname(__file__)
LEAST_IMAGE = {(1280, 800): 640, (1600, 1000): 820}


def screen(tmp_path, width, height):
    config = tmp_path / f"screen-{width}.json"
    config.write_text(json.dumps({"screens": [{"name": "screen", "x": 0, "y": 0, "width": width, "height": height,
                                               "logicalDpi": 96, "logicalBaseDpi": 96, "dpr": 1}]}))
    return f"offscreen:configfile={config}"


@pytest.mark.parametrize("size", sorted(LEAST_IMAGE))
def test_every_lecture_step_is_whole_in_presentation_mode(tmp_path, size):
    env = dict(os.environ, QT_QPA_PLATFORM=screen(tmp_path, *size), HOME=str(tmp_path))
    done = subprocess.run([sys.executable, os.path.join(HERE, "presentation_probe.py")], env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    steps = json.loads(done.stdout.strip().splitlines()[-1])
    assert len(steps) == 15
    for s in steps:
        assert s["notes"], s                                   # title, do, point and next: all on screen
        assert s["board"] in (None, True), s                   # the pixel's lines: all on screen
        assert s["image"] >= LEAST_IMAGE[size], s
        assert not s["overflow"], s                            # no "»" in the toolbar
        assert s["points"] >= 11, s
