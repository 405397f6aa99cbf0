"""The cache check: "compiled" means what numba itself would load for this source, this Python
and this numba; pruning removes only this install's and this Python's older entries."""
import hashlib
import os

import numba
import pytest
from numba.core.caching import IndexDataCacheFile
from numba.core.registry import cpu_target

from rayscope.core.render import kernel_cache
from rayscope.core.render.kernels import render


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    return tmp_path / "numba"


def index_file(folder, kernel="inspect_sample", tag=kernel_cache.PY_TAG):
    folder.mkdir(parents=True, exist_ok=True)
    cache = getattr(render, kernel)._cache
    base = cache._impl.filename_base.replace(f".{kernel_cache.PY_TAG}", f".{tag}")
    return IndexDataCacheFile(str(folder), base, cache._impl.locator.get_source_stamp())


def key(kernel="inspect_sample", magic=None, code=None):
    f = getattr(render, kernel).py_func
    return ("sig", magic or cpu_target.target_context.codegen().magic_tuple(),
            (code or hashlib.sha256(f.__code__.co_code).hexdigest(), "cvars"))


def test_an_index_numba_would_read_counts_as_cached(cache):
    index_file(kernel_cache.own_dir())._save_index({key(): "render.inspect_sample-1.py.1.nbc"})
    assert kernel_cache.is_cached("inspect_sample")
    assert not kernel_cache.is_cached("render_rows")


@pytest.mark.parametrize("what", ["another install", "another Python", "another numba", "another CPU",
                                  "older bytecode", "older source"])
def test_an_index_numba_would_not_load_does_not_count(cache, what):
    folder = kernel_cache.own_dir()
    if what == "another install":
        folder = kernel_cache.active_dir() / "kernels_0123456789abcdef0123456789abcdef01234567"
    f = index_file(folder, tag="py39" if what == "another Python" else kernel_cache.PY_TAG)
    if what == "another numba":
        f._version = "0.1.0"
    if what == "older source":
        f._source_stamp = b"another file"
    k = key(magic=("x86_64", "pentium", "") if what == "another CPU" else None,
            code="0" * 64 if what == "older bytecode" else None)
    f._save_index({k: "x.nbc"})
    assert (folder / f"{f._index_name}").exists()
    assert not kernel_cache.is_cached("inspect_sample")


def test_a_broken_index_is_not_cached(cache):
    kernel_cache.own_dir().mkdir(parents=True)
    (kernel_cache.own_dir() / index_file(kernel_cache.own_dir())._index_name).write_bytes(b"\x80garbage")
    assert not kernel_cache.is_cached("inspect_sample")


def test_pruning_removes_only_this_installs_and_this_pythons_older_entries(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    root = kernel_cache.cache_root()
    own, tag = kernel_cache.install_subdir(), kernel_cache.PY_TAG
    files = {
        "mine, older source": root / "0ld50urce000" / own / f"render.render_rows-215.{tag}.nbi",
        "mine, older source, data": root / "0ld50urce000" / own / f"render.render_rows-215.{tag}.1.nbc",
        "mine, older source, lock": root / "0ld50urce000" / own / f"prepare-{tag}-render_rows.lock",
        "another Python's": root / "0ld50urce000" / own / "render.render_rows-215.py39.nbi",
        "another install's": root / "0ld50urce000" / "kernels_0123" / f"render.render_rows-215.{tag}.nbi",
        "another checkout's": root / "07herc0mm17x" / "kernels_4567" / f"render.render_rows-215.{tag}.nbi",
        "mine, this source": kernel_cache.cache_dir() / own / f"render.render_rows-215.{tag}.nbi",
    }
    for f in files.values():
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text("")
    kernel_cache.prune_stale(keep=kernel_cache.cache_dir())
    gone = {what for what, f in files.items() if not f.exists()}
    assert gone == {"mine, older source", "mine, older source, data", "mine, older source, lock"}


def test_pruning_of_an_only_install_removes_its_empty_folders(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    old = kernel_cache.cache_root() / "0ld50urce000"
    f = old / kernel_cache.install_subdir() / f"render.render_rows-215.{kernel_cache.PY_TAG}.nbi"
    f.parent.mkdir(parents=True)
    f.write_text("")
    kernel_cache.prune_once()
    assert not old.exists()


def test_numba_writes_where_is_cached_looks(cache):
    """The folder is_cached reads is the one numba's own locator writes to."""
    locator = render.inspect_sample._cache._impl.locator
    assert locator.get_suitable_cache_subpath(locator._py_file) == kernel_cache.install_subdir()
    assert numba.__version__ == index_file(kernel_cache.own_dir())._version
    assert os.path.basename(locator._py_file) == "render.py"
