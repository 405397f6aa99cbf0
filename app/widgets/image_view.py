"""The rendered image, scaled to fit with its aspect kept, crisp pixels when enlarged.

It draws, over the image, the outline of the selected sphere and whatever the overlay paints
(the vectors at a clicked pixel), and a held look A beside or over it (compare_view.py); a
click reports the pixel under the mouse. The grid's, the overlay's and the legend's labels are
placed together, last (label_paint.py): `drawn_labels` holds what the last paint wrote,
[(text, QRectF)] in the view's coordinates.
"""
from PySide6.QtCore import QPointF, QRectF, Qt, Signal
from PySide6.QtGui import QColor, QFont, QImage, QPainter, QPainterPath, QPainterPathStroker
from PySide6.QtWidgets import QSizePolicy, QWidget

from rayscope.app.widgets.label_paint import LabelLayer

OUTLINE = QColor(255, 200, 0)
BACKGROUND = QColor(32, 33, 36)
ROOM = 0.02               # the image leaves this share of the view's smaller side free around it,
ROOM_PX = (8, 16)         # within these bounds: room for an arrow's head at its edge (an arrow that
                          # points further out is drawn shorter; the image keeps the room a class needs)


def fit_aspect(box, w, h):
    """The largest rectangle of aspect w:h inside `box`, centred."""
    scale = max(1e-6, min(box.width() / w, box.height() / h))
    return QRectF(box.center().x() - w * scale / 2, box.center().y() - h * scale / 2, w * scale, h * scale)


def to_qimage(array):
    """A QImage over a uint8 (h, w, 3) array; the caller keeps the array alive with it."""
    h, w, _ = array.shape
    return QImage(array.data, w, h, array.strides[0], QImage.Format_RGB888)


