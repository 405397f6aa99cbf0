"""The window's look as one record (core/teaching/look.py): set and read back the same, the command
line and the saved settings through it, a look recorded as a lesson step and opened again the
same; a lesson's scenes are untitled copies whose edits are kept for the session; the message
line is its own."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6.QtCore import QSettings  # noqa: E402
from PySide6.QtWidgets import QMessageBox  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.main import command_line_look, parse_args  # noqa: E402
from rayscope.app.window import MainWindow  # noqa: E402
from rayscope.core.explain.term_views import FULL  # noqa: E402
from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT  # noqa: E402
from rayscope.core.teaching.lesson import read_lesson, step_scene_text  # noqa: E402
from rayscope.core.teaching.look import Look, SceneSource  # noqa: E402
from rayscope.core.teaching.record import add_step  # noqa: E402

SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_source { <-60, 80, 60>, rgb <1, 1, 1> }
light_source { <60, 40, 60>, rgb <0.5, 0.5, 1> }
sphere { <0, 0, 0>, 14  finish { diffuse 0.5 specular 0.8 phong_size 60 } }
"""
LESSON = """\
[step]
title = One
scene = {scene}
pixel = 20 20
[step]
title = Two
scene = {scene}
show = diffuse
"""


def make(qtbot, tmp_path, text=SCENE, name="two.pov", path=""):
    w = MainWindow(Document(text, name, path), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(w)
    w.files.ask = lambda *args: QMessageBox.Discard
    w.show()
    return w


def close(w):
    w.document.undo_stack.setClean()
    w.lesson.edits = {}
    w.close()


A_LOOK = Look(view="specular term", normalize=True, aa=2, method="naive", precision="float32", whole_tree=True,
              vectors=False, legend=False, grid=True, pixel=(20, 18), pin=True, panel="side")


def test_a_look_set_is_the_look_read_back(qtbot, tmp_path):
    w = make(qtbot, tmp_path)
    w.look.set(A_LOOK)
    read = w.look.read()
    assert read.but(scene=None) == A_LOOK
    assert read.scene == SceneSource(SCENE, "two.pov", "")
    assert w.render.aa() == 2 and w.pixel.tree.pixel == (20, 18) and w.render.method == ("naive", "float32")
    assert w.view.overlay is None and not w.view.show_legend and w.view.grid is not None   # what is drawn follows
    w.look.set(Look())                                     # panel None: the panel in front stays
    assert w.look.read().but(scene=None) == Look(panel="side")
    assert w.pixel.tree is None and w.display.current() == FULL
    close(w)


def test_a_look_with_another_scene_opens_it(qtbot, tmp_path):
    w = make(qtbot, tmp_path)
    w.look.set(Look(scene=SceneSource(LECTURE_TEXT, LECTURE_NAME, ""), pixel=(118, 96)))
    assert w.document.text == LECTURE_TEXT and w.pixel.tree.ray.hit is not None
    close(w)


def test_the_command_line_is_a_look():
    args = parse_args(["--show", "diffuse term", "--inspect", "3", "4", "--aa", "3", "--view", "algorithm",
                       "--step", "2", "--presentation", "--pin", "--no-legend", "--grid"])
    args.lesson_at = None
    look = command_line_look(args, Look())
    assert look == Look(view="diffuse term", aa=3, pixel=(3, 4), panel="algorithm", algorithm_step=2,
                        presentation=True, pin=True, legend=False, grid=True)


def test_the_next_start_keeps_the_drawings_and_the_method_not_the_pixel(qtbot, tmp_path):
    w = make(qtbot, tmp_path)
    w.look.set(A_LOOK)
    w.close()
    again = make(qtbot, tmp_path)
    look = again.look.read()
    assert (look.aa, look.method, look.precision, look.vectors, look.legend, look.grid) == (2, "naive", "float32",
                                                                                         False, False, True)
    assert look.pixel is None and not look.presentation and look.view == FULL
    close(again)


@pytest.mark.parametrize("scene_kind", ["edited", "file", "lecture"])
def test_a_recorded_step_opens_as_the_same_look(qtbot, tmp_path, scene_kind):
    scene = tmp_path / "two.pov"
    scene.write_text(SCENE)
    if scene_kind == "lecture":
        w = make(qtbot, tmp_path, LECTURE_TEXT, LECTURE_NAME, "")
    else:
        w = make(qtbot, tmp_path, SCENE, "two.pov", str(scene))
    if scene_kind == "edited":
        w.document.set_value("sphere[0].finish.phong_size", 7)
    w.look.set(A_LOOK.but(panel="algorithm", algorithm_step=2, pin=False))
    looked = w.look.read()
    lesson = tmp_path / "mine.lesson"
    w.lesson.choose_lesson = lambda *args: (str(lesson), "")
    said = []
    w.lesson.said.connect(lambda line, ms: said.append(line))
    assert w.lesson.add_look(looked, w) == 1
    assert said and said[0].startswith("Step 1 added to")
    text = lesson.read_text()
    assert "title = A new step" in text and "do = " in text and "point = " in text
    assert w.lesson.add_look(looked, w) == 2                        # the same lesson, asked once
    w.look.set(Look())
    w.document.undo_stack.setClean()
    assert w.lesson.start(str(lesson))
    again = w.look.read()
    assert again.but(scene=None) == looked.but(scene=None)
    assert again.scene.text == looked.scene.text
    assert scene.read_text() == SCENE                             # the teacher's file as it was
    close(w)


def test_add_step_writes_a_lesson_that_reads_and_refuses_nothing_silently(tmp_path):
    lesson = tmp_path / "new.lesson"
    from rayscope.core.explain.term_views import resolve_view
    normals = resolve_view("normals", 1)
    assert add_step(str(lesson), Look(view=normals, pixel=(1, 2)), title="First") == 1
    steps = read_lesson(str(lesson)).steps
    assert steps[0].title == "First" and steps[0].look == Look(view=normals, pixel=(1, 2))
    assert step_scene_text(steps[0])[0] == LECTURE_TEXT
    broken = tmp_path / "broken.lesson"
    broken.write_text("[step]\ntitle = x\nshow = difuse\n")
    from rayscope.core.errors import SceneError
    with pytest.raises(SceneError, match=r"broken.lesson:3:"):
        add_step(str(broken), Look())
    assert broken.read_text() == "[step]\ntitle = x\nshow = difuse\n"     # not written over


def test_lesson_scenes_are_copies_whose_edits_are_kept_and_offered_at_quit(qtbot, tmp_path):
    scene = tmp_path / "two.pov"
    scene.write_text(SCENE)
    lesson = tmp_path / "own.lesson"
    lesson.write_text(LESSON.format(scene=scene.name))
    w = make(qtbot, tmp_path)
    asked = []
    w.files.ask = lambda *args: asked.append(args) or QMessageBox.Cancel      # a save dialog would block PageDown
    assert w.lesson.start(str(lesson))
    w.document.set_value("sphere[0].finish.phong_size", 9)
    w.lesson.next()
    w.lesson.previous()
    assert asked == [] and w.document.scene.spheres[0].finish.n == 9          # the edit, kept for the session
    assert w.document.is_modified() and w.document.path == ""
    w.lesson.again()                                                          # the lesson's own scene
    assert w.document.scene.spheres[0].finish.n == 60
    w.document.set_value("sphere[0].finish.phong_size", 11)
    w.lesson.next()
    w.lesson.ask = lambda *args: asked.append(args) or QMessageBox.Save
    folder = tmp_path / "kept"
    folder.mkdir()
    w.lesson.choose_folder = lambda *args: str(folder)
    w.close()                                                                 # quitting offers them, once
    assert len(asked) == 1 and "step 1" in asked[0][2]
    assert "phong_size 11" in (folder / "step01-two.pov").read_text()
    assert scene.read_text() == SCENE


def test_a_broken_lesson_file_is_said_on_the_message_line_and_the_step_stays(qtbot, tmp_path):
    scene = tmp_path / "two.pov"
    scene.write_text(SCENE)
    good = tmp_path / "own.lesson"
    good.write_text(LESSON.format(scene=scene.name))
    bad = tmp_path / "bad.lesson"
    bad.write_text("[step]\ntitle = x\npixel = 1\n")
    w = make(qtbot, tmp_path)
    assert w.lesson.start(str(good))
    assert not w.lesson.start(str(bad))
    assert w.messages.text.startswith(f"{bad}:3:") and "\n" not in w.messages.text
    assert w.lesson.step.title == "One" and w.pixel.tree.pixel == (20, 20)
    close(w)


def test_the_message_line_is_its_own_and_wraps(qtbot, tmp_path):
    from PySide6.QtWidgets import QLabel
    w = make(qtbot, tmp_path)
    label = w.centralWidget().findChild(QLabel, "message")
    assert label is not None and w.statusBar().findChild(QLabel, "message") is None   # apart from the pass label
    w.resize(1280, 800)
    w.messages.say("x " * 400)
    qtbot.wait(50)
    assert label.isVisible() and label.wordWrap() and label.height() >= label.heightForWidth(label.width())
    w.messages.clear()
    assert not label.isVisible()
    close(w)


@pytest.mark.parametrize("presentation", [False, True])
def test_a_pixel_step_after_the_algorithms_step_draws_its_own_vectors(qtbot, tmp_path, presentation):
    from rayscope.app.widgets.overlay import Overlay
    w = make(qtbot, tmp_path, LECTURE_TEXT, LECTURE_NAME)
    assert w.lesson.start(number=8)                          # view = algorithm, step 3
    w.presentation.setChecked(presentation)
    qtbot.wait(50)
    assert w.panel_drawn_on_screen("algorithm")
    w.lesson.next()                                          # step 9: a pixel, no panel named
    qtbot.wait(50)
    assert not w.panel_drawn_on_screen("algorithm") and isinstance(w.view.overlay, Overlay)
    close(w)


def test_the_side_view_and_the_derivation_are_300_px_at_1280_x_800(qtbot, tmp_path):
    w = make(qtbot, tmp_path, LECTURE_TEXT, LECTURE_NAME)
    w.resize(1280, 800)
    qtbot.wait(100)
    w.fit_layout()
    w.pixel.inspect(118, 96)
    for name in ("side", "derivation"):
        w.raise_panel(name)
        qtbot.wait(50)
        assert min(w.panels[name].width(), w.panels[name].height()) >= 300, (name, w.panels[name].size())
    close(w)


def test_a_stack_kept_at_its_least_height_takes_it_from_the_others():
    from rayscope.app.layouts import floored
    assert floored([420, 280], ["text", "pixel"], {"pixel": 352}) == [348, 352]
    assert floored([460, 400], ["text", "pixel"], {"pixel": 352}) == [460, 400]      # above it: as shared
