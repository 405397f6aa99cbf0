"""A first start: images before the kernels are compiled, from the numpy renderer, which must
agree with the kernels to 1/255; the kernels compiled in other processes; a cold command line."""
import json
import os
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from rayscope.core.render import kernel_cache, numpy_renderer, prepare
from rayscope.core.render.pack import pack
from rayscope.core.render.passes import PREVIEW_PASS_SECONDS, Schedule, progressive
from rayscope.core.render.renderer import render, render_part
from rayscope.core.scene.examples import examples
from rayscope.core.scene.reader import read_file

EXAMPLES = [(name, path) for _, name, path, _ in examples()]


def off_by(a, b):
    return int(np.abs(a.astype(np.int64) - b.astype(np.int64)).max())


@pytest.mark.parametrize("name, path", EXAMPLES, ids=[n for n, _ in EXAMPLES])
def test_the_numpy_preview_agrees_with_the_kernels_to_one_level(name, path):
    scene = read_file(path).scene.with_density(40)
    assert off_by(numpy_renderer.render_numpy(scene), render(scene).image) <= 1


@pytest.mark.parametrize("step", [8, 4, 3, 1])
def test_a_numpy_mosaic_band_fills_the_blocks_the_kernel_fills(step):
    packed = pack(read_file(EXAMPLES[0][1]).scene.with_density(45))
    ours, theirs = np.zeros((45, 45, 3), np.uint8), np.zeros((45, 45, 3), np.uint8)
    for j0, j1 in ((0, 24), (24, 45)):                       # two bands, the second not a multiple
        numpy_renderer.render_part(packed, ours, j0, j1, step)
        render_part(packed, theirs, j0, j1, step)
    assert (ours > 0).any()
    assert off_by(ours, theirs) <= 1


def test_the_preview_plan_always_ends_on_the_full_image():
    """Mosaics finer than 8 x 8 only while they stay short; the full pass always (it stops at a
    newer edit): after a drag, whose passes were slow, the preview must still reach it."""
    schedule = Schedule(preview=True)
    assert schedule.plan(300) == [(8, 1), (4, 1), (2, 1), (1, 1)]      # no antialiasing, ever
    schedule.sample_seconds = PREVIEW_PASS_SECONDS / (300 / 4) ** 2     # the 4 x 4 mosaic just fits
    assert schedule.plan(300) == [(8, 1), (4, 1), (1, 1)]
    schedule.sample_seconds = 1.0                                       # nothing fits
    assert schedule.plan(300) == [(8, 1), (1, 1)]


def test_after_a_slow_mosaic_the_preview_still_renders_the_full_image():
    packed = pack(read_file(EXAMPLES[0][1]).scene.with_density(32))
    schedule = Schedule(preview=True)
    schedule.sample_seconds = 10.0                       # as measured during a drag on busy cores
    shown = list(progressive(packed, schedule, numpy_renderer.render_part, 1, lambda: False))
    assert shown[-1][1].final and shown[-1][1].step == 1


def test_progressive_passes_end_on_the_full_image_and_stop_when_cancelled():
    packed = pack(read_file(EXAMPLES[0][1]).scene.with_density(32))
    shown = list(progressive(packed, Schedule(preview=True), numpy_renderer.render_part, 1, lambda: False))
    image, info = shown[-1]
    assert info.final and info.step == 1 and info.preview and "numpy preview" in info.label
    assert off_by(image, render(read_file(EXAMPLES[0][1]).scene.with_density(32)).image) <= 1
    cancelled = list(progressive(packed, Schedule(preview=True), numpy_renderer.render_part, 2, lambda: True))
    assert len(cancelled) == 0                                # cancelled after the first band


def cold_env(tmp_path):
    """A process environment whose numba cache is empty."""
    env = dict(os.environ, NUMBA_CACHE_DIR=str(tmp_path / "numba"), QT_QPA_PLATFORM="offscreen")
    return env


def test_a_cold_render_comes_from_numpy_and_prepares_the_kernels_in_the_background(tmp_path, monkeypatch):
    out = tmp_path / "lecture.png"
    env = cold_env(tmp_path)
    monkeypatch.setenv("NUMBA_CACHE_DIR", env["NUMBA_CACHE_DIR"])         # (for prepare.lock_file)
    result = subprocess.run([sys.executable, "-m", "rayscope", "render", "--default", "-o", str(out), "--stats",
                             "--density", "64"], env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert "numpy renderer" in result.stderr and "with the numpy renderer" in result.stdout
    assert "compiling: 0 of 7 kernels ready" in result.stderr
    pids = [int(prepare.lock_file(g).read_text()) for g in prepare.GROUPS]
    try:
        for pid in pids:
            os.kill(pid, 0)                                   # the compile is under way
    finally:
        for pid in pids:
            os.kill(pid, 9)
    lecture = read_file(EXAMPLES[0][1]).scene.with_density(64)
    assert off_by(np.asarray(Image.open(out)), render(lecture).image) <= 1


def test_a_cold_render_of_a_large_scene_compiles_instead(tmp_path, monkeypatch):
    from rayscope.core import commands as cli
    from rayscope.core.commands import common
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "empty"))
    scene = read_file(dict(EXAMPLES)["cover_500"]).scene
    args = cli.parser().parse_args(["render", "x.pov", "-o", "x.png"])
    assert not common.numpy_first_run(scene, args)               # numpy would take minutes here
    assert common.numpy_first_run(read_file(EXAMPLES[0][1]).scene, args)
    args = cli.parser().parse_args(["render", "x.pov", "-o", "x.png", "--aa", "2"])
    assert common.numpy_first_run(read_file(EXAMPLES[0][1]).scene, args)      # numpy antialiases too
    args = cli.parser().parse_args(["render", "x.pov", "-o", "x.png", "--method", "naive"])
    assert not common.numpy_first_run(read_file(EXAMPLES[0][1]).scene, args)  # numpy has only float64 robust


