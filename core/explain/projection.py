"""Points of the scene onto the image, through the eye onto the canvas (docs/scene-language.md, "The camera and the canvas").

Pixel coordinates are floats: pixel (i, j) covers [i, i+1) x [j, j+1), its centre at (i+0.5, j+0.5).
No Qt here: the overlay and the image view draw what these functions return.
"""
import math


def to_pixel(camera, X):
    """Where the line from the eye E through X crosses the canvas, in pixels; None when X is not
    in front of the eye (on the eye's side of the canvas plane or behind it)."""
    E, s, d = camera.location, camera.screen_size, camera.density
    denom = E[2] - X[2]
    if denom == 0 or (E[2] > 0) != (denom > 0):
        return None
    t = E[2] / denom
    px, py = E[0] + t * (X[0] - E[0]), E[1] + t * (X[1] - E[1])
    return ((px + s / 2) / s * d, (s / 2 - py) / s * d)


def canvas_point(camera, i, j):
    """P(i, j), the centre of pixel (i, j) on the canvas (docs/scene-language.md, "Pixels"; slide 25)."""
    s, d = camera.screen_size, camera.density
    dw = s / d
    return (-s / 2 + (i + 0.5) * dw, s / 2 - (j + 0.5) * dw, 0.0)


def pixel_of_canvas(camera, x, y):
    """The pixel (i, j) under pixel coordinates (x, y), or None outside the image."""
    i, j = math.floor(x), math.floor(y)
    d = camera.density
    return (i, j) if 0 <= i < d and 0 <= j < d else None


def pixel_now(before, camera, pixel, Q=None):
    """After an edit, the pixel to inspect in place of `pixel` (clicked under camera `before`):
    with a pinned surface point Q, the pixel that sees Q from the camera as it is now (slides
    11-14: the eye moves, the point stays); else the same canvas point, which a density change
    moves to another pixel number. None when that falls outside the image."""
    if Q is not None:
        at = to_pixel(camera, Q)
        return pixel_of_canvas(camera, *at) if at is not None else None
    scale = camera.density / before.density
    return pixel_of_canvas(camera, (pixel[0] + 0.5) * scale, (pixel[1] + 0.5) * scale)


def sphere_outline(camera, sphere, n=96):
    """The sphere's silhouette seen from the eye, as a closed list of pixel points
    (the circle where the cone from the eye touches the sphere, projected); [] if the eye is
    inside the sphere or the silhouette does not lie in front of the eye."""
    E, C, r = camera.location, sphere.center, sphere.radius
    D = [C[k] - E[k] for k in range(3)]
    dist2 = sum(c * c for c in D)
    if dist2 <= r * r:
        return []
    dist = math.sqrt(dist2)
    u = [c / dist for c in D]
    centre = [E[k] + D[k] * (1 - r * r / dist2) for k in range(3)]
    rho = r * math.sqrt(dist2 - r * r) / dist
    a = _perpendicular(u)
    b = [u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2], u[0] * a[1] - u[1] * a[0]]
    points = []
    for m in range(n + 1):
        phi = 2 * math.pi * m / n
        X = [centre[k] + rho * (math.cos(phi) * a[k] + math.sin(phi) * b[k]) for k in range(3)]
        p = to_pixel(camera, X)
        if p is None:
            return []
        points.append(p)
    return points


def _perpendicular(u):
    v = (1.0, 0.0, 0.0) if abs(u[0]) < 0.9 else (0.0, 1.0, 0.0)
    dot = sum(u[k] * v[k] for k in range(3))
    w = [v[k] - dot * u[k] for k in range(3)]
    n = math.sqrt(sum(c * c for c in w))
    return [c / n for c in w]
