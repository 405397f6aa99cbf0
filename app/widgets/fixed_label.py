"""A label of fixed size, wide enough for the longest text it will show.

A label whose size hint changes with its text asks its window to lay itself out again; the pass
label changes at every pass (60 times a second during a drag), and each relayout of the main
window cost about 0.8 ms of the GUI thread. Qt skips the request for a widget of fixed size.
"""
from PySide6.QtCore import QEvent
from PySide6.QtWidgets import QLabel


class FixedLabel(QLabel):
    def __init__(self, longest, parent=None):
        super().__init__(parent)
        self.longest = longest
        self._fit()

    def _fit(self):
        m = self.fontMetrics()
        self.setFixedSize(m.horizontalAdvance(self.longest) + 12, m.height() + 6)

    def changeEvent(self, event):
        super().changeEvent(event)
        if event.type() == QEvent.FontChange:      # presentation mode: a larger font
            self._fit()
