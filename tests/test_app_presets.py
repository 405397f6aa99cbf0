"""The window's material presets and A/B compare (issue 35), under pytest-qt offscreen on 40 x 40
images: a preset applied from the Materials menu, the swatches and their cache, Save as preset
read back after a restart, and a held look A beside, over and against the live image B."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PySide6.QtCore import QPoint, QRectF, QSettings, Qt  # noqa: E402
from PySide6.QtWidgets import QDialogButtonBox, QMessageBox  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.swatches import SIZE, Swatches, swatch_file  # noqa: E402
from rayscope.app.widgets.compare_view import DIFFERENCE, SIDE, SPLIT  # noqa: E402
from rayscope.app.window import MainWindow  # noqa: E402
from rayscope.core.explain.board import format_tree  # noqa: E402
from rayscope.core.explain.ray_tree import inspect_pixel  # noqa: E402
from rayscope.core.scene import presets as P  # noqa: E402
from rayscope.core.scene.reader import read_scene  # noqa: E402

# two spheres: sphere 1, small and in front, is the one the presets are applied to
SCENE = """\
// two spheres for the presets' tests
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-100, 125, 150>, rgb <1.0, 1.0, 1.0> }
sphere { <10, 0, -20>, 30
  color { rgb <0.0, 1.0, 0.0> }
  finish { ambient 0.2 diffuse 0.4 specular 0.8 phong_size 90 }
}
sphere { <-14, -8, 10>, 9 color rgb <0.9, 0.5, 0.1> /* as written */ }
"""
WAIT_MS = 300_000      # a first test may compile the kernels


@pytest.fixture(autouse=True)
def own_home(tmp_path, monkeypatch):
    """The user's presets file in the test's own folder (presets.user_path() follows HOME)."""
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    monkeypatch.delenv("XDG_DATA_HOME", raising=False)
    monkeypatch.delenv("APPDATA", raising=False)


def make_window(qtbot, tmp_path, text=SCENE):
    settings = QSettings(str(tmp_path / "settings.ini"), QSettings.IniFormat)
    window = MainWindow(Document(text, "two.pov", ""), settings)
    qtbot.addWidget(window)
    window.files.ask = lambda *args: QMessageBox.Discard
    window.resize(1400, 860)
    window.show()
    return window


def wait_final(qtbot, window):
    qtbot.waitUntil(lambda: window.render.done and window.render.is_ready, timeout=WAIT_MS)
    return window.view.array().copy()


@pytest.fixture
def window(qtbot, tmp_path):
    w = make_window(qtbot, tmp_path)
    wait_final(qtbot, w)
    yield w
    w.close()


def preset_action(window, name):
    window.presets.menu.aboutToShow.emit()          # filled as when it opens
    return next(a for a in window.presets.preset_actions() if a.data() == name)


def untouched_outside(old, new, key):
    """The text outside sphere `key`'s color and finish blocks is as it was, byte for byte."""
    spans = read_scene(old).spans
    (c0, c1), (f0, f1) = sorted([spans[f"{key}.color"], spans[f"{key}.finish"]])
    tail = len(old) - f1
    return new[:c0] == old[:c0] and new[len(new) - tail:] == old[f1:] and old[c1:f0] in new


# -- applying a preset ---------------------------------------------------------------------------

@pytest.mark.parametrize("name", ["glass", "chalk"])
def test_a_preset_from_the_materials_menu_is_one_undo_step_on_the_selected_sphere_alone(window, name):
    window.objects.select_key("sphere[1]")
    old, steps = window.document.text, window.document.undo_stack.count()
    before = read_scene(old).scene
    preset_action(window, name).trigger()
    new = window.document.text
    after = read_scene(new).scene
    preset = P.get(name)
    assert (after.spheres[1].O, after.spheres[1].finish) == (preset.O, preset.finish)
    assert (after.spheres[1].center, after.spheres[1].radius) == (before.spheres[1].center, before.spheres[1].radius)
    assert after.spheres[0] == before.spheres[0] and after.lights == before.lights and after.camera == before.camera
    assert preset.color_text() in new and preset.finish_text() in new
    assert "/* as written */" in new and new.startswith(old[:old.index("sphere { <-14")])
    assert window.document.undo_stack.count() == steps + 1
    window.document.undo_stack.undo()
    assert window.document.text == old                       # exactly the text it was
    window.document.undo_stack.redo()
    assert window.document.text == new and untouched_outside(window.document.text, P.apply(old, 1, name), "sphere[1]")


