"""Large scenes read at file speed: the tokens and the spheres in compiled code (fast_scan.py),
the few other statements by reader.py's own methods, the spans kept in arrays (Spans).

read_fast(source) gives what reader._Reader(source).scene() gives, or None where it cannot be
sure of that (any error; a character beyond ASCII outside a comment): the caller then reads the text with reader.py,
which gives the error as it always has. So every error keeps its message and its place.
"""
import re
import weakref
from collections.abc import Mapping, Sequence

import numpy as np

from rayscope.core.errors import SceneError
from rayscope.core.scene import keywords as kw
from rayscope.core.scene import fast_scan as fs
from rayscope.core.scene.lexer import END, NUMBER, PUNCT, WORD, Token
from rayscope.core.scene.model import Finish, Scene, Sphere

# a packed sphere: C (3), r, O (3), ka, kd, ks, n, kt, eta, kr: core/render/kernels/layout.py's
# layout, written out here since the scene layer does not import the renderer (tests/test_fast_reader.py
# holds the two equal)
SPHERE_W = 14
WORDS = ("sphere", "color", "rgb", "finish") + tuple(kw.FINISH_FIELDS)
_TABLE = np.zeros((len(WORDS), max(map(len, WORDS))), np.uint8)
for _w, _word in enumerate(WORDS):
    _TABLE[_w, :len(_word)] = np.frombuffer(_word.encode(), np.uint8)
_LENGTHS = np.array([len(w) for w in WORDS], np.int64)
_KIND = {fs.NUMBER: NUMBER, fs.WORD: WORD, fs.PUNCT: PUNCT}

# a sphere's part -> its slot in the span arrays
_PARTS = {"": fs.S_SPHERE, ".center": fs.S_CENTER, ".radius": fs.S_RADIUS, ".color": fs.S_COLOR,
          ".color.rgb": fs.S_RGB, ".finish": fs.S_FINISH}
_PARTS.update({f".center[{a}]": fs.S_C0 + a for a in range(3)})
_PARTS.update({f".color.rgb[{a}]": fs.S_R0 + a for a in range(3)})
_PARTS.update({f".finish.{word}": fs.S_F0 + j for j, word in enumerate(kw.FINISH_FIELDS)})
_SLOT_NAMES = sorted(_PARTS.items(), key=lambda item: item[1])
_SPHERE_KEY = re.compile(r"sphere\[(0|[1-9][0-9]*)\](.*)\Z", re.S)


class Spheres(Sequence):
    """A scene's spheres as one packed array (`packed`, the layout of kernels/layout.py), each
    Sphere made when it is asked for: a tuple of Sphere objects to every reader of the Scene
    (equal to one, hashed as one), without 100,000 of them kept; pack() takes the array whole."""

    def __init__(self, packed):
        self.packed = packed
        self._finishes = {}
        self._made = weakref.WeakValueDictionary()   # the same object while anyone holds it

    def __len__(self):
        return len(self.packed)

    def __getitem__(self, k):
        if isinstance(k, slice):
            return tuple(self[i] for i in range(*k.indices(len(self))))
        k = range(len(self))[k]                 # (IndexError past the end, as a tuple's)
        sphere = self._made.get(k)
        if sphere is None:
            row = self.packed[k].tolist()
            key = tuple(row[7:14])
            finish = self._finishes.get(key)
            if finish is None:
                finish = self._finishes[key] = Finish(*key)
            sphere = self._made[k] = Sphere((row[0], row[1], row[2]), row[3], (row[4], row[5], row[6]), finish)
        return sphere

    def __iter__(self):
        return (self[k] for k in range(len(self)))

    def replaced(self, k, sphere):
        """These spheres with sphere k replaced (a slider's edit): the array copied, one row new."""
        packed = self.packed.copy()
        f = sphere.finish
        packed[k] = (*sphere.center, sphere.radius, *sphere.O, f.ka, f.kd, f.ks, f.n, f.kt, f.eta, f.kr)
        return Spheres(packed)

    def __eq__(self, other):
        if isinstance(other, Spheres):
            return self.packed.shape == other.packed.shape and bool((self.packed == other.packed).all())
        if isinstance(other, (tuple, Sequence)) and not isinstance(other, (str, list)):
            return len(other) == len(self) and all(a == b for a, b in zip(self, other))
        return NotImplemented

    def __hash__(self):
        return hash(tuple(self))

    def __add__(self, other):
        return tuple(self) + tuple(other)

    def __radd__(self, other):
        return tuple(other) + tuple(self)

    def __repr__(self):
        return repr(tuple(self))


