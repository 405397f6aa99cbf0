"""A lesson run in the window: which lesson (core/lesson.py), which step, and the step's scene.

The runner only knows the lesson and the document: going to a step opens the step's scene in the
document as an untitled copy (so nothing of the lesson is written into the user's files; Save
asks where to keep it) and says `stepShown`; the window sets the step's state (term view, panel,
method, antialiasing, whole tree, pixel, pin, presentation). Back to this step opens it again.
"""
from PySide6.QtCore import QObject, Signal
from PySide6.QtGui import QAction, QKeySequence

from rayscope.core.errors import RayscopeError, SceneError
from rayscope.core.teaching.lesson import LECTURE_LESSON, read_lesson, step_scene_text


class LessonRunner(QObject):
    stepShown = Signal(object)        # core.teaching.lesson.Step, once its scene is open
    lessonChanged = Signal(object)    # core.teaching.lesson.Lesson, or None when the lesson is left
    failed = Signal(str)              # one line: a lesson file that does not read

    def __init__(self, document, may_replace, parent=None):
        super().__init__(parent)
        self.document = document
        self.may_replace = may_replace    # () -> bool: the user's unsaved text saved or given up
        self.lesson, self.index = None, 0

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
        if not self.may_replace():
            return False
        self.lesson = lesson
        self.lessonChanged.emit(lesson)
        self.go(number - 1, asked=True)
        return True

    def go(self, index, asked=False):
        if self.lesson is None or not 0 <= index < len(self.lesson.steps):
            return
        if not asked and not self.may_replace():
            return
        self.index = index
        text, name, _path = step_scene_text(self.step)
        self.document.load(text, name, "")          # an untitled copy: the lesson never saves
        self.stepShown.emit(self.step)

    def next(self):
        self.go(self.index + 1)

    def previous(self):
        self.go(self.index - 1)

    def again(self):
        """Back to this step: its scene and state as the lesson gives them."""
        self.go(self.index)

    def leave(self):
        self.lesson = None
        self.lessonChanged.emit(None)


def lesson_actions(runner, open_file, parent):
    """The Lesson menu: start, open (enabled while no lesson runs), next and previous (PageDown
    and PageUp, a presenter's remote), back, leave (enabled while one runs)."""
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
    return [a for a, _ in actions]
