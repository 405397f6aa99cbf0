"""The folder a lab command writes into, made and checked before any work is done.

`rayscope accuracy OUTDIR` and `rayscope bench --out DIR` run for seconds to minutes; a folder
they cannot write is a one-line RayscopeError at the start, not a traceback at the end.
"""
import errno
import os
import tempfile

from rayscope.core.errors import RayscopeError


def output_folder(path, what):
    """Create the folder `path` (and its parents) and check that a file can be written in it;
    else a RayscopeError '`path`: cannot write `what`: <reason>'."""
    def fail(reason):
        return RayscopeError(f"{path}: cannot write {what}: {reason}")

    if not path:
        raise RayscopeError(f"cannot write {what}: no folder named")
    try:
        os.makedirs(path, exist_ok=True)
    except FileExistsError:
        raise fail("a file has that name, not a folder") from None
    except NotADirectoryError:
        raise fail(f"{_file_on_the_way(path)} is a file, not a folder") from None
    except OSError as e:
        raise fail(_reason(e)) from None
    if not os.path.isdir(path):
        raise fail("a file has that name, not a folder")
    try:
        fd, probe = tempfile.mkstemp(prefix=".rayscope-", dir=path)
    except OSError as e:
        raise fail(_reason(e)) from None
    os.close(fd)
    os.remove(probe)
    return path


def _file_on_the_way(path):
    """The first part of `path` that exists and is not a folder."""
    here = os.path.abspath(path)
    parts = []
    while here and not os.path.exists(here):
        here, tail = os.path.split(here)
        parts.append(tail)
    return here


def _reason(e):
    return {errno.EPERM: "permission denied", errno.EACCES: "permission denied",
            errno.ENOENT: "a folder cannot be made there", errno.ENOSPC: "the disk is full",
            errno.EROFS: "read-only file system"}.get(e.errno, (e.strerror or str(e)).lower())