class ImageView(QWidget):
    pixelClicked = Signal(float, float)      # pixel coordinates (x, y) of the click
    arrayChanged = Signal()                  # a new image is shown

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setSizePolicy(QSizePolicy.Expanding, QSizePolicy.Expanding)
        self._outline_cache = None       # (key, top left, QImage): see _paint_outline
        self.setMinimumSize(200, 200)
        self.setCursor(Qt.CrossCursor)
        self._array = None            # keeps the QImage's memory alive
        self._image = None
        self.outline = []             # pixel points of the selected sphere's silhouette
        self.overlay = None           # object with paint(painter, view) or None
        self.grid = None              # the canvas grid of slide 25 (same interface), or None
        self.lights = None            # the lights' markers (light_marks.LightMarks), or None
        self.legend = []              # what a term view's colors mean: [(rgb 0..1 or None, text)]
        self.show_legend = True       # the legends drawn (the View menu's Legend)
        self.message = ""             # shown centred when there is no image yet
        self.labels = LabelLayer()    # the labels of the paint under way
        self.drawn_labels = []        # the labels the last paint drew
        self.compare = None           # a held look A shown with this image (compare_view.Compare), or None
        # paintEvent covers every pixel, so Qt need not erase the view first: at every frame of a
        # drag that was one more fill of the whole view
        self.setAttribute(Qt.WA_OpaquePaintEvent)

    def set_array(self, array):
        self._array = array
        # converted once here, not at every paint: the raster engine scales RGB32 fastest
        self._image = to_qimage(array).convertToFormat(QImage.Format_RGB32)
        self.update()
        self.arrayChanged.emit()

    def array(self):
        return self._array

    def set_outline(self, points):
        self.outline = points
        self._outline_cache = None
        self.update()

    def set_compare(self, compare):
        self.compare = compare
        self._outline_cache = None            # B's place may have moved
        self.update()

    def set_message(self, text):
        self.message = text
        self.update()

    # -- geometry -------------------------------------------------------------------
    def room(self):
        """The free band around the image (px): an arrow at the image's edge pointing out of it,
        and its label, have room to be drawn."""
        return min(max(ROOM * min(self.width(), self.height()), ROOM_PX[0]), ROOM_PX[1])

    def image_rect(self):
        """Where the image is drawn: the largest square-aspect fit inside the room band, centred
        (beside a held look A, the right half's)."""
        if self._image is None:
            return QRectF()
        w, h = self._image.width(), self._image.height()
        room = self.room()
        if self.compare is not None:
            return self.compare.rects(self.width(), self.height(), room, (w, h))[1]
        return fit_aspect(QRectF(room, room, self.width() - 2 * room, self.height() - 2 * room), w, h)

    def held_rect(self):
        """Where the held look A is drawn: beside B side by side, over B's rect otherwise (empty
        without a hold)."""
        if self._image is None or self.compare is None:
            return QRectF()
        return self.compare.rects(self.width(), self.height(), self.room(),
                                  (self._image.width(), self._image.height()))[0]

    def to_widget(self, x, y):
        """Image pixel coordinates -> widget point."""
        r = self.image_rect()
        return QPointF(r.left() + x * r.width() / self._image.width(),
                       r.top() + y * r.height() / self._image.height())

    def to_image(self, point, rect=None):
        """Widget point -> image pixel coordinates, in the image drawn in `rect` (default: B's)."""
        r = rect if rect is not None else self.image_rect()
        return ((point.x() - r.left()) * self._image.width() / r.width(),
                (point.y() - r.top()) * self._image.height() / r.height())

    # -- events ---------------------------------------------------------------------
    def paintEvent(self, event):
        p = QPainter(self)
        self.labels = LabelLayer(self.show_legend, self.image_rect())
        if self._image is None:
            p.fillRect(self.rect(), BACKGROUND)
            p.setPen(QColor(220, 220, 220))
            p.drawText(self.rect(), Qt.AlignCenter, self.message)
            self.drawn_labels = []
            return
        r = self.image_rect()
        for margin in (QRectF(0, 0, self.width(), r.top() + 1), QRectF(0, r.bottom() - 1, self.width(), self.height()),
                       QRectF(0, 0, r.left() + 1, self.height()), QRectF(r.right() - 1, 0, self.width(), self.height())):
            p.fillRect(margin, BACKGROUND)            # around the image only: it covers the rest
        p.setRenderHint(QPainter.SmoothPixmapTransform, False)
        p.drawImage(r, self._image)
        if self.compare is not None:
            self.compare.paint_images(p, self.held_rect(), r)
        p.setRenderHint(QPainter.Antialiasing, True)
        p.setClipRect(r)
        if self.outline:
            self._paint_outline(p)
        if self.grid is not None:
            self.grid.paint(p, self)
        # the whole view (B's side of it beside A): arrows at the image's border stay visible
        region = QRectF(self.rect()) if self.compare is None else self.compare.live_region(QRectF(self.rect()),
                                                                                           self.held_rect(), r)
        p.setClipRect(region)
        if self.lights is not None:
            self.lights.paint(p, self)
        if self.overlay is not None:
            self.overlay.paint(p, self)
        p.setClipping(False)
        if self.compare is not None:
            self.compare.paint_marks(p, self.labels, self._label_font(), self.held_rect(), r)
        if self.legend:
            self._paint_legend(p)
        self.drawn_labels = self.labels.paint(p, region)

    def _paint_outline(self, p):
        """The outline's dashed 2 px line, drawn from an image made again only when the outline
        (set_outline) or the view's size changes: a slider drag repaints the view at every frame,
        and filling the antialiased dashes took 1.5 ms of each paint, the image 0.1-0.3 ms."""
        key = (self.width(), self.height(), self._image.width(), self._image.height(), self.devicePixelRatioF())
        if self._outline_cache is None or self._outline_cache[0] != key:
            r, w, h = self.image_rect(), self._image.width(), self._image.height()
            points = [QPointF(r.left() + x * r.width() / w, r.top() + y * r.height() / h) for x, y in self.outline]
            path = QPainterPath(points[0])
            for point in points[1:]:
                path.lineTo(point)
            stroker = QPainterPathStroker()
            stroker.setWidth(2)
            stroker.setDashPattern(Qt.DashLine)
            stroke = stroker.createStroke(path)
            box = stroke.boundingRect().toAlignedRect().adjusted(-1, -1, 1, 1)
            ratio = key[-1]
            image = QImage(box.size() * ratio, QImage.Format_ARGB32_Premultiplied)
            image.setDevicePixelRatio(ratio)
            image.fill(Qt.transparent)
            q = QPainter(image)
            q.setRenderHint(QPainter.Antialiasing, True)
            q.translate(-box.left(), -box.top())
            q.fillPath(stroke, OUTLINE)
            q.end()
            self._outline_cache = (key, box.topLeft(), image)
        p.drawImage(self._outline_cache[1], self._outline_cache[2])

    def _paint_legend(self, p):
        """The term view's legend (a swatch and a line per entry), placed where it covers no label."""
        font = self._label_font()
        rows = [(None if rgb is None else QColor.fromRgbF(*rgb), text, QColor(240, 240, 240)) for rgb, text in self.legend]
        self.labels.legend(rows, font, QColor(0, 0, 0, 190))

    def _label_font(self):
        font = QFont(self.font())
        font.setPointSize(max(11, self.window().font().pointSize() - 1))
        return font

    def mousePressEvent(self, event):
        if self._image is None or event.button() != Qt.LeftButton:
            return
        if self.image_rect().contains(event.position()):
            self.pixelClicked.emit(*self.to_image(event.position()))
        elif self.held_rect().contains(event.position()):       # A beside B: the same canvas point
            self.pixelClicked.emit(*self.to_image(event.position(), self.held_rect()))
