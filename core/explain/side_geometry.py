"""The side view's geometry, as slide 5 draws it: the eye on the left, the canvas upright, depth to
the right. No Qt: the side view (app/widgets/side_view.py) paints what this computes.

The plane drawn holds the eye, the view axis (-z) and the clicked pixel's ray: its horizontal axis
`a` is the depth along -z (so the canvas z = 0 is the vertical line a = E_z), its vertical axis `b`
the direction from the view axis toward the pixel. The spheres the plane cuts are circles; the
lights, the secondary and the shadow rays are projected onto it, and so is a blocker the plane
misses. `frame` is the box to show: the eye, the canvas, every circle and the rays, and the lights
when that leaves the drawing a readable scale (a light farther out is drawn as a marker at the
border). `Framing` maps the plane to the view's pixels and back (a drag moves a sphere under the
pointer).

    g = side_geometry(scene, tree)          # a dict: eye, circles, blockers, lights, canvas, ...
    box, near = frame(g)                    # (lo_a, hi_a, lo_b, hi_b), the lights inside the frame
    f = framing(box, (x, y, width, height), margin)
    f.to_view(a, b) -> (x, y)               # y grows downward, as on screen
"""
import math
from dataclasses import dataclass

from rayscope.core.explain.pixel_tree import LightStatus

FAR_LIGHT = 0.6          # a light farther outside than this many frame spans is a marker at the border


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def plane_axes(d):
    """(a, b): a along the view axis -z, b toward the pixel (perpendicular to it); up when d is the axis."""
    a = (0.0, 0.0, -1.0)
    n = math.hypot(d[0], d[1])
    b = (d[0] / n, d[1] / n, 0.0) if n > 1e-12 else (0.0, 1.0, 0.0)
    return a, b


def plane_normal(axes):
    """The normal a x b of the drawn plane: a point's distance off the plane is along it."""
    u, w = axes
    return (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])


def projector(E, axes):
    """to2(X): the point X in plane coordinates (a, b), the eye E at (0, 0)."""
    u, w = axes

    def to2(X):
        r = [X[k] - E[k] for k in range(3)]
        return (_dot(r, u), _dot(r, w))
    return to2


def from_plane(start, da, db, axes):
    """The point `start` moved by (da, db) in the drawn plane (a drag), in the scene's coordinates."""
    u, w = axes
    return tuple(start[c] + da * u[c] + db * w[c] for c in range(3))


def side_geometry(scene, tree):
    """Everything to draw, in plane coordinates (a, b), the eye at (0, 0): a dict of
      eye        (0, 0)
      circles    [(sphere index, centre, radius of the cut)] of the spheres the plane cuts
      blockers   [(sphere index, centre, radius, offset off the plane)] of blockers the plane misses
      lights     [(light index, position, offset off the plane)]
      canvas     [(a, b) low end, (a, b) high end], or [] when the plane misses the canvas
      segments   [(RayKind, start, end, hit?)] of every ray of the tree
      vectors    [(name, at, direction)]: N, and L_i and R_i of each light, at the primary hit
      shadows    [(light index, at, end, blocked?)]
      quadratic  slide 22 on the primary ray (see `quadratic`)."""
    E, s = scene.camera.location, scene.camera.screen_size
    axes = plane_axes(tree.ray.direction)
    u, w = axes
    n = plane_normal(axes)
    to2 = projector(E, axes)

    def off(X):
        return _dot([X[k] - E[k] for k in range(3)], n)

    circles = []
    for k, sp in enumerate(scene.spheres):
        o = off(sp.center)
        if abs(o) < sp.radius:
            circles.append((k, to2(sp.center), math.sqrt(sp.radius ** 2 - o ** 2)))
    cut = {c[0] for c in circles}
    blockers = {}                       # blockers the plane misses: their outline projected
    for light in (tree.ray.lights if tree.ray.hit else []):
        k = light.blocked_by
        if k is not None and k not in cut and light.blocked_at is not None:
            sp = scene.spheres[k]
            blockers[k] = (k, to2(sp.center), sp.radius, off(sp.center))
    lights = [(i, to2(light.P), off(light.P)) for i, light in enumerate(scene.lights)]
    segments = []
    for ray in tree.ray.walk():
        O = ray.origin
        end = ray.hit.Q if ray.hit else [O[k] + 0.6 * s * ray.direction[k] for k in range(3)]
        segments.append((ray.kind, to2(O), to2(end), ray.hit is not None))
    vectors, shadows = [], []
    hit = tree.ray.hit
    if hit:
        Q = hit.Q
        vectors.append(("N", to2(Q), (_dot(hit.N, u), _dot(hit.N, w))))
        for light in tree.ray.lights:
            i = light.light
            if light.status in (LightStatus.REACHES, LightStatus.BLOCKED, LightStatus.FACES_AWAY):
                vectors.append((f"L{i}", to2(Q), (_dot(light.L, u), _dot(light.L, w))))
            if light.reaches:
                vectors.append((f"R{i}", to2(Q), (_dot(light.R, u), _dot(light.R, w))))
                shadows.append((i, to2(Q), to2(light.P), False))
            elif light.blocked_at is not None:
                shadows.append((i, to2(Q), to2(light.blocked_at), True))
    return {"eye": (0.0, 0.0), "circles": circles, "blockers": list(blockers.values()), "lights": lights,
            "canvas": canvas_line(E, s, w), "segments": segments, "vectors": vectors, "shadows": shadows,
            "quadratic": quadratic(scene, tree.ray, to2)}


