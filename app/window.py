"""The main window: the image in the middle, the objects and their properties on the left,
the scene text on the right; menus, shortcuts, status bar, drag and drop, saved layout."""
import gc
import os
import time

from PySide6.QtCore import QSettings, Qt, QTimer
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QDockWidget, QMainWindow, QProgressBar, QTabBar

from rayscope.app.document import Document
from rayscope.core.scene.examples import examples
from rayscope.app.widgets.editor import Editor
from rayscope.app.files import Files
from rayscope.app.help import show_about, show_help
from rayscope.app.widgets.methods import REFERENCE, Methods, label
from rayscope.app.file_watch import FileWatch
from rayscope.app.recovery import Recovery
from rayscope.app.widgets.fixed_label import FixedLabel
from rayscope.app.widgets.image_view import ImageView
from rayscope.app.widgets.objects import ObjectPanel
from rayscope.core.explain.projection import sphere_outline
from rayscope.app.widgets.properties import Properties
from rayscope.app.render_control import RenderControl
from rayscope.app.widgets.teaching import Teaching


DEFAULT_SIZE = (1400, 860)
LONG_RENDER_SECONDS = 0.5
EDITOR_DRAG_DELAY_MS = 150     # a control's edit reaches the editor this much later while dragging,
EDITOR_DELAY_MS = 30           # or after a single move: the first image is painted before the editor


