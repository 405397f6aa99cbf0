"""`rayscope bench --scale`: how reading, building, tracing and memory grow with the sphere count.

For 1,000, 10,000 and 100,000 clustered spheres over a ground sphere (two lights, a fifth of
the spheres mirrors) at 1000 x 1000: the scene file's reading, the BVH's build, the kernel,
`rayscope render` whole and its peak memory, each in a fresh process, and where POV-Ray is
installed, `povray` on the exported file: its whole time, its own trace time and its peak memory.
"""
import os
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

COUNTS = (1_000, 10_000, 100_000)
DENSITY = 1000
GROUND_R = 1e4


def scene_text(n, seed=1):
    """n spheres in clusters over a ground sphere, two lights, a fifth of them mirrors: the
    scene language as `rayscope` writes it (every number as repr gives it)."""
    rng = np.random.default_rng(seed)
    clusters = rng.uniform((-40, 2, -110), (40, 22, -10), (max(n // 500, 4), 3))
    size = 0.9 * (10_000 / n) ** (1 / 3)
    centers = clusters[rng.integers(0, len(clusters), n)] + rng.normal(0, 6, (n, 3)) * (1, 0.5, 1)
    centers[:, 1] = np.maximum(centers[:, 1], size)
    radii = size * rng.uniform(0.4, 1.0, n)
    colors = np.round(rng.uniform(0.1, 0.95, (n, 3)), 3)
    mirror = rng.random(n) < 0.2
    lines = ["camera { location <0, 30, 80>  screen_size 60  density %d }" % DENSITY,
             "light_ambient { rgb <0.2, 0.2, 0.2> }",
             "background { rgb <0.5, 0.7, 1> }",
             "light_source { <-100, 125, 150>, rgb <0.8, 0.8, 0.8> }",
             "light_source { <120, 200, 40>, rgb <0.5, 0.5, 0.5> }",
             f"sphere {{ <0, {-GROUND_R!r}, -60>, {GROUND_R!r}",
             "  color { rgb <0.5, 0.5, 0.5> }",
             "  finish { ambient 0.1 diffuse 0.8 specular 0 phong_size 40 transparent 0 index 1 reflection 0 }",
             "}"]
    for (x, y, z), r, (cr, cg, cb), m in zip(centers.tolist(), radii.tolist(), colors.tolist(), mirror.tolist()):
        lines.append(f"sphere {{ <{x!r}, {y!r}, {z!r}>, {r!r}")
        lines.append(f"  color {{ rgb <{cr!r}, {cg!r}, {cb!r}> }}")
        lines.append("  finish { ambient 0.05 diffuse 0.2 specular 0.8 phong_size 200 transparent 0 index 1 reflection 0.7 }"
                     if m else "  finish { ambient 0.1 diffuse 0.7 specular 0.3 phong_size 30 transparent 0 index 1 reflection 0 }")
        lines.append("}")
    return "\n".join(lines) + "\n"


def _child(path):
    """Run in a fresh process: read, build, kernel, in turn; print the figures."""
    from rayscope.core.render.bvh import build
    from rayscope.core.render.kernels.layout import CX, RADIUS
    from rayscope.core.render.pack import pack
    from rayscope.core.render.renderer import render_part, warm_up
    from rayscope.core.scene.fast_reader import read_fast
    from rayscope.core.scene.lexer import Source
    from rayscope.core.scene.reader import read_file
    warm_up()                                  # compiled (or loaded) before any clock starts
    build(np.zeros((1, 3)), np.ones(1))
    read_fast(Source("sphere { <0, 0, 0>, 1 }"))
    start = time.perf_counter()
    scene = read_file(path).scene
    read_s = time.perf_counter() - start
    start = time.perf_counter()
    packed = pack(scene)
    pack_s = time.perf_counter() - start
    start = time.perf_counter()
    build(packed.spheres[:, CX:CX + 3], packed.spheres[:, RADIUS])
    build_s = time.perf_counter() - start
    image = np.zeros((packed.density, packed.density, 3), np.uint8)
    start = time.perf_counter()
    render_part(packed, image, 0, packed.density)
    kernel_s = time.perf_counter() - start
    print(read_s, pack_s, build_s, kernel_s)


def peak_mb_of_children():
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024


def timed_run(cmd):
    """(wall seconds, peak MB, stdout) of a command, its peak measured by /usr/bin/time."""
    start = time.perf_counter()
    done = subprocess.run(["/usr/bin/time", "-f", "%M", *cmd], capture_output=True, text=True)
    wall = time.perf_counter() - start
    if done.returncode:
        raise RuntimeError(f"{' '.join(cmd)} failed: {done.stderr.strip().splitlines()[-1:]}")
    return wall, int(done.stderr.strip().splitlines()[-1]) / 1024, done.stdout


def run(counts=COUNTS, log=print):
    from rayscope.core.scene.povray import TRACE_TIME, povray_path
    python = sys.executable
    povray = povray_path() if os.path.exists("/usr/bin/time") else None
    head = "| spheres | read | build | kernel | rayscope render | its peak memory |"
    head += " POV-Ray whole | POV-Ray trace | POV-Ray memory |" if povray else ""
    log(head)
    log("|" + "---|" * (head.count("|") - 1))
    rows = []
    with tempfile.TemporaryDirectory(prefix="rayscope-scale-") as folder:
        for n in counts:
            path = os.path.join(folder, f"scale_{n}.pov")
            with open(path, "w") as f:
                f.write(scene_text(n))
            done = subprocess.run([python, "-c", f"from rayscope.core.lab.bench_scale import _child; _child({path!r})"],
                                  capture_output=True, text=True, check=True)
            read_s, pack_s, build_s, kernel_s = map(float, done.stdout.split()[-4:])
            png = os.path.join(folder, f"scale_{n}.png")
            wall, peak, _ = timed_run([python, "-m", "rayscope", "render", path, "-o", png])
            row = dict(spheres=n, read_s=read_s, build_s=build_s, kernel_s=kernel_s, render_s=wall, render_mb=peak)
            line = f"| {n:,} | {read_s:.2f} s | {build_s:.3f} s | {kernel_s:.2f} s | {wall:.1f} s | {peak:.0f} MB |"
            if povray:
                pov = os.path.join(folder, f"scale_{n}_pov.pov")
                subprocess.run([python, "-m", "rayscope", "export-pov", path, pov], check=True, capture_output=True)
                cmd = [povray, f"+I{pov}", f"+O{pov[:-4]}.png", f"+W{DENSITY}", f"+H{DENSITY}", "-A", "+WT2",
                       "File_Gamma=1.0", "Display=off", "-V", "-P"]
                start = time.perf_counter()
                done = subprocess.run(["/usr/bin/time", "-f", "%M", *cmd], capture_output=True, text=True)
                pov_wall = time.perf_counter() - start
                match = TRACE_TIME.search(done.stdout + done.stderr)
                pov_mb = int(done.stderr.strip().splitlines()[-1]) / 1024
                row.update(povray_s=pov_wall, povray_trace_s=float(match.group(1)) if match else None, povray_mb=pov_mb)
                line += f" {pov_wall:.1f} s | {row['povray_trace_s'] or float('nan'):.2f} s | {pov_mb:.0f} MB |"
            log(line)
            rows.append(row)
    return rows


def chart(rows, path):
    """Time against spheres, both axes log: Rayscope's read, build, kernel and whole render, and
    POV-Ray's whole run and trace where they were measured."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    n = [row["spheres"] for row in rows]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for key, label, style in (("read_s", "Rayscope: read", "o-"), ("build_s", "Rayscope: BVH build", "s-"),
                              ("kernel_s", "Rayscope: kernel", "^-"), ("render_s", "rayscope render, whole", "D-"),
                              ("povray_s", "POV-Ray, whole", "D--"), ("povray_trace_s", "POV-Ray: trace", "^--")):
        points = [(a, row[key]) for a, row in zip(n, rows) if row.get(key)]
        if points:
            ax.plot(*zip(*points), style, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("spheres")
    ax.set_ylabel("seconds")
    ax.set_title(f"Clustered spheres over a ground sphere, two lights, {DENSITY} x {DENSITY}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(out_dir, counts=COUNTS):
    """`rayscope bench --scale --out DIR`: the table on stdout and in DIR/scale.md, the chart in DIR/scale.png."""
    from rayscope.core.lab import machine
    from rayscope.core.lab.output import output_folder
    output_folder(out_dir, "the benchmark")
    lines = [f"machine: {machine.describe()}"]

    def log(text):
        print(text, flush=True)
        lines.append(text)
    log(f"machine: {lines.pop()[9:]}")
    rows = run(counts, log)
    with open(os.path.join(out_dir, "scale.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    chart(rows, os.path.join(out_dir, "scale.png"))
    print(f"wrote {out_dir}/scale.md, scale.png")
    return rows
