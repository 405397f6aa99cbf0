"""What a student's function returned, read as the kind of value its exercise asks for, and
whether it agrees with the lecture's.

A value agrees when every component is within TOLERANCE of the lecture's, absolutely or relative
to the lecture's size: |yours - lecture's| <= TOLERANCE·max(1, |lecture's|) (docs/exercises.md).
That is far above the rounding by which two right formulas differ (1e-12 at most on the exercise
scenes) and far below what a mistake changes (1/255 of a color, say).
"""
import math
import numbers

TOLERANCE = 1e-6

# kind: (what it is called, components (0: a number), None allowed)
KINDS = {
    "point": ("a point (x, y)", 2, False),
    "t": ("a number t, or None for no hit", 0, True),
    "vector": ("a vector (x, y, z)", 3, False),
    "vector or None": ("a vector (x, y, z), or None for total internal reflection", 3, True),
    "rgb": ("a color (r, g, b)", 3, False),
}


class BadValue(Exception):
    """The value is not of the kind asked: the sentence says what it is and what was due."""


def short(value):
    """A value as the report prints it: floats to 6 significant digits."""
    if value is None:
        return "None"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, complex):
        return f"({value.real:.6g}{value.imag:+.6g}j)"
    if isinstance(value, (tuple, list)):
        return "(" + ", ".join(short(v) for v in value) + ")"
    if hasattr(value, "tolist") and hasattr(value, "__len__"):          # a numpy array
        return short(tuple(value.tolist()))
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def number(x, what):
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        if isinstance(x, numbers.Complex):
            raise BadValue(f"{what} is a complex number (a negative number to a fractional power is complex "
                           f"in Python)")
        raise BadValue(f"{what} is a {type(x).__name__} ({short(x)}), not a real number")
    x = float(x)
    if math.isnan(x):
        raise BadValue(f"{what} is nan")
    if math.isinf(x):
        raise BadValue(f"{what} is {x}")
    return x


def read(kind, value):
    """The value as plain floats (a float, a tuple, or None where allowed), or BadValue."""
    due, size, none_ok = KINDS[kind]
    if value is None:
        if none_ok:
            return None
        raise BadValue(f"returned None; it should return {due}")
    if size == 0:
        if isinstance(value, (tuple, list)) or hasattr(value, "__len__"):
            raise BadValue(f"returned {short(value)}, a sequence; it should return {due}")
        try:
            return number(value, "the value")
        except BadValue as e:
            raise BadValue(f"returned {short(value)}: {e}; it should return {due}") from None
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or not hasattr(value, "__getitem__"):
        raise BadValue(f"returned {short(value)}, {a_kind(value)}; it should return {due}")
    if kind == "point" and len(value) == 3 and value[2] == 0:       # (x, y, 0): the point in space is fine too
        value = tuple(value)[:2]
    if len(value) != size:
        raise BadValue(f"returned {short(list(value) if not isinstance(value, tuple) else value)}, "
                       f"{len(value)} component{'s' if len(value) != 1 else ''}; it should return {due}")
    try:
        return tuple(number(value[c], f"component {c}") for c in range(size))
    except BadValue as e:
        raise BadValue(f"returned {short(tuple(value))}: {e}; it should return {due}") from None


def a_kind(value):
    if isinstance(value, bool):
        return "a bool"
    if isinstance(value, numbers.Real):
        return "a number"
    return f"a {type(value).__name__}"


def gap(value, lecture):
    """How far the value is from the lecture's, in units of TOLERANCE's scale (inf: None against
    a value); it agrees where gap <= TOLERANCE."""
    if value is None or lecture is None:
        return 0.0 if value is lecture else math.inf
    if not isinstance(lecture, tuple):
        return abs(value - lecture) / max(1.0, abs(lecture))
    return max(abs(a - b) / max(1.0, abs(b)) for a, b in zip(value, lecture))


def agrees(value, lecture):
    return gap(value, lecture) <= TOLERANCE
