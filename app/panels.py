"""The window's panels, one row each: its name (the dock's object name and its `--view` name), its
title, how its widget is made from the models, where it docks in each layout (layouts.py), and
what it does when it comes on screen. The docks, the View menu, both layouts and `--view` are
built from PANELS: a new panel is one row here and its widget.

A panel's widget is made from the models alone (the document, the inspected pixel, the render
control, the image display): it listens to them and is never handed the window.
"""
from dataclasses import dataclass
from typing import Callable, Optional

from PySide6.QtCore import QTimer

from rayscope.app.widgets.algorithm import Algorithm
from rayscope.app.widgets.derivation import Derivation
from rayscope.app.widgets.editor import LOAD_AT_ONCE, Editor
from rayscope.app.widgets.inspector import Inspector
from rayscope.app.widgets.lesson_panel import LessonPanel
from rayscope.app.widgets.notes import Notes
from rayscope.app.widgets.pixel_board import PixelBoard
from rayscope.app.widgets.objects import ObjectPanel
from rayscope.app.widgets.plots import Lobe, Profile
from rayscope.app.widgets.properties import Properties
from rayscope.app.widgets.side_view import SideView
from rayscope.app.widgets.tradeoff import Tradeoff

EDITOR_DRAG_DELAY_MS = 150     # a control's edit reaches the editor this much later while dragging,
EDITOR_DELAY_MS = 30           # or after a single move: the first image is painted before the editor
LONG_TEXT_WAIT_MS = 3000       # a long text goes into the editor after the first image, or after this


@dataclass
class Models:
    """What panels are made from and listen to."""
    document: object               # app.document.Document
    pixel: object                  # app.inspected.InspectedPixel
    render: object                 # app.render_control.RenderControl
    display: object                # app.image_display.ImageDisplay
    lesson: object = None          # app.lesson_runner.LessonRunner
    hold: object = None            # app.hold.Hold: the held look A, or None
    presets: object = None         # app.presets_menu.PresetsMenu, or None
    dragging: Callable[[], bool] = lambda: False     # a slider is held down


@dataclass(frozen=True)
class Panel:
    name: str                      # dock object name, `--view` name
    title: str
    make: Callable[[Models], object]
    normal: str                    # its stack in the normal layout (layouts.py)
    presentation: Optional[str]    # its stack in presentation mode, or None: not shown there
    view: bool = True              # a `--view` choice
    on_screen: Optional[Callable] = None     # (widget, models, visible): the dock shown or hidden
    drawn: Callable[[object], bool] = lambda widget: True   # it has drawn what it shows (screenshots wait)
    wanted: Optional[Callable[[Models], bool]] = None        # shown only while this holds (layouts.show_wanted)


# -- the panels' wiring: each listens to the models -----------------------------------------
def scene_text(m):
    editor = Editor()
    if len(m.document.text) <= LOAD_AT_ONCE:
        editor.set_text(m.document.text)
    else:                      # the first image first: it is what the class waits for
        def first_image(*_):
            m.render.imageReady.disconnect(first_image)
            editor.set_text(m.document.text)
        m.render.imageReady.connect(first_image)
        wait = QTimer(editor)
        wait.setSingleShot(True)
        wait.timeout.connect(lambda: editor.set_text(m.document.text))
        wait.start(LONG_TEXT_WAIT_MS)
    delay = QTimer(editor)
    delay.setSingleShot(True)
    delay.timeout.connect(lambda: editor.set_text(m.document.text))

    def text_changed(text, source):
        """Edits made elsewhere: a control's a moment later, and during a slider drag once the
        drag pauses (the editor's repaint would delay the image)."""
        if source == "editor":
            return
        if source == "control":
            delay.start(EDITOR_DRAG_DELAY_MS if m.dragging() else EDITOR_DELAY_MS)
        else:
            delay.stop()
            editor.set_text(text)

    editor.textEdited.connect(m.document.set_text)
    editor.edit.historyRequested.connect(lambda undo: m.document.undo_stack.undo() if undo
                                         else m.document.undo_stack.redo())
    m.document.textChanged.connect(text_changed)
    m.document.errorChanged.connect(editor.show_error)
    editor.show_error(m.document.error)
    return editor