class Spans(Mapping):
    """reader.py's map of paths to (start, end), with the spheres' parts in an array
    (spheres, SLOTS, 2; -1 where a part is absent) and the rest in a dict."""

    def __init__(self, other, spheres):
        self._other = other
        self._spheres = spheres

    def __getitem__(self, path):
        if path.startswith("sphere["):
            match = _SPHERE_KEY.match(path)
            if match and match.group(2) in _PARTS and int(match.group(1)) < len(self._spheres):
                start, end = self._spheres[int(match.group(1)), _PARTS[match.group(2)]]
                if start >= 0:
                    return int(start), int(end)
            raise KeyError(path)
        return self._other[path]

    def __iter__(self):
        yield from self._other
        for k in range(len(self._spheres)):
            for name, slot in _SLOT_NAMES:
                if self._spheres[k, slot, 0] >= 0:
                    yield f"sphere[{k}]{name}"

    def __len__(self):
        return len(self._other) + int(np.count_nonzero(self._spheres[:, :, 0] >= 0))

    def reread(self, key, end, delta, new):
        """These spans after statement `key`, which ended at `end`, was read again (reader.reread):
        every offset from `end` on moved by `delta`, the statement's own spans those of `new`."""
        shift = lambda a: a + delta if a >= end else a
        other = {path: (shift(a), shift(b)) for path, (a, b) in self._other.items()
                 if path != key and not path.startswith(key + ".")}
        spheres = np.where(self._spheres >= end, self._spheres + delta, self._spheres)
        match = _SPHERE_KEY.match(key)
        if match:
            k = int(match.group(1))
            spheres[k] = -1
            for path, span in new.items():
                spheres[k, _PARTS[_SPHERE_KEY.match(path).group(2)]] = span
        else:
            other.update(new)
        return Spans(other, spheres)


def scan(text):
    """(the UTF-8 bytes, the tokens as arrays (kinds, starts, ends, ids, values, flags), a function
    from byte offsets to the text's offsets), or None where the text holds what is not a token (a
    bad character, an unterminated comment)."""
    buf = np.frombuffer(text.encode("utf-8", "surrogatepass"), np.uint8)
    count, kinds, starts, ends, ids, values, flags, bad = fs.scan(buf, _TABLE, _LENGTHS)
    if bad >= 0:
        return None
    tokens = [a[:count] for a in (kinds, starts, ends, ids, values, flags)]
    kinds, starts, ends, ids, values, flags = tokens
    later = np.flatnonzero((buf & 0xC0) == 0x80) if len(buf) != len(text) else None  # UTF-8's 2nd.. bytes

    def chars(offsets):
        return offsets if later is None else offsets - np.searchsorted(later, offsets)
    slow = np.flatnonzero(flags)                # numbers beyond the exact fast path: Python's own
    if len(slow):
        a, b = chars(starts[slow]).tolist(), chars(ends[slow]).tolist()
        parsed = np.array([float(text[i:j]) for i, j in zip(a, b)])
        finite = np.isfinite(parsed)             # (the others stay flagged: reader.py names them)
        values[slow[finite]] = parsed[finite]
        flags[slow[finite]] = 0
    return buf, tokens, chars


