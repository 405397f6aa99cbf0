"""The Materials menu: each preset (the shipped ones, then the user's own) with its swatch, applied
to the selected sphere as one undo step that changes only that sphere's color and finish
(core.scene.presets.apply); and Save as preset…, which keeps the selected sphere's color and
finish as the user's own preset in presets.user_path() (never truncating that file).

The same menu is the Objects panel's "Material preset" button and its right-click submenu. It is
filled again each time it opens, so a preset saved (here or by hand in the file) is in it."""
from PySide6.QtCore import QObject, QTimer, Signal
from PySide6.QtGui import QAction, QColor, QIcon, QPixmap
from PySide6.QtWidgets import QMenu, QProxyStyle, QStyle, QWidget

from rayscope.app.swatches import SIZE
from rayscope.app.widgets.save_preset import SavePresetDialog
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.scene import paths, presets as P

ICON = 32           # px: a swatch's side in the menu (rendered at SIZE, so it stays sharp)


class SwatchIcons(QProxyStyle):
    """The app's style, with menu icons of ICON px."""

    def pixelMetric(self, metric, option=None, widget=None):
        if metric == QStyle.PM_SmallIconSize:
            return ICON
        return super().pixelMetric(metric, option, widget)


class PresetsMenu(QObject):
    said = Signal(str)                  # a sentence for the status bar
    applied = Signal(str, str)          # (sphere key, preset name)
    saved = Signal(object)              # the Preset saved

    def __init__(self, document, swatches, parent=None):
        super().__init__(parent)
        self.document, self.swatches = document, swatches
        self.key = None                 # the object selected in the Objects list
        self.library = None             # the presets, read by fill() (each time the menu opens)
        self.user_error = None          # the user's file's first mistake (one line), when it has one
        self._told = []                 # the mistakes said on the message line already
        self.menu = QMenu("Ma&terials", parent if isinstance(parent, QWidget) else None)
        self.menu.setToolTipsVisible(True)
        self.menu_style = SwatchIcons()             # a swatch a class can see (a menu's icons are 16 px)
        self.menu.setStyle(self.menu_style)
        self.menu.aboutToShow.connect(self.fill)
        self.save_action = QAction("Save as preset…", self)
        self.save_action.setToolTip("Keep the selected sphere's color and finish as a preset of your own")
        self.save_action.triggered.connect(self.save_dialog)
        self.dialog = None              # the Save as preset dialog while it is open
        self.blank = QPixmap(SIZE, SIZE)
        self.blank.fill(QColor(0, 0, 0, 0))
        swatches.ready.connect(self._icon_ready)
        document.errorChanged.connect(lambda error: self._enable())
        self.fill()                     # (which reads the presets)

    # -- asking ------------------------------------------------------------------------------
    def sphere(self):
        """The index of the selected sphere, when the text reads (an edit needs its spans), or None."""
        if self.key is None or self.document.parsed is None or self.document.error is not None:
            return None
        p = paths.parse(self.key)
        if p.kind != "sphere" or p.field is not None or not paths.exists(self.document.scene, self.key):
            return None
        return p.index

    # -- telling -----------------------------------------------------------------------------
    def select(self, key):
        self.key = key
        self._enable()

    def reload(self):
        """The shipped presets and the user's own, read again. A broken file of one's own blocks
        nothing: its good presets load, and its mistake is said on the message line once (again
        only when it changes), and kept in the menu's last line."""
        self.library = P.load(P.user_path(), lenient=True)
        problems = [str(e) for e in self.library.problems]
        self.user_error = problems[0] if problems else None
        if problems and problems != self._told:
            more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
            line = f"Your presets file: {problems[0]}{more}; its other presets are read"
            QTimer.singleShot(0, lambda: self.said.emit(line))    # (the first read is in __init__,
                                                                  # before the window listens)
        self._told = problems
        return self.library

    def apply(self, name):
        """Preset `name` on the selected sphere: one undo step; only its color and finish change."""
        k = self.sphere()
        if k is None:
            self.said.emit("Select a sphere first: a preset gives a sphere its color and finish.")
            return False
        try:
            text = self.library.apply(self.document.parsed, k, name, self.document.name)
        except (RayscopeError, SceneError) as e:
            self.said.emit(str(e))
            return False
        if text == self.document.text:
            self.said.emit(f"Sphere {k} is {name} already")
            return True
        self.document.set_text(text, "control", None, f"Apply preset {name} to sphere {k}")
        self.applied.emit(f"sphere[{k}]", name)
        self.said.emit(f"Sphere {k}: {name} (Ctrl+Z undoes it)")
        return True

    def save(self, name, description, replace=False):
        """The selected sphere's color and finish as the user's preset `name` (PresetError: one line)."""
        k = self.sphere()
        if k is None:
            raise P.PresetError("select a sphere to save its color and finish")
        saved = P.save_user_preset(P.user_path(), name, description, self.document.scene.spheres[k], replace)
        self.fill()                     # (which reads the presets again)
        self.said.emit(f"Saved preset {name} in {P.user_path()}")
        self.saved.emit(saved)
        return saved

    def save_dialog(self):
        k = self.sphere()
        if k is None:
            self.said.emit("Select a sphere first: its color and finish are what a preset keeps.")
            return None
        self.dialog = SavePresetDialog(f"sphere {k}", self.save, self.menu.parentWidget())
        self.dialog.finished.connect(lambda result: setattr(self, "dialog", None))
        self.dialog.open()
        return self.dialog

    # -- the menu ----------------------------------------------------------------------------
    def fill(self):
        self.reload()
        self.menu.clear()
        k = self.sphere()
        self.menu.addSection(f"Apply to sphere {k}" if k is not None else "Select a sphere to apply a preset")
        own = [p for p in self.library if p.user]
        for preset in self.library:
            if preset.user and preset is own[0]:
                self.menu.addSection("Your own")
            action = QAction(preset.name, self.menu)
            action.setIcon(self._icon(preset))
            action.setToolTip(preset.description or preset.name)
            action.setStatusTip(preset.description)
            action.setData(preset.name)
            action.setEnabled(k is not None)
            action.triggered.connect(lambda checked=False, name=preset.name: self.apply(name))
            self.menu.addAction(action)
        if self.user_error:
            self.menu.addAction(f"(left out of your presets file: {self.user_error})").setEnabled(False)
        self.menu.addSeparator()
        self.menu.addAction(self.save_action)
        self._enable()

    def preset_actions(self):
        return [a for a in self.menu.actions() if a.data()]

    def _icon(self, preset):
        return self.swatches.icon(preset) or QIcon(self.blank)

    def _icon_ready(self, name):
        for action in self.preset_actions():
            if action.data() == name and name in self.library.presets:
                action.setIcon(self._icon(self.library.get(name)))

    def _enable(self):
        ok = self.sphere() is not None
        self.save_action.setEnabled(ok)
        for action in self.preset_actions():
            action.setEnabled(ok)
