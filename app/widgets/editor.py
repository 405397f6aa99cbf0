"""The scene text: a plain-text editor with line numbers, syntax colors and the error underlined.

Undo lives in the document (one stack for text and controls), so the editor's own is off.
Text set from outside (a slider, undo) replaces only the characters that changed, so the
cursor and the scroll position stay where the user left them; what changed is found by comparing
runs of characters, not one at a time (2.3 MB: 0.3 ms, against 150 ms a character at a time).
A text of more than LOAD_AT_ONCE characters is put into the editor in parts, read-only until it
is all in, the window answering between them (23 MB at once held the window 2.7 s).
"""
from PySide6.QtCore import QEvent, QRect, QSize, Qt, QTimer, Signal
from PySide6.QtGui import QColor, QFontDatabase, QKeySequence, QPainter, QTextCharFormat, QTextCursor, QTextFormat
from PySide6.QtWidgets import QLabel, QPlainTextEdit, QTextEdit, QVBoxLayout, QWidget

from rayscope.app.widgets.highlighter import Highlighter

LOAD_AT_ONCE = 1_000_000     # characters; a longer text goes in by LOAD_PART characters an event
LOAD_PART = 1 << 16
MARGIN = 40                  # lines colored above and below those on screen


def common_prefix(a, b):
    """The length of the longest common prefix of a and b, found by comparing slices."""
    n, k, size = min(len(a), len(b)), 0, 1 << 16
    while size and k < n:
        end = min(k + size, n)
        if a[k:end] == b[k:end]:
            k = end
        else:
            size //= 2
    return k


def common_suffix(a, b, limit):
    """The length of the longest common suffix of a and b, at most `limit`."""
    la, lb, k, size = len(a), len(b), 0, 1 << 16
    while size and k < limit:
        end = min(k + size, limit)
        if a[la - end:la - k] == b[lb - end:lb - k]:
            k = end
        else:
            size //= 2
    return k


def changed_span(old, new):
    """(start, end in old, end in new) of the one run of characters that differs."""
    start = common_prefix(old, new)
    tail = common_suffix(old, new, min(len(old), len(new)) - start)
    return start, len(old) - tail, len(new) - tail

class LineNumbers(QWidget):
    def __init__(self, editor):
        super().__init__(editor)
        self.editor = editor

    def sizeHint(self):
        digits = len(str(max(1, self.editor.blockCount())))
        return QSize(12 + self.editor.fontMetrics().horizontalAdvance("9") * max(2, digits), 0)

    def paintEvent(self, event):
        p = QPainter(self)
        p.fillRect(event.rect(), QColor("#f3f4f6"))
        block = self.editor.firstVisibleBlock()
        top = self.editor.blockBoundingGeometry(block).translated(self.editor.contentOffset()).top()
        error_line = self.editor.error_line
        while block.isValid() and top <= event.rect().bottom():
            height = self.editor.blockBoundingRect(block).height()
            number = block.blockNumber() + 1
            p.setPen(QColor("#cf222e") if number == error_line else QColor("#8c959f"))
            p.drawText(QRect(0, int(top), self.width() - 6, int(height)), Qt.AlignRight, str(number))
            block, top = block.next(), top + height


class CodeEdit(QPlainTextEdit):
    historyRequested = Signal(bool)      # True: undo, False: redo
    def __init__(self, parent=None):
        super().__init__(parent)
        font = QFontDatabase.systemFont(QFontDatabase.FixedFont)
        font.setPointSize(11)
        self.setFont(font)
        self.setLineWrapMode(QPlainTextEdit.WidgetWidth)
        self.setUndoRedoEnabled(False)
        self.error_line = None
        self.numbers = LineNumbers(self)
        self.screen_lines = (0, 100)      # the lines to color: those on screen and MARGIN either side
        self.highlighter = Highlighter(self.document(), lambda: self.screen_lines)
        self.blockCountChanged.connect(self._margin)
        self.updateRequest.connect(self._scroll_numbers)
        self.updateRequest.connect(self._color_screen)
        self._margin()

    def _color_screen(self, *_):
        """The lines on screen (scrolled to, resized, typed) colored where they are not yet."""
        first = self.firstVisibleBlock().blockNumber()
        lines = self.viewport().height() // max(1, self.fontMetrics().lineSpacing()) + 1
        self.screen_lines = (max(0, first - MARGIN), first + lines + MARGIN)
        self.highlighter.color_lines(*self.screen_lines)

    def event(self, e):
        # Undo and redo belong to the document's stack: let the window's shortcuts have them
        if e.type() == QEvent.ShortcutOverride and (e.matches(QKeySequence.Undo) or e.matches(QKeySequence.Redo)):
            e.ignore()
            return True
        return super().event(e)

    def keyPressEvent(self, e):
        if e.matches(QKeySequence.Undo) or e.matches(QKeySequence.Redo):
            self.historyRequested.emit(e.matches(QKeySequence.Undo))   # when no shortcut took it
            return
        super().keyPressEvent(e)

    def _margin(self, *_):
        self.setViewportMargins(self.numbers.sizeHint().width(), 0, 0, 0)

    def _scroll_numbers(self, rect, dy):
        if dy:
            self.numbers.scroll(0, dy)
        else:
            self.numbers.update(0, rect.y(), self.numbers.width(), rect.height())

    def resizeEvent(self, event):
        super().resizeEvent(event)
        r = self.contentsRect()
        self.numbers.setGeometry(QRect(r.left(), r.top(), self.numbers.sizeHint().width(), r.height()))


