"""Writing a file whole or not at all (core.files): scene saves, `render -o`, PNG export."""
import errno
import os

import numpy as np
import pytest

from rayscope.core import files
from rayscope.core.errors import RayscopeError
from rayscope.core.files import write_whole
from rayscope.core.render.png import save_png


def leftovers(folder):
    return sorted(p for p in os.listdir(folder) if p.endswith(".part"))


def test_writes_the_text_and_keeps_the_permissions(tmp_path):
    path = tmp_path / "scene.pov"
    path.write_text("old")
    os.chmod(path, 0o640)
    write_whole(path, "new text ü")
    assert path.read_text(encoding="utf-8") == "new text ü"
    assert os.stat(path).st_mode & 0o777 == 0o640
    assert leftovers(tmp_path) == []


def test_a_new_file_gets_the_usual_permissions(tmp_path):
    umask = os.umask(0o022)
    try:
        write_whole(tmp_path / "new.pov", b"x")
    finally:
        os.umask(umask)
    assert os.stat(tmp_path / "new.pov").st_mode & 0o777 == 0o644


def test_a_symlink_stays_a_link_to_the_written_file(tmp_path):
    (tmp_path / "real.pov").write_text("old")
    os.symlink(tmp_path / "real.pov", tmp_path / "link.pov")
    write_whole(tmp_path / "link.pov", "new")
    assert os.path.islink(tmp_path / "link.pov")
    assert (tmp_path / "real.pov").read_text() == "new"


@pytest.mark.parametrize("failure", [errno.ENOSPC, errno.EIO])
def test_a_failed_write_leaves_the_old_file_and_no_part_file(tmp_path, monkeypatch, failure):
    path = tmp_path / "scene.pov"
    path.write_text("the old text, whole")
    real_write, written = os.write, []

    def short_write(fd, data):          # the disk fills after the first 4 bytes
        if written:
            raise OSError(failure, os.strerror(failure))
        written.append(True)
        return real_write(fd, data[:4])

    monkeypatch.setattr(files.os, "write", short_write)
    with pytest.raises(RayscopeError) as e:
        write_whole(path, "a much longer new text that does not fit")
    assert str(e.value) == f"{path}: cannot write the file: {os.strerror(failure).lower()}"
    assert path.read_text() == "the old text, whole"
    assert leftovers(tmp_path) == []


def test_a_folder_of_that_name_and_a_missing_folder_are_one_line(tmp_path):
    (tmp_path / "taken.pov").mkdir()
    with pytest.raises(RayscopeError, match=r"taken.pov: cannot write the scene: a folder has that name$"):
        write_whole(tmp_path / "taken.pov", "x", "the scene")
    with pytest.raises(RayscopeError, match=r"cannot write the file: no such folder .*nothere$"):
        write_whole(tmp_path / "nothere" / "x.pov", "x")


def test_png_export_that_fails_keeps_the_previous_image(tmp_path, monkeypatch):
    path = tmp_path / "out.png"
    save_png(np.zeros((4, 4, 3), np.uint8), path)
    before = path.read_bytes()

    def full(fd, data):
        raise OSError(errno.ENOSPC, "No space left on device")
    monkeypatch.setattr(files.os, "write", full)
    with pytest.raises(RayscopeError, match="cannot write the image: no space left on device"):
        save_png(np.full((4, 4, 3), 255, np.uint8), path)
    assert path.read_bytes() == before
    assert leftovers(tmp_path) == []


# -- outputs that are not regular files, several outputs, names checked first ------------------

def test_a_fifo_is_written_into_never_replaced(tmp_path):
    import threading
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    got = []
    reader = threading.Thread(target=lambda: got.append(open(fifo, "rb").read()))
    reader.start()
    files.check_output(fifo, "the image")
    write_whole(fifo, b"PNG bytes", "the image")
    reader.join(10)
    assert got == [b"PNG bytes"]
    assert os.path.exists(fifo) and not os.path.isfile(fifo)      # still the FIFO
    assert leftovers(tmp_path) == []


def test_a_fifo_nobody_reads_is_refused_in_one_line_not_waited_on(tmp_path):
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    with pytest.raises(RayscopeError, match=r"out.fifo: cannot write the image: it is a FIFO and no program reads from it$"):
        write_whole(fifo, b"x", "the image")
    assert not os.path.isfile(fifo)


def test_a_character_device_is_written_into_and_its_error_said(tmp_path):
    write_whole("/dev/null", b"x", "the image")
    assert not os.path.isfile("/dev/null")
    if os.path.exists("/dev/full"):
        with pytest.raises(RayscopeError, match=r"^/dev/full: cannot write the image: no space left on device$"):
            write_whole("/dev/full", b"x", "the image")
        assert not os.path.isfile("/dev/full")


def test_an_empty_name_is_said_to_be_empty():
    for call in (lambda: files.check_output("", "the image"), lambda: write_whole("", b"x", "the image")):
        with pytest.raises(RayscopeError, match=r"^cannot write the image: the output's name is empty$"):
            call()


def test_a_folder_no_file_can_be_made_in_is_found_before_the_work():
    with pytest.raises(RayscopeError, match=r"^/proc/x.png: cannot write the GIF: "):
        files.check_output("/proc/x.png", "the GIF")


def test_several_outputs_are_written_all_or_none(tmp_path):
    ok = tmp_path / "ok.gif"
    with pytest.raises(RayscopeError, match=r"/proc/x.png: cannot write the filmstrip"):
        files.write_all([(ok, b"gif", "the GIF"), ("/proc/x.png", b"png", "the filmstrip")])
    assert not ok.exists() and leftovers(tmp_path) == []
    files.write_all([(ok, b"gif", "the GIF"), (tmp_path / "b.png", b"png", "the filmstrip")])
    assert ok.read_bytes() == b"gif" and (tmp_path / "b.png").read_bytes() == b"png"


def test_the_same_file_named_twice_is_refused(tmp_path):
    with pytest.raises(RayscopeError, match=r"a.gif: named twice as an output"):
        files.check_outputs([(tmp_path / "a.gif", "the GIF"), (tmp_path / "a.gif", "the GIF")])
