"""Open, save, save as, recent files, export PNG, and asking about unsaved changes."""
import os

from PySide6.QtCore import QObject, QStandardPaths, Signal
from PySide6.QtWidgets import QFileDialog, QMessageBox

from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.files import write_whole
from rayscope.core.render.png import save_png
from rayscope.core.scene.reader import read_text

MAX_RECENT = 8
SCENE_FILTER = "Scenes (*.pov *.txt);;All files (*)"


def documents_folder():
    """Where a new file is proposed: the user's documents folder (never the installed examples'
    folder nor wherever rayscope was started), or the home folder where there is none."""
    folder = QStandardPaths.writableLocation(QStandardPaths.DocumentsLocation)
    return folder if folder and os.path.isdir(folder) else os.path.expanduser("~")


def with_suffix(path):
    """A name typed without an extension is a scene: 'lesson' saves as 'lesson.pov'."""
    return path if os.path.splitext(os.path.basename(path))[1] else path + ".pov"


class Files(QObject):
    """Open, save, export and the recent files; `image` gives the image on screen, `parent` is the
    dialogs' parent; what it has done it says (said) for the status bar."""
    said = Signal(str, int)           # a sentence and how long to show it (ms)

    def __init__(self, document, settings, image, parent):
        super().__init__(parent)
        self.document, self.settings, self.image, self.parent_widget = document, settings, image, parent
        self.ask = QMessageBox.question       # replaceable, so tests never block on a dialog
        self.warn = QMessageBox.warning

    # -- recent files -----------------------------------------------------------------
    def recent(self):
        value = self.settings.value("recent", [])
        if isinstance(value, str):
            value = [value]
        return [p for p in (value or []) if os.path.isfile(p)]

    def _remember(self, path):
        paths = [os.path.abspath(path)] + [p for p in self.recent() if p != os.path.abspath(path)]
        self.settings.setValue("recent", paths[:MAX_RECENT])

    # -- actions ----------------------------------------------------------------------
    def open(self):
        if not self.maybe_save():
            return
        start = os.path.dirname(self.document.path) if self.document.path else documents_folder()
        path, _ = QFileDialog.getOpenFileName(self.parent_widget, "Open a scene", start, SCENE_FILTER)
        if path:
            self.open_path(path, ask=False)

    def open_path(self, path, ask=True, as_copy=False):
        """Load the scene file at `path`; as_copy: as a new, untitled document (a bundled example,
        whose installed file stays as shipped: Save asks where to keep it)."""
        if ask and not self.maybe_save():
            return False
        try:
            text = read_text(path)
        except SceneError as e:
            QMessageBox.warning(self.parent_widget, "Cannot open the scene", str(e))
            return False
        name = os.path.basename(path)
        self.document.load(text, name, "" if as_copy else os.path.abspath(path))
        if as_copy:
            self.said.emit(f"Example {name}: Save As keeps your own copy", 6000)
        else:
            self._remember(path)
            self.said.emit(f"Opened {path}", 4000)
        return True

    def save(self):
        if not self.document.path:
            return self.save_as()
        return self._write(self.document.path)

    def proposed_path(self):
        """Where Save As starts: the document's file, or its name in the documents folder."""
        return self.document.path or os.path.join(documents_folder(), self.document.name)

    def save_as(self):
        path, _ = QFileDialog.getSaveFileName(self.parent_widget, "Save the scene as", self.proposed_path(), SCENE_FILTER)
        return self._write(with_suffix(path)) if path else False

    def _write(self, path):
        """Write the whole text or nothing (core.files); on failure the text, the file on disk
        and the unsaved state stay as they were. Over the document's own file changed on disk
        since it was last read or written here (another window, another editor), it asks first,
        every time."""
        if not self.overwrite_ok(path):
            self.said.emit(f"Not saved: {path} changed on disk; the text here is kept (Save As writes it elsewhere)", 10000)
            return False
        try:
            write_whole(path, self.document.text, "the scene")
        except RayscopeError as e:
            self._failed("Cannot save the scene", str(e))
            return False
        self.document.saved_as(os.path.abspath(path), os.path.basename(path))
        self._remember(path)
        self.said.emit(f"Saved {path}", 4000)
        return True

    def changed_on_disk(self, path):
        """Whether `path`, the document's own file, holds other text than it had when the document
        last read or wrote it (a file removed since is no change: Save writes it again)."""
        if os.path.abspath(path) != os.path.abspath(self.document.path or "") or not os.path.isfile(path):
            return False
        try:
            return read_text(path) != self.document.disk_text
        except SceneError:
            return True                     # unreadable as text now: something else wrote it

    def overwrite_ok(self, path):
        if not self.changed_on_disk(path):
            return True
        name = os.path.basename(path)
        answer = self.ask(self.parent_widget, "The file changed on disk",
                          f"{name} changed on disk since it was opened or saved here.\n"
                          f"Overwrite it with the text here (what was written there is lost)?",
                          QMessageBox.Yes | QMessageBox.No, QMessageBox.No)
        return answer == QMessageBox.Yes

    def export_png(self, path=None):
        image = self.image()
        if image is None:
            return False
        if path is None:
            base = os.path.splitext(self.document.path or os.path.join(documents_folder(), self.document.name))[0]
            path, _ = QFileDialog.getSaveFileName(self.parent_widget, "Export the image", base + ".png", "PNG (*.png)")
            if not path:
                return False
        try:
            save_png(image, path)
        except RayscopeError as e:
            self._failed("Cannot export the image", str(e))
            return False
        self.said.emit(f"Exported {path}", 4000)
        return True

    def _failed(self, title, line):
        self.said.emit(line, 15000)
        self.warn(self.parent_widget, title, line)

    def maybe_save(self):
        """True when it is fine to discard the document (saved, discarded or unchanged)."""
        if not self.document.is_modified():
            return True
        answer = self.ask(self.parent_widget, "Unsaved changes", f"Save the changes to {self.document.name}?",
                          QMessageBox.Save | QMessageBox.Discard | QMessageBox.Cancel, QMessageBox.Save)
        if answer == QMessageBox.Save:
            return self.save()
        return answer == QMessageBox.Discard
