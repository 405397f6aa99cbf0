"""What the image view shows: the rendered image, one term of the lighting model ("Show"), or the
difference map of the chosen method against float64 robust. The only object that puts an image
into the view; the term views' choice (a combo box) and Normalize are its controls."""
from PySide6.QtCore import QEvent, QObject, Signal
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QComboBox, QLabel

from rayscope.core.explain import difference as D
from rayscope.core.explain.term_views import DIFFERENCE, FULL, legend, normalizing_factor, scalable, view, view_names
from rayscope.app.widgets.methods import label


EYE_BEHIND = ("The eye is behind the canvas (camera location z = {z:g} < 0): it looks away from the "
              "scene. Move it back to z > 0.")


class ImageDisplay(QObject):
    termsReady = Signal(object)       # the current scene's terms (the scanline profile reads them)
    status = Signal(str)              # a sentence for the status bar
    changed = Signal(str)             # the view shown: FULL or a term view's name

    def __init__(self, view_widget, document, render, parent=None):
        super().__init__(parent)
        self.view, self.document, self.render = view_widget, document, render
        self.terms = None
        self.name = FULL              # what the image shows: FULL, or a term view's name
        self.wanted = set()           # who wants the terms rendered besides a term view
        self.eye_behind = False
        self.notice = QLabel(view_widget)          # a sentence over the image (the eye behind the canvas)
        self.notice.setWordWrap(True)
        self.notice.setStyleSheet("background: rgba(255, 244, 200, 235); color: #222; padding: 8px; "
                                  "border: 1px solid #c9a000; border-radius: 4px;")
        self.notice.hide()
        view_widget.installEventFilter(self)
        self.views = QComboBox()
        self.views.setMinimumContentsLength(9)
        self.views.setSizeAdjustPolicy(QComboBox.AdjustToMinimumContentsLengthWithIcon)
        self.views.setToolTip("Show the full image or one term of the lighting model")
        self.normalize = QAction("Normalize", self)
        self.normalize.setCheckable(True)
        self.normalize.setVisible(False)          # only for a term or light view: no room taken otherwise
        self.normalize.setToolTip("Brighten a term or light view so that its brightest pixel is white "
                                  "(the factor is shown on the image)")
        self.normalize.toggled.connect(lambda on: self._show_terms())
        self._fill(document.scene)
        self.views.currentIndexChanged.connect(lambda k: k >= 0 and self.show(self.views.itemData(k)))
        document.sceneChanged.connect(self._fill)
        document.sceneChanged.connect(self._check_eye)
        render.imageReady.connect(self._image_ready)
        render.termsReady.connect(self._terms_ready)
        render.differenceReady.connect(self._difference_ready)

    def current(self):
        return self.name

    def showing_terms(self):
        return self.name != FULL

    def show(self, name):
        """Show `name` (FULL or a term view of this scene; another scene's light k falls back to FULL)."""
        names = [self.views.itemData(k) for k in range(self.views.count())]
        name = name if name in names else FULL
        changed, self.name = name != self.name, name
        if name in names and self.views.currentIndex() != names.index(name):
            self.views.setCurrentIndex(names.index(name))      # (its signal finds the name shown)
        if changed:
            self._view_changed(name)
            self.changed.emit(name)

    def want_terms(self, who, on):
        """A panel (the scanline profile) wants the terms rendered while it is on screen."""
        (self.wanted.add if on else self.wanted.discard)(who)
        self._ask_for_terms()

    # -- reacting ------------------------------------------------------------------
    def _fill(self, scene):
        if scene is None:
            return
        names = view_names(len(scene.lights))
        if [self.views.itemData(k) for k in range(self.views.count())] == names:
            return
        self.views.blockSignals(True)
        self.views.clear()
        for name in names:
            self.views.addItem(name, name)
        self.views.blockSignals(False)
        self.show(self.name)                  # kept where this scene has it, else the full image

    def _check_eye(self, scene):
        """The lecture's eye looks from z > 0 through the canvas in z = 0: an eye behind the canvas
        sees away from it, and the image is (nearly) all background. Said on the image and below."""
        behind = scene is not None and scene.camera.location[2] < 0
        if behind:
            self.status.emit(EYE_BEHIND.format(z=scene.camera.location[2]))
        if behind != self.eye_behind:
            self.eye_behind = behind
            self.notice.setText(EYE_BEHIND.format(z=scene.camera.location[2]) if behind else "")
            self.notice.setVisible(behind)
            self._place_notice()

    def _place_notice(self):
        self.notice.setFixedWidth(max(100, self.view.width() - 24))
        self.notice.adjustSize()
        self.notice.move(12, 12)

    def eventFilter(self, obj, event):
        if event.type() == QEvent.Resize and self.notice.isVisible():
            self._place_notice()
        return False

    def _ask_for_terms(self):
        self.render.set_want_terms(self.current() not in (FULL, DIFFERENCE) or bool(self.wanted))

    def _view_changed(self, name):
        self._ask_for_terms()
        self.render.set_want_difference(name == DIFFERENCE)
        self.normalize.setVisible(scalable(name))
        if name == FULL:
            self.view.legend = []
            if self.render.last_image is not None:
                self.view.set_array(self.render.last_image)
        else:
            self._show_terms()

    def _image_ready(self, image, info):
        if not self.showing_terms():
            self.view.set_array(image)

    def _terms_ready(self, terms):
        self.terms = terms
        self.termsReady.emit(terms)
        self._show_terms()

    def _difference_ready(self, image, reference):
        if self.current() != DIFFERENCE:
            return
        diff = D.difference(image, reference)
        self.view.legend = legend(DIFFERENCE)
        self.view.set_array(D.heat(diff))
        self.status.emit(D.summary(diff, label(*self.render.method)))

    def _show_terms(self):
        name = self.current()
        if self.terms is None or name in (FULL, DIFFERENCE):
            return
        scene = self.render.scene
        level = scene.max_trace_level if scene else 5
        factor = normalizing_factor(self.terms, name) if self.normalize.isChecked() and scalable(name) else 1.0
        # the terms are one sample per pixel (render_terms): said where the image is antialiased
        sampled = [(None, "one sample per pixel: the terms are not antialiased")] if self.render.aa() != 1 else []
        self.view.legend = legend(name, level, factor) + sampled
        self.view.set_array(view(self.terms, name, level, factor))
