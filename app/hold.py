"""A/B compare: "Hold this look" keeps the image on screen and the scene text that made it as A;
the view then shows A with the live image B (side by side, split by a line the user drags, or
as the difference map; compare_view.py draws them), and the clicked pixel is explained in A too,
by the same core inspect as B's, from A's held scene. The hold lives here only: it survives
every edit until Release A, and is never written into the scene text or any file.

Nothing here waits for a render: A is the array already on screen (a pass still coming of the
same request replaces it when it arrives), and a pixel's tree is the inspector's one-pixel trace.
"""
import numpy as np
from PySide6.QtCore import QObject, Qt, Signal
from PySide6.QtGui import QAction, QActionGroup, QKeySequence
from PySide6.QtWidgets import QComboBox, QMenu

from rayscope.app.widgets.compare_view import DIFFERENCE, MODES, SIDE, SPLIT, Compare, SplitDrag
from rayscope.core.explain import difference as D
from rayscope.core.explain.projection import pixel_now
from rayscope.core.explain.ray_tree import inspect_pixel
from rayscope.core.explain.term_views import FULL
from rayscope.core.scene.reader import read_scene

HOLD_KEY, RELEASE_KEY = "Ctrl+Shift+H", "Ctrl+Shift+R"


class Hold(QObject):
    changed = Signal(bool)          # held or not (A taken, released)
    heldTree = Signal(object)       # A's ray tree of the inspected pixel, or None
    status = Signal(str)

    def __init__(self, view, document, render, pixel, display, parent=None):
        super().__init__(parent)
        self.view, self.document, self.render, self.pixel = view, document, render, pixel
        self.display = display          # what the view shows (a term view's A follows its passes too)
        self.text = self.scene = self.image = None
        self.generation = None          # A's render request while its passes may still come
        self.mode, self.split = SIDE, 0.5
        self.tree = None                # A's tree of the inspected pixel
        self.tree_key = None
        self.hold = QAction("Hold this look", self)
        self.hold.setIconText("Hold A")
        self.hold.setShortcut(QKeySequence(HOLD_KEY))
        self.hold.setToolTip(f"Keep this image and its scene text as A, to compare with what you change ({HOLD_KEY})")
        self.hold.triggered.connect(self.take)
        self.release = QAction("Release A", self)
        self.release.setShortcut(QKeySequence(RELEASE_KEY))
        self.release.setToolTip(f"Let go of the held look A: the view shows the live image alone ({RELEASE_KEY})")
        self.release.triggered.connect(self.let_go)
        self.toggle = QAction("Hold A", self)          # the toolbar's: on holds, off releases
        self.toggle.setCheckable(True)
        self.toggle.setToolTip(f"Hold this look as A to compare with what you change ({HOLD_KEY}); "
                               f"again to release it ({RELEASE_KEY})")
        self.toggle.triggered.connect(lambda on: self.take() if on else self.let_go())
        self.modes = QComboBox()
        self.modes.setSizeAdjustPolicy(QComboBox.AdjustToContents)
        self.modes.setToolTip("How A and B are shown: side by side, split by a line you drag, or where they differ")
        self.mode_group = QActionGroup(self)
        self.mode_actions = {}
        for mode, (short, long) in MODES.items():
            self.modes.addItem(short, mode)
            action = QAction(f"{short}: {long}", self.mode_group)
            action.setCheckable(True)
            action.triggered.connect(lambda checked=False, m=mode: self.set_mode(m))
            self.mode_actions[mode] = action
        self.mode_actions[SIDE].setChecked(True)
        self.modes.currentIndexChanged.connect(lambda k: self.set_mode(self.modes.itemData(k)))
        self.drag = SplitDrag(view, lambda: view.compare, self.set_split, self)
        view.arrayChanged.connect(self._b_changed)
        render.imageReady.connect(self._pass)
        pixel.changed.connect(self._explain)
        self._enable()

    def held(self):
        return self.image is not None

    def mode_menu(self):
        """The modes as a submenu (the View menu's), checked as the toolbar's box is."""
        menu = QMenu("Compare A and B", self.view)
        menu.addActions(list(self.mode_actions.values()))
        return menu

    # -- telling ---------------------------------------------------------------------------------
    def take(self):
        """The image on screen and its scene text become A (a hold taken again replaces A)."""
        image = self.view.array()
        if image is None or self.document.parsed is None:
            self.status.emit("Nothing to hold yet: wait for the first image.")
            return False
        self.image = image.copy()
        self.text = self.document.parsed.text           # the text of the last good scene: what the image is
        self.scene = read_scene(self.text, self.document.name).scene
        self.generation = None if self.render.done else self.render.generation
        self.tree_key = None
        self._enable()
        self._show()
        self.changed.emit(True)
        self._explain(self.pixel.tree)
        self.status.emit(f"Holding this look as A ({self.image.shape[1]} x {self.image.shape[0]}): "
                         f"change the scene and compare; {RELEASE_KEY} releases it")
        return True

    def let_go(self):
        if not self.held():
            return
        self.text = self.scene = self.image = self.tree = self.tree_key = self.generation = None
        self.view.setCursor(Qt.CrossCursor)               # (the split line's cursor may be on)
        self.view.setMouseTracking(False)
        self.view.set_compare(None)
        self._enable()
        self.changed.emit(False)
        self.heldTree.emit(None)
        self.status.emit("A released")

    def set_mode(self, mode):
        if mode not in MODES or mode == self.mode and self.modes.currentData() == mode:
            return
        self.mode = mode
        self.modes.setCurrentIndex(self.modes.findData(mode))
        self.mode_actions[mode].setChecked(True)
        if self.held():
            self._show()

    def set_split(self, split):
        self.split = min(1.0, max(0.0, float(split)))
        if self.held() and self.view.compare is not None:
            self.view.compare.split = self.split
            self.view.update()

    # -- reacting --------------------------------------------------------------------------------
    def _show(self):
        """Put A (and in difference mode the map of |A - B|) into the view."""
        over, b = None, self.view.array()
        if self.mode == DIFFERENCE and b is not None and b.shape == self.image.shape:
            diff = D.difference(self.image, b)
            over = D.heat(diff)
            n, total, worst = D.off(diff)
            self.status.emit(f"A against B: {n} of {total} pixels differ by more than 1/255 "
                             f"({100.0 * n / max(1, total):.2f} %), the largest {worst}/255")
        elif self.mode == DIFFERENCE and b is not None:
            self.status.emit(f"A is {self.image.shape[1]} x {self.image.shape[0]} pixels and B "
                             f"{b.shape[1]} x {b.shape[0]}: their difference needs the same density")
        self.view.setMouseTracking(self.mode == SPLIT)
        self.view.set_compare(Compare(self.image, self.mode, self.split, over, D.legend()))

    def _b_changed(self):
        if self.held() and self.mode == DIFFERENCE:
            self._show()

    def _pass(self, image, info):
        """A pass of A's own request, still coming when A was taken: the better image of A."""
        if self.generation is None or info.generation != self.generation:
            return
        if self.display.current() == FULL and image.shape == self.image.shape:
            self.image = np.array(image, copy=True)
            self._show()
        if info.final:
            self.generation = None

    def _explain(self, tree):
        """A's tree of the pixel B's tree explains: the same canvas point, from A's scene."""
        if not self.held() or tree is None or self.pixel.pixel is None or self.pixel.camera is None:
            self.tree, self.tree_key = None, None
            self.heldTree.emit(None)
            return
        at = pixel_now(self.pixel.camera, self.scene.camera, self.pixel.pixel)
        method, precision = self.pixel.method
        key = (at, self.pixel.method, self.pixel.aa)
        if key == self.tree_key:
            return
        self.tree_key = key
        self.tree = None if at is None else inspect_pixel(self.scene, *at, aa=self.pixel.aa, method=method,
                                                          precision=precision)
        self.heldTree.emit(self.tree)

    def _enable(self):
        held = self.held()
        self.toggle.setChecked(held)
        self.release.setEnabled(held)
        self.modes.setEnabled(held)
        for action in self.mode_actions.values():
            action.setEnabled(held)
        self.hold.setText("Hold this look again" if held else "Hold this look")
