"""A lesson: the lecture (or a teacher's own) as steps, each a scene, a state of the window and
the text to say, read from a small text file (docs/lesson-format.md is its reference).

    # a comment
    [lesson]
    title = Phong's n
    intro = One sphere, two highlights.

    [step]
    title = A broad highlight
    slides = 11-14
    scene = specular_small_n
    show = specular
    pixel = 114 114
    do = Click the highlight.
    point = R·V is close to 1 there,
        and (R·V)^n falls off slowly around it.
    sphere[0].finish.phong_size = 5

`read_lesson(path)` reads and checks a whole file (every scene, parameter path, value and state
with the project's own readers) and returns a Lesson of frozen Steps; any mistake is one
SceneError line `file:line:col: message`. `step_scene_text(step)` gives the step's scene text
with its `set` lines written in, as the window opens it: (text, name, path). `screenshot_argv`
gives the window's command line for a step's picture. LECTURE_LESSON is the lecture's own lesson
(docs/lesson.md is made from it by docs/make_lesson.py).
"""
import difflib
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import rayscope
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.explain.term_views import FULL

LECTURE_LESSON = str(Path(rayscope.__file__).parent / "scenes" / "lecture.lesson")

# the panels a step may raise (the window's --view names; app/panels.py has the same list)
VIEWS = ("inspector", "side", "algorithm", "derivation", "profile", "lobe", "speed")
METHODS = ("robust", "naive")
MAX_AA = 4                       # the window's antialiasing goes to 4 x 4
PRECISIONS = ("float64", "float32")
SECTIONS = ("lesson", "step")
LESSON_KEYS = ("title", "intro")
# a step's keys: its text, then its state, in the order docs/lesson-format.md lists them
TEXT_KEYS = ("title", "slides", "scene", "do", "point", "picture", "caption")
STATE_KEYS = ("show", "normalize", "view", "step", "method", "precision", "aa", "whole_tree", "vectors", "legend",
              "grid", "pixel", "pin", "presentation")
TOGGLES = ("normalize", "whole_tree", "vectors", "legend", "grid", "pin", "presentation")   # yes or no
STEP_KEYS = TEXT_KEYS + STATE_KEYS
TRUE, FALSE = ("yes", "true", "on"), ("no", "false", "off")
_KEY = re.compile(r"[A-Za-z_][\w.\[\]]*")


@dataclass(frozen=True)
class Setting:
    """One `PATH = VALUE` line of a step: a value written into the step's scene text."""
    path: str                    # a parameter path (core/scene/paths.py), as text
    value: object                # a float, or a 3-tuple of floats for a vector
    text: str                    # the value as the lesson writes it
    line: int


@dataclass(frozen=True)
class Step:
    number: int                  # from 1, in the file's order
    title: str
    slides: str = ""             # "11-14", "8", "5 and 21"; "" for none
    scene: str = ""              # as written: an example's name or a file; "" for the lecture scene
    scene_path: str = ""         # the file it names (absolute); "" for the built-in lecture scene
    do: str = ""                 # what to do (Markdown: **bold**, `code`; paragraphs split by a blank line)
    point: str = ""              # what to point out
    picture: str = ""            # the picture's short name (docs/lesson/NN-PICTURE.png)
    caption: str = ""            # the picture's caption
    # the window's state
    show: str = None             # a term view's full name (term_views.view_names), None: the image
    view: str = None             # the panel to raise (VIEWS), None: the window's default
    algorithm_step: int = None   # with view = algorithm: the step shown, from 1 (the file's `step`)
    method: str = "robust"
    precision: str = "float64"
    aa: int = None               # antialiasing A x A, 1 (off) to 4; None: as the time allows (the window's auto)
    normalize: bool = False      # a term view brightened to white
    whole_tree: bool = False
    vectors: bool = True         # the vectors drawn over the image
    legend: bool = True          # the key of what is drawn
    grid: bool = False           # slide 25's pixel grid
    pixel: tuple = None          # (I, J) to click: column, row from the top left
    pin: bool = False            # Pin Q at the clicked pixel
    presentation: bool = False
    settings: tuple = ()         # Setting, in the file's order
    line: int = 1                # the line of its [step]
    source: str = ""             # the lesson file

    @property
    def heading(self):
        """'The specular term and n (slides 11-14)'."""
        if not self.slides:
            return self.title
        word = "slide" if re.fullmatch(r"\d+", self.slides) else "slides"
        return f"{self.title} ({word} {self.slides})"

    @property
    def scene_label(self):
        return self.scene or "the lecture scene"

    @property
    def look(self):
        """The window's look at this step (its scene comes from step_scene_text)."""
        from rayscope.core.teaching.look import Look
        return Look(view=self.show or FULL, normalize=self.normalize, aa=self.aa, method=self.method,
                    precision=self.precision, whole_tree=self.whole_tree, vectors=self.vectors, legend=self.legend,
                    grid=self.grid, pixel=self.pixel, pin=self.pin, presentation=self.presentation,
                    panel=self.view, algorithm_step=self.algorithm_step)


