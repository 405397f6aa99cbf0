"""The one arrow painter of the drawings: the vectors over the image (overlay.py, algorithm.py), in
the side view (side_view.py) and in the derivation of R (derivation.py). A shaft, a filled head
whose size grows with the pen (never more than a share of the arrow), the head kept clear of
labels and the arrow's name placed by the drawing's LabelLayer (label_paint.py) at its head or,
for a difference vector, beside its middle."""
import math

from PySide6.QtCore import QPointF, Qt
from PySide6.QtGui import QPen, QPolygonF

HEAD_PER_WIDTH = 4.0       # a head is this many pen widths long,
HEAD_SHARE = 0.45          # and at most this share of the arrow
HEAD_HALF_WIDTH = 0.42     # its half-width, as a share of its length
AT_HEAD, AT_MIDDLE = "head", "middle"     # where the name goes


def fit(a, b, rect):
    """b, or the point where the segment a→b leaves rect (a QRectF); a is inside."""
    t = 1.0
    for lo, hi, start, delta in ((rect.left(), rect.right(), a.x(), b.x() - a.x()),
                                 (rect.top(), rect.bottom(), a.y(), b.y() - a.y())):
        if start + t * delta > hi and delta > 0:
            t = max(0.0, (hi - start) / delta)
        if start + t * delta < lo and delta < 0:
            t = max(0.0, (lo - start) / delta)
    return a + (b - a) * t


def draw_arrow(p, layer, a, b, color, width, name="", font=None, background=None, room=None, dashed=False,
               label=AT_HEAD, shortest=4):
    """An arrow a→b (QPointF) in `color`, its pen `width` px wide, dashed or solid; with `room` (a
    QRectF) fitted into it (shortened, its direction kept). `name` is placed by `layer` at the head
    (label=AT_HEAD), beside the middle (AT_MIDDLE) or not at all (None), on `background` (the
    layer's own when None). Returns the head's point, or None where the arrow is shorter than
    `shortest` px and nothing is drawn."""
    if room is not None:
        b = fit(a, b, room)
    v = b - a
    n = math.hypot(v.x(), v.y())
    if n < shortest or n < 1e-9:
        return None
    u = v / n
    w = QPointF(-u.y(), u.x())
    head = min(HEAD_PER_WIDTH * width, HEAD_SHARE * n)
    p.setPen(QPen(color, width, Qt.DashLine if dashed else Qt.SolidLine))
    p.drawLine(a, b - u * head * 0.5)             # the shaft ends inside the head: its tip stays sharp
    p.setPen(Qt.NoPen)
    p.setBrush(color)
    p.drawPolygon(QPolygonF([b, b - u * head + w * head * HEAD_HALF_WIDTH, b - u * head - w * head * HEAD_HALF_WIDTH]))
    p.setBrush(Qt.NoBrush)
    layer.line(a, b)
    layer.avoid_point(b - u * head * 0.5, head * 0.6)
    if name and label is not None:
        back = {} if background is None else {"background": background}
        if label == AT_MIDDLE:
            layer.text(name, (a + b) / 2, color, font, prefer=w, gap=4, **back)
        else:
            layer.text(name, b, color, font, prefer=u, gap=head * 0.3 + 2, **back)
    return b