def properties(m):
    panel = Properties(m.document)
    m.document.errorChanged.connect(lambda error: panel.setEnabled(error is None))   # edits need a text that reads
    return panel


def inspector(m):
    board = Inspector()
    m.pixel.changed.connect(lambda tree: tree is not None and board.show_tree(tree))
    m.pixel.cleared.connect(board.clear)
    if m.hold is not None:                      # A's tree beside B's while a look is held
        m.hold.changed.connect(board.set_holding)
        m.hold.heldTree.connect(board.show_held)
    return board


def pixel_board(m):
    board = PixelBoard()
    m.pixel.changed.connect(lambda tree: board.show_tree(tree) if tree is not None else board.clear())
    return board


def side_view(m):
    side = SideView()
    m.pixel.changed.connect(lambda tree: tree is not None and side.show_tree(m.document.scene, tree))
    side.dragMoved.connect(m.document.set_value)          # a sphere or a light dragged in the plane
    return side


def algorithm(m):
    stepper = Algorithm()
    m.pixel.changed.connect(lambda tree: tree is not None and stepper.show_tree(m.document.scene, tree))
    return stepper


def derivation(m):
    drawing = Derivation()
    m.pixel.changed.connect(lambda tree: tree is not None and drawing.show_tree(tree))
    return drawing


def draw_profile(plot, m):
    """The clicked pixel's row of the terms, drawn only on screen (matplotlib is not free)."""
    terms, pixel, scene = m.display.terms, m.pixel.pixel, m.document.scene
    if plot.shown() and terms is not None and pixel is not None and scene is not None \
            and pixel[1] < terms.shape[0] and terms.shape[1] == scene.camera.density:
        plot.show_row(terms, pixel)


def profile(m):
    plot = Profile()
    m.pixel.changed.connect(lambda tree: draw_profile(plot, m))
    m.display.termsReady.connect(lambda terms: draw_profile(plot, m))
    return plot


def profile_on_screen(plot, m, visible):
    m.display.want_terms(plot, visible)
    QTimer.singleShot(0, lambda: draw_profile(plot, m))


def draw_lobe(plot, m):
    if plot.shown() and m.pixel.tree is not None:
        plot.show_tree(m.pixel.tree)


def lobe(m):
    plot = Lobe()
    m.pixel.changed.connect(lambda tree: draw_lobe(plot, m))
    return plot


def speed(m):
    return Tradeoff(m.document, m.render, m.dragging)


PANELS = (
    # presentation mode's notes and pixel board, above its tabs, each while there is something to show
    Panel("notes", "Step", lambda m: Notes(m.lesson), None, "notes", view=False,
          wanted=lambda m: m.lesson is not None and m.lesson.lesson is not None),
    Panel("board", "Pixel", pixel_board, None, "board", view=False, wanted=lambda m: m.pixel.tree is not None),
    Panel("objects", "Objects", lambda m: ObjectPanel(m.document, m.presets), "objects", None, view=False),
    Panel("properties", "Properties", properties, "properties", "column", view=False),
    Panel("lesson", "Lesson", lambda m: LessonPanel(m.lesson), "objects", None, view=False),
    Panel("editor", "Scene text", scene_text, "text", None, view=False),
    # the inspected pixel's panels, tabbed in this order; then the scene's speed chart
    Panel("inspector", "Inspector", inspector, "pixel", None),
    Panel("side", "Side view", side_view, "pixel", "column"),
    Panel("algorithm", "Algorithm", algorithm, "pixel", "column"),
    Panel("derivation", "Derivation of R", derivation, "pixel", "column"),
    Panel("profile", "Profile", profile, "pixel", None, on_screen=profile_on_screen,
          drawn=lambda plot: plot.curves is not None),
    Panel("lobe", "Lobe", lobe, "pixel", None,
          on_screen=lambda plot, m, visible: QTimer.singleShot(0, lambda: draw_lobe(plot, m))),
    Panel("speed", "Speed", speed, "pixel", None,
          on_screen=lambda chart, m, visible: chart.visibility_changed(visible),
          drawn=lambda chart: chart.rows is not None),
)
VIEWS = tuple(p.name for p in PANELS if p.view)
