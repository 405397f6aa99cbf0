"""Syntax colors for the scene language: keywords, numbers, braces, comments (line and block)."""
import re

from PySide6.QtGui import QColor, QFont, QSyntaxHighlighter, QTextCharFormat

from rayscope.core.scene import keywords as kw

KEYWORDS = set(kw.STATEMENTS) | set(kw.CAMERA_FIELDS) | set(kw.FINISH_FIELDS) | set(kw.GLOBAL_FIELDS) \
    | set(kw.SPHERE_PARTS) | {"rgb"}


def _format(color, bold=False, italic=False):
    f = QTextCharFormat()
    f.setForeground(QColor(color))
    if bold:
        f.setFontWeight(QFont.Bold)
    f.setFontItalic(italic)
    return f


class Highlighter(QSyntaxHighlighter):
    RULES = [(re.compile(r"\b[A-Za-z_]\w*\b"), None),
             (re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"), _format("#1a7f37")),
             (re.compile(r"[{}<>]"), _format("#8250df"))]
    KEYWORD, UNKNOWN = _format("#0550ae", bold=True), _format("#24292f")
    COMMENT = _format("#6e7781", italic=True)

    def highlightBlock(self, text):
        for pattern, fmt in self.RULES:
            for m in pattern.finditer(text):
                if fmt is None:
                    fmt_word = self.KEYWORD if m.group() in KEYWORDS else self.UNKNOWN
                    self.setFormat(m.start(), m.end() - m.start(), fmt_word)
                else:
                    self.setFormat(m.start(), m.end() - m.start(), fmt)
        self.setCurrentBlockState(0)
        if self.previousBlockState() != 1:
            self._comments(text, 0)
        else:
            end = text.find("*/")
            if end < 0:
                self.setFormat(0, len(text), self.COMMENT)
                self.setCurrentBlockState(1)
                return
            self.setFormat(0, end + 2, self.COMMENT)
            self._comments(text, end + 2)

    def _comments(self, text, pos):
        """Color the comments of `text` from `pos` on; a block comment left open sets state 1."""
        while True:
            line, block = text.find("//", pos), text.find("/*", pos)
            if line < 0 and block < 0:
                return pos
            if block < 0 or 0 <= line < block:
                self.setFormat(line, len(text) - line, self.COMMENT)
                return len(text)
            end = text.find("*/", block + 2)
            if end < 0:
                self.setFormat(block, len(text) - block, self.COMMENT)
                self.setCurrentBlockState(1)
                return len(text)
            self.setFormat(block, end + 2 - block, self.COMMENT)
            pos = end + 2
