"""A lesson run in the window: which lesson (core/teaching/lesson.py), which step, the step's scene,
and the teacher's edits of the steps' scenes.

Going to a step opens its scene in the document as an untitled copy (nothing of the lesson is
written into the user's files) and says `stepShown`; the window makes the step's look (its
view, pixel, panel, ...). A step's scene edited by the teacher is kept for the session: PageDown
and PageUp never stop on a save dialog, coming back to the step gives the edited text (Back to
this step gives the lesson's), and only quitting, or Save As, offers to keep the edits in files.
A lesson file that does not read is one line `file:line:col: message` (`failed`); the step on
screen stays as it was. Lesson > Add this look as a step appends the window's look to a lesson file.
"""
import os

from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QFileDialog, QMessageBox

from rayscope.app.files import documents_folder
from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.files import write_whole
from rayscope.core.teaching.lesson import LECTURE_LESSON, read_lesson, step_scene_text
from rayscope.core.teaching.record import add_step

LESSON_FILTER = "Lessons (*.lesson);;All files (*)"


class LessonRunner(QObject):
    stepShown = Signal(object)        # core.teaching.lesson.Step, once its scene is open
    lessonChanged = Signal(object)    # core.teaching.lesson.Lesson, or None when the lesson is left
    failed = Signal(str)              # one line: a lesson file that does not read
    said = Signal(str, int)           # a sentence for the message line, and for how long (ms)

    def __init__(self, document, may_replace, parent=None):
        super().__init__(parent)
        self.document = document
        self.may_replace = may_replace    # () -> bool: the user's unsaved text saved or given up
        self.lesson, self.index = None, 0
        self.edits = {}                   # step index -> (the step, its scene's text as the teacher left it)
        self.editing = None               # the lesson file Add this look as a step writes to
        self.ask = QMessageBox.question   # replaceable, so that tests never block on a dialog
        self.choose_folder = QFileDialog.getExistingDirectory
        self.choose_lesson = QFileDialog.getSaveFileName

    @property
    def step(self):
        return self.lesson.steps[self.index] if self.lesson else None

    def start(self, path=LECTURE_LESSON, number=1):
        try:
            lesson = read_lesson(path)
        except (SceneError, RayscopeError) as e:
            self.failed.emit(str(e))
            return False
        if not 1 <= number <= len(lesson.steps):
            self.failed.emit(f"{path}: no step {number}: the lesson has steps 1 to {len(lesson.steps)}")
            return False
        if self.lesson is None and not self.may_replace():     # the user's own text, not a step's copy
            return False
        if not self.may_close(None):                          # another lesson's edited scenes
            return False
        self.lesson, self.edits = lesson, {}
        self.lessonChanged.emit(lesson)
        self.go(number - 1)
        return True

    def go(self, index, fresh=False):
        """Step `index`, with the teacher's edits of its scene unless `fresh`."""
        if self.lesson is None or not 0 <= index < len(self.lesson.steps):
            return
        self.keep()
        self.index = index
        text, name, _path = step_scene_text(self.step)
        self.document.load(text, name, "")          # an untitled copy: the lesson never saves
        step, edited = self.edits.get(index, (None, None)) if not fresh else (None, None)
        if step == self.step and edited != text:
            self.document.set_text(edited, "load", None, "Your edits of this step")
        self.stepShown.emit(self.step)

    def keep(self):
        """The step's scene as the teacher left it, kept for the session."""
        if self.lesson is not None and self.document.is_modified():
            self.edits[self.index] = (self.step, self.document.text)
        elif self.lesson is not None:
            self.edits.pop(self.index, None)

    def next(self):
        self.go(self.index + 1)

    def previous(self):
        self.go(self.index - 1)

    def again(self):
        """Back to this step: its scene and state as the lesson gives them."""
        self.edits.pop(self.index, None)
        self.go(self.index, fresh=True)

    def leave(self):
        self.keep()
        self.lesson = None
        self.lessonChanged.emit(None)

    # -- files -------------------------------------------------------------------------
    def open_file(self, parent):
        path, _ = QFileDialog.getOpenFileName(parent, "Open a lesson", documents_folder(), LESSON_FILTER)
        if path:
            self.start(path)

    def unsaved(self):
        """[(step, text)] of the steps whose scenes the teacher edited, in the lesson's order."""
        self.keep()
        return [self.edits[k] for k in sorted(self.edits)]

    def may_close(self, parent):
        """Quitting: the edited steps' scenes saved into a folder, or given up, or the quit called off."""
        edited = self.unsaved()
        if not edited:
            return True
        numbers = ", ".join(str(step.number) for step, _ in edited)
        answer = self.ask(parent, "Edited lesson scenes",
                          f"You edited the scenes of step{'s' if len(edited) > 1 else ''} {numbers}. Save them, "
                          "each as a scene file in a folder you choose?",
                          QMessageBox.Save | QMessageBox.Discard | QMessageBox.Cancel, QMessageBox.Save)
        if answer == QMessageBox.Cancel:
            return False
        if answer == QMessageBox.Save:
            folder = self.choose_folder(parent, "Save the edited scenes in", documents_folder())
            if not folder:
                return False
            try:
                for step, text in edited:
                    write_whole(os.path.join(folder, edited_name(step)), text, "the step's scene")
            except RayscopeError as e:
                self.said.emit(str(e), 20000)
                return False
        self.edits = {}
        self.document.undo_stack.setClean()          # kept or given up on purpose: not asked again
        return True

    def add_look(self, look, parent):
        """Lesson > Add this look as a step: `look` appended to the lesson being edited (asked for
        once a session; the running lesson where it is a teacher's own file)."""
        path = self.editing
        if path is None and self.lesson is not None and os.path.abspath(self.lesson.path) != os.path.abspath(LECTURE_LESSON):
            path = self.lesson.path
        if path is None:
            path, _ = self.choose_lesson(parent, "Add the step to the lesson", os.path.join(documents_folder(),
                                         "my-lesson.lesson"), LESSON_FILTER)
            if not path:
                return None
            path = path if os.path.splitext(path)[1] else path + ".lesson"
        try:
            number = add_step(path, look)
        except (SceneError, RayscopeError) as e:
            self.failed.emit(str(e))
            return None
        self.editing = path
        self.said.emit(f"Step {number} added to {path}: write its title, do and point there", 10000)
        return number


