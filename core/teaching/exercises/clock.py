"""A time limit on the student's code: TimeLimit raised where that code is running, so that the
message can name its line (SIGALRM: the main thread of a Unix process; elsewhere nothing happens,
and runner.py's parent process stops the child instead)."""
import signal
import threading
import time


class TimeLimit(Exception):
    pass


class time_limit:
    """Raise TimeLimit in the running code after `seconds`."""

    def __init__(self, seconds):
        self.seconds = seconds
        self.armed = (seconds is not None and hasattr(signal, "setitimer")
                      and threading.current_thread() is threading.main_thread())

    def __enter__(self):
        if self.armed:                   # a limit inside another (return_line's): the outer one goes on after
            self.outer = signal.getitimer(signal.ITIMER_REAL)[0]
            self.started = time.monotonic()
            self.previous = signal.signal(signal.SIGALRM, self.ring)
            signal.setitimer(signal.ITIMER_REAL, self.seconds)
        return self

    def ring(self, signum, frame):
        raise TimeLimit()

    def __exit__(self, *exc):
        if self.armed:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self.previous)
            if self.outer > 0:
                signal.setitimer(signal.ITIMER_REAL, max(1e-3, self.outer - (time.monotonic() - self.started)))
        return False
