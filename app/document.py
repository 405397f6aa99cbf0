"""The one document the widgets share: the scene text, its last good parse, the current error,
the file it belongs to, and the undo stack. Widgets listen to its signals and write through it."""
import time

from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QUndoCommand, QUndoStack

from rayscope.core.scene import paths
from rayscope.core.scene.edit import set_value
from rayscope.core.errors import SceneError
from rayscope.core.scene.reader import read_scene, reread

TYPING_MERGE_SECONDS = 1.5      # keystrokes closer than this are one undo step


class TextCommand(QUndoCommand):
    """Replace the whole text; consecutive commands with the same merge key are one step."""

    def __init__(self, document, old, new, key, label, source):
        super().__init__(label)
        self.document, self.old, self.new, self.key = document, old, new, key
        self.source = source            # who made the edit; later redos are "redo"
        self.stamp = time.monotonic()

    def id(self):
        return 1

    def mergeWith(self, other):
        if self.key is None or other.key != self.key:
            return False
        if self.key == "typing" and other.stamp - self.stamp > TYPING_MERGE_SECONDS:
            return False
        self.new, self.stamp = other.new, other.stamp
        return True

    def redo(self):
        self.document.apply_text(self.new, self.source)
        self.source = "redo"

    def undo(self):
        self.document.apply_text(self.old, "undo")


class Document(QObject):
    # text (a str, passed as it is: a Qt string would copy it for each listener, 23 MB for 100,000
    # spheres), source ("editor", "control", "undo", "redo", "load")
    textChanged = Signal(object, str)
    sceneChanged = Signal(object)         # core.model.Scene: the last good parse
    errorChanged = Signal(object)         # SceneError or None
    fileChanged = Signal(str)             # path ("" for the built-in scene)

    def __init__(self, text, name="lecture.pov", path=""):
        super().__init__()
        self.undo_stack = QUndoStack(self)
        self.path, self.name = path, name
        self.text, self.parsed, self.error = text, None, None
        self._edited = None            # (text, its Parsed) from set_value's quick read, or None
        self.disk_text = text if path else None   # the file's text when last read or written
        self._reparse()
        if self.error is not None:
            self.parsed = None
        self.undo_stack.setClean()

    # -- reading ------------------------------------------------------------------
    @property
    def scene(self):
        return self.parsed.scene if self.parsed else None

    def is_modified(self):
        return not self.undo_stack.isClean()

    # -- writing ------------------------------------------------------------------
    def set_text(self, text, source="editor", key="typing", label="Typing"):
        if text == self.text:
            return
        self.undo_stack.push(TextCommand(self, self.text, text, key, label, source))

    def set_value(self, path, value, key=None):
        """Change one value through core.edit (only valid while the text parses)."""
        if self.parsed is None or self.error is not None:
            return False
        text = set_value(self.parsed, path, value)
        # the statement it changed, read again alone: the whole of a 500-sphere scene took 57 ms
        self._edited = (text, reread(self.parsed, text, paths.parse(path).key, self.name, spliced=True))
        self.set_text(text, "control", key or ("control", path), f"Change {path}")
        return True

    def scene_with(self, path, value):
        """The scene set_value(path, value) would make, the document left as it is (None where the
        text does not read, or the edit is not one statement's)."""
        if self.parsed is None or self.error is not None:
            return None
        parsed = reread(self.parsed, set_value(self.parsed, path, value), paths.parse(path).key, self.name, spliced=True)
        return parsed.scene if parsed else None

    def load(self, text, name, path):
        self.undo_stack.clear()
        self.path, self.name = path, name
        self.disk_text = text if path else None
        self.parsed = None
        self.apply_text(text, "load")
        self.undo_stack.setClean()
        self.fileChanged.emit(path)

    def recover(self, text, name, path, disk_text):
        """Open text kept from a run that did not end cleanly: on top of the file's own text when
        the file still exists (so Undo goes back to it), and modified either way, so that Save
        writes it back to `path`."""
        self.load(disk_text if disk_text is not None else text, name, path if disk_text is not None else "")
        self.path = path
        if text != self.text:
            self.set_text(text, "load", None, "Recovered text")
        if not self.is_modified():
            self.undo_stack.resetClean()
        self.fileChanged.emit(path)

    def saved_as(self, path, name):
        self.path, self.name = path, name
        self.disk_text = self.text
        self.undo_stack.setClean()
        self.fileChanged.emit(path)

    # -- internals ----------------------------------------------------------------
    def apply_text(self, text, source):
        """Put `text` in place (the undo commands call this; everyone else calls set_text)."""
        self.text = text
        self.textChanged.emit(text, source)
        self._reparse()

    def _reparse(self):
        edited, self._edited = self._edited, None
        try:
            parsed = edited[1] if edited and edited[0] == self.text and edited[1] else read_scene(self.text, self.name)
        except SceneError as e:
            self.error = e
            self.errorChanged.emit(e)
            return
        old = self.parsed.scene if self.parsed else None
        self.parsed, had_error, self.error = parsed, self.error is not None, None
        if had_error:
            self.errorChanged.emit(None)
        if parsed.scene != old:
            self.sceneChanged.emit(parsed.scene)
