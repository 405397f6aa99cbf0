"""A side view, as the lecture's diagrams draw it: the plane through the clicked primary ray and
the vertical, with the eye, the canvas, the spheres cut as circles, the lights (projected onto the
plane), and the pixel's ray tree with N, L and R at the first hit."""
import math

from PySide6.QtCore import QPointF, Qt
from PySide6.QtGui import QColor, QPainter, QPen
from PySide6.QtWidgets import QWidget

from rayscope.app.widgets.overlay import COLORS


def _dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def _unit(v):
    n = math.sqrt(_dot(v, v))
    return [c / n for c in v]


def plane_axes(d):
    """u along the ray, w the vertical made perpendicular to it (the drawing's up)."""
    u = _unit(d)
    up = (0.0, 1.0, 0.0) if abs(u[1]) < 0.95 else (1.0, 0.0, 0.0)
    w = _unit([up[k] - _dot(up, u) * u[k] for k in range(3)])
    return u, w


def side_geometry(scene, tree):
    """Everything to draw, in plane coordinates (a along the ray, b up), the eye at (0, 0)."""
    E = scene.camera.location
    u, w = plane_axes(tree["ray"]["direction"])
    n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]

    def to2(X):
        r = [X[k] - E[k] for k in range(3)]
        return (_dot(r, u), _dot(r, w))
    circles = []
    for k, sp in enumerate(scene.spheres):
        off = _dot([sp.center[i] - E[i] for i in range(3)], n)
        if abs(off) < sp.radius:
            circles.append((k, to2(sp.center), math.sqrt(sp.radius ** 2 - off ** 2)))
    lights = [(i, to2(light.P), _dot([light.P[k] - E[k] for k in range(3)], n))
              for i, light in enumerate(scene.lights)]
    s = scene.camera.screen_size
    canvas = []                                  # where the plane meets the canvas square
    q = u[2] ** 2 + w[2] ** 2                   # the line a·u_z + b·w_z = -E_z of the plane z = 0
    if q > 1e-24:
        a0, b0 = -E[2] * u[2] / q, -E[2] * w[2] / q
        da, db = -w[2] / math.sqrt(q), u[2] / math.sqrt(q)
        for m in range(-400, 401):
            t = m / 400 * 2 * s
            a, b = a0 + t * da, b0 + t * db
            X = [E[k] + a * u[k] + b * w[k] for k in range(3)]
            if abs(X[0]) <= s / 2 + 1e-9 and abs(X[1]) <= s / 2 + 1e-9:
                canvas.append((a, b))
    segments = []

    def walk(ray):
        O = ray["origin"]
        end = ray["hit"]["Q"] if ray["hit"] else [O[k] + 0.6 * s * ray["direction"][k] for k in range(3)]
        segments.append((ray["kind"], to2(O), to2(end), ray["hit"] is not None))
        for child in ray["children"]:
            walk(child)
    walk(tree["ray"])
    vectors = []
    hit = tree["ray"]["hit"]
    if hit:
        Q, length = hit["Q"], 0.15 * s
        vectors.append(("N", to2(Q), to2([Q[k] + length * hit["N"][k] for k in range(3)])))
        for light in tree["ray"]["lights"]:
            for name, v in (("L", light["L"]), ("R", light["R"])):
                if name == "R" and light["NdotL"] <= 0:
                    continue
                vectors.append((f"{name}{light['light']}", to2(Q),
                                to2([Q[k] + length * v[k] for k in range(3)])))
    return {"eye": (0.0, 0.0), "circles": circles, "lights": lights, "canvas": canvas,
            "segments": segments, "vectors": vectors}


class SideView(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.geometry = None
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
        xs = [0.0] + [pt[0] for seg in g["segments"] for pt in seg[1:3]] + [c[1][0] for c in g["circles"]]
        ys = [0.0] + [pt[1] for seg in g["segments"] for pt in seg[1:3]] + [c[1][1] for c in g["circles"]]
        xs += [pt[0] for pt in g["canvas"]]
        ys += [pt[1] for pt in g["canvas"]]
        lo_x, hi_x, lo_y, hi_y = min(xs), max(xs), min(ys), max(ys)
        span = max(hi_x - lo_x, hi_y - lo_y, 1e-9) * 1.15
        scale = min(self.width(), self.height()) / span
        cx, cy = (lo_x + hi_x) / 2, (lo_y + hi_y) / 2
        P = lambda a, b: QPointF(self.width() / 2 + (a - cx) * scale, self.height() / 2 - (b - cy) * scale)
        p.setPen(QPen(QColor(120, 120, 120), 1))
        for k, (a, b), r in g["circles"]:
            p.drawEllipse(P(a, b), r * scale, r * scale)
            p.drawText(P(a, b), f"sphere {k}")
        if g["canvas"]:
            p.setPen(QPen(QColor(60, 60, 60), 3))
            p.drawLine(P(*g["canvas"][0]), P(*g["canvas"][-1]))
            p.drawText(P(*g["canvas"][-1]) + QPointF(4, 0), "canvas")
        p.setPen(QPen(QColor(0, 0, 0), 1))
        p.setBrush(QColor(0, 0, 0))
        p.drawEllipse(P(0, 0), 4, 4)
        p.drawText(P(0, 0) + QPointF(6, -6), "eye E")
        for i, (a, b), off in g["lights"]:
            p.setBrush(COLORS["L"])
            p.drawEllipse(P(a, b), 5, 5)
            p.drawText(P(a, b) + QPointF(7, 4), f"light {i} ({off:+.0f} off the plane)")
        p.setBrush(Qt.NoBrush)
        kinds = {"primary": QColor(0, 0, 0), "mirror": COLORS["mirror"]}
        for kind, a, b, hit in g["segments"]:
            p.setPen(QPen(kinds.get(kind, COLORS["refracted"]), 2, Qt.SolidLine if hit else Qt.DashLine))
            p.drawLine(P(*a), P(*b))
        for name, a, b in g["vectors"]:
            p.setPen(QPen(COLORS[name[0]], 2.5))
            p.drawLine(P(*a), P(*b))
            p.drawText(P(*b) + QPointF(3, -3), name)
