"""The ray tree of the clicked pixel as the board shows it (core.inspect.format_tree), with the
unclamped and the displayed color and a copy-as-text button."""
from PySide6.QtGui import QColor, QFontDatabase, QGuiApplication
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPlainTextEdit, QPushButton, QVBoxLayout, QWidget

from rayscope.core.explain.ray_tree import format_tree, vec


class Inspector(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.tree = None
        self.heading = QLabel("Click a pixel of the image to see the ray tree behind its color.")
        self.heading.setWordWrap(True)
        self.swatch = QLabel()
        self.swatch.setFixedSize(48, 28)
        self.copy = QPushButton("Copy as text")
        self.copy.setEnabled(False)
        self.copy.clicked.connect(self.copy_text)
        self.text = QPlainTextEdit()
        self.text.setReadOnly(True)
        self.text.setLineWrapMode(QPlainTextEdit.NoWrap)
        font = QFontDatabase.systemFont(QFontDatabase.FixedFont)
        font.setPointSize(11)
        self.text.setFont(font)
        top = QHBoxLayout()
        top.addWidget(self.swatch)
        top.addWidget(self.heading, 1)
        top.addWidget(self.copy)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addLayout(top)
        layout.addWidget(self.text, 1)

    def show_tree(self, tree):
        self.tree = tree
        i, j = tree["pixel"]
        hit = tree["ray"]["hit"]
        what = f"sphere {hit['sphere']}" if hit else "no sphere (the background)"
        self.heading.setText(f"<b>pixel ({i}, {j})</b> sees {what}<br>"
                             f"unclamped {vec(tree['unclamped'])} → displayed {vec(tree['clamped'])} "
                             f"= 8-bit {tuple(tree['rgb8'])}")
        c = QColor(*tree["rgb8"])
        self.swatch.setStyleSheet(f"background: {c.name()}; border: 1px solid #888;")
        scroll = self.text.verticalScrollBar().value()
        self.text.setPlainText(format_tree(tree))
        self.text.verticalScrollBar().setValue(scroll)
        self.copy.setEnabled(True)

    def clear(self, message="Click a pixel of the image to see the ray tree behind its color."):
        self.tree = None
        self.heading.setText(message)
        self.swatch.setStyleSheet("")
        self.text.clear()
        self.copy.setEnabled(False)

    def copy_text(self):
        if self.tree is not None:
            QGuiApplication.clipboard().setText(format_tree(self.tree))