class Editor(QWidget):
    textEdited = Signal(object)          # the text (a Python str, passed as it is: no copy)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.edit = CodeEdit()
        self.status = QLabel()
        self.status.setWordWrap(True)
        self.status.setTextInteractionFlags(Qt.TextSelectableByMouse)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.edit)
        layout.addWidget(self.status)
        self._setting = False
        self.shown = ""                  # the text in the editor (kept, so that it is not copied out per edit)
        self.wanted = None               # while a long text goes in: the text to show once it is in
        self.loaded = 0                  # how much of it is in
        self.loader = QTimer(self)
        self.loader.timeout.connect(self._load_part)
        self.error, self.error_text = None, ""
        self.edit.textChanged.connect(self._changed)
        self.show_error(None)

    def text(self):
        """The text the editor holds (while a long text goes in: the text it will hold)."""
        return self.wanted if self.loading() else self.shown

    def loading(self):
        return self.wanted is not None

    def set_text(self, text):
        """Show `text`, replacing only the part that differs from what is shown."""
        if self.loading():
            self.wanted = text               # shown once the text in hand is in
            return
        old = self.shown
        if text == old:
            return
        if old == "" and len(text) > LOAD_AT_ONCE:
            self._start_loading(text)
            return
        start, end_old, end_new = changed_span(old, text)
        cursor = QTextCursor(self.edit.document())
        cursor.setPosition(start)
        cursor.setPosition(end_old, QTextCursor.KeepAnchor)
        self._setting = True
        try:
            cursor.insertText(text[start:end_new])
        finally:
            self._setting = False
        self.shown = text

    def _start_loading(self, text):
        self.wanted, self.loaded, self.loading_text = text, 0, text
        self.edit.setReadOnly(True)
        self._status()
        self.loader.start(0)

    def _load_part(self):
        """One part of a long text into the editor; once all is in, the text wanted since."""
        part = self.loading_text[self.loaded:self.loaded + LOAD_PART]
        cursor = QTextCursor(self.edit.document())
        cursor.movePosition(QTextCursor.End)
        self._setting = True
        try:
            cursor.insertText(part)
        finally:
            self._setting = False
        self.loaded += len(part)
        if self.loaded < len(self.loading_text):
            self._status()
            return
        self.loader.stop()
        self.shown, wanted, self.wanted, self.loading_text = self.loading_text, self.wanted, None, None
        self.edit.setReadOnly(False)
        self.set_text(wanted)
        self.show_error(self.error)          # its place underlined, now that the text is in

    def _changed(self):
        """The user's edit (Qt also says textChanged where a font or format changed: no edit)."""
        if self._setting or self.loading():
            return
        text = self.edit.toPlainText()
        if text != self.shown:
            self.shown = text
            self.textEdited.emit(text)

    def show_error(self, error):
        """Underline the error's place and show its message (None clears both)."""
        selections = []
        if error is not None and not self.loading():
            sel = QTextEdit.ExtraSelection()
            sel.format.setUnderlineStyle(QTextCharFormat.WaveUnderline)
            sel.format.setUnderlineColor(QColor("#cf222e"))
            sel.format.setBackground(QColor("#ffebe9"))
            cursor = QTextCursor(self.edit.document())
            n = self.edit.document().characterCount() - 1
            cursor.setPosition(min(error.offset, n))
            cursor.setPosition(min(error.offset + error.length, n), QTextCursor.KeepAnchor)
            sel.cursor = cursor
            selections.append(sel)
            line = QTextEdit.ExtraSelection()
            line.format.setBackground(QColor("#fff8f7"))
            line.format.setProperty(QTextFormat.FullWidthSelection, True)
            line.cursor = QTextCursor(cursor.block())
            selections.insert(0, line)
        self.error = error
        self.error_text = "" if error is None else f"⚠ line {error.line}, column {error.col}: {error.message}"
        self._status()
        self.edit.error_line = error.line if error is not None else None
        self.edit.setExtraSelections(selections)
        self.edit.numbers.update()

    def _status(self):
        """Under the editor: the error, or that the text reads; while a long text goes in, how far."""
        if self.loading():
            total = len(self.loading_text)
            self.status.setText(f"Putting the scene text into the editor: {100 * self.loaded // total} % of "
                                f"{total / 1e6:.1f} MB (read-only until it is all in)")
            self.status.setStyleSheet("color: #57606a; padding: 4px;")
        elif self.error_text:
            self.status.setText(self.error_text)
            self.status.setStyleSheet("color: #cf222e; padding: 4px; font-weight: bold;")
        else:
            self.status.setText("✓ the scene reads without errors")
            self.status.setStyleSheet("color: #1a7f37; padding: 4px;")
