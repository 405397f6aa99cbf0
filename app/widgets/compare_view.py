"""What the image view draws of a held look A beside the live image B (app/hold.py holds it):

- side: A left, B right, each as large as half the view allows, a gap between;
- split: A and B over each other, A left of a vertical line the user drags, B right of it;
- difference: the map of |A - B| (core.explain.difference's heat) where B is, with its legend.

B keeps its own place (image_rect): the vectors, the outline and a click are B's; in side mode a
click on A is the same canvas point, so it explains the same pixel.
"""
from PySide6.QtCore import QEvent, QObject, QPointF, QRectF, Qt
from PySide6.QtGui import QColor, QFont, QImage, QPen

from rayscope.app.widgets.image_view import fit_aspect, to_qimage

SIDE, SPLIT, DIFFERENCE = "side", "split", "difference"
MODES = {SIDE: ("A | B", "A and B side by side"),
         SPLIT: ("A/B", "A and B over each other, A left of a line you drag"),
         DIFFERENCE: ("|A−B|", "where A and B differ, in steps of 1/255 (black: the same)")}
GAP = 12            # px between A and B side by side
GRAB_PX = 10        # a press this near the split line takes the line
CAPTION = QColor(255, 255, 255)
CAPTION_BACK = QColor(0, 0, 0, 170)


class Compare:
    """A's image (and the difference map) with the mode and the split, for one ImageView."""

    def __init__(self, held, mode=SIDE, split=0.5, over=None, legend=()):
        self.held = held                        # A's uint8 array (kept alive with its QImage)
        self.held_image = to_qimage(held).convertToFormat(QImage.Format_RGB32)
        self.mode, self.split = mode, split
        self.over = over                        # the difference map's uint8 array, or None
        self.over_image = to_qimage(over).convertToFormat(QImage.Format_RGB32) if over is not None else None
        self.legend = list(legend)              # [(rgb 0..1, text)] of the difference map

    # -- geometry ------------------------------------------------------------------------------
    def rects(self, width, height, room, b_size):
        """(A's rect, B's rect) in a view of width x height with `room` px free around the images:
        side by side, or A above B where the view is tall enough for that to give larger images."""
        inner = QRectF(room, room, width - 2 * room, height - 2 * room)
        bw, bh = b_size
        if self.mode != SIDE:
            b = fit_aspect(inner, bw, bh)
            return b, b
        stacked = self.stacked(inner)
        if stacked:
            half = (inner.height() - GAP) / 2
            a_box = QRectF(inner.left(), inner.top(), inner.width(), half)
            b_box = QRectF(inner.left(), inner.top() + half + GAP, inner.width(), half)
        else:
            half = (inner.width() - GAP) / 2
            a_box = QRectF(inner.left(), inner.top(), half, inner.height())
            b_box = QRectF(inner.left() + half + GAP, inner.top(), half, inner.height())
        a = fit_aspect(a_box, self.held.shape[1], self.held.shape[0])
        b = fit_aspect(b_box, bw, bh)
        # the pair as close as the view allows: each image against the gap, the pair centred
        if stacked:
            a.moveBottom(a_box.bottom())
            b.moveTop(b_box.top())
            shift = (inner.height() - (b.bottom() - a.top())) / 2 - (a.top() - inner.top())
            return a.translated(0, shift), b.translated(0, shift)
        a.moveRight(a_box.right())
        b.moveLeft(b_box.left())
        shift = (inner.width() - (b.right() - a.left())) / 2 - (a.left() - inner.left())
        return a.translated(shift, 0), b.translated(shift, 0)

    @staticmethod
    def stacked(inner):
        """A above B gives the larger images (square ones: the half of the longer side, or the shorter side)."""
        return min(inner.width(), (inner.height() - GAP) / 2) > min((inner.width() - GAP) / 2, inner.height())

    def live_region(self, view_rect, a_rect, b_rect):
        """What B's vectors and labels may cover: the view, but A's side (or top) of it side by side."""
        if self.mode != SIDE:
            return view_rect
        if a_rect.bottom() <= b_rect.top():      # A above B
            top = a_rect.bottom() + GAP / 2
            return QRectF(view_rect.left(), top, view_rect.width(), view_rect.bottom() - top + 1)
        left = a_rect.right() + GAP / 2
        return QRectF(left, view_rect.top(), view_rect.right() - left + 1, view_rect.height())

    def line_x(self, b_rect):
        return b_rect.left() + self.split * b_rect.width()

    def near_line(self, b_rect, point):
        return self.mode == SPLIT and b_rect.top() <= point.y() <= b_rect.bottom() \
            and abs(point.x() - self.line_x(b_rect)) <= GRAB_PX

    # -- painting -----------------------------------------------------------------------------
    def paint_images(self, p, a_rect, b_rect):
        """A (and the difference map) over B, which the view has drawn already."""
        if self.mode == SIDE:
            p.drawImage(a_rect, self.held_image)
        elif self.mode == SPLIT:
            x = self.line_x(b_rect)
            p.save()
            p.setClipRect(QRectF(b_rect.left(), b_rect.top(), x - b_rect.left(), b_rect.height()))
            p.drawImage(b_rect, self.held_image)
            p.restore()
        elif self.over_image is not None:
            p.drawImage(b_rect, self.over_image)

    def paint_marks(self, p, labels, font, a_rect, b_rect):
        """The split line and its handle, the captions A and B, the difference map's legend."""
        font = QFont(font)
        font.setBold(True)
        p.save()
        if self.mode == SPLIT:
            x = self.line_x(b_rect)
            top, bottom = QPointF(x, b_rect.top()), QPointF(x, b_rect.bottom())
            p.setPen(QPen(QColor(0, 0, 0), 4))
            p.drawLine(top, bottom)
            p.setPen(QPen(QColor(255, 255, 255), 2))
            p.drawLine(top, bottom)
            handle = QRectF(x - 7, b_rect.center().y() - 18, 14, 36)
            p.setBrush(QColor(255, 255, 255))
            p.setPen(QPen(QColor(0, 0, 0), 1.5))
            p.drawRoundedRect(handle, 4, 4)
            labels.avoid(handle)
        p.restore()
        pad = 6
        if self.mode == SIDE:
            captions = [(a_rect, "A (held)", Qt.AlignLeft), (b_rect, "B (live)", Qt.AlignLeft)]
        elif self.mode == SPLIT:
            captions = [(b_rect, "A (held)", Qt.AlignLeft), (b_rect, "B (live)", Qt.AlignRight)]
        else:
            captions = [(b_rect, "|A − B|" if self.over is not None else
                         "|A − B|: A and B need the same density", Qt.AlignLeft)]
        for rect, text, align in captions:
            labels.fixed_text(p, rect.adjusted(pad, pad, -pad, -pad), f" {text} ", CAPTION, font,
                              align | Qt.AlignTop, CAPTION_BACK)
        if self.mode == DIFFERENCE and self.over is not None:
            rows = [(QColor.fromRgbF(*rgb), text, QColor(240, 240, 240)) for rgb, text in self.legend]
            legend_font = QFont(font)
            legend_font.setBold(False)
            labels.legend(rows, legend_font)


