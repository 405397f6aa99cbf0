"""How long one pixel's inspection takes once the kernels are compiled (issue: under 50 ms,
so the GUI can re-inspect while a slider moves). Run: python3 -m rayscope.core.lab.bench_inspect"""
import os
import platform
import statistics
import time

from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.scene.examples import SCENES
from rayscope.core.scene.reader import read_file

SCENES = ("lecture", "refraction", "total_internal_reflection", "mirror", "shadows")


def cpu_name():
    try:
        with open("/proc/cpuinfo") as f:
            return next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        return platform.processor() or "unknown cpu"


def main():
    print(f"machine: {platform.machine()}, {cpu_name()}, {os.cpu_count()} cores, python {platform.python_version()}")
    for name in SCENES:
        scene = read_file(SCENES / f"{name}.pov").scene
        n = scene.camera.density
        inspect_pixel(scene, n // 2, n // 2)              # compile or load the kernel
        times, rays = [], []
        for j in range(n // 4, 3 * n // 4, n // 10):          # a grid over the middle of the image
            for i in range(n // 4, 3 * n // 4, n // 10):
                start = time.perf_counter()
                tree = inspect_pixel(scene, i, j)
                times.append(time.perf_counter() - start)
                rays.append(tree["rays"])
        print(f"{name:28s} median {statistics.median(times) * 1e3:6.2f} ms   max {max(times) * 1e3:6.2f} ms"
              f"   ({len(times)} pixels, up to {max(rays)} rays per tree)")


if __name__ == "__main__":
    main()
