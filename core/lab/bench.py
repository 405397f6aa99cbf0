"""`rayscope bench`: every method's kernel time against its error, on a fixed set of scenes.

Time: the median of REPEATS kernel runs after compilation, on this machine. Error: against
the converged image, float64, robust roots, 8 x 8 antialiasing, max_trace_level 8 and
adc_bailout 0: the RMSE of the 8-bit values (in units of the full scale 1) and the share of
pixels with a channel off by more than one level (1/255). At one sample a pixel the aliasing
error hides the smaller ones, so each method's error against the default render (float64,
robust, 1 sample, the scene's depth and bailout) is given too: the error of the method alone. Writes bench.txt, bench.csv,
targets.csv, crossover.csv and bench.png into the output folder, and POV-Ray's scenes and
images, where it is installed, into its povray/ folder. `--quick` runs every step once on tiny
images of the lecture scene, without POV-Ray: it checks that the bench runs, in seconds.
"""
import csv
import os
import statistics
import time
from dataclasses import replace

import numpy as np

from rayscope.core.lab import machine
from rayscope.core.lab.bench_report import chart, table
from rayscope.core.lab.output import output_folder
from rayscope.core.render.pack import pack
from rayscope.core.render.renderer import options, render, render_part, warm_up
from rayscope.core.scene.examples import SCENES as SCENES_DIR
from rayscope.core.scene.reader import read_file

# (name, file, density of the method sweep): small, so that the default run takes minutes
SWEEP = [("lecture", "lecture.pov", 200), ("bench_20", "bench_20.pov", 200), ("cover_500", "cover_500.pov", 160)]
# (name, file, density, target ms): the issues' numbers, 1 sample per pixel
TARGETS = [("lecture", "lecture.pov", 300, 10), ("lecture", "lecture.pov", 1000, 80),
           ("bench_20", "bench_20.pov", 1000, 60), ("bench_100", "bench_100.pov", 2000, 500),
           ("cover_500", "cover_500.pov", 1000, 400), ("cover_wide", "cover_wide.pov", 1000, 400)]
POVRAY_GOAL = 0.20       # at most this share of POV-Ray's trace time, on every target scene
POVRAY_RUNS = 3          # POV-Ray's time is the median of this many runs, as Rayscope's is a median
REPEATS = 5
# --quick: every step once, on tiny images of one scene, without POV-Ray (the test that every
# command runs): its figures say only that the bench works, nothing of the targets
QUICK = dict(sweep=[("lecture", "lecture.pov", 16)], targets=[("lecture", "lecture.pov", 24, "")],
             repeats=1, crossover=dict(density=24, counts=(1, 24)), povray=False)
FULL = dict(sweep=SWEEP, targets=TARGETS, repeats=REPEATS, crossover={}, povray=True)
NUMPY_DENSITY = 150      # the plain numpy renderer is slow: its ratio is taken at this size
REFERENCE = dict(precision="float64", method="robust", aa=8, step=1, max_level=8, bailout=0.0)


def methods():
    """(group, label, settings): the default (float64, robust, 1 sample, the scene's depth and
    bailout) and one setting changed at a time."""
    base = dict(precision="float64", method="robust", aa=1, step=1, max_level=None, bailout=None)
    out = [("precision", f"{p} {m}", dict(base, precision=p, method=m))
           for p in ("float64", "float32") for m in ("robust", "naive")]
    out += [("antialiasing", f"aa {a}x{a}", dict(base, aa=a)) for a in (2, 4, 8)]
    out += [("progressive", f"pass 1/{s}", dict(base, step=s)) for s in (8, 4, 2)]
    out += [("max_trace_level", f"level {n}", dict(base, max_level=n)) for n in range(1, 9)]
    out += [("adc_bailout", f"bailout {name}", dict(base, bailout=b))
            for name, b in (("0", 0.0), ("1/128", 1 / 128), ("1/64", 1 / 64), ("1/32", 1 / 32), ("1/16", 1 / 16))]
    return out


