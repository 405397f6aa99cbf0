"""The inspector before its kernel is compiled: the kernel's own code run uncompiled, with the
compiled kernel's numbers, bit for bit."""
import json

import numpy as np
import pytest

from rayscope.core.explain import ray_tree
from rayscope.core.render import inspect_now
from rayscope.core.render.kernels import layout as K
from rayscope.core.render.kernels import render as compiled
from rayscope.core.render.pack import pack
from rayscope.core.scene.examples import examples
from rayscope.core.scene.reader import read_file

SCENES = {name: path for _, name, path, _ in examples()}
CASES = ["lecture", "refraction", "total_internal_reflection", "mirror", "shadows", "lights", "stress_far",
         "stress_inside", "stress_nested", "stress_grazing", "bench_20"]


def record(kernel, packed, m, p, aa, i, j, sp, sq):
    n = 4096
    rec, rec_lights = np.zeros((n, K.RAY_W)), np.zeros((n * max(1, packed.lights.shape[0]), K.LREC_W))
    out = kernel(packed, m, p, aa, i, j, sp, sq, rec, rec_lights)
    return out, rec[:out[4]], rec_lights[:out[5]]


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("method, precision", [(K.ROBUST, K.FLOAT64), (K.NAIVE, K.FLOAT32)])
def test_the_uncompiled_kernel_records_what_the_compiled_one_does(name, method, precision):
    scene = read_file(SCENES[name]).scene.with_density(24)
    packed = pack(scene)
    slow = inspect_now.uncompiled().inspect_sample
    assert not hasattr(slow, "signatures")                  # plain Python
    rng = np.random.default_rng(7)
    pixels = [(12, 12), (0, 0), (23, 23)] + [tuple(rng.integers(0, 24, 2)) for _ in range(6)]
    for i, j in pixels:
        for aa, sp, sq in ((1, 0, 0), (3, 2, 1)):
            (fast_out, fast_rec, fast_lrec) = record(compiled.inspect_sample, packed, method, precision, aa, i, j, sp, sq)
            (slow_out, slow_rec, slow_lrec) = record(slow, packed, method, precision, aa, i, j, sp, sq)
            assert tuple(fast_out) == tuple(slow_out), (name, i, j)
            assert np.array_equal(fast_rec, slow_rec, equal_nan=True) and np.array_equal(fast_lrec, slow_lrec, equal_nan=True)


def test_the_json_is_the_same_byte_for_byte(monkeypatch):
    """The compiled kernel's JSON against the uncompiled code's: each path forced, and each seen
    to be the one that ran (were the kernel not cached, the first would be the second's too)."""
    scene = read_file(SCENES["lecture"]).scene
    ran = []
    real = inspect_now.uncompiled()
    monkeypatch.setattr(inspect_now, "uncompiled", lambda name="render": ran.append("uncompiled") or real)
    monkeypatch.setattr(inspect_now, "compiled_ready", lambda: True)
    compiled_json = ray_tree.tree_to_json(ray_tree.inspect_pixel(scene, 118, 96))
    assert ran == [] and compiled.inspect_sample.signatures        # the compiled kernel ran
    monkeypatch.setattr(inspect_now, "compiled_ready", lambda: False)
    uncompiled_json = ray_tree.tree_to_json(ray_tree.inspect_pixel(scene, 118, 96))
    assert ran and set(ran) == {"uncompiled"}                      # and now the uncompiled code
    assert uncompiled_json == compiled_json
    assert json.loads(compiled_json)["rgb8"] == [0, 106, 0]


def test_the_uncompiled_copy_leaves_the_compiled_kernels_alone():
    inspect_now.uncompiled()
    assert hasattr(compiled.inspect_sample, "signatures") and hasattr(compiled.render_rows, "signatures")
    import numba
    assert not numba.config.DISABLE_JIT


def test_without_a_cache_the_uncompiled_code_answers(monkeypatch, tmp_path):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "empty"))
    calls = []
    real = inspect_now.uncompiled()
    monkeypatch.setattr(inspect_now, "uncompiled", lambda: calls.append(1) or real)
    monkeypatch.setattr(inspect_now._compiled, "inspect_sample", type("Unloaded", (), {"signatures": []})())
    tree = ray_tree.inspect_pixel(read_file(SCENES["lecture"]).scene, 118, 96)
    assert calls and json.loads(ray_tree.tree_to_json(tree))["rgb8"] == [0, 106, 0]
