"""Slide 25 over the image: the canvas window with its corners' coordinates, the pixel grid, and
the clicked pixel's canvas point P(i, j) with the pixel size Δw = screen_size / density."""
from PySide6.QtCore import QPointF, QRectF
from PySide6.QtGui import QColor, QFont, QPen

from rayscope.core.explain.projection import canvas_point
from rayscope.core.scene.writer import number

MIN_CELL_PX = 6            # grid lines closer than this on screen would be a grey wash: every k-th


def grid_step(density, image_px):
    """Draw every k-th pixel line, so that lines are at least MIN_CELL_PX apart on screen."""
    cell = image_px / density
    return next((k for k in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000) if cell * k >= MIN_CELL_PX), density)


class CanvasGrid:
    def __init__(self, camera, pixel=None):
        self.camera, self.pixel = camera, pixel

    def paint(self, p, view):
        cam = self.camera
        d, s = cam.density, cam.screen_size
        r = view.image_rect()
        k = grid_step(d, r.width())
        p.setPen(QPen(QColor(255, 255, 255, 70), 1))
        for n in range(0, d + 1, k):
            x = r.left() + n * r.width() / d
            y = r.top() + n * r.height() / d
            p.drawLine(QPointF(x, r.top()), QPointF(x, r.bottom()))
            p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y))
        font = QFont(p.font())
        font.setPointSize(max(11, view.window().font().pointSize() - 1))
        font.setBold(True)
        p.setFont(font)
        half = number(s / 2)
        self._text(p, r.topLeft() + QPointF(6, p.fontMetrics().ascent() + 4), f"(-{half}, +{half}): corner of pixel (0, 0)")
        bottom = f"(+{half}, -{half}): corner of pixel ({d - 1}, {d - 1})"
        self._text(p, r.bottomRight() - QPointF(p.fontMetrics().horizontalAdvance(bottom) + 10, 8), bottom)
        rows = [f"Δw = s / density = {number(s)} / {d} = {s / d:.4g}"] + ([f"grid: a line every {k} pixels"] if k > 1 else [])
        for n, text in enumerate(rows, 1):           # top right, under the corner's row
            at = QPointF(r.right() - p.fontMetrics().horizontalAdvance(text) - 10,
                         r.top() + p.fontMetrics().ascent() + 4 + n * (p.fontMetrics().height() + 4))
            self._text(p, at, text)
        if self.pixel is not None:
            i, j = self.pixel
            P = canvas_point(cam, i, j)
            c = view.to_widget(i + 0.5, j + 0.5)
            p.setPen(QPen(QColor(255, 230, 0), 2))
            p.drawRect(QRectF(view.to_widget(i, j), view.to_widget(i + 1, j + 1)))
            p.drawEllipse(c, 3, 3)
            label = f"P({i}, {j}) = ({P[0]:.4g}, {P[1]:.4g}, 0)"
            at = c + QPointF(10, -10)
            width = p.fontMetrics().horizontalAdvance(label)
            if at.x() + width > view.width() - 6:
                at.setX(c.x() - width - 14)
            if at.y() < p.fontMetrics().height():
                at.setY(c.y() + p.fontMetrics().height() + 8)
            self._text(p, at, label, QColor(255, 230, 0))

    def _text(self, p, at, text, color=QColor(255, 255, 255)):
        rect = p.fontMetrics().boundingRect(text)
        p.fillRect(QRectF(at.x() - 3, at.y() - rect.height() + 3, rect.width() + 8, rect.height() + 2), QColor(0, 0, 0, 170))
        p.setPen(color)
        p.drawText(at, text)
