"""A slider's "Sweep this parameter...": the dialog's request made into the same files as
`rayscope sweep`, from the document's text, off the event loop, cancellable."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from PIL import Image  # noqa: E402
from PySide6.QtCore import Qt  # noqa: E402
from PySide6.QtWidgets import QWidget  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.sweeps import Sweeps  # noqa: E402
from rayscope.app.widgets.properties import Properties  # noqa: E402
from rayscope.app.widgets.sweep_dialog import SweepDialog, SweepRequest  # noqa: E402
from rayscope.core.render import renderer as R  # noqa: E402
from rayscope.core.scene.reader import read_scene  # noqa: E402

SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 32 }
light_source { <-100, 125, 150>, rgb <1, 1, 1> }
sphere { <0, 0, -20>, 15  color { rgb <0.2, 0.7, 0.3> }  finish { specular 0.8 phong_size 20 } }
"""
PATH = "sphere[0].finish.phong_size"


@pytest.fixture
def made(qtbot, tmp_path):
    host = QWidget()
    qtbot.addWidget(host)
    document = Document(SCENE, "ball.pov")
    properties = Properties(document)
    qtbot.addWidget(properties)
    properties.select("sphere[0]")
    sweeps = Sweeps(document, host)
    properties.sweepRequested.connect(sweeps.ask)
    said = []
    sweeps.said.connect(lambda line, ms: said.append(line))
    return document, properties, sweeps, said


def request(tmp_path, **kw):
    fields = dict(path=PATH, start=3, stop=300, steps=3, log=True, gif=str(tmp_path / "s.gif"),
                  filmstrip=str(tmp_path / "s.png"), frames=str(tmp_path / "frames"))
    fields.update(kw)
    return SweepRequest(**fields)


def test_the_slider_asks_with_its_own_range_and_the_sweep_writes_every_file(made, qtbot, tmp_path):
    document, properties, sweeps, said = made
    asked = []
    sweeps.ask_user = lambda *args, **kw: asked.append((args, kw)) or request(tmp_path)
    properties.rows[PATH].sweepRequested.emit()            # the context menu's action
    (path, lo, hi, log, integer, folder, stem, _), given = asked[0]
    assert (path, log, integer) == (PATH, True, False)
    assert given == {"aa": 1, "density": 32}                # no antialiasing handed in; the scene's density
    assert lo <= 20 <= hi and stem == "ball-sphere0-finish-phong_size"
    qtbot.waitUntil(lambda: not sweeps.busy() and bool(said), timeout=300_000)
    assert said[-1].startswith(f"Sweep of {PATH}: 3 frames written"), said
    assert document.text == SCENE                            # the scene text is not changed
    frames = sorted(os.listdir(tmp_path / "frames"))
    assert frames == ["frame-000.png", "frame-001.png", "frame-002.png"]
    for name, n in zip(frames, (3, 30, 300)):                # each frame: that value's render
        scene = read_scene(SCENE.replace("phong_size 20", f"phong_size {n}")).scene
        assert np.array_equal(np.asarray(Image.open(tmp_path / "frames" / name)), R.render(scene).image)
    assert Image.open(tmp_path / "s.gif").n_frames == 3
    assert Image.open(tmp_path / "s.png").width > 3 * 32


def test_cancel_stops_before_the_next_frame_and_writes_nothing(made, qtbot, tmp_path):
    document, properties, sweeps, said = made
    sweeps.progressed.connect(lambda *frame: sweeps.cancel(), Qt.DirectConnection)  # after frame 1
    sweeps.start(request(tmp_path, steps=6))
    qtbot.waitUntil(lambda: not sweeps.busy() and bool(said), timeout=300_000)
    assert said[-1] == "Sweep cancelled: nothing written"
    assert not (tmp_path / "s.gif").exists() and not (tmp_path / "s.png").exists()
    assert not list(tmp_path.glob("frames/*.png"))


