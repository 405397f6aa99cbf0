"""Read scene text into a Scene, enforcing docs/scene-language.md, and keep where every number stands.

`read_scene(text, filename)` returns a `Parsed`: the Scene and `spans`, a map from a
parameter path (core/scene/paths.py: "sphere[0].finish.ambient", "camera.location[2]", "sphere[0]") to the
(start, end) offsets of its text, so an editor can change one number and leave the rest.
A block's span ends just after its closing brace.
"""
import codecs
import difflib
import math
from dataclasses import dataclass, replace

from rayscope.core.scene import keywords as kw
from rayscope.core.errors import SceneError
from rayscope.core.scene.lexer import END, NUMBER, PUNCT, WORD, Source, tokenize
from rayscope.core.scene.model import Camera, Finish, Light, Scene, Sphere


@dataclass(frozen=True)
class Parsed:
    scene: Scene
    spans: dict
    text: str


# From this many characters on, the text is read by fast_reader.py (compiled; loading it takes a
# moment that a small scene does not repay), which gives the same Parsed or leaves it to _Reader.
FAST_FROM = 100_000


def read_scene(text, filename="<text>"):
    source = Source(text, filename)
    if len(text) >= FAST_FROM:
        from rayscope.core.scene.fast_reader import read_fast
        parsed = read_fast(source)
        if parsed is not None:
            return parsed
    return _Reader(source).scene()


# the statements that may be read again on their own: (the Scene's field, whether a tuple of them,
# the reader's method for the statement's body)
_ALONE = {"sphere": ("spheres", True, "sphere"), "light_source": ("lights", True, "light_source"),
          "camera": ("camera", False, "camera"), "light_ambient": ("Ia", False, "single_color"),
          "background": ("background", False, "single_color")}


def reread(parsed, text, key, filename="<text>", spliced=False):
    """read_scene(text, filename), for a `text` that differs from parsed.text only within the
    statement `key` ("sphere[2]", "camera", ...; a slider's edit): that statement is read again
    and the rest of `parsed` kept, its spans shifted by the change in length. A slider sends 60
    edits a second; this reads that statement's tokens instead of the whole scene. None where the edit
    is not of that kind or the statement no longer reads on its own (a typo, a brace): the
    caller then reads the whole text, which also gives the error as it would be given.
    spliced: the caller made `text` with edit.set_value(parsed, a path of `key`, ...), which
    writes only within that statement: the check that the rest is as it was (four copies of
    a large scene's text, 3 ms at 2.3 MB) is left out."""
    from rayscope.core.scene import paths           # here: reading a file needs no parameter paths
    try:
        kind = paths.parse(key).kind
    except paths.PathError:
        return None
    if kind not in _ALONE or key not in parsed.spans:
        return None
    start, end = parsed.spans[key]
    delta = len(text) - len(parsed.text)
    new_end = end + delta
    if new_end <= start or not spliced and (text[:start] != parsed.text[:start] or text[new_end:] != parsed.text[end:]):
        return None
    source = Source(text, filename)
    try:
        reader = _Reader(source, tokenize(source, start, new_end))
        word = reader.take()
        if word.text != kind:
            return None
        field, indexed, body = _ALONE[kind]
        value = reader.block(key, word, getattr(reader, body))
    except SceneError:
        return None
    if reader.peek().kind != END:
        return None
    if hasattr(parsed.spans, "reread"):          # a large scene's (fast_reader.Spans): in arrays
        spans = parsed.spans.reread(key, end, delta, reader.spans)
    else:
        spans = {path: (a + delta if a >= end else a, b + delta if b >= end else b)
                 for path, (a, b) in parsed.spans.items() if path != key and not path.startswith(key + ".")}
        spans.update(reader.spans)
    if indexed and hasattr(getattr(parsed.scene, field), "replaced"):    # fast_reader.Spheres
        value = getattr(parsed.scene, field).replaced(paths.parse(key).index, value)
    elif indexed:
        items = list(getattr(parsed.scene, field))
        items[paths.parse(key).index] = value
        value = tuple(items)
    return Parsed(replace(parsed.scene, **{field: value}), spans, text)


