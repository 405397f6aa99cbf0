"""The Method menu and toolbar: the ray-sphere intersection (robust, or the textbook quadratic of
slide 22) and the precision of the geometry (float64, float32). The choice belongs to the window
(the scene language has no such field): it re-renders the image, the term views and the
inspector with it, and Show > difference maps how far it is from float64 robust. The window puts
its actions in the Method menu and on the toolbar."""
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QAction, QActionGroup
from PySide6.QtWidgets import QComboBox

from rayscope.core.render.renderer import REFERENCE

CHOICES = ([("robust", "Robust intersection", "Robust"), ("naive", "Textbook quadratic (slide 22)", "Textbook")],
           [("float64", "float64 geometry", "float64"), ("float32", "float32 geometry", "float32")])


def label(method, precision):
    return f"{'robust' if method == 'robust' else 'textbook'} {precision}"


class Methods(QObject):
    changed = Signal(str, str)          # method ("robust" or "naive"), precision

    def __init__(self, parent=None):
        super().__init__(parent)
        self.actions = {}
        for choices in CHOICES:                  # two exclusive groups, in the menu and the toolbar
            group = QActionGroup(self)
            for key, text, short in choices:
                action = QAction(text, self)
                action.setIconText(short)
                action.setCheckable(True)
                action.setChecked(key in REFERENCE)
                group.addAction(action)
                action.triggered.connect(self._changed)
                self.actions[key] = action

    def fill(self, menu):
        """The choices in a menu, the two groups apart."""
        for n, key in enumerate(("robust", "naive", "float64", "float32")):
            if n == 2:
                menu.addSeparator()
            menu.addAction(self.actions[key])

    def combo(self):
        """The four combinations in one box, for the toolbar (four buttons did not fit a 1280-wide
        screen in presentation mode's type)."""
        box = QComboBox()
        box.setToolTip("The ray-sphere intersection (robust, or the textbook quadratic of slide 22) and "
                       "the precision of the geometry")
        pairs = [(m, p) for m in ("robust", "naive") for p in ("float64", "float32")]
        for pair in pairs:
            box.addItem(label(*pair))
        box.setCurrentIndex(pairs.index(self.current()))
        box.activated.connect(lambda k: self.set(*pairs[k]))
        self.changed.connect(lambda m, p: box.setCurrentIndex(pairs.index((m, p))))
        return box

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
