"""The list of the scene's objects: camera, ambient light, background, settings, each light and
sphere; with buttons (and a right-click menu) to add, duplicate and delete spheres and lights.
The edits are written into the scene text by core.scene.edit, as the sliders write, and undo."""
from PySide6.QtCore import QItemSelectionModel, QStringListModel, Qt, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QHBoxLayout, QListView, QMenu, QToolButton, QVBoxLayout, QWidget

from rayscope.app.widgets.params import kind_of, title
from rayscope.core.scene import paths
from rayscope.core.scene.edit import add_object, delete_object, duplicate_object


class ObjectRows:
    """Where each object is in the list, from the scene's counts, in paths.objects' order (the
    single statements, each light, each sphere): the list's rows are their titles in a
    QStringListModel, which Qt lays out without calling back into Python for each row (100,000
    QListWidgetItems took 8 s to make; a Python model was asked its row count 100,000 times)."""

    def __init__(self, counts=None):
        self.counts = counts             # (lights, spheres) of the scene listed; None: no scene yet

    def __len__(self):
        return 0 if self.counts is None else len(paths.SINGLE) + sum(self.counts)

    def key(self, row):
        lights = self.counts[0]
        if row < len(paths.SINGLE):
            return paths.SINGLE[row]
        if row < len(paths.SINGLE) + lights:
            return f"light_source[{row - len(paths.SINGLE)}]"
        return f"sphere[{row - len(paths.SINGLE) - lights}]"

    def row(self, key):
        """The row of object `key`, or None where the scene has no such object."""
        if self.counts is None or key is None:
            return None
        try:
            p = paths.parse(key)
        except paths.PathError:
            return None
        if p.field is not None:
            return None
        if p.index is None:
            return paths.SINGLE.index(p.kind)
        lights, spheres = self.counts
        if p.kind == "light_source":
            return len(paths.SINGLE) + p.index if p.index < lights else None
        return len(paths.SINGLE) + lights + p.index if p.index < spheres else None

    def titles(self):
        lights, spheres = self.counts
        return [title(key) for key in paths.SINGLE] + [f"Light {k}" for k in range(lights)] \
            + [f"Sphere {k}" for k in range(spheres)]


class ObjectList(QListView):
    selected = Signal(object)          # object key or None

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self.rows = ObjectRows()
        self.titles = QStringListModel(self)
        self.setModel(self.titles)
        self.setUniformItemSizes(True)             # rows are not measured one by one
        self.setEditTriggers(QListView.NoEditTriggers)
        document.sceneChanged.connect(self.refresh)
        self.selectionModel().currentChanged.connect(self._changed)
        self.refresh(document.scene)

    def refresh(self, scene):
        if scene is None:
            return
        counts = (len(scene.lights), len(scene.spheres))
        if counts == self.rows.counts:
            return
        current = self.current_key()
        self.selectionModel().blockSignals(True)
        self.rows = ObjectRows(counts)
        self.titles.setStringList(self.rows.titles())
        self.selectionModel().blockSignals(False)
        if self.rows.row(current) is not None:
            self.select_key(current)
        elif current is not None:
            self.selected.emit(None)

    def count(self):
        return len(self.rows)

    def keys(self):
        return [self.rows.key(row) for row in range(self.count())]

    def current_key(self):
        index = self.currentIndex()
        return self.rows.key(index.row()) if index.isValid() and index.row() < len(self.rows) else None

    def select_key(self, key):
        row = self.rows.row(key)
        if row is not None:
            self.selectionModel().setCurrentIndex(self.titles.index(row), QItemSelectionModel.ClearAndSelect)

    def resizeEvent(self, event):
        super().resizeEvent(event)
        if self.currentIndex().isValid():       # the selected object stays in view as the layout settles
            self.scrollTo(self.currentIndex())

    def _changed(self, index, _previous):
        self.selected.emit(self.rows.key(index.row()) if index.isValid() else None)


