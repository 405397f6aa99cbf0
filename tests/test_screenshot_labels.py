"""Every label drawn over the image and in the pixel's views (side view, derivation), as
`rayscope --screenshot --labels` reports them: none over another, none across its view's edge, for
pixels anywhere in the image (its four edges too), blocked and reaching shadow rays, refraction,
total internal reflection and mirrors, the whole tree, in both layouts."""
import json
import os
import re
import subprocess
import sys

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6.QtCore import QSettings  # noqa: E402
from PySide6.QtWidgets import QApplication, QMessageBox  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.main import drawn_labels  # noqa: E402
from rayscope.app.window import DEFAULT_SIZE, MainWindow  # noqa: E402
from rayscope.core.explain.pixel_tree import RayKind  # noqa: E402
from rayscope.core.scene.examples import scene_path  # noqa: E402
from rayscope.core.scene.reader import read_text  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DENSITY = 60               # small images: the labels are what is tested
WAIT_MS = 300_000
TOLERANCE = 0.5            # px: antialiased boxes may touch


def small(name):
    return re.sub(r"density\s+\d+", f"density {DENSITY}", read_text(scene_path(name)))


def find(window, wanted, rows=range(0, DENSITY, 3)):
    """The first pixel (scanning rows, then columns, every third) whose ray tree is `wanted`."""
    from rayscope.core.explain.ray_tree import inspect_pixel
    scene = window.document.scene
    return next((i, j) for j in rows for i in range(0, DENSITY, 3) if wanted(inspect_pixel(scene, i, j)))


def blocked(tree):
    return tree.ray.hit is not None and any(lt.blocked_by is not None for lt in tree.ray.lights)


def lit(tree):
    return tree.ray.hit is not None and any(lt.reaches for lt in tree.ray.lights)


def overlap(a, b):
    return (a[0] < b[0] + b[2] - TOLERANCE and b[0] < a[0] + a[2] - TOLERANCE
            and a[1] < b[1] + b[3] - TOLERANCE and b[1] < a[1] + a[3] - TOLERANCE)


def inside(box, rect):
    return (box[0] >= rect[0] - TOLERANCE and box[1] >= rect[1] - TOLERANCE
            and box[0] + box[2] <= rect[0] + rect[2] + TOLERANCE and box[1] + box[3] <= rect[1] + rect[3] + TOLERANCE)


def problems(report):
    """What breaks the rule in a --labels report: labels over each other or across their view's edge."""
    out = []
    for view in report["views"]:
        labels = view["labels"]
        for k, a in enumerate(labels):
            if not inside(a["box"], view["rect"]):
                out.append(f"{view['name']}: {a['text']!r} {a['box']} crosses {view['rect']}")
            out += [f"{view['name']}: {a['text']!r} over {b['text']!r}" for b in labels[k + 1:] if overlap(a["box"], b["box"])]
    return out


def texts(report, name):
    view = next((v for v in report["views"] if v["name"] == name), None)
    return [label["text"] for label in view["labels"]] if view else None


@pytest.fixture
def open_scene(qtbot, tmp_path):
    windows = []

    def open_(name, size=DEFAULT_SIZE):
        w = MainWindow(Document(small(name), f"{name}.pov"), QSettings(str(tmp_path / f"{name}.ini"), QSettings.IniFormat))
        qtbot.addWidget(w)
        w.files.ask = lambda *args: QMessageBox.Discard
        w.show()
        w.resize(*size)                    # a screenshot's size (the test's offscreen screen is smaller)
        qtbot.waitUntil(lambda: w.render.done and w.render.is_ready, timeout=WAIT_MS)
        windows.append(w)
        return w
    yield open_
    for w in windows:
        w.close()


def shoot(qtbot, window, i, j, view="inspector", whole=False):
    window.marks.whole.setChecked(whole)
    window.pixel.inspect(i, j)
    window.raise_panel(view)
    qtbot.wait(50)
    QApplication.processEvents()
    window.grab()                           # paints every view, as the screenshot does
    return drawn_labels(window)


EDGES = [(0, 30), (DENSITY - 1, 30), (30, 0), (30, DENSITY - 1), (0, 0), (DENSITY - 1, DENSITY - 1)]


@pytest.mark.parametrize("presentation, size", [(False, DEFAULT_SIZE), (True, DEFAULT_SIZE), (False, (1280, 800)),
                                                (False, (800, 800))])
def test_the_lecture_at_the_images_edges_and_corners(qtbot, open_scene, presentation, size):
    window = open_scene("lecture", size)
    window.presentation.setChecked(presentation)
    qtbot.wait(200)
    for (i, j) in EDGES:
        for view in ("inspector", "side", "derivation"):
            report = shoot(qtbot, window, i, j, view)
            assert problems(report) == [], (i, j, view)
            assert texts(report, "image"), (i, j, view)          # something labelled over the image
    report = shoot(qtbot, window, DENSITY - 1, 30, "side")       # a hit at the right edge: N, V and L named
    names = texts(report, "image")
    assert {"N", "V", "L0"} <= set(names) or any("points out of the view" in t for t in names)


