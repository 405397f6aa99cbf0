"""Writing a file whole or not at all.

The bytes go to a temporary file in the same folder, are flushed to the disk, and only then
take the file's name in one rename: a full disk, a read-only folder or a crash mid-write leaves
the old file as it was (or no file), never a truncated one. The file keeps its permissions.
"""
import os
import tempfile

from rayscope.core.errors import RayscopeError


def write_whole(path, data, what="the file"):
    """Write `data` (str as UTF-8, or bytes) to `path`; a failure is one RayscopeError line."""
    if isinstance(data, str):
        data = data.encode("utf-8")
    path = os.path.realpath(path)        # through a symlink to its file, and keep the link
    folder = os.path.dirname(path)
    if os.path.isdir(path):
        raise RayscopeError(f"{path}: cannot write {what}: a folder has that name")
    try:
        fd, temporary = tempfile.mkstemp(prefix=f".{os.path.basename(path)}.", suffix=".part", dir=folder)
    except OSError as e:
        raise RayscopeError(f"{path}: cannot write {what}: {_reason(e, folder)}") from None
    try:
        try:
            view = memoryview(data)
            while view:
                view = view[os.write(fd, view):]
            os.fsync(fd)
        finally:
            os.close(fd)
        os.chmod(temporary, _mode(path))
        os.replace(temporary, path)
    except OSError as e:
        _remove(temporary)
        raise RayscopeError(f"{path}: cannot write {what}: {_reason(e, folder)}") from None
    _sync_folder(folder)


def _mode(path):
    """The existing file's permissions, or what a plain open() would give a new one."""
    try:
        return os.stat(path).st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _reason(error, folder):
    if isinstance(error, FileNotFoundError) and not os.path.isdir(folder):
        return f"no such folder {folder}"
    return (error.strerror or str(error)).lower()


def _remove(path):
    try:
        os.remove(path)
    except OSError:
        pass


def _sync_folder(folder):
    """Make the rename itself durable (POSIX); a folder cannot be opened on Windows."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