class MainWindow(QMainWindow):
    def __init__(self, document: Document, settings: QSettings = None, recovery_folder=None):
        super().__init__()
        self.document = document
        document.setParent(self)              # one lifetime: the window owns its document
        self.settings = settings or QSettings("Rayscope", "Rayscope")
        self.setObjectName("rayscope")
        self.setAcceptDrops(True)
        self.view = ImageView()
        self._outline_shape = None               # (camera, centre, radius) of the outline shown
        self.view.set_message("Preparing the renderer…")
        self.setCentralWidget(self.view)
        self.editor = Editor()
        self.editor.set_text(document.text)
        self._editor_timer = QTimer(self)
        self._editor_timer.setSingleShot(True)
        self._editor_timer.setInterval(EDITOR_DRAG_DELAY_MS)
        self._editor_timer.timeout.connect(lambda: self.editor.set_text(self.document.text))
        self.object_panel = ObjectPanel(document)
        self.objects = self.object_panel.list
        self.properties = Properties(document)
        self.files = Files(self, self.settings)
        self.recovery = Recovery(document, recovery_folder, self)
        self.file_watch = FileWatch(self)
        self.render = RenderControl(document, self)
        self.render.dragging = self.properties.dragging
        # a slider pressed: its drag's rays recorded before the first move, where it shades only
        self.properties.sliderPressed.connect(lambda path, value: self.render.record_ahead(
            self.document.scene_with(path, value)))
        self._docks()
        self._status_bar()
        self._menus()
        self.teaching = Teaching(self)
        self.methods.add_toolbar()
        self._wire()
        self._title()
        self.resize(*self._fitting(DEFAULT_SIZE))
        self.restore_layout()
        self.editor.show_error(document.error)
        self.render.request()
        self.render.start()
        spheres = [k for k in self.objects._keys if k.startswith("sphere")]
        self.objects.select_key(spheres[0] if spheres else "camera")

    # -- building -------------------------------------------------------------------
    def _fitting(self, size):
        """The size, made smaller to fit the screen (a 1280 x 800 classroom laptop)."""
        screen = self.screen().availableGeometry()
        return min(size[0], screen.width()), min(size[1], screen.height())

    def _dock(self, title, widget, area, name):
        dock = QDockWidget(title, self)
        dock.setObjectName(name)
        dock.setWidget(widget)
        self.addDockWidget(area, dock)
        return dock

    def _docks(self):
        self.objects_dock = self._dock("Objects", self.object_panel, Qt.LeftDockWidgetArea, "objects")
        self.properties_dock = self._dock("Properties", self.properties, Qt.LeftDockWidgetArea, "properties")
        self.editor_dock = self._dock("Scene text", self.editor, Qt.RightDockWidgetArea, "editor")
        self.resizeDocks([self.objects_dock, self.properties_dock], [180, 520], Qt.Vertical)
        self.resizeDocks([self.objects_dock, self.editor_dock], [340, 440], Qt.Horizontal)

    def _status_bar(self):
        self.pass_label = FixedLabel("pass 6/6: antialiasing 16×16 · textbook float32 · 12345.6 ms · 123.4 Mrays/s")
        self.progress = QProgressBar()
        self.progress.setMaximumWidth(220)
        self.progress.setRange(0, 0)          # busy until the renderer is ready
        self.statusBar().addPermanentWidget(self.pass_label)
        self.statusBar().addPermanentWidget(self.progress)

    def _action(self, menu, text, slot, shortcut=None):
        action = QAction(text, self)
        if shortcut is not None:
            action.setShortcut(shortcut)
        action.triggered.connect(slot)
        menu.addAction(action)
        return action

    def _menus(self):
        f = self.menuBar().addMenu("&File")
        self._action(f, "&Open…", self.files.open, QKeySequence.Open)
        self.recent_menu = f.addMenu("Open &Recent")
        self.recent_menu.aboutToShow.connect(self._fill_recent)
        self.examples_menu = f.addMenu("E&xamples")
        self._fill_examples()
        self._action(f, "&Save", self.files.save, QKeySequence.Save)
        self._action(f, "Save &As…", self.files.save_as, QKeySequence.SaveAs)
        self._action(f, "&Export Image as PNG…", lambda: self.files.export_png(), "Ctrl+E")
        f.addSeparator()
        self._action(f, "&Quit", self.close, QKeySequence.Quit)
        e = self.menuBar().addMenu("&Edit")
        undo = self.document.undo_stack.createUndoAction(self, "&Undo")
        undo.setShortcut(QKeySequence.Undo)
        redo = self.document.undo_stack.createRedoAction(self, "&Redo")
        redo.setShortcut(QKeySequence.Redo)
        e.addActions([undo, redo])
        self.view_menu = self.menuBar().addMenu("&View")
        for dock in (self.objects_dock, self.properties_dock, self.editor_dock):
            self.view_menu.addAction(dock.toggleViewAction())
        self.methods = Methods(self)
        h = self.menuBar().addMenu("&Help")
        self._action(h, "Rayscope &Help", lambda: show_help(self), QKeySequence.HelpContents)
        self._action(h, "&About Rayscope", lambda: show_about(self))

    def _fill_examples(self):
        """The bundled scenes, grouped, each with what it teaches as its tooltip; one opens as an
        untitled copy, so that Save asks where to keep it."""
        group = None
        for g, name, path, what in examples():
            if g != group:
                self.examples_menu.addSection(g)
                group = g
            action = self._action(self.examples_menu, name, lambda checked=False, p=path: self.files.open_path(p, as_copy=True))
            action.setToolTip(what)
            action.setStatusTip(what)
        self.examples_menu.setToolTipsVisible(True)

    def _fill_recent(self):
        self.recent_menu.clear()
        for path in self.files.recent():
            self._action(self.recent_menu, path, lambda checked=False, p=path: self.files.open_path(p))
        if self.recent_menu.isEmpty():
            self.recent_menu.addAction("(none)").setEnabled(False)

    def _wire(self):
        d = self.document
        self.editor.textEdited.connect(d.set_text)
        self.editor.edit.historyRequested.connect(lambda undo: d.undo_stack.undo() if undo else d.undo_stack.redo())
        d.textChanged.connect(self._text_changed)
        d.errorChanged.connect(self.editor.show_error)
        d.errorChanged.connect(self._error_status)
        d.undo_stack.cleanChanged.connect(self._title)
        d.fileChanged.connect(self._title)
        d.sceneChanged.connect(lambda scene: self._outline())
        self.objects.selected.connect(self._select)
        self.view.pixelClicked.connect(self.pixel_clicked)
        self.render.imageReady.connect(self._show_image)
        self.render.status.connect(lambda text: self.statusBar().showMessage(
            text, 6000 if text.startswith("Renderer ready") else 0))
        self.render.readyChanged.connect(self._ready)
        self.recovery.failed.connect(lambda line: self.statusBar().showMessage(line, 15000))
        self.methods.changed.connect(self._method_changed)
        self.render.worker.preparing.connect(lambda k, n, what: self.view.set_message(
            f"Preparing the renderer…\n{k} of {n} kernels ready"))

    # -- reacting -------------------------------------------------------------------
    def _text_changed(self, text, source):
        """Show edits made elsewhere in the editor; a control's edit a moment later, and during a
        slider drag once the drag pauses (the editor's repaint would delay the image)."""
        if source == "editor":
            return
        if source == "control":
            self._editor_timer.start(EDITOR_DRAG_DELAY_MS if self.properties.dragging() else EDITOR_DELAY_MS)
        else:
            self._editor_timer.stop()
            self.editor.set_text(text)

    def _method_changed(self, method, precision):
        self.render.set_method(method, precision)
        self.teaching.reinspect()
        if self.teaching.tradeoff.rows is not None:
            self.teaching.tradeoff.draw()             # the ring moves to the new method

    def _title(self, *_):
        star = " *" if self.document.is_modified() else ""
        where = f" — {self.document.path}" if self.document.path else " (built-in)"
        self.setWindowTitle(f"{self.document.name}{star}{where} — Rayscope")

    def _ready(self, ok):
        self.view.set_message("Rendering…" if self.document.scene is not None else
                              "The scene does not read yet: the error is shown under the scene text.")
        self.progress.hide()
        # What exists now (Qt's wrappers, numba's kernels, the modules: some 170 000 objects) lives
        # as long as the window: frozen out of the collector, whose full passes over it took 110-123
        # ms each, and one in a drag would block the event loop for as long.
        gc.collect()
        gc.freeze()

    def _error_status(self, error):
        self.properties.setEnabled(error is None)        # controls edit only a scene that reads
        if error is not None:
            self.statusBar().showMessage(f"line {error.line}: {error.message} — showing the last good image")
        else:
            self.statusBar().clearMessage()

    def _select(self, key):
        self.properties.select(key)
        self._outline()

    def _outline(self):
        key, scene = self.objects.current_key(), self.document.scene
        sphere = None
        if key and key.startswith("sphere[") and scene is not None:
            k = int(key[7:-1])
            if k < len(scene.spheres):
                sphere = scene.spheres[k]
        shape = None if sphere is None else (scene.camera, sphere.center, sphere.radius)
        if shape != self._outline_shape:         # a finish slider moves nothing: no new outline
            self._outline_shape = shape
            self.view.set_outline([] if shape is None else sphere_outline(scene.camera, sphere))

    def pixel_clicked(self, x, y):
        """Inspect the clicked pixel and select the sphere it sees (the renderer's own answer)."""
        if self.document.scene is None:
            return
        if not self.render.is_ready:
            self.statusBar().showMessage("The inspector is still being prepared (first start only): "
                                         "click again when the status bar says the renderer is ready", 8000)
            return
        if self.teaching.click(x, y) is not None:
            self._select_hit()

    def inspect_pixel(self, i, j):
        self.teaching.inspect(i, j)
        self._select_hit()

    def _select_hit(self):
        hit = self.teaching.tree["ray"]["hit"]
        if hit is not None:
            self.objects.select_key(f"sphere[{hit['sphere']}]")

    def set_presentation(self, on):
        self.teaching.presentation.action.setChecked(on)

    def _show_image(self, image, info):
        if not self.teaching.showing_terms():
            self.view.set_array(image)
        rate = f" · {info.rays / info.seconds / 1e6:.1f} Mrays/s" if info.seconds > 0 and info.rays and not info.preview else ""
        method = "" if self.render.method == REFERENCE else f" · {label(*self.render.method)}"
        self.pass_label.setText(f"{info.label}{method} · {info.seconds * 1000:.1f} ms{rate}")
        # a progress bar only for a long render: updating it costs more than a fast pass
        long_render = time.perf_counter() - self.render.requested_at > LONG_RENDER_SECONDS
        if info.final or not long_render:
            self.progress.hide()
        else:
            self.progress.setRange(0, 100)
            self.progress.setValue(int(100 * ((info.index - 1) + info.fraction) / info.count))
            self.progress.show()

    # -- files, layout, closing -----------------------------------------------------
    def dragEnterEvent(self, event):
        if event.mimeData().hasUrls():
            event.acceptProposedAction()

    def dropEvent(self, event):
        for url in event.mimeData().urls():
            if url.isLocalFile() and os.path.isfile(url.toLocalFile()):
                self.files.open_path(url.toLocalFile())
                break

    def showEvent(self, event):
        super().showEvent(event)
        self.whole_tab_titles()

    def whole_tab_titles(self):
        """Tabbed docks show their whole titles, with scroll buttons when they do not all fit
        (Qt's default cuts every title to a few letters)."""
        for bar in self.findChildren(QTabBar):
            bar.setElideMode(Qt.ElideNone)
            bar.setUsesScrollButtons(True)

    def restore_layout(self):
        geometry, state = self.settings.value("geometry"), self.settings.value("state")
        if geometry is not None:
            self.restoreGeometry(geometry)
        if state is not None:
            self.restoreState(state)

    def closeEvent(self, event):
        if not self.files.maybe_save():
            event.ignore()
            return
        self.recovery.close()                 # saved or discarded on purpose: nothing to recover
        self.settings.setValue("geometry", self.saveGeometry())
        self.settings.setValue("state", self.saveState())
        self.render.stop()
        self.teaching.tradeoff.stop()
        gc.unfreeze()                         # (see _ready) this window's objects can go
        event.accept()