def test_the_preset_menu_is_in_the_menu_bar_and_on_the_objects_panel(window):
    titles = [a.text() for a in window.menuBar().actions()]
    assert "Ma&terials" in titles
    objects = window.panels["objects"]
    assert objects.preset_button.menu() is window.presets.menu
    context = objects.context_menu().actions()                # the right click's: the list's, then the presets
    assert [a.text() for a in context[:4]] == ["+ Sphere", "+ Light", "Duplicate", "Delete"]
    assert window.presets.menu.menuAction() in context and window.presets.save_action in context
    names = [a.data() for a in window.presets.preset_actions()]
    assert names == P.names()
    window.objects.select_key("camera")                      # not a sphere: nothing to apply to
    assert not any(a.isEnabled() for a in window.presets.preset_actions())
    assert not window.presets.save_action.isEnabled()
    text = window.document.text
    assert window.presets.apply("glass") is False and window.document.text == text


# -- swatches -------------------------------------------------------------------------------------

def test_swatches_are_made_off_the_gui_thread_and_a_second_start_reads_them_from_disk(qtbot, tmp_path):
    folder = str(tmp_path / "cache")
    first = Swatches(folder)
    presets = list(P.shipped())
    assert all(first.icon(p) is None for p in presets)        # asked, not rendered while we wait
    qtbot.waitUntil(lambda: first.pending() == 0, timeout=60_000)
    assert first.rendered == len(presets) and not first.failed
    files = {swatch_file(folder, P.swatch_text(p, density=SIZE)) for p in presets}
    assert len(files) == len(presets) and all(os.path.exists(f) for f in files)
    icon = first.icon(presets[0])
    assert icon is not None and icon.availableSizes()[0].width() == SIZE
    second = Swatches(folder)                                 # a new start
    for p in presets:
        second.ask(p)
    qtbot.waitUntil(lambda: second.pending() == 0, timeout=60_000)
    assert second.rendered == 0 and all(second.icon(p) is not None for p in presets)


def test_the_menu_shows_each_presets_swatch_once_ready(qtbot, window):
    window.presets.menu.aboutToShow.emit()
    qtbot.waitUntil(lambda: window.presets.swatches.pending() == 0, timeout=60_000)
    window.presets.menu.aboutToShow.emit()
    keys = set()
    for action in window.presets.preset_actions():
        image = action.icon().pixmap(SIZE, SIZE).toImage()
        keys.add(bytes(image.constBits()))
    assert len(keys) == len(P.names())                        # each its own, none blank


# -- saving one's own ----------------------------------------------------------------------------

def save_with_dialog(window, name, description="a soft blue"):
    dialog = window.presets.save_dialog()
    dialog.name.setText(name)
    dialog.description.setText(description)
    dialog.buttons.button(QDialogButtonBox.Save).click()
    return dialog


def test_save_as_preset_is_in_the_users_file_and_in_the_menu_after_a_restart(qtbot, tmp_path):
    own = P.user_path()
    assert str(own).startswith(str(tmp_path / "home"))
    own.parent.mkdir(parents=True)
    own.write_text("// mine\n// first\npreset first { color { rgb <1, 0, 0> } }\n")
    before = own.read_text()
    w = make_window(qtbot, tmp_path)
    wait_final(qtbot, w)
    w.objects.select_key("sphere[0]")
    w.document.set_value("sphere[0].finish.diffuse", 0.55)
    w.document.set_value("sphere[0].color.rgb", (0.2, 0.4, 1.0))
    sphere = w.document.scene.spheres[0]
    text = w.document.text
    dialog = save_with_dialog(w, "sky_blue")
    assert not dialog.isVisible() and w.presets.dialog is None
    assert own.read_text().startswith(before)                # added after what was there
    assert w.document.text == text                           # the scene is not touched
    w.close()
    again = make_window(qtbot, tmp_path / "again", SCENE)    # a restart, the same HOME
    wait_final(qtbot, again)
    names = [a.data() for a in again.presets.preset_actions()]
    assert names == P.names() + ["first", "sky_blue"]
    again.objects.select_key("sphere[1]")
    preset_action(again, "sky_blue").trigger()
    got = again.document.scene.spheres[1]
    assert (got.O, got.finish) == (sphere.O, sphere.finish)
    again.close()


