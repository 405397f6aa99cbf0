"""The exercise being checked in the window: a student's file, checked again each time it is
saved, and the last check's result. The check runs in a child process (core runner.check_file)
waited for in a thread, so the event loop never waits; a check that a newer save overtakes is
stopped. Views listen to `checking` and `checked`."""
import os
import threading

from PySide6.QtCore import QFileSystemWatcher, QObject, QTimer, Signal

from rayscope.core.teaching.exercises.runner import check_file

SETTLE_MS = 300             # after a change on disk, before checking: the editor is done writing


def read(path):
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError:
        return None


class ExerciseCheck(QObject):
    checking = Signal(str)              # the file, when a check starts
    checked = Signal(object)            # the FileResult

    def __init__(self, parent=None, seconds=None):
        super().__init__(parent)
        self.path, self.result, self.seconds = None, None, seconds
        self.text = None                # the file's text as last checked: a touch or a neighbour's change is no save
        self.generation = 0
        self.watcher = QFileSystemWatcher(self)
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(SETTLE_MS)
        self.timer.timeout.connect(self.changed)
        # editors often write a new file and rename it over the old one: the folder is watched too
        self.watcher.fileChanged.connect(lambda _: self.timer.start())
        self.watcher.directoryChanged.connect(lambda _: self.timer.start())
        self.checked.connect(self.keep)

    def open(self, path):
        self.path, self.text = os.path.abspath(path), None
        old = self.watcher.files() + self.watcher.directories()
        if old:
            self.watcher.removePaths(old)
        self.watcher.addPaths([p for p in (self.path, os.path.dirname(self.path)) if os.path.exists(p)])
        self.check()

    def changed(self):
        if self.path is not None and read(self.path) != self.text:
            self.check()

    def check(self):
        """Check the file now, in the background; an older check still running is stopped."""
        if self.path is None:
            return
        if os.path.exists(self.path) and self.path not in self.watcher.files():
            self.watcher.addPath(self.path)          # replaced by a rename: watch the new file
        self.generation += 1
        mine, self.text = self.generation, read(self.path)
        self.checking.emit(self.path)
        kwargs = {} if self.seconds is None else {"seconds": self.seconds}

        def run():
            result = check_file(self.path, os.path.basename(self.path), cancelled=lambda: mine != self.generation,
                                detail=True, **kwargs)
            if result is not None and mine == self.generation:
                self.checked.emit(result)
        threading.Thread(target=run, daemon=True, name="exercise check").start()

    def keep(self, result):
        self.result = result
