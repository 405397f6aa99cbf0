"""Autosave to a recovery copy, and the offer to open it after a run that did not end cleanly.

While the document has unsaved changes its text is written, within AUTOSAVE_MS of an edit (and
so at most that often while typing), to `<folder>/<id>.pov` beside `<id>.json` (the file it
belongs to), never over the user's own file, by a thread that keeps the disk's waits out of the
event loop. Each window has its own id and holds `<id>.lock` (a QLockFile: process id and host
inside) while its copy exists. A clean save, undoing back to the saved text, or a clean close
removes the copy. On the next start a copy whose lock no
living process holds is a leftover of a crash, and the window offers it.
"""
import json
import os
import time
import uuid
from concurrent.futures import ThreadPoolExecutor

from PySide6.QtCore import QLockFile, QObject, QStandardPaths, QTimer, Signal
from PySide6.QtWidgets import QMessageBox

from rayscope.core.errors import RayscopeError
from rayscope.core.files import write_whole
from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT

AUTOSAVE_MS = 2000


def default_folder():
    return os.path.join(QStandardPaths.writableLocation(QStandardPaths.AppDataLocation), "recovery")


def _lock(base):
    lock = QLockFile(base + ".lock")
    lock.setStaleLockTime(0)        # a lock is stale only when its process is gone, however long it ran
    return lock


class Recovery(QObject):
    """This window's recovery copy. The disk is written by a thread of its own, in the order asked:
    a write (two fsyncs a file) took 1-3 ms on an idle disk and up to 14 ms during a slider drag
    (bench_gui, on this project's 2-core VM), more on a slow or network disk, and the event loop
    would wait for it every AUTOSAVE_MS."""
    failed = Signal(str)            # one line: the copy could not be written

    def __init__(self, document, folder=None, parent=None):
        super().__init__(parent)
        self.document, self.folder = document, folder or default_folder()
        self.base = os.path.join(self.folder, uuid.uuid4().hex[:12])
        self.lock = _lock(self.base)         # used by the writer thread only
        self.written = None                  # the text of the copy on disk, None when there is none
        self._sent = None                    # the text last handed to the writer
        self._writer = ThreadPoolExecutor(max_workers=1, thread_name_prefix="RecoveryWriter")
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.setInterval(AUTOSAVE_MS)
        self.timer.timeout.connect(lambda: self.autosave(wait=False))
        document.textChanged.connect(self._edited)
        document.undo_stack.cleanChanged.connect(lambda clean: clean and self.discard())
        document.fileChanged.connect(lambda path: self.document.is_modified() or self.discard())

    def _edited(self, text, source):
        if not self.timer.isActive():       # not restarted per keystroke: typing saves every AUTOSAVE_MS
            self.timer.start()

    def autosave(self, wait=True):
        """Write the copy (the timer calls this without waiting; a recovery and the tests wait
        until it is on the disk)."""
        self.timer.stop()
        if not self.document.is_modified():
            self.discard()
            return
        text = self.document.text
        if text != self._sent:
            self._sent = text
            info = {"path": self.document.path, "name": self.document.name, "saved": time.time(), "pid": os.getpid()}
            self._do(self._write, text, info, wait=wait)
        elif wait:
            self.flush()

    def discard(self):
        """Remove the copy; when this returns it is gone (a write still queued goes first)."""
        self.timer.stop()
        self._sent = None
        self._do(self._remove_copy, wait=True)

    def close(self):
        """The window is closing cleanly: the copy goes, and so does the writer."""
        self.discard()
        self._writer.shutdown()

    def flush(self):
        """Wait until what was asked of the writer is done."""
        self._do(lambda: None, wait=True)

    def _do(self, job, *args, wait):
        try:
            done = self._writer.submit(job, *args)
        except RuntimeError:                 # closed already (an edit after the window's close)
            job(*args)
            return
        if wait:
            done.result()

    # -- the writer thread ------------------------------------------------------------
    def _write(self, text, info):
        try:
            os.makedirs(self.folder, exist_ok=True)
            if not self.lock.isLocked() and not self.lock.tryLock(0):
                raise RayscopeError(f"{self.base}.lock: cannot lock the recovery copy")
            write_whole(self.base + ".pov", text, "the recovery copy")
            write_whole(self.base + ".json", json.dumps(info, indent=1), "the recovery copy")
        except (OSError, RayscopeError) as e:
            self._sent = None                # tried again at the next autosave
            self.failed.emit(f"Autosave failed: {e}")
            return
        self.written = text

    def _remove_copy(self):
        if self.written is not None:
            for ext in (".pov", ".json"):
                _remove(self.base + ext)
            self.written = None
        if self.lock.isLocked():
            self.lock.unlock()


