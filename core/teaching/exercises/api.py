"""The exercises from Python (`rayscope.exercise`, a notebook): check a function, list, start a
file, check a file. A function is checked in this process (a notebook's function cannot be sent
to a child), with the same time limit where the platform has SIGALRM; a file is checked in a
child process, as the command line does."""
from rayscope.core.teaching.exercises.catalogue import EXERCISES, exercise as exercise_named
from rayscope.core.teaching.exercises.checker import TIME_LIMIT, check_function
from rayscope.core.teaching.exercises.runner import check_file as check_file_in_child
from rayscope.core.teaching.exercises.template import start as start_file


def check(fn, exercise=None, seconds=TIME_LIMIT):
    """The FunctionResult of `fn` against the exercise of its name (or `exercise`): .ok, .agree,
    .total, .worst (the pixel, its inputs, both values), .first, .error; a notebook shows it as a
    table and the difference image."""
    from rayscope.core.errors import RayscopeError
    if not callable(fn) or not hasattr(fn, "__code__"):
        raise RayscopeError(f"check() takes a Python function, found {type(fn).__name__}")
    name = exercise_named(exercise or fn.__name__).name
    return check_function(fn, name, None, seconds)


def exercises():
    """The exercises, in the lecture's order (catalogue.Exercise: name, signature, asks, slide, hint)."""
    return EXERCISES


def start(name, path):
    """Write the file to fill in for exercise `name` ('all': every one); never over a file."""
    return start_file(name, path)


def check_file(path, seconds=TIME_LIMIT):
    """A student's file checked in a child process: a FileResult (.ok, .results, .error)."""
    return check_file_in_child(path, str(path), seconds)
