"""Write the benchmark scenes: scenes/cover_500.pov and scenes/bench_*.pov.

Deterministic (a fixed seed), so running it again gives the same files:
    python3 scenes/make_bench_scenes.py
"""
import math
import random
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere  # noqa: E402
from rayscope.core.scene.writer import write_scene  # noqa: E402

HERE = Path(__file__).resolve().parent
GROUND_R = 1e3
GROUND_C = (0.0, -GROUND_R, -40.0)


def on_ground(x, z, r):
    """The centre height of a sphere of radius r resting on the ground sphere at (x, z)."""
    dx, dz = x - GROUND_C[0], z - GROUND_C[2]
    return GROUND_C[1] + math.sqrt((GROUND_R + r) ** 2 - dx * dx - dz * dz)


def material(rng):
    """Like Ray Tracing in One Weekend's cover: mostly diffuse, some mirrors, a few glass."""
    u = rng.random()
    O = tuple(round(rng.uniform(0.1, 0.95), 3) for _ in range(3))
    if u < 0.7:
        return O, Finish(ka=0.1, kd=0.8, ks=0.3, n=30.0)
    if u < 0.9:
        return O, Finish(ka=0.05, kd=0.2, ks=0.8, n=200.0, kr=0.7)
    return (1.0, 1.0, 1.0), Finish(ka=0.0, kd=0.05, ks=0.9, n=300.0, kt=0.9, eta=1.5)


def cover(n_small=496):
    """496 small spheres, three big ones (diffuse, glass, mirror) and the ground: 500 spheres."""
    rng = random.Random(500)
    big = [Sphere((x, on_ground(x, -20.0, 3.0), -20.0), 3.0, O, f) for x, O, f in (
        (-8.0, (0.6, 0.3, 0.1), Finish(ka=0.1, kd=0.8, ks=0.2, n=20.0)),
        (0.0, (1.0, 1.0, 1.0), Finish(ka=0.0, kd=0.05, ks=0.9, n=300.0, kt=0.9, eta=1.5)),
        (8.0, (0.8, 0.8, 0.8), Finish(ka=0.02, kd=0.1, ks=0.9, n=400.0, kr=0.85)))]
    small = []
    for row in range(40):
        for col in range(20):
            x = -24.0 + col * 2.5 + rng.uniform(-0.7, 0.7)
            z = 15.0 - row * 2.0 + rng.uniform(-0.6, 0.6)
            r = 0.45
            if any(math.dist((x, z), (b.center[0], b.center[2])) < 3.0 + r + 0.3 for b in big):
                continue
            O, f = material(rng)
            small.append(Sphere((x, on_ground(x, z, r), z), r, O, f))
    small = small[:n_small]
    assert len(small) == n_small, len(small)
    ground = Sphere(GROUND_C, GROUND_R, (0.5, 0.5, 0.5), Finish(ka=0.1, kd=0.8))
    return Scene(camera=Camera((0.0, 10.0, 40.0), 24.0, 1000), Ia=(0.3, 0.3, 0.3),
                 lights=(Light((-60.0, 120.0, 80.0), (1.0, 1.0, 1.0)),),
                 spheres=(ground, *big, *small), background=(0.5, 0.7, 1.0))


def cover_wide():
    """Another cover, its own seed: 500 spheres, two lights, and a wide view from low down that
    takes in the horizon and the sky (the ground sphere's far side and the misses above it)."""
    rng = random.Random(2026)
    spheres = []
    while len(spheres) < 499:
        x, z = rng.uniform(-30.0, 30.0), rng.uniform(-45.0, 22.0)
        r = rng.choice((0.4, 0.5, 0.6)) if rng.random() < 0.97 else 2.5
        if any(math.dist((x, z), (s.center[0], s.center[2])) < r + s.radius + 0.15 for s in spheres):
            continue
        O, f = material(rng)
        spheres.append(Sphere((round(x, 4), on_ground(x, z, r), round(z, 4)), r, O, f))
    ground = Sphere(GROUND_C, GROUND_R, (0.45, 0.5, 0.4), Finish(ka=0.1, kd=0.8, ks=0.1, n=10.0))
    return Scene(camera=Camera((0.0, 3.0, 36.0), 40.0, 1000), Ia=(0.25, 0.25, 0.25),
                 lights=(Light((-60.0, 120.0, 80.0), (0.8, 0.8, 0.8)), Light((70.0, 40.0, 30.0), (0.5, 0.45, 0.4))),
                 spheres=(ground, *spheres), background=(0.5, 0.7, 1.0))


def random_spheres(n, seed, density, mirrors):
    """n spheres in the view volume, 1 light: diffuse and Phong, a share of them mirrors."""
    rng = random.Random(seed)
    spheres = []
    while len(spheres) < n:
        r = rng.uniform(2.0, 9.0) * (20.0 / n) ** 0.5
        c = (rng.uniform(-28, 28), rng.uniform(-28, 28), rng.uniform(-60, -5))
        if any(math.dist(c, s.center) < r + s.radius for s in spheres):
            continue
        O = tuple(round(rng.uniform(0.2, 1.0), 3) for _ in range(3))
        kr = 0.6 if rng.random() < mirrors else 0.0
        spheres.append(Sphere(c, round(r, 3), O, Finish(ka=0.1, kd=0.7, ks=0.5, n=50.0, kr=kr)))
    return Scene(camera=Camera((0.0, 0.0, 80.0), 60.0, density), Ia=(0.2, 0.2, 0.2),
                 lights=(Light((-100.0, 125.0, 150.0), (1.0, 1.0, 1.0)),), spheres=tuple(spheres))


SCENES = {
    "cover_500.pov": ("500 spheres on a ground sphere of radius 1e3, after Ray Tracing in One Weekend's cover",
                      cover),
    "cover_wide.pov": ("500 spheres on a ground sphere, two lights, a wide view with horizon and sky",
                       cover_wide),
    "bench_20.pov": ("20 spheres, 1 light, shadows (diffuse and Phong only)",
                     lambda: random_spheres(20, 20, 1000, 0.0)),
    "bench_100.pov": ("100 spheres, 1 light, shadows, one in five a mirror",
                      lambda: random_spheres(100, 100, 2000, 0.2)),
}


def main():
    for name, (title, make) in SCENES.items():
        text = f"// {title}.\n// Written by scenes/make_bench_scenes.py; edit that, not this.\n" + write_scene(make())
        (HERE / name).write_text(text)
        print(name, len(make().spheres), "spheres")


if __name__ == "__main__":
    main()
