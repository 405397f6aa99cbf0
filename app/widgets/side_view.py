"""A side view, as slide 5 draws it: the eye on the left, the canvas upright, depth to the right.

The plane drawn holds the eye, the view axis (-z) and the clicked pixel's ray: its horizontal axis
`a` is the depth along -z (so the canvas z = 0 is the vertical line a = E_z), its vertical axis `b`
the direction from the view axis toward the pixel. The spheres the plane cuts are circles; the
lights, the secondary and the shadow rays are projected onto it. The frame holds the eye, the
canvas, every circle and the rays; a light far outside is an arrow at the border.
"""
import math

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QPainter, QPen, QPolygonF
from PySide6.QtWidgets import QWidget

from rayscope.app.widgets.overlay import COLORS
from rayscope.core.explain.pixel_tree import LightStatus, RayKind

FAR_LIGHT = 0.3          # a light more than this many frame spans outside is drawn as an arrow
VECTOR_FRACTION = 0.12   # N, L, R are this fraction of the view's smaller side long


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def plane_axes(d):
    """a along the view axis -z, b toward the pixel (perpendicular to it); up when d is the axis."""
    a = (0.0, 0.0, -1.0)
    n = math.hypot(d[0], d[1])
    b = (d[0] / n, d[1] / n, 0.0) if n > 1e-12 else (0.0, 1.0, 0.0)
    return a, b


def side_geometry(scene, tree):
    """Everything to draw, in plane coordinates (a, b), the eye at (0, 0)."""
    E, s = scene.camera.location, scene.camera.screen_size
    u, w = plane_axes(tree.ray.direction)
    n = (u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0])

    def rel(X):
        return [X[k] - E[k] for k in range(3)]

    def to2(X):
        r = rel(X)
        return (_dot(r, u), _dot(r, w))

    circles = []
    for k, sp in enumerate(scene.spheres):
        off = _dot(rel(sp.center), n)
        if abs(off) < sp.radius:
            circles.append((k, to2(sp.center), math.sqrt(sp.radius ** 2 - off ** 2)))
    lights = [(i, to2(light.P), _dot(rel(light.P), n)) for i, light in enumerate(scene.lights)]
    canvas = _canvas(E, s, w)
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
    return {"eye": (0.0, 0.0), "circles": circles, "lights": lights, "canvas": canvas,
            "segments": segments, "vectors": vectors, "shadows": shadows,
            "quadratic": _quadratic(scene, tree.ray, to2)}


def _quadratic(scene, ray, to2):
    """Slide 22 on the primary ray: its two roots as points with their t, the discriminant and
    the root taken; for a miss, the sphere it passes nearest and how far from its centre."""
    O, d = ray.origin, ray.direction
    at = lambda t: to2([O[k] + t * d[k] for k in range(3)])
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


def _canvas(E, s, w):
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
    lo_a, hi_a = min(p[0] for p in pts), max(p[0] for p in pts)
    lo_b, hi_b = min(p[1] for p in pts), max(p[1] for p in pts)
    span = max(hi_a - lo_a, hi_b - lo_b, 1e-9)
    near = [(i, pt) for i, pt, _ in g["lights"]
            if lo_a - FAR_LIGHT * span <= pt[0] <= hi_a + FAR_LIGHT * span
            and lo_b - FAR_LIGHT * span <= pt[1] <= hi_b + FAR_LIGHT * span]
    for _, (a, b) in near:
        lo_a, hi_a, lo_b, hi_b = min(lo_a, a), max(hi_a, a), min(lo_b, b), max(hi_b, b)
    return (lo_a, hi_a, lo_b, hi_b), {i for i, _ in near}


