"""`rayscope.exercise`: the exercises in a notebook or a script (docs/exercises.md).

    import rayscope.exercise as ex
    def reflect(N, L): ...
    ex.check(reflect)                    # or ex.check(fn, exercise="reflect")
    ex.check(reflect).ok, .agree, .total, .worst

No Qt; a function is checked in the caller's process, a file (check_file) in a child process.
"""
from rayscope.core.teaching.exercises.api import check, check_file, exercises, start

__all__ = ["check", "check_file", "exercises", "start"]
