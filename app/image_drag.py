"""Drag a sphere or a light in the image: it moves in the plane parallel to the canvas and stays
under the pointer (with Shift, up and down the screen moves it toward or away from the eye); its
fields follow, and one drag is one undo step. A press that does not move still clicks the pixel.
A light is taken where it projects into the image (its marker), a sphere where it is seen."""
import itertools

from PySide6.QtCore import QEvent, QObject, Qt

from rayscope.core.explain.picking import dragged, light_at, sphere_at

START_PX = 4          # the pointer moves this far (screen pixels) before a press becomes a drag
LIGHT_REACH_PX = 14   # how near a light's marker a press takes the light
_drags = itertools.count(1)


class ImageDrag(QObject):
    def __init__(self, view, document, parent=None):
        super().__init__(parent)
        self.view, self.document = view, document
        self.press = None             # (screen point, path, start position, camera) of the press
        self.key = None               # the drag's undo merge key, while dragging
        view.installEventFilter(self)

    def active(self):
        return self.key is not None

    def eventFilter(self, obj, event):
        kind = event.type()
        if kind == QEvent.MouseButtonPress and event.button() == Qt.LeftButton:
            self.press = self._target(event.position())
        elif kind == QEvent.MouseMove and self.press is not None and event.buttons() & Qt.LeftButton:
            return self._moved(event)
        elif kind == QEvent.MouseButtonRelease and event.button() == Qt.LeftButton:
            dragging, self.press, self.key = self.key is not None, None, None
            return dragging
        return False

    def _target(self, point):
        scene = self.document.scene
        if scene is None or self.view.array() is None or not self.view.image_rect().contains(point):
            return None
        x, y = self.view.to_image(point)
        reach = LIGHT_REACH_PX * scene.camera.density / max(1.0, self.view.image_rect().width())
        k = light_at(scene, x, y, reach)
        if k is not None:
            return point, f"light_source[{k}].position", scene.lights[k].P, scene.camera
        k = sphere_at(scene, x, y)
        if k is not None:
            return point, f"sphere[{k}].center", scene.spheres[k].center, scene.camera
        return None

    def _moved(self, event):
        point, path, start, camera = self.press
        delta = event.position() - point
        if self.key is None and abs(delta.x()) + abs(delta.y()) < START_PX:
            return False
        if self.key is None:
            self.key = ("drag", path, next(_drags))
        scale = camera.density / self.view.image_rect().width()       # image pixels per screen pixel
        depth = bool(event.modifiers() & Qt.ShiftModifier)
        moved = dragged(camera, start, delta.x() * scale, delta.y() * scale, depth)
        self.document.set_value(path, tuple(round(c, 3) for c in moved), self.key)
        return True
