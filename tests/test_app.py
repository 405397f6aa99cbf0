"""The whole window under pytest-qt, offscreen, on small scenes."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PySide6.QtCore import QSettings, Qt  # noqa: E402
from PySide6.QtWidgets import QApplication, QMessageBox  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.window import MainWindow  # noqa: E402

SMALL = """\
// a small scene for the tests
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_ambient { rgb <0.2, 0.1, 0.1> }
light_source { <-100, 125, 150>, rgb <1.0, 1.0, 1.0> }
sphere { <10, 0, -20>, 35
  color { rgb <0.0, 1.0, 0.0> }
  finish { ambient 0.2 diffuse 0.4 specular 0.8 phong_size 90 }
}
"""
WAIT_MS = 300_000      # the first test may compile the kernels (2.5 to 4 min on a slow 2-core minute)


def make_window(qtbot, tmp_path, text=SMALL, name="small.pov", path=""):
    settings = QSettings(str(tmp_path / "settings.ini"), QSettings.IniFormat)
    window = MainWindow(Document(text, name, path), settings)
    qtbot.addWidget(window)
    window.asked = []
    window.files.ask = lambda *args: window.asked.append(args[2]) or QMessageBox.Discard
    window.show()
    return window


def wait_final(qtbot, window):
    """The kernels' final image (on a first start the numpy preview comes first)."""
    if not (window.render.done and window.render.is_ready):
        qtbot.waitUntil(lambda: window.render.done and window.render.is_ready, timeout=WAIT_MS)
    return window.view.array().copy()


@pytest.fixture
def window(qtbot, tmp_path):
    w = make_window(qtbot, tmp_path)
    wait_final(qtbot, w)
    yield w
    w.close()


def test_the_windows_objects_are_kept_out_of_the_collectors_full_passes(qtbot, tmp_path):
    """A full collection over the window's 170 000 objects takes about 110 ms; once the renderer is
    ready they are frozen (gc.freeze), so that one in a slider drag does not block the loop."""
    import gc
    w = make_window(qtbot, tmp_path)
    wait_final(qtbot, w)
    assert gc.get_freeze_count() > 10_000
    w.close()
    assert gc.get_freeze_count() == 0


def test_first_image_is_the_scene_rendered(window):
    from rayscope.core.scene.reader import read_scene
    from rayscope.core.render.renderer import render
    expected = render(read_scene(SMALL).scene).image
    shown = window.view.array()
    assert shown.shape == (40, 40, 3)
    # the final pass may be antialiased; the full-resolution pass equals the plain render in most pixels
    assert np.mean(np.abs(shown.astype(int) - expected.astype(int))) < 8
    assert window.objects.current_key() == "sphere[0]"


def test_slider_changes_that_number_in_the_text_and_the_image(qtbot, window):
    before = window.view.array().copy()
    row = window.properties.rows["sphere[0].finish.diffuse"]
    row.slider.setValue(row.to_position(0.9))
    assert "diffuse 0.9 " in window.document.text
    qtbot.waitUntil(lambda: window.panels["editor"].text() == window.document.text, timeout=1000)
    assert window.document.text == SMALL.replace("diffuse 0.4", "diffuse 0.9")
    after = wait_final(qtbot, window)
    assert window.document.scene.spheres[0].finish.kd == 0.9
    assert after.sum() > before.sum()              # more diffuse light: a brighter image


def test_absent_field_is_added_by_its_slider(qtbot, window):
    row = window.properties.rows["sphere[0].finish.reflection"]
    row.spin.setValue(0.25)
    assert "phong_size 90 reflection 0.25 }" in window.document.text
    assert window.document.scene.spheres[0].finish.kr == 0.25


def test_typing_re_renders(qtbot, window):
    before = window.view.array().copy()
    window.panels["editor"].edit.setPlainText(SMALL.replace("rgb <0.0, 1.0, 0.0>", "rgb <1.0, 0.0, 0.0>"))
    assert window.document.scene.spheres[0].O == (1.0, 0.0, 0.0)
    after = wait_final(qtbot, window)
    assert after[..., 0].sum() > before[..., 0].sum() and after[..., 1].sum() < before[..., 1].sum()