@dataclass(frozen=True)
class Lesson:
    path: str
    title: str
    intro: str
    steps: tuple = field(default_factory=tuple)


# -- reading ----------------------------------------------------------------------------------

@dataclass
class _Entry:
    key: str
    value: str                   # continuation lines joined: paragraphs split by "\n\n"
    line: int
    col: int                     # of the key
    value_col: int               # of the value's first character (on the key's line)


def read_lesson(path):
    """The Lesson in the file at `path`, every step checked; a mistake is a one-line SceneError."""
    from rayscope.core.scene.reader import decode
    path = str(path)
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise RayscopeError(f"{path}: cannot read the lesson: {(e.strerror or str(e)).lower()}") from None
    try:
        text = decode(data, path)          # UTF-8 with or without a byte-order mark, CRLF or LF
    except SceneError as e:
        raise RayscopeError(str(e)) from None
    return read_lesson_text(text, path)


def read_lesson_text(text, filename="<lesson>"):
    """read_lesson for a text already read; `filename` names it in errors and places its scenes."""
    sections = _sections(text, filename)
    head = {"title": "", "intro": ""}
    steps = []
    for kind, line, entries in sections:
        if kind == "lesson":
            head.update({e.key: e.value for e in entries})
        else:
            steps.append(_step(len(steps) + 1, line, entries, filename))
    if not steps:
        lines = max(1, len(text.splitlines()))
        raise SceneError("a lesson needs at least one [step]", filename, lines, 1)
    return Lesson(filename, head["title"], head["intro"], tuple(steps))


def _sections(text, filename):
    """[(kind, line, [_Entry])]: the file's sections, their keys checked against the format."""
    sections, entry, blank_run = [], None, 0

    def error(message, line, col):
        return SceneError(message, filename, line, col)

    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.rstrip()
        stripped = line.lstrip()
        if not stripped:
            blank_run += 1
            continue
        if stripped.startswith("#") and not line[0].isspace():
            blank_run = 0
            continue
        if line[0].isspace():                          # a continuation of the value above
            if entry is None:
                raise error("an indented line continues nothing (a value starts as 'key = value')",
                            n, len(line) - len(stripped) + 1)
            sep = "\n\n" if blank_run and entry.value else " "
            entry.value = (entry.value + sep + stripped) if entry.value else stripped
            blank_run = 0
            continue
        blank_run, entry = 0, None
        if line.startswith("["):
            m = re.fullmatch(r"\[\s*([^\]]*?)\s*\]", line)
            if m is None:
                raise error("a section is '[step]' or '[lesson]' alone on its line", n, 1)
            kind = m.group(1)
            if kind not in SECTIONS:
                raise error(f"unknown section '[{kind}]'{_did_you_mean(kind, SECTIONS, '[', ']')}", n, 2)
            if kind == "lesson" and sections:
                raise error("[lesson] comes once, before the first [step]", n, 1)
            sections.append((kind, n, []))
            continue
        m = re.match(r"([^=\s]+)\s*=\s*", line)
        if m is None or not _KEY.fullmatch(m.group(1)):
            raise error(f"expected 'key = value', '[step]' or '[lesson]', found {stripped[:30]!r}", n, 1)
        if not sections:
            raise error(f"{m.group(1)!r} before the first [step] (or [lesson])", n, 1)
        kind, _, entries = sections[-1]
        key = m.group(1)
        entry = _Entry(key, line[m.end():], n, 1, m.end() + 1)
        _check_key(entry, kind, entries, filename)
        entries.append(entry)
    return sections


