"""Syntax colors for the scene language: keywords, numbers, braces, comments (line and block).

Only the lines on screen are colored (and a margin around them): a 100,000-sphere scene has
400,000 lines, and coloring them all took 27 s when it was opened. A line off screen learns only
whether a block comment runs on past it; its colors are set when it comes on screen
(`color_lines`). A line's state holds both: bit 0 a block comment open at its end, bit 1 colored.
"""
import re

from PySide6.QtGui import QColor, QFont, QSyntaxHighlighter, QTextCharFormat

from rayscope.core.scene import keywords as kw

KEYWORDS = set(kw.STATEMENTS) | set(kw.CAMERA_FIELDS) | set(kw.FINISH_FIELDS) | set(kw.GLOBAL_FIELDS) \
    | set(kw.SPHERE_PARTS) | {"rgb"}
OPEN, COLORED = 1, 2         # the bits of a line's state


def _format(color, bold=False, italic=False):
    f = QTextCharFormat()
    f.setForeground(QColor(color))
    if bold:
        f.setFontWeight(QFont.Bold)
    f.setFontItalic(italic)
    return f


def comment_open_after(text, open_before):
    """Whether a block comment is open at the end of the line `text` (one was at its start: open_before)."""
    pos = 0
    if open_before:
        end = text.find("*/")
        if end < 0:
            return True
        pos = end + 2
    while True:
        line, block = text.find("//", pos), text.find("/*", pos)
        if block < 0 or 0 <= line < block:
            return False
        end = text.find("*/", block + 2)
        if end < 0:
            return True
        pos = end + 2


class Highlighter(QSyntaxHighlighter):
    RULES = [(re.compile(r"\b[A-Za-z_]\w*\b"), None),
             (re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"), _format("#1a7f37")),
             (re.compile(r"[{}<>]"), _format("#8250df"))]
    KEYWORD, UNKNOWN = _format("#0550ae", bold=True), _format("#24292f")
    COMMENT = _format("#6e7781", italic=True)

    def __init__(self, document, on_screen=lambda: None):
        super().__init__(document)
        self.on_screen = on_screen       # () -> (first, last) line numbers to color, or None: every line

    def color_lines(self, first, last):
        """Color lines first..last where they are not colored yet (they came on screen)."""
        block = self.document().findBlockByNumber(first)
        while block.isValid() and block.blockNumber() <= last:
            if block.userState() < 0 or not block.userState() & COLORED:
                self.rehighlightBlock(block)
            block = block.next()

    def highlightBlock(self, text):
        before = self.previousBlockState()
        open_before = before >= 0 and bool(before & OPEN)
        lines = self.on_screen()
        if lines is not None and not lines[0] <= self.currentBlock().blockNumber() <= lines[1]:
            self.setCurrentBlockState(OPEN if comment_open_after(text, open_before) else 0)
            return
        for pattern, fmt in self.RULES:
            for m in pattern.finditer(text):
                if fmt is None:
                    fmt_word = self.KEYWORD if m.group() in KEYWORDS else self.UNKNOWN
                    self.setFormat(m.start(), m.end() - m.start(), fmt_word)
                else:
                    self.setFormat(m.start(), m.end() - m.start(), fmt)
        self.setCurrentBlockState(COLORED)
        if not open_before:
            self._comments(text, 0)
        else:
            end = text.find("*/")
            if end < 0:
                self.setFormat(0, len(text), self.COMMENT)
                self.setCurrentBlockState(COLORED | OPEN)
                return
            self.setFormat(0, end + 2, self.COMMENT)
            self._comments(text, end + 2)

    def _comments(self, text, pos):
        """Color the comments of `text` from `pos` on; a block comment left open sets OPEN."""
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
                self.setCurrentBlockState(COLORED | OPEN)
                return len(text)
            self.setFormat(block, end + 2 - block, self.COMMENT)
            pos = end + 2