class SplitDrag(QObject):
    """Dragging the split line (installed after the image's own drag, so it is asked first)."""

    def __init__(self, view, compare_of, set_split, parent=None):
        super().__init__(parent)
        self.view, self.compare_of, self.set_split = view, compare_of, set_split
        self.grabbed = False
        view.installEventFilter(self)

    def eventFilter(self, obj, event):
        kind = event.type()
        if kind not in (QEvent.MouseButtonPress, QEvent.MouseMove, QEvent.MouseButtonRelease):
            return False
        compare = self.compare_of()
        if compare is None or compare.mode != SPLIT or self.view.array() is None:
            self.grabbed = False
            return False
        rect = self.view.image_rect()
        if kind == QEvent.MouseButtonPress and event.button() == Qt.LeftButton:
            self.grabbed = compare.near_line(rect, event.position())
            return self.grabbed
        if kind == QEvent.MouseMove:
            if self.grabbed:
                x = event.position().x()
                self.set_split(min(1.0, max(0.0, (x - rect.left()) / max(1.0, rect.width()))))
                return True
            near = compare.near_line(rect, event.position())
            self.view.setCursor(Qt.SplitHCursor if near else Qt.CrossCursor)
            return False
        if kind == QEvent.MouseButtonRelease and event.button() == Qt.LeftButton and self.grabbed:
            self.grabbed = False
            return True
        return False