def load(file, density):
    return read_file(SCENES_DIR / file).scene.with_density(density)


def with_settings(scene, st):
    level = scene.max_trace_level if st["max_level"] is None else st["max_level"]
    bailout = scene.adc_bailout if st["bailout"] is None else st["bailout"]
    return replace(scene, max_trace_level=level, adc_bailout=bailout)


def timed(scene, st, repeats=REPEATS):
    """(median kernel seconds, image, fastest run's seconds) of `repeats` runs after one untimed run."""
    packed = pack(with_settings(scene, st))
    d = packed.density
    image = np.zeros((d, d, 3), np.uint8)
    times = []
    for n in range(repeats + 1):
        start = time.perf_counter()
        render_part(packed, image, 0, d, st["step"], st["aa"], st["method"], st["precision"])
        if n:
            times.append(time.perf_counter() - start)
    return statistics.median(times), image, min(times)


def ray_kinds(scene, repeats=REPEATS):
    """Kernel ms and rays of each kind: primary (the scene without lights and at depth 1), secondary
    (without lights, at its depth: what that adds) and shadow rays with the lighting they serve
    (the whole scene: what the lights add). Secondary rays do not depend on the lights, so the
    three differences add up to the whole render. The three scenes are rendered in turn and each
    is timed by its fastest run: this machine's speed drifts between seconds, and a difference of
    medians taken one scene after the other could come out below zero."""
    base = dict(REFERENCE, aa=1, max_level=None, bailout=None)
    dark = replace(scene, lights=())
    whole, primary, unlit = fastest_in_turn((scene, replace(dark, max_trace_level=1), dark), base, repeats)
    if unlit[1] == primary[1]:          # no ray spawned: the two are the same work, and their
        primary = unlit = min(primary, unlit)   # difference only the machine's noise (it printed -0.1 ms)
    return dict(primary_ms=primary[0] * 1e3, primary_rays=primary[1],
                secondary_ms=(unlit[0] - primary[0]) * 1e3, secondary_rays=unlit[1] - primary[1],
                shadow_ms=(whole[0] - unlit[0]) * 1e3, shadow_rays=whole[1] - unlit[1])


def fastest_in_turn(scenes, st, repeats):
    """[(fastest kernel seconds, rays cast)] of each scene, rendered in turn `repeats` times after one untimed round."""
    packed = [pack(with_settings(scene, st)) for scene in scenes]
    images = [np.zeros((p.density, p.density, 3), np.uint8) for p in packed]
    best, rays = [float("inf")] * len(scenes), [0] * len(scenes)
    for n in range(repeats + 1):
        for k, (p, image) in enumerate(zip(packed, images)):
            start = time.perf_counter()
            rays[k] = render_part(p, image, 0, p.density)
            if n:
                best[k] = min(best[k], time.perf_counter() - start)
    return list(zip(best, rays))


def errors(image, reference):
    diff = image.astype(np.int64) - reference.astype(np.int64)
    rmse = float(np.sqrt(np.mean((diff / 255.0) ** 2)))
    return rmse, float(np.mean(np.abs(diff).max(axis=2) > 1))


SCENE_GROUPS = ("precision", "antialiasing", "progressive", "max_trace_level")


def scene_sweep(scene, density=64, cancelled=lambda: False):
    """The window's speed-against-accuracy chart for the scene being edited: each method of
    SCENE_GROUPS timed once at a small density, and its error against the float64 robust
    reference (8x8 samples, depth 8). Rows as sweep()'s; [] when cancelled."""
    scene = scene.with_density(density)
    _, reference, _ = timed(scene, REFERENCE, 1)
    rows, default = [], None
    for group, label, st in methods():
        if group not in SCENE_GROUPS:
            continue
        if cancelled():
            return []
        seconds, image, _ = timed(scene, st, 1)
        default = image if default is None else default       # the first method is the default
        rmse, off = errors(image, reference)
        own, own_off = errors(image, default)
        rows.append(dict(group=group, method=label, ms=seconds * 1e3, rmse=rmse, share_off=off,
                         rmse_vs_default=own, share_off_vs_default=own_off, settings=st))
    return rows


