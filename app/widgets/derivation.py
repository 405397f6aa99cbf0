"""Slides 15 to 19 for the clicked hit: the derivation of R, drawn as the slides draw it.

In the plane of N and L at Q (N up, L's part across N to the right): N' = N(N·L), the shadow of L
on N; S = N' - L; R = N' + S = 2N(N·L) - L, the mirror image of L about N, the same angle θ on the
other side. Then V (projected onto that plane; its true angle to R is written) and α, the angle
between R and V, with (R·V)^n. Every number is the ray tree's own (the renderer's arithmetic).
"""
import math

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QPainter, QPen, QPolygonF
from PySide6.QtWidgets import QWidget

from rayscope.app.widgets.overlay import COLORS
from rayscope.core.explain.constructions import construction


class Derivation(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.c = None
        self.setMinimumSize(260, 260)

    def show_tree(self, tree):
        self.c = construction(tree)
        self.update()

    def paintEvent(self, event):
        p = QPainter(self)
        p.fillRect(self.rect(), QColor(250, 250, 250))
        c = self.c
        if c is None:
            p.drawText(self.rect(), Qt.AlignCenter | Qt.TextWordWrap,
                       "Click a pixel on a sphere lit by a light: the derivation of R (slides 15-19) at its hit")
            return
        p.setRenderHint(QPainter.Antialiasing)
        m = p.fontMetrics()
        lines = [f"light {c['light']}: θ = angle(N, L) = {c['theta']:.1f}°,  N·L = cos θ = {c['NdotL']:.3f}",
                 f"N' = N (N·L) = {_vec(c['N3'], c['NdotL'])}   (N shrunk to L's level)",
                 f"S = N' - L,   R = N' + S = 2N(N·L) - L = {_vec(c['R3'])}",
                 f"α = angle(R, V) = {c['alpha']:.1f}°,  (R·V)^n = {c['RdotV']:.3f}^{c['n']:g} = {c['phong']:.3g}"]
        top = 6
        p.setPen(QColor(30, 30, 30))
        for text in lines:                        # wrapped to the panel's width
            box = m.boundingRect(QRectF(8, top, self.width() - 16, 1000).toRect(), Qt.TextWordWrap, text)
            p.drawText(QRectF(8, top, self.width() - 16, box.height()), Qt.TextWordWrap, text)
            top += box.height() + 2
        area = QRectF(0, top, self.width(), self.height() - top)
        unit = min(0.8 * area.height(), 0.45 * area.width())      # N, of length 1, nearly fills the height
        Q = QPointF(area.center().x(), area.bottom() - 0.08 * area.height())

        def P(v):
            return Q + QPointF(v[0] * unit, -v[1] * unit)
        p.setPen(QPen(QColor(120, 120, 120), 1))
        p.drawLine(QPointF(area.left() + 10, Q.y()), QPointF(area.right() - 10, Q.y()))     # the surface
        p.drawText(QPointF(area.right() - m.horizontalAdvance("surface") - 10, Q.y() + m.height()), "surface")
        self._arrow(p, Q, P(c["N"]), COLORS["N"].darker(120), "N", 2)
        self._arrow(p, Q, P(c["L"]), COLORS["L"].darker(150), "L", 2.5)
        self._arrow(p, Q, P(c["N'"]), QColor(40, 40, 160), "N'", 2.5)
        self._arrow(p, P(c["L"]), P(c["N'"]), QColor(60, 140, 60), "S", 2, dashed=True)   # S = N' - L
        self._arrow(p, P(c["N'"]), P(c["R"]), QColor(60, 140, 60), "S", 2, dashed=True)   # R = N' + S
        self._arrow(p, Q, P(c["R"]), COLORS["R"].darker(130), "R", 3)
        self._arrow(p, Q, P(c["V"]), QColor(60, 60, 60), "V (in this plane)", 1.5, dashed=True)
        for a, b, text in ((c["N"], c["L"], "θ"), (c["N"], c["R"], "θ"), (c["R"], c["V"], "α")):
            self._arc(p, Q, 0.3 * unit, a, b, text)

    def _arrow(self, p, a, b, color, name, width, dashed=False):
        p.setPen(QPen(color, width, Qt.DashLine if dashed else Qt.SolidLine))
        p.drawLine(a, b)
        v = b - a
        length = math.hypot(v.x(), v.y())
        if length < 1:
            return
        u = v / length
        w = QPointF(-u.y(), u.x())
        p.setBrush(color)
        p.setPen(QPen(color, 1))
        p.drawPolygon(QPolygonF([b, b - u * 10 + w * 4, b - u * 10 - w * 4]))
        p.setBrush(Qt.NoBrush)
        p.drawText(b + u * 6 + QPointF(2, 4), name)

    def _arc(self, p, Q, radius, a, b, text):
        start, end = math.degrees(math.atan2(a[1], a[0])), math.degrees(math.atan2(b[1], b[0]))
        span = (end - start + 180) % 360 - 180
        p.setPen(QPen(QColor(90, 0, 140), 1))
        p.drawArc(QRectF(Q.x() - radius, Q.y() - radius, 2 * radius, 2 * radius), int(start * 16), int(span * 16))
        mid = math.radians(start + span / 2)
        p.drawText(Q + QPointF(math.cos(mid) * (radius + 10) - 4, -math.sin(mid) * (radius + 10) + 4), text)


def _vec(v, scale=1.0):
    return "(" + ", ".join(f"{scale * x:.3f}" for x in v) + ")"