def test_broken_text_shows_the_error_and_keeps_the_last_image(qtbot, window):
    shown = window.view.array()
    broken = SMALL.replace("phong_size", "phong_sise")
    window.panels["editor"].edit.setPlainText(broken)
    assert window.document.error is not None
    assert "did you mean 'phong_size'" in window.panels["editor"].status.text()
    assert "line 7" in window.panels["editor"].status.text()
    selections = window.panels["editor"].edit.extraSelections()
    assert selections[-1].cursor.selectedText() == "phong_sise"
    assert window.document.text == broken and window.panels["editor"].text() == broken
    qtbot.wait(200)
    assert window.view.array() is shown                # no render of a broken scene
    # a slider cannot edit a scene that does not read; fixing the text renders again
    window.panels["editor"].edit.setPlainText(broken.replace("phong_sise", "phong_size").replace("0.4", "0.5"))
    assert window.document.error is None
    assert window.panels["editor"].status.text().startswith("✓")
    wait_final(qtbot, window)
    assert window.view.array() is not shown


def test_an_edit_during_a_render_cancels_it(qtbot, window):
    seen = []
    window.render.worker.passDone.connect(lambda image, info: seen.append(info))
    big = SMALL.replace("density 40", "density 600").replace("phong_size 90", "phong_size 90 transparent 0.8 index 1.4")
    window.panels["editor"].edit.setPlainText(big)
    first = window.render.generation
    qtbot.waitUntil(lambda: any(i.generation == first for i in seen), timeout=WAIT_MS)
    window.properties.rows["sphere[0].finish.specular"].spin.setValue(0.3)     # a new edit, mid-render
    wait_final(qtbot, window)
    assert window.render.generation == first + 1
    assert not any(i.generation == first and i.final for i in seen)       # the old render stopped
    assert window.render.last_info.generation == first + 1 and window.render.last_info.final


def test_the_render_signals_arrive_in_the_order_sent_and_stop_ends_their_thread(qtbot):
    from rayscope.app.render_worker import RenderWorker
    worker = RenderWorker()
    got = []
    worker.passDone.connect(lambda image, info: got.append(("pass", info)))
    worker.termsDone.connect(lambda generation, terms: got.append(("terms", generation)))
    sent = []
    for k in range(60):          # a pass's image, then the terms of that pass, as the render thread sends them
        worker._send(worker.passDone, None, k)
        worker._send(worker.termsDone, k, None)
        sent += [("pass", k), ("terms", k)]
    qtbot.waitUntil(lambda: len(got) == len(sent), timeout=5000)
    assert got == sent
    worker.stop()                # (never started: only the poster thread to end)
    assert not worker._poster.is_alive()


def test_one_slider_drag_is_one_undo_step(qtbot, window):
    row = window.properties.rows["sphere[0].finish.phong_size"]
    stack = window.document.undo_stack
    count = stack.count()
    row.slider.setSliderDown(True)
    row._pressed()
    for position in (500, 600, 700, 800):
        row.slider.setValue(position)
    row.slider.setSliderDown(False)
    row._released()
    dragged = window.document.text
    qtbot.waitUntil(lambda: window.panels["editor"].text() == dragged, timeout=2000)   # the editor catches up
    assert stack.count() == count + 1
    assert f"phong_size {row.to_value(800):g}" in dragged.replace(".0 ", " ")
    stack.undo()
    assert window.document.text == SMALL and window.panels["editor"].text() == SMALL
    assert row.spin.value() == 90                     # the control follows the undo
    stack.redo()
    assert window.document.text == dragged and window.panels["editor"].text() == dragged


@pytest.mark.parametrize("value", ["phong_size", "transparent"])     # n; kt, which changes only weights
def test_a_drag_on_a_shading_slider_shows_the_render_shaded_from_recorded_rays(qtbot, window, value):
    from rayscope.core.render.renderer import render
    shown = []
    window.render.imageReady.connect(lambda image, info: shown.append((image.copy(), info)))
    full = lambda generation: [(image, info) for image, info in shown
                               if info.generation == generation and (info.step, info.aa, info.fraction) == (1, 1, 1.0)]
    row = window.properties.rows[f"sphere[0].finish.{value}"]
    for position in (200, 250):                            # single moves: traced (the first image comes at once)
        row.slider.setValue(position)
        qtbot.waitUntil(lambda: window.render.done, timeout=WAIT_MS)
    assert shown and not any(info.relight for _, info in shown)
    row.slider.setSliderDown(True)
    for position in (300, 400, 500, 600, 700):
        row.slider.setValue(position)
        generation = window.render.generation
        qtbot.waitUntil(lambda: bool(full(generation)), timeout=WAIT_MS)
    row.slider.setSliderDown(False)
    assert [info.relight for _, info in shown if info.step == 1 and info.aa == 1][-2:] == ["shaded", "shaded"]
    (image, info), = full(generation)
    assert "shaded again" in info.label and info.rays == 0
    assert np.array_equal(image, render(window.document.scene).image)