def sweep(log, scenes=SWEEP, repeats=REPEATS):
    rows = []
    for name, file, density in scenes:
        scene = load(file, density)
        _, reference, _ = timed(scene, REFERENCE, 1)
        default = None
        for group, label, st in methods():
            seconds, image, best = timed(scene, st, repeats)
            default = image if default is None else default       # the first method is the default
            rmse, off = errors(image, reference)
            own, own_off = errors(image, default)
            rows.append(dict(scene=name, density=density, group=group, method=label, ms=seconds * 1e3,
                             min_ms=best * 1e3, rmse=rmse, share_off=off, rmse_vs_default=own, share_off_vs_default=own_off))
            log(f"  {name:10s} {label:16s} {seconds * 1e3:9.2f} ms  rmse {rmse:.2e}  off {off:6.2%}"
                f"  against the default: rmse {own:.2e} off {own_off:6.2%}")
    return rows


def targets(out_dir, log, goals=TARGETS, repeats=REPEATS, povray=True):
    """One row per goal: float64 and float32 kernel times, the ray kinds, numpy's and (where
    `povray` and the povray command is installed) POV-Ray's time."""
    from rayscope.core.render.numpy_renderer import render_numpy
    from rayscope.core.scene.povray import export, povray_path, run_povray
    rows, numpy_s = [], {}
    povray = povray and povray_path() is not None
    for name, file, density, goal in goals:
        scene = load(file, density)
        t64, img64, best64 = timed(scene, dict(REFERENCE, aa=1, max_level=None, bailout=None), repeats)
        t32, img32, best32 = timed(scene, dict(REFERENCE, aa=1, precision="float32", max_level=None, bailout=None),
                                   repeats)
        rmse32, off32 = errors(img32, img64)
        row = dict(scene=name, density=density, target_ms=goal, float64_ms=t64 * 1e3, float32_ms=t32 * 1e3,
                   float64_min_ms=best64 * 1e3, float32_min_ms=best32 * 1e3,
                   float32_rmse=rmse32, float32_share_off=off32, povray_s="", povray_ratio="",
                   numpy_s="", numpy_ratio="")
        if povray:
            os.makedirs(os.path.join(out_dir, "povray"), exist_ok=True)
            pov = os.path.join(out_dir, "povray", f"{name}_{density}.pov")
            export(scene, pov)
            runs = [run_povray(pov, pov[:-4] + "_povray.png", density) for _ in range(POVRAY_RUNS)]
            pov_s = statistics.median(runs) if None not in runs else None
            if pov_s:
                row.update(povray_s=pov_s, povray_ratio=t64 / pov_s)
        row.update(ray_kinds(scene, repeats))
        if name not in numpy_s:          # once per scene, at a small size: numpy is slow
            start = time.perf_counter()
            small = min(density, NUMPY_DENSITY)
            render_numpy(scene.with_density(small))
            numpy_s[name] = (time.perf_counter() - start) / small ** 2
        scaled = numpy_s[name] * density ** 2     # numpy's time is per pixel
        row.update(numpy_s=scaled, numpy_ratio=t64 / scaled)
        rows.append(row)
        pov = f"POV-Ray {row['povray_s']:.3f} s, ratio {row['povray_ratio']:.3f} (goal {POVRAY_GOAL})" \
            if row["povray_s"] else "no POV-Ray"
        npy = f"numpy ratio {row['numpy_ratio']:.4f}"
        log(f"  {name:10s} {density:5d}  float64 {t64 * 1e3:8.1f} ms (min {best64 * 1e3:.1f}{f'; target {goal} ms' if goal != '' else ''})  float32 {t32 * 1e3:8.1f} ms"
            f"  (rmse {rmse32:.1e})  {pov}  {npy}")
        log(f"  {'':10s} {'':5s}  primary {row['primary_ms']:.1f} ms ({row['primary_rays'] / 1e6:.2f} M rays), "
            f"secondary {row['secondary_ms']:.1f} ms ({row['secondary_rays'] / 1e6:.2f} M), "
            f"shadow and lighting {row['shadow_ms']:.1f} ms ({row['shadow_rays'] / 1e6:.2f} M)")
    return rows