def quadratic(scene, ray, to2):
    """Slide 22 on the primary ray: its two roots as points with their t, the discriminant and
    the root taken; for a miss, the sphere it passes nearest and how far from its centre:
    {"roots": [(name, (a, b), t)], "text": ..., and for a miss "miss": (centre, nearest point)}."""
    O, d = ray.origin, ray.direction

    def at(t):
        return to2([O[k] + t * d[k] for k in range(3)])
    hit = ray.hit
    if hit is not None:
        t0, t1 = hit.roots
        why = "the nearer root, in front" if hit.root_taken == "t0" else "t0 <= 0: the ray starts inside"
        return {"roots": [("t0", at(t0), t0), ("t1", at(t1), t1)],
                "text": f"discriminant {hit.discriminant:.4g}: takes {hit.root_taken}, {why}"}
    best = None
    for k, sp in enumerate(scene.spheres):                 # where the ray passes each centre nearest
        f = [O[i] - sp.center[i] for i in range(3)]
        b = _dot(f, d)
        if b > 0:
            continue                                        # the sphere is behind the ray's start
        foot = [O[i] - b * d[i] for i in range(3)]
        gap = math.dist(foot, sp.center)
        if best is None or gap - sp.radius < best[0]:
            best = (gap - sp.radius, k, sp, foot, gap)
    if best is None:
        return {"roots": [], "text": "no sphere in front of the ray: the discriminant is never reached"}
    _, k, sp, foot, gap = best
    return {"roots": [], "miss": (to2(sp.center), to2(foot)),
            "text": f"misses: passes {gap:.4g} from sphere {k}'s centre, more than r = {sp.radius:.4g} "
                    f"(discriminant r² - distance² = {sp.radius ** 2 - gap ** 2:.4g} < 0)"}


def canvas_line(E, s, w):
    """The canvas line in the plane: the points E + (E_z)·(-z) + t·w inside the square, as
    [(a, b) at the low end, (a, b) at the high end], or [] when the plane misses the square."""
    lo, hi = -math.inf, math.inf
    for k in (0, 1):
        if abs(w[k]) < 1e-12:
            if abs(E[k]) > s / 2:
                return []
            continue
        t1, t2 = (-s / 2 - E[k]) / w[k], (s / 2 - E[k]) / w[k]
        lo, hi = max(lo, min(t1, t2)), min(hi, max(t1, t2))
    return [(E[2], lo), (E[2], hi)] if lo <= hi else []


def frame(g):
    """The box to show (lo_a, hi_a, lo_b, hi_b): eye, canvas, circles, rays; and which lights fit."""
    pts = [g["eye"]] + list(g["canvas"])
    pts += [pt for seg in g["segments"] for pt in seg[1:3]] + [sh[2] for sh in g["shadows"] if sh[3]]
    for _, (a, b), r in g["circles"]:
        pts += [(a - r, b - r), (a + r, b + r)]
    for _, (a, b), r, _ in g.get("blockers", []):
        pts += [(a - r, b - r), (a + r, b + r)]
    lo_a, hi_a = min(p[0] for p in pts), max(p[0] for p in pts)
    lo_b, hi_b = min(p[1] for p in pts), max(p[1] for p in pts)
    span = max(hi_a - lo_a, hi_b - lo_b, 1e-9)
    near = [(i, pt) for i, pt, _ in g["lights"]
            if lo_a - FAR_LIGHT * span <= pt[0] <= hi_a + FAR_LIGHT * span
            and lo_b - FAR_LIGHT * span <= pt[1] <= hi_b + FAR_LIGHT * span]
    for _, (a, b) in near:
        lo_a, hi_a, lo_b, hi_b = min(lo_a, a), max(hi_a, a), min(lo_b, b), max(hi_b, b)
    return (lo_a, hi_a, lo_b, hi_b), {i for i, _ in near}


@dataclass(frozen=True)
class Framing:
    """The plane's box shown in an area of the view: (ca, cb) of the plane at the pixel (cx, cy),
    `scale` pixels per scene unit, b upward on screen."""
    cx: float
    cy: float
    scale: float
    ca: float
    cb: float

    def to_view(self, a, b):
        return self.cx + (a - self.ca) * self.scale, self.cy - (b - self.cb) * self.scale

    def to_plane(self, x, y):
        return self.ca + (x - self.cx) / self.scale, self.cb - (y - self.cy) / self.scale


def framing(box, area, margin):
    """The Framing that shows `box` (lo_a, hi_a, lo_b, hi_b) whole and centred in `area`
    (x, y, width, height in pixels), `margin` pixels kept free on each side, one scale for a and b."""
    lo_a, hi_a, lo_b, hi_b = box
    x, y, width, height = area
    scale = min((width - 2 * margin) / max(hi_a - lo_a, 1e-9), (height - 2 * margin) / max(hi_b - lo_b, 1e-9))
    return Framing(x + width / 2, y + height / 2, max(scale, 1e-9), (lo_a + hi_a) / 2, (lo_b + hi_b) / 2)
