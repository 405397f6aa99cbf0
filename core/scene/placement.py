"""Where a new sphere or light goes: where the user sees it.

A new sphere sits in front of every sphere there is (nearer the eye than their fronts), on the
line from the eye through a point of the canvas window near its middle, clear of every other
sphere, and sized so that it covers about a tenth of the window; a new light sits between the eye
and the canvas, above and to the left of the view's centre, so that it lights what the eye sees.
Geometry of the lecture's camera: the eye E at z > 0, the canvas window of side s in z = 0.
"""
import math

APPARENT = 0.08          # a new sphere's radius, as a share of the canvas window's side
OFFSETS = [(0.0, 0.0)] + [(a * 0.15, b * 0.15) for r in (1, 2) for a in range(-r, r + 1)
                          for b in range(-r, r + 1) if max(abs(a), abs(b)) == r]


def _along(E, P, z):
    """The point at depth z on the line from the eye E through the canvas point P."""
    t = (E[2] - z) / (E[2] - P[2])
    return tuple(E[k] + t * (P[k] - E[k]) for k in range(3))


def _clear(X, r, spheres):
    return all(math.dist(X, s.center) > r + s.radius for s in spheres)


def new_sphere(scene):
    """(centre, radius) of a sphere the eye sees at once."""
    E, s = scene.camera.location, scene.camera.screen_size
    if E[2] <= 0:                                 # no view to place it in: the origin
        return (0.0, 0.0, 0.0), APPARENT * s
    if not scene.spheres:
        z = 0.0
    else:
        # its back just in front of the nearest front, and its apparent size APPARENT·s:
        # z = front + 1.05·r with r = k·(E - z), k = APPARENT·s / E
        front = max(c.center[2] + c.radius for c in scene.spheres)
        k = APPARENT * s / E[2]
        z = min((front + 1.05 * k * E[2]) / (1 + 1.05 * k), 0.5 * E[2])
    r = APPARENT * s * (E[2] - z) / E[2]
    for dx, dy in OFFSETS:
        X = _along(E, (dx * s, dy * s, 0.0), z)
        if _clear(X, r, scene.spheres):
            return X, r
    return _along(E, (0.0, 0.0, 0.0), z), r


def new_light(scene):
    """The position of a light that lights what the eye sees."""
    E, s = scene.camera.location, scene.camera.screen_size
    if E[2] <= 0:
        return (0.0, 100.0, 100.0)
    return _along(E, (-0.4 * s, 0.4 * s, 0.0), E[2] * 0.5)