@pytest.mark.parametrize("name, line", [
    ("two words", "preset name 'two words' must be one word (letters, digits and _, not starting with a digit)"),
    ("glass", "'glass' is a shipped preset's name: give yours another"),
])
def test_a_bad_name_is_one_line_in_the_dialog_and_nothing_is_written(window, name, line):
    window.objects.select_key("sphere[1]")
    dialog = save_with_dialog(window, name)
    assert dialog.isVisible() and dialog.error.text() == line and "\n" not in dialog.error.text()
    assert not P.user_path().exists()
    dialog.name.setText("mine")
    dialog.buttons.button(QDialogButtonBox.Save).click()
    assert not dialog.isVisible() and "preset mine {" in P.user_path().read_text()


# -- A/B compare ---------------------------------------------------------------------------------

def held(qtbot, window):
    """Hold the look on screen, then make sphere 0 chalk (no highlight, white): B differs from A."""
    a = window.view.array().copy()
    window.hold.hold.trigger()
    assert window.hold.held() and np.array_equal(window.hold.image, a)
    window.objects.select_key("sphere[0]")
    window.presets.apply("chalk")
    b = wait_final(qtbot, window)
    assert not np.array_equal(a, b)
    return a, b


def test_a_held_look_stays_while_a_slider_changes_b(qtbot, window):
    a = window.view.array().copy()
    text = window.document.text
    window.hold.hold.trigger()
    row = window.properties.rows["sphere[0].finish.diffuse"]
    row.slider.setValue(row.to_position(0.95))
    b = wait_final(qtbot, window)
    assert window.document.text == text.replace("diffuse 0.4", "diffuse 0.95")     # nothing of the hold in it
    assert np.array_equal(window.hold.image, a) and not np.array_equal(b, a)
    assert np.array_equal(window.view.compare.held, a)
    assert window.hold.text == text and window.hold.held()
    window.document.undo_stack.undo()                        # an undo is an edit: the hold stays
    wait_final(qtbot, window)
    assert window.hold.held() and np.array_equal(window.hold.image, a)
    window.hold.release.trigger()
    assert not window.hold.held() and window.view.compare is None
    assert window.view.held_rect().isEmpty()


def test_side_by_side_shows_a_beside_b_and_a_click_on_either_is_the_same_pixel(qtbot, window):
    a, b = held(qtbot, window)
    assert window.hold.mode == SIDE
    view = window.view
    left, right = view.held_rect(), view.image_rect()
    beside = left.right() < right.left() or left.bottom() < right.top()      # side by side, or A above B
    assert beside and left.width() > 100 and abs(left.width() - right.width()) < 1
    shot = view.grab().toImage()
    i, j = 26, 20
    for rect, image in ((left, a), (right, b)):              # each image where it is drawn
        x, y = rect.left() + rect.width() * (i + 0.5) / 40, rect.top() + rect.height() * (j + 0.5) / 40
        c = shot.pixelColor(int(x), int(y))
        assert max(abs(c.red() - image[j, i, 0]), abs(c.green() - image[j, i, 1]), abs(c.blue() - image[j, i, 2])) <= 2
    qtbot.mouseClick(view, Qt.LeftButton, pos=view.to_widget(26.5, 20.5).toPoint())
    assert window.pixel.pixel == (26, 20)
    window.pixel.clear()
    at = QPoint(int(left.left() + left.width() * 26.5 / 40), int(left.top() + left.height() * 20.5 / 40))
    qtbot.mouseClick(view, Qt.LeftButton, pos=at)
    assert window.pixel.pixel == (26, 20)


def test_dragging_the_split_line_changes_what_is_shown(qtbot, window):
    a, b = held(qtbot, window)
    window.hold.modes.setCurrentIndex(window.hold.modes.findData(SPLIT))
    assert window.hold.mode == SPLIT and window.hold.mode_actions[SPLIT].isChecked()
    view, text = window.view, window.document.text
    rect = view.image_rect()
    assert view.held_rect() == rect                          # over each other
    x0 = view.compare.line_x(rect)
    assert abs(x0 - rect.center().x()) < 1
    i, j = 28, 20                                            # right of the middle, on sphere 0
    probe = QPoint(int(rect.left() + (i + 0.5) * rect.width() / 40), int(rect.top() + (j + 0.5) * rect.height() / 40))

    def shown():
        c = view.grab().toImage().pixelColor(probe)
        return np.array([c.red(), c.green(), c.blue()])
    assert np.abs(shown() - b[j, i]).max() <= 2              # B right of the line
    y = int(rect.center().y()) + 30
    qtbot.mousePress(view, Qt.LeftButton, pos=QPoint(int(x0), y))
    for x in range(int(x0), int(rect.left() + rect.width() * 0.9), 20):
        qtbot.mouseMove(view, QPoint(x, y))
    qtbot.mouseMove(view, QPoint(int(rect.left() + rect.width() * 0.9), y))
    qtbot.mouseRelease(view, Qt.LeftButton, pos=QPoint(int(rect.left() + rect.width() * 0.9), y))
    assert abs(window.hold.split - 0.9) < 0.02
    assert np.abs(shown() - a[j, i]).max() <= 2              # now A is shown there
    assert window.document.text == text                      # the drag moved the line, not a sphere
    assert window.pixel.pixel is None                        # nor did it click a pixel