@pytest.mark.parametrize("aa", [2, 3])
def test_the_numpy_renderer_antialiases_as_the_kernels_do(aa):
    scene = read_file(EXAMPLES[0][1]).scene.with_density(30)
    assert off_by(numpy_renderer.render_numpy(scene, aa), render(scene, aa).image) <= 1


def test_prepare_compiles_a_kernel_into_the_cache_in_a_child(tmp_path, monkeypatch):
    """The child writes numba's cache, where the parent then finds it (the window's first start)."""
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    assert prepare.missing([prepare.INSPECT]) == [prepare.INSPECT]
    child = prepare.start_once_in_background([prepare.INSPECT], detached=False)
    lock = prepare.lock_file([prepare.INSPECT])
    assert lock.read_text() == str(child.pid)
    deadline = time.time() + 600
    while os.path.exists(f"/proc/{child.pid}") and time.time() < deadline:     # reaped unasked: no zombie
        time.sleep(0.2)
    assert not os.path.exists(f"/proc/{child.pid}") and child.returncode == 0
    assert not lock.exists()                                  # and its lock is gone with it
    assert prepare.missing([prepare.INSPECT]) == []
    assert kernel_cache.is_cached(prepare.INSPECT)
    times = json.loads((tmp_path / "numba" / prepare.COMPILE_TIMES).read_text())
    assert times[prepare.INSPECT] > 0                         # what the compile took here, kept


def test_the_compile_estimate_is_this_machines_last_compile_never_a_fixed_figure(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    assert prepare.last_compile_seconds() is None
    assert prepare.estimate_text() == "its time on this machine not measured yet"
    prepare.record_compile(prepare.GROUPS[0], 41.26)
    prepare.record_compile(prepare.GROUPS[1], 97.04)
    assert prepare.last_compile_seconds() == 97.0            # the two groups compile side by side
    assert prepare.estimate_text() == "about 97 s, as the last compile on this machine took"
    prepare.record_compile(prepare.GROUPS[1], 63.0)          # the last compile, not the first
    assert prepare.estimate_text().startswith("about 63 s")


def test_a_lock_left_by_a_killed_child_is_removed_by_the_next_look(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    gone = subprocess.Popen([sys.executable, "-c", "pass"])
    gone.wait()
    lock = prepare.lock_file([prepare.RENDER])
    lock.parent.mkdir(parents=True)
    lock.write_text(str(gone.pid))
    assert not prepare.compiling([prepare.RENDER]) and not lock.exists()


def test_the_kernels_cache_goes_to_rayscopes_folder_even_when_numba_was_imported_first(tmp_path):
    """numba reads NUMBA_CACHE_DIR when it is imported; a script (or test) that imports it before
    rayscope would otherwise cache the kernels beside their sources, keyed by each file's own time
    stamp, and load a kernel compiled against an older callee in another file."""
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["XDG_CACHE_HOME"] = str(tmp_path)
    code = ("import numba\nimport rayscope.core\nfrom rayscope.core.render import kernel_cache\n"
            "from rayscope.core.render.kernels import render\n"
            "print(render.render_rows._cache._cache_path)\nprint(kernel_cache.cache_dir())")
    result = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    cache_path, folder = result.stdout.split()
    assert cache_path.startswith(folder) and folder.startswith(str(tmp_path))


def test_a_second_start_does_not_compile_what_a_first_one_is_compiling(tmp_path, monkeypatch):
    """A window opened again within the first minute (or a render after it) waits for the first
    start's children instead of compiling the same kernels beside them on the same cores."""
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    child = prepare.start_once_in_background([prepare.INSPECT])
    try:
        assert child is not None and prepare.compiling([prepare.INSPECT])
        assert prepare.start_once_in_background([prepare.INSPECT]) is None
        assert not prepare.compiling([prepare.TERMS])
    finally:
        child.kill()
        child.wait()
    assert not prepare.compiling([prepare.INSPECT])
