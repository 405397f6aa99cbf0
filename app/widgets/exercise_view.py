"""The Exercise window: a student's file checked against the lecture's, function by function;
the image shows theirs (the scene drawn with their function in place of the lecture's), the
lecture's, or the difference (the disagreeing pixels marked); a click on a pixel shows its inputs
and both values side by side. It listens to an ExerciseCheck (app/exercise_check.py) and asks
it nothing but to check again."""
import html

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import (QButtonGroup, QHBoxLayout, QLabel, QListWidget, QPushButton, QRadioButton, QSplitter,
                               QTextBrowser, QVBoxLayout, QWidget)

from rayscope.app.widgets.image_view import ImageView
from rayscope.core.teaching.exercises.images import lecture_image, marked
from rayscope.core.teaching.exercises.report import function_lines
from rayscope.core.teaching.exercises.values import short

VIEWS = ("theirs", "the lecture's", "difference")
BLANK = np.zeros((32, 32, 3), np.uint8)


class ExerciseView(QWidget):
    def __init__(self, check, parent=None):
        super().__init__(parent, Qt.Window)
        self.check = check
        self.setWindowTitle("Exercise")
        self.resize(900, 600)
        self.file_label = QLabel("No file open: Exercise > Open a student's file…")
        self.file_label.setTextInteractionFlags(Qt.TextSelectableByMouse)
        again = QPushButton("Check again")
        again.clicked.connect(check.check)
        self.functions = QListWidget()
        self.functions.currentRowChanged.connect(lambda _: self.show_function())
        self.buttons = QButtonGroup(self)
        row = QHBoxLayout()
        for k, name in enumerate(VIEWS):
            b = QRadioButton(name)
            self.buttons.addButton(b, k)
            row.addWidget(b)
        self.buttons.button(2).setChecked(True)
        self.buttons.idClicked.connect(lambda _: self.show_image())
        row.addStretch(1)
        self.image = ImageView()
        self.image.pixelClicked.connect(self.clicked)
        self.text = QTextBrowser()
        left = QWidget()
        lv = QVBoxLayout(left)
        lv.setContentsMargins(0, 0, 0, 0)
        lv.addWidget(self.functions)
        right = QWidget()
        rv = QVBoxLayout(right)
        rv.setContentsMargins(0, 0, 0, 0)
        rv.addLayout(row)
        rv.addWidget(self.image, 3)
        rv.addWidget(self.text, 2)
        split = QSplitter()
        split.addWidget(left)
        split.addWidget(right)
        split.setStretchFactor(1, 3)
        top = QHBoxLayout()
        top.addWidget(self.file_label, 1)
        top.addWidget(again)
        layout = QVBoxLayout(self)
        layout.addLayout(top)
        layout.addWidget(split)
        self.pixel = None
        check.checking.connect(self.on_checking)
        check.checked.connect(self.on_checked)

    # -- the model's news ------------------------------------------------------------------------
    def on_checking(self, path):
        self.file_label.setText(f"{path}: checking…")

    def on_checked(self, result):
        self.file_label.setText(f"{self.check.path}: " + ("every function agrees at every pixel" if result.ok else
                                                          result.error or "some pixels disagree"))
        row = max(0, self.functions.currentRow())
        self.functions.clear()
        for r in result.results:
            said = f"{r.agree} of {r.total} pixels agree" if r.complete else (
                "not written yet" if "not written yet" in r.error else "stopped")
            self.functions.addItem(f"{'✓' if r.ok else '✗'} {r.name}: {said}")
        if result.results:
            self.functions.setCurrentRow(min(row, len(result.results) - 1))
        else:
            self.text.setPlainText(result.error or "")
            self.image.set_array(BLANK)

    # -- what is shown ---------------------------------------------------------------------------
    def current(self):
        result, row = self.check.result, self.functions.currentRow()
        if result is None or not 0 <= row < len(result.results):
            return None
        return result.results[row]

    def show_function(self):
        self.show_image()
        self.show_text()

    def show_image(self):
        r = self.current()
        if r is None:
            return
        view = self.buttons.checkedId()
        if view == 0 and r.theirs is not None:
            self.image.set_array(r.theirs)
        elif view == 2:
            self.image.set_array(marked(r.scene, r.wrong))
        else:
            self.image.set_array(lecture_image(r.scene).copy())
        self.image.set_message(None if view != 0 or r.theirs is not None else "no image: the check stopped (below)")

    def show_text(self):
        r = self.current()
        if r is None:
            return
        lines = [html.escape(x) for x in function_lines(r)]
        body = "<pre>" + "\n".join(lines) + "</pre>"
        if self.pixel is not None:
            body += self.pixel_table(r, self.pixel)
        self.text.setHtml(body)

    def pixel_table(self, r, pixel):
        entry = next((p for p in r.pixels if tuple(p[0]) == pixel), None)
        if entry is None:
            return f"<p>pixel {pixel}: {r.name} is not called there (a miss, or no light reaches it)</p>"
        _, inputs, yours, lecture = entry
        rows = "".join(f"<tr><td>{html.escape(n)}</td><td colspan=2>{html.escape(short(v))}</td></tr>"
                       for n, v in inputs)
        return (f"<p><b>pixel {pixel}</b></p><table border=1 cellpadding=4>{rows}"
                f"<tr><th></th><th>yours</th><th>the lecture's</th></tr>"
                f"<tr><td>{html.escape(r.name)}</td><td>{html.escape(short(yours))}</td>"
                f"<td>{html.escape(short(lecture))}</td></tr></table>")

    def clicked(self, x, y):
        r = self.current()
        if r is None:
            return
        i, j = int(x), int(y)
        if 0 <= i < r.density and 0 <= j < r.density:
            self.pixel = (i, j)
            self.show_text()
