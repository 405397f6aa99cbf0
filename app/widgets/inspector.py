"""The ray tree of the clicked pixel as a tree a class can read: the board's rows (core's
board.board_rows, the one text of the numbers) nested as the board indents them, one row per ray
and per term, each ray collapsible, a term's row with a swatch of the color it ends in; lines wrap at the panel's
width, so nothing needs a horizontal scroll bar. The unclamped and displayed color above; Copy as
text copies the board. Beside a held look A (app/hold.py) the same pixel's tree in A is a column of
its own on the left: A's and B's terms side by side."""
from PySide6.QtCore import QEvent, Qt
from PySide6.QtGui import QColor, QGuiApplication, QPixmap
from PySide6.QtWidgets import (QHBoxLayout, QHeaderView, QLabel, QPushButton, QSplitter, QTreeWidget,
                               QTreeWidgetItem, QVBoxLayout, QWidget)

from rayscope.core.explain.board import board_rows, format_tree, vec


def wrap(text, metrics, width):
    """The text's words in lines no wider than `width` pixels; lines after the first indented."""
    lines, line = [], ""
    for word in text.split(" "):
        candidate = f"{line} {word}" if line else word
        if line and metrics.horizontalAdvance(("  " if lines else "") + candidate) > width:
            lines.append(line)
            line = word
        else:
            line = candidate
    lines.append(line)
    return "\n  ".join(lines)


class Board(QWidget):
    """One ray tree: its heading (the pixel, what it sees, its color) and its rows."""

    def __init__(self, caption="", parent=None):
        super().__init__(parent)
        self.caption = caption          # "A (held)", "B (live)" beside a held look, else ""
        self.tree = None
        self.heading = QLabel("Click a pixel of the image to see the ray tree behind its color.")
        self.heading.setWordWrap(True)
        self.swatch = QLabel()
        self.swatch.setFixedSize(20 if caption else 48, 28)
        self.text = QTreeWidget()
        self.text.setHeaderHidden(True)
        self.text.setUniformRowHeights(False)
        self.text.setTextElideMode(Qt.ElideNone)
        self.text.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        self.text.header().setSectionResizeMode(0, QHeaderView.Stretch)
        # lines are wrapped here at the column's width (a QTreeView does not grow its rows to wrap)
        self.text.header().sectionResized.connect(lambda index, old, new: self._wrap_all())
        top = QHBoxLayout()
        top.addWidget(self.swatch)
        top.addWidget(self.heading, 1)          # the heading has the panel's width: fewer lines
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addLayout(top)
        layout.addWidget(self.text, 1)

    def set_caption(self, caption):
        self.caption = caption
        self.swatch.setFixedWidth(20 if caption else 48)      # two columns share the panel's width
        if self.tree is not None:
            self._heading(self.tree)

    def _heading(self, tree):
        i, j = tree.pixel
        hit = tree.ray.hit
        what = f"sphere {hit.sphere}" if hit else "no sphere (the background)"
        if self.caption:                # beside the other look: short, the pixel is the tree's first line
            self.heading.setText(f"<b>{self.caption}</b> sees {what}<br>"
                                 f"unclamped {vec(tree.unclamped)} → 8-bit {tuple(tree.rgb8)}")
            return
        self.heading.setText(f"<b>pixel ({i}, {j})</b> sees {what}<br>"
                             f"unclamped {vec(tree.unclamped)} → displayed {vec(tree.clamped)} "
                             f"= 8-bit {tuple(tree.rgb8)}")

    def show_tree(self, tree):
        self.tree = tree
        self._heading(tree)
        c = QColor(*tree.rgb8)
        self.swatch.setStyleSheet(f"background: {c.name()}; border: 1px solid #888;")
        scroll = self.text.verticalScrollBar().value()
        collapsed = {self.text.topLevelItem(k).data(0, Qt.UserRole) for k in range(self.text.topLevelItemCount())
                     if not self.text.topLevelItem(k).isExpanded()}
        self._fill(board_rows(tree))
        for k in range(self.text.topLevelItemCount()):
            item = self.text.topLevelItem(k)
            item.setExpanded(item.data(0, Qt.UserRole) not in collapsed)
        self.text.verticalScrollBar().setValue(scroll)

    def _fill(self, rows):
        self.text.clear()
        parents = []
        for depth, what, color in rows:
            parents = parents[:depth]
            item = QTreeWidgetItem([""])
            item.setData(0, Qt.UserRole, what)
            if color is not None:
                item.setIcon(0, _swatch(color))
            (parents[-1].addChild(item) if parents else self.text.addTopLevelItem(item))
            parents.append(item)
        self.text.expandAll()
        self._wrap_all()

    def _wrap_all(self):
        """Each row's text wrapped to its column, so that no line needs a horizontal scroll bar
        (measured in the board's own font: no line is cut at the panel's edge)."""
        metrics, indent = self.text.fontMetrics(), self.text.indentation()
        column = self.text.viewport().width()

        def walk(item, depth):
            icon = 20 if not item.icon(0).isNull() else 0
            width = max(80, column - indent * (depth + 1) - icon - 12)
            item.setText(0, wrap(item.data(0, Qt.UserRole), metrics, width))
            for k in range(item.childCount()):
                walk(item.child(k), depth + 1)
        for k in range(self.text.topLevelItemCount()):
            walk(self.text.topLevelItem(k), 0)

    def changeEvent(self, event):
        super().changeEvent(event)
        if event.type() == QEvent.FontChange:      # presentation mode's type: wrapped again
            self._wrap_all()

    def resizeEvent(self, event):
        super().resizeEvent(event)
        self._wrap_all()

    def board_text(self):
        """The lines the tree shows, indented as the board indents them (Copy as text's text)."""
        lines = []

        def walk(item, depth):
            lines.append("  " * depth + item.data(0, Qt.UserRole))
            for k in range(item.childCount()):
                walk(item.child(k), depth + 1)
        for k in range(self.text.topLevelItemCount()):
            walk(self.text.topLevelItem(k), 0)
        return "\n".join(lines)

    def clear(self, message="Click a pixel of the image to see the ray tree behind its color."):
        self.tree = None
        self.heading.setText(f"<b>{self.caption}</b>: {message}" if self.caption else message)
        self.swatch.setStyleSheet("")
        self.text.clear()


