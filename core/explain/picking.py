"""What is under a point of the image, and where a drag there moves it (no Qt).

A sphere is picked by the ray through the point: the first it meets. A drag moves the object in
the plane parallel to the canvas through it, so that it stays under the pointer: one image pixel
is (s / d)·(E_z - z) / E_z scene units at depth z (the canvas window of side s in z = 0, seen
from the eye E through d pixels).
"""
import math

from rayscope.core.explain.projection import to_pixel


def _ray(camera, x, y):
    """The eye and the unit direction through image point (x, y) (pixel coordinates)."""
    E, s, d = camera.location, camera.screen_size, camera.density
    P = (-s / 2 + x * s / d, s / 2 - y * s / d, 0.0)
    v = [P[k] - E[k] for k in range(3)]
    n = math.sqrt(sum(c * c for c in v))
    return E, [c / n for c in v]


def sphere_at(scene, x, y):
    """The index of the first sphere seen at image point (x, y), or None. The roots as q and c/q,
    so that neither is a difference of near-equal numbers."""
    E, d = _ray(scene.camera, x, y)
    best = (math.inf, None)
    for k, s in enumerate(scene.spheres):
        f = [E[i] - s.center[i] for i in range(3)]
        b = sum(f[i] * d[i] for i in range(3))
        c = sum(v * v for v in f) - s.radius ** 2
        disc = b * b - c
        if disc < 0:
            continue
        q = -b - math.copysign(math.sqrt(disc), b)
        roots = [t for t in (q, c / q if q else q) if t > 0]
        if roots and min(roots) < best[0]:
            best = (min(roots), k)
    return best[1]


def light_at(scene, x, y, reach):
    """The index of the light whose projection is within `reach` pixels of (x, y), or None."""
    best = (reach, None)
    for k, light in enumerate(scene.lights):
        p = to_pixel(scene.camera, light.P)
        if p is not None and math.dist(p, (x, y)) <= best[0]:
            best = (math.dist(p, (x, y)), k)
    return best[1]


def units_per_pixel(camera, z):
    """Scene units per image pixel in the plane z parallel to the canvas."""
    E, s, d = camera.location, camera.screen_size, camera.density
    return s / d * (E[2] - z) / E[2]


def dragged(camera, start, dx, dy, depth=False):
    """Where a point at `start` goes when dragged by (dx, dy) image pixels: across, in the plane
    parallel to the canvas; with depth, up and down the screen moves it toward and away from the eye."""
    k = units_per_pixel(camera, start[2])
    if depth:
        return (start[0], start[1], start[2] - dy * k)
    return (start[0] + dx * k, start[1] - dy * k, start[2])
