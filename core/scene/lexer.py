"""Split scene text into tokens, each knowing where it stands in the text."""
import re
from dataclasses import dataclass

from rayscope.core.errors import SceneError

NUMBER = "number"
WORD = "word"
PUNCT = "punct"
END = "end of file"

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_SPACE = re.compile(r"\s+")
_PUNCT = "{}<>,"


@dataclass(frozen=True)
class Token:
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
        self._line_starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def position(self, offset):
        import bisect
        line = bisect.bisect_right(self._line_starts, offset)
        return line, offset - self._line_starts[line - 1] + 1

    def error(self, message, offset, length=1):
        line, col = self.position(offset)
        return SceneError(message, self.filename, line, col, offset, length)


def tokenize(source):
    """Return the list of tokens of `source`, ending with an END token."""
    text, tokens, i, n = source.text, [], 0, len(source.text)
    while i < n:
        m = _SPACE.match(text, i)
        if m:
            i = m.end()
            continue
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j + 1
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise source.error("unterminated comment '/*' (expected '*/' before the end of the file)", i, 2)
            i = j + 2
            continue
        for kind, pattern in ((NUMBER, _NUMBER), (WORD, _WORD)):
            m = pattern.match(text, i)
            if m:
                break
        else:
            m = None
        if m:
            tokens.append(_token(source, kind, i, m.end()))
            i = m.end()
        elif text[i] in _PUNCT:
            tokens.append(_token(source, PUNCT, i, i + 1))
            i += 1
        else:
            raise source.error(f"unexpected character {text[i]!r}", i)
    tokens.append(_token(source, END, n, n))
    return tokens


def _token(source, kind, start, end):
    line, col = source.position(start)
    return Token(kind, source.text[start:end], start, end, line, col)
