"""Noticing that the open file changed on disk (another editor, a git checkout) and offering to
reload it; with unsaved changes here, asking before they are replaced.

Editors and git often replace a file (write a new one, rename it over the old): the watcher then
loses the file, so its folder is watched too, and every change is looked at after CHECK_DELAY_MS,
when the writer is done. A change is only the file's text differing from what the document last
read or wrote (`Document.disk_text`): our own saves and mere touches ask nothing. A change the
user chose to keep the text over is asked about once here (`seen`), but `disk_text` stays what was
read, so that Save asks again before it overwrites that change (app/files.py).
"""
import os

from PySide6.QtCore import QFileSystemWatcher, QObject, QTimer, Signal
from PySide6.QtWidgets import QMessageBox

from rayscope.core.errors import SceneError
from rayscope.core.scene.reader import read_text

CHECK_DELAY_MS = 300


class FileWatch(QObject):
    said = Signal(str, int)           # a sentence for the status bar, and how long (ms)

    def __init__(self, document, parent):
        super().__init__(parent)
        self.document, self.parent_widget = document, parent
        self.watcher = QFileSystemWatcher(self)
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(CHECK_DELAY_MS)
        self.timer.timeout.connect(self.check)
        self.watcher.fileChanged.connect(lambda _: self.timer.start())
        self.watcher.directoryChanged.connect(lambda _: self.timer.start())
        self.ask = QMessageBox.question         # replaceable, so tests never block on a dialog
        self.asking = False
        self.gone_told = False
        self.seen = None                        # the changed text last asked about and kept
        self.document.fileChanged.connect(self.watch)
        self.watch(self.document.path)

    def watch(self, path):
        old = self.watcher.files() + self.watcher.directories()
        if old:
            self.watcher.removePaths(old)
        self.gone_told = False
        self.seen = None
        if path:
            self.watcher.addPaths([p for p in (path, os.path.dirname(path)) if os.path.exists(p)])

    def check(self):
        path = self.document.path
        if not path or self.asking or self.document.disk_text is None:
            return
        if path not in self.watcher.files() and os.path.isfile(path):
            self.watcher.addPath(path)          # replaced by a rename: watch the new file
        try:
            text = read_text(path)
        except SceneError:
            if not os.path.exists(path) and not self.gone_told:
                self.gone_told = True
                self.said.emit(f"{path} was removed on disk; Save writes it again", 15000)
            return
        self.gone_told = False
        if text == self.document.disk_text or text == self.seen:
            return
        self.asking = True
        try:
            reload = self._ask_reload(path)
        finally:
            self.asking = False
        if reload:
            self.document.load(text, os.path.basename(path), path)
            self.said.emit(f"Reloaded {path}: it changed on disk", 6000)
        else:
            self.seen = text                    # asked once per change; Save asks before it overwrites
            self.said.emit(f"{path} changed on disk; kept the text here", 6000)

    def _ask_reload(self, path):
        name = os.path.basename(path)
        if self.document.is_modified():
            question = (f"{name} changed on disk, and the text here has unsaved changes.\n"
                        f"Reload the file and lose the changes made here?")
            default = QMessageBox.No
        else:
            question = f"{name} changed on disk. Reload it?"
            default = QMessageBox.Yes
        answer = self.ask(self.parent_widget, "The file changed on disk", question,
                          QMessageBox.Yes | QMessageBox.No, default)
        return answer == QMessageBox.Yes
