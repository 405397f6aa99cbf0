"""The benchmark: every method measured, errors against the reference, the Pareto front, the files."""
import csv
import os

import numpy as np
import pytest

from rayscope.core.lab import bench
from rayscope.core.scene import povray
from rayscope.core.lab.bench_report import pareto


def test_pareto_front_keeps_only_unbeaten_points():
    pts = [dict(ms=1, rmse=0.5), dict(ms=2, rmse=0.6), dict(ms=3, rmse=0.1), dict(ms=4, rmse=0.1),
           dict(ms=0.5, rmse=0.9)]
    assert [(p["ms"], p["rmse"]) for p in pareto(pts)] == [(0.5, 0.9), (1, 0.5), (3, 0.1)]


def test_errors_rmse_and_share_off():
    a = np.zeros((2, 2, 3), np.uint8)
    b = a.copy()
    b[0, 0, 1] = 2                      # more than one level off
    b[1, 1, 0] = 1                      # one level: within 1/255
    rmse, off = bench.errors(b, a)
    assert off == 0.25
    assert np.isclose(rmse, np.sqrt((4 + 1) / 12) / 255)


def test_methods_cover_every_setting():
    labels = [label for _, label, _ in bench.methods()]
    assert labels[0] == "float64 robust"        # the default comes first
    for label in ("float32 naive", "aa 8x8", "pass 1/8", "level 1", "level 8", "bailout 0", "bailout 1/16"):
        assert label in labels


