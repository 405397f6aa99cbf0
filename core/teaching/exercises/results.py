"""What a check finds, as plain records that cross from the checking child process to the caller
(pickled): a disagreeing pixel, one function's result, a file's. Nothing here imports numpy or
the renderer, so that the command line's own process starts fast."""
from dataclasses import dataclass, field
from typing import Optional

from rayscope.core.teaching.exercises.values import TOLERANCE, short

TIME_LIMIT = 10.0           # seconds for all of one function's calls


@dataclass(frozen=True)
class Disagreement:
    """A pixel at which the student's value is not the lecture's."""
    pixel: tuple
    inputs: tuple           # (name, value) per parameter
    yours: object
    lecture: object
    gap: float              # |yours - lecture's| / max(1, |lecture's|), the largest component's

    def lines(self, indent="    "):
        inputs = ", ".join(f"{name} = {short(value)}" for name, value in self.inputs)
        return [f"{indent}inputs:    {inputs}", f"{indent}yours:     {short(self.yours)}",
                f"{indent}lecture's: {short(self.lecture)}"]


@dataclass(frozen=True)
class FunctionResult:
    """One function's check: how many pixels agree, the first and the worst that do not, and the one
    line of what went wrong when the check could not finish (error)."""
    name: str
    scene: str
    density: int
    agree: int
    total: int
    first: Optional[Disagreement] = None
    worst: Optional[Disagreement] = None
    wrong: tuple = ()       # the disagreeing pixels (i, j)
    error: Optional[str] = None
    tolerance: float = TOLERANCE
    seconds: float = 0.0
    # with detail (the window): every pixel's (pixel, inputs, yours, lecture's), the disagreeing call
    # where one is, else the first; and the scene drawn with this function in place (compose.py)
    pixels: tuple = ()
    theirs: object = None
    complete: bool = True   # every pixel was checked (not: a time limit, a body not written yet)

    @property
    def ok(self):
        return self.error is None and self.agree == self.total

    def _repr_html_(self):
        from rayscope.core.teaching.exercises.html import result_html
        return result_html(self)


@dataclass(frozen=True)
class FileResult:
    """A student's file checked: one FunctionResult per exercise function found in it."""
    path: str
    results: tuple = ()
    error: Optional[str] = None     # the file could not be read (syntax error, ...): one line
    found: tuple = field(default=())
    notes: tuple = ()               # lines about functions not checked (a name near an exercise's)

    @property
    def ok(self):
        return self.error is None and bool(self.results) and all(r.ok for r in self.results)