def test_pressing_a_shading_slider_records_its_rays_before_the_first_move(qtbot, window):
    shown = []
    window.render.imageReady.connect(lambda image, info: shown.append(info))
    relight = window.render.worker.relight
    eta = window.properties.rows["sphere[0].finish.index"]
    eta.slider.setSliderDown(True)                         # eta moves rays: nothing recorded ahead
    eta.slider.setSliderDown(False)
    qtbot.wait(200)
    assert relight._record is None
    row = window.properties.rows["sphere[0].finish.specular"]
    row.slider.setSliderDown(True)
    qtbot.waitUntil(lambda: relight._record is not None, timeout=WAIT_MS)
    row.slider.setValue(row.slider.value() + 40)
    generation = window.render.generation
    qtbot.waitUntil(lambda: any(i.generation == generation and i.step == 1 for i in shown), timeout=WAIT_MS)
    row.slider.setSliderDown(False)
    first = [i for i in shown if i.generation == generation and (i.step, i.aa) == (1, 1)]
    assert first[0].relight == "shaded"                    # the first move, shaded at once


def test_open_and_save_round_trip(qtbot, window, tmp_path):
    source = tmp_path / "in.pov"
    source.write_text(SMALL.replace("density 40", "density 32"))
    assert window.files.open_path(str(source), ask=False)
    assert window.document.scene.camera.density == 32
    assert window.panels["editor"].text() == source.read_text()
    assert not window.document.is_modified()
    assert window.files.recent()[0] == str(source)
    window.properties.select("camera")
    window.properties.rows["camera.screen_size"].spin.setValue(50)
    assert window.document.is_modified() and "*" in window.windowTitle()
    assert window.files.save()
    assert source.read_text() == window.document.text
    assert "screen_size 50 " in source.read_text()
    assert not window.document.is_modified() and "*" not in window.windowTitle()
    png = tmp_path / "out.png"
    wait_final(qtbot, window)
    assert window.files.export_png(str(png))
    from PIL import Image
    assert Image.open(png).size == (32, 32)


def test_clicking_a_sphere_selects_it(qtbot, window):
    window.objects.select_key("camera")
    assert window.objects.current_key() == "camera"
    window.pixel.click(30.5, 20.5)                   # on the sphere (centre x = 10 of 60)
    assert window.objects.current_key() == "sphere[0]"
    assert window.view.outline                         # and it is outlined


def test_layout_is_restored(qtbot, tmp_path):
    w = make_window(qtbot, tmp_path)
    w.docks["editor"].hide()
    w.close()
    again = make_window(qtbot, tmp_path)
    assert again.docks["editor"].isHidden()
    again.close()


def test_unsaved_changes_are_asked_about_on_close(qtbot, window):
    window.close()
    assert window.asked == []                          # nothing changed: no question
    window.show()
    window.properties.rows["sphere[0].radius"].spin.setValue(20)
    window.files.ask = lambda *args: window.asked.append(args[2]) or QMessageBox.Cancel
    assert not window.close()
    assert window.asked == ["Save the changes to small.pov?"] and window.isVisible()
    window.files.ask = lambda *args: QMessageBox.Discard
    assert window.close()


def test_ctrl_z_in_the_editor_undoes_through_the_document(qtbot, window):
    window.panels["editor"].edit.setFocus()
    qtbot.keyClicks(window.panels["editor"].edit, "// hi")
    assert window.document.text.endswith("// hi")
    qtbot.keyClick(window.panels["editor"].edit, Qt.Key_Z, Qt.ControlModifier)
    assert window.document.text == SMALL and window.panels["editor"].text() == SMALL
    qtbot.keyClick(window.panels["editor"].edit, Qt.Key_Z, Qt.ControlModifier | Qt.ShiftModifier)
    assert window.document.text.endswith("// hi")


def test_controls_are_disabled_while_the_text_has_an_error(qtbot, window):
    window.panels["editor"].edit.setPlainText(SMALL.replace("radius", "").replace("35", "-35"))
    assert window.document.error is not None and not window.properties.isEnabled()
    window.panels["editor"].edit.setPlainText(SMALL)
    assert window.properties.isEnabled()