def test_the_difference_map_is_where_a_and_b_differ(qtbot, window):
    a, b = held(qtbot, window)
    window.hold.set_mode(DIFFERENCE)
    over = window.view.compare.over
    assert over is not None and over.shape == a.shape
    same = (np.abs(a.astype(int) - b.astype(int)).max(axis=2) == 0)
    assert same.any() and (~same).any()
    assert (over[same] == 0).all() and (over[~same].max(axis=1) > 0).all()


def test_a_clicked_pixel_with_a_hold_has_its_terms_in_a_and_in_b(qtbot, window):
    held_text = window.document.text
    a, b = held(qtbot, window)
    board = window.panels["inspector"]
    assert board.held.isVisible()
    window.pixel.inspect(26, 20)
    expected_a = inspect_pixel(read_scene(held_text).scene, 26, 20)
    assert board.held.tree is not None and board.live.tree is not None
    assert board.held.board_text() == format_tree(expected_a)
    assert board.live.board_text() == format_tree(window.pixel.tree)
    assert board.held.tree.ray.hit.finish.ks == 0.8 and board.live.tree.ray.hit.finish.ks == 0   # A's and chalk's
    assert "A (held)" in board.held.heading.text() and "B (live)" in board.live.heading.text()
    row = window.properties.rows["sphere[0].finish.diffuse"]
    row.slider.setValue(row.to_position(0.3))                # B follows the edit, A stays
    assert board.held.board_text() == format_tree(expected_a)
    assert board.live.board_text() == format_tree(window.pixel.tree) and window.pixel.tree.ray.hit.finish.kd == 0.3
    window.hold.let_go()
    assert not board.held.isVisible() and "B (live)" not in board.live.heading.text()


def test_a_tall_view_stacks_a_above_b_where_that_gives_larger_images():
    import numpy as np
    from rayscope.app.widgets.compare_view import Compare
    compare = Compare(np.zeros((40, 40, 3), np.uint8), SIDE)
    a, b = compare.rects(900, 500, 8, (40, 40))                 # wide: side by side
    assert a.right() < b.left() and a.top() == b.top()
    a, b = compare.rects(420, 900, 8, (40, 40))                 # tall (presentation's narrow image side)
    assert a.bottom() < b.top() and a.left() == b.left()
    assert b.width() > (420 - 16) / 2                           # larger than side by side would give
    region = compare.live_region(QRectF(0, 0, 420, 900), a, b)
    assert region.top() > a.bottom() and not region.intersects(a)   # B's drawings stay off A


def test_a_broken_presets_file_of_ones_own_is_said_once_and_its_good_presets_load(qtbot, tmp_path):
    """The window's Materials menu on a user file with one broken preset: the shipped presets and
    the good one of the file are there, and the mistake reaches the message line once (the menu
    is read again each time it opens), again only when it changes."""
    from rayscope.app.presets_menu import PresetsMenu
    own = P.user_path()
    own.parent.mkdir(parents=True)
    own.write_text("preset broken { finish { ambient -1 } }\n// mine\npreset mine { color { rgb <0, 0, 1> } }\n")
    menu = PresetsMenu(Document(SCENE, "two.pov", ""), Swatches(str(tmp_path / "swatches")))
    said = []
    menu.said.connect(said.append)
    for _ in range(3):
        menu.menu.aboutToShow.emit()
    names = [a.data() for a in menu.preset_actions()]
    assert names == P.names() + ["mine"]
    qtbot.waitUntil(lambda: len(said) > 0, timeout=2000)
    qtbot.wait(50)
    assert said == [f"Your presets file: {own}:1:34: ambient must be >= 0, found -1; its other presets are read"]
    assert any("left out of your presets file" in a.text() for a in menu.menu.actions())
    own.write_text("preset mine { color { rgb <0, 0, 1> } } preset other { colour { } }\n")
    menu.menu.aboutToShow.emit()
    menu.menu.aboutToShow.emit()
    qtbot.waitUntil(lambda: len(said) == 2, timeout=2000)
    qtbot.wait(50)
    assert len(said) == 2 and "unknown preset part 'colour'" in said[1]
