"""The controls as a lesson needs them (issue 31), on the properties panel and the document alone:
slider ranges from the parameter's meaning and the scene, fine steps, undo steps a person expects."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6.QtCore import Qt  # noqa: E402
from PySide6.QtWidgets import QMessageBox  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.widgets.params import scene_size  # noqa: E402
from rayscope.app.widgets.properties import SLIDER_STEPS, Properties  # noqa: E402
from rayscope.core.explain.projection import to_pixel  # noqa: E402
from rayscope.core.scene.lecture import LECTURE_NAME, LECTURE_TEXT  # noqa: E402

TIR = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_source { <-100, 125, 150>, rgb <1, 1, 1> }
sphere { <-8, 3, -20>, 12  finish { transparent 0.9 index 0.67 } }
sphere { <15, -4, -40>, 9 }
"""


@pytest.fixture
def panel(qtbot):
    def make(text, key="sphere[0]"):
        document = Document(text, "t.pov")
        properties = Properties(document)
        qtbot.addWidget(properties)
        properties.select(key)
        return document, properties
    return make


def test_a_nudge_of_eta_below_one_stays_near_it(panel):
    document, properties = panel(TIR)
    row = properties.rows["sphere[0].finish.index"]
    assert row.lo < 0.67 < 1.0 < row.hi                       # both sides of 1 have room
    assert row.to_value(SLIDER_STEPS // 2) == pytest.approx(1.0, abs=0.01)   # 1 is the marked middle
    row.slider.setValue(row.slider.value() + 1)                  # the smallest nudge
    assert document.scene.spheres[0].finish.eta == pytest.approx(0.67, rel=0.01)


@pytest.mark.parametrize("finish, path, value", [("index 0.1", "finish.index", 0.1),
                                                 ("index 7.5", "finish.index", 7.5),
                                                 ("phong_size 20000", "finish.phong_size", 20000.0),
                                                 ("diffuse 2.5", "finish.diffuse", 2.5)])
def test_every_slider_holds_its_value(panel, finish, path, value):
    document, properties = panel(TIR.replace("index 0.67", finish))
    row = properties.rows[f"sphere[0].{path}"]
    assert row.lo <= value <= row.hi
    assert row.to_value(row.slider.value()) == pytest.approx(value, rel=0.01)


@pytest.mark.parametrize("key, field", [("sphere[0]", "center"), ("sphere[1]", "center"),
                                         ("light_source[0]", "position"), ("camera", "location")])
def test_a_20_pixel_drag_of_a_position_moves_by_a_small_part_of_the_scene(panel, key, field):
    document, properties = panel(TIR, key)
    size = scene_size(document.scene)
    for k in range(3):
        row = properties.rows[f"{key}.{field}[{k}]"]
        row.slider.resize(200, 20)
        before = row.spin.value()
        assert row.lo < before < row.hi and row.hi - row.lo == pytest.approx(size)
        steps = round(20 / 200 * SLIDER_STEPS)                  # 20 px of a 200 px slider
        moved = abs(row.to_value(row.slider.value() + steps) - before)
        assert moved <= 0.15 * size


def test_a_20_pixel_drag_keeps_the_sphere_in_view(panel):
    document, properties = panel(TIR)
    row = properties.rows["sphere[0].center[0]"]
    row.slider.resize(200, 20)
    row.slider.setSliderDown(True)
    row.slider.setValue(row.slider.value() + round(20 / 200 * SLIDER_STEPS))
    row.slider.setSliderDown(False)
    x, y = to_pixel(document.scene.camera, document.scene.spheres[0].center)
    assert 0 <= x < 40 and 0 <= y < 40


def test_separate_typed_values_are_undone_one_by_one(panel):
    document, properties = panel(LECTURE_TEXT, "camera")
    field = properties.rows["camera.density"].spin
    for value in (100, 200, 250):
        field.setValue(value)
    assert document.scene.camera.density == 250
    for expected in (200, 100, 300):
        document.undo_stack.undo()
        assert document.scene.camera.density == expected


def test_ctrl_z_in_a_number_field_undoes_the_documents_last_step(qtbot, tmp_path):
    from PySide6.QtCore import QSettings
    from rayscope.app.window import MainWindow
    window = MainWindow(Document(LECTURE_TEXT, LECTURE_NAME), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(window)
    window.files.ask = lambda *args: QMessageBox.Discard
    window.show()
    window.objects.select_key("camera")
    field = window.properties.rows["camera.density"].spin
    field.setValue(120)
    assert window.document.scene.camera.density == 120
    field.setFocus()
    qtbot.keyClick(field.lineEdit(), Qt.Key_Z, Qt.ControlModifier)
    assert window.document.scene.camera.density == 300
    window.close()


def test_a_very_large_density_is_asked_for_first(panel):
    document, properties = panel(LECTURE_TEXT, "camera")
    asked = []
    properties.ask = lambda parent, title, text, *rest: asked.append(text) or QMessageBox.No
    properties.rows["camera.density"].spin.setValue(30000)
    assert "30000" in asked[0] and "GiB" in asked[0]
    assert "density 300" in document.text                         # refused: the text as it was
    assert properties.rows["camera.density"].spin.value() == 300
    properties.ask = lambda *args: QMessageBox.Yes
    properties.rows["camera.density"].spin.setValue(30000)
    assert "density 30000" in document.text and document.error is not None   # said: over the maximum


def test_every_control_is_named_by_its_parameter_path(panel):
    document, properties = panel(TIR)
    assert properties.rows
    for path, widget in properties.rows.items():
        assert widget.accessibleName() == path
        if hasattr(widget, "slider"):
            assert widget.slider.accessibleName() == widget.spin.accessibleName() == path


def test_save_as_proposes_the_documents_folder_for_an_example(qtbot, tmp_path, monkeypatch):
    from PySide6.QtCore import QSettings
    from rayscope.app.files import Files, documents_folder
    from rayscope.core.scene.examples import scene_path
    monkeypatch.chdir(tmp_path)
    document = Document(LECTURE_TEXT, "lecture.pov")
    files = Files(document, QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat), lambda: None, None)
    files.open_path(scene_path("lights"), ask=False, as_copy=True)
    proposed = files.proposed_path()
    assert os.path.dirname(proposed) == documents_folder()
    assert not proposed.startswith(str(tmp_path)) and "scenes" not in os.path.dirname(proposed)


def test_dragging_a_sphere_and_a_light_in_the_image_moves_them_as_one_undo_step(qtbot, tmp_path):
    from PySide6.QtCore import QPointF, QSettings
    from rayscope.app.window import MainWindow
    from rayscope.core.explain.projection import to_pixel
    in_view = TIR.replace("<-100, 125, 150>", "<-8, 8, 40>")            # a light the eye sees
    window = MainWindow(Document(in_view, "t.pov"), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(window)
    window.files.ask = lambda *args: QMessageBox.Discard
    window.show()
    qtbot.waitUntil(lambda: window.view.array() is not None, timeout=300_000)
    view, scene = window.view, window.document.scene

    def drag(x, y, dx, dy):
        start = view.to_widget(x, y)
        qtbot.mousePress(view, Qt.LeftButton, pos=start.toPoint())
        for k in range(1, 6):
            qtbot.mouseMove(view, pos=(start + QPointF(dx * k / 5, dy * k / 5)).toPoint())
        qtbot.mouseRelease(view, Qt.LeftButton, pos=(start + QPointF(dx, dy)).toPoint())

    view.repaint()                                             # the light the eye sees has its marker
    assert [text for text, _ in view.drawn_labels] == ["light 0"]
    marker = next(box for text, box in view.drawn_labels if text == "light 0")
    assert marker.left() >= view.to_widget(*to_pixel(scene.camera, scene.lights[0].P)).x()   # beside the sun
    window.marks.vectors.setChecked(False)                     # Ctrl+H hides it with the vectors
    view.repaint()
    assert view.drawn_labels == []
    window.marks.vectors.setChecked(True)
    before = window.document.text
    x, y = to_pixel(scene.camera, scene.spheres[1].center)
    drag(x, y, 60, 0)
    moved = window.document.scene.spheres[1].center
    assert moved[0] > scene.spheres[1].center[0] and moved[1:] == pytest.approx(scene.spheres[1].center[1:], abs=1e-3)
    nx, ny = to_pixel(window.document.scene.camera, moved)
    assert nx == pytest.approx(x + 60 * 40 / view.image_rect().width(), abs=0.5)    # still under the pointer
    window.document.undo_stack.undo()
    assert window.document.text == before                                          # one step for the drag
    lx, ly = to_pixel(scene.camera, scene.lights[0].P)
    drag(lx, ly, 0, 30)                                                            # down the screen
    P = window.document.scene.lights[0].P
    assert P[1] < scene.lights[0].P[1] and P[0] == pytest.approx(scene.lights[0].P[0], abs=1e-3)
    window.close()


def test_only_a_light_in_front_of_the_eye_and_inside_the_image_has_a_marker():
    from rayscope.app.widgets.light_marks import LightMarks
    from rayscope.core.scene.reader import read_scene
    text = TIR.replace("light_source { <-100, 125, 150>, rgb <1, 1, 1> }",
                       "light_source { <-100, 125, 150>, rgb <1, 1, 1> }\n"    # behind the eye
                       "light_source { <-8, 8, 40>, rgb <1, 1, 1> }\n"         # seen
                       "light_source { <900, 0, -10>, rgb <1, 1, 1> }")        # in front, far outside the image
    assert [k for k, _, _ in LightMarks(read_scene(text).scene).places] == [1]


def test_dragging_a_sphere_in_the_side_view_moves_it_in_the_drawn_plane_as_one_undo_step(qtbot):
    from PySide6.QtCore import QPointF
    from rayscope.app.widgets.side_view import SideView
    from rayscope.core.explain.ray_tree import inspect_pixel
    document = Document(TIR, "t.pov")
    side = SideView()
    qtbot.addWidget(side)
    side.resize(600, 400)
    side.dragMoved.connect(document.set_value)
    scene = document.scene
    side.show_tree(scene, inspect_pixel(scene, 14, 18))
    side.show()
    side.grab()                                     # painted: its frame is known
    (k, (a, b), r) = next(c for c in side.geometry["circles"] if c[0] == 0)
    at = QPointF(*side.frame_now.to_view(a, b)).toPoint()
    scale = side.frame_now.scale
    before, C = document.text, scene.spheres[0].center
    qtbot.mousePress(side, Qt.LeftButton, pos=at)
    for step in range(1, 6):
        qtbot.mouseMove(side, pos=at + QPointF(8 * step, 0).toPoint())
    assert side.dragging()
    qtbot.mouseRelease(side, Qt.LeftButton, pos=at + QPointF(40, 0).toPoint())
    moved = document.scene.spheres[0].center
    depth = 40 / scale                              # to the right is deeper: along -z, in the ray's plane
    assert moved[2] == pytest.approx(C[2] - depth, abs=0.01)
    assert moved[:2] == pytest.approx(C[:2], abs=0.01) and not side.dragging()
    document.undo_stack.undo()
    assert document.text == before                  # the drag was one step


def test_the_selected_object_stays_in_view_in_a_short_list(qtbot):
    from rayscope.app.widgets.objects import ObjectList
    document = Document(TIR, "t.pov")
    objects = ObjectList(document)
    qtbot.addWidget(objects)
    objects.resize(200, 400)                    # room for every row, as before the window is laid out
    objects.show()
    objects.select_key("sphere[1]")             # the last row
    objects.resize(200, 60)                     # the layout settles: room for about three rows
    rect = objects.visualRect(objects.currentIndex())
    assert objects.viewport().rect().contains(rect)
