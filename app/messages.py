"""The window's message line: one sentence at a time (what was saved, why an edit failed, a
lesson file's error), in a line of its own under the image, apart from the status bar's pass
label and seen in presentation mode too, wrapped rather than cut, and there only while it has
something to say. Everyone with something to say calls `say`; the line listens."""
from PySide6.QtCore import QObject, QTimer, Signal
from PySide6.QtWidgets import QLabel, QSizePolicy, QVBoxLayout, QWidget


class Messages(QObject):
    changed = Signal(str)             # the sentence shown now ("" for none)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.text = ""
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.timeout.connect(self.clear)

    def say(self, text, ms=0):
        """Show `text`, for `ms` milliseconds (0: until the next one)."""
        self.text = text
        self.changed.emit(text)
        if ms:
            self.timer.start(ms)
        else:
            self.timer.stop()

    def clear(self):
        self.say("")


def message_label(messages):
    """The line itself: a label that wraps a long sentence onto a second line instead of cutting it."""
    label = QLabel()
    label.setObjectName("message")
    label.setWordWrap(True)
    label.setMinimumWidth(240)              # (a wrapped label is laid out by its height for this width)
    label.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Preferred)    # its width is the image's, not the text's
    label.setStyleSheet("QLabel#message { background: #fff4c8; color: #222; padding: 4px 8px; }")
    label.hide()

    def show(text):
        label.setText(text)
        label.setVisible(bool(text))
    messages.changed.connect(show)
    return label


def with_message_line(view, messages):
    """The image view with the message line under it: the window's central widget."""
    central = QWidget()
    layout = QVBoxLayout(central)
    layout.setContentsMargins(0, 0, 0, 0)
    layout.setSpacing(0)
    layout.addWidget(view, 1)
    layout.addWidget(message_label(messages))
    return central
