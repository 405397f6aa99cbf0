"""The file `rayscope exercise start` writes: each exercise's signature, its docstring (what to
write, the slide, a hint) and a body that raises NotImplementedError."""
import textwrap
from pathlib import Path

from rayscope.core.errors import RayscopeError
from rayscope.core.teaching.exercises.catalogue import EXERCISES, exercise

HEADER = '''"""Rayscope exercises: the lecture's formulas, written by you.

Replace each `raise NotImplementedError` with your code, then check the file:

    rayscope exercise check {file}

Every function is called with plain numbers and 3-tuples (x, y, z) or (r, g, b) and returns the
same kind of value; `import math` is all you need. A function you delete keeps the lecture's.
"""
import math
'''


def function_text(e):
    doc = textwrap.indent(f"{e.asks[0].upper()}{e.asks[1:]} ({e.slide}).\n\n{e.doc}\n\nHint: "
                          + "\n".join(textwrap.wrap(e.hint, 92)) + "\n", "    ")
    return f'\n\ndef {e.signature}:\n    """{doc.strip()}\n    """\n    raise NotImplementedError\n'


def template(names, file):
    chosen = [exercise(n) for n in names] if names else list(EXERCISES)
    return HEADER.format(file=file) + "".join(function_text(e) for e in chosen)


def start(name, path):
    """Write the exercise `name` ('all' for every one) to `path`; never over an existing file."""
    names = None if name == "all" else [exercise(name).name]
    p = Path(path)
    if p.is_dir():
        raise RayscopeError(f"{path}: is a folder; name the file to write (e.g. {p / 'exercises.py'})")
    if p.exists():
        raise RayscopeError(f"{path}: already exists; not overwritten (name another file, or move it away)")
    if not p.parent.is_dir():
        raise RayscopeError(f"{path}: cannot write it: no such folder {p.parent}")
    try:
        with open(p, "x", encoding="utf-8") as f:
            f.write(template(names, p.name))
    except OSError as e:
        raise RayscopeError(f"{path}: cannot write it: {e.strerror}") from None
    return names or [e.name for e in EXERCISES]
