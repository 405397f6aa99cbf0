"""The clicked pixel for the class, in presentation mode: the primary hit's lines (Q, N, V, each
light's L and R with N·L and R·V, every term with its numbers, I) as a table with the colors'
swatches, whole, in the largest type that fits (core's board.primary_terms, the same numbers as
the inspector's). The full ray tree stays in the normal layout's Inspector."""
import html

from PySide6.QtGui import QColor
from PySide6.QtWidgets import QVBoxLayout, QWidget

from rayscope.app.widgets.fit_text import Measure, wrapped_label
from rayscope.core.explain.board import primary_terms, vec

MARGIN = 6


def _swatch(color):
    rgb = QColor.fromRgbF(*[min(1.0, max(0.0, float(c))) for c in color])
    return f"<span style='color:{rgb.name()}; background:#777'>&#9632;</span>"


def board_html(tree):
    """One line a term, wrapped between its name, its formula and its value, never inside a vector."""
    hit = tree.ray.hit
    what = f"sphere {hit.sphere}" if hit else "the background"
    rgb8 = ", ".join(str(int(c)) for c in tree.rgb8)
    rows = [f"<p style='margin:0 0 4px 0'><b>pixel ({tree.pixel[0]}, {tree.pixel[1]})</b> sees {what}: "
            f"8&#8209;bit&nbsp;({rgb8.replace(' ', '&nbsp;')})&nbsp;{_swatch(tree.clamped)}</p>"]
    for term in primary_terms(tree):
        swatch = f"&nbsp;{_swatch(term.color)}" if term.color is not None else ""
        value = html.escape(term.value).replace(" ", "&nbsp;")
        rows.append(f"<p style='margin:0'><b>{html.escape(term.name)}</b> &nbsp;{html.escape(term.formula)} "
                    f"=&nbsp;{value}{swatch}</p>")
    if tree.aa > 1:
        rows.append(f"<p style='color:#555; margin:4px 0 0 0'>the first of {tree.aa} x {tree.aa} samples; "
                    f"unclamped mean {vec(tree.unclamped)}</p>")
    return "".join(rows)


class PixelBoard(QWidget):
    def __init__(self, parent=None):
        super().__init__(parent)
        self.setObjectName("pixel board")
        self.tree = None
        self.label = wrapped_label()
        self.measure = Measure()
        layout = QVBoxLayout(self)
        layout.setContentsMargins(MARGIN, MARGIN, MARGIN, MARGIN)
        layout.addWidget(self.label)

    def html(self):
        return board_html(self.tree) if self.tree is not None else ""

    def show_tree(self, tree):
        self.tree = tree
        self.label.setText(self.html())

    def clear(self):
        self.tree = None
        self.label.setText("")

    def height_for(self, width, points):
        return self.measure.height(self.html(), self.font(), points, width - 2 * MARGIN) + 2 * MARGIN + 4

    def set_points(self, points):
        font = self.font()
        font.setPointSizeF(points)
        self.setFont(font)
