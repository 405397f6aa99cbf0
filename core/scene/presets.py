"""Material presets: a sphere's color and finish under a name, in the scene language's own words.

The shipped ones are `scenes/presets.inc` (package data: a file a teacher can read and copy); a
user's own are a file of the same format, wherever the caller keeps it (the app and `rayscope
presets` use `user_path()`, the app's data folder). The format (docs/presets.md):

    // what the preset shows, on one line (the comment line just above `preset`)
    preset glass {
      color { rgb <1, 1, 1> }
      finish { ambient 0 diffuse 0.05 specular 0.9 phong_size 200 transparent 0.9 index 1.5 reflection 0.1 }
    }

`color` and `finish` are read by the scene reader itself, so a mistake is the same one line,
`file:line:col: message`, as in a scene. Every name is one word, usable as
`rayscope render SCENE --preset 'sphere[0]=glass'`.

    library = load(user_path())                       # the shipped presets, then the user's
    text = library.apply(parsed, 0, "glass")          # the scene text with sphere[0] made of glass
    print(library.preset_text("glass"))               # its color and finish, as a scene writes them
"""
import difflib
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import rayscope
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.files import write_whole
from rayscope.core.scene import edit, paths
from rayscope.core.scene.lexer import END, WORD, Source, tokenize
from rayscope.core.scene.model import Finish
from rayscope.core.scene.reader import _Reader, read_scene, read_text, reread, suggestion
from rayscope.core.scene.writer import finish_fields, vector

SHIPPED = Path(rayscope.__file__).parent / "scenes" / "presets.inc"     # beside the bundled scenes
FILE_NAME = "presets.inc"           # the user's own file, in the app's data folder
PARTS = ("color", "finish")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


@dataclass(frozen=True)
class Preset:
    name: str
    description: str            # one line; "" when the file gives none
    O: tuple                    # the color
    finish: Finish              # ka kd ks n kt eta kr
    filename: str = "<text>"
    line: int = 1               # of the `preset` word
    user: bool = False          # from the user's own file, not the shipped one
    span: tuple = (0, 0)        # offsets of its text in its file, the description line included

    def color_text(self):
        return f"color {{ rgb {vector(self.O)} }}"

    def finish_text(self):
        return f"finish {{ {finish_fields(self.finish)} }}"

    def text(self):
        """Its color and finish in the scene language, on two lines: what a sphere of it holds."""
        return f"{self.color_text()}\n{self.finish_text()}"


class PresetError(RayscopeError):
    """A preset name that names none, or a preset that cannot be saved: one line."""


def user_path():
    """Where the user's own presets are kept: `presets.inc` in the app's data folder, the folder Qt's
    QStandardPaths.AppDataLocation gives the app (organization and application "Rayscope"), so the
    window and `rayscope presets` read the same file (tests/test_presets.py holds the two equal)."""
    if sys.platform == "win32":
        base = Path(os.environ.get("APPDATA") or Path.home() / "AppData" / "Roaming")
    elif sys.platform == "darwin":
        base = Path.home() / "Library" / "Application Support"
    else:
        xdg = os.environ.get("XDG_DATA_HOME", "")
        base = Path(xdg) if os.path.isabs(xdg) else Path.home() / ".local" / "share"
    return base / "Rayscope" / "Rayscope" / FILE_NAME


# -- reading -----------------------------------------------------------------------------------

def read_presets(text, filename="<text>", user=False, problems=None):
    """The presets of a file's text, in its order; a mistake is a SceneError at file:line:col.
    With `problems` (a list) a broken preset is left out and its SceneError appended there,
    once; the file's good presets are read all the same (each `preset` word starts one anew)."""
    found = None if problems is None else []
    source, bad = _lenient_source(text, filename, found)
    reader = _Reader(source, tokenize(source))
    out, first = [], {}
    while reader.peek().kind != END:
        start = reader.pos
        try:
            preset = _preset(reader, text, filename, user, first)
        except SceneError as e:
            if problems is None:
                raise
            if not any(reader.tokens[start].start <= offset <= e.offset for offset in bad):
                found.append(e)          # (not the lexer's mistake again, read as a space)
            reader.pos = _next_preset(reader.tokens, start + 1)
            continue
        if any(preset.span[0] <= offset < preset.span[1] for offset in bad):
            continue                     # a character the lexer refused is in it (said already)
        first[preset.name] = preset.line
        out.append(preset)
    if problems is not None:
        problems.extend(sorted(found, key=lambda e: e.offset))
    return out


