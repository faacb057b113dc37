"""Output paths are checked before any work (issue 18, item 2): every ``--out`` and
``--plot`` (and ``guaranteed-study --json``) that cannot be written gives one line naming the
option, exit status 2, in under a second, and creates nothing.

Each case runs the real command as a subprocess; the old code ran the whole computation first
(or made folders, or failed with a traceback on a temporary name).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def cli(*args, cwd):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "experiments.cli", *args], capture_output=True,
                       text=True, timeout=60, env=env, cwd=cwd)
    return r, time.perf_counter() - t0


CASES = [
    (["validate", "--out", "afile"], "--out"),
    (["validate", "--out", "/proc/nope"], "--out"),
    (["figures", "--out", "afile"], "--out"),
    (["figures", "--out", "afile/sub"], "--out"),
    (["sweep", "nu=0.5", "--out", "afile"], "--out"),
    (["simulate", "--plot", "/proc/x.png"], "--plot"),
    (["montecarlo", "--plot", "/proc/x.png"], "--plot"),
    (["simulate", "--plot", "afile"], "--plot"),
    (["simulate", "--plot", "x.txt"], "--plot"),
    (["simulate", "--plot", "missing_dir/x.png"], "--plot"),
    (["simulate", "--plot", "adir"], "--plot"),
    (["guaranteed", "--plot", "g.xyz"], "--plot"),
    (["guaranteed", "--plot", "/proc/g.png"], "--plot"),
    (["guaranteed-study", "--json", "/proc/s.json"], "--json"),
    (["guaranteed-study", "--json", "adir"], "--json"),
]


@pytest.mark.parametrize("argv, option", CASES, ids=lambda c: " ".join(c) if isinstance(c, list)
                         else c)
def test_bad_output_path_refused_at_once(tmp_path, argv, option):
    (tmp_path / "afile").write_text("")
    (tmp_path / "adir").mkdir()
    before = sorted(tmp_path.iterdir())
    r, seconds = cli(*argv, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith(f"dubins-defense: error: {option} "), lines[0]
    assert r.stdout == ""
    assert seconds < 1.5, seconds  # 1 s wanted; slack for a loaded machine's start-up
    assert sorted(tmp_path.iterdir()) == before  # nothing created, no folder made


def test_plot_extension_message_lists_matplotlib_formats(tmp_path):
    from matplotlib.backend_bases import FigureCanvasBase

    r, _ = cli("simulate", "--plot", "x.txt", cwd=tmp_path)
    for ext in FigureCanvasBase.get_supported_filetypes():
        assert f".{ext}" in r.stderr


def test_missing_out_folder_is_created_only_when_writing(tmp_path):
    """A missing --out folder passes the check (the help says it is created) and is made by
    the run that writes into it."""
    r, _ = cli("sweep", "nu=0.5", "--no-checks", "--reading", "head-on", "--workers", "1",
               "--out", "new/sweep", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "new" / "sweep" / "manifest.json").is_file()
