"""The vectors at a clicked pixel, drawn over the image: N, V, and for each light L and R, the
shadow rays (solid when they reach the light, dashed and crossed when blocked), the refracted
and mirror rays to their hits; with a legend. Geometry comes from core's ray tree; the arrows
are the scene's vectors projected through the eye onto the canvas (app.projection)."""
from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QPainterPath, QPen, QPolygonF

from rayscope.core.explain.projection import sphere_outline, to_pixel

COLORS = {"N": QColor(80, 160, 255), "V": QColor(255, 255, 255), "L": QColor(255, 220, 0),
          "R": QColor(255, 90, 200), "shadow": QColor(255, 220, 0), "refracted": QColor(0, 230, 230),
          "mirror": QColor(255, 150, 40)}
LEGEND = [("N", "normal N"), ("V", "V (toward the eye)"), ("L", "L (toward the light)"),
          ("R", "R (reflected L)"), ("refracted", "refracted ray"), ("mirror", "mirror ray")]
ARROW_FRACTION = 0.18      # an arrow is this fraction of the canvas side long in the scene


def arrows(scene, tree):
    """The arrows at the primary hit: [(name, start, end)] in pixel coordinates (floats)."""
    hit = tree["ray"]["hit"]
    if hit is None:
        return []
    cam = scene.camera
    length = ARROW_FRACTION * cam.screen_size
    Q = hit["Q"]
    start = to_pixel(cam, Q)
    if start is None:
        return []
    out = []

    def add(name, v):
        end = to_pixel(cam, [Q[k] + length * v[k] for k in range(3)])
        if end is not None:
            out.append((name, start, end))
    add("N", hit["N"])
    add("V", hit["V"])
    for light in tree["ray"]["lights"]:
        if light["status"] in ("light at Q",) or light["status"].startswith("not needed"):
            continue
        add(f"L{light['light']}", light["L"])
        if light["NdotL"] > 0:
            add(f"R{light['light']}", light["R"])
    return out


class Overlay:
    def __init__(self, scene, tree):
        self.scene, self.tree = scene, tree

    def paint(self, p, view):
        ray = self.tree["ray"]
        font = QFont(p.font())
        font.setPointSize(12)
        font.setBold(True)
        p.setFont(font)
        i, j = self.tree["pixel"]
        p.setPen(QPen(QColor(255, 255, 255), 1))
        p.setBrush(Qt.NoBrush)
        p.drawRect(QRectF(view.to_widget(i, j), view.to_widget(i + 1, j + 1)))
        if ray["hit"] is None:
            at = view.to_widget(i + 1, j + 1) + QPointF(6, 18)
            if at.x() > view.image_rect().center().x():      # keep the label inside the image
                at -= QPointF(p.fontMetrics().horizontalAdvance("miss: the background") + 18, 0)
            if at.y() > view.image_rect().center().y():
                at -= QPointF(0, 30)
            self._label(p, at, "miss: the background", QColor(255, 255, 255))
            self._legend(p, view)
            return
        self._secondary(p, view, ray)
        Q = ray["hit"]["Q"]
        for light in ray["lights"]:
            self._shadow(p, view, Q, light)
        for name, a, b in arrows(self.scene, self.tree):
            color = COLORS[name[0]]
            if name == "V" and abs(a[0] - b[0]) + abs(a[1] - b[1]) < 2:
                c = view.to_widget(*a)          # V points at the eye: seen end-on
                p.setPen(QPen(color, 2))
                p.drawEllipse(c, 7, 7)
                p.drawPoint(c)
                self._label(p, c + QPointF(9, -9), "V", color)
                continue
            self._arrow(p, view.to_widget(*a), view.to_widget(*b), color, name)
        self._legend(p, view)

    def _shadow(self, p, view, Q, light):
        cam = self.scene.camera
        if light["status"] not in ("reaches", "blocked"):
            return
        a, b = to_pixel(cam, Q), to_pixel(cam, light["P"])
        if a is None:
            return
        if b is None:                       # the light is behind the eye: draw toward it
            P = light["P"]
            b = to_pixel(cam, [Q[k] + 0.05 * (P[k] - Q[k]) for k in range(3)])
            if b is None:
                return
        pen = QPen(COLORS["shadow"], 1.5, Qt.SolidLine if light["reaches"] else Qt.DashLine)
        p.setPen(pen)
        p.drawLine(view.to_widget(*a), view.to_widget(*b))
        if not light["reaches"] and light["blocked_by"] is not None:
            outline = sphere_outline(cam, self.scene.spheres[light["blocked_by"]])
            if outline:
                path = QPainterPath(view.to_widget(*outline[0]))
                for x, y in outline[1:]:
                    path.lineTo(view.to_widget(x, y))
                p.setPen(QPen(QColor(255, 60, 60), 2, Qt.DotLine))
                p.drawPath(path)
            mid = (view.to_widget(*a) + view.to_widget(*b)) / 2
            self._label(p, mid, f"✕ blocked by sphere {light['blocked_by']}", QColor(255, 90, 90))

    def _secondary(self, p, view, ray):
        cam = self.scene.camera
        for child in ray["children"]:
            color = COLORS["mirror" if child["kind"] == "mirror" else "refracted"]
            O, d = child["origin"], child["direction"]
            end = child["hit"]["Q"] if child["hit"] else [O[k] + cam.screen_size * d[k] for k in range(3)]
            a, b = to_pixel(cam, O), to_pixel(cam, end)
            if a is not None and b is not None:
                p.setPen(QPen(color, 2, Qt.SolidLine if child["hit"] else Qt.DashDotLine))
                p.drawLine(view.to_widget(*a), view.to_widget(*b))
                p.setBrush(color)
                p.drawEllipse(view.to_widget(*b), 3, 3)
                p.setBrush(Qt.NoBrush)
            self._secondary(p, view, child)

    def _arrow(self, p, a, b, color, name):
        p.setPen(QPen(color, 3))
        p.drawLine(a, b)
        v = b - a
        n = (v.x() ** 2 + v.y() ** 2) ** 0.5
        if n < 1:
            return
        u = v / n
        w = QPointF(-u.y(), u.x())
        head = QPolygonF([b, b - u * 12 + w * 5, b - u * 12 - w * 5])
        p.setBrush(color)
        p.drawPolygon(head)
        p.setBrush(Qt.NoBrush)
        self._label(p, b + u * 8, name, color)

    def _label(self, p, at, text, color):
        rect = p.fontMetrics().boundingRect(text)
        box = QRectF(at.x() - 2, at.y() - rect.height() + 2, rect.width() + 6, rect.height() + 2)
        p.fillRect(box, QColor(0, 0, 0, 150))
        p.setPen(color)
        p.drawText(QPointF(at.x() + 1, at.y()), text)

    def _legend(self, p, view):
        font = QFont(p.font())
        font.setPointSize(10)
        p.setFont(font)
        r = view.image_rect()
        y = r.bottom() - 8 - 20 * (len(LEGEND) - 1)
        for key, text in LEGEND:
            self._label(p, QPointF(r.left() + 8, y), "■ " + text, COLORS[key])
            y += 20
