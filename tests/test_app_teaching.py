"""The clicked pixel (inspector and vectors), the term views, presentation mode."""
import json
import os
import subprocess
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PySide6.QtCore import QSettings  # noqa: E402
from PySide6.QtWidgets import QMessageBox  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.widgets.overlay import arrows  # noqa: E402
from rayscope.core.render.kernels.layout import A_LIGHTS  # noqa: E402
from rayscope.core.explain.term_views import FULL, to_8bit, unclamped, view  # noqa: E402
from rayscope.app.window import MainWindow  # noqa: E402
from rayscope.core.explain.board import format_tree  # noqa: E402
from rayscope.core.explain.pixel_tree import RayKind  # noqa: E402
from rayscope.core.explain.ray_tree import inspect_pixel, tree_to_json  # noqa: E402
from rayscope.core.render.renderer import render  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_ambient { rgb <0.2, 0.2, 0.2> }
light_source { <-60, 80, 60>, rgb <1, 1, 1> }
light_source { <60, 20, 40>, rgb <0.5, 0.5, 0.8> }
sphere { <0, 0, 0>, 14  color { rgb <1, 1, 1> }
  finish { ambient 0.1 diffuse 0.3 specular 0.8 phong_size 60 transparent 0.6 index 1.4 reflection 0.2 } }
