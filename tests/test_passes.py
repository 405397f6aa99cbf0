"""The window's passes (core/render/passes.py) with the real kernel: a newer edit stops the pass
in flight through the kernel's stop flag, and while a slider is dragged antialiasing waits for
the drag to settle instead of starting at once."""
import threading
import time

import numba
import numpy as np

from rayscope.core.render import passes
from rayscope.core.render.pack import pack
from rayscope.core.render.passes import Schedule, progressive
from rayscope.core.render.kernels.atomic import fetch_add
from rayscope.core.render.renderer import render, render_part
from rayscope.core.scene.lecture import LECTURE_TEXT
from rayscope.core.scene.reader import read_scene


def lecture(density):
    return pack(read_scene(LECTURE_TEXT).scene.with_density(density))


def test_a_set_stop_flag_leaves_the_rows_not_yet_begun():
    packed = lecture(40)
    out = np.zeros((40, 40, 3), np.uint8)
    assert render_part(packed, out, 0, 40, stop=np.ones(1, np.int64)) == 0
    assert not out.any()
    assert render_part(packed, out, 0, 40, stop=np.zeros(1, np.int64)) > 0
    assert np.array_equal(out, render(read_scene(LECTURE_TEXT).scene.with_density(40)).image)


def test_a_stop_set_by_another_thread_ends_a_long_pass_early():
    packed = lecture(700)
    out = np.zeros((700, 700, 3), np.uint8)
    rays_per_row = np.zeros(700, np.int64)
    stop = np.zeros(1, np.int64)

    def stop_once_begun():                                   # set while the kernel is in its rows
        give_up = time.monotonic() + 60                      # (a kernel that fails must not hang the test)
        while not rays_per_row.any() and time.monotonic() < give_up:
            time.sleep(0.0002)
        stop[0] = 1

    watcher = threading.Thread(target=stop_once_begun)
    watcher.start()
    render_part(packed, out, 0, 700, aa=3, rays_per_row=rays_per_row, stop=stop)   # some 0.5 s unstopped
    watcher.join()
    rows_done = int((rays_per_row > 0).sum())
    assert 0 < rows_done < 350                               # (the whole pass would be 700)
    assert out.any(axis=(1, 2)).sum() <= rows_done


@numba.njit(parallel=True)
def share_out(n, takers, seen):
    """What render_rows does with its rows: each taker takes the next number until none is left."""
    taken = np.zeros(1, np.int64)
    for _ in numba.prange(takers):
        while True:
            k = fetch_add(taken)
            if k >= n:
                break
            seen[k] += 1


def test_rows_shared_out_as_the_threads_go_are_each_taken_once():
    for takers in (1, 2, 5):
        seen = np.zeros(20000, np.int64)
        share_out(len(seen), takers, seen)
        assert (seen == 1).all()


def test_the_image_is_the_same_whatever_the_number_of_threads():
    packed = lecture(60)
    one = np.zeros((60, 60, 3), np.uint8)
    numba.set_num_threads(1)
    try:
        rays = render_part(packed, one, 0, 60)
    finally:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    many = np.zeros_like(one)
    assert render_part(packed, many, 0, 60) == rays
    assert one.any() and np.array_equal(one, many)


def kernel_band(packed, out, j0, j1, step, aa, rays_per_row, stop):
    return render_part(packed, out, j0, j1, step, aa, rays_per_row=rays_per_row, stop=stop)


def fast_schedule():
    schedule = Schedule()
    schedule.sample_seconds = 1e-9        # a fast scene: full resolution at once, then 2x2 and 3x3
    return schedule


def test_while_dragging_antialiasing_waits_for_the_drag_to_settle():
    packed = lecture(24)
    waited = []

    def next_edit_comes(seconds):
        waited.append(seconds)
        return True
    shown = list(progressive(packed, fast_schedule(), kernel_band, 1, lambda: False, interrupted=True,
                             settle=next_edit_comes))
    assert [(info.step, info.aa) for _, info in shown] == [(1, 1)]
    assert waited == [passes.SETTLE_SECONDS]

    settled = list(progressive(packed, fast_schedule(), kernel_band, 2, lambda: False, interrupted=True,
                               settle=lambda seconds: False))
    assert [(info.step, info.aa) for _, info in settled] == [(1, 1), (1, 2), (1, 3)]
    assert settled[-1][1].final


def test_a_single_edit_does_not_wait_before_antialiasing():
    waited = []
    shown = list(progressive(lecture(24), fast_schedule(), kernel_band, 1, lambda: False,
                             settle=lambda seconds: waited.append(seconds)))
    assert waited == [] and shown[-1][1].aa == 3


def test_a_drag_on_shading_is_recorded_once_then_shaded_without_mosaics():
    import dataclasses
    from rayscope.core.render.passes import from_records
    from rayscope.core.render.relight import Relight
    from rayscope.core.render.renderer import REFERENCE
    from rayscope.core.render.retrace import Retrace
    scene = read_scene(LECTURE_TEXT).scene.with_density(24)
    finish = scene.spheres[0].finish
    relight = Relight()

    def drag(generation, n):
        edited = dataclasses.replace(scene, spheres=(dataclasses.replace(scene.spheres[0],
                                                                          finish=dataclasses.replace(finish, n=n)),))
        packed = pack(edited)
        shown = list(progressive(packed, fast_schedule(), kernel_band, generation, lambda: False, interrupted=True,
                                 settle=lambda seconds: True, full_image=from_records(relight, Retrace(), True, REFERENCE)))
        return shown, render(edited).image
    for generation, n, shaded in ((1, 30.0, False), (2, 40.0, False), (3, 50.0, True), (4, 60.0, True)):
        shown, expected = drag(generation, n)
        (image, info), = shown                                 # the full image only: no mosaic first
        assert (info.step, info.aa, info.shaded) == (1, 1, shaded)
        assert (info.rays == 0) == shaded                      # the first edit traces, the second records
        assert np.array_equal(image, expected)



def test_a_drag_of_a_sphere_is_recorded_once_then_traced_where_it_moved():
    import dataclasses
    from rayscope.core.render.passes import from_records
    from rayscope.core.render.relight import Relight
    from rayscope.core.render.renderer import REFERENCE
    from rayscope.core.render.retrace import Retrace
    scene = read_scene(LECTURE_TEXT).scene.with_density(24)
    sphere, retrace = dataclasses.replace(scene.spheres[0], radius=8.0), Retrace()    # (a small ball: the most
    full_image = from_records(Relight(), retrace, True, REFERENCE)                     # of the image is kept)

    def drag(generation, x):
        edited = dataclasses.replace(scene, spheres=(dataclasses.replace(sphere, center=(x, *sphere.center[1:])),))
        shown = list(progressive(pack(edited), fast_schedule(), kernel_band, generation, lambda: False,
                                 interrupted=True, settle=lambda seconds: True, full_image=full_image))
        return shown, render(edited).image
    for generation, x, how in ((1, 0.0, None), (2, 1.0, "recorded"), (3, 2.0, "retraced"), (4, 3.0, "retraced")):
        shown, expected = drag(generation, x)
        image, info = shown[0]
        assert (info.step, info.aa) == (1, 1) and info.relight == (how or "")
        assert np.array_equal(image, expected)
        if how == "retraced":
            assert 0 < retrace.traced < 24 * 24           # the pixels the ball left or reached, not all