class SideView(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.geometry = None
        self.highlight = None            # the algorithm's step: only its vectors stand out, or None
        self.setMinimumSize(240, 180)

    def show_tree(self, scene, tree):
        self.geometry = side_geometry(scene, tree)
        self.update()

    def paintEvent(self, event):
        p = QPainter(self)
        p.fillRect(self.rect(), QColor(250, 250, 250))
        g = self.geometry
        if g is None:
            p.drawText(self.rect(), Qt.AlignCenter, "Click a pixel: its ray, seen from the side")
            return
        p.setRenderHint(QPainter.Antialiasing)
        (lo_a, hi_a, lo_b, hi_b), near = frame(g)
        margin = 1.5 * p.fontMetrics().height() + 10
        scale = min((self.width() - 2 * margin) / max(hi_a - lo_a, 1e-9),
                    (self.height() - 2 * margin) / max(hi_b - lo_b, 1e-9))
        ca, cb = (lo_a + hi_a) / 2, (lo_b + hi_b) / 2

        def P(a, b):
            return QPointF(self.width() / 2 + (a - ca) * scale, self.height() / 2 - (b - cb) * scale)
        box = QRectF(self.rect()).adjusted(6, 6, -6, -6)
        p.setPen(QPen(QColor(120, 120, 120), 1))
        for k, (a, b), r in g["circles"]:
            p.drawEllipse(P(a, b), r * scale, r * scale)
            p.drawText(P(a, b) - QPointF(p.fontMetrics().horizontalAdvance(f"sphere {k}") / 2, 0), f"sphere {k}")
        if g["canvas"]:
            p.setPen(QPen(QColor(60, 60, 60), 3))
            p.drawLine(P(*g["canvas"][0]), P(*g["canvas"][1]))
            p.drawText(P(*g["canvas"][1]) + QPointF(6, p.fontMetrics().ascent()), "canvas")
        p.setPen(QPen(QColor(0, 0, 0), 1))
        p.setBrush(QColor(0, 0, 0))
        p.drawEllipse(P(0, 0), 4, 4)
        p.drawText(P(0, 0) + QPointF(6, -6), "eye E")
        for i, (a, b), off in g["lights"]:
            p.setPen(QPen(QColor(0, 0, 0), 1))
            label = f"light {i}" + (f" ({off:+.0f} off the plane)" if abs(off) > 1e-6 else "")
            if i in near:
                p.setBrush(COLORS["L"])
                p.drawEllipse(P(a, b), 6, 6)
                p.drawText(P(a, b) + QPointF(9, 4), label)
            else:
                self._toward(p, QPointF(self.width() / 2, self.height() / 2), P(a, b), box, label)
        p.setBrush(Qt.NoBrush)
        kinds = {RayKind.PRIMARY: QColor(0, 0, 0), RayKind.MIRROR: COLORS["mirror"]}
        for kind, a, b, hit in g["segments"]:
            p.setPen(QPen(kinds.get(kind, COLORS["refracted"]), 2, Qt.SolidLine if hit else Qt.DashLine))
            p.drawLine(P(*a), P(*b))
        for i, a, b, blocked in g["shadows"]:
            if blocked:
                p.setPen(QPen(COLORS["blocked"], 2.5, Qt.DashLine))
                p.drawLine(P(*a), P(*b))
                p.setPen(QPen(COLORS["blocked"], 2.5))
                for dx, dy in ((6, 6), (6, -6)):
                    p.drawLine(P(*b) + QPointF(-dx, -dy), P(*b) + QPointF(dx, dy))
            else:
                p.setPen(QPen(QColor(200, 160, 0), 1.5, Qt.DotLine))
                p.drawLine(P(*a), P(*b))
        q = g["quadratic"]
        p.setPen(QPen(QColor(90, 0, 140), 1))
        p.setBrush(QColor(90, 0, 140))
        for name, (a, b), t in q["roots"]:
            p.drawEllipse(P(a, b), 4, 4)
            p.drawText(P(a, b) + QPointF(6, 14), f"{name} = {t:.4g}")
        if "miss" in q:
            (ca, cb), (fa, fb) = q["miss"]
            p.setPen(QPen(QColor(90, 0, 140), 1.5, Qt.DashLine))
            p.drawLine(P(ca, cb), P(fa, fb))
        p.setBrush(Qt.NoBrush)
        p.setPen(QColor(60, 0, 110))
        p.drawText(QRectF(8, 4, self.width() - 16, 3 * p.fontMetrics().height()),
                   Qt.AlignLeft | Qt.TextWordWrap, "slide 22: " + q["text"])
        length = VECTOR_FRACTION * min(self.width(), self.height())
        for name, a, d in g["vectors"]:
            start = P(*a)
            end = start + QPointF(d[0], -d[1]) * length
            faint = self.highlight is not None and name not in self.highlight
            color = QColor(200, 200, 200) if faint else COLORS[name[0]].darker(130)
            p.setPen(QPen(color, 2 if faint else (5 if self.highlight else 3)))
            p.drawLine(start, end)
            p.drawText(end + QPointF(3, -3), name)

    def _toward(self, p, origin, target, box, label):
        """An arrow at the border of the view pointing at a light outside it."""
        v = target - origin
        n = math.hypot(v.x(), v.y())
        if n < 1e-9:
            return
        u = v / n
        t = min([(box.right() - origin.x()) / u.x() if u.x() > 1e-9 else math.inf,
                 (box.left() - origin.x()) / u.x() if u.x() < -1e-9 else math.inf,
                 (box.bottom() - origin.y()) / u.y() if u.y() > 1e-9 else math.inf,
                 (box.top() - origin.y()) / u.y() if u.y() < -1e-9 else math.inf])
        tip = origin + u * t
        w = QPointF(-u.y(), u.x())
        p.setPen(QPen(QColor(200, 160, 0), 2))
        p.setBrush(COLORS["L"])
        p.drawPolygon(QPolygonF([tip, tip - u * 16 + w * 7, tip - u * 16 - w * 7]))
        text = label + " →"
        width = p.fontMetrics().horizontalAdvance(text)
        at = tip - u * 24 - QPointF(width if u.x() > 0 else 0, 0)
        at.setX(min(max(at.x(), box.left()), box.right() - width))
        at.setY(min(max(at.y(), box.top() + p.fontMetrics().ascent()), box.bottom()))
        p.setPen(QColor(0, 0, 0))
        p.drawText(at, text)