def edited_name(step):
    """step03-ambient.pov: the file a step's edited scene is saved as."""
    base = os.path.splitext(os.path.basename(step.scene_path))[0] if step.scene_path else "lecture"
    return f"step{step.number:02d}-{base}.pov"


def lesson_actions(runner, open_file, add_look, parent):
    """The Lesson menu: start, open (enabled while no lesson runs), next and previous (PageDown
    and PageUp, a presenter's remote), back, leave (enabled while one runs), and Add this look as
    a step (always)."""
    def action(text, slot, shortcut=None, running=True):
        a = QAction(text, parent)
        a.triggered.connect(slot)
        if shortcut:
            a.setShortcut(QKeySequence(shortcut))
        a.setEnabled(not running)
        return a, running
    actions = [action("Start the lecture's lesson", lambda: runner.start(), running=False),
               action("Open a lesson file…", open_file, running=False),
               action("Next step", runner.next, "PgDown"),
               action("Previous step", runner.previous, "PgUp"),
               action("Back to this step", runner.again, "Ctrl+B"),
               action("Leave the lesson", runner.leave)]
    runner.lessonChanged.connect(lambda lesson: [a.setEnabled((lesson is not None) == running)
                                                 for a, running in actions])
    record = QAction("Add this look as a step…", parent)
    record.setToolTip("Append the window's look (scene, view, pixel, panel, ...) to a lesson file, "
                      "with its title, do and point to fill in")
    record.triggered.connect(add_look)
    return [a for a, _ in actions] + [record]
