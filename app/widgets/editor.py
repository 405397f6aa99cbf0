"""The scene text: a plain-text editor with line numbers, syntax colors and the error underlined.

Undo lives in the document (one stack for text and controls), so the editor's own is off.
Text set from outside (a slider, undo) replaces only the characters that changed, so the
cursor and the scroll position stay where the user left them.
"""
from PySide6.QtCore import QEvent, QRect, QSize, Qt, Signal
from PySide6.QtGui import QColor, QFontDatabase, QKeySequence, QPainter, QTextCharFormat, QTextCursor, QTextFormat
from PySide6.QtWidgets import QLabel, QPlainTextEdit, QTextEdit, QVBoxLayout, QWidget

from rayscope.app.widgets.highlighter import Highlighter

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
        self.highlighter = Highlighter(self.document())
        self.blockCountChanged.connect(self._margin)
        self.updateRequest.connect(self._scroll_numbers)
        self._margin()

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
    textEdited = Signal(str)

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
        self.edit.textChanged.connect(self._changed)
        self.show_error(None)

    def text(self):
        return self.edit.toPlainText()

    def set_text(self, text):
        """Show `text`, replacing only the part that differs from what is shown."""
        old = self.text()
        if text == old:
            return
        start = 0
        limit = min(len(old), len(text))
        while start < limit and old[start] == text[start]:
            start += 1
        end_old, end_new = len(old), len(text)
        while end_old > start and end_new > start and old[end_old - 1] == text[end_new - 1]:
            end_old, end_new = end_old - 1, end_new - 1
        cursor = QTextCursor(self.edit.document())
        cursor.setPosition(start)
        cursor.setPosition(end_old, QTextCursor.KeepAnchor)
        self._setting = True
        try:
            cursor.insertText(text[start:end_new])
        finally:
            self._setting = False

    def _changed(self):
        if not self._setting:
            self.textEdited.emit(self.text())

    def show_error(self, error):
        """Underline the error's place and show its message (None clears both)."""
        selections = []
        if error is not None:
            sel = QTextEdit.ExtraSelection()
            sel.format.setUnderlineStyle(QTextCharFormat.WaveUnderline)
            sel.format.setUnderlineColor(QColor("#cf222e"))
            sel.format.setBackground(QColor("#ffebe9"))
            cursor = QTextCursor(self.edit.document())
            n = len(self.text())
            cursor.setPosition(min(error.offset, n))
            cursor.setPosition(min(error.offset + error.length, n), QTextCursor.KeepAnchor)
            sel.cursor = cursor
            selections.append(sel)
            line = QTextEdit.ExtraSelection()
            line.format.setBackground(QColor("#fff8f7"))
            line.format.setProperty(QTextFormat.FullWidthSelection, True)
            line.cursor = QTextCursor(cursor.block())
            selections.insert(0, line)
            self.status.setText(f"⚠ line {error.line}, column {error.col}: {error.message}")
            self.status.setStyleSheet("color: #cf222e; padding: 4px; font-weight: bold;")
        else:
            self.status.setText("✓ the scene reads without errors")
            self.status.setStyleSheet("color: #1a7f37; padding: 4px;")
        self.edit.error_line = error.line if error is not None else None
        self.edit.setExtraSelections(selections)
        self.edit.numbers.update()
