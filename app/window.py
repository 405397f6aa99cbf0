"""The main window. It only assembles: the image in the middle, the panels of panels.py docked
around it as the current layout (layouts.py) places them, the toolbar, the menus and the status
bar; the models (the document, the inspected pixel, the render control, the image display) do
the work, and the panels listen to them."""
import gc
import os

from PySide6.QtCore import QSettings, QTimer
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QDockWidget, QMainWindow

from rayscope.app import layouts
from rayscope.app.document import Document
from rayscope.app.file_watch import FileWatch
from rayscope.app.files import Files
from rayscope.app.hold import Hold
from rayscope.app.image_display import ImageDisplay
from rayscope.app.image_drag import ImageDrag
from rayscope.app.image_marks import ImageMarks
from rayscope.app.inspected import InspectedPixel
from rayscope.app.lesson_runner import LessonRunner, lesson_actions
from rayscope.app.menus import menu_bar
from rayscope.app.messages import Messages, with_message_line
from rayscope.app.panels import PANELS, Models
from rayscope.app.pass_status import PassStatus
from rayscope.app.presets_menu import PresetsMenu
from rayscope.app.recovery import Recovery
from rayscope.app.render_control import RenderControl
from rayscope.app.swatches import Swatches
from rayscope.app.sweeps import Sweeps
from rayscope.app.toolbar import Antialiasing, toolbar
from rayscope.app.widgets.image_view import ImageView
from rayscope.app.widgets.methods import Methods
from rayscope.app.window_look import WindowLook

DEFAULT_SIZE = (1400, 860)
CHARTS = ("profile", "lobe", "speed")      # the panels that are matplotlib charts


