"""The lesson run in the window: each step opens its scene in its state; Next, Previous, PageDown,
Back to this step; nothing of the lesson reaches the user's files."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6.QtCore import QSettings  # noqa: E402
from PySide6.QtWidgets import QApplication, QMessageBox  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.window import MainWindow  # noqa: E402
from rayscope.core.explain.term_views import FULL  # noqa: E402
from rayscope.core.teaching.lesson import LECTURE_LESSON, read_lesson, step_scene_text  # noqa: E402
from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT  # noqa: E402

OWN = """\
[lesson]
title = Two highlights

[step]
title = A broad one
slides = 11
scene = {scene}
pixel = 20 20
sphere[0].finish.phong_size = 5
do = Click the highlight.

[step]
title = The diffuse term alone
scene = {scene}
show = diffuse
point = No highlight at all.
"""
SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_source { <-60, 80, 60>, rgb <1, 1, 1> }
sphere { <0, 0, 0>, 14  finish { diffuse 0.5 specular 0.8 phong_size 60 } }
"""


@pytest.fixture
def window(qtbot, tmp_path):
    w = MainWindow(Document(LECTURE_TEXT, LECTURE_NAME), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(w)
    w.files.ask = lambda *args: QMessageBox.Discard
    w.show()
    yield w
    w.close()


def test_every_step_of_the_lecture_opens_its_scene_and_state(qtbot, window):
    lesson = read_lesson(LECTURE_LESSON)
    assert window.lesson.start()
    for step in lesson.steps:
        assert window.lesson.step.number == step.number
        assert window.document.text == step_scene_text(step)[0] and window.document.path == ""
        assert window.display.current() == (step.show or FULL)
        assert window.methods.current() == (step.method, step.precision)
        assert window.marks.whole.isChecked() == step.whole_tree
        if step.pixel is not None:
            assert window.pixel.tree is not None and window.pixel.tree.pixel == tuple(step.pixel)
        assert "Step %d of %d" % (step.number, len(lesson.steps)) in window.panels["lesson"].heading.text()
        assert window.panels["lesson"].steps.currentText().startswith(f"{step.number}. {step.title}")
        window.lesson.next()
    assert window.lesson.step.number == len(lesson.steps)        # Next at the last step stays


def test_a_remotes_page_down_and_back_to_this_step(qtbot, window, tmp_path):
    scene = tmp_path / "two.pov"
    scene.write_text(SCENE)
    path = tmp_path / "own.lesson"
    path.write_text(OWN.format(scene=scene.name))
    assert window.lesson.start(str(path))
    assert window.document.scene.spheres[0].finish.n == 5             # the step's own value
    assert window.pixel.tree.pixel == (20, 20)
    window.document.set_value("sphere[0].finish.phong_size", 300)     # the teacher departs
    window.lesson.again()
    assert window.document.scene.spheres[0].finish.n == 5
    next_step = [a for a in window.lesson_actions if a.shortcut().toString() == "PgDown"][0]
    assert next_step.isEnabled()
    next_step.trigger()
    assert window.lesson.step.number == 2 and window.display.current() == "diffuse term"
    assert scene.read_text() == SCENE                                 # the user's file as it was
    window.lesson.leave()
    assert not next_step.isEnabled()


def test_a_lesson_that_does_not_read_is_one_line(qtbot, window, tmp_path):
    path = tmp_path / "bad.lesson"
    path.write_text("[step]\ntitle = x\nshow = difuse\n")
    said = []
    window.lesson.failed.connect(said.append)
    assert not window.lesson.start(str(path))
    assert len(said) == 1 and said[0].startswith(f"{path}:3:") and "\n" not in said[0]
    assert window.lesson.lesson is None and window.document.text == LECTURE_TEXT


def test_presentation_mode_shows_the_step_and_its_pixel_together(qtbot, window):
    def in_front(name):
        QApplication.processEvents()
        return not window.panels[name].visibleRegion().isEmpty()
    assert window.lesson.start()                         # step 1: its text, no pixel
    window.presentation.setChecked(True)                 # as `rayscope --lesson 1 --presentation` does
    assert in_front("notes") and not in_front("board")
    assert "The scene of slide 24" in window.panels["notes"].html()
    window.lesson.next()                                 # step 2 clicks a pixel: its board beside the notes
    assert in_front("notes") and in_front("board")
    assert "diffuse" in window.panels["board"].html() and "One ray, one pixel" in window.panels["notes"].html()
    window.presentation.setChecked(False)
    assert not in_front("notes") and not in_front("board")     # the normal layout has the inspector instead
    window.presentation.setChecked(True)
    assert in_front("notes") and in_front("board")
    window.lesson.leave()
    assert not in_front("notes") and in_front("board")
    window.presentation.setChecked(False)