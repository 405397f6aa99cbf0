"""The list of the scene's objects: camera, ambient light, background, settings, each light and
sphere; with buttons (and a right-click menu) to add, duplicate and delete spheres and lights.
The edits are written into the scene text by core.scene.edit, as the sliders write, and undo."""
from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QHBoxLayout, QListWidget, QListWidgetItem, QMenu, QToolButton, QVBoxLayout, QWidget

from rayscope.app.widgets.params import kind_of, object_keys, title
from rayscope.core.scene import paths
from rayscope.core.scene.edit import add_object, delete_object, duplicate_object


class ObjectList(QListWidget):
    selected = Signal(object)          # object key or None

    def __init__(self, document, parent=None):
        super().__init__(parent)
        self.document = document
        self._keys = []
        document.sceneChanged.connect(self.refresh)
        self.currentItemChanged.connect(self._changed)
        self.refresh(document.scene)

    def refresh(self, scene):
        if scene is None:
            return
        keys = object_keys(scene)
        if keys == self._keys:
            return
        current = self.current_key()
        self.blockSignals(True)
        self.clear()
        for key in keys:
            item = QListWidgetItem(title(key))
            item.setData(Qt.UserRole, key)
            self.addItem(item)
        self._keys = keys
        self.blockSignals(False)
        if current in keys:
            self.select_key(current)
        elif current is not None:
            self.selected.emit(None)

    def keys(self):
        return list(self._keys)

    def current_key(self):
        item = self.currentItem()
        return item.data(Qt.UserRole) if item else None

    def select_key(self, key):
        if key in self._keys:
            self.setCurrentRow(self._keys.index(key))

    def resizeEvent(self, event):
        super().resizeEvent(event)
        if self.currentItem() is not None:       # the selected object stays in view as the layout settles
            self.scrollToItem(self.currentItem())

    def _changed(self, item, _previous):
        self.selected.emit(item.data(Qt.UserRole) if item else None)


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
