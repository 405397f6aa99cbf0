"""The menu bar: File (open, recent, examples, save, export, quit), Edit (the document's undo),
View (presentation mode, the drawings over the image, holding a look to compare, one entry per
panel), Materials (app/presets_menu.py), Method, Lesson, Exercise (app/exercise_menu.py) and Help."""
from dataclasses import dataclass

from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMenu

from rayscope.app.exercise_menu import exercise_menu
from rayscope.app.help import show_about, show_help
from rayscope.core.scene.examples import examples


@dataclass
class Menus:
    file: QMenu
    edit: QMenu
    view: QMenu
    method: QMenu
    lesson: QMenu
    help: QMenu
    recent: QMenu
    examples: QMenu
    materials: QMenu = None
    exercise: object = None             # app/exercise_menu.ExerciseMenu

    def all(self):
        return tuple(m for m in (self.file, self.edit, self.view, self.materials, self.method, self.lesson, self.help)
                     if m is not None)


def _action(menu, text, slot, shortcut=None):
    action = QAction(text, menu)
    if shortcut is not None:
        action.setShortcut(shortcut)
    action.triggered.connect(slot)
    menu.addAction(action)
    return action


def _fill_recent(menu, files):
    menu.clear()
    for path in files.recent():
        _action(menu, path, lambda checked=False, p=path: files.open_path(p))
    if menu.isEmpty():
        menu.addAction("(none)").setEnabled(False)


def _fill_examples(menu, files):
    """The bundled scenes, grouped, each with what it teaches as its tooltip; one opens as an
    untitled copy, so that Save asks where to keep it."""
    group = None
    for g, name, path, what in examples():
        if g != group:
            menu.addSection(g)
            group = g
        action = _action(menu, name, lambda checked=False, p=path: files.open_path(p, as_copy=True))
        action.setToolTip(what)
        action.setStatusTip(what)
    menu.setToolTipsVisible(True)


def menu_bar(bar, files, undo_stack, view_actions, docks, methods, lesson_actions, quit, parent, materials=None):
    """Fill the QMenuBar `bar`; `parent` is the dialogs' parent (Help); `materials` the Materials menu."""
    f = bar.addMenu("&File")
    _action(f, "&Open…", files.open, QKeySequence.Open)
    recent = f.addMenu("Open &Recent")
    recent.aboutToShow.connect(lambda: _fill_recent(recent, files))
    examples_menu = f.addMenu("E&xamples")
    _fill_examples(examples_menu, files)
    _action(f, "&Save", files.save, QKeySequence.Save)
    _action(f, "Save &As…", files.save_as, QKeySequence.SaveAs)
    _action(f, "&Export Image as PNG…", lambda: files.export_png(), "Ctrl+E")
    f.addSeparator()
    _action(f, "&Quit", quit, QKeySequence.Quit)
    e = bar.addMenu("&Edit")
    undo = undo_stack.createUndoAction(e, "&Undo")
    undo.setShortcut(QKeySequence.Undo)
    redo = undo_stack.createRedoAction(e, "&Redo")
    redo.setShortcut(QKeySequence.Redo)
    e.addActions([undo, redo])
    v = bar.addMenu("&View")
    for action in view_actions:            # None: a separator; a QMenu: a submenu
        v.addSeparator() if action is None else v.addMenu(action) if isinstance(action, QMenu) else v.addAction(action)
    v.addSeparator()
    for dock in docks:
        v.addAction(dock.toggleViewAction())
    if materials is not None:
        bar.addMenu(materials)
    m = bar.addMenu("&Method")
    methods.fill(m)
    lesson = bar.addMenu("&Lesson")
    lesson.addActions(lesson_actions)
    exercise = exercise_menu(bar, parent)   # app/exercise_menu.py: students' files, checked at each save
    h = bar.addMenu("&Help")
    _action(h, "Rayscope &Help", lambda: show_help(parent), QKeySequence.HelpContents)
    _action(h, "&About Rayscope", lambda: show_about(parent))
    return Menus(f, e, v, m, lesson, h, recent, examples_menu, materials, exercise)
