"""The window's look (core/teaching/look.py) set on its parts, and read back from them: the one way
a lesson step, the command line (`--show`, `--inspect`, `--presentation`, ...) and the settings kept
between starts change what the window shows, and what Lesson > Add this look as a step records.

Each part holds its own state (the display its view, Antialiasing its level, Methods its choice,
the toggles their checked state, the inspected pixel its pixel); nothing is read from a widget's
text."""
import json

from PySide6.QtCore import QObject

from rayscope.core.teaching.look import Look, SceneSource

KEPT = ("aa", "method", "precision", "vectors", "legend", "grid")     # the look a next start begins with


class WindowLook(QObject):
    def __init__(self, document, display, aa, methods, marks, pixel, pin, presentation, algorithm,
                 raise_panel, front_panel, parent=None):
        super().__init__(parent)
        self.document, self.display, self.aa, self.methods = document, display, aa, methods
        self.marks, self.pixel, self.pin, self.presentation = marks, pixel, pin, presentation
        self.algorithm = algorithm             # the stepper (a look may open it at its step k)
        self.raise_panel = raise_panel         # name -> that panel brought forward
        self.front_panel = front_panel         # () -> the name of the panel in front, or None

    def set(self, look):
        """Make the window look so: its scene (where the look has one), then what is shown of it."""
        d = self.document
        if look.scene is not None and (look.scene.text, look.scene.name, look.scene.path) != (d.text, d.name, d.path):
            d.load(look.scene.text, look.scene.name, look.scene.path)
        if (look.method, look.precision) != self.methods.current():
            self.methods.set(look.method, look.precision)
        self.aa.set(look.aa)
        self.display.show(look.view)
        self.display.normalize.setChecked(look.normalize)
        for action, on in ((self.marks.whole, look.whole_tree), (self.marks.vectors, look.vectors),
                           (self.marks.legend, look.legend), (self.marks.grid, look.grid)):
            action.setChecked(on)
        if look.pixel is not None and d.scene is not None:
            self.pixel.inspect(*look.pixel)
            self.pin.setChecked(look.pin)
        else:
            self.pixel.clear()
        self.presentation.setChecked(look.presentation)
        if look.panel is not None:
            self.raise_panel(look.panel)
        if look.algorithm_step:
            self.algorithm.go(look.algorithm_step - 1)

    def read(self):
        """The window's look now, its scene as the window holds it."""
        d = self.document
        method, precision = self.methods.current()
        step = self.algorithm.step + 1 if self.front_panel() == "algorithm" and self.pixel.tree is not None else None
        return Look(scene=SceneSource(d.text, d.name, d.path), view=self.display.current(),
                    normalize=self.display.normalize.isChecked(), aa=self.aa.level(), method=method,
                    precision=precision, whole_tree=self.marks.whole.isChecked(),
                    vectors=self.marks.vectors.isChecked(), legend=self.marks.legend.isChecked(),
                    grid=self.marks.grid.isChecked(), pixel=self.pixel.pixel, pin=self.pin.isChecked(),
                    presentation=self.presentation.isChecked(), panel=self.front_panel(), algorithm_step=step)

    # -- between starts ------------------------------------------------------------------
    def save(self, settings):
        look = self.read()
        settings.setValue("look", json.dumps({key: getattr(look, key) for key in KEPT}))

    def restore(self, settings):
        """The kept parts of the last run's look over the window as it starts (never presentation
        mode, a pixel or a panel: a start is the normal window)."""
        try:
            kept = json.loads(settings.value("look") or "{}")
        except (TypeError, ValueError):
            return
        if not isinstance(kept, dict):
            return
        now = self.read()
        values = {key: kept[key] for key in KEPT if key in kept and (
            kept[key] in (None, 1, 2, 3, 4) if key == "aa" else isinstance(kept[key], type(getattr(now, key))))}
        self.set(now.but(scene=None, panel=None, algorithm_step=None, **values))
