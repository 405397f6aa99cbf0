"""What is drawn over the image: the inspected pixel's vectors N, L, R, V (or, while the algorithm's
tab is on screen, only its step's, in the side view too), the pixel grid of slide 25, and the
selected sphere's outline. Its controls: Whole tree, Pixel grid, Vectors (hide the drawing,
the pixel stays inspected; it hides the lights' markers too) and Legend (the keys drawn)."""
from PySide6.QtCore import QObject, QTimer
from PySide6.QtGui import QAction, QKeySequence

from rayscope.core.explain.projection import sphere_outline
from rayscope.core.scene import paths
from rayscope.app.widgets.canvas_grid import CanvasGrid
from rayscope.app.widgets.light_marks import LightMarks
from rayscope.app.widgets.overlay import Overlay, light_of_view
from rayscope.app.widgets.plots import on_screen


def _toggle(parent, text, tip, checked=False, shortcut=None):
    action = QAction(text, parent)
    action.setCheckable(True)
    action.setChecked(checked)
    action.setToolTip(tip)
    if shortcut:
        action.setShortcut(QKeySequence(shortcut))
    return action


class ImageMarks(QObject):
    def __init__(self, view, document, pixel, display, algorithm, side, parent=None):
        super().__init__(parent)
        self.view, self.document, self.pixel = view, document, pixel
        self.display = display           # its "light k alone" draws only light k's vectors
        display.changed.connect(lambda name: self.draw_vectors())
        self.algorithm, self.side = algorithm, side
        self.selected = None             # the object key chosen in the list
        self.outline_shape = None        # (camera, centre, radius) of the outline shown
        self.whole = _toggle(self, "Whole tree", "Draw N, L, R and V at every hit of the clicked pixel's ray "
                             "tree (refracted, totally reflected and mirror hits too), each labelled with its depth")
        self.grid = _toggle(self, "Pixel grid", "Slide 25: the canvas window, its pixels, P(i, j) and Δw (Ctrl+G)",
                            shortcut="Ctrl+G")
        self.vectors = _toggle(self, "Vectors", "Show or hide the vectors and the lights' markers drawn over the "
                               "image; the pixel stays inspected (Ctrl+H)", checked=True, shortcut="Ctrl+H")
        self.legend = _toggle(self, "Legend", "Show or hide the key of what is drawn over the image and of a term "
                              "view's colors; beside the image where there is room, else over a tenth of it at "
                              "most, never over the vectors (Ctrl+L)", checked=True, shortcut="Ctrl+L")
        self.legend.toggled.connect(self.show_legend)
        for action in (self.whole, self.vectors):
            action.toggled.connect(lambda on: self.draw_vectors())
        self.vectors.toggled.connect(lambda on: self.draw_lights())
        self.grid.toggled.connect(lambda on: self.draw_grid())
        pixel.changed.connect(lambda tree: (self.draw_vectors(), self.draw_grid()))
        document.sceneChanged.connect(lambda scene: (self.draw_grid(), self.draw_outline(), self.draw_lights()))
        algorithm.stepChanged.connect(self.draw_vectors)
        self.draw_lights()

    def stepping(self):
        """The algorithm's tab is on screen (a tab behind another still says isVisible)."""
        return on_screen(self.algorithm)

    def algorithm_shown(self):
        # the tab's visibility settles after the signal: look again once the event loop has laid it out
        QTimer.singleShot(0, self.draw_vectors)

    def draw_vectors(self):
        tree = self.pixel.tree
        step = self.algorithm.overlay() if tree is not None and self.stepping() else None
        if tree is None or not self.vectors.isChecked():
            self.view.overlay = None
        else:
            light = light_of_view(self.display.current())
            self.view.overlay = step or Overlay(self.document.scene, tree, self.whole.isChecked(), light)
        self.side.highlight = step.names if step else None
        self.view.update()
        self.side.update()

    def show_legend(self, on):
        self.view.show_legend = on
        self.view.update()
        self.side.update()

    def draw_grid(self):
        scene = self.document.scene
        had = self.view.grid is not None
        self.view.grid = CanvasGrid(scene.camera, self.pixel.pixel) if self.grid.isChecked() and scene else None
        if had or self.view.grid is not None:     # a paint less per slider event with the grid off
            self.view.update()

    def draw_lights(self):
        scene = self.document.scene
        marks = LightMarks(scene) if scene is not None and self.vectors.isChecked() else None
        had = self.view.lights is not None
        self.view.lights = marks if marks is not None and marks.places else None
        if had or self.view.lights is not None:   # a paint less per slider event where no light shows
            self.view.update()

    def select(self, key):
        self.selected = key
        self.draw_outline()

    def draw_outline(self):
        key, scene = self.selected, self.document.scene
        sphere = None
        if key and scene is not None and paths.parse(key).kind == "sphere" and paths.exists(scene, key):
            sphere = paths.value(scene, key)
        shape = None if sphere is None else (scene.camera, sphere.center, sphere.radius)
        if shape != self.outline_shape:         # a finish slider moves nothing: no new outline
            self.outline_shape = shape
            self.view.set_outline([] if shape is None else sphere_outline(scene.camera, sphere))
