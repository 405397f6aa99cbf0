"""The window's first start: images from the numpy renderer while the kernels compile in child
processes, and File > Examples."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import numpy as np  # noqa: E402
from PySide6.QtCore import QSettings  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.window import MainWindow  # noqa: E402
from rayscope.core.render import prepare  # noqa: E402
from rayscope.core.render.renderer import render  # noqa: E402
from rayscope.core.scene.examples import GROUPS, examples  # noqa: E402
from rayscope.core.scene.reader import read_scene  # noqa: E402

SMALL = ("camera { density 48 }\nlight_source { <-100, 125, 150>, rgb <1, 1, 1> }\n"
         "sphere { <10, 0, -20>, 35 color { rgb <0, 1, 0> } finish { specular 0.8 phong_size 90 } }\n")


def make_window(qtbot, tmp_path, text=SMALL):
    window = MainWindow(Document(text, "small.pov", ""), QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat))
    qtbot.addWidget(window)
    window.show()
    return window


def test_a_cold_start_shows_numpy_previews_while_the_kernels_compile(qtbot, tmp_path, monkeypatch):
    reference = render(read_scene(SMALL).scene).image      # before numba is pointed at an empty cache
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))       # nothing compiled there
    window = make_window(qtbot, tmp_path)
    shown = []
    window.render.imageReady.connect(lambda image, info: shown.append((image.copy(), info)))
    qtbot.waitUntil(lambda: any(info.final for _, info in shown), timeout=30_000)
    image, info = next((im, i) for im, i in shown if i.final)
    assert info.preview and info.step == 1
    assert not window.render.is_ready                       # the kernels are still compiling
    assert any(c.poll() is None for c in window.render.worker._children)
    assert "numpy preview" in window.pass_status.label.text()
    assert window.render.compile_text.startswith("compiling: ") and " of 7 kernels ready" in window.render.compile_text
    assert " s so far (its time on this machine not measured yet); the inspector answers" in window.render.compile_text
    # a click is answered while the kernels compile (the inspector's own code, uncompiled)
    assert window.render.can_inspect()
    tree = window.pixel.inspect(24, 24)
    assert tree is not None and window.pixel.hit() is not None
    assert np.abs(image.astype(int) - reference.astype(int)).max() <= 1
    # a slider's edit is answered at once, by the preview too
    shown.clear()
    window.document.set_text(SMALL.replace("<0, 1, 0>", "<1, 0, 0>"))
    qtbot.waitUntil(lambda: any(info.final for _, info in shown), timeout=30_000)
    assert shown[-1][0][24, 30, 0] > 0 and shown[-1][0][24, 30, 1] == 0
    children = window.render.worker._children
    window.document.undo_stack.setClean()                  # no "save your changes?" question
    assert children and all(prepare.lock_file(g).exists() for g in prepare.GROUPS)
    window.close()
    assert all(c.poll() is not None for c in children)     # no compile left behind, none a zombie
    assert not any(prepare.lock_file(g).exists() for g in prepare.GROUPS)


def test_file_examples_lists_every_bundled_scene_and_opens_one_as_a_copy(qtbot, tmp_path):
    window = make_window(qtbot, tmp_path)
    actions = [a for a in window.menus.examples.actions() if not a.isSeparator()]
    names = [a.text() for a in actions]
    assert names == [name for _, name, _, _ in examples()]
    sections = [a.text() for a in window.menus.examples.actions() if a.isSeparator()]
    assert sections == list(GROUPS) and sections[:2] == ["The lecture's ideas", "Where methods fail"]
    mirror = actions[names.index("mirror")]
    assert "kr" in mirror.toolTip()
    mirror.trigger()
    assert window.document.name == "mirror.pov" and window.document.path == ""
    assert "reflection" in window.document.text
    window.close()