class ObjectPanel(QWidget):
    """The list, and under it: + Sphere, + Light, Duplicate, Delete; with the Materials menu
    (app/presets_menu.py), a row more: Material preset and Save as preset, also on a right click."""

    def __init__(self, document, presets=None, parent=None):
        super().__init__(parent)
        self.document = document
        self.list = ObjectList(document)
        self.add_sphere = self._action("+ Sphere", "Add a sphere", lambda: self._add("sphere"))
        self.add_light = self._action("+ Light", "Add a point light", lambda: self._add("light_source"))
        self.duplicate = self._action("Duplicate", "Duplicate the selected sphere or light", self._duplicate)
        self.delete = self._action("Delete", "Delete the selected sphere or light", self._delete)
        self.delete.setShortcut(QKeySequence.Delete)
        self.delete.setShortcutContext(Qt.WidgetShortcut)     # only while the list has the focus
        self.list.setContextMenuPolicy(Qt.ActionsContextMenu)
        self.list.addActions([self.add_sphere, self.add_light, self.duplicate, self.delete])
        buttons = QHBoxLayout()
        buttons.setContentsMargins(0, 0, 0, 0)
        for action in (self.add_sphere, self.add_light, self.duplicate, self.delete):
            button = QToolButton()
            button.setDefaultAction(action)
            buttons.addWidget(button)
        buttons.addStretch(1)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.list, 1)
        layout.addLayout(buttons)
        self.presets = presets
        if presets is not None:
            layout.addLayout(self._preset_row(presets))
            self.list.selected.connect(presets.select)
            self.list.setContextMenuPolicy(Qt.CustomContextMenu)       # the list's actions and the presets
            self.list.customContextMenuRequested.connect(lambda at: self.context_menu().popup(self.list.mapToGlobal(at)))
        self.list.selected.connect(lambda key: self._enable())
        document.errorChanged.connect(lambda error: self._enable())
        self._enable()

    def context_menu(self):
        """The right click's menu: + Sphere, + Light, Duplicate, Delete, then the presets."""
        menu = QMenu(self)
        menu.addActions(self.list.actions())
        menu.addSeparator()
        menu.addMenu(self.presets.menu)
        menu.addAction(self.presets.save_action)
        menu.aboutToHide.connect(menu.deleteLater)
        return menu

    def _preset_row(self, presets):
        self.preset_button = QToolButton()
        self.preset_button.setText("Material preset ▾")
        self.preset_button.setStyleSheet("QToolButton::menu-indicator { image: none; }")   # it drew over the text
        self.preset_button.setToolTip("Give the selected sphere the color and finish of a preset (one undo step)")
        self.preset_button.setMenu(presets.menu)
        self.preset_button.setPopupMode(QToolButton.InstantPopup)
        save = QToolButton()
        save.setDefaultAction(presets.save_action)
        row = QHBoxLayout()
        row.setContentsMargins(0, 0, 0, 0)
        row.addWidget(self.preset_button)
        row.addWidget(save)
        row.addStretch(1)
        return row

    def _action(self, text, tip, slot):
        action = QAction(text, self)
        action.setToolTip(tip)
        action.triggered.connect(slot)
        return action

    def _editable(self):
        """The selected sphere or light, when the text reads (edits need its spans)."""
        key = self.list.current_key()
        ok = self.document.parsed is not None and self.document.error is None
        return key if ok and key and kind_of(key) in ("sphere", "light_source") else None

    def _enable(self):
        readable = self.document.parsed is not None and self.document.error is None
        self.add_sphere.setEnabled(readable)
        self.add_light.setEnabled(readable)
        self.duplicate.setEnabled(self._editable() is not None)
        self.delete.setEnabled(self._editable() is not None)

    def _edit(self, text, label, select):
        self.document.set_text(text, "control", None, label)
        self.list.select_key(select)

    def _add(self, kind):
        if self.add_sphere.isEnabled():
            text, key = add_object(self.document.parsed, kind)
            self._edit(text, f"Add {title(key).lower()}", key)

    def _duplicate(self):
        key = self._editable()
        if key:
            text, copy = duplicate_object(self.document.parsed, key)
            self._edit(text, f"Duplicate {title(key).lower()}", copy)

    def _delete(self):
        key = self._editable()
        if key:
            p = paths.parse(key)
            kind, k = p.kind, p.index
            self._edit(delete_object(self.document.parsed, key), f"Delete {title(key).lower()}",
                       f"{kind}[{max(0, k - 1)}]")
            if self.list.current_key() is None or kind_of(self.list.current_key()) != kind:
                self.list.select_key("camera")
