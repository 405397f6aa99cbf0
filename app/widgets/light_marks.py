"""A marker where each light projects into the image (a light in front of the eye): a small sun
in the light's color, labelled "light k", which a press takes to drag the light (image_drag.py).
A light behind the eye, or outside the image, has none; the side view shows where it is."""
import math

from PySide6.QtCore import QPointF, QRectF
from PySide6.QtGui import QColor, QPen

from rayscope.app.widgets.overlay import label_font, scale
from rayscope.core.explain.projection import to_pixel

RADIUS = 6         # the sun's disc, in points at normal type (grows with presentation's type)
RAYS = 8


def light_color(rgb):
    """The light's color at full brightness (a dim light is still seen), never black."""
    top = max(max(rgb), 1e-9)
    return QColor.fromRgbF(*(min(1.0, 0.25 + 0.75 * c / top) for c in rgb))


class LightMarks:
    def __init__(self, scene):
        self.places = []           # (k, image pixel (x, y), Ip) of each light in the image
        d = scene.camera.density
        for k, light in enumerate(scene.lights):
            at = to_pixel(scene.camera, light.P)
            if at is not None and 0 <= at[0] <= d and 0 <= at[1] <= d:
                self.places.append((k, at, light.Ip))

    def paint(self, p, view):
        k = scale(view)
        r = RADIUS * k
        font = label_font(p, view)
        for n, (x, y), rgb in self.places:
            at = view.to_widget(x, y)
            color = light_color(rgb)
            p.setPen(QPen(QColor(0, 0, 0), 1.5 * k))
            p.setBrush(color)
            p.drawEllipse(at, r, r)
            p.setPen(QPen(color, 2 * k))
            for m in range(RAYS):
                a = 2 * math.pi * m / RAYS
                c, s = math.cos(a), math.sin(a)
                p.drawLine(QPointF(at.x() + 1.5 * r * c, at.y() + 1.5 * r * s),
                           QPointF(at.x() + 2.2 * r * c, at.y() + 2.2 * r * s))
            view.labels.avoid(QRectF(at.x() - 2.3 * r, at.y() - 2.3 * r, 4.6 * r, 4.6 * r))
            view.labels.text(f"light {n}", QPointF(at.x() + 2.3 * r, at.y()), QColor(255, 240, 160), font,
                             prefer=QPointF(1, -1))
