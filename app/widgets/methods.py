"""The Method menu and toolbar: the ray-sphere intersection (robust, or the textbook quadratic of
slide 22) and the precision of the geometry (float64, float32). The choice belongs to the window
(SPEC's scene language has no such field): it re-renders the image, the term views and the
inspector with it, and Show > difference maps how far it is from float64 robust."""
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QAction, QActionGroup

from rayscope.core.render.renderer import REFERENCE

CHOICES = ([("robust", "Robust intersection", "Robust"), ("naive", "Textbook quadratic (slide 22)", "Textbook")],
           [("float64", "float64 geometry", "float64"), ("float32", "float32 geometry", "float32")])


def label(method, precision):
    return f"{'robust' if method == 'robust' else 'textbook'} {precision}"


class Methods(QObject):
    changed = Signal(str, str)          # method ("robust" or "naive"), precision

    def __init__(self, window):
        super().__init__(window)
        self.window = window
        menu = window.menuBar().addMenu("&Method")
        self.actions = {}
        for choices in CHOICES:                  # two exclusive groups, in the menu and the toolbar
            group = QActionGroup(self)
            for key, text, short in choices:
                action = QAction(text, self)
                action.setIconText(short)
                action.setCheckable(True)
                action.setChecked(key in REFERENCE)
                group.addAction(action)
                menu.addAction(action)
                action.triggered.connect(self._changed)
                self.actions[key] = action
            menu.addSeparator()

    def add_toolbar(self):
        """The same choices as toolbar buttons (after the window's other toolbars)."""
        bar = self.window.addToolBar("Method")
        bar.setObjectName("method")
        for n, key in enumerate(("robust", "naive", "float64", "float32")):
            if n == 2:
                bar.addSeparator()
            bar.addAction(self.actions[key])

    def current(self):
        method = "robust" if self.actions["robust"].isChecked() else "naive"
        precision = "float64" if self.actions["float64"].isChecked() else "float32"
        return method, precision

    def set(self, method, precision):
        self.actions[method].setChecked(True)
        self.actions[precision].setChecked(True)
        self._changed()

    def _changed(self):
        self.changed.emit(*self.current())
