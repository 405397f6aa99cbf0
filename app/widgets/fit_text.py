"""Rich text set in the largest type that fits a box: presentation mode's notes and pixel board
show all of their text, smaller where it is long, instead of a scroll bar."""
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QLabel, QSizePolicy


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
        f = font.__class__(font)
        f.setPointSizeF(points)
        self.label.setFont(f)
        self.label.setText(html)
        return self.label.heightForWidth(max(1, int(width)))
