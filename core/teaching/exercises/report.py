"""A checked file as the student reads it: per function "N of M pixels agree", and for the first
disagreeing pixel its inputs, the student's value and the lecture's; what went wrong, one line."""
from rayscope.core.teaching.exercises.values import TOLERANCE


def function_lines(r):
    """The function's count, its first problem's line (FILE:LINE: ..., at the line's start) and
    its first disagreeing pixel; only the line where the check could not go through every pixel."""
    if not r.complete:
        return [r.error]
    lines = [f"{r.name}: {r.agree} of {r.total} pixels agree ({r.scene})"]
    if r.error is not None:
        lines.append(r.error)
    if r.first is not None:
        i, j = r.first.pixel
        lines.append(f"  first disagreeing pixel ({i}, {j}):")
        lines += r.first.lines()
    return lines


def report_lines(result):
    """The lines `rayscope exercise check` prints for a FileResult."""
    if result.error is not None:
        return [result.error]
    checked = ", ".join(r.name for r in result.results)
    lines = [f"{result.path}: {len(result.results)} function{'s' if len(result.results) != 1 else ''} "
             f"checked against the lecture's ({checked}); a value agrees within {TOLERANCE:g} "
             f"(relative above 1)"]
    for r in result.results:
        lines += function_lines(r)
    lines += list(result.notes)
    right = sum(r.ok for r in result.results)
    lines.append(f"{right} of {len(result.results)} functions agree at every pixel")
    return lines
