"""Save as preset…: a name and a one-line description for the selected sphere's color and finish.
OK calls `save(name, description, replace)`; what it refuses (a name that is not one word, a
shipped preset's name, one already in the user's file) is its one line under the fields, and the
dialog stays open with what was typed."""
from PySide6.QtWidgets import (QCheckBox, QDialog, QDialogButtonBox, QFormLayout, QLabel, QLineEdit,
                               QVBoxLayout)

from rayscope.core.errors import RayscopeError, SceneError


class SavePresetDialog(QDialog):
    def __init__(self, what, save, parent=None):
        """`what`: the sphere's title; `save(name, description, replace)` saves or raises one line."""
        super().__init__(parent)
        self.setWindowTitle("Save as preset")
        self.save = save
        self.saved = None
        self.name = QLineEdit()
        self.name.setPlaceholderText("one word: sea_glass")
        self.description = QLineEdit()
        self.description.setPlaceholderText("what it shows, on one line")
        self.replace = QCheckBox("Replace my preset of that name")
        self.error = QLabel()
        self.error.setWordWrap(True)
        self.error.setStyleSheet("color: #b00020;")
        self.error.hide()
        buttons = QDialogButtonBox(QDialogButtonBox.Save | QDialogButtonBox.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        self.buttons = buttons
        form = QFormLayout()
        form.addRow("Name", self.name)
        form.addRow("Description", self.description)
        layout = QVBoxLayout(self)
        layout.addWidget(QLabel(f"The color and finish of {what}, kept with your own presets."))
        layout.addLayout(form)
        layout.addWidget(self.replace)
        layout.addWidget(self.error)
        layout.addWidget(buttons)
        self.setMinimumWidth(self.fontMetrics().horizontalAdvance("x") * 60)

    def accept(self):
        try:
            self.saved = self.save(self.name.text().strip(), self.description.text(), self.replace.isChecked())
        except (RayscopeError, SceneError) as e:
            self.error.setText(str(e).splitlines()[0])
            self.error.show()
            return
        super().accept()
