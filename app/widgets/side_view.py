"""A side view, as slide 5 draws it: the eye on the left, the canvas upright, depth to the right.

Its geometry (the plane, the projection onto it, the frame) is core's, Qt-free
(core/explain/side_geometry.py); this paints it: the cut spheres as circles, a blocker the plane
misses dashed (where the shadow ray meets it crossed), a light outside the frame as a marker at
the border pointing at it, the vectors with the drawings' one arrow (arrows.py). Labels are placed
by label_paint.

A sphere's circle or a light's disc can be dragged: it moves in the drawn plane, under the
pointer (the frame held still while the drag lasts); dragMoved says where, one merge key a drag.
"""
import itertools
import math

from PySide6.QtCore import QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QColor, QFont, QPainter, QPen, QPolygonF
from PySide6.QtWidgets import QWidget

from rayscope.app.widgets.arrows import draw_arrow, fit
from rayscope.app.widgets.label_paint import LabelLayer
from rayscope.app.widgets.overlay import COLORS, ray_key
from rayscope.core.explain.side_geometry import frame, framing, from_plane, plane_axes, side_geometry

VECTOR_FRACTION = 0.25   # N, L, R are this fraction of the drawing's smaller side long,
VECTOR_MIN_PX = 45       # and never shorter than this (where the view has the room)
INK, PAPER = QColor(30, 30, 30), QColor(250, 250, 250)
LABEL_BACK = QColor(250, 250, 250, 215)
START_PX = 4             # the pointer moves this far before a press becomes a drag
LIGHT_REACH_PX = 10
MIN_HEIGHT = 160        # presentation mode's tabs under the step's notes and board: no more
_drags = itertools.count(1)


class SideView(QWidget):
    dragMoved = Signal(str, object, object)    # the path (sphere[k].center, ...), the new point, the merge key

    def __init__(self, parent=None):
        super().__init__(parent)
        self.geometry = None
        self.scene, self.axes = None, None
        self.highlight = None            # the algorithm's step: only its vectors stand out, or None
        self.drawn_labels = []           # [(text, QRectF)] of the last paint
        self.frame_now = None            # the side_geometry.Framing of the last paint: P(a, b) below
        self.held = None                 # the frame held while a drag lasts
        self.press = None                # (point, path, start position) of a press on a circle or a light
        self.key = None                  # the drag's merge key, while dragging
        self.shown_lights = []           # (i, a, b) of the lights drawn in the frame
        self.setMinimumSize(240, MIN_HEIGHT)   # (the normal layout's shares give 300 x 300 at 1280 x 800)

    def show_tree(self, scene, tree):
        self.scene, self.axes = scene, plane_axes(tree.ray.direction)
        self.geometry = side_geometry(scene, tree)
        self.update()

    def dragging(self):
        return self.key is not None

    def _to_view(self, a, b):
        return QPointF(*(self.held or self.frame_now).to_view(a, b))

    def mousePressEvent(self, event):
        self.press = None
        if event.button() != Qt.LeftButton or self.geometry is None or self.frame_now is None:
            return
        at, scale = event.position(), self.frame_now.scale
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
        scale = self.held.scale
        moved = tuple(round(x, 3) for x in from_plane(start, delta.x() / scale, -delta.y() / scale, self.axes))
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
        self.frame_now = framing((lo_a, hi_a, lo_b, hi_b), (area.x(), area.y(), area.width(), area.height()), margin)
        f = self.held or self.frame_now            # a drag: the frame stays where the press found it
        centre, scale = QPointF(f.cx, f.cy), f.scale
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
            draw_arrow(p, layer, start, start + QPointF(d[0], -d[1]) * length, color, width, name, bold,
                       LABEL_BACK, room=border)
        self.drawn_labels = layer.paint(p, QRectF(self.rect()))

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
