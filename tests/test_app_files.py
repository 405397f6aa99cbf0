"""No lost edits: saves that cannot truncate, the autosaved recovery copy, recovery after a crash,
and a file changed outside the window. The window under pytest-qt, offscreen."""
import errno
import os
import subprocess
import sys
import textwrap
import threading
import time

os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

import pytest  # noqa: E402
from PySide6.QtCore import QSettings  # noqa: E402
from PySide6.QtWidgets import QFileDialog, QMessageBox  # noqa: E402

from rayscope.app import recovery  # noqa: E402
from rayscope.app.document import Document  # noqa: E402
from rayscope.app.window import MainWindow  # noqa: E402
from rayscope.core import files  # noqa: E402

SCENE = """\
camera { location <0, 0, 80>  screen_size 60  density 24 }
light_source { <-100, 125, 150>, rgb <1, 1, 1> }
sphere { <0, 0, -20>, 30  color { rgb <0, 1, 0> }  finish { diffuse 0.4 } }
"""
TYPED = SCENE.replace("diffuse 0.4", "diffuse 0.7 // typed in class")


@pytest.fixture
def scene_file(tmp_path):
    path = tmp_path / "lesson.pov"
    path.write_text(SCENE)
    return path


def make_window(qtbot, tmp_path, path=None, folder=None):
    settings = QSettings(str(tmp_path / "s.ini"), QSettings.IniFormat)
    text, name = (path.read_text(), path.name) if path else (SCENE, "untitled.pov")
    window = MainWindow(Document(text, name, str(path) if path else ""), settings,
                        str(folder or tmp_path / "recovery"))
    qtbot.addWidget(window)
    window.asked, window.warned = [], []
    window.files.ask = lambda *args: window.asked.append(args[2]) or QMessageBox.Discard
    window.files.warn = lambda parent, title, line: window.warned.append(line)
    window.show()
    return window


def type_in(window, text):
    """Replace the editor's text as typing would (the editor tells the document)."""
    window.panels["editor"].edit.selectAll()
    window.panels["editor"].edit.insertPlainText(text)
    assert window.document.text == text


def copies(folder):
    return sorted(p for p in os.listdir(folder) if p.endswith(".pov")) if os.path.isdir(folder) else []


# -- saves ----------------------------------------------------------------------------

def test_save_writes_the_file_and_keeps_its_permissions(qtbot, tmp_path, scene_file):
    os.chmod(scene_file, 0o600)
    window = make_window(qtbot, tmp_path, scene_file)
    type_in(window, TYPED)
    assert window.files.save()
    assert scene_file.read_text() == TYPED
    assert os.stat(scene_file).st_mode & 0o777 == 0o600
    assert not window.document.is_modified()


@pytest.mark.parametrize("failure", ["read-only folder", "disk full", "a folder took its name"])
def test_a_failed_save_says_so_and_keeps_text_file_and_unsaved_state(qtbot, tmp_path, scene_file, monkeypatch, failure):
    window = make_window(qtbot, tmp_path, scene_file)
    type_in(window, TYPED)
    if failure == "read-only folder":          # (tests may run as root, for whom chmod does not bite)
        def denied(*args, **kwargs):
            raise PermissionError(errno.EACCES, "Permission denied")
        monkeypatch.setattr(files.tempfile, "mkstemp", denied)
    elif failure == "disk full":
        def full(fd, data):
            raise OSError(errno.ENOSPC, "No space left on device")
        monkeypatch.setattr(files.os, "write", full)
    else:
        scene_file.unlink()
        scene_file.mkdir()
    assert not window.files.save()
    reason = {"read-only folder": "permission denied", "disk full": "no space left on device",
              "a folder took its name": "a folder has that name"}[failure]
    assert window.warned == [f"{scene_file}: cannot write the scene: {reason}"]
    assert window.messages.text == window.warned[0]
    assert window.document.text == TYPED and window.panels["editor"].text() == TYPED
    assert window.document.is_modified() and window.windowTitle().startswith("lesson.pov *")
    if failure != "a folder took its name":
        assert scene_file.read_text() == SCENE
    assert [p for p in os.listdir(tmp_path) if p.endswith(".part")] == []


def test_save_as_without_an_extension_saves_a_pov_file(qtbot, tmp_path, monkeypatch):
    window = make_window(qtbot, tmp_path)
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(tmp_path / "mine"), ""))
    assert window.files.save_as()
    assert (tmp_path / "mine.pov").read_text() == SCENE
    assert window.document.path == str(tmp_path / "mine.pov")


# -- autosave ---------------------------------------------------------------------------

def test_typing_is_copied_within_seconds_never_over_the_file(qtbot, tmp_path, scene_file):
    folder = tmp_path / "recovery"
    window = make_window(qtbot, tmp_path, scene_file, folder)
    window.panels["editor"].edit.setFocus()
    start = time.monotonic()
    window.panels["editor"].edit.insertPlainText("// typed in class\n")       # as if typed: through the editor
    assert window.document.is_modified()
    qtbot.waitUntil(lambda: len(copies(folder)) == 1, timeout=5000)
    took = time.monotonic() - start
    copy = folder / copies(folder)[0]
    assert copy.read_text() == window.document.text and "// typed in class" in copy.read_text()
    assert took < 5.0
    assert scene_file.read_text() == SCENE                               # the user's file untouched
    assert window.files.save()                                           # a clean save removes it
    assert copies(folder) == [] and os.listdir(folder) == []