class MainWindow(layouts.Layouts, QMainWindow):
    def __init__(self, document: Document, settings: QSettings = None, recovery_folder=None):
        super().__init__()
        self.document = document
        document.setParent(self)              # one lifetime: the window owns its document
        self.settings = settings or QSettings("Rayscope", "Rayscope")
        self.setObjectName("rayscope")
        self.setAcceptDrops(True)
        self.view = ImageView()
        self.view.set_message("Preparing the renderer…")
        self.messages = Messages(self)
        self.setCentralWidget(with_message_line(self.view, self.messages))
        self.render = RenderControl(document, self)
        self.pixel = InspectedPixel(document, self.render, self)
        self.display = ImageDisplay(self.view, document, self.render, self)
        self.files = Files(document, self.settings, self.view.array, self)
        self.lesson = LessonRunner(document, self.files.maybe_save, self)
        self.sweeps = Sweeps(document, self)
        self.drag = ImageDrag(self.view, document, self)
        self.hold = Hold(self.view, document, self.render, self.pixel, self.display, self)   # after drag: its split line first
        self.presets = PresetsMenu(document, Swatches(parent=self), self)
        self.models = Models(document, self.pixel, self.render, self.display, self.lesson, self.hold, self.presets)
        self.panels = {p.name: p.make(self.models) for p in PANELS}
        self.docks = {p.name: self._dock(p) for p in PANELS}
        self.properties, self.objects = self.panels["properties"], self.panels["objects"].list
        self.models.dragging = self.render.dragging = lambda: (self.properties.dragging() or self.drag.active()
                                                             or self.panels["side"].dragging())
        self.marks = ImageMarks(self.view, document, self.pixel, self.display, self.panels["algorithm"],
                                self.panels["side"], self)
        self.recovery = Recovery(document, recovery_folder, self)
        self.file_watch = FileWatch(document, self)
        self.methods = Methods(self)
        self.aa = Antialiasing(self)
        self.pin = self._toggle("Pin Q", "Keep the inspector on the clicked surface point Q while the eye moves "
                                "(slides 11-14: watch R·V and the specular term change at one point)")
        self.pin.setEnabled(False)                # until a pixel that sees a sphere is clicked
        self.presentation = self._toggle("Presentation mode", "Full screen, large type, the room to the image (F11)")
        self.presentation.setShortcut(QKeySequence("F11"))
        self.presentation.setIconText("Presentation")
        self.pass_status = PassStatus(self.statusBar(), self.render, self)
        self.look = WindowLook(document, self.display, self.aa, self.methods, self.marks, self.pixel, self.pin,
                               self.presentation, self.panels["algorithm"], self.raise_panel, self.front_panel, self)
        self.lesson_actions = lesson_actions(self.lesson, lambda: self.lesson.open_file(self),
                                             lambda: self.lesson.add_look(self.look.read(), self), self)
        self.menus = menu_bar(self.menuBar(), self.files, document.undo_stack,
                              [self.presentation, self.marks.grid, self.marks.vectors, self.marks.legend, None,
                               self.hold.hold, self.hold.release, self.hold.mode_menu()],
                              [self.docks[p.name] for p in PANELS if p.wanted is None],
                              self.methods, self.lesson_actions, self.close, self, self.presets.menu)
        for menu in self.menus.all():         # their shortcuts work while the menu bar is hidden too
            self.addActions(menu.actions())
        self.tools, self.menu_button, self.full_tools = toolbar(self.display, self.aa, self.pin, self.marks,
                                                                self.methods, self.presentation, self.menus.all(),
                                                                self.hold)
        self.addToolBar(self.tools)
        self.panel_rows = {p.name: p for p in PANELS}
        self.keep_layouts(self.docks, self.panel_rows, self.menu_button, self.models)
        self._wire()
        self._title()
        self.resize(*self._fit_screen(DEFAULT_SIZE))
        self.set_layout(layouts.NORMAL)
        self.restore_layout(self.settings)
        self.look.restore(self.settings)
        self.render.request()
        self.render.start()
        scene = document.scene
        self.objects.select_key("sphere[0]" if scene is not None and len(scene.spheres) else "camera")

    # -- building -------------------------------------------------------------------
    def _fit_screen(self, size):
        """The size, made smaller to fit the screen (a 1280 x 800 classroom laptop)."""
        screen = self.screen().availableGeometry()
        return min(size[0], screen.width()), min(size[1], screen.height())

    def _dock(self, panel):
        dock = QDockWidget(panel.title, self)
        dock.setObjectName(panel.name)
        dock.setWidget(self.panels[panel.name])
        if panel.on_screen is not None:
            widget = self.panels[panel.name]
            dock.visibilityChanged.connect(lambda visible: panel.on_screen(widget, self.models, visible))
        return dock

    def _chart_room(self):
        shown = any(self.docks[c].isVisible() and not self.panels[c].visibleRegion().isEmpty() for c in CHARTS)
        self.share_stack("pixel", 0.7 if shown else None)

    def _lesson_room(self, lesson):
        """While a lesson runs its panel (with the object list) has half the left column, in front
        (presentation mode has the step's notes instead); the notes shown or hidden."""
        self.share_stack("objects", 0.5 if lesson is not None else None)
        if lesson is not None and self.layout_now is layouts.NORMAL:
            self.raise_panel("lesson")
        self.show_wanted()

    def _toggle(self, text, tip):
        action = QAction(text, self)
        action.setCheckable(True)
        action.setToolTip(tip)
        return action

    def _wire(self):
        d, say = self.document, self.messages.say
        d.errorChanged.connect(self._error_status)
        d.undo_stack.cleanChanged.connect(self._title)
        d.fileChanged.connect(self._title)
        self.objects.selected.connect(self.properties.select)
        self.objects.selected.connect(self.marks.select)
        self.view.pixelClicked.connect(self.pixel.click)
        self.pixel.clicked.connect(self._clicked)
        self.pixel.pinnable.connect(self._pinnable)
        self.pin.toggled.connect(self.pixel.set_pin)
        self.docks["algorithm"].visibilityChanged.connect(lambda visible: self.marks.algorithm_shown())
        self.aa.changed.connect(self.render.set_aa)
        self.aa.changed.connect(lambda aa: self.pixel.set_aa(aa or 1))     # the board lists the samples
        self.methods.changed.connect(self.render.set_method)
        self.methods.changed.connect(self.pixel.set_method)
        self.methods.changed.connect(lambda *method: self.panels["speed"].rows is not None and self.panels["speed"].draw())
        for chart in CHARTS:                  # a chart on screen has most of the right column
            self.docks[chart].visibilityChanged.connect(lambda visible: QTimer.singleShot(0, self._chart_room))
        self.lesson.lessonChanged.connect(self._lesson_room)
        self.lesson.stepShown.connect(self._step)
        self.lesson.failed.connect(lambda line: say(line, 20000))
        self.lesson.said.connect(say)
        self.pixel.changed.connect(lambda tree: self.show_wanted())
        self.panels["lesson"].openRequested.connect(lambda: self.lesson.open_file(self))
        self.presentation.toggled.connect(self._presentation)
        self.render.status.connect(say)
        self.render.readyChanged.connect(self._ready)
        self.render.worker.preparing.connect(lambda k, n, what, compiling: self.view.set_message(
            f"Preparing the renderer…\n{k} of {n} kernels ready"))
        self.display.status.connect(say)
        self.hold.status.connect(say)
        self.presets.said.connect(lambda line: say(line, 10000))
        for source in (self.files, self.file_watch):
            source.said.connect(say)
        self.recovery.failed.connect(lambda line: say(line, 15000))
        # a slider pressed: its drag's rays recorded before the first move, where it shades only
        self.properties.sliderPressed.connect(lambda path, value: self.render.record_ahead(d.scene_with(path, value)))
        self.properties.sweepRequested.connect(lambda *slider: self.sweeps.ask(*slider, aa=self.render.image_aa()))
        self.sweeps.said.connect(say)

    # -- layouts ----------------------------------------------------------------------
    def _presentation(self, on):
        front = self.front_panel()
        self.set_layout(layouts.PRESENTATION if on else layouts.NORMAL)
        self.full_tools.set(on)                    # presentation's toolbar: one row that fits the screen
        step = self.lesson.step
        if step is not None and step.view:         # a lesson runs: the step's panel, as the step has it
            self.raise_panel(step.view)
        elif front is not None:
            self.raise_panel(front)

    def _step(self, step):
        """A lesson step's look; presentation mode is entered where the step asks, never left; a
        step that clicks a pixel and names no panel has the inspector in front (not a panel an
        earlier step raised: the algorithm's would draw its own step's vectors only)."""
        look = step.look.but(presentation=step.presentation or self.presentation.isChecked())
        self.look.set(look.but(panel="inspector") if look.panel is None and look.pixel is not None else look)

    def raise_panel(self, name):
        """Bring a panel forward; in a layout that does not place it, another panel becomes a tab of
        the column, but the inspector: the pixel board stands for it (always shown with a pixel),
        and the column's first tab (the sliders) comes forward instead."""
        row = self.panel_rows[name]
        if getattr(row, self.layout_now.name) is None:
            last = self.layout_now.columns[-1].stacks[-1][0]             # the column's tabs
            head = next(p.name for p in PANELS if getattr(p, self.layout_now.name) == last)
            if name == "inspector":
                name = head
            elif not self.docks[name].isVisible():
                self.tabifyDockWidget(self.docks[head], self.docks[name])
        self.docks[name].show()
        self.docks[name].raise_()

    def front_panel(self):
        """The panel explaining the pixel that is on screen (a --view name), or None."""
        return next((p.name for p in PANELS if p.view and self.panel_drawn_on_screen(p.name)), None)

    def panel_drawn_on_screen(self, name):
        widget = self.panels[name]
        return widget.isVisible() and not widget.visibleRegion().isEmpty()

    def panel_drawn(self, name):
        return self.panel_rows[name].drawn(self.panels[name])

    def showEvent(self, event):
        super().showEvent(event)
        self.shown_first()

    # -- reacting -------------------------------------------------------------------
    def _clicked(self, tree):
        """The clicked pixel's sphere selected; its board brought forward unless one of its views is."""
        hit = self.pixel.hit()
        if hit is not None:
            self.objects.select_key(f"sphere[{hit.sphere}]")
        if not any(self.panel_drawn_on_screen(p.name) for p in PANELS if p.normal == "pixel" and p.name != "speed"):
            self.raise_panel("inspector")

    def _pinnable(self, ok):
        self.pin.setEnabled(ok)
        if not ok:
            self.pin.setChecked(False)

    def _title(self, *_):
        star = " *" if self.document.is_modified() else ""
        where = f" — {self.document.path}" if self.document.path else " (built-in)"
        self.setWindowTitle(f"{self.document.name}{star}{where} — Rayscope")

    def _ready(self, ok):
        self.view.set_message("Rendering…" if self.document.scene is not None else
                              "The scene does not read yet: the error is shown under the scene text.")
        # What exists now (Qt's wrappers, numba's kernels, the modules: some 170 000 objects) lives
        # as long as the window: frozen out of the collector, whose full passes over it took 110-123
        # ms each, and one in a drag would block the event loop for as long.
        gc.collect()
        gc.freeze()

    def _error_status(self, error):
        if error is not None:
            self.messages.say(f"line {error.line}: {error.message} — showing the last good image")
        else:
            self.messages.clear()

    # -- files, closing ---------------------------------------------------------------
    def dragEnterEvent(self, event):
        if event.mimeData().hasUrls():
            event.acceptProposedAction()

    def dropEvent(self, event):
        for url in event.mimeData().urls():
            if url.isLocalFile() and os.path.isfile(url.toLocalFile()):
                self.files.open_path(url.toLocalFile())
                break

    def closeEvent(self, event):
        if not (self.lesson.may_close(self) and self.files.maybe_save()):
            event.ignore()
            return
        self.recovery.close()                 # saved or discarded on purpose: nothing to recover
        self.save_layout(self.settings)       # always the normal layout
        self.look.save(self.settings)
        self.render.stop()
        self.sweeps.cancel()                  # a sweep in flight stops before its next frame, writing nothing
        self.panels["speed"].stop()
        gc.unfreeze()                         # (see _ready) this window's objects can go
        event.accept()
