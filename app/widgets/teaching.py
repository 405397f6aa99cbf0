"""The teaching tools of the window: the clicked pixel (inspector panel, vectors over the image,
side view, following every edit, Pin Q), the term views and the difference view, the pixel grid
and the antialiasing choice; presentation mode lives in presentation.py."""
from PySide6.QtCore import QObject, Qt, QTimer
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QComboBox, QLabel

from rayscope.core.explain.ray_tree import inspect_pixel

from rayscope.app.widgets.algorithm import Algorithm
from rayscope.app.widgets.canvas_grid import CanvasGrid
from rayscope.app.widgets.derivation import Derivation
from rayscope.app.widgets.inspector import Inspector
from rayscope.app.widgets.methods import label
from rayscope.app.widgets.overlay import Overlay
from rayscope.app.widgets.plots import Lobe, Profile, on_screen
from rayscope.app.widgets.presentation import Presentation
from rayscope.core.explain.projection import pixel_now, pixel_of_canvas
from rayscope.app.widgets.side_view import SideView
from rayscope.app.widgets.tradeoff import Tradeoff
from rayscope.core.explain import difference as D
from rayscope.core.explain.term_views import DIFFERENCE, FULL, legend, normalizing_factor, scalable, view, view_names

AA_CHOICES = ["auto", "off", "2×2", "3×3", "4×4"]