def test_undo_back_to_the_saved_text_and_a_clean_close_remove_the_copy(qtbot, tmp_path, scene_file):
    folder = tmp_path / "recovery"
    window = make_window(qtbot, tmp_path, scene_file, folder)
    type_in(window, TYPED)
    window.recovery.autosave()
    assert len(copies(folder)) == 1
    window.document.undo_stack.undo()
    assert copies(folder) == []
    type_in(window, TYPED)
    window.recovery.autosave()
    assert window.close()                   # the test's answer to "save the changes?" is Discard
    assert copies(folder) == []


def test_two_windows_keep_two_copies_and_neither_is_offered_while_they_run(qtbot, tmp_path, scene_file):
    folder = tmp_path / "recovery"
    first = make_window(qtbot, tmp_path, scene_file, folder)
    second = make_window(qtbot, tmp_path, None, folder)
    type_in(first, TYPED)
    type_in(second, SCENE + "// the second window\n")
    first.recovery.autosave()
    second.recovery.autosave()
    assert len(copies(folder)) == 2
    assert recovery.leftovers(str(folder)) == []            # both owners are alive


def test_the_timer_writes_the_copy_off_the_gui_thread_and_a_discard_waits_for_it(qtbot, tmp_path, scene_file,
                                                                                  monkeypatch):
    folder = tmp_path / "recovery"
    monkeypatch.setattr(recovery, "AUTOSAVE_MS", 50)
    window = make_window(qtbot, tmp_path, scene_file, folder)
    gate, writers, write_whole = threading.Event(), [], recovery.write_whole

    def slow_disk(path, data, what):
        writers.append(threading.get_ident())
        gate.wait(10)
        write_whole(path, data, what)
    monkeypatch.setattr(recovery, "write_whole", slow_disk)
    type_in(window, TYPED)
    qtbot.waitUntil(lambda: bool(writers), timeout=5000)        # the event loop runs while the disk is slow
    assert writers[0] != threading.get_ident() and copies(folder) == []
    threading.Timer(0.2, gate.set).start()
    window.document.undo_stack.undo()                       # back to the file's text: the copy goes,
    assert copies(folder) == [] and os.listdir(folder) == []   # after the write in flight, not before it
    assert window.recovery.written is None and not window.recovery.lock.isLocked()


def test_a_failed_autosave_is_said_on_the_message_line_and_tried_again(qtbot, tmp_path, scene_file, monkeypatch):
    folder = tmp_path / "recovery"
    window = make_window(qtbot, tmp_path, scene_file, folder)
    write_whole, failures = recovery.write_whole, iter([True])

    def full_once(path, data, what):
        if next(failures, False):
            raise files.RayscopeError(f"{path}: cannot write {what}: no space left on device")
        write_whole(path, data, what)
    monkeypatch.setattr(recovery, "write_whole", full_once)
    said = []
    window.messages.changed.connect(said.append)        # the message line (app/messages.py)
    type_in(window, TYPED)
    window.recovery.autosave()
    qtbot.waitUntil(lambda: any(line.startswith("Autosave failed") for line in said), timeout=2000)
    assert any("no space left on device" in line for line in said) and copies(folder) == []
    window.recovery.autosave()
    assert len(copies(folder)) == 1 and (folder / copies(folder)[0]).read_text() == TYPED


# -- recovery after a crash -------------------------------------------------------------

CRASH = textwrap.dedent("""
    import os, signal, sys
    os.environ["QT_QPA_PLATFORM"] = "offscreen"
    from PySide6.QtWidgets import QApplication
    from rayscope.app.document import Document
    from rayscope.app.recovery import Recovery
    app = QApplication([])
    path, folder, typed = sys.argv[1:4]
    document = Document(open(path).read(), os.path.basename(path), path)
    keeper = Recovery(document, folder)
    document.set_text(typed)
    def written():
        if keeper.written is not None:
            os.kill(os.getpid(), signal.SIGKILL)             # a crash right after the autosave
    from PySide6.QtCore import QTimer
    timer = QTimer(); timer.timeout.connect(written); timer.start(50)
    QTimer.singleShot(20000, app.quit)
    app.exec()
""")


def test_a_crashed_run_is_offered_and_recovered_into_its_file(qtbot, tmp_path, scene_file):
    folder = tmp_path / "recovery"
    folder.mkdir()
    crashed = subprocess.run([sys.executable, "-c", CRASH, str(scene_file), str(folder), TYPED])
    assert crashed.returncode == -9
    assert scene_file.read_text() == SCENE and len(copies(folder)) == 1
    window = make_window(qtbot, tmp_path, None, folder)
    offered = []
    assert recovery.offer(window.files, window.recovery, str(folder), lambda w, left: offered.append(left.name) or "open")
    assert offered == ["lesson.pov"]
    d = window.document
    assert d.text == TYPED and window.panels["editor"].text() == TYPED
    assert d.is_modified() and d.path == str(scene_file)
    assert window.windowTitle().startswith("lesson.pov *")
    assert len(copies(folder)) == 1 and window.recovery.written == TYPED     # now this window's copy
    d.undo_stack.undo()                                        # back to the file's own text
    assert d.text == SCENE
    d.undo_stack.redo()
    assert window.files.save()
    assert scene_file.read_text() == TYPED and copies(folder) == []


