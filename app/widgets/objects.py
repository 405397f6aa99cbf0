"""The list of the scene's objects: camera, ambient light, background, settings, each light and sphere."""
from PySide6.QtCore import Qt, Signal
from PySide6.QtWidgets import QListWidget, QListWidgetItem

from rayscope.app.widgets.params import object_keys, title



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

    def current_key(self):
        item = self.currentItem()
        return item.data(Qt.UserRole) if item else None

    def select_key(self, key):
        if key in self._keys:
            self.setCurrentRow(self._keys.index(key))

    def _changed(self, item, _previous):
        self.selected.emit(item.data(Qt.UserRole) if item else None)