def _check_key(entry, kind, entries, filename):
    from rayscope.core.scene import paths
    keys = LESSON_KEYS if kind == "lesson" else STEP_KEYS
    is_path = kind == "step" and entry.key not in keys and re.match(r"[A-Za-z_]+", entry.key).group() in paths.KINDS
    if entry.key not in keys and not is_path:
        if kind == "step" and ("." in entry.key or "[" in entry.key):
            try:
                paths.parse(entry.key)
            except paths.PathError as e:
                raise SceneError(str(e), filename, entry.line, entry.col, length=len(entry.key)) from None
        raise SceneError(f"unknown {kind} field {entry.key!r}{_did_you_mean(entry.key, keys)}",
                         filename, entry.line, entry.col, length=len(entry.key))
    first = next((e for e in entries if e.key == entry.key), None)
    if first is not None:
        raise SceneError(f"{entry.key!r} is given twice in this {kind} (first on line {first.line})",
                         filename, entry.line, entry.col)


def _did_you_mean(word, choices, before="'", after="'"):
    near = difflib.get_close_matches(word, choices, n=1, cutoff=0.5)
    return f" (did you mean '{before.strip(chr(39))}{near[0]}{after.strip(chr(39))}'?)" if near else ""


def _step(number, line, entries, filename):
    """The Step of one [step] section: its scene read, its state and settings checked against it."""
    from rayscope.core.scene import paths
    from rayscope.core.scene.edit import set_value
    from rayscope.core.scene.reader import read_scene
    given = {e.key: e for e in entries if e.key in STEP_KEYS}
    sets = [e for e in entries if e.key not in STEP_KEYS]

    def error(message, e, at_value=True):
        return SceneError(message, filename, e.line, e.value_col if at_value else e.col)

    if "title" not in given or not given["title"].value:
        e = given.get("title")
        raise SceneError("a step needs a title ('title = ...')" if e is None else "the title is empty",
                         filename, line if e is None else e.line, 1 if e is None else e.value_col)
    fields = {k: given[k].value for k in TEXT_KEYS if k in given}
    scene_path, (text, name) = "", _lecture()
    if "scene" in given:
        scene_path, text, name = _scene(given["scene"], filename, error)
    settings = []
    parsed = _read(text, name, given.get("scene"), filename, error)
    for e in sets:
        p = _path(e, parsed.scene, paths, error)
        value = _value(e, p, paths, error)
        try:
            new_text = set_value(parsed, p, value)
        except RayscopeError as why:
            raise error(str(why), e, at_value=False) from None
        try:
            parsed = read_scene(new_text, name)
        except SceneError as why:
            raise error(f"{p} = {e.value}: {why.message}", e) from None
        settings.append(Setting(str(p), value, e.value, e.line))
    scene = parsed.scene
    state = _state(given, scene, error)
    return Step(number=number, line=line, source=filename, scene_path=scene_path, settings=tuple(settings),
                **fields, **state)


def _lecture():
    from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT
    return LECTURE_TEXT, LECTURE_NAME


