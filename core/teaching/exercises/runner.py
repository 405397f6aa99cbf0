"""A student's file checked in a child process, so that nothing it does (an endless loop, a crash,
sys.exit, a flood of prints) can stop the caller: the command line waits for it, the window
waits in a thread. Each function has its own time limit inside the child (checker.TIME_LIMIT, a signal that
interrupts the student's code where it is); a loop that no signal interrupts (inside one long C
call) is ended by the parent STOP_SLACK seconds later, and either way the message is one line.
"""
import contextlib
import io
import multiprocessing
import os
import time

from rayscope.core.teaching.exercises.catalogue import BY_NAME
from rayscope.core.teaching.exercises.results import TIME_LIMIT, FileResult, FunctionResult

START_SLACK = 30.0          # seconds for the child to start, import numpy and read the student's file
STOP_SLACK = 5.0            # beyond a function's time limit, before the parent stops the child
FILE_LIMIT = 40.0           # seconds for all of a file's functions (at least one function's limit)


def check_in_process(path, shown=None, seconds=TIME_LIMIT, names=None, starting=None, detail=False):
    """FileResult of the student's file, checked here (the child's work). starting(name, line,
    seconds): called before each function's check, with its time limit: `seconds`, or less where
    the file's FILE_LIMIT is nearly spent (nine endless loops are stopped within it, not in 90 s)."""
    from rayscope.core.teaching.exercises.checker import check_function
    from rayscope.core.teaching.exercises.student import StudentFileError, load
    shown = shown or str(path)
    try:
        _, found, notes = load(path, shown)
    except StudentFileError as e:
        return FileResult(shown, error=str(e))
    chosen = [n for n in found if names is None or n in names]
    results, budget, start = [], max(FILE_LIMIT, seconds), time.monotonic()
    for n in chosen:
        line, left = found[n].__code__.co_firstlineno, budget - (time.monotonic() - start)
        if left <= 0:
            results.append(FunctionResult(n, BY_NAME[n].scene, 0, 0, 0, complete=False,
                                          error=f"{shown}:{line}: {n} was not checked: the file's {budget:g} s ran out"))
            continue
        if starting is not None:
            starting(n, line, min(seconds, left))
        results.append(check_function(found[n], n, shown, min(seconds, left), detail))
    return FileResult(shown, tuple(results), found=tuple(found), notes=notes)


def child(path, shown, seconds, names, detail, conn):
    import sys
    sys.path.insert(0, os.path.dirname(os.path.abspath(path)))      # the student's own modules beside the file
    with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
        try:
            outcome = check_in_process(path, shown, seconds, names,
                                       lambda *what: conn.send(("starting", *what)), detail)
        except BaseException as e:               # Rayscope's own failure: still one line
            outcome = FileResult(shown, error=f"{shown}:1:1: the check itself failed: {type(e).__name__}: {e}")
    conn.send(("done", outcome))
    conn.close()


def check_file(path, shown=None, seconds=TIME_LIMIT, names=None, cancelled=None, detail=False):
    """FileResult of the student's file, checked in a child process (spawned: a fresh interpreter,
    nothing of this process's state); detail: see checker.check_function. cancelled: a callable;
    when it returns True the child is stopped and None returned (the window, when the file changed
    again)."""
    shown = shown or str(path)
    ctx = multiprocessing.get_context("spawn")
    receive, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=child, args=(os.fspath(path), shown, seconds, names, detail, send), daemon=True)
    proc.start()
    send.close()
    deadline = time.monotonic() + START_SLACK
    running = None                               # (name, line) of the function being checked
    try:
        while True:
            if receive.poll(0.05):
                try:
                    message = receive.recv()
                except EOFError:
                    break
                if message[0] == "done":
                    return message[1]
                running = message[1:]                     # (name, line, its time limit)
                deadline = time.monotonic() + running[2] + STOP_SLACK
                continue
            if cancelled is not None and cancelled():
                return None
            if not proc.is_alive() and not receive.poll(0):
                break
            if time.monotonic() > deadline:
                if running is None:
                    return FileResult(shown, error=f"{shown}:1:1: the check did not start within {START_SLACK:g} s")
                return FileResult(shown, error=f"{shown}:{running[1]}: {running[0]} was stopped after "
                                               f"{running[2] + STOP_SLACK:.3g} s: it did not return (an endless loop?)")
        proc.join(2)
        where = f"{shown}:{running[1]}: {running[0]}" if running else f"{shown}:1:1: the file"
        return FileResult(shown, error=f"{where} ended the check's process (exit code {proc.exitcode}): "
                                       f"does it call os._exit, or crash Python?")
    finally:
        if proc.is_alive():
            proc.terminate()
            proc.join(2)
            if proc.is_alive():
                proc.kill()
        proc.join(1)
        receive.close()