def test_run_writes_table_csv_and_chart(tmp_path, monkeypatch):
    def no_povray(*args):
        raise AssertionError("--quick ran POV-Ray")
    monkeypatch.setattr(povray, "povray_path", lambda: "/usr/bin/povray")    # as if installed
    monkeypatch.setattr(povray, "run_povray", no_povray)
    bench.run(str(tmp_path), quick=True)
    assert not (tmp_path / "povray").exists()
    with open(tmp_path / "bench.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(bench.QUICK["sweep"]) * len(bench.methods())
    assert all(float(r["ms"]) > 0 and float(r["rmse"]) >= 0 for r in rows)
    text = (tmp_path / "bench.txt").read_text()
    assert "float64 robust" in text and "Targets" in text and "BVH crossover" in text
    assert (tmp_path / "bench.png").stat().st_size > 10_000
    with open(tmp_path / "targets.csv") as f:
        target = next(csv.DictReader(f))
    assert float(target["numpy_ratio"]) > 0 and target["povray_s"] == ""
    assert float(target["float64_min_ms"]) <= float(target["float64_ms"])
    assert int(target["primary_rays"]) == int(target["density"]) ** 2 and int(target["shadow_rays"]) > 0
    assert "by ray kind" in text
    machine_line = text.splitlines()[0]       # the figures name the machine and its load
    assert machine_line.startswith("Machine: ") and f"{os.cpu_count()} CPUs" in machine_line
    assert "load average" in machine_line and "load average when done" in text
    assert "--quick: tiny images" in text


def test_quick_is_tiny_and_the_full_run_is_not():
    sizes = [d for _, _, d in bench.QUICK["sweep"]] + [d for _, _, d, _ in bench.QUICK["targets"]]
    assert max(sizes) <= 32 and bench.QUICK["crossover"]["density"] <= 32 and bench.QUICK["repeats"] == 1
    assert not bench.QUICK["povray"] and bench.FULL["povray"]
    assert min(d for _, _, d, _ in bench.FULL["targets"]) >= 300


@pytest.mark.parametrize("out, reason", [
    ("afile", "a file has that name, not a folder"),
    ("afile/bench", "afile is a file, not a folder"),
    ("/proc/nope", "a folder cannot be made there"),
])
def test_an_output_that_cannot_be_made_is_one_line_before_any_work(tmp_path, monkeypatch, out, reason):
    from rayscope.core.errors import RayscopeError
    from rayscope.core.lab import accuracy_charts
    monkeypatch.chdir(tmp_path)
    (tmp_path / "afile").write_text("a file")
    monkeypatch.setattr(bench, "warm_up", lambda *a: pytest.fail("work began before the folder was checked"))
    monkeypatch.setattr(accuracy_charts, "CHARTS", ())
    for run, what in ((bench.run, "the benchmark"), (accuracy_charts.run, "the accuracy charts")):
        with pytest.raises(RayscopeError) as info:
            run(out, quick=True)
        message = str(info.value)
        assert message.startswith(f"{out}: cannot write {what}: ") and message.endswith(reason)
        assert "\n" not in message
    assert (tmp_path / "afile").read_text() == "a file"


def test_the_cli_prints_one_line_and_exits_2_for_an_output_it_cannot_make(tmp_path):
    import subprocess
    import sys
    (tmp_path / "afile").write_text("")
    for args in (["accuracy", "afile/acc", "--quick"], ["bench", "--out", "afile", "--quick"],
                 ["bench", "--out", "/proc/nope", "--quick"]):
        done = subprocess.run([sys.executable, "-m", "rayscope.core.commands", *args], cwd=tmp_path,
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 2, (args, done.stderr)
        assert done.stderr.startswith("rayscope: ") and done.stderr.count("\n") == 1, done.stderr


def test_the_lab_has_no_import_circle():
    import grimp
    graph = grimp.build_graph("rayscope")
    lab = sorted(m for m in graph.modules if m.startswith("rayscope.core.lab."))
    for a in lab:
        for b in lab:
            if a < b and graph.find_shortest_chain(a, b) and graph.find_shortest_chain(b, a):
                pytest.fail(f"{a} and {b} import each other")


def test_numpy_reference_renders_our_image():
    from rayscope.core.render.numpy_renderer import render_numpy
    from rayscope.core.render.renderer import render
    for seed in (1, 2):
        scene = bench.random_scene(10, 24, seed)
        diff = np.abs(render_numpy(scene).astype(int) - render(scene).image.astype(int)).max(axis=2)
        assert diff.max() <= 1 and np.mean(diff > 0) < 0.01


def test_ray_kinds_give_no_time_to_secondary_rays_where_none_is_cast():
    from dataclasses import replace
    scene = bench.random_scene(6, 24, 3)
    scene = replace(scene, spheres=tuple(replace(s, finish=replace(s.finish, kr=0.0, kt=0.0)) for s in scene.spheres))
    kinds = bench.ray_kinds(scene, repeats=2)
    assert kinds["secondary_rays"] == 0 and kinds["secondary_ms"] == 0.0
    assert kinds["primary_ms"] > 0 and kinds["primary_rays"] == 24 * 24 and kinds["shadow_rays"] > 0


def test_bench_inspect_times_a_grid_of_pixels_of_each_scene(capsys):
    from rayscope.core.lab import bench_inspect
    median, slowest, pixels, rays = bench_inspect.measure("refraction", density=20)
    assert pixels == 25 and 0 < median <= slowest and rays >= 2          # a refracting sphere: more than one ray
    bench_inspect.main(["lecture"])
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("machine: ") and lines[1].startswith("lecture ") and "rays per tree" in lines[1]


def test_the_charts_labels_cover_no_other_nor_leave_their_axes():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from rayscope.core.lab.bench_report import place_labels
    fig, ax = plt.subplots(figsize=(5, 4))
    points = [((0.05 + 0.002 * k, 0.016), f"method number {k}") for k in range(12)] + \
             [((0.03, 0.1), "pass 1/8"), ((0.031, 0.09), "pass 1/4"), ((5.0, 1e-5), "aa 8x8")]
    ax.scatter([p[0] for p, _ in points], [p[1] for p, _ in points])
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.legend(["points"], loc="best")
    fig.tight_layout()
    place_labels(ax, points)
    renderer = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in ax.texts]
    inside = ax.get_window_extent(renderer)
    assert len(boxes) >= 5                                   # the crowded row keeps some, the lone points all
    assert {"pass 1/8", "pass 1/4", "aa 8x8"} <= {t.get_text() for t in ax.texts}
    for k, a in enumerate(boxes):
        assert inside.x0 <= a.x0 and a.x1 <= inside.x1 and inside.y0 <= a.y0 and a.y1 <= inside.y1
        assert not any(a.overlaps(b) for b in boxes[k + 1:])
    plt.close(fig)