def _scene(e, filename, error):
    """(absolute path, text, name) of the scene a step names: a file beside the lesson (or as
    given), else a bundled example."""
    from rayscope.core.scene.examples import example_path, nearest_example
    from rayscope.core.scene.reader import read_text
    name = e.value
    if not name:
        raise error("scene is empty (name an example, as 'mirror', or a .pov file)", e)
    here = os.path.join(os.path.dirname(os.path.abspath(filename)), os.path.expanduser(name))
    path = here if os.path.isfile(here) else (str(example_path(name)) if example_path(name) else None)
    if path is None:
        near = nearest_example(name)
        hint = f"did you mean {near!r}? " if near else ""
        raise error(f"no scene {name!r}: not a file nor an example ({hint}`rayscope examples` lists them)", e)
    try:
        text = read_text(path)
    except SceneError as why:
        raise error(f"scene {name!r}: {why.message}", e) from None
    return os.path.abspath(path), text, os.path.basename(path)


def _read(text, name, e, filename, error):
    from rayscope.core.scene.reader import read_scene
    try:
        return read_scene(text, name)
    except SceneError as why:
        raise error(f"scene {e.value!r} does not read: {why}", e) from None


def _path(e, scene, paths, error):
    try:
        p = paths.check(scene, e.key)
    except paths.PathError as why:
        raise error(str(why), e, at_value=False) from None
    if p.type in (paths.OBJECT, paths.BLOCK):
        raise error(f"{p} is not a value: name one of its fields", e, at_value=False)
    return p


def _value(e, p, paths, error):
    """The value of a `PATH = VALUE` line, read with the scene language's own tokens: a number,
    or for a vector '<x, y, z>'."""
    from rayscope.core.scene.lexer import NUMBER, Source, tokenize
    try:
        tokens = [t for t in tokenize(Source(e.value, "<value>"))][:-1]
    except SceneError as why:
        raise error(f"{p}: {why.message}", e) from None
    words = [t.text for t in tokens]
    if p.type == paths.VECTOR:
        ok = (len(tokens) == 7 and words[0] == "<" and words[6] == ">" and words[2] == words[4] == ","
              and all(tokens[k].kind == NUMBER for k in (1, 3, 5)))
        if not ok:
            raise error(f"{p} is a vector: write it as <x, y, z>, found {e.value!r}", e)
        return tuple(float(words[k]) for k in (1, 3, 5))
    if len(tokens) != 1 or tokens[0].kind != NUMBER:
        raise error(f"{p} is a number, found {e.value!r}", e)
    value = float(words[0])
    if p.type == paths.INTEGER:
        if not re.fullmatch(r"[+-]?\d+", words[0]):
            raise error(f"{p} is an integer, found {e.value!r}", e)
        return int(words[0])
    return value


def _state(given, scene, error):
    """The step's window state from its keys, each checked as the window's options are."""
    from rayscope.core.explain.term_views import resolve_view
    out = {}
    if "show" in given and given["show"].value:
        try:
            out["show"] = resolve_view(given["show"].value, len(scene.lights))
        except RayscopeError as why:
            raise error(str(why).replace("--show: ", "show: ", 1), given["show"]) from None
    if "view" in given:
        e = given["view"]
        if e.value not in VIEWS:
            raise error(f"no panel {e.value!r}{_did_you_mean(e.value, VIEWS)}; the panels: {', '.join(VIEWS)}", e)
        out["view"] = e.value
    if "step" in given:
        e = given["step"]
        out["algorithm_step"] = _integer(e, error, 1)
        if out.get("view") != "algorithm":
            raise error("step K is a step of the algorithm panel: it needs 'view = algorithm'", e, at_value=False)
    for key, choices in (("method", METHODS), ("precision", PRECISIONS)):
        if key in given:
            e = given[key]
            if e.value not in choices:
                raise error(f"unknown {key} {e.value!r} (choose {' or '.join(choices)})", e)
            out[key] = e.value
    if "aa" in given:
        out["aa"] = _integer(given["aa"], error, 1, MAX_AA)
    for key in TOGGLES:
        if key in given:
            e = given[key]
            word = e.value.lower()
            if word not in TRUE + FALSE:
                raise error(f"{key} is yes or no, found {e.value!r}", e)
            out[key] = word in TRUE
    if "pixel" in given:
        e = given["pixel"]
        words = e.value.replace(",", " ").split()
        if len(words) != 2 or not all(re.fullmatch(r"\d+", w) for w in words):
            raise error(f"pixel is two whole numbers I J (column, row), found {e.value!r}", e)
        i, j = int(words[0]), int(words[1])
        d = scene.camera.density
        if not (i < d and j < d):
            raise error(f"pixel ({i}, {j}) is outside the {d} x {d} image (columns and rows run from 0 to {d - 1})", e)
        out["pixel"] = (i, j)
    for key in ("pin", "whole_tree"):
        if out.get(key) and "pixel" not in out:
            raise error(f"{key} needs a pixel to click ('pixel = I J')", given[key], at_value=False)
    if "algorithm_step" in out and "pixel" not in out:
        raise error("the algorithm panel steps through a clicked pixel: give 'pixel = I J'", given["step"],
                    at_value=False)
    return out


