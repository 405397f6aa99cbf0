"""A student's file checked in a child process, so that nothing it does (an endless loop, a crash,
sys.exit, a flood of prints) can stop the caller: the command line waits for it, the window
waits in a thread. Each function has its own time limit inside the child (checker.TIME_LIMIT); the
parent stops a child that outlives all of them together with some slack, and says so in one line.
"""
import contextlib
import io
import multiprocessing
import os
import time

from rayscope.core.teaching.exercises.checker import TIME_LIMIT, FileResult, check_function
from rayscope.core.teaching.exercises.student import StudentFileError, load

START_SLACK = 30.0          # seconds for the child to start, import numpy and compute the scenes' facts


def check_in_process(path, shown=None, seconds=TIME_LIMIT, names=None):
    """FileResult of the student's file, checked here (the child's work)."""
    shown = shown or str(path)
    try:
        _, found = load(path, shown)
    except StudentFileError as e:
        return FileResult(shown, error=str(e))
    chosen = [n for n in found if names is None or n in names]
    results = tuple(check_function(found[n], n, shown, seconds) for n in chosen)
    return FileResult(shown, results, found=tuple(found))


def child(path, shown, seconds, names, conn):
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        try:
            outcome = check_in_process(path, shown, seconds, names)
        except BaseException as e:               # Rayscope's own failure: still one line
            outcome = FileResult(shown, error=f"{shown}:1:1: the check itself failed: {type(e).__name__}: {e}")
    conn.send(outcome)
    conn.close()


def check_file(path, shown=None, seconds=TIME_LIMIT, names=None, cancelled=None):
    """FileResult of the student's file, checked in a child process (spawned: a fresh interpreter,
    nothing of this process's state). cancelled: a callable; when it returns True the child is
    stopped and None returned (the window, when the file changed again)."""
    shown = shown or str(path)
    ctx = multiprocessing.get_context("spawn")
    receive, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=child, args=(os.fspath(path), shown, seconds, names, send), daemon=True)
    proc.start()
    send.close()
    deadline = time.monotonic() + START_SLACK + seconds * 10
    try:
        while True:
            if receive.poll(0.05):
                try:
                    return receive.recv()
                except EOFError:
                    break
            if cancelled is not None and cancelled():
                return None
            if not proc.is_alive() and not receive.poll(0):
                break
            if time.monotonic() > deadline:
                return FileResult(shown, error=f"{shown}:1:1: the check was stopped after "
                                               f"{START_SLACK + seconds * 10:g} s without an answer")
        code = proc.exitcode
        return FileResult(shown, error=f"{shown}:1:1: the file's code ended the check (exit code {code}): "
                                       f"does it call os._exit, or crash Python?")
    finally:
        if proc.is_alive():
            proc.terminate()
            proc.join(2)
            if proc.is_alive():
                proc.kill()
        proc.join(1)
        receive.close()
