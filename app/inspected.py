"""The inspected pixel: the one object that knows which pixel is explained, the surface point Q
that Pin Q holds, the method and antialiasing it is traced with, and its ray tree.

Built from the document and the render control, never from the window. Every panel that explains
the pixel listens to `changed`; none asks another panel. The tree follows every edit: the same
pixel, or with a new density the same canvas point, or with Pin Q the pixel that now sees Q.
"""
from PySide6.QtCore import QObject, Signal

from rayscope.core.explain.projection import pixel_now, pixel_of_canvas
from rayscope.core.explain.ray_tree import inspect_pixel

class InspectedPixel(QObject):
    changed = Signal(object)          # the ray tree, or None when no pixel is explained
    clicked = Signal(object)          # the same, when a click (not an edit's follow-up) chose the pixel
    cleared = Signal(str)             # why there is no tree now (a sentence for the panels)
    pinnable = Signal(bool)           # whether Pin Q can hold a point (the pixel sees a sphere)

    def __init__(self, document, render, parent=None):
        super().__init__(parent)
        self.document, self.render = document, render
        self.pixel = None             # (i, j)
        self.camera = None            # the camera the pixel was seen with
        self.tree = None
        self.pin = False              # Pin Q on
        self.pinned = None            # the surface point Q it holds
        self.method = render.method
        self.aa = 1                   # samples per axis the board lists
        document.sceneChanged.connect(self.follow)

    # -- asking ------------------------------------------------------------------
    def hit(self):
        """The first hit of the primary ray, or None (no pixel, or a miss)."""
        return self.tree.ray.hit if self.tree is not None else None

    def ready(self):
        """A click can be answered now (on a first start too: the inspector's code runs uncompiled)."""
        return self.render.can_inspect()

    # -- telling -----------------------------------------------------------------
    def click(self, x, y):
        """A click at image coordinates (x, y): the pixel there, explained."""
        scene = self.document.scene
        if scene is None or not self.ready():
            return None
        pixel = pixel_of_canvas(scene.camera, x, y)
        if pixel is not None:
            self.inspect(*pixel)
        return pixel

    def inspect(self, i, j, clicked=True):
        """Explain pixel (i, j); a click (not an edit's follow-up) also moves the pin to its hit."""
        scene = self.document.scene
        self.pixel, self.camera = (i, j), scene.camera
        method, precision = self.method
        self.tree = inspect_pixel(scene, i, j, aa=self.aa, method=method, precision=precision)
        if clicked:
            hit = self.hit()
            self.pinned = hit.Q if hit is not None and self.pin else None
            self.pinnable.emit(hit is not None)
        self.changed.emit(self.tree)
        if clicked:
            self.clicked.emit(self.tree)
        return self.tree

    def clear(self, why="Click a pixel of the image to see the ray tree behind its color."):
        self.pixel = self.tree = self.pinned = None
        self.changed.emit(None)
        self.cleared.emit(why)
        self.pinnable.emit(False)

    def set_pin(self, on):
        hit = self.hit()
        self.pin = on
        self.pinned = hit.Q if on and hit is not None else None

    def set_method(self, method, precision):
        self.method = (method, precision)
        self.again()

    def set_aa(self, aa):
        self.aa = aa
        self.again()

    def again(self):
        """The same pixel once more (a change of method or antialiasing)."""
        if self.pixel is not None and self.ready() and self.document.scene is not None:
            self.inspect(*self.pixel, clicked=False)

    def follow(self, scene):
        if self.pixel is None or not self.ready():
            return
        pixel = pixel_now(self.camera, scene.camera, self.pixel, self.pinned)
        if pixel is not None:
            self.inspect(*pixel, clicked=False)
            return
        self.pixel = self.tree = None
        self.changed.emit(None)
        self.cleared.emit("Q is not seen from here (outside the image); move back or click again."
                          if self.pinned else "The clicked point is outside the new image; click again.")