def random_scene(n, density, seed=1):
    """n spheres of random size and finish (a fifth mirrors, a tenth glass) in view, 1 light."""
    from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere
    rng = np.random.default_rng(seed)
    spheres = []
    for _ in range(n):
        u = rng.random()
        finish = Finish(kd=0.7, ks=0.5, kr=0.6 if u < 0.2 else 0.0, kt=0.8 if u > 0.9 else 0.0, eta=1.5)
        spheres.append(Sphere(tuple(rng.uniform((-28, -28, -60), (28, 28, -5))),
                              float(rng.uniform(2, 9) * (20 / max(n, 20)) ** 0.5), tuple(rng.random(3)), finish))
    return Scene(camera=Camera(density=density), Ia=(0.2, 0.2, 0.2),
                 lights=(Light((-100.0, 125.0, 150.0), (1.0, 1.0, 1.0)),), spheres=tuple(spheres))


def crossover(log, density=300, counts=(1, 2, 4, 6, 8, 12, 16, 24, 32, 64), repeats=REPEATS):
    """Kernel time of the plain loop and of the BVH on random scenes of n spheres."""
    rows = []
    for n in counts:
        scene = random_scene(n, density)
        runs = [(render(scene, bvh=False).seconds, render(scene, bvh=True).seconds) for _ in range(repeats + 1)]
        loop = statistics.median(a for a, _ in runs[1:])
        tree = statistics.median(b for _, b in runs[1:])
        rows.append(dict(spheres=n, density=density, loop_ms=loop * 1e3, bvh_ms=tree * 1e3))
        log(f"  {n:4d} spheres  loop {loop * 1e3:7.2f} ms  bvh {tree * 1e3:7.2f} ms")
    return rows


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def run(out_dir, quick=False):
    from rayscope.core.scene.povray import povray_path
    size = QUICK if quick else FULL
    output_folder(out_dir, "the benchmark")

    def log(text):
        print(text, flush=True)

    for m in ("robust", "naive"):
        for p in ("float64", "float32"):
            options(m, p)
            warm_up(m, p)
    if size["povray"] and not povray_path():
        print("rayscope: POV-Ray (the povray command) is not installed: the POV-Ray column is left out "
              "(apt-get install povray adds it)", flush=True)
    before = machine.describe()
    log(f"machine: {before}")
    note = "--quick: tiny images, one run each, no POV-Ray: these figures show that the bench runs, not its speed\n"
    if quick:
        log(note.rstrip())
    log(f"kernel time: median of {size['repeats']} runs after compilation")
    log("reference: float64, robust, 8x8 antialiasing, max_trace_level 8, adc_bailout 0")
    log("method sweep:")
    rows = sweep(log, size["sweep"], size["repeats"])
    log("targets (1 sample per pixel):")
    goals = targets(out_dir, log, size["targets"], size["repeats"], size["povray"])
    log("BVH crossover:")
    cross = crossover(log, repeats=size["repeats"], **size["crossover"])
    write_csv(os.path.join(out_dir, "bench.csv"), rows)
    write_csv(os.path.join(out_dir, "targets.csv"), goals)
    write_csv(os.path.join(out_dir, "crossover.csv"), cross)
    with open(os.path.join(out_dir, "bench.txt"), "w") as f:
        f.write(f"Machine: {before}\n  load average when done: {machine.load()}\n\n" + (note + "\n" if quick else ""))
        f.write(table(rows, goals, cross, POVRAY_RUNS))
    chart(rows, os.path.join(out_dir, "bench.png"))
    print(f"wrote {out_dir}/bench.txt, bench.csv, targets.csv, crossover.csv, bench.png")