def test_a_scene_that_does_not_read_opens_with_its_error_and_renders_once_fixed(qtbot, tmp_path):
    broken = SMALL.replace("phong_size 90", "phong_size nan")
    w = make_window(qtbot, tmp_path, text=broken)
    assert w.document.scene is None and w.objects.count() == 0
    assert "numbers must be finite" in w.panels["editor"].status.text()
    qtbot.waitUntil(lambda: w.render.is_ready, timeout=WAIT_MS)
    assert w.view.array() is None and "does not read" in w.view.message
    w.panels["editor"].edit.setPlainText(SMALL)
    wait_final(qtbot, w)
    assert w.view.array().shape == (40, 40, 3) and w.objects.count() == 6
    w.close()


def test_dropping_a_scene_file_opens_it(qtbot, window, tmp_path):
    from PySide6.QtCore import QMimeData, QPointF, QUrl
    from PySide6.QtGui import QDropEvent
    path = tmp_path / "dropped.pov"
    path.write_text(SMALL.replace("density 40", "density 24"))
    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(str(path))])
    event = QDropEvent(QPointF(10, 10), Qt.CopyAction, mime, Qt.LeftButton, Qt.NoModifier)
    window.dropEvent(event)
    assert window.document.path == str(path) and window.document.scene.camera.density == 24
    assert "dropped.pov" in window.windowTitle()


def test_the_wheel_does_not_change_a_value_it_passes_over(qtbot, window):
    from PySide6.QtCore import QPoint, QPointF
    from PySide6.QtGui import QWheelEvent
    row = window.properties.rows["sphere[0].finish.diffuse"]
    before = window.document.text
    wheel = QWheelEvent(QPointF(5, 5), QPointF(5, 5), QPoint(0, 0), QPoint(0, 120), Qt.NoButton,
                        Qt.NoModifier, Qt.NoScrollPhase, False)
    QApplication.sendEvent(row.slider, wheel)
    assert window.document.text == before
    row.slider.setFocus()
    QApplication.sendEvent(row.slider, wheel)
    assert window.document.text != before                  # once clicked (focused), it does


def test_a_small_radius_typed_is_kept_to_its_last_digit(qtbot, window):
    """0.001 in a two-decimal field must not become 0 (a radius the reader rejects)."""
    spin = window.properties.rows["sphere[0].radius"].spin
    spin.lineEdit().selectAll()
    qtbot.keyClicks(spin.lineEdit(), "0.001")
    qtbot.keyClick(spin.lineEdit(), Qt.Key_Return)
    assert window.document.error is None and window.properties.isEnabled()
    assert window.document.scene.spheres[0].radius == 0.001
    assert "-20>, 0.001" in window.document.text and spin.text() == "0.001"
    spin.setValue(12.5)
    assert spin.text() == "12.50"                     # the usual two places when they suffice


def test_fields_show_the_model_again_when_the_text_reads_again(qtbot, window):
    row = window.properties.rows["sphere[0].radius"]
    row.show_value(0.0)                               # a field left showing a value the text lost
    window.panels["editor"].edit.setPlainText(SMALL.replace("35", "-35"))
    assert window.document.error is not None
    window.document.undo_stack.undo()                 # back to a scene equal to the last good one
    assert window.document.error is None
    assert row.spin.value() == 35 and row.slider.value() == row.to_position(35)