def _preset(reader, text, filename, user, first):
    """One `preset NAME { color ... finish ... }`, read by the scene reader's own block and parts
    loop (the sphere's: the same messages, `preset` for `sphere`)."""
    word = reader.take()
    if word.kind != WORD or word.text != "preset":
        hint = suggestion(word.text, ["preset"]) if word.kind == WORD else ""
        raise reader.fail(f"expected 'preset', found {_describe(word)}{hint}", word)
    name = reader.take()
    if name.kind != WORD:
        raise reader.fail(f"expected the preset's name (one word), found {_describe(name)}", name)
    if name.text in first:
        raise reader.fail(f"duplicate preset {name.text!r} (first given at line {first[name.text]})", name)
    try:
        parts = reader.block("preset", word, lambda path: reader.parts(path, "preset", PARTS))
    except SceneError as e:
        if e.message == "unknown preset part 'preset'":      # the next preset: this one's '}' is missing
            raise SceneError(f"expected '}}' to close preset {name.text!r}, found 'preset'", e.filename, e.line,
                             e.col, e.offset, e.length) from None
        raise
    closing = reader.tokens[reader.pos - 1]
    start, description = _description(text, word.start)
    return Preset(name.text, description, parts.get("color", (1.0, 1.0, 1.0)), parts.get("finish", Finish()),
                  filename, word.line, user, (start, closing.end))


def _next_preset(tokens, i):
    """The index of the next `preset` word from i (the word is never valid inside a preset)."""
    while tokens[i].kind != END and not (tokens[i].kind == WORD and tokens[i].text == "preset"):
        i += 1
    return i


def _lenient_source(text, filename, problems):
    """(the Source to read, the offsets of characters the lexer refused). Strict (problems None):
    the text as it is. Lenient: each refused character (or unterminated comment's opening) is
    said in `problems` and read as spaces, so the offsets stay and the rest of the file reads."""
    bad = []
    while True:
        source = Source(text, filename)
        if problems is None:
            return source, bad
        try:
            tokenize(source)
            return source, bad
        except SceneError as e:
            if len(bad) >= 100:
                raise
            problems.append(e)
            bad.append(e.offset)
            text = text[:e.offset] + " " * e.length + text[e.offset + e.length:]


def _describe(token):
    return "end of file" if token.kind == END else repr(token.text)


def _description(text, at):
    """(start of the description line, its text): the `//` comment on the line just above offset
    `at` (blank lines between are not allowed: then there is none)."""
    line_start = text.rfind("\n", 0, at) + 1
    if text[line_start:at].strip():
        return at, ""
    above = text.rfind("\n", 0, max(0, line_start - 1)) + 1
    line = text[above:max(above, line_start - 1)].strip()
    if line_start == 0 or not line.startswith("//"):
        return line_start, ""
    return above, line[2:].strip()


def read_presets_file(path, user=False):
    return read_presets(read_text(path), str(path), user)


