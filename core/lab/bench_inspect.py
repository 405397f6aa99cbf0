"""How long one pixel's inspection takes once its kernel is compiled: the window inspects the
clicked pixel again at every slider move, so it should stay well under 50 ms.

Run: python -m rayscope.core.lab.bench_inspect
"""
import statistics
import time

from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.lab import machine
from rayscope.core.scene.examples import SCENES
from rayscope.core.scene.reader import read_file

NAMES = ("lecture", "refraction", "total_internal_reflection", "mirror", "shadows")


def measure(name, density=None):
    """(median seconds, slowest seconds, pixels, most rays in one tree) of the inspections of a
    grid of pixels over the middle of the bundled scene `name` (at `density`, when given)."""
    scene = read_file(SCENES / f"{name}.pov").scene
    if density is not None:
        scene = scene.with_density(density)
    n = scene.camera.density
    inspect_pixel(scene, n // 2, n // 2)              # compile or load the kernel
    step = max(1, n // 10)
    times, rays = [], []
    for j in range(n // 4, 3 * n // 4, step):
        for i in range(n // 4, 3 * n // 4, step):
            start = time.perf_counter()
            tree = inspect_pixel(scene, i, j)
            times.append(time.perf_counter() - start)
            rays.append(tree.rays)
    return statistics.median(times), max(times), len(times), max(rays)


def main(names=NAMES):
    print(f"machine: {machine.describe()}")
    for name in names:
        median, slowest, pixels, rays = measure(name)
        print(f"{name:28s} median {median * 1e3:6.2f} ms   max {slowest * 1e3:6.2f} ms"
              f"   ({pixels} pixels, up to {rays} rays per tree)")


if __name__ == "__main__":
    main()
