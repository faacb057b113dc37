"""The cache locator that makes every cached kernel notice an edit to any kernel file.

Without it, numba's cache checks only a function's own file: after an edit to a helper in
``reach/_kernels.py``, the lane, lattice and breach kernels that call it were loaded stale
from the cache (seen: the lane kernel kept the old ``mod2pi`` while the scalar kernel used
the new one).
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from reach.certify import breach
from reach.certify import lattice as _lattice
from reach.dubins import jit as _numba_cache
from reach.dubins import kernels as _kernels
from reach.dubins import lanes as _lanes
from reach.dubins import separation as _contact

ROOT = Path(_numba_cache.__file__).resolve().parents[2]
_CACHED = re.compile(r"^[^#]*\bcache=True", re.MULTILINE)


def _cached_dispatchers():
    """Every numba dispatcher with an on-disk cache in the modules of the packages (also
    the serial / parallel variants behind reach.dubins.kernels._dispatch)."""
    import importlib
    import pkgutil

    from numba.core.registry import CPUDispatcher

    found = {}
    for package in ("reach", "experiments", "ocp", "paper_figures"):
        pkg = importlib.import_module(package)
        names = [package] + [m.name for m in pkgutil.walk_packages(pkg.__path__, f"{package}.")
                             if not m.name.endswith("__main__")]
        for name in names:
            module = importlib.import_module(name)
            for obj in vars(module).values():
                for d in (obj, getattr(obj, "serial", None), getattr(obj, "parallel", None)):
                    if isinstance(d, CPUDispatcher) and d._cache.__class__.__name__ != "NullCache":
                        found[id(d)] = d
    return list(found.values())


def test_every_cached_kernel_comes_from_a_listed_file_and_uses_the_locator():
    dispatchers = _cached_dispatchers()
    assert len(dispatchers) > 40
    files = set()
    for d in dispatchers:
        rel = Path(d.py_func.__code__.co_filename).resolve().relative_to(ROOT).as_posix()
        files.add(rel)
        assert rel in _numba_cache.KERNEL_SOURCES, d.py_func.__qualname__
        assert isinstance(d._cache._impl.locator, _numba_cache.KernelSourcesLocator), rel
    assert files == set(_numba_cache.KERNEL_SOURCES)  # and no file is listed for nothing


def test_every_file_that_mentions_cache_true_is_listed():
    found = set()
    for package in ("reach", "experiments", "ocp", "paper_figures"):
        for path in (ROOT / package).rglob("*.py"):
            if path.name == "jit.py":
                continue
            if _CACHED.search(path.read_text()):
                found.add(path.relative_to(ROOT).as_posix())
    assert found <= set(_numba_cache.KERNEL_SOURCES)


@pytest.mark.parametrize("dispatcher", [
    _kernels.pose_length_batch.serial, _kernels.point_batch.parallel, _kernels.mod2pi,
    _lanes._lengths_in_lanes, _lanes.point_lanes.serial, _lattice.gate_field.serial,
    breach._score_poses.parallel, _contact.separation_bounds,
], ids=lambda d: d.__qualname__ if hasattr(d, "__qualname__") else str(d))
def test_cached_kernels_use_the_sources_locator(dispatcher):
    assert _numba_cache.INSTALLED
    locator = dispatcher._cache._impl.locator
    assert isinstance(locator, _numba_cache.KernelSourcesLocator)
    inner_stamp, digest = locator.get_source_stamp()
    assert digest == _numba_cache.sources_digest()
    assert inner_stamp == locator._inner.get_source_stamp()


def test_an_edit_to_any_kernel_file_changes_every_stamp(tmp_path, monkeypatch):
    for name in _numba_cache.KERNEL_SOURCES:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / name, tmp_path / name)
    monkeypatch.setattr(_numba_cache, "_ROOT", tmp_path)
    _numba_cache.sources_digest.cache_clear()
    try:
        before = _numba_cache.sources_digest()
        assert before == _digest_of(ROOT)  # the copy hashes as the original
        seen = {before}
        for name in _numba_cache.KERNEL_SOURCES:
            path = tmp_path / name
            path.write_text(path.read_text() + "\n# edited\n")
            _numba_cache.sources_digest.cache_clear()
            seen.add(_numba_cache.sources_digest())
        assert len(seen) == len(_numba_cache.KERNEL_SOURCES) + 1
    finally:
        _numba_cache.sources_digest.cache_clear()


def _digest_of(root: Path) -> str:
    import hashlib

    h = hashlib.sha1()
    for name in _numba_cache.KERNEL_SOURCES:
        h.update(name.encode())
        h.update((root / name).read_bytes())
    return h.hexdigest()


def test_files_outside_the_list_get_numba_s_own_locator(tmp_path):
    def f():
        return 1

    assert _numba_cache.KernelSourcesLocator.from_function(f, str(tmp_path / "x.py")) is None
    assert _numba_cache.KernelSourcesLocator.from_function(f, __file__) is None
    assert _numba_cache.install()  # idempotent
    classes = _numba_cache._locator_classes()
    assert classes.count(_numba_cache.KernelSourcesLocator) == 1
