"""Rich text set in the largest type that fits a box: presentation mode's notes and pixel board
show all of their text, smaller where it is long, instead of a scroll bar."""
from PySide6.QtCore import Qt
from PySide6.QtGui import QTextDocument
from PySide6.QtWidgets import QLabel, QSizePolicy

TOO_WIDE = 1e9           # the height of a text wider than its column: no size with it fits


def wrapped_label():
    """A label of rich text wrapped at its width, whose room the layout gives (not its text)."""
    label = QLabel()
    label.setTextFormat(Qt.RichText)
    label.setWordWrap(True)
    label.setAlignment(Qt.AlignTop | Qt.AlignLeft)
    label.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Ignored)
    return label


class Measure:
    """The height a label's text takes at a size and a width, measured by a label of its own that
    is never shown (the same layout as the one on screen, so nothing is cut by an estimate)."""

    def __init__(self):
        self.label = wrapped_label()

    def height(self, html, font, points, width):
        """The height, or TOO_WIDE where a line cannot be broken to the width (a vector kept whole)."""
        f = font.__class__(font)
        f.setPointSizeF(points)
        document = QTextDocument()
        document.setDefaultFont(f)
        document.setHtml(html)
        document.setTextWidth(max(1, int(width)))
        if document.size().width() > width + 1:
            return TOO_WIDE
        self.label.setFont(f)
        self.label.setText(html)
        return self.label.heightForWidth(max(1, int(width)))