def read_fast(source):
    text = source.text
    scanned = scan(text)
    if scanned is None:
        return None
    buf, (kinds, starts, ends, ids, values, flags), chars = scanned
    count = len(kinds)
    n = int(np.count_nonzero((kinds == fs.WORD) & (ids == 0)))
    packed = np.zeros((n, SPHERE_W))
    f = Finish()
    packed[:, 4:] = (1.0, 1.0, 1.0, f.ka, f.kd, f.ks, f.n, f.kt, f.eta, f.kr)
    sphere_spans = np.full((n, fs.SLOTS, 2), -1, np.int64 if len(text) >= 2 ** 31 else np.int32)
    lines = _Lines(buf, chars)
    parts, spans, first = {"lights": []}, {}, set()
    t = k = 0
    while t < count:
        if kinds[t] == fs.WORD and ids[t] == 0:
            t, read = fs.read_spheres(buf, kinds, starts, ends, ids, values, flags, t, count, packed, sphere_spans, k)
            if not read:
                return None
            k += read
            continue
        if kinds[t] != fs.WORD:
            return None
        word = buf[starts[t]:ends[t]].tobytes().decode("ascii")
        if word not in kw.STATEMENTS or word in first:
            return None
        if word != "light_source":
            first.add(word)
        j = _closing(buf, kinds, starts, t)     # the statement's '}': these hold no other block
        if j is None:
            return None
        try:
            value, reader = _statement(source, word, len(parts["lights"]), _tokens(text, t, j + 1, kinds, chars(starts[t:j + 1]), chars(ends[t:j + 1]), lines.before(int(ends[j]))))
        except SceneError:
            return None
        if reader.peek().kind != END:
            return None
        spans.update(reader.spans)
        if word == "light_source":
            parts["lights"].append(value)
        elif word == "global_settings":
            parts.update(value)
        else:
            parts[{"light_ambient": "Ia"}.get(word, word)] = value
        t = j + 1
    if k != n:
        return None
    parts["lights"] = tuple(parts["lights"])
    parts["spheres"] = Spheres(packed)
    if len(buf) != len(text):
        sphere_spans = np.where(sphere_spans >= 0, chars(sphere_spans), -1).astype(sphere_spans.dtype)
    from rayscope.core.scene.reader import Parsed
    return Parsed(Scene(**parts), Spans(spans, sphere_spans), text)


def _closing(buf, kinds, starts, t):
    """The first '}' from token t on, or None: looked for in windows that grow fourfold, so that
    a statement's few tokens cost a few, not a pass over a large scene's millions."""
    window = 64
    while t < len(kinds):
        part = slice(t, t + window)
        found = np.flatnonzero((kinds[part] == fs.PUNCT) & (buf[starts[part]] == ord("}")))
        if len(found):
            return t + int(found[0])
        t, window = t + window, window * 4
    return None


class _Lines:
    """The newlines' offsets in the text, found only as far as a statement other than a sphere
    needs them for its tokens' lines and columns: a large scene's camera and lights come before
    its spheres, and its 23 MB are not searched for them."""

    def __init__(self, buf, chars):
        self.buf, self.chars, self.searched, self.found = buf, chars, 0, np.zeros(0, np.int64)

    def before(self, end):
        """The newlines before byte `end`, as offsets in the text (at least those)."""
        if end > self.searched:
            more = self.searched + np.flatnonzero(self.buf[self.searched:end] == ord("\n"))
            self.found = np.concatenate([self.found, self.chars(more)])
            self.searched = end
        return self.found


def _statement(source, word, lights, tokens):
    from rayscope.core.scene.reader import _Reader
    reader = _Reader(source, tokens)
    start = reader.take()
    if word == "camera":
        return reader.block("camera", start, reader.camera), reader
    if word in ("light_ambient", "background"):
        return reader.block(word, start, reader.single_color), reader
    if word == "light_source":
        return reader.block(f"light_source[{lights}]", start, reader.light_source), reader
    return reader.block("global_settings", start, reader.global_settings), reader


def _tokens(text, t0, t1, kinds, starts, ends, newlines):
    """reader.py's tokens t0..t1 (then END), each with its line and column; starts and ends: of
    these tokens only, as offsets in the text."""
    def place(offset):
        line = int(np.searchsorted(newlines, offset)) + 1
        return line, offset - (int(newlines[line - 2]) + 1 if line > 1 else 0) + 1
    out = []
    for t in range(t0, t1):
        a, b = int(starts[t - t0]), int(ends[t - t0])
        out.append(Token(_KIND[int(kinds[t])], text[a:b], a, b, *place(a)))
    end = int(ends[-1])
    out.append(Token(END, "", end, end, *place(end)))
    return out


