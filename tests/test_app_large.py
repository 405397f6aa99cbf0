"""The window on large scenes: what keeps it answering with 100,000 spheres (the editor filled in
parts and colored where it is seen, the object list made from two counts, the sliders' span from
the packed spheres) and `bench_gui`'s options. Small texts stand for large ones: the limits are
lowered where a test needs it."""
import os

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import random  # noqa: E402

import pytest  # noqa: E402

from rayscope.app.document import Document  # noqa: E402
from rayscope.app.widgets import editor as editor_module  # noqa: E402
from rayscope.app.widgets.editor import Editor, changed_span  # noqa: E402
from rayscope.app.widgets.highlighter import COLORED, OPEN  # noqa: E402
from rayscope.app.widgets.objects import ObjectList  # noqa: E402
from rayscope.app.widgets.params import scene_size  # noqa: E402
from rayscope.core.lab.bench_scale import scene_text  # noqa: E402
from rayscope.core.scene import paths  # noqa: E402
from rayscope.core.scene.model import Scene  # noqa: E402
from rayscope.core.scene.reader import read_scene  # noqa: E402


def naive_span(old, new):
    start = 0
    while start < min(len(old), len(new)) and old[start] == new[start]:
        start += 1
    a, b = len(old), len(new)
    while a > start and b > start and old[a - 1] == new[b - 1]:
        a, b = a - 1, b - 1
    return start, a, b


def test_the_changed_run_is_the_one_a_character_by_character_comparison_finds():
    rng = random.Random(4)
    for _ in range(300):
        old = "".join(rng.choice("ab{} \n") for _ in range(rng.choice([0, 1, 5, 70, 300, 70_000])))
        at, cut = rng.randint(0, len(old)), rng.randint(0, 4)
        new = old[:at] + "".join(rng.choice("ab{") for _ in range(rng.randint(0, 3))) + old[at + cut:]
        assert changed_span(old, new) == naive_span(old, new)


def test_a_long_text_goes_into_the_editor_in_parts_and_an_edit_meanwhile_is_not_lost(qtbot, monkeypatch):
    monkeypatch.setattr(editor_module, "LOAD_AT_ONCE", 1000)
    monkeypatch.setattr(editor_module, "LOAD_PART", 700)
    text = scene_text(60, seed=1)
    editor = Editor()
    qtbot.addWidget(editor)
    edited = []
    editor.textEdited.connect(edited.append)
    editor.set_text(text)
    assert editor.loading() and editor.edit.isReadOnly() and "read-only" in editor.status.text()
    changed = text.replace("density 1000", "density 300")
    editor.set_text(changed)                                  # a control's edit while it goes in
    qtbot.waitUntil(lambda: not editor.loading(), timeout=20_000)
    assert editor.edit.toPlainText() == changed and editor.text() == changed
    assert not editor.edit.isReadOnly() and edited == []      # nothing of it taken for the user's typing
    editor.edit.textChanged.emit()                            # Qt's textChanged without an edit (a font change)
    assert edited == []
    editor.edit.insertPlainText("// typed\n")
    assert edited == [editor.edit.toPlainText()] and edited[0].count("// typed") == 1


def test_the_empty_editor_of_a_long_text_never_hands_its_empty_text_to_the_document(qtbot):
    editor = Editor()
    qtbot.addWidget(editor)
    edited = []
    editor.textEdited.connect(edited.append)
    editor.edit.textChanged.emit()
    assert edited == []


def test_only_the_lines_on_screen_are_colored_and_a_line_is_colored_when_it_comes_on_screen(qtbot):
    text = "/* a comment\n" + "still the comment\n" * 300 + "*/\n" + scene_text(40, seed=2)
    editor = Editor()
    qtbot.addWidget(editor)
    editor.resize(400, 300)
    editor.show()
    editor.set_text(text)
    qtbot.wait(50)
    document = editor.edit.document()
    last = document.lastBlock()
    assert document.firstBlock().userState() & COLORED
    assert not last.userState() & COLORED
    assert document.findBlockByNumber(200).userState() == OPEN        # inside the comment, not yet colored
    assert document.findBlockByNumber(302).userState() == 0           # after the "*/"
    editor.edit.verticalScrollBar().setValue(editor.edit.verticalScrollBar().maximum())
    qtbot.waitUntil(lambda: bool(document.lastBlock().previous().userState() & COLORED), timeout=5000)
    formats = document.lastBlock().previous().layout().formats()
    assert formats or not document.lastBlock().previous().text().strip()


def test_the_object_list_lists_every_object_in_the_paths_order_without_an_item_each(qtbot):
    document = Document(scene_text(500, seed=3))
    objects = ObjectList(document)
    qtbot.addWidget(objects)
    assert objects.count() == len(paths.objects(document.scene)) and objects.keys() == paths.objects(document.scene)
    assert objects.model().data(objects.model().index(objects.count() - 1)) == "Sphere 500"
    objects.select_key("sphere[250]")
    assert objects.current_key() == "sphere[250]"
    objects.select_key("light_source[1]")
    assert objects.current_key() == "light_source[1]"
    objects.select_key("sphere[501]")                    # no such sphere: the selection stays
    assert objects.current_key() == "light_source[1]"


def test_a_scene_with_fewer_objects_keeps_the_selection_where_it_still_exists(qtbot):
    document = Document(scene_text(30, seed=3))
    objects = ObjectList(document)
    qtbot.addWidget(objects)
    said = []
    objects.selected.connect(said.append)
    objects.select_key("sphere[20]")
    document.set_text(scene_text(25, seed=3))
    assert objects.current_key() == "sphere[20]" and objects.count() == 4 + 2 + 26
    document.set_text(scene_text(10, seed=3))
    assert said[-1] is None and objects.current_key() is None


def test_a_position_sliders_span_is_the_same_from_the_packed_spheres_as_from_the_sphere_objects():
    parsed = read_scene(scene_text(600, seed=5))          # over 100,000 characters: the packed reader
    assert getattr(parsed.scene.spheres, "packed", None) is not None
    as_objects = Scene(camera=parsed.scene.camera, spheres=tuple(parsed.scene.spheres))
    assert scene_size(parsed.scene) == scene_size(as_objects)


def test_bench_gui_names_a_missing_file_or_a_path_without_a_slider_in_one_line(tmp_path, capsys):
    from rayscope.app.lab import bench_gui
    assert bench_gui.main(["--scene", str(tmp_path / "nope.pov")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nope.pov" in err and "Traceback" not in err
    scene = tmp_path / "small.pov"
    scene.write_text(scene_text(3, seed=1))
    for path, said in (("sphere[9].center.x", "no sphere[9] in the scene"), ("sphere[1].color", "no slider"),
                       ("sphere[1].centre[0]", "did you mean 'sphere[1].center[0]'")):
        assert bench_gui.main(["--scene", str(scene), "--drag", path]) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and said in err, err


def test_bench_gui_takes_a_component_by_its_axis_and_says_both_options_in_its_help(capsys):
    from rayscope.app.lab import bench_gui
    assert bench_gui.slider_path("sphere[3].center.x") == "sphere[3].center[0]"
    assert bench_gui.slider_path("camera.location.z") == "camera.location[2]"
    assert bench_gui.slider_path("sphere[0].finish.index") == "sphere[0].finish.index"
    with pytest.raises(SystemExit):
        bench_gui.main(["--help"])
    out = capsys.readouterr().out
    assert "--scene FILE" in out and "--drag PATH" in out
