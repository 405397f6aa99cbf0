"""The dialog of a slider's "Sweep this parameter...": the values (from, to, how many, spaced
evenly or geometrically), the frames' antialiasing and density, and the files to write (an
animated GIF, a filmstrip PNG, a folder of frames), as `rayscope sweep` takes them. Whoever opens
it hands in the antialiasing (the window's image's) and the density (the scene's) it starts from.
It checks nothing of the scene: the sweep does."""
import os
from dataclasses import dataclass

from PySide6.QtWidgets import (QCheckBox, QComboBox, QDialog, QDialogButtonBox, QFileDialog, QFormLayout, QHBoxLayout,
                               QLabel, QLineEdit, QPushButton, QSpinBox, QVBoxLayout, QWidget)

from rayscope.app.widgets.properties import NumberField
from rayscope.core.scene import paths
from rayscope.core.scene.keywords import MAX_DENSITY
from rayscope.core.teaching.lesson import MAX_AA

STEPS = 8                     # a slide's worth of frames


@dataclass(frozen=True)
class SweepRequest:
    path: str                 # the parameter path, as the undo names it: sphere[0].finish.phong_size
    start: float
    stop: float
    steps: int
    log: bool
    gif: str = ""             # "" for none
    filmstrip: str = ""
    frames: str = ""
    aa: int = 1               # samples per axis of every frame
    density: int = None       # the frames' pixels per side; None: the scene's (and for a sweep of it)


class FileRow(QWidget):
    """A checkbox, a path and Browse: one output of the sweep."""

    def __init__(self, label, path, folder=False, parent=None):
        super().__init__(parent)
        self.folder = folder
        self.check = QCheckBox(label)
        self.check.setChecked(not folder)
        self.edit = QLineEdit(path)
        self.edit.setMinimumWidth(self.edit.fontMetrics().horizontalAdvance("x" * 56))
        browse = QPushButton("Browse…")
        browse.clicked.connect(self._browse)
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.check)
        layout.addWidget(self.edit, 1)
        layout.addWidget(browse)

    def path(self):
        return self.edit.text().strip() if self.check.isChecked() else ""

    def _browse(self):
        if self.folder:
            chosen = QFileDialog.getExistingDirectory(self, "The frames' folder", self.edit.text())
        else:
            chosen, _ = QFileDialog.getSaveFileName(self, "Write the sweep as", self.edit.text())
        if chosen:
            self.edit.setText(chosen)
            self.check.setChecked(True)


class SweepDialog(QDialog):
    def __init__(self, path, lo, hi, log, integer, folder, stem, parent=None, aa=1, density=None):
        super().__init__(parent)
        self.path = path
        self.scene_density = density
        self.setWindowTitle(f"Sweep {paths.lecture_name(path)} ({path})")
        decimals = 0 if integer else 3
        self.start, self.stop = NumberField(decimals), NumberField(decimals)
        for field, value in ((self.start, lo), (self.stop, hi)):
            field.setRange(-1e9, 1e9)
            field.setValue(value)
        self.steps = QSpinBox()
        self.steps.setRange(1, 200)
        self.steps.setValue(STEPS)
        logged = ", ".join(paths.SYMBOLS[("sphere", f"finish.{w}")] for w in ("phong_size", "index"))
        self.log = QCheckBox(f"spaced geometrically (for {logged})")
        self.log.setChecked(log)
        self.aa = QComboBox()
        for n in range(1, MAX_AA + 1):
            self.aa.addItem("off" if n == 1 else f"{n}×{n}", n)
        self.aa.setCurrentIndex(max(1, min(MAX_AA, aa or 1)) - 1)
        self.aa.setToolTip("n × n samples per pixel of every frame; it starts at the image's")
        self.density = QSpinBox()
        self.density.setRange(1, MAX_DENSITY)
        self.density.setValue(density or 1)
        self.density.setSuffix(" pixels per side")
        swept = path == "camera.density"
        self.density.setEnabled(density is not None and not swept)
        self.density.setToolTip("the density is what this sweep changes" if swept else
                                "every frame's pixels per side; it starts at the scene's")
        base = os.path.join(folder, stem)
        self.gif = FileRow("Animated GIF", base + ".gif")
        self.filmstrip = FileRow("Filmstrip PNG", base + ".png")
        self.frames = FileRow("Frames folder", base + "-frames", folder=True)
        form = QFormLayout()
        form.addRow("From", self.start)
        form.addRow("To", self.stop)
        form.addRow("Frames", self.steps)
        form.addRow("", self.log)
        form.addRow("Antialiasing", self.aa)
        form.addRow("Density", self.density)
        note = QLabel("Each frame is the image `rayscope render` writes for the scene with that value, at this "
                      "antialiasing and density; the scene text is not changed.")
        note.setWordWrap(True)
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        buttons.button(QDialogButtonBox.Ok).setText("Sweep")
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addLayout(form)
        rows = (self.gif, self.filmstrip, self.frames)
        for row in rows:                           # the paths one under the other
            row.check.setMinimumWidth(max(r.check.sizeHint().width() for r in rows))
            layout.addWidget(row)
        layout.addWidget(note)
        layout.addWidget(buttons)

    def request(self):
        density = self.density.value() if self.density.isEnabled() else None
        return SweepRequest(self.path, self.start.value(), self.stop.value(), self.steps.value(),
                            self.log.isChecked(), self.gif.path(), self.filmstrip.path(), self.frames.path(),
                            self.aa.currentData(), None if density == self.scene_density else density)


def ask(path, lo, hi, log, integer, folder, stem, parent=None, aa=1, density=None):
    """The user's SweepRequest, or None when they cancel; `aa` and `density` the fields' first values."""
    dialog = SweepDialog(path, lo, hi, log, integer, folder, stem, parent, aa, density)
    return dialog.request() if dialog.exec() == QDialog.Accepted else None