def test_a_bad_request_is_one_line_and_starts_nothing(made, qtbot, tmp_path):
    document, properties, sweeps, said = made
    sweeps.start(request(tmp_path, gif="", filmstrip="", frames=""))
    sweeps.start(request(tmp_path, gif=str(tmp_path / "s.bmp")))
    qtbot.waitUntil(lambda: len(said) == 2 and not sweeps.busy(), timeout=60_000)
    document.set_text(SCENE.replace("density 32", "density 32 oops"))
    sweeps.start(request(tmp_path))
    assert said[0] == "A sweep needs an output: a GIF, a filmstrip or a frames folder"
    assert said[1].startswith("Sweep: ") and "s.bmp" in said[1] and "\n" not in said[1]
    assert said[2].startswith("Sweep: ball.pov:1:"), said[2]
    assert not (tmp_path / "s.png").exists()


def test_the_dialog_gives_what_was_typed(qtbot, tmp_path):
    dialog = SweepDialog(PATH, 3, 700, True, False, str(tmp_path), "ball")
    qtbot.addWidget(dialog)
    dialog.steps.setValue(5)
    dialog.frames.check.setChecked(True)
    dialog.filmstrip.check.setChecked(False)
    got = dialog.request()
    assert (got.start, got.stop, got.steps, got.log) == (3, 700, 5, True)
    assert got.gif == str(tmp_path / "ball.gif") and got.filmstrip == "" and got.frames == str(tmp_path / "ball-frames")


def test_the_dialog_starts_at_the_antialiasing_handed_in_and_the_scenes_density(qtbot, tmp_path):
    dialog = SweepDialog(PATH, 3, 700, True, False, str(tmp_path), "ball", aa=3, density=32)
    qtbot.addWidget(dialog)
    got = dialog.request()
    assert (got.aa, got.density) == (3, None)                # the scene's density: nothing overridden
    dialog.density.setValue(12)
    dialog.aa.setCurrentIndex(0)
    got = dialog.request()
    assert (got.aa, got.density) == (1, 12)
    swept = SweepDialog("camera.density", 8, 64, False, True, str(tmp_path), "ball", aa=2, density=32)
    qtbot.addWidget(swept)
    assert not swept.density.isEnabled() and swept.request().density is None and swept.request().aa == 2


def test_a_sweep_from_the_window_renders_at_the_antialiasing_it_was_handed(made, qtbot, tmp_path):
    document, properties, sweeps, said = made
    sweeps.ask_user = lambda *args, aa, density: request(tmp_path, steps=1, gif="", filmstrip="", aa=aa,
                                                         density=density // 2)
    sweeps.ask(PATH, 20, 20, False, False, aa=2)            # as the window asks: the image's antialiasing
    qtbot.waitUntil(lambda: not sweeps.busy() and bool(said), timeout=300_000)
    assert said[-1].startswith(f"Sweep of {PATH}: 1 frames written"), said
    frame = np.asarray(Image.open(tmp_path / "frames" / "frame-000.png").convert("RGB"))
    scene = read_scene(SCENE.replace("phong_size 20", "phong_size 3")).scene.with_density(16)
    assert frame.shape == (16, 16, 3) and np.array_equal(frame, R.render(scene, 2).image)


def test_the_images_antialiasing_is_the_choice_or_under_auto_the_last_pass_shown(qtbot):
    from rayscope.app.render_control import RenderControl
    from rayscope.core.render.passes import PassInfo
    render = RenderControl(Document(SCENE, "ball.pov"))
    assert render.aa() is None and render.image_aa() == 1                # auto, nothing shown yet
    render.last_info = PassInfo(1, 3, 3, 1, 3, 0.1, 1000, True)         # auto reached 3 x 3
    assert render.image_aa() == 3
    render.set_aa(2)
    assert render.image_aa() == 2
    render.set_aa(1)
    assert render.image_aa() == 1