class Library:
    """Presets by name: the shipped ones, then the user's own."""

    def __init__(self, presets, user_file=None, problems=()):
        self.presets = {p.name: p for p in presets}
        self.user_file = user_file
        self.problems = list(problems)      # the user file's mistakes, when loaded leniently

    def warnings(self):
        """One line per mistake of the user's file, for a command's stderr or the window's message."""
        return [f"warning: {e} (that preset is left out; the others are read)" for e in self.problems]

    def names(self):
        return list(self.presets)

    def __iter__(self):
        return iter(self.presets.values())

    def get(self, name):
        """The preset `name` (a Preset is returned as it is); a name that names none is one line
        with the nearest that does."""
        if isinstance(name, Preset):
            return name
        if name in self.presets:
            return self.presets[name]
        nearest = difflib.get_close_matches(str(name), self.names(), n=1, cutoff=0.0)
        hint = f"did you mean {nearest[0]!r}? " if nearest else ""
        raise PresetError(f"no preset {name!r} ({hint}`rayscope presets` lists them)")

    def preset_text(self, name):
        return self.get(name).text()

    def apply(self, parsed_or_text, sphere_index, preset, filename="<text>"):
        return apply(parsed_or_text, sphere_index, self.get(preset), filename)


def load(user_file=None, lenient=False):
    """The Library of the shipped presets and, when `user_file` names a file that exists, the
    user's own after them. A user's preset may not take a shipped one's name. lenient: a broken
    user file blocks nothing: its good presets are read, and each mistake is kept, once, in the
    Library's `problems` (SceneErrors at file:line:col) for the caller to say."""
    shipped = read_presets_file(SHIPPED)
    own, problems = [], ([] if lenient else None)
    if user_file is not None and os.path.exists(user_file):
        try:
            text = read_text(user_file)
        except SceneError as e:
            if problems is None:
                raise
            problems.append(e)
            text = ""
        own = read_presets(text, str(user_file), user=True, problems=problems)
        taken = {p.name: p for p in shipped}
        for p in own:
            if p.name in taken:
                if problems is None:
                    raise _clash(text, user_file, p)
                problems.append(_clash(text, user_file, p))
        own = [p for p in own if p.name not in taken]
    return Library(shipped + own, user_file, problems or [])


def _clash(text, filename, preset):
    source = Source(text, str(filename))
    name = next(t for t in tokenize(source, preset.span[0]) if t.kind == WORD and t.text != "preset")
    return source.error(f"preset {preset.name!r} is a shipped preset's name: give yours another", name.start,
                        len(name.text))


_SHIPPED = None


def shipped():
    """The Library of the shipped presets alone (read once)."""
    global _SHIPPED
    if _SHIPPED is None:
        _SHIPPED = load()
    return _SHIPPED


def names(user_file=None):
    return load(user_file).names() if user_file else shipped().names()


def get(name, user_file=None):
    return (load(user_file) if user_file else shipped()).get(name)


def preset_text(name, user_file=None):
    """The preset's color and finish as the scene language writes them (two lines)."""
    return get(name, user_file).text()


# -- applying ----------------------------------------------------------------------------------

def apply(parsed_or_text, sphere_index, preset, filename="<text>", user_file=None):
    """The scene's text with sphere[sphere_index]'s color and finish made those of `preset` (a
    Preset or a name): only that sphere's `color` and `finish` change (written where absent), the
    rest of the text stays as it was. A sphere the scene lacks is a PathError naming the nearest."""
    parsed = read_scene(parsed_or_text, filename) if isinstance(parsed_or_text, str) else parsed_or_text
    preset = get(preset, user_file) if not isinstance(preset, Preset) else preset
    key = _sphere_key(parsed.scene, sphere_index)
    for field, value in ((f"{key}.color.rgb", preset.O), (f"{key}.finish.ambient", preset.finish.ka)):
        block = field.rpartition(".")[0]
        if block not in parsed.spans:         # create the block, then replace it whole below
            text = edit.set_value(parsed, field, value)
            parsed = reread(parsed, text, key, filename, spliced=True) or read_scene(text, filename)
    text = parsed.text
    replacements = sorted(((parsed.spans[f"{key}.color"], preset.color_text()),
                           (parsed.spans[f"{key}.finish"], preset.finish_text())), reverse=True)
    for (start, end), new in replacements:          # from the back, so earlier offsets hold
        text = text[:start] + new + text[end:]
    return text