sphere { <-14, 12, -30>, 10  color { rgb <1, 0.2, 0.2> } }
sphere { <-25, 30, 45>, 3 }
"""
WAIT_MS = 300_000      # the first test may compile the kernels (2.5 to 4 min on a slow 2-core minute)


@pytest.fixture
def window(qtbot, tmp_path):
    settings = QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat)
    w = MainWindow(Document(SCENE, "t.pov"), settings)
    qtbot.addWidget(w)
    w.files.ask = lambda *args: QMessageBox.Discard
    w.show()
    qtbot.waitUntil(lambda: w.render.done and w.render.is_ready, timeout=WAIT_MS)
    yield w
    w.close()


def test_clicking_a_pixel_shows_what_rayscope_inspect_prints(qtbot, window, tmp_path):
    window.pixel.click(20.3, 20.7)                          # pixel (20, 20): the glass sphere
    tree = window.pixel.tree
    assert tree.pixel == (20, 20)
    assert window.objects.current_key() == "sphere[0]"
    path = tmp_path / "t.pov"
    path.write_text(SCENE)
    out = subprocess.run([sys.executable, "-m", "rayscope", "inspect", str(path), "20", "20", "--json"],
                         cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    assert json.loads(tree_to_json(tree)) == json.loads(out.stdout)
    assert window.panels["inspector"].board_text() == format_tree(tree)
    assert "8-bit" in window.panels["inspector"].heading.text()
    assert window.view.overlay is not None


def project(E, X):
    """The canvas point of X seen from E, in pixels of the 40 x 40, 60-wide canvas (by hand)."""
    t = E[2] / (E[2] - X[2])
    x, y = E[0] + t * (X[0] - E[0]), E[1] + t * (X[1] - E[1])
    return np.array([(x + 30) / 60 * 40, (30 - y) / 60 * 40])


def test_each_arrow_starts_at_q_and_points_along_its_projected_vector(window):
    scene = window.document.scene
    tree = inspect_pixel(scene, 22, 15)
    hit = tree.ray.hit
    E = np.array(scene.camera.location)
    Q = np.array(hit.Q)
    drawn = {name: (np.array(a), np.array(b)) for name, a, b in arrows(scene, tree)}
    vectors = {"N": hit.N, "V": hit.V}
    for light in tree.ray.lights:
        vectors[f"L{light.light}"] = light.L
        if light.NdotL > 0:
            vectors[f"R{light.light}"] = light.R
    assert set(drawn) == set(vectors) and {"N", "V", "L0", "R0"} <= set(drawn)
    for name, v in vectors.items():
        a, b = drawn[name]
        assert np.allclose(a, project(E, Q), atol=1e-9)
        along = project(E, Q + 1e-4 * np.array(v)) - project(E, Q)        # the vector's projection
        if np.linalg.norm(along) < 1e-9:                                  # V is seen end-on
            assert np.linalg.norm(b - a) < 1e-6
            continue
        u, w = (b - a) / np.linalg.norm(b - a), along / np.linalg.norm(along)
        assert np.dot(u, w) > 0.999, name


def test_a_slider_move_updates_the_inspector(qtbot, window):
    window.pixel.inspect(18, 17)
    before = window.panels["inspector"].board_text()
    n_before = window.pixel.tree.ray.hit.finish.n
    window.properties.select("sphere[0]")
    window.properties.rows["sphere[0].finish.phong_size"].spin.setValue(5)
    after = window.pixel.tree
    assert n_before == 60 and after.ray.hit.finish.n == 5
    assert after == inspect_pixel(window.document.scene, 18, 17)
    assert window.panels["inspector"].board_text() != before
    assert "^5.000" in window.panels["inspector"].board_text()


def test_term_views_sum_to_the_full_image(qtbot, window):
    with qtbot.waitSignal(window.render.termsReady, timeout=WAIT_MS):
        window.display.views.setCurrentText("diffuse term")
    terms = window.display.terms
    scene = window.document.scene
    assert terms.shape == (40, 40, A_LIGHTS + 2, 3)
    assert np.array_equal(to_8bit(unclamped(terms)), render(scene).image) or \
        np.mean(to_8bit(unclamped(terms)) != render(scene).image) < 0.01        # float32 terms
    for i, j in [(20, 20), (5, 5), (24, 14), (14, 10)]:
        expected = inspect_pixel(scene, i, j).unclamped
        assert np.allclose(unclamped(terms)[j, i], expected, atol=1e-5)
    assert np.array_equal(window.view.array(), view(terms, "diffuse term"))
    said = "one sample per pixel: the terms are not antialiased"
    assert (said in [text for _, text in window.view.legend]) == (window.render.aa() != 1)   # the image's are
    window.display.views.setCurrentText("shadow mask")
    mask = window.view.array()
    assert mask.max() == 255 and mask[0, 0].sum() == 0            # lit by both somewhere; a miss is black
    window.display.views.setCurrentText(FULL)
    assert window.view.array() is window.render.last_image


def _fonts(window):
    """The type sizes a layout sets: the window's, its board's, its menus' (windows of their own)."""
    from PySide6.QtWidgets import QMenu
    return (window.font().pointSize(), window.panels["inspector"].text.font().pointSize(),
            sorted({m.font().pointSize() for m in window.findChildren(QMenu)}))


def test_presentation_mode_enlarges_the_type_and_never_shrinks_the_image(qtbot, window):
    screen = window.screen().availableGeometry()
    window.setGeometry(screen)                     # normal mode, as large as the screen
    window.pixel.inspect(20, 20)                   # a clicked pixel: its panels are on screen
    qtbot.wait(100)
    fonts, image = _fonts(window), window.view.image_rect().height()
    widths = {d.objectName(): d.width() for d in (window.docks["properties"], window.docks["editor"])}
    for _ in range(2):                             # back and forth
        window.presentation.setChecked(True)
        qtbot.wait(100)
        big = _fonts(window)
        assert big[0] > fonts[0] and big[1] > fonts[1] and big[2] == [big[0]]
        assert window.docks["editor"].isHidden() and window.docks["objects"].isHidden()
        assert window.statusBar().isHidden() and window.menuBar().isHidden()
        assert not window.docks["board"].isHidden() and not window.docks["properties"].isHidden()
        assert window.view.image_rect().height() >= image
        window.presentation.setChecked(False)
        window.setGeometry(screen)                 # (the offscreen platform does not give it back itself)
        qtbot.wait(100)
        assert _fonts(window) == fonts and not window.docks["editor"].isHidden()
        assert {d.objectName(): d.width() for d in (window.docks["properties"], window.docks["editor"])} == widths
        assert window.view.image_rect().height() == image


