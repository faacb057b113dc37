"""numba's on-disk cache: in a directory keyed on the kernel sources, never loaded stale.

numba checks a cached function against its own file only: after an edit to a helper in
``reach/dubins/kernels.py``, a cached kernel of another file that calls it (lattice,
breach, guarding, given_length) was loaded stale. :mod:`reach.dubins.jit` puts the cache
in a directory named after a digest of every kernel file; these tests check that through
numba's public behaviour, the stale case in a subprocess on a copy of the package.
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numba
import pytest
from numba.core.registry import CPUDispatcher

from reach.dubins import jit

ROOT = Path(jit.__file__).resolve().parents[2]
_CACHED = re.compile(r"^[^#]*\bcache=True", re.MULTILINE)


def _cached_dispatchers():
    """Every numba dispatcher with an on-disk cache in the modules of the packages."""
    found = {}
    for package in ("reach", "experiments", "ocp", "paper_figures"):
        pkg = importlib.import_module(package)
        names = [package] + [m.name for m in pkgutil.walk_packages(pkg.__path__, f"{package}.")
                             if not m.name.endswith("__main__")]
        for name in names:
            for obj in vars(importlib.import_module(name)).values():
                if isinstance(obj, CPUDispatcher) and obj.stats.cache_path:
                    found[id(obj)] = obj
    return list(found.values())


def test_every_cached_kernel_is_in_a_listed_file_and_the_digest_directory():
    dispatchers = _cached_dispatchers()
    assert len(dispatchers) > 30
    files = set()
    for d in dispatchers:
        rel = Path(d.py_func.__code__.co_filename).resolve().relative_to(ROOT).as_posix()
        files.add(rel)
        assert rel in jit.KERNEL_SOURCES, d.py_func.__qualname__
        assert Path(d.stats.cache_path).is_relative_to(jit.CACHE_DIR), rel
    assert files == set(jit.KERNEL_SOURCES)  # and no file is listed for nothing
    assert numba.config.CACHE_DIR == os.environ["NUMBA_CACHE_DIR"] == str(jit.CACHE_DIR)


def test_every_file_that_mentions_cache_true_is_listed():
    found = set()
    for package in ("reach", "experiments", "ocp", "paper_figures"):
        for path in (ROOT / package).rglob("*.py"):
            if path.name != "jit.py" and _CACHED.search(path.read_text()):
                found.add(path.relative_to(ROOT).as_posix())
    assert found <= set(jit.KERNEL_SOURCES)


def test_an_edit_to_any_kernel_file_changes_the_directory(tmp_path):
    for name in jit.KERNEL_SOURCES:
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(ROOT / name, tmp_path / name)
    before = jit.sources_digest(tmp_path)
    assert before == jit.sources_digest(ROOT)  # the copy hashes as the original
    seen = {before}
    for name in jit.KERNEL_SOURCES:
        path = tmp_path / name
        path.write_text(path.read_text() + "\n# edited\n")
        seen.add(jit.sources_digest(tmp_path))
    assert len(seen) == len(jit.KERNEL_SOURCES) + 1
    assert len({jit.cache_dir(d) for d in seen}) == len(seen)


_PROBE = """
from reach.dubins import given_length
# a cached kernel of given_length.py that calls kernels.py's pose_length
print(repr(given_length._prefix_gap(0.0, 0.0, 0.0, 1, 0.5, 1.0, 3.0, 2.0, 1.0, 0.0)))
"""


def _probe(pkg: Path, cache: Path) -> tuple[float, str]:
    env = {**os.environ, "PYTHONPATH": str(pkg), "NUMBA_CACHE_DIR": str(cache)}
    proc = subprocess.run([sys.executable, "-c", _PROBE], cwd=pkg, env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return float(proc.stdout.split()[-1]), proc.stderr


@pytest.mark.slow
def test_an_edit_to_a_helper_reaches_its_cached_callers_in_other_files(tmp_path):
    """Three processes on a copy of the package: cold (compiles, says so once), warm (loads,
    silent), and after an edit to kernels.py only (the caller in given_length.py must run
    the edited helper, not its cached old copy)."""
    pkg, cache = tmp_path / "pkg", tmp_path / "cache"
    shutil.copytree(ROOT / "reach", pkg / "reach",
                    ignore=shutil.ignore_patterns("__pycache__"))
    cold, err = _probe(pkg, cache)
    assert err.count(jit.NOTICE_START) == 1
    warm, err = _probe(pkg, cache)
    assert warm == cold and jit.NOTICE_START not in err
    kernels = pkg / "reach" / "dubins" / "kernels.py"
    text = kernels.read_text()
    old = "return pose_solve(x0, y0, psi0, radius, x, y, psi)[0]\n"
    assert text.count(old) == 1
    kernels.write_text(text.replace(old, "return 2.0 * " + old.removeprefix("return ")))
    edited, err = _probe(pkg, cache)
    assert jit.NOTICE_START in err  # a new cache (the digest changed): said once more
    assert edited - 0.5 == pytest.approx(2.0 * (cold - 0.5), rel=1e-12)


_OTHER_KERNEL = """
from reach.dubins import kernels
print(repr(kernels.pose_length(0.0, 0.0, 0.0, 1.0, 3.0, 2.0, 1.0)))
"""


@pytest.mark.slow
def test_the_compile_notice_is_given_once_per_cache(tmp_path):
    """A second process compiling another kernel into the same cache says nothing (the
    notice names the module and the cache the first time), one with another cache says it
    again: once per cache, not once per command (issue 30)."""
    cache = tmp_path / "cache"
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache)}
    env.pop(jit.QUIET_ENV, None)
    runs = [subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env,
                           capture_output=True, text=True, timeout=300)
            for code in (_PROBE, _OTHER_KERNEL)]
    assert all(r.returncode == 0 for r in runs), [r.stderr[-2000:] for r in runs]
    first, second = (r.stderr for r in runs)
    assert first.count(jit.NOTICE_START) == 1, first
    assert "reach.dubins.given_length first" in first and jit.COMPILE_SPAN in first
    assert jit.NOTICE_START not in second, second
    assert (jit.cache_dir(jit.sources_digest()).name in first)
    other = subprocess.run([sys.executable, "-c", _OTHER_KERNEL], cwd=ROOT,
                           env={**env, "NUMBA_CACHE_DIR": str(tmp_path / "other")},
                           capture_output=True, text=True, timeout=300)
    assert other.stderr.count(jit.NOTICE_START) == 1, other.stderr