def read_text(path):
    """A scene (lesson, presets) file's text; a missing or unreadable file is a SceneError naming it."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except FileNotFoundError:
        raise SceneError("no such file", str(path), 1, 1) from None
    except IsADirectoryError:
        raise SceneError("is a directory, not a scene file", str(path), 1, 1) from None
    except OSError as e:
        raise SceneError(f"cannot read: {e.strerror}", str(path), 1, 1) from None
    return decode(data, str(path))


def decode(data, filename):
    """The text of a file's bytes: UTF-8 with or without a byte-order mark, line ends CRLF, CR or
    LF (read as LF, as Python's text files read them: what Windows Notepad writes reads too).
    Another encoding is a SceneError at the first byte that is not UTF-8, naming it."""
    skip = len(codecs.BOM_UTF8) if data.startswith(codecs.BOM_UTF8) else 0
    try:
        text = data[skip:].decode("utf-8")
    except UnicodeDecodeError as e:
        at = skip + e.start
        line_start = data.rfind(b"\n", 0, at) + 1
        col = len(data[max(line_start, skip):at].decode("utf-8", "replace")) + 1
        raise SceneError(f"not UTF-8 text: byte 0x{data[at]:02x} (offset {at}) cannot be read as UTF-8 (a Latin-1 or "
                         "other 8-bit file? save it as UTF-8)", filename, data.count(b"\n", 0, at) + 1, col,
                         len(data[skip:at].decode("utf-8", "replace"))) from None
    return text.replace("\r\n", "\n").replace("\r", "\n") if "\r" in text else text


def read_file(path):
    return read_scene(read_text(path), str(path))


def suggestion(word, choices):
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def _describe(token):
    return "end of file" if token.kind == END else repr(token.text)


class _Reader:
    def __init__(self, source, tokens=None):
        self.source = source
        self.tokens = tokenize(source) if tokens is None else tokens
        self.pos = 0
        self.spans = {}

    # -- token cursor ---------------------------------------------------------------
    def peek(self):
        return self.tokens[self.pos]

    def take(self):
        token = self.tokens[self.pos]
        if token.kind != END:
            self.pos += 1
        return token

    def fail(self, message, token):
        return self.source.error(message, token.start, max(1, token.end - token.start))

    def expect(self, text, what=None):
        token = self.take()
        if token.text != text or token.kind not in (PUNCT, WORD):
            raise self.fail(f"expected {what or repr(text)}, found {_describe(token)}", token)
        return token

    def optional_comma(self):
        if self.peek().kind == PUNCT and self.peek().text == ",":
            self.take()

    # -- values ---------------------------------------------------------------------
    def number(self, path, what="a number"):
        token = self.take()
        if token.kind != NUMBER:
            hint = " (numbers must be finite)" if token.text.lower() in ("nan", "inf", "infinity") else ""
            raise self.fail(f"expected {what}, found {_describe(token)}{hint}", token)
        value = float(token.text)
        if not math.isfinite(value):
            raise self.fail(f"number {token.text} is too large to be finite", token)
        self.spans[path] = (token.start, token.end)
        return value, token

    def integer(self, path, what="an integer"):
        value, token = self.number(path, what)
        if value != int(value):
            raise self.fail(f"expected {what}, found {token.text}", token)
        return int(value), token

    def vector(self, path):
        opening = self.take()
        if opening.text != "<":
            raise self.fail(f"expected a vector '<x, y, z>', found {_describe(opening)}", opening)
        values = []
        for k in range(3):
            if k:
                self.expect(",", "',' between vector components")
            values.append(self.number(f"{path}[{k}]", "a number (vector component)")[0])
        closing = self.take()
        if closing.text != ">":
            raise self.fail(f"expected '>' to close the vector, found {_describe(closing)}", closing)
        self.spans[path] = (opening.start, closing.end)
        return tuple(values), opening

    def color(self, path, keyword="rgb"):
        self.expect(keyword, f"'{keyword}'")
        value, opening = self.vector(path)
        for k, c in enumerate(value):
            if c < 0:
                start, end = self.spans[f"{path}[{k}]"]
                raise self.source.error(f"color components must be >= 0, found {c:g}", start, end - start)
        return value

    def check(self, ok, message, path):
        if not ok:
            start, end = self.spans[path]
            raise self.source.error(message, start, end - start)

    # -- blocks ---------------------------------------------------------------------
    def fields(self, path, block, table):
        """Read `keyword value` pairs until '}', each at most once; return {attribute: value}."""
        values, seen = {}, {}
        while True:
            token = self.take()
            if token.text == "}" and token.kind == PUNCT:
                return values, token
            if token.kind != WORD:
                raise self.fail(f"expected a {block} field or '}}', found {_describe(token)}", token)
            if token.text not in table:
                raise self.fail(f"unknown {block} field {token.text!r}{suggestion(token.text, table)}", token)
            if token.text in seen:
                raise self.fail(f"duplicate {block} field {token.text!r} (first given at line {seen[token.text].line})", token)
            seen[token.text] = token
            attribute, kind = table[token.text]
            field_path = f"{path}.{token.text}"
            if kind == "vector":
                values[attribute] = self.vector(field_path)[0]
            elif kind == "integer":
                values[attribute] = self.integer(field_path)[0]
            else:
                values[attribute] = self.number(field_path)[0]

    def block(self, path, start, body):
        self.expect("{", "'{'")
        result, closing = body(path)
        self.spans[path] = (start.start, closing.end)
        return result

    def close(self, block):
        token = self.take()
        if token.text != "}" or token.kind != PUNCT:
            raise self.fail(f"expected '}}' to close {block}, found {_describe(token)}", token)
        return token

    # -- statements -----------------------------------------------------------------
    def camera(self, path):
        values, closing = self.fields(path, "camera", kw.CAMERA_FIELDS)
        camera = Camera(**values)
        if "screen_size" in values:
            self.check(camera.screen_size > 0, f"screen_size must be > 0, found {camera.screen_size:g}", f"{path}.screen_size")
        if "density" in values:
            self.check(1 <= camera.density <= kw.MAX_DENSITY,
                       f"density must be an integer from 1 to {kw.MAX_DENSITY}, found {camera.density}", f"{path}.density")
        if "location" in values:
            self.check(camera.location[2] != 0, "the eye must not lie in the canvas plane (location z must not be 0)",
                       f"{path}.location[2]")
        return camera, closing

    def single_color(self, path):
        values = {}
        if self.peek().text == "rgb":
            values["rgb"] = self.color(f"{path}.rgb")
        return values.get("rgb", (0.0, 0.0, 0.0)), self.close(path)

    def light_source(self, path):
        P, _ = self.vector(f"{path}.position")
        self.optional_comma()
        Ip = self.color(f"{path}.rgb")
        return Light(P, Ip), self.close("light_source")

    def finish(self, path):
        values, closing = self.fields(path, "finish", kw.FINISH_FIELDS)
        finish = Finish(**values)
        for keyword, (attribute, _) in kw.FINISH_FIELDS.items():
            if attribute not in values:
                continue
            value = values[attribute]
            if attribute in ("n", "eta"):
                self.check(value > 0, f"{keyword} must be > 0, found {value:g}", f"{path}.{keyword}")
            else:
                self.check(value >= 0, f"{keyword} must be >= 0, found {value:g}", f"{path}.{keyword}")
        return finish, closing

    def sphere_color(self, path):
        if self.peek().text == "{":
            self.take()
            O = self.color(f"{path}.rgb")
            closing = self.close("color")
        else:  # `color rgb <...>` as POV-Ray also writes it
            O = self.color(f"{path}.rgb")
            closing = self.tokens[self.pos - 1]
        return O, closing

    def sphere(self, path):
        center, _ = self.vector(f"{path}.center")
        self.optional_comma()
        radius, _ = self.number(f"{path}.radius", "the radius (a number)")
        self.check(radius > 0, f"sphere radius must be > 0, found {radius:g}", f"{path}.radius")
        parts, closing = self.parts(path, "sphere")
        return Sphere(center, radius, parts.get("color", (1.0, 1.0, 1.0)), parts.get("finish", Finish())), closing

    def parts(self, path, block, allowed=kw.SPHERE_PARTS):
        """The `color` and `finish` of a sphere (or a preset: presets.py) up to its closing brace,
        each at most once: ({"color": O, "finish": Finish}, the closing token)."""
        parts, seen = {}, {}
        while True:
            token = self.take()
            if token.kind == PUNCT and token.text == "}":
                return parts, token
            if token.kind != WORD:
                raise self.fail(f"expected 'color', 'finish' or '}}' in {block}, found {_describe(token)}", token)
            if token.text not in allowed:
                raise self.fail(f"unknown {block} part {token.text!r}{suggestion(token.text, allowed)}", token)
            if token.text in seen:
                raise self.fail(f"duplicate {token.text!r} in {block} (first given at line {seen[token.text].line})", token)
            seen[token.text] = token
            part_path = f"{path}.{token.text}"
            if token.text == "color":
                O, closing = self.sphere_color(part_path)
                self.spans[part_path] = (token.start, closing.end)
                parts["color"] = O
            else:
                parts["finish"] = self.block(part_path, token, self.finish)

    def global_settings(self, path):
        values, closing = self.fields(path, "global_settings", kw.GLOBAL_FIELDS)
        if "max_trace_level" in values:
            self.check(values["max_trace_level"] >= 1,
                       f"max_trace_level must be an integer >= 1, found {values['max_trace_level']}", f"{path}.max_trace_level")
        if "adc_bailout" in values:
            self.check(values["adc_bailout"] >= 0, f"adc_bailout must be >= 0, found {values['adc_bailout']:g}",
                       f"{path}.adc_bailout")
        return values, closing

    def scene(self):
        parts = {"lights": [], "spheres": []}
        first = {}
        while self.peek().kind != END:
            token = self.take()
            if token.kind != WORD:
                raise self.fail(f"expected a statement ({', '.join(kw.STATEMENTS)}), found {_describe(token)}", token)
            word = token.text
            if word not in kw.STATEMENTS:
                raise self.fail(f"unknown statement {word!r}{suggestion(word, kw.STATEMENTS)}", token)
            if word in first and word not in ("light_source", "sphere"):
                raise self.fail(f"duplicate {word!r} statement (first given at line {first[word].line})", token)
            first.setdefault(word, token)
            if word == "camera":
                parts["camera"] = self.block("camera", token, self.camera)
            elif word == "light_ambient":
                parts["Ia"] = self.block("light_ambient", token, self.single_color)
            elif word == "background":
                parts["background"] = self.block("background", token, self.single_color)
            elif word == "light_source":
                parts["lights"].append(self.block(f"light_source[{len(parts['lights'])}]", token, self.light_source))
            elif word == "sphere":
                parts["spheres"].append(self.block(f"sphere[{len(parts['spheres'])}]", token, self.sphere))
            else:
                parts.update(self.block("global_settings", token, self.global_settings))
        parts["lights"] = tuple(parts["lights"])
        parts["spheres"] = tuple(parts["spheres"])
        return Parsed(Scene(**parts), self.spans, self.source.text)