def test_presentation_from_the_start_places_the_sliders_and_the_board(qtbot, tmp_path):
    w = MainWindow(Document(SCENE, "t.pov"), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(w)
    w.presentation.setChecked(True)                       # as `rayscope --presentation` does, before show
    w.show()
    qtbot.wait(50)
    assert w.isFullScreen() and w.docks["editor"].isHidden() and w.docks["objects"].isHidden()
    assert w.docks["board"].isHidden() and not w.docks["properties"].isHidden()      # no pixel yet: no board
    w.close()


def test_quitting_in_presentation_mode_keeps_the_normal_layout_for_the_next_start(qtbot, tmp_path):
    settings = QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat)
    first = MainWindow(Document(SCENE, "t.pov"), settings)
    qtbot.addWidget(first)
    first.show()
    qtbot.wait(50)
    first.docks["lobe"].hide()                            # the user's own arrangement
    first.presentation.setChecked(True)
    qtbot.wait(50)
    first.close()
    settings.sync()
    again = MainWindow(Document(SCENE, "t.pov"), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(again)
    again.show()
    qtbot.wait(50)
    assert not again.isFullScreen() and not again.presentation.isChecked()
    assert not again.docks["editor"].isHidden() and not again.docks["objects"].isHidden()
    assert again.docks["lobe"].isHidden() and not again.statusBar().isHidden()
    again.close()


def test_a_panel_is_made_from_the_models_alone(qtbot):
    """No window: the document, the inspected pixel and the render control are all a panel needs."""
    from rayscope.app.image_display import ImageDisplay
    from rayscope.app.inspected import InspectedPixel
    from rayscope.app.lesson_runner import LessonRunner
    from rayscope.app.panels import PANELS, Models
    from rayscope.app.render_control import RenderControl
    from rayscope.app.widgets.image_view import ImageView
    document = Document(SCENE, "t.pov")
    render = RenderControl(document)
    pixel = InspectedPixel(document, render)
    models = Models(document, pixel, render, ImageDisplay(ImageView(), document, render),
                    LessonRunner(document, lambda: True))
    panels = {p.name: p.make(models) for p in PANELS}
    board = panels["inspector"]
    qtbot.addWidget(board)
    tree = pixel.inspect(20, 20)
    assert board.board_text() == format_tree(tree)
    assert panels["side"].geometry is not None and panels["algorithm"].steps
    document.set_value("sphere[0].finish.phong_size", 7.0)        # every panel follows the edit
    render.is_ready = True                                        # (the pixel follows once the renderer is)
    document.set_value("sphere[0].finish.phong_size", 5.0)
    assert pixel.tree.ray.hit.finish.n == 5.0
    assert "^5.000" in board.board_text()


def _pixels(widget):
    from PySide6.QtGui import QImage
    image = widget.grab().toImage().convertToFormat(QImage.Format_RGB888)
    raw = np.frombuffer(image.constBits(), np.uint8).reshape(image.height(), image.bytesPerLine())
    return raw[:, :image.width() * 3].reshape(image.height(), image.width(), 3).astype(int)


def _near(pixels, color, tolerance=40):
    return np.abs(pixels - np.array(color)).sum(axis=2) < tolerance


BORDER = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_source { <-60, 80, 60>, rgb <1, 1, 1> }
sphere { <30, 0, 0>, 20  finish { diffuse 0.6 } }
"""


def test_the_vectors_at_the_image_border_are_drawn_past_it_and_their_labels_inside_the_view(qtbot, tmp_path):
    from rayscope.app.widgets.overlay import COLORS
    w = MainWindow(Document(BORDER, "b.pov"), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(w)
    w.show()
    for name, dock in w.docks.items():          # the right column goes: the image has room to spare
        if name not in ("objects", "properties"):
            dock.hide()
    w.resize(1400, 700)                         # the image is as tall as the view: margins left and right
    qtbot.waitUntil(lambda: w.render.done and w.render.is_ready, timeout=WAIT_MS)
    assert w.view.width() > w.view.image_rect().width() + 100
    w.pixel.inspect(39, 20, clicked=False)     # the right column: R points out of the image
    pixels = _pixels(w.view)
    right = int(w.view.image_rect().right()) + 2
    r = COLORS["R"]
    assert _near(pixels[:, right:], (r.red(), r.green(), r.blue())).sum() > 20
    w.close()


SHADOW = """\
camera { location <0, 0, 80>  screen_size 60  density 40 }
light_source { <0, 100, 30>, rgb <1, 1, 1> }
sphere { <0, -8, 0>, 14  finish { diffuse 0.6 } }
sphere { <0, 22, 10>, 5  color { rgb <0.3, 0.3, 1> } }
"""


def test_a_blocked_shadow_ray_is_drawn_red_to_its_blocker(qtbot, tmp_path):
    from rayscope.app.widgets.overlay import COLORS
    from rayscope.core.scene.reader import read_scene
    scene = read_scene(SHADOW).scene
    tree = None
    for j in range(40):                         # the big sphere's top, in the small one's shadow
        t = inspect_pixel(scene, 20, j)
        if t.ray.hit and t.ray.lights[0].blocked_by == 1:
            tree = t
            break
    assert tree is not None
    light = next(lt for lt in tree.ray.lights if lt.blocked_by is not None)
    sphere = scene.spheres[light.blocked_by]
    X = np.array(light.blocked_at)
    assert abs(np.linalg.norm(X - np.array(sphere.center)) - sphere.radius) < 1e-9
    assert np.dot(X - np.array(light.shadow_origin), light.L) > 0       # ahead, toward the light
    w = MainWindow(Document(SHADOW, "s.pov"), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(lambda: w.render.done and w.render.is_ready, timeout=WAIT_MS)
    red = COLORS["blocked"]
    assert _near(_pixels(w.view), (red.red(), red.green(), red.blue())).sum() == 0
    w.pixel.inspect(*tree.pixel)
    assert _near(_pixels(w.view), (red.red(), red.green(), red.blue())).sum() > 30
    w.close()


def test_the_antialiasing_choice_sets_the_last_pass_and_the_inspected_samples(qtbot, window):
    window.pixel.inspect(20, 20)
    window.aa.combo.setCurrentText("off")
    qtbot.waitUntil(lambda: window.render.done, timeout=WAIT_MS)
    assert window.render.last_info.aa == 1 and window.pixel.tree.aa == 1
    window.aa.combo.setCurrentText("4×4")
    qtbot.waitUntil(lambda: window.render.done, timeout=WAIT_MS)
    assert window.render.last_info.aa == 4
    tree = window.pixel.tree
    assert tree.aa == 4 and len(tree.samples) == 16
    assert list(window.view.array()[20, 20]) == list(tree.rgb8)      # the board's color is the pixel's
    window.aa.combo.setCurrentText("auto")


def test_the_pixel_grid_shows_slide_25(qtbot, window):
    from rayscope.app.widgets.canvas_grid import grid_step
    from rayscope.core.explain.projection import canvas_point
    camera = window.document.scene.camera
    assert canvas_point(camera, 0, 0) == (-30 + 0.75, 30 - 0.75, 0.0)           # Δw = 60 / 40 = 1.5
    assert canvas_point(camera, 39, 39) == (30 - 0.75, -30 + 0.75, 0.0)
    assert grid_step(40, 800) == 1 and grid_step(300, 600) == 5 and grid_step(2000, 600) == 20
    before = _pixels(window.view)
    window.marks.grid.setChecked(True)
    window.pixel.inspect(3, 4)
    assert window.view.grid.pixel == (3, 4)
    after = _pixels(window.view)
    assert (np.abs(after - before).sum(axis=2) > 0).mean() > 0.02             # lines and labels drawn
    window.marks.grid.setChecked(False)
    assert window.view.grid is None


def test_pin_q_keeps_the_surface_point_while_the_eye_moves(qtbot, window):
    d = window.document
    window.pixel.inspect(22, 18)                          # on the glass sphere
    Q = np.array(window.pixel.tree.ray.hit.Q)
    window.pin.setChecked(True)
    d.set_value("camera.location[0]", 12.0)              # the eye moves right
    tree = window.pixel.tree
    assert tree.pixel != (22, 18)
    assert tree.ray.hit.sphere == 0
    assert np.linalg.norm(np.array(tree.ray.hit.Q) - Q) < 2.0     # within a pixel's footprint
    window.pin.setChecked(False)
    d.set_value("camera.location[0]", 0.0)               # unpinned: the same pixel again
    assert window.pixel.tree.pixel == tree.pixel


def test_a_new_density_keeps_the_clicked_point(qtbot, window):
    from rayscope.core.explain.projection import canvas_point, pixel_now
    window.pixel.inspect(10, 30)
    before = window.document.scene.camera
    window.document.set_value("camera.density", 80)
    after = window.document.scene.camera
    assert window.pixel.tree.pixel == (21, 61) == pixel_now(before, after, (10, 30))  # holds the centre
    P0, P1 = np.array(canvas_point(before, 10, 30)), np.array(canvas_point(after, 21, 61))
    assert np.linalg.norm(P0 - P1) <= 60 / 80                     # the same canvas point
    window.document.set_value("camera.density", 20)
    assert window.pixel.tree.pixel == (5, 15)


FAR = """\
camera { location <0, 0, 4000>  screen_size 1.2  density 24 }
light_source { <3000, 3000, 4000>, rgb <1, 1, 1> }
sphere { <0.1, -0.05, -100>, 0.3  color { rgb <1, 0.6, 0.2> }  finish { diffuse 0.8 } }
"""


def test_the_method_menu_rerenders_and_the_difference_view_maps_its_error(qtbot, tmp_path):
    from rayscope.core.explain.difference import LEVELS
    w = MainWindow(Document(FAR, "far.pov"), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(lambda: w.render.done and w.render.is_ready, timeout=WAIT_MS)
    w.aa.combo.setCurrentText("off")
    qtbot.waitUntil(lambda: w.render.done, timeout=WAIT_MS)
    robust = w.view.array().copy()
    w.display.views.setCurrentText("difference")
    qtbot.waitUntil(lambda: "against float64 robust" in w.messages.text, timeout=WAIT_MS)
    assert not w.view.array().any() and " 0 of 576 pixels" in w.messages.text
    w.methods.actions["naive"].trigger()
    w.methods.actions["float32"].trigger()
    assert w.render.method == ("naive", "float32")
    qtbot.waitUntil(lambda: "textbook float32 against" in w.messages.text, timeout=WAIT_MS)
    n = int(w.messages.text.split(": ")[1].split(" of ")[0])
    assert n > 0.05 * 576
    colors = {tuple(c) for c in w.view.array().reshape(-1, 3)}
    assert colors <= {color for _, _, color, _ in LEVELS} and len(colors) > 1
    w.display.views.setCurrentText("full image")
    qtbot.waitUntil(lambda: w.render.done, timeout=WAIT_MS)
    assert not np.array_equal(w.view.array(), robust)
    assert "textbook float32" in w.pass_status.label.text()
    w.pixel.inspect(12, 12)
    assert w.pixel.tree.method == "naive" and w.pixel.tree.precision == "float32"
    w.close()


def test_the_speed_and_accuracy_dock_measures_this_scene_only_while_shown(qtbot, window):
    from rayscope.app.widgets import tradeoff as T
    chart = window.panels["speed"]
    qtbot.wait(2 * T.SETTLE_MS)
    assert chart.rows is None and chart.job is None and not chart.shown()   # hidden behind the inspector tab
    window.docks["speed"].show()
    window.docks["speed"].raise_()
    qtbot.waitUntil(lambda: chart.rows is not None, timeout=WAIT_MS)
    assert {r["group"] for r in chart.rows} == set(T.COLORS)
    assert chart.current() == "float64 robust" and any(r["method"] == "float64 robust" for r in chart.rows)
    assert all(r["ms"] > 0 and r["rmse"] >= 0 for r in chart.rows)
    assert len(chart.figure.axes) == 2
    from rayscope.app.widgets.labels import overlaps
    boxes = [box for _, box in chart.named]                         # each point named, no name over another
    assert {"robust float64", "textbook float32"} <= {name for name, _ in chart.named}
    assert not any(overlaps(a, b) for k, a in enumerate(boxes) for b in boxes[k + 1:])
    window.document.set_value("sphere[0].radius", 12.0)
    assert chart.note.text().startswith("Stale")
    qtbot.waitUntil(lambda: not chart._stale(), timeout=WAIT_MS)
    assert "measured" in chart.note.text()


def test_the_scanline_profile_and_the_phong_lobe_plot_the_clicked_pixel(qtbot, window):
    from rayscope.core.explain.constructions import LUMA, lobe, profile
    window.pixel.inspect(20, 20)
    assert window.panels["profile"].curves is None               # not on screen: nothing drawn
    window.docks["profile"].raise_()
    qtbot.waitUntil(lambda: window.panels["profile"].curves is not None, timeout=WAIT_MS)
    assert window.render.want_terms                             # the profile asked for the terms
    curves, terms = window.panels["profile"].curves, window.display.terms
    stacked = sum(curves.values())
    assert np.allclose(stacked, unclamped(terms)[20] @ LUMA, atol=1e-5)    # the terms add up to the pixel
    window.docks["lobe"].raise_()
    qtbot.waitUntil(lambda: window.panels["lobe"].marks is not None, timeout=5000)
    tree = window.pixel.tree
    n = tree.ray.hit.finish.n
    (k, alpha), = [m for m in window.panels["lobe"].marks if m[0] == 0]
    RdotV = tree.ray.lights[0].RdotV
    assert lobe(n, alpha) == pytest.approx(max(RdotV, 0) ** n, rel=1e-9)
    assert profile(terms, 3)["ambient"].shape == (40,)


def test_whole_tree_draws_the_vectors_at_every_hit_labelled_by_depth(qtbot, window):
    from rayscope.app.widgets.overlay import hit_rays
    scene = window.document.scene
    window.pixel.inspect(20, 20)                   # the glass sphere: refracted and mirror hits follow
    tree = window.pixel.tree
    first = arrows(scene, tree)
    assert {name for name, _, _ in first} >= {"N", "V"}
    window.marks.whole.setChecked(True)
    assert window.view.overlay.whole
    every = arrows(scene, tree, whole=True)
    depths = {int(name.split("·")[1]) for name, _, _ in every}
    assert len(hit_rays(tree.ray, True)) > 1 and depths >= {1, 2}
    assert sum(1 for name, _, _ in every if name.startswith("N·")) == \
        sum(1 for ray in hit_rays(tree.ray, True) if to_pixel_ok(scene, ray.hit.Q))
    window.marks.whole.setChecked(False)


def to_pixel_ok(scene, Q):
    from rayscope.core.explain.projection import to_pixel
    return to_pixel(scene.camera, Q) is not None


def test_the_derivation_of_r_is_drawn_from_the_trees_numbers(window):
    from rayscope.core.explain.constructions import construction
    tree = inspect_pixel(window.document.scene, 22, 15)
    c = construction(tree)
    light = tree.ray.lights[0]
    N, L = np.array(tree.ray.hit.N), np.array(light.L)
    assert c["N'"] == pytest.approx((0.0, np.dot(N, L)))                      # N' = N (N·L)
    S = np.array(c["N'"]) - np.array(c["L"])                                   # S = N' - L
    assert np.array(c["R"]) == pytest.approx(np.array(c["N'"]) + S, abs=1e-12)   # R = N' + S
    assert c["R3"] == light.R and c["theta"] == pytest.approx(np.degrees(np.arccos(np.dot(N, L))))
    assert np.cos(np.radians(c["alpha"])) == pytest.approx(light.RdotV)
    window.pixel.inspect(22, 15)
    assert window.panels["derivation"].c is not None
    assert construction(inspect_pixel(window.document.scene, 0, 0)) is None    # a miss: nothing to derive


def test_the_inspector_is_a_tree_of_rays_and_terms_that_wraps(qtbot, window):
    from PySide6.QtCore import Qt
    window.pixel.inspect(20, 20)
    inspector = window.panels["inspector"]
    assert inspector.board_text() == format_tree(window.pixel.tree)         # the board, line for line
    rays, terms = [], []

    def walk(item):
        raw = item.data(0, Qt.UserRole)
        if " ray, depth " in raw:
            rays.append(item)
        if raw.startswith(("ambient =", "diffuse = kd", "specular = ks")):
            terms.append(item)
        for k in range(item.childCount()):
            walk(item.child(k))
    for k in range(inspector.text.topLevelItemCount()):
        walk(inspector.text.topLevelItem(k))
    assert len(rays) >= 2 and all(r.childCount() > 0 for r in rays)          # each ray collapsible
    assert terms and all(not t.icon(0).isNull() for t in terms)               # each term with its swatch
    width = inspector.text.viewport().width()
    longest = max(inspector.text.fontMetrics().horizontalAdvance(line)
                  for r in rays for line in r.text(0).splitlines())
    assert longest < width                                                    # wrapped: no line wider than the panel
    rays[0].setExpanded(False)
    window.pixel.inspect(20, 20)                                              # a slider's follow-up keeps it
    assert not inspector.text.topLevelItem(1).isExpanded()


def test_the_algorithm_steps_through_the_clicked_pixels_computation(qtbot, window):
    from rayscope.app.widgets.algorithm import StepOverlay
    from rayscope.core.explain.constructions import CODE, steps
    from rayscope.core.explain.projection import canvas_point
    scene = window.document.scene
    tree = inspect_pixel(scene, 20, 20)
    walk = steps(scene, tree)
    assert [line for line, _, _ in walk][:4] == [0, 1, 2, 3]             # P, the ray, Q, N in the slides' order
    assert walk[-1][0] == len(CODE) - 1 and str(tuple(tree.rgb8)) in walk[-1][1]
    assert f"{canvas_point(scene.camera, 20, 20)[0]:.3f}" in walk[0][1]
    assert sum(1 for line, _, _ in walk if line == 4) == len(scene.lights)   # one visibility step per light
    window.docks["algorithm"].raise_()
    qtbot.waitUntil(window.marks.stepping, timeout=2000)            # the tab on screen, as a user clicks it
    window.pixel.inspect(20, 20)
    algorithm = window.panels["algorithm"]
    qtbot.waitUntil(lambda: isinstance(window.view.overlay, StepOverlay), timeout=2000)
    assert algorithm.step == 0 and not algorithm.previous.isEnabled()
    for _ in range(3):
        algorithm.next.click()
    assert algorithm.step == 3 and window.view.overlay.names == {"N"}       # only N is drawn at that step
    assert window.panels["side"].highlight == {"N"}                           # and stands out in the side view
    assert algorithm.code.item(3).background().color().name() == "#ffe678"  # its line highlighted
    window.document.set_value("sphere[0].finish.diffuse", 0.5)            # an edit keeps the step
    assert algorithm.step == 3
    window.docks["inspector"].raise_()
    qtbot.waitUntil(lambda: not isinstance(window.view.overlay, StepOverlay), timeout=2000)