def test_a_discarded_leftover_is_gone_and_a_later_one_stays(qtbot, tmp_path, scene_file):
    folder = tmp_path / "recovery"
    for typed in (TYPED, SCENE + "// second crash\n"):
        subprocess.run([sys.executable, "-c", CRASH, str(scene_file), str(folder.resolve()), typed])
    assert len(copies(folder)) == 2
    window = make_window(qtbot, tmp_path, None, folder)
    answers = iter(["later", "discard"])
    assert not recovery.offer(window.files, window.recovery, str(folder), lambda w, left: next(answers))
    assert len(copies(folder)) == 1 and len(recovery.leftovers(str(folder))) == 1
    assert window.document.text == SCENE and not window.document.is_modified()


# -- a file changed outside the window --------------------------------------------------

def test_an_outside_change_is_offered_for_reload(qtbot, tmp_path, scene_file):
    window = make_window(qtbot, tmp_path, scene_file)
    questions = []
    window.file_watch.ask = lambda parent, title, text, *a: questions.append(text) or QMessageBox.Yes
    replaced = tmp_path / "new.tmp"                      # as git and most editors do: a new file renamed over
    replaced.write_text(TYPED)
    os.replace(replaced, scene_file)
    qtbot.waitUntil(lambda: window.document.text == TYPED, timeout=5000)
    assert questions == ["lesson.pov changed on disk. Reload it?"]
    assert not window.document.is_modified() and window.panels["editor"].text() == TYPED
    scene_file.write_text(SCENE)                          # the watch goes on after a rename
    qtbot.waitUntil(lambda: window.document.text == SCENE, timeout=5000)


def test_an_outside_change_asks_before_replacing_unsaved_changes(qtbot, tmp_path, scene_file):
    window = make_window(qtbot, tmp_path, scene_file)
    questions = []
    window.file_watch.ask = lambda parent, title, text, *a: questions.append(text) or QMessageBox.No
    mine = SCENE + "// mine\n"
    type_in(window, mine)
    scene_file.write_text(TYPED)
    qtbot.waitUntil(lambda: len(questions) == 1, timeout=5000)
    assert "unsaved changes" in questions[0]
    assert window.document.text == mine and window.document.is_modified()
    qtbot.wait(600)
    assert len(questions) == 1                           # the same change is not asked about twice
    saves = []
    window.files.ask = lambda parent, title, text, *a: saves.append(text) or QMessageBox.Yes
    assert window.files.save()                           # the save asks again before it overwrites it
    assert scene_file.read_text() == mine and len(saves) == 1 and "changed on disk" in saves[0]


def test_saving_over_a_file_changed_on_disk_asks_every_time(qtbot, tmp_path, scene_file):
    """Two windows on one file: each save over the other's asks, every time; No keeps both texts."""
    first, second = make_window(qtbot, tmp_path, scene_file, tmp_path / "r1"), make_window(qtbot, tmp_path, scene_file, tmp_path / "r2")
    for window in (first, second):
        window.file_watch.ask = lambda *a: QMessageBox.No
    answers, asked = [QMessageBox.No, QMessageBox.Yes, QMessageBox.No], []
    second.files.ask = lambda parent, title, text, *a: asked.append(text) or answers.pop(0)
    first.files.ask = lambda parent, title, text, *a: asked.append(text) or QMessageBox.Yes
    type_in(first, SCENE + "// first\n")
    assert first.files.save() and asked == []            # the file is as it read it: no question
    type_in(second, SCENE + "// second\n")
    assert not second.files.save()                       # No: the first's text stays on disk
    assert scene_file.read_text() == SCENE + "// first\n" and second.document.is_modified()
    assert len(asked) == 1 and "lesson.pov changed on disk since it was opened or saved here" in asked[0]
    assert second.files.save()                           # asked again, Yes: written
    assert scene_file.read_text() == SCENE + "// second\n" and len(asked) == 2
    type_in(first, SCENE + "// first again\n")
    assert first.files.save() and len(asked) == 3        # the first now asks over the second's
    type_in(second, SCENE + "// second again\n")
    assert not second.files.save() and len(asked) == 4   # and the second again, every time
    assert scene_file.read_text() == SCENE + "// first again\n"
    type_in(second, SCENE + "// mine\n")
    second.files.ask = lambda *a: asked.append(a[2]) or QMessageBox.Yes
    assert second.files.save() and len(asked) == 5
    type_in(second, SCENE + "// mine, again\n")
    assert second.files.save() and len(asked) == 5       # its own write is no change on disk