def test_shadows_blocked_and_reaching_with_the_side_view_and_the_derivation(qtbot, open_scene):
    window = open_scene("shadows")
    report = shoot(qtbot, window, *find(window, blocked), "side")
    assert problems(report) == []
    assert any(t.startswith("light 0 blocked by sphere") for t in texts(report, "image"))
    side = texts(report, "side")
    assert any(t.startswith("t0 = ") for t in side) and any(t.startswith("t1 = ") for t in side)
    assert any(t.startswith("sphere 1") for t in side)                 # the blocker, cut or not by the plane
    report = shoot(qtbot, window, *find(window, lit), "derivation")
    assert problems(report) == []
    derivation = texts(report, "derivation")
    assert derivation.count("θ") == 2 and derivation.count("α") == 1 and {"N", "L", "R", "N'"} <= set(derivation)


def test_several_lights_whole_tree_and_the_algorithms_shadow_step(qtbot, open_scene):
    window = open_scene("lights")
    for (i, j) in [(30, 30)] + EDGES[:4]:
        for view, whole in (("inspector", True), ("side", False), ("derivation", False)):
            assert problems(shoot(qtbot, window, i, j, view, whole)) == [], (i, j, view)


def tir(tree):
    return any(ray.kind is RayKind.TOTAL_INTERNAL_REFLECTION for ray in tree.ray.walk())


def two_hits(tree):
    return sum(1 for ray in tree.ray.walk() if ray.hit is not None) >= 2


@pytest.mark.parametrize("name, wanted", [("refraction", two_hits), ("total_internal_reflection", tir),
                                          ("mirror", two_hits)])
def test_secondary_rays_in_the_whole_tree_mark_each_hit(qtbot, open_scene, name, wanted):
    window = open_scene(name)
    pixel = find(window, wanted, rows=range(DENSITY // 2, DENSITY, 3))
    report = shoot(qtbot, window, *pixel, "side", whole=True)
    assert problems(report) == []
    image = texts(report, "image")
    assert "Q1" in image and "Q2" in image
    assert problems(shoot(qtbot, window, *pixel, "derivation", whole=True)) == []
    if name == "total_internal_reflection":
        assert "totally reflected ray (total internal reflection)" in image
        assert "refracted ray" not in image


def test_the_pixel_grid_at_the_corner_pixels(qtbot, open_scene):
    window = open_scene("lecture_40")
    window.marks.grid.setChecked(True)
    for pixel in ((0, 0), (DENSITY - 1, DENSITY - 1), (DENSITY - 1, 0), (0, DENSITY - 1)):
        report = shoot(qtbot, window, *pixel)
        assert problems(report) == [], pixel
        image = texts(report, "image")
        assert any(t.endswith("corner of pixel (0, 0)") for t in image)
        assert any(t.startswith(f"P({pixel[0]}, {pixel[1]})") for t in image)
        assert "miss: the background" in image or "N" in image
    window.marks.grid.setChecked(False)


def test_the_screenshot_command_writes_the_labels_it_drew(tmp_path):
    scene = tmp_path / "shadows.pov"
    scene.write_text(small("shadows"))
    png, labels = tmp_path / "s.png", tmp_path / "s.json"
    out = subprocess.run([sys.executable, "-m", "rayscope", str(scene), "--screenshot", str(png), "--inspect", "30", "27",
                          "--view", "side", "--whole-tree", "--labels", str(labels)],
                         cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr
    report = json.loads(labels.read_text())
    assert {v["name"] for v in report["views"]} >= {"image", "side"}
    for view in report["views"]:
        assert len(view["rect"]) == 4 and all(len(label["box"]) == 4 for label in view["labels"])
    assert problems(report) == []
    assert "Q1" in texts(report, "image")                      # --whole-tree is the toolbar's Whole tree
    from PIL import Image
    width, height = Image.open(png).size
    for view in report["views"]:                                # in the screenshot's pixels
        x, y, w, h = view["rect"]
        assert 0 <= x and 0 <= y and x + w <= width and y + h <= height


def test_light_k_alone_labels_only_light_ks_vectors(qtbot, open_scene):
    from rayscope.app.widgets.overlay import Overlay
    window = open_scene("lights")
    pixel = find(window, lambda t: t.ray.hit is not None and sum(lt.reaches for lt in t.ray.lights) >= 2)
    every = shoot(qtbot, window, *pixel)
    assert {"L0", "L1"} <= set(texts(every, "image"))
    window.view.overlay = Overlay(window.document.scene, window.pixel.tree, light=1)   # what "light 1 alone" shows
    window.grab()
    drawn = {text for text, _ in window.view.drawn_labels}
    assert "L1" in drawn and not {"L0", "R0", "L2", "R2"} & drawn
