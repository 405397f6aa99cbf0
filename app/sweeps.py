"""A slider's "Sweep this parameter...": the same files as `rayscope sweep` (core/teaching/sweep.py),
made from the document's current text in a thread of their own, with a progress bar and Cancel. The
text is read once when the sweep starts: later edits do not change a sweep in flight. The frames
are rendered at the antialiasing handed to `ask` (the window's image's: whoever opens the dialog
knows it) and at the dialog's density (the scene's unless changed there)."""
import os
import threading

from PySide6.QtCore import QObject, Qt, Signal
from PySide6.QtWidgets import QProgressDialog

from rayscope.app.files import documents_folder
from rayscope.app.widgets import sweep_dialog
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.teaching.sweep import make_sweep, sweep_values


class Sweeps(QObject):
    """Asks for a sweep (ask), runs it off the event loop, and says what it wrote (said)."""
    said = Signal(str, int)                # a sentence for the status bar, how long (ms)
    progressed = Signal(int, int, str)     # frames done, frames in all, the last frame's label (any thread)
    ended = Signal(str, bool)              # the sentence, whether files were written (any thread)

    def __init__(self, document, parent):
        super().__init__(parent)
        self.document = document
        self.parent_widget = parent
        self.ask_user = sweep_dialog.ask   # replaceable, so tests never block on a dialog
        self.thread = None
        self.progress = None
        self._cancel = threading.Event()
        self.progressed.connect(self._progressed)
        self.ended.connect(self._ended)

    def busy(self):
        return self.thread is not None and self.thread.is_alive()

    def ask(self, path, lo, hi, log, integer, aa=1):
        """The dialog for `path`, starting from the slider's range, `aa` (samples per axis: the
        image's antialiasing) and the scene's density; then the sweep."""
        if self.busy():
            self.said.emit("A sweep is being made: wait for it or cancel it first", 6000)
            return
        stem = f"{os.path.splitext(self.document.name)[0]}-{path.replace('.', '-').replace('[', '').replace(']', '')}"
        scene = self.document.scene
        density = scene.camera.density if scene is not None else None
        request = self.ask_user(path, lo, hi, log, integer, documents_folder(), stem, self.parent_widget,
                                aa=aa or 1, density=density)
        if request is not None:
            self.start(request)

    def start(self, request):
        """Check the request (a bad value or output is one line on the status bar), then sweep."""
        from rayscope.core.scene.reader import read_scene
        outputs = [p for p in (request.gif, request.filmstrip) if p]
        if not outputs and not request.frames:
            self.said.emit("A sweep needs an output: a GIF, a filmstrip or a frames folder", 8000)
            return
        try:
            values = sweep_values(start=request.start, stop=request.stop, steps=request.steps, log=request.log)
            parsed = read_scene(self.document.text, self.document.name)
        except (RayscopeError, SceneError) as e:
            self.said.emit(f"Sweep: {e}", 10000)
            return
        from rayscope.core.render import prepare
        self._cancel.clear()
        waits = f" (the render kernel compiles first, {prepare.estimate_text()})" if prepare.missing(["render_rows"]) else ""
        self.progress = QProgressDialog(f"Sweeping {request.path}: {len(values)} frames…{waits}", "Cancel", 0,
                                        len(values), self.parent_widget)
        self.progress.setWindowTitle("Sweep")
        self.progress.setWindowModality(Qt.NonModal)
        self.progress.setMinimumDuration(0)
        self.progress.setAutoClose(False)
        self.progress.setAutoReset(False)
        self.progress.canceled.connect(self._cancel.set)
        self.progress.setValue(0)
        self.progress.show()
        self.thread = threading.Thread(target=self._run, args=(parsed, request, values, outputs),
                                       name="Sweep", daemon=True)
        self.thread.start()

    def cancel(self):
        self._cancel.set()

    def wait(self, timeout=None):
        if self.thread is not None:
            self.thread.join(timeout)

    def _run(self, parsed, request, values, outputs):
        try:
            written = make_sweep(parsed, request.path, values, outputs, request.frames or None,
                                 filename=self.document.name, aa=request.aa, density=request.density, rounded=True,
                                 progress=lambda k, n, seconds, label: self.progressed.emit(k, n, label),
                                 cancelled=self._cancel.is_set)
        except (RayscopeError, SceneError) as e:
            self.ended.emit(f"Sweep: {e}", False)
        except (OSError, MemoryError) as e:
            self.ended.emit(f"Sweep failed: {e}", False)
        else:
            if written is None:
                self.ended.emit("Sweep cancelled: nothing written", False)
            else:
                self.ended.emit(f"Sweep of {request.path}: {len(values)} frames written to {', '.join(written)}", True)

    def _progressed(self, k, n, label):
        if self.progress is not None:
            self.progress.setValue(k)
            self.progress.setLabelText(f"Frame {k} of {n}: {label}")

    def _ended(self, sentence, ok):
        if self.progress is not None:
            self.progress.close()
            self.progress.deleteLater()
            self.progress = None
        self.said.emit(sentence, 15000 if ok else 10000)