def test_the_color_dialog_does_not_take_the_swatch_color(qtbot, window):
    import numpy as np
    from PySide6.QtGui import QColor, QImage
    from PySide6.QtWidgets import QColorDialog
    button = window.properties.rows["sphere[0].color.rgb"]
    dialog = QColorDialog(QColor("#00ff00"), button)        # the chooser is the swatch's child
    dialog.setOption(QColorDialog.DontUseNativeDialog)
    qtbot.addWidget(dialog)
    dialog.show()
    image = dialog.grab().toImage().convertToFormat(QImage.Format_RGB888)
    pixels = np.frombuffer(image.constBits(), np.uint8).reshape(image.height(), image.bytesPerLine())
    pixels = pixels[:, :image.width() * 3].reshape(image.height(), image.width(), 3)
    green = np.all(pixels == (0, 255, 0), axis=2).mean()
    assert green < 0.05, f"{green:.0%} of the dialog is the swatch's green"
    assert button.grab().toImage().pixelColor(button.width() // 2, 3) == QColor("#00ff00")


def test_f1_opens_the_help_and_about_names_the_version(qtbot, window):
    import rayscope
    from PySide6.QtWidgets import QDialog, QTextBrowser
    from rayscope.app.help import about_text
    window.activateWindow()
    window.setFocus()
    qtbot.keyClick(window, Qt.Key_F1)
    dialogs = [d for d in window.findChildren(QDialog) if d.isVisible() and d.windowTitle() == "Rayscope Help"]
    assert len(dialogs) == 1
    text = dialogs[0].findChild(QTextBrowser).toPlainText()
    assert "Properties" in text and "presentation mode" in text and "R = 2N(N·L) − L" in text
    dialogs[0].close()
    assert f"Rayscope {rayscope.__version__}" in about_text()
    menus = [a.text() for a in window.menuBar().actions()]
    assert menus[-1] == "&Help"


def test_objects_are_added_duplicated_and_deleted_from_the_list_and_undo(qtbot, window):
    panel = window.panels["objects"]
    window.objects.select_key("sphere[0]")
    panel.add_sphere.trigger()
    assert len(window.document.scene.spheres) == 2 and window.objects.current_key() == "sphere[1]"
    assert window.properties.heading.text() == "Sphere 1"
    panel.duplicate.trigger()
    assert len(window.document.scene.spheres) == 3 and window.objects.current_key() == "sphere[2]"
    panel.add_light.trigger()
    assert len(window.document.scene.lights) == 2 and window.objects.current_key() == "light_source[1]"
    panel.delete.trigger()
    assert len(window.document.scene.lights) == 1
    window.objects.select_key("sphere[0]")
    panel.delete.trigger()
    assert len(window.document.scene.spheres) == 2
    qtbot.waitUntil(lambda: window.panels["editor"].text() == window.document.text, timeout=1000)
    for _ in range(5):
        window.document.undo_stack.undo()
    assert window.document.text == SMALL and window.objects.count() == 6
    window.objects.select_key("camera")
    assert not panel.delete.isEnabled() and not panel.duplicate.isEnabled()
    assert [a.text() for a in window.objects.actions()] == ["+ Sphere", "+ Light", "Duplicate", "Delete"]


def test_a_slider_repaints_only_its_own_row(qtbot, window):
    """Every slider event refreshes the panel from the new scene; the rows whose value did not
    change are left as they are (repainting all of them cost the window its frame rate)."""
    from PySide6.QtCore import QEvent, QObject

    class PaintCount(QObject):
        count = 0

        def eventFilter(self, obj, event):
            if event.type() == QEvent.Paint:
                PaintCount.count += 1
            return False
    moved = window.properties.rows["sphere[0].finish.diffuse"]
    others = [row for path, row in window.properties.rows.items() if hasattr(row, "spin") and row is not moved]
    counter = PaintCount()
    for row in others:
        for widget in (row.spin, row.spin.lineEdit(), row.slider):
            widget.installEventFilter(counter)
    qtbot.wait(50)
    PaintCount.count = 0
    for value in (0.5, 0.6, 0.7):
        moved.slider.setValue(moved.to_position(value))
        qtbot.wait(30)
    assert window.document.scene.spheres[0].finish.kd == 0.7
    assert PaintCount.count == 0
    assert moved.spin.value() == 0.7


def test_the_pass_label_keeps_its_size_and_fits_its_longest_text(qtbot, window):
    from PySide6.QtGui import QFont
    label = window.pass_status.label
    size = label.size()
    label.setText("pass 1/1")
    label.setText(label.longest)
    assert label.size() == size                       # no relayout of the window per pass
    assert label.width() >= label.fontMetrics().horizontalAdvance(label.longest)
    font = QFont(label.font())
    font.setPointSize(font.pointSize() * 2)           # presentation mode's larger font
    label.setFont(font)
    assert label.width() >= label.fontMetrics().horizontalAdvance(label.longest) > size.width()


def test_a_slider_edit_reads_again_only_the_statement_it_changed(qtbot, monkeypatch):
    """A control's edit of a 500-sphere scene: one statement read again (the whole text took 57 ms
    a slider event), the same Parsed as the whole text read; undo reads the whole text."""
    import rayscope.app.document as document_module
    from rayscope.core.scene.examples import SCENES
    from rayscope.core.scene.reader import read_scene
    text = open(os.path.join(SCENES, "cover_500.pov")).read()
    document = Document(text, "cover_500.pov")
    whole_reads = []
    monkeypatch.setattr(document_module, "read_scene", lambda *a: whole_reads.append(1) or read_scene(*a))
    changed = []
    document.sceneChanged.connect(changed.append)
    for value in (0.25, 0.5, 0.75):
        assert document.set_value("sphere[7].finish.diffuse", value, key="drag")
    assert whole_reads == [] and len(changed) == 3
    assert document.parsed == read_scene(document.text)
    assert document.scene.spheres[7].finish.kd == 0.75
    document.undo_stack.undo()
    assert whole_reads == [1] and document.text == text
