"""A side view, as slide 5 draws it: the eye on the left, the canvas upright, depth to the right.

The plane drawn holds the eye, the view axis (-z) and the clicked pixel's ray: its horizontal axis
`a` is the depth along -z (so the canvas z = 0 is the vertical line a = E_z), its vertical axis `b`
the direction from the view axis toward the pixel. The spheres the plane cuts are circles; the
lights, the secondary and the shadow rays are projected onto it, and so is a blocker the plane
misses (its outline dashed, where the shadow ray meets it crossed). The frame holds the eye, the
canvas, every circle and the rays, and the lights when that leaves the drawing a readable scale;
a light farther out is a marker at the border pointing at it. Labels are placed by label_paint.

A sphere's circle or a light's disc can be dragged: it moves in the drawn plane, under the
pointer (the frame held still while the drag lasts); dragMoved says where, one merge key a drag.
"""
import itertools
import math

from PySide6.QtCore import QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QColor, QFont, QPainter, QPen, QPolygonF
from PySide6.QtWidgets import QWidget

from rayscope.app.widgets.label_paint import LabelLayer
from rayscope.app.widgets.overlay import COLORS, fit, ray_key
from rayscope.core.explain.pixel_tree import LightStatus

FAR_LIGHT = 0.6          # a light farther outside than this many frame spans is a marker at the border
VECTOR_FRACTION = 0.25   # N, L, R are this fraction of the drawing's smaller side long,
VECTOR_MIN_PX = 45       # and never shorter than this (where the view has the room)
INK, PAPER = QColor(30, 30, 30), QColor(250, 250, 250)
LABEL_BACK = QColor(250, 250, 250, 215)
START_PX = 4             # the pointer moves this far before a press becomes a drag
LIGHT_REACH_PX = 10
_drags = itertools.count(1)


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
    cut = {c[0] for c in circles}
    blockers = {}                       # blockers the plane misses: their outline projected, dashed
    for light in (tree.ray.lights if tree.ray.hit else []):
        k = light.blocked_by
        if k is not None and k not in cut and light.blocked_at is not None:
            sp = scene.spheres[k]
            blockers[k] = (k, to2(sp.center), sp.radius, _dot(rel(sp.center), n))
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
    return {"eye": (0.0, 0.0), "circles": circles, "blockers": list(blockers.values()), "lights": lights, "canvas": canvas,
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


class SideView(QWidget):
    dragMoved = Signal(str, object, object)    # the path (sphere[k].center, ...), the new point, the merge key

    def __init__(self, parent=None):
        super().__init__(parent)
        self.geometry = None
        self.scene, self.axes = None, None
        self.highlight = None            # the algorithm's step: only its vectors stand out, or None
        self.drawn_labels = []           # [(text, QRectF)] of the last paint
        self.frame_now = None            # (centre, scale, ca, cb) of the last paint: P(a, b) below
        self.held = None                 # the frame held while a drag lasts
        self.press = None                # (point, path, start position) of a press on a circle or a light
        self.key = None                  # the drag's merge key, while dragging
        self.shown_lights = []           # (i, a, b) of the lights drawn in the frame
        self.setMinimumSize(240, 180)

    def show_tree(self, scene, tree):
        self.scene, self.axes = scene, plane_axes(tree.ray.direction)
        self.geometry = side_geometry(scene, tree)
        self.update()

    def dragging(self):
        return self.key is not None

    def _to_view(self, a, b):
        centre, scale, ca, cb = self.held or self.frame_now
        return QPointF(centre.x() + (a - ca) * scale, centre.y() - (b - cb) * scale)

    def mousePressEvent(self, event):
        self.press = None
        if event.button() != Qt.LeftButton or self.geometry is None or self.frame_now is None:
            return
        at, scale = event.position(), self.frame_now[1]
        for i, a, b in self.shown_lights:
            if math.dist(self._xy(self._to_view(a, b)), self._xy(at)) <= LIGHT_REACH_PX:
                self.press = (at, f"light_source[{i}].position", self.scene.lights[i].P)
                return
        for k, (a, b), r in self.geometry["circles"]:
            if math.dist(self._xy(self._to_view(a, b)), self._xy(at)) <= r * scale:
                self.press = (at, f"sphere[{k}].center", self.scene.spheres[k].center)
                return

    @staticmethod
    def _xy(point):
        return point.x(), point.y()

    def mouseMoveEvent(self, event):
        if self.press is None or not event.buttons() & Qt.LeftButton:
            return
        at, path, start = self.press
        delta = event.position() - at
        if self.key is None and abs(delta.x()) + abs(delta.y()) < START_PX:
            return
        if self.key is None:
            self.key, self.held = ("side drag", path, next(_drags)), self.frame_now
        scale = self.held[1]
        da, db = delta.x() / scale, -delta.y() / scale
        (u, w) = self.axes
        moved = tuple(round(start[c] + da * u[c] + db * w[c], 3) for c in range(3))
        self.dragMoved.emit(path, moved, self.key)

    def mouseReleaseEvent(self, event):
        if event.button() == Qt.LeftButton:
            self.press, self.key, self.held = None, None, None
            self.update()

    def _fonts(self):
        points = max(11, self.window().font().pointSize())
        font = QFont(self.font())
        font.setPointSize(points)
        bold = QFont(font)
        bold.setBold(True)
        return font, bold, points / 11

    def paintEvent(self, event):
        p = QPainter(self)
        p.fillRect(self.rect(), PAPER)
        layer = LabelLayer()
        g = self.geometry
        font, bold, k = self._fonts()
        p.setFont(font)
        if g is None:
            layer.fixed_text(p, QRectF(self.rect()), "Click a pixel: its ray, seen from the side", INK, font,
                             Qt.AlignCenter | Qt.TextWordWrap)
            self.drawn_labels = layer.drawn
            return
        p.setRenderHint(QPainter.Antialiasing)
        q = g["quadratic"]
        head = layer.fixed_text(p, QRectF(8, 4, self.width() - 16, 4 * p.fontMetrics().height()),
                                "slide 22: " + q["text"], QColor(60, 0, 110), font)
        area = QRectF(0, head.bottom() + 2, self.width(), self.height() - head.bottom() - 2)
        (lo_a, hi_a, lo_b, hi_b), near = frame(g)
        margin = 2.2 * p.fontMetrics().height() + 6
        scale = min((area.width() - 2 * margin) / max(hi_a - lo_a, 1e-9),
                    (area.height() - 2 * margin) / max(hi_b - lo_b, 1e-9))
        scale = max(scale, 1e-9)
        ca, cb = (lo_a + hi_a) / 2, (lo_b + hi_b) / 2
        centre = area.center()
        self.frame_now = (centre, scale, ca, cb)
        if self.held is not None:                  # a drag: the frame stays where the press found it
            centre, scale, ca, cb = self.held
        P = self._to_view
        border = QRectF(self.rect()).adjusted(6, head.bottom() + 6, -6, -6)
        grey = QColor(120, 120, 120)
        for kk, (a, b), r in g["circles"]:
            p.setPen(QPen(grey, 1.2))
            p.drawEllipse(P(a, b), r * scale, r * scale)
            layer.text(f"sphere {kk}", P(a, b + r), grey.darker(140), font, LABEL_BACK, QPointF(0, -1))
        for kk, (a, b), r, off in g["blockers"]:          # the plane misses it: its outline projected
            p.setPen(QPen(COLORS["blocked"].darker(120), 1.5, Qt.DashLine))
            p.drawEllipse(P(a, b), r * scale, r * scale)
            layer.text(f"sphere {kk} ({off:+.0f} off the plane)", P(a, b + r), COLORS["blocked"].darker(140),
                       font, LABEL_BACK, QPointF(0, -1))
        if g["canvas"]:
            a, b = P(*g["canvas"][0]), P(*g["canvas"][1])
            p.setPen(QPen(QColor(60, 60, 60), 3))
            p.drawLine(a, b)
            layer.line(a, b)
            layer.text("canvas", b, QColor(60, 60, 60), font, LABEL_BACK, QPointF(1, -1))
        eye = P(0, 0)
        p.setPen(QPen(INK, 1))
        p.setBrush(INK)
        p.drawEllipse(eye, 4, 4)
        layer.avoid_point(eye, 6)
        layer.text("eye E", eye, INK, bold, LABEL_BACK, QPointF(-1, -1), gap=6)
        p.setBrush(Qt.NoBrush)
        for kind, a, b, hit in g["segments"]:
            color = INK if kind.value == "primary" else COLORS[ray_key(kind)].darker(130)
            p.setPen(QPen(color, 2, Qt.SolidLine if hit else Qt.DashLine))
            p.drawLine(P(*a), P(*b))
            layer.line(P(*a), P(*b))
        for i, a, b, blocked in g["shadows"]:
            if blocked:
                end = P(*b)
                p.setPen(QPen(COLORS["blocked"], 2.5, Qt.DashLine))
                p.drawLine(P(*a), end)
                p.setPen(QPen(COLORS["blocked"], 2.5))
                for dx, dy in ((6, 6), (6, -6)):
                    p.drawLine(end + QPointF(-dx, -dy), end + QPointF(dx, dy))
                layer.avoid_point(end, 8)
            else:
                end = fit(P(*a), P(*b), border)
                p.setPen(QPen(QColor(200, 160, 0), 1.5, Qt.DotLine))
                p.drawLine(P(*a), end)
            layer.line(P(*a), end)
        self.shown_lights = [(i, a, b) for i, (a, b), off in g["lights"] if i in near]
        for i, (a, b), off in g["lights"]:
            plane = f" ({off:+.0f} off the plane)" if abs(off) > 1e-6 else ""
            label = f"light {i}" + (plane if i in near else " out of the frame" + plane)
            if i in near:
                p.setPen(QPen(INK, 1))
                p.setBrush(COLORS["L"])
                p.drawEllipse(P(a, b), 7, 7)
                p.setBrush(Qt.NoBrush)
                layer.avoid_point(P(a, b), 8)
                layer.text(label, P(a, b), INK, font, LABEL_BACK, QPointF(1, 0), gap=9)
            else:
                self._toward(p, layer, QPointF(centre), P(a, b), border, label, font)
        p.setPen(QPen(QColor(90, 0, 140), 1))
        p.setBrush(QColor(90, 0, 140))
        for name, (a, b), t in q["roots"]:
            p.drawEllipse(P(a, b), 4, 4)
            layer.avoid_point(P(a, b), 5)
            layer.text(f"{name} = {t:.4g}", P(a, b), QColor(90, 0, 140), font, LABEL_BACK,
                       QPointF(-1, 1) if name == "t0" else QPointF(1, 1), gap=5)
        p.setBrush(Qt.NoBrush)
        if "miss" in q:
            (ma, mb), (fa, fb) = q["miss"]
            p.setPen(QPen(QColor(90, 0, 140), 1.5, Qt.DashLine))
            p.drawLine(P(ma, mb), P(fa, fb))
            layer.line(P(ma, mb), P(fa, fb))
        length = max(VECTOR_FRACTION * min(area.width(), area.height()), VECTOR_MIN_PX * k)
        for name, a, d in g["vectors"]:
            start = P(*a)
            faint = self.highlight is not None and name not in self.highlight
            color = QColor(200, 200, 200) if faint else COLORS[name[0]].darker(130)
            width = (2 if faint else (5 if self.highlight else 3.5)) * k
            self._arrow(p, layer, start, start + QPointF(d[0], -d[1]) * length, border, color, name, bold, width)
        self.drawn_labels = layer.paint(p, QRectF(self.rect()))

    def _arrow(self, p, layer, a, b, border, color, name, font, width):
        b = fit(a, b, border)
        v = b - a
        n = math.hypot(v.x(), v.y())
        if n < 4:
            return
        u = v / n
        w = QPointF(-u.y(), u.x())
        size = min(4 * width, 0.4 * n)
        p.setPen(QPen(color, width))
        p.drawLine(a, b - u * size * 0.5)
        p.setPen(Qt.NoPen)
        p.setBrush(color)
        p.drawPolygon(QPolygonF([b, b - u * size + w * size * 0.45, b - u * size - w * size * 0.45]))
        p.setBrush(Qt.NoBrush)
        layer.line(a, b)
        layer.avoid_point(b - u * size * 0.5, size * 0.6)
        layer.text(name, b, color, font, LABEL_BACK, u, gap=size * 0.3 + 2)

    def _toward(self, p, layer, origin, target, box, label, font):
        """A marker at the border of the view pointing at a light outside it, its label placed by
        the layer where it covers nothing."""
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
        p.drawPolygon(QPolygonF([tip, tip - u * 18 + w * 8, tip - u * 18 - w * 8]))
        p.setBrush(Qt.NoBrush)
        layer.avoid_point(tip - u * 9, 10)
        layer.text(label, tip - u * 9, INK, font, LABEL_BACK, -u, gap=11)
