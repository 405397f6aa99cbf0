"""A student's function against the lecture's, pixel by pixel: the function is called with what
the renderer computes at each pixel of its exercise's scene (cases.py), and its value compared
with the lecture's (reference.py) within values.TOLERANCE.

What goes wrong in the student's code is one line naming the student's file and line, the
function and the pixel: an exception (no frame of Rayscope's own), a value of the wrong kind or
NaN (the line of the `return` that gave it), a call that does not return within the time limit,
or a body still raising NotImplementedError. The check runs in the caller's process: the command
line and the window run it in a child process (runner.py); a notebook calls it directly (api.py).
"""
import sys
import time
from functools import lru_cache

from rayscope.core.teaching.exercises.cases import pixel_cases
from rayscope.core.teaching.exercises.catalogue import BY_NAME
from rayscope.core.teaching.exercises.clock import TimeLimit, time_limit
from rayscope.core.teaching.exercises.pixels import scene_of
from rayscope.core.teaching.exercises.reference import LECTURE
from rayscope.core.teaching.exercises.results import TIME_LIMIT, Disagreement, FunctionResult
from rayscope.core.teaching.exercises.values import BadValue, agrees, gap, read


@lru_cache(maxsize=None)
def lecture_values(name):
    """[((i, j), [(args, the lecture's value), ...]), ...] for exercise `name`."""
    ref = LECTURE[name]
    return [(pixel, [(args, ref(*args)) for args in calls]) for pixel, calls in pixel_cases(BY_NAME[name])]


def student_line(tb, filename):
    """The line of the innermost frame of the traceback in the student's file, or None."""
    line = None
    while tb is not None:
        if tb.tb_frame.f_code.co_filename == filename:
            line = tb.tb_lineno
        tb = tb.tb_next
    return line


def return_line(fn, args):
    """The line of the `return` by which fn(*args) returned (the call is made again, traced)."""
    line = [fn.__code__.co_firstlineno]

    def tracer(frame, event, arg):
        if frame.f_code is not fn.__code__:
            return None
        if event == "return":
            line[0] = frame.f_lineno
        return tracer
    before = sys.gettrace()
    sys.settrace(tracer)
    try:
        with time_limit(1.0):
            fn(*args)
    except BaseException:
        pass
    finally:
        sys.settrace(before)
    return line[0]


def check_function(fn, name=None, shown_as=None, seconds=TIME_LIMIT, detail=False):
    """FunctionResult of fn against exercise `name` (by default fn's own name). shown_as: the
    student's file as the messages name it (default: the file fn was defined in). detail: keep
    every pixel's values and draw the scene with fn in place (FunctionResult.pixels, .theirs).

    A pixel at which fn raises or returns what is not the kind asked for disagrees, and the check
    goes on; the first such is `error`, one line, with how many more pixels had a problem. An
    endless loop (the time limit) or a body still raising NotImplementedError ends the check."""
    name = name or fn.__name__
    exercise = BY_NAME[name]
    filename = fn.__code__.co_filename
    shown = shown_as or filename
    expected = lecture_values(name)
    density = scene_of(exercise.scene).camera.density
    agree, first, worst, wrong, values = 0, None, None, [], []
    problem, problems = None, 0          # the first pixel's problem (one line), and how many pixels had one
    pixel = None
    start = time.perf_counter()

    def result(stop=None):
        theirs = None
        if detail and stop is None:
            from rayscope.core.teaching.exercises.compose import render_with
            try:
                with time_limit(seconds):
                    theirs = render_with(exercise.scene, {name: fn})
            except TimeLimit:
                pass
        error = stop or problem
        if stop is None and problems > 1:
            error += f" (and at {problems - 1} more pixel{'s' if problems > 2 else ''})"
        return FunctionResult(name, exercise.scene, density, agree, len(expected), first, worst, tuple(wrong), error,
                              seconds=time.perf_counter() - start, pixels=tuple(values), theirs=theirs,
                              complete=stop is None)

    def where(line):
        return f"{shown}:{line}: {name} at pixel ({pixel[0]}, {pixel[1]})"

    def raised(e):
        line = student_line(e.__traceback__, filename) or fn.__code__.co_firstlineno
        text = str(e).splitlines()[0] if str(e) else ""
        return f"{where(line)}: {type(e).__name__}{': ' + text if text else ''}"
    try:
        with time_limit(seconds):
            for pixel, calls in expected:
                bad, trouble, shown_call = None, None, None
                for args, lecture in calls:
                    try:
                        yours = read(exercise.returns, fn(*args))
                    except (TimeLimit, NotImplementedError):
                        raise
                    except BadValue as e:
                        trouble = trouble or (None if problem else f"{where(return_line(fn, args))}: {e}")
                        trouble = trouble or "bad"
                        continue
                    except (Exception, SystemExit) as e:
                        trouble = trouble or (None if problem else raised(e))
                        trouble = trouble or "raised"
                        continue
                    g = gap(yours, lecture)
                    if not agrees(yours, lecture) and (bad is None or g > bad.gap):
                        bad = Disagreement(pixel, tuple(zip(exercise.params, args)), yours, lecture, g)
                    if detail and shown_call is None:
                        shown_call = (pixel, tuple(zip(exercise.params, args)), yours, lecture)
                if trouble is not None:
                    problems += 1
                    problem = problem or trouble
                if detail and (bad is not None or shown_call is not None):
                    values.append(shown_call if bad is None else (pixel, bad.inputs, bad.yours, bad.lecture))
                if bad is None and trouble is None:
                    agree += 1
                    continue
                wrong.append(pixel)
                if bad is not None:
                    first = first or bad
                    if worst is None or bad.gap > worst.gap:
                        worst = bad
    except TimeLimit as e:
        line = student_line(e.__traceback__, filename) or fn.__code__.co_firstlineno
        return result(f"{where(line)}: stopped after {seconds:.3g} s: it did not return (an endless loop?)")
    except NotImplementedError as e:
        if student_line(e.__traceback__, filename) is not None and not str(e):
            return result(f"{shown}:{fn.__code__.co_firstlineno}: {name} is not written yet "
                          f"(its body still raises NotImplementedError)")
        return result(raised(e))
    return result()