class Teaching(QObject):
    def __init__(self, window):
        super().__init__(window)
        self.w = window
        self.pixel = None            # (i, j) clicked
        self.tree = None
        self.terms = None
        # the clicked pixel's panels, tabbed under the scene text in this order; then the scene's speed chart
        self.inspector, self.side, self.algorithm = Inspector(), SideView(), Algorithm()
        self.derivation, self.profile, self.lobe, self.tradeoff = Derivation(), Profile(), Lobe(), Tradeoff(window)
        panels = [("Inspector", self.inspector, "inspector"), ("Side view", self.side, "side"),
                  ("Algorithm", self.algorithm, "algorithm"), ("R", self.derivation, "derivation"),
                  ("Profile", self.profile, "profile"), ("Lobe", self.lobe, "lobe"), ("Speed", self.tradeoff, "tradeoff")]
        docks = [window._dock(title, widget, Qt.RightDockWidgetArea, name) for title, widget, name in panels]
        (self.dock, self.side_dock, self.algorithm_dock, self.derivation_dock, self.profile_dock, self.lobe_dock,
         self.tradeoff_dock) = docks
        window.splitDockWidget(window.editor_dock, self.dock, Qt.Vertical)
        for before, after in zip(docks, docks[1:]):
            window.tabifyDockWidget(before, after)
        self.tradeoff_dock.visibilityChanged.connect(self.tradeoff.visibility_changed)
        self.algorithm.stepChanged.connect(lambda: self.tree is not None and self._show_overlay())
        # the tab's visibility settles after the signal: look again once the event loop has laid it out
        self.algorithm_dock.visibilityChanged.connect(lambda visible: QTimer.singleShot(0, self._algorithm_shown))
        self.profile_dock.visibilityChanged.connect(lambda visible: self._want_terms())
        self.lobe_dock.visibilityChanged.connect(lambda visible: self.draw_plots())
        self.dock.raise_()
        self.views = QComboBox()
        self.views.setMinimumWidth(200)
        self.views.setToolTip("Show the full image or one term of the lighting model")
        bar = window.addToolBar("View")
        bar.setObjectName("views")
        bar.addWidget(QLabel("  Show: "))
        bar.addWidget(self.views)
        self.normalize = QAction("Normalize", window)
        self.normalize.setCheckable(True)
        self.normalize.setToolTip("Brighten a term or light view so that its brightest pixel is white "
                                  "(the factor is shown on the image)")
        self.normalize.toggled.connect(lambda on: self.terms is not None and self.showing_terms() and self._show_terms())
        bar.addAction(self.normalize)
        self.normalize.setEnabled(False)          # only for a term or light view
        self.aa = QComboBox()
        self.aa.addItems(AA_CHOICES)
        self.aa.setToolTip("Antialiasing: auto adds 2×2 and 3×3 passes while each takes under 2 s")
        bar.addWidget(QLabel("  Antialiasing: "))
        bar.addWidget(self.aa)
        self.aa.currentTextChanged.connect(self._aa_changed)
        self.pin = QAction("Pin Q", window)
        self.pin.setCheckable(True)
        self.pin.setToolTip("Keep the inspector on the clicked surface point Q while the eye moves "
                            "(slides 11-14: watch R·V and the specular term change at one point)")
        self.pin.toggled.connect(self._pin_toggled)
        bar.addAction(self.pin)
        self.pin.setEnabled(False)                # until a pixel that sees a sphere is clicked
        self.pinned = None                 # the surface point Q held by Pin Q
        self.camera = None                 # the camera the clicked pixel was seen with
        self.whole = QAction("Whole tree", window)
        self.whole.setCheckable(True)
        self.whole.setToolTip("Draw N, L, R and V at every hit of the clicked pixel's ray tree (refracted, "
                              "totally reflected and mirror hits too), each labelled with its ray's depth")
        self.whole.toggled.connect(lambda on: self.tree is not None and self._show_overlay())
        bar.addAction(self.whole)
        self.grid = QAction("Pixel grid", window)
        self.grid.setCheckable(True)
        self.grid.setShortcut(QKeySequence("Ctrl+G"))
        self.grid.setToolTip("Slide 25: the canvas window, its pixels, P(i, j) and Δw (Ctrl+G)")
        self.grid.toggled.connect(lambda on: self._show_grid())
        bar.addAction(self.grid)
        self.presentation = Presentation(window, self)
        bar.addAction(self.presentation.action)
        window.view_menu.addSeparator()
        window.view_menu.addAction(self.presentation.action)
        window.view_menu.addAction(self.grid)
        window.view_menu.addAction(self.dock.toggleViewAction())
        window.view_menu.addAction(self.side_dock.toggleViewAction())
        window.view_menu.addAction(self.algorithm_dock.toggleViewAction())
        window.view_menu.addAction(self.derivation_dock.toggleViewAction())
        window.view_menu.addAction(self.tradeoff_dock.toggleViewAction())
        window.view_menu.addAction(self.profile_dock.toggleViewAction())
        window.view_menu.addAction(self.lobe_dock.toggleViewAction())
        self._fill_views(window.document.scene)
        self.views.currentTextChanged.connect(self._view_changed)
        window.document.sceneChanged.connect(self._scene_changed)
        window.render.termsReady.connect(self._terms_ready)
        window.render.differenceReady.connect(self._difference_ready)

    # -- the clicked pixel --------------------------------------------------------------
    def click(self, x, y):
        scene = self.w.document.scene
        if scene is None:
            return None
        pixel = pixel_of_canvas(scene.camera, x, y)
        if pixel is not None:
            self.inspect(*pixel)
        return pixel

    def inspect(self, i, j, show_panel=True, clicked=True):
        """Show pixel (i, j)'s ray tree in the panel and its vectors over the image; a click
        (not an edit's follow-up) also moves a pin to the new hit point."""
        scene = self.w.document.scene
        self.pixel, self.camera = (i, j), scene.camera
        method, precision = self.w.render.method
        self.tree = inspect_pixel(scene, i, j, aa=self.aa_level() or 1, method=method, precision=precision)
        hit = self.tree["ray"]["hit"]
        if clicked:
            self.pin.setEnabled(hit is not None)
            if hit is None:
                self.pin.setChecked(False)
            self.pinned = hit["Q"] if hit and self.pin.isChecked() else None
        self._show_grid()
        self.inspector.show_tree(self.tree)
        self.side.show_tree(scene, self.tree)
        self.derivation.show_tree(self.tree)
        self.algorithm.show_tree(scene, self.tree)
        self.draw_plots()
        self._show_overlay()
        if show_panel and not self._a_pixel_view_on_screen():      # else the view the user chose stays
            shown = not self.dock.isHidden()
            self.dock.show()
            self.dock.raise_()
            if not shown and self.presentation.on():
                self.presentation.fit_column()
        return self.tree

    def _a_pixel_view_on_screen(self):
        """One of the clicked pixel's views (side view, algorithm, derivation, plots) is on screen."""
        return any(map(on_screen, (self.inspector, self.side, self.algorithm, self.derivation, self.profile, self.lobe)))

    def _algorithm_shown(self):
        if self.tree is not None:
            self._show_overlay()

    def stepping(self):
        """The algorithm's tab is on screen (a tab behind another still says isVisible)."""
        return on_screen(self.algorithm)

    def _show_overlay(self):
        """The vectors of the clicked pixel; while the algorithm is on screen, only its step's (in
        the side view too)."""
        step = self.algorithm.overlay() if self.stepping() else None
        self.w.view.overlay = step or Overlay(self.w.document.scene, self.tree, self.whole.isChecked())
        self.side.highlight = step.names if step else None
        self.w.view.update()
        self.side.update()

    def aa_level(self):
        """The chosen antialiasing, None for auto."""
        text = self.aa.currentText()
        return None if text == AA_CHOICES[0] else 1 if text == "off" else int(text[0])

    def _aa_changed(self, text):
        self.w.render.set_aa(self.aa_level())
        self.reinspect()                      # the board lists the pixel's samples

    def reinspect(self):
        """The clicked pixel again, after a change of method or antialiasing."""
        if self.pixel is not None and self.w.render.is_ready:
            self.inspect(*self.pixel, show_panel=False, clicked=False)

    def _show_grid(self):
        scene = self.w.document.scene
        had = self.w.view.grid is not None
        self.w.view.grid = CanvasGrid(scene.camera, self.pixel) if self.grid.isChecked() and scene else None
        if had or self.w.view.grid is not None:     # a paint less per slider event with the grid off
            self.w.view.update()

    def _pin_toggled(self, on):
        hit = self.tree["ray"]["hit"] if self.tree else None
        self.pinned = hit["Q"] if on and hit else None

    def _scene_changed(self, scene):
        """The panel follows the sliders: the same pixel, or with a new density the same canvas
        point, or with Pin Q the pixel that now sees Q."""
        self._fill_views(scene)
        if self.pixel is not None and self.w.render.is_ready:
            pixel = pixel_now(self.camera, scene.camera, self.pixel, self.pinned)
            if pixel is not None:
                self.inspect(*pixel, show_panel=False, clicked=False)
            else:
                self.pixel, self.tree, self.w.view.overlay = None, None, None
                self.inspector.clear("Q is not seen from here (outside the image); move back or click again."
                                     if self.pinned else "The clicked point is outside the new image; click again.")
        self._show_grid()

    # -- term views -----------------------------------------------------------------------
    def _fill_views(self, scene):
        if scene is None:
            return
        names = view_names(len(scene.lights))
        if [self.views.itemText(k) for k in range(self.views.count())] == names:
            return
        current = self.views.currentText()
        self.views.blockSignals(True)
        self.views.clear()
        self.views.addItems(names)
        self.views.setCurrentText(current if current in names else FULL)
        self.views.blockSignals(False)
        if self.views.currentText() != current:
            self._view_changed(self.views.currentText())

    def current_view(self):
        return self.views.currentText() or FULL

    def showing_terms(self):
        return self.current_view() != FULL

    def _want_terms(self):
        """The terms are rendered for a term view, and for the scanline profile when it is on screen."""
        self.w.render.set_want_terms(self.current_view() not in (FULL, DIFFERENCE) or self.profile.shown())
        self.draw_plots()

    def draw_plots(self):
        """The plots of the clicked pixel, drawn only when on screen (matplotlib is not free)."""
        if self.tree is None:
            return
        if self.lobe.shown():
            self.lobe.show_tree(self.tree)
        if self.profile.shown() and self.terms is not None and self.pixel[1] < self.terms.shape[0] \
                and self.terms.shape[1] == self.w.document.scene.camera.density:
            self.profile.show_row(self.terms, self.pixel)

    def _view_changed(self, name):
        self._want_terms()
        self.w.render.set_want_difference(name == DIFFERENCE)
        self.normalize.setEnabled(scalable(name))
        if name == FULL:
            self.w.view.legend = []
            if self.w.render.last_image is not None:
                self.w.view.set_array(self.w.render.last_image)
        elif name != DIFFERENCE and self.terms is not None:
            self._show_terms()

    def _terms_ready(self, terms):
        self.terms = terms
        self.draw_plots()
        if self.showing_terms() and self.current_view() != DIFFERENCE:
            self._show_terms()

    def _difference_ready(self, image, reference):
        """Show > difference: the heat map of the method's image against float64 robust's."""
        if self.current_view() != DIFFERENCE:
            return
        diff = D.difference(image, reference)
        self.w.view.legend = legend(DIFFERENCE)
        self.w.view.set_array(D.heat(diff))
        self.w.statusBar().showMessage(D.summary(diff, label(*self.w.render.method)))

    def _show_terms(self):
        scene, name = self.w.render.scene, self.current_view()
        level = scene.max_trace_level if scene else 5
        factor = normalizing_factor(self.terms, name) if self.normalize.isChecked() and scalable(name) else 1.0
        self.w.view.legend = legend(name, level, factor)
        self.w.view.set_array(view(self.terms, name, level, factor))
