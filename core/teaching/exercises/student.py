"""A student's file read as Python: its exercise functions, or one line saying why it cannot be
read (`FILE:LINE:COL: message` for a syntax error, FILE:LINE for an exception while it loads)."""
import contextlib
import io
import types
from pathlib import Path

from rayscope.core.errors import SceneError
from rayscope.core.teaching.exercises.catalogue import EXERCISES
from rayscope.core.teaching.exercises.clock import TimeLimit, time_limit

LOAD_LIMIT = 10.0           # seconds for the file's own top-level code


class StudentFileError(SceneError):
    """The file cannot be checked: str() is its one line, FILE:LINE:COL: message."""


def first_line(e):
    text = str(e).strip().splitlines()
    return text[0] if text else ""


def read_source(path, shown):
    p = Path(path)
    if p.is_dir():
        raise StudentFileError("it is a folder, not a Python file", shown, 1, 1)
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise StudentFileError("no such file", shown, 1, 1) from None
    except UnicodeDecodeError as e:
        raise StudentFileError(f"not UTF-8 text ({e.reason})", shown, 1, 1) from None
    except OSError as e:
        raise StudentFileError(f"cannot read it: {e.strerror}", shown, 1, 1) from None


def load(path, shown=None):
    """(module, {name: function}, notes) of the exercise functions defined in the file at `path`
    (notes: misnamed());
    StudentFileError if it does not compile or raises while it runs. shown: the file's name in
    messages (default: path as given). The file's own prints are swallowed."""
    shown = shown or str(path)
    source = read_source(path, shown)
    filename = str(Path(path).resolve())
    try:
        code = compile(source, filename, "exec")
    except SyntaxError as e:
        raise StudentFileError(f"{type(e).__name__}: {e.msg}", shown, e.lineno or 1, e.offset or 1) from None
    except ValueError as e:                        # source code string cannot contain null bytes
        raise StudentFileError(first_line(e), shown, 1, 1) from None
    module = types.ModuleType("student")
    module.__file__ = filename
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()), \
                time_limit(LOAD_LIMIT):
            exec(code, module.__dict__)
    except (Exception, SystemExit, TimeLimit) as e:
        line, tb = 1, e.__traceback__
        while tb is not None:
            if tb.tb_frame.f_code.co_filename == filename:
                line = tb.tb_lineno
            tb = tb.tb_next
        if isinstance(e, TimeLimit):
            raise StudentFileError(f"stopped after {LOAD_LIMIT:g} s while the file loads: its top-level code "
                                   f"did not finish (an endless loop?)", shown, line, 1) from None
        text = first_line(e)
        raise StudentFileError(f"{type(e).__name__}{': ' + text if text else ''} (while the file loads)",
                               shown, line, 1) from None
    found = {}
    for exercise in EXERCISES:
        fn = module.__dict__.get(exercise.name)
        if isinstance(fn, types.FunctionType):
            found[exercise.name] = fn
    notes = misnamed(module, found, filename, shown)
    if not found:
        names = ", ".join(e.name for e in EXERCISES)
        hint = f"; {notes[0].split(': ', 1)[1]}" if notes else ""
        raise StudentFileError(f"no exercise function in the file (the exercises: {names}; "
                               f"`rayscope exercise start NAME FILE` writes one){hint}", shown, 1, 1)
    return module, found, notes


def misnamed(module, found, filename, shown):
    """A line for each function of the file whose name is near an exercise's but not it (hitSphere,
    Reflect): it is not checked, and the student should know."""
    import difflib
    names = [e.name for e in EXERCISES if e.name not in found]
    notes = []
    for name, fn in module.__dict__.items():
        if not isinstance(fn, types.FunctionType) or fn.__code__.co_filename != filename or name in found:
            continue
        near = difflib.get_close_matches(name.lower().replace("_", ""), [n.replace("_", "") for n in names],
                                         n=1, cutoff=0.75)
        if near:
            meant = next(n for n in names if n.replace("_", "") == near[0])
            notes.append(f"{shown}:{fn.__code__.co_firstlineno}: {name} is not checked: "
                         f"no exercise has that name (did you mean '{meant}'?)")
    return tuple(notes)
