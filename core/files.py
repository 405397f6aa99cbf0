"""Writing a file whole or not at all, and every output checked before the work that fills it.

The bytes go to a temporary file in the same folder, are flushed to the disk, and only then
take the file's name in one rename: a full disk, a read-only folder or a crash mid-write leaves
the old file as it was (or no file), never a truncated one. The file keeps its permissions.

An output that is not a regular file is never replaced by one: a FIFO or a character device
(`-o /dev/stdout`, `-o >(viewer)`, `/dev/null`) is written into, in place; a block device or a
socket is refused. `write_all` writes several outputs all or none: every regular file is
staged (written and flushed under a temporary name) before any takes its name.
"""
import errno
import os
import stat
import tempfile
import time

from rayscope.core.errors import RayscopeError

try:
    import fcntl
except ImportError:                     # Windows: no FIFOs of this kind, no O_NONBLOCK
    fcntl = None

FIFO_WAIT = 2.0                         # seconds a FIFO's reader is waited for


def write_whole(path, data, what="the file"):
    """Write `data` (str as UTF-8, or bytes) to `path`; a failure is one RayscopeError line."""
    write_all([(path, data, what)])


def write_all(outputs):
    """Write every (path, data, what) of `outputs`, or none of them: each regular file is staged
    under a temporary name first, the nodes (FIFO, character device) written next, and only
    then do the staged files take their names. A failure is one RayscopeError line."""
    staged, done = [], False
    try:
        plans = [(_kind(path, what), path, _bytes(data), what) for path, data, what in outputs]
        for kind, path, data, what in plans:
            if kind == "file":
                staged.append((_stage(path, data, what), os.path.realpath(path), what))
        for kind, path, data, what in plans:
            if kind == "node":
                _write_node(path, data, what)
        for temporary, final, what in staged:
            try:
                os.replace(temporary, final)
            except OSError as e:
                raise RayscopeError(f"{final}: cannot write {what}: {_reason(e, os.path.dirname(final))}") from None
        done = True
    finally:
        if not done:
            for temporary, _, _ in staged:
                _remove(temporary)
    for folder in {os.path.dirname(final) for _, final, _ in staged}:
        _sync_folder(folder)


def check_output(path, what="the file"):
    """Refuse, before any work, an output that cannot be written, in one line that says why: an
    empty name, a folder, a missing folder, a block device or socket, or a folder where no file
    can be made (tried: a temporary file is made there and removed, which also finds /proc and
    read-only mounts that permissions alone do not show)."""
    kind = _kind(path, what)
    full = os.path.abspath(os.fspath(path))
    if kind == "node":
        if not os.access(full, os.W_OK):
            raise RayscopeError(f"{path}: cannot write {what}: permission denied")
        return
    real = os.path.realpath(full)
    folder = os.path.dirname(real)
    if not os.path.isdir(folder):
        up = folder
        while up and not os.path.exists(up):
            up = os.path.dirname(up)
        if up and not os.path.isdir(up):
            raise RayscopeError(f"{path}: cannot write {what}: {up} is a file, not a folder")
        raise RayscopeError(f"{path}: cannot write {what}: no such folder {folder}")
    if os.path.exists(real) and not os.access(real, os.W_OK):
        raise RayscopeError(f"{path}: cannot write {what}: permission denied")
    try:
        fd, temporary = tempfile.mkstemp(prefix=f".{os.path.basename(real)}.", suffix=".part", dir=folder)
    except OSError as e:
        raise RayscopeError(f"{path}: cannot write {what}: {_reason(e, folder)}") from None
    os.close(fd)
    _remove(temporary)


def check_outputs(outputs):
    """check_output for each (path, what), and the same file named twice refused."""
    seen = {}
    for path, what in outputs:
        check_output(path, what)
        key = os.path.realpath(os.fspath(path))
        if key in seen and _kind(path, what) == "file":
            raise RayscopeError(f"{path}: named twice as an output (also {seen[key]})")
        seen[key] = what


def _bytes(data):
    return data.encode("utf-8") if isinstance(data, str) else bytes(data)


def _kind(path, what):
    """'file' (written whole through a rename) or 'node' (a FIFO or character device, written in
    place); an empty name, a folder, a block device or a socket is a RayscopeError."""
    path = os.fspath(path)
    if path == "":
        raise RayscopeError(f"cannot write {what}: the output's name is empty")
    try:
        mode = os.stat(path).st_mode
    except OSError:
        return "file"
    if stat.S_ISDIR(mode):
        raise RayscopeError(f"{path}: cannot write {what}: a folder has that name")
    if stat.S_ISFIFO(mode) or stat.S_ISCHR(mode):
        return "node"
    if stat.S_ISBLK(mode):
        raise RayscopeError(f"{path}: cannot write {what}: it is a block device (a disk), not a file")
    if stat.S_ISSOCK(mode):
        raise RayscopeError(f"{path}: cannot write {what}: it is a socket, not a file")
    return "file"


def _stage(path, data, what):
    """The temporary file beside `path` (through a symlink, beside its file) holding `data`,
    flushed to the disk and with the permissions `path` has or would get."""
    real = os.path.realpath(path)        # through a symlink to its file, and keep the link
    folder = os.path.dirname(real)
    try:
        fd, temporary = tempfile.mkstemp(prefix=f".{os.path.basename(real)}.", suffix=".part", dir=folder)
    except OSError as e:
        raise RayscopeError(f"{real}: cannot write {what}: {_reason(e, folder)}") from None
    try:
        try:
            _write_fd(fd, data)
            os.fsync(fd)
        finally:
            os.close(fd)
        os.chmod(temporary, _mode(real))
    except OSError as e:
        _remove(temporary)
        raise RayscopeError(f"{real}: cannot write {what}: {_reason(e, folder)}") from None
    return temporary


def _write_node(path, data, what):
    """Write into a FIFO or character device in place (never created, truncated or replaced). A
    FIFO nobody reads is refused rather than waited on for ever."""
    waited = 0.0
    while True:
        try:
            fd = os.open(path, os.O_WRONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0))
            break
        except OSError as e:
            if e.errno == errno.ENXIO and waited < FIFO_WAIT:       # its reader may be starting
                time.sleep(0.05)
                waited += 0.05
                continue
            if e.errno == errno.ENXIO:
                raise RayscopeError(f"{path}: cannot write {what}: it is a FIFO and no program reads from it") from None
            raise RayscopeError(f"{path}: cannot write {what}: {_reason(e, os.path.dirname(path))}") from None
    try:
        if fcntl is not None:
            fcntl.fcntl(fd, fcntl.F_SETFL, fcntl.fcntl(fd, fcntl.F_GETFL) & ~os.O_NONBLOCK)
        _write_fd(fd, data)
    except OSError as e:
        raise RayscopeError(f"{path}: cannot write {what}: {_reason(e, os.path.dirname(path))}") from None
    finally:
        os.close(fd)


def _write_fd(fd, data):
    view = memoryview(data)
    while view:
        view = view[os.write(fd, view):]


def _mode(path):
    """The existing file's permissions, or what a plain open() would give a new one."""
    try:
        return os.stat(path).st_mode & 0o7777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        return 0o666 & ~umask


def _reason(error, folder):
    if isinstance(error, FileNotFoundError):
        return f"no such folder {folder}" if not os.path.isdir(folder) else f"no file can be made in {folder}"
    if isinstance(error, BrokenPipeError):
        return "the program reading it stopped reading"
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