class Inspector(QWidget):
    """The live tree; beside a held look A (app/hold.py), A's tree of the same pixel on its left."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self.live = Board()
        self.held = Board("A (held)")
        self.held.hide()
        self.heading, self.swatch, self.text = self.live.heading, self.live.swatch, self.live.text
        self.copy = QPushButton("Copy as text")
        self.copy.setEnabled(False)
        self.copy.clicked.connect(self.copy_text)
        self.columns = QSplitter(Qt.Horizontal)
        self.columns.setChildrenCollapsible(False)
        self.columns.addWidget(self.held)
        self.columns.addWidget(self.live)
        self.columns.setStretchFactor(0, 1)
        self.columns.setStretchFactor(1, 1)
        bottom = QHBoxLayout()
        bottom.addStretch(1)
        bottom.addWidget(self.copy)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(self.columns, 1)
        layout.addLayout(bottom)

    @property
    def tree(self):
        return self.live.tree

    def show_tree(self, tree):
        self.live.show_tree(tree)
        self.copy.setEnabled(True)

    def set_holding(self, on):
        """A's column shown (beside a held look) or not; the live one is called B while it is."""
        self.held.setVisible(on)
        self.live.set_caption("B (live)" if on else "")
        if on:
            width = max(2, self.columns.width())
            self.columns.setSizes([width // 2, width - width // 2])     # A and B as wide
            if self.held.tree is None:
                self.held.clear("click a pixel to see its tree in A")
        if not on and self.live.tree is None:
            self.live.clear()

    def show_held(self, tree):
        if tree is None:
            self.held.clear("click a pixel to see its tree in A" if self.live.tree is None
                            else "the clicked point is outside A's image")
        else:
            self.held.show_tree(tree)

    def board_text(self):
        return self.live.board_text()

    def clear(self, message="Click a pixel of the image to see the ray tree behind its color."):
        self.live.clear(message)
        self.copy.setEnabled(False)

    def copy_text(self):
        if self.live.tree is None:
            return
        if self.held.isVisible() and self.held.tree is not None:
            QGuiApplication.clipboard().setText(f"A (held)\n{format_tree(self.held.tree)}\n\n"
                                                f"B (live)\n{format_tree(self.live.tree)}")
        else:
            QGuiApplication.clipboard().setText(format_tree(self.live.tree))


def _swatch(color):
    """A small square of a term's color, clamped to [0, 1] as the screen shows it."""
    pixmap = QPixmap(14, 14)
    pixmap.fill(QColor.fromRgbF(*[min(1.0, max(0.0, float(c))) for c in color]))
    return pixmap