def _integer(e, error, low, high=None):
    if not re.fullmatch(r"\d+", e.value) or int(e.value) < low or (high is not None and int(e.value) > high):
        span = f"from {low}" if high is None else f"from {low} to {high}"
        raise error(f"{e.key} is a whole number {span}, found {e.value!r}", e)
    return int(e.value)


# -- using a step -----------------------------------------------------------------------------

def step_scene_text(step):
    """(text, name, path) of the step's scene as the window opens it: the file's text (the
    lecture's built-in text when the step names none) with the step's `set` lines written in.
    `path` is the file it came from ("" for the built-in scene); where the step has settings
    the text differs from that file's."""
    from rayscope.core.scene.edit import set_value
    from rayscope.core.scene.reader import read_scene, read_text
    if step.scene_path:
        text, name, path = read_text(step.scene_path), os.path.basename(step.scene_path), step.scene_path
    else:
        (text, name), path = _lecture(), ""
    for s in step.settings:
        text = set_value(read_scene(text, name), s.path, s.value)
    return text, name, path


def scene_argument(step, relative_to=None):
    """The SCENE word of the window's command line for this step: the example's name, or the
    file's path (relative to `relative_to` when given); None for the built-in lecture scene."""
    if not step.scene:
        return None
    from rayscope.core.scene.examples import example_path
    if example_path(step.scene) is not None and os.path.samefile(str(example_path(step.scene)), step.scene_path):
        return step.scene
    return os.path.relpath(step.scene_path, relative_to) if relative_to else step.scene_path


def screenshot_argv(step, out, relative_to=None):
    """The window's options (after `rayscope`) that open this step's state and save it to `out`:
    the state's own options, or for a step with `set` lines (its scene is no file) the window's
    `--lesson K` (with `--lesson-file` for a lesson other than the lecture's)."""
    argv = ["--screenshot", out]
    if step.settings:
        if os.path.abspath(step.source) != os.path.abspath(LECTURE_LESSON):
            argv += ["--lesson-file", os.path.relpath(step.source, relative_to) if relative_to else step.source]
        return argv + ["--lesson", str(step.number)]
    scene = scene_argument(step, relative_to)
    if scene:
        argv.append(scene)
    if step.presentation:
        argv.append("--presentation")
    if step.show:
        argv += ["--show", step.show]
    if step.pixel:
        argv += ["--inspect", str(step.pixel[0]), str(step.pixel[1])]
    if step.view:
        argv += ["--view", step.view]
    if step.algorithm_step is not None:
        argv += ["--step", str(step.algorithm_step)]
    if step.method != "robust":
        argv += ["--method", step.method]
    if step.precision != "float64":
        argv += ["--precision", step.precision]
    if step.aa is not None:
        argv += ["--aa", str(step.aa)]
    for on, flag in ((step.whole_tree, "--whole-tree"), (step.pin, "--pin"), (step.normalize, "--normalize"),
                     (step.grid, "--grid"), (not step.vectors, "--no-vectors"), (not step.legend, "--no-legend")):
        if on:
            argv.append(flag)
    return argv
