"""Split scene text into tokens, each knowing where it stands in the text."""
import re
from typing import NamedTuple

from rayscope.core.errors import SceneError

NUMBER = "number"
WORD = "word"
PUNCT = "punct"
END = "end of file"

# One pattern, tried at each place in this order: blanks and comments, then the tokens, then
# what cannot start one. A slider sends 60 edits a second, each read again in full: one match
# per token, and tokens as tuples, read the lecture scene in 0.21 ms against 0.39 ms trying
# each pattern in turn into frozen dataclasses.
_SCAN = re.compile(r"""
    (?P<blank>\s+|//[^\n]*|/\*.*?\*/)
  | (?P<open>/\*)
  | (?P<number>[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<word>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<punct>[{}<>,])
  | (?P<bad>.)""", re.S | re.X)
_KIND = {"number": NUMBER, "word": WORD, "punct": PUNCT}


class Token(NamedTuple):
    kind: str
    text: str
    start: int   # offset of the first character
    end: int     # offset after the last character
    line: int
    col: int


class Source:
    """Scene text with its name; turns offsets into line:col for errors."""

    def __init__(self, text, filename="<text>"):
        self.text = text
        self.filename = filename

    def position(self, offset):
        """(line, col) of an offset, counted in C (a slider's edit asks for two places of a
        2 MB scene: a table of every line's start took 15 ms to make)."""
        return self.text.count("\n", 0, offset) + 1, offset - (self.text.rfind("\n", 0, offset) + 1) + 1

    def error(self, message, offset, length=1):
        line, col = self.position(offset)
        return SceneError(message, self.filename, line, col, offset, length)


_DIRECTIVE = re.compile(r"#\s*([A-Za-z_][A-Za-z0-9_]*)?")


def _directive(source, i):
    """A POV-Ray file's `#version`, `#include`, `#declare`...: named, and where the language is."""
    m = _DIRECTIVE.match(source.text, i)
    name = f"'#{m.group(1)}' is a POV-Ray directive" if m.group(1) else "'#' starts a POV-Ray directive"
    return source.error(f"{name}, outside Rayscope's scene language (a POV-Ray file? docs/scene-language.md "
                        "describes what Rayscope reads)", i, m.end() - i)


def tokenize(source, start=0, end=None):
    """Return the list of tokens of `source` (of its text from `start` to `end` only, when given),
    ending with an END token."""
    text, tokens = source.text, []
    end = len(text) if end is None else end
    line, col = source.position(start)        # of the current place, counted as the scan goes
    line_start = start - (col - 1)
    for m in _SCAN.finditer(text, start, end):
        group, i = m.lastgroup, m.start()
        if group == "blank":
            newlines = text.count("\n", i, m.end())
            if newlines:
                line += newlines
                line_start = text.rfind("\n", i, m.end()) + 1
        elif group == "open":
            raise source.error("unterminated comment '/*' (expected '*/' before the end of the file)", i, 2)
        elif group == "bad" and text[i] == "#":
            raise _directive(source, i)
        elif group == "bad":
            raise source.error(f"unexpected character {text[i]!r}", i)
        else:
            tokens.append(Token(_KIND[group], m.group(), i, m.end(), line, i - line_start + 1))
    line, col = source.position(end)
    tokens.append(Token(END, "", end, end, line, col))
    return tokens