class Leftover:
    """A recovery copy whose window is gone; held locked while it is offered."""

    def __init__(self, base, lock):
        self.base, self.lock = base, lock
        self.text = open(base + ".pov", encoding="utf-8").read()
        try:
            with open(base + ".json", encoding="utf-8") as f:
                info = json.load(f)
        except (OSError, ValueError):
            info = {}                       # the crash came between the two writes
        self.path = info.get("path", "")
        self.name = info.get("name") or (os.path.basename(self.path) if self.path else "recovered.pov")
        self.saved = info.get("saved", os.path.getmtime(base + ".pov"))

    def disk_text(self):
        """The text of the file the copy belongs to, None when it has no file or it is gone."""
        try:
            with open(self.path, encoding="utf-8") as f:
                return f.read()
        except (OSError, ValueError):
            return None

    def base_text(self):
        """The text the copy was edited from, for Undo to go back to: its file's, or the built-in
        lecture's; None when neither is known."""
        if not self.path and self.name == LECTURE_NAME:
            return LECTURE_TEXT
        return self.disk_text()

    def remove(self):
        for ext in (".pov", ".json"):
            _remove(self.base + ext)
        self.lock.unlock()

    def release(self):
        """Keep it for a later start."""
        self.lock.unlock()


def leftovers(folder=None):
    """Copies left by windows that did not close cleanly, newest first (not those of running windows)."""
    folder = folder or default_folder()
    try:
        names = os.listdir(folder)
    except OSError:
        return []
    found = []
    for name in names:
        if not name.endswith(".pov"):
            continue
        base = os.path.join(folder, name[:-4])
        lock = _lock(base)
        if not lock.tryLock(0):
            continue                        # a running window's copy
        try:
            found.append(Leftover(base, lock))
        except (OSError, ValueError):
            lock.unlock()
    return sorted(found, key=lambda left: -left.saved)


def _remove(path):
    try:
        os.remove(path)
    except OSError:
        pass


def offer(files, recovery, folder=None, ask=None):
    """Offer the newest leftover copy to the window of `files` and `recovery`: open it (modified,
    its file's path kept, so Save writes it back) or discard it; 'Later' keeps it. The others wait for a later start."""
    ask = ask or _ask
    found = leftovers(folder)
    recovered = False
    for left in found:
        if recovered:
            left.release()
            continue
        answer = ask(files.parent_widget, left)
        if answer == "open" and files.maybe_save():
            files.document.recover(left.text, left.name, left.path, left.base_text())
            recovery.autosave()             # this window's own copy first, then the old one goes
            left.remove()
            recovered = True
            files.said.emit(f"Recovered the unsaved text of {left.name}: Save keeps it", 10000)
        elif answer == "discard":
            left.remove()
        else:
            left.release()
    return recovered


def _ask(parent, left):
    when = time.strftime("%d %b %H:%M", time.localtime(left.saved))
    where = left.path or "not saved to a file yet"
    box = QMessageBox(QMessageBox.Question, "Recover unsaved changes?",
                      f"Rayscope did not close normally. Unsaved changes to {left.name} "
                      f"({where}) were kept at {when}.", parent=parent)
    box.setInformativeText("Open the recovered text? It opens as unsaved changes; Save writes it to the file.")
    open_button = box.addButton("Open recovered text", QMessageBox.AcceptRole)
    discard = box.addButton("Discard", QMessageBox.DestructiveRole)
    box.addButton("Later", QMessageBox.RejectRole)
    box.setDefaultButton(open_button)
    box.exec()
    return {open_button: "open", discard: "discard"}.get(box.clickedButton(), "later")
