"""Big work announced and stoppable (core/render/long_work.py), and the memory checks
(core/render/limits.py): the window's counts what it holds, Windows asks GlobalMemoryStatusEx."""
import ctypes

import numpy as np
import pytest

from rayscope.core.commands import main
from rayscope.core.errors import RayscopeError
from rayscope.core.render import limits, long_work
from rayscope.core.render import renderer as R
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.reader import read_scene

SCENE = read_scene(LECTURE_TEXT).scene.with_density(40)


def test_the_estimate_is_measured_and_scales_with_the_samples():
    small = long_work.estimate(SCENE, 1)
    assert 0 < small.seconds < 5 and not small.long
    big = long_work.estimate(SCENE.with_density(16384), 16)
    assert big.long and big.seconds > 1000 * small.seconds
    assert big.sentence().startswith("16384 x 16384 pixels, 16 x 16 samples each: about ")
    assert "2.2 GiB of memory" in big.sentence()         # 16384² x 9 bytes


def test_a_banded_render_is_the_render_bit_for_bit_with_progress_to_the_end():
    seen = []
    result = long_work.render(SCENE, 2, progress=lambda f, s, left: seen.append(f), bands=7)
    assert np.array_equal(result.image, R.render(SCENE, 2).image)
    assert len(seen) == 7 and seen == sorted(seen) and seen[-1] == 1.0


def test_a_cancel_stops_the_render_between_rows():
    cancel = long_work.Cancel()
    cancel.set()
    assert long_work.render(SCENE, 1, cancel=cancel) is None
    cancel, seen = long_work.Cancel(), []
    assert long_work.render(SCENE, 1, progress=lambda *a: seen.append(a) or cancel.set(), cancel=cancel) is None
    assert len(seen) == 1                     # set after the first band: no second one


def test_a_long_render_says_its_estimate_first_then_a_progress_line(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(long_work, "LONG_SECONDS", 0.0)
    out = tmp_path / "x.png"
    assert main(["render", "--default", "--density", "40", "-o", str(out)]) == 0
    lines = capsys.readouterr().err.splitlines()
    assert lines[0].startswith("rayscope: a long render: 40 x 40 pixels: about ") and lines[0].endswith("; Ctrl+C stops it")
    assert lines[-1].startswith("rayscope: render: 100 %, ") and len(lines) >= 3
    assert out.exists()


def test_the_windows_check_counts_more_than_a_commands(monkeypatch):
    d = 16384
    assert limits.window_bytes_per_pixel() == limits.WINDOW_BYTES_PER_PIXEL > limits.BYTES_PER_PIXEL
    assert limits.window_bytes_per_pixel(2, terms=True) > limits.WINDOW_BYTES_PER_PIXEL + 100
    monkeypatch.setattr(limits, "available_memory", lambda: d * d * 12)      # 3 GiB free
    assert limits.check_image_fits(d) == d * d * limits.BYTES_PER_PIXEL       # a command's fits
    with pytest.raises(RayscopeError, match=r"^an image of 16384 x 16384 pixels needs 3.8 GiB, but only 3.0 GiB"):
        limits.check_image_fits(d, limits.window_bytes_per_pixel())


def test_windows_free_memory_comes_from_global_memory_status_ex(monkeypatch):
    class Kernel32:
        def GlobalMemoryStatusEx(self, pointer):
            status = pointer._obj
            assert status.dwLength == ctypes.sizeof(status)
            status.ullAvailPhys = 5 * 2**30
            return 1

    def no_proc(*args, **kwargs):
        raise OSError("no /proc here")
    monkeypatch.setattr(limits.sys, "platform", "win32")
    monkeypatch.setattr(limits, "open", no_proc, raising=False)
    monkeypatch.setattr(ctypes, "windll", type("windll", (), {"kernel32": Kernel32()})(), raising=False)
    assert limits.available_memory() == 5 * 2**30