def _sphere_key(scene, sphere_index):
    """'sphere[K]' for K or the text 'sphere[K]', checked against the scene (PathError otherwise)."""
    p = paths.parse(sphere_index) if isinstance(sphere_index, str) else paths.Path("sphere", int(sphere_index))
    if p.kind != "sphere" or p.field is not None:
        raise paths.PathError(f"{sphere_index!r} is not a sphere (name one as 'sphere[0]')")
    return str(paths.check(scene, p))


# -- swatches -----------------------------------------------------------------------------------

SWATCH = """\
// the standard ball a preset's swatch shows it on: sphere 0, on a ground, before two colored balls
camera {{ location <0, 6, 80>  screen_size 44  density {density} }}
light_ambient {{ rgb <0.25, 0.25, 0.25> }}
background {{ rgb <0.35, 0.45, 0.65> }}
light_source {{ <-60, 90, 120>, rgb <1, 1, 1> }}
sphere {{ <0, 0, 0>, 15
  {color}
  {finish}
}}
sphere {{ <-17, 11, -45>, 11  color {{ rgb <1, 0.25, 0.2> }}  finish {{ ambient 0.3 diffuse 0.7 }} }}
sphere {{ <17, -4, -45>, 11  color {{ rgb <0.2, 0.85, 0.3> }}  finish {{ ambient 0.3 diffuse 0.7 }} }}
sphere {{ <0, -1015, 0>, 1000  color {{ rgb <0.8, 0.8, 0.75> }}  finish {{ ambient 0.3 diffuse 0.6 reflection 0.1 }} }}
"""


def swatch_text(preset, density=64, user_file=None):
    """The scene text of a preset's swatch: sphere 0 of that material on a ground, before two
    colored balls and a blue background, so that glass bends them, a mirror shows them and a
    matte ball is shaded. The same preset text gives the same swatch: cache by preset.text()."""
    preset = get(preset, user_file) if not isinstance(preset, Preset) else preset
    return SWATCH.format(density=int(density), color=preset.color_text(), finish=preset.finish_text())


# -- saving the user's own ---------------------------------------------------------------------

def save_user_preset(path, name, description, sphere, replace=False):
    """Write the color and finish of `sphere` (a model Sphere, or a Preset) as the user's preset
    `name` into the file `path` (created with its folder where absent), after the presets already
    there; with replace=True a preset of that name in the file is rewritten in its place. The file
    is written whole or not at all (core/files.py: never truncated). Returns the saved Preset."""
    if not isinstance(name, str) or not _NAME.fullmatch(name):
        raise PresetError(f"preset name {name!r} must be one word (letters, digits and _, not starting with a digit)")
    description = " ".join(str(description or "").split())
    if name in shipped().presets:
        raise PresetError(f"{name!r} is a shipped preset's name: give yours another")
    path = Path(path)
    text = read_text(path) if path.exists() else ""
    own = {p.name: p for p in read_presets(text, str(path), user=True)}
    entry = (f"// {description}\n" if description else "") + f"preset {name} {{\n" \
        f"  {Preset(name, '', sphere.O, sphere.finish).color_text()}\n" \
        f"  {Preset(name, '', sphere.O, sphere.finish).finish_text()}\n}}"
    if name in own and not replace:
        raise PresetError(f"{path}:{own[name].line}: a preset {name!r} is there already (replace it, or give another name)")
    if name in own:
        start, end = own[name].span
        new_text = text[:start] + entry + text[end:]
    else:
        head = text.rstrip("\n") + "\n\n" if text.strip() else "// Your own material presets (docs/presets.md)\n\n"
        new_text = head + entry + "\n"
    saved = next(p for p in read_presets(new_text, str(path), user=True) if p.name == name)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise PresetError(f"{path}: cannot write the presets file: {(e.strerror or str(e)).lower()}") from None
    write_whole(path, new_text, "the presets file")
    return saved


__all__ = ["Preset", "PresetError", "Library", "SceneError", "SHIPPED", "user_path", "read_presets",
           "read_presets_file", "load", "shipped", "names", "get", "preset_text", "apply", "swatch_text",
           "save_user_preset"]
