"""The labels of one paint, collected while a view draws and painted last, where labels.py places
them: no label over another or over an arrow's head, all inside the view, a leader line where a
label had to move from its point, legends where they cover nothing drawn.

A view makes a LabelLayer, draws its lines and arrows (telling the layer what must stay clear and
which lines are drawn), adds its texts with their anchors, then calls paint(); what was painted is
in `drawn` as [(text, QRectF)] in the view's coordinates (rayscope --labels reads it).
"""
from dataclasses import dataclass, field

from PySide6.QtCore import QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QFontMetricsF, QPen

from rayscope.app.widgets import labels as placer

PAD = 3                  # text to its box's edge
LEGEND_SMALLEST = 8       # pt: a legend is made smaller to fit a narrow view, down to this
LEGEND_SHARE = 0.10       # a legend over the image covers at most this share of it


def rect_tuple(r):
    return (r.x(), r.y(), r.width(), r.height())


def qrect(t):
    return QRectF(*t)


@dataclass
class _Text:
    text: str
    anchor: tuple
    color: QColor
    font: QFont
    background: QColor
    prefer: tuple = None
    gap: float = placer.GAP
    leader_color: QColor = None


@dataclass
class _Legend:
    rows: list                     # [(swatch QColor or None, text, text QColor)]
    font: QFont
    background: QColor
    boxes: list = field(default_factory=list)


def _fitting(font, text, width, smallest=7):
    """The font, smaller if the text would be wider than the view (a narrow panel)."""
    size = font.pointSizeF()
    if QFontMetricsF(font).horizontalAdvance(text) <= width or size <= smallest:
        return font
    smaller = QFont(font)
    while size > smallest and QFontMetricsF(smaller).horizontalAdvance(text) > width:
        size -= 0.5
        smaller.setPointSizeF(size)
    return smaller


class LabelLayer:
    def __init__(self, legends=True, image=None):
        """legends: whether legends are drawn (the View menu's Legend); image: the image's box in
        the view (a QRectF), which a legend covers at most a tenth of, or None."""
        self.legends_shown = legends
        self.image = None if image is None or image.isEmpty() else rect_tuple(image)
        self.texts, self.fixed, self.legends = [], [], []
        self.clear, self.lines = [], []
        self.drawn = []

    # -- what a view tells it while drawing ---------------------------------------------
    def avoid(self, rect):
        """A box no label may cover (a QRectF or a tuple)."""
        self.clear.append(rect if isinstance(rect, tuple) else rect_tuple(rect))

    def avoid_point(self, point, radius):
        self.clear.append(placer.point_box((point.x(), point.y()), radius))

    def line(self, a, b):
        """A line drawn: labels cross it as little as they can."""
        self.lines.append(((a.x(), a.y()), (b.x(), b.y())))

    def text(self, text, anchor, color, font, background=QColor(0, 0, 0, 160), prefer=None, gap=placer.GAP,
             leader_color=None):
        """A label that belongs at `anchor` (a QPointF); `prefer` a direction (QPointF) to try first."""
        self.texts.append(_Text(text, (anchor.x(), anchor.y()), color, font, background,
                                None if prefer is None else (prefer.x(), prefer.y()), gap, leader_color))

    def fixed_text(self, p, rect, text, color, font, flags=Qt.AlignLeft | Qt.TextWordWrap, background=None):
        """A text in a box of its own (a heading): drawn where it is, and kept clear by the rest."""
        p.save()
        p.setFont(font)
        box = p.fontMetrics().boundingRect(rect.toRect(), int(flags), text)
        box = QRectF(box).intersected(rect)
        if not QRectF(p.window()).contains(box):       # a panel too small for it: left out, not cut
            p.restore()
            return box
        if background is not None:
            p.fillRect(box, background)
        p.setPen(color)
        p.drawText(rect, int(flags), text)
        p.restore()
        self.avoid(box)
        self.drawn.append((text, box))
        return box

    def legend(self, rows, font, background=QColor(0, 0, 0, 170)):
        """A legend: rows of (swatch color or None, text, text color)."""
        if self.legends_shown:
            self.legends.append(_Legend(rows, font, background))

    # -- painting ---------------------------------------------------------------------------
    def paint(self, p, view_rect):
        """The labels placed first (they name what is drawn), then the legends where they cover
        none of them, then both painted."""
        view = rect_tuple(view_rect)
        boxes = []
        for t in self.texts:
            t.font = _fitting(t.font, t.text, view[2] - 2 * placer.EDGE - 2 * PAD - 2)
            m = QFontMetricsF(t.font)
            boxes.append(placer.Label(m.horizontalAdvance(t.text) + 2 * PAD, m.height() + 2, t.anchor, t.prefer, t.gap))
        spots = placer.place(boxes, view, self.clear, self.lines)
        anchors = [placer.point_box(t.anchor, 4) for t in self.texts]
        self.clear += [spot.box for spot in spots if spot is not None]
        self.lines += [spot.leader for spot in spots if spot is not None and spot.leader is not None]
        for legend in self.legends:
            self._paint_legend(p, legend, view, anchors)
        for t, spot in zip(self.texts, spots):
            if spot is None:
                continue
            box = qrect(spot.box)
            if spot.leader is not None:
                (x0, y0), (x1, y1) = spot.leader
                p.setPen(QPen(t.leader_color or t.color, 1))
                p.drawLine(QPointF(x0, y0), QPointF(x1, y1))
            if t.background is not None:
                p.fillRect(box, t.background)
            p.setFont(t.font)
            p.setPen(t.color)
            p.drawText(box.adjusted(PAD, 0, -PAD + 1, 0), int(Qt.AlignVCenter | Qt.AlignLeft), t.text)
            self.drawn.append((t.text, box))
        return self.drawn

    def _paint_legend(self, p, legend, view, anchors):
        """The legend beside the image where the view has room, else over it where it covers
        nothing drawn and at most LEGEND_SHARE of it: in its own type, or smaller where there is
        no room for that (down to LEGEND_SMALLEST pt); left out where it has no such place."""
        largest = None if self.image is None else LEGEND_SHARE * self.image[2] * self.image[3]
        font = QFont(legend.font)
        size = font.pointSizeF()
        while True:
            font.setPointSizeF(size)
            m = QFontMetricsF(font)
            row_h = m.height() + 2
            swatch = m.height() * 0.7
            width = max(m.horizontalAdvance(text) + (swatch + 6 if color is not None else 0)
                        for color, text, _ in legend.rows) + 2 * PAD + 6
            height = row_h * len(legend.rows) + 8
            spot = placer.place_legend(width, height, view, self.clear + anchors, self.lines,
                                       image=self.image, largest=largest)
            if spot is not None or size <= LEGEND_SMALLEST:
                break
            size = max(LEGEND_SMALLEST, size * 0.85)
        if spot is None:
            return
        box = qrect(spot)
        p.fillRect(box, legend.background)
        p.setFont(font)
        y = box.top() + 4
        for color, text, text_color in legend.rows:
            x = box.left() + PAD + 3
            if color is not None:
                p.fillRect(QRectF(x, y + (row_h - swatch) / 2, swatch, swatch), color)
                x += swatch + 6
            row = QRectF(x, y, m.horizontalAdvance(text) + 2, row_h)
            p.setPen(text_color)
            p.drawText(row, int(Qt.AlignVCenter | Qt.AlignLeft), text)
            self.drawn.append((text, row))
            y += row_h
        self.clear.append(spot)
