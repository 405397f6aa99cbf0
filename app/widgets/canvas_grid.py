"""Slide 25 over the image: the canvas window with its corners' coordinates, the pixel grid, and
the clicked pixel's canvas point P(i, j) with the pixel size Δw = screen_size / density. Its
labels go to the view's LabelLayer, placed with the overlay's."""
from PySide6.QtCore import QPointF, QRectF
from PySide6.QtGui import QColor, QFont, QPen

from rayscope.core.explain.projection import canvas_point
from rayscope.core.scene.writer import number

MIN_CELL_PX = 6            # grid lines closer than this on screen would be a grey wash: every k-th
WHITE, YELLOW = QColor(255, 255, 255), QColor(255, 230, 0)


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
        layer, back = view.labels, QColor(0, 0, 0, 170)
        half = number(s / 2)
        layer.text(f"(-{half}, +{half}): corner of pixel (0, 0)", r.topLeft(), WHITE, font, back, QPointF(1, 1))
        layer.text(f"(+{half}, -{half}): corner of pixel ({d - 1}, {d - 1})", r.bottomRight(), WHITE, font, back,
                   QPointF(-1, -1))
        rows = [f"Δw = s / density = {number(s)} / {d} = {s / d:.4g}"] + ([f"grid: a line every {k} pixels"] if k > 1 else [])
        for n, text in enumerate(rows):               # top right, one under the other
            layer.text(text, r.topRight() + QPointF(0, n * 1.6 * font.pointSize() * 1.4), WHITE, font, back,
                       QPointF(-1, 1))
        if self.pixel is not None:
            i, j = self.pixel
            P = canvas_point(cam, i, j)
            c = view.to_widget(i + 0.5, j + 0.5)
            box = QRectF(view.to_widget(i, j), view.to_widget(i + 1, j + 1))
            p.setPen(QPen(YELLOW, 2))
            p.drawRect(box)
            p.drawEllipse(c, 3, 3)
            layer.avoid(box.adjusted(-3, -3, 3, 3))
            layer.text(f"P({i}, {j}) = ({P[0]:.4g}, {P[1]:.4g}, 0)", c, YELLOW, font, back, QPointF(1, -1),
                       gap=box.width() / 2 + 6)
