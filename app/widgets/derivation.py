"""Slides 15 to 19 for the clicked hit: the derivation of R, drawn as the slides draw it.

In the plane of N and L at Q (N up, L's part across N to the right): N' = N(N·L), the shadow of L
on N; S = N' - L; R = N' + S = 2N(N·L) - L, the mirror image of L about N, the same angle θ on the
other side. Then V (projected onto that plane; its true angle to R is written) and α, the angle
between R and V, with (R·V)^n. Every number is the ray tree's own (the renderer's arithmetic).
θ has its arcs (N to L, N to R) and α its own, larger and in another color; the labels are
placed by label_paint, none over another.
"""
import math

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QPainter, QPen
from PySide6.QtWidgets import QWidget

from rayscope.app.widgets.arrows import AT_MIDDLE, draw_arrow
from rayscope.app.widgets.label_paint import LabelLayer
from rayscope.app.widgets.overlay import COLORS
from rayscope.core.explain.constructions import construction

INK, PAPER, BACK = QColor(30, 30, 30), QColor(250, 250, 250), QColor(250, 250, 250, 215)
MIN_HEIGHT = 160        # presentation mode's tabs under the step's notes and board: no more
TEXT_SHARE = 0.45         # the formulas take at most this share of the panel's height
THETA, ALPHA = QColor(90, 0, 140), QColor(200, 80, 0)       # the two angles' arcs, told apart


class Derivation(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.c = None
        self.drawn_labels = []           # [(text, QRectF)] of the last paint
        self.setMinimumSize(260, MIN_HEIGHT)   # (the normal layout's shares give 300 x 300 at 1280 x 800)

    def show_tree(self, tree):
        self.c = construction(tree)
        self.update()

    def paintEvent(self, event):
        p = QPainter(self)
        p.fillRect(self.rect(), PAPER)
        layer = LabelLayer()
        points = max(11, self.window().font().pointSize())
        font = QFont(self.font())
        font.setPointSize(points)
        bold = QFont(font)
        bold.setBold(True)
        big = QFont(bold)
        big.setPointSize(points + 2)
        k = points / 11
        c = self.c
        if c is None:
            layer.fixed_text(p, QRectF(self.rect()), "Click a pixel on a sphere lit by a light: the derivation "
                             "of R (slides 15-19) at its hit", INK, font, Qt.AlignCenter | Qt.TextWordWrap)
            self.drawn_labels = layer.drawn
            return
        p.setRenderHint(QPainter.Antialiasing)
        lines = [f"light {c['light']}: θ = angle(N, L) = {c['theta']:.1f}°,  N·L = cos θ = {c['NdotL']:.3f}",
                 f"N' = N (N·L) = {_vec(c['N3'], c['NdotL'])}   (N shrunk to L's level)",
                 f"S = N' - L,   R = N' + S = 2N(N·L) - L = {_vec(c['R3'])}",
                 f"α = angle(R, V) = {c['alpha']:.1f}°,  (R·V)^n = {c['RdotV']:.3f}^{c['n']:g} = {c['phong']:.3g}"]
        top = 6
        p.setFont(font)
        for text in lines:                        # wrapped to the panel's width, in its upper part
            need = p.fontMetrics().boundingRect(QRectF(8, top, self.width() - 16, 1000).toRect(),
                                                int(Qt.TextWordWrap), text)
            if need.bottom() > TEXT_SHARE * self.height():
                break                             # a small panel: the drawing keeps its room
            box = layer.fixed_text(p, QRectF(8, top, self.width() - 16, 1000), text, INK, font)
            top = box.bottom() + 2
        m = p.fontMetrics()
        area = QRectF(0, top + m.height(), self.width(), self.height() - top - m.height())
        unit = max(10.0, min(0.75 * (area.height() - 2.5 * m.height()), 0.4 * area.width()))
        Q = QPointF(area.center().x(), area.bottom() - 1.6 * m.height())

        def P(v):
            return Q + QPointF(v[0] * unit, -v[1] * unit)
        p.setPen(QPen(QColor(120, 120, 120), 1))
        p.drawLine(QPointF(area.left() + 10, Q.y()), QPointF(area.right() - 10, Q.y()))     # the surface
        layer.line(QPointF(area.left() + 10, Q.y()), QPointF(area.right() - 10, Q.y()))
        layer.text("surface", QPointF(area.right() - 10, Q.y()), QColor(100, 100, 100), font, BACK, QPointF(-1, 1))
        p.setBrush(INK)
        p.drawEllipse(Q, 3, 3)
        p.setBrush(Qt.NoBrush)
        layer.avoid_point(Q, 5)
        layer.text("Q", Q, INK, bold, BACK, QPointF(0, 1), gap=5)
        green = QColor(60, 140, 60)

        def arrow(a, b, color, name, width, font, **how):
            draw_arrow(p, layer, a, b, color, width, name, font, BACK, shortest=1, **how)
        arrow(Q, P(c["N"]), COLORS["N"].darker(120), "N", 2 * k, big)
        arrow(Q, P(c["L"]), COLORS["L"].darker(150), "L", 2.5 * k, big)
        arrow(Q, P(c["N'"]), QColor(40, 40, 160), "N'", 2.5 * k, big, label=None)
        arrow(P(c["L"]), P(c["N'"]), green, "S", 2 * k, big, dashed=True, label=AT_MIDDLE)   # S = N' - L
        arrow(P(c["N'"]), P(c["R"]), green, "S", 2 * k, big, dashed=True, label=AT_MIDDLE)   # R = N' + S
        arrow(Q, P(c["R"]), COLORS["R"].darker(130), "R", 3 * k, big)
        arrow(Q, P(c["V"]), QColor(60, 60, 60), "V (in this plane)", 1.5 * k, bold, dashed=True)
        # N' is named where it ends, on N, to the side away from L (its head lies on N's shaft)
        layer.text("N'", P(c["N'"]), QColor(40, 40, 160), big, BACK, QPointF(-1 if c["L"][0] > 0 else 1, 0), gap=6)
        small, large = 0.22 * unit, 0.36 * unit
        for a, b, text, radius, color in ((c["N"], c["L"], "θ", small, THETA), (c["N"], c["R"], "θ", small, THETA),
                                          (c["R"], c["V"], "α", large, ALPHA)):
            self._arc(p, layer, Q, radius, a, b, text, color, big, k)
        self.drawn_labels = layer.paint(p, QRectF(self.rect()))

    def _arc(self, p, layer, Q, radius, a, b, text, color, font, k):
        start, end = math.degrees(math.atan2(a[1], a[0])), math.degrees(math.atan2(b[1], b[0]))
        span = (end - start + 180) % 360 - 180
        p.setPen(QPen(color, 1.5 * k))
        p.drawArc(QRectF(Q.x() - radius, Q.y() - radius, 2 * radius, 2 * radius), int(start * 16), int(span * 16))
        mid = math.radians(start + span / 2)
        u = QPointF(math.cos(mid), -math.sin(mid))
        at = Q + u * radius
        layer.avoid_point(at, 2)
        layer.text(text, at, color, font, BACK, u, gap=3)


def _vec(v, scale=1.0):
    return "(" + ", ".join(f"{scale * x:.3f}" for x in v) + ")"
