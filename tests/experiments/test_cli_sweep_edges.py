"""Sweeps at the edges (issue 18, item 5), the real command as a subprocess: resuming into an
--out that holds another grid is refused unless --overwrite; a blank reading says why in its
``<reading>.note`` column; an unreachable --scheduler is one line within 10 s with nothing
left behind; the text output has a short table of the swept values.
"""

from __future__ import annotations

import csv
import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BASE = ["--no-checks", "--workers", "1"]


def cli(*args, cwd):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "experiments.cli", "sweep", *args, "--quiet"],
                       capture_output=True, text=True, timeout=600, env=env, cwd=cwd)
    return r, time.perf_counter() - t0


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    """nu = 0.5, 0.9 into s/: at nu = 0.9 the pointwise r_D* is undefined."""
    cwd = tmp_path_factory.mktemp("sweep")
    r, _ = cli("nu=0.5,0.9", *BASE, "--out", "s", cwd=cwd)
    assert r.returncode == 0, r.stderr
    return cwd, r


def test_prints_a_table_of_the_swept_values(swept):
    _, r = swept
    lines = r.stdout.splitlines()
    header = next(x for x in lines if x.split()[:2] == ["nu", "status"])
    assert "head-on r_D*" in header and "pointwise pct(inf)" in header
    rows = lines[lines.index(header) + 1:]
    assert [x.split()[0] for x in rows] == ["0.5", "0.9"]
    assert rows[1].split()[1] == "ok" and rows[1].split()[2] == "-"  # pointwise undefined


def test_blank_reading_gives_its_reason(swept):
    cwd, _ = swept
    with open(cwd / "s" / "results.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    row = next(x for x in rows if float(x["nu"]) == 0.9)
    assert row["status"] == "ok" and row["pointwise.r_D_star"] == ""
    assert row["pointwise.note"].strip(), row  # the reason, not a silent blank
    ok = next(x for x in rows if float(x["nu"]) == 0.5)
    assert ok["head-on.r_D_star"] != ""


def test_other_grid_in_out_is_refused_unless_overwrite(swept, tmp_path):
    cwd, _ = swept
    manifest = (cwd / "s" / "manifest.json").read_text()
    table = (cwd / "s" / "results.csv").read_text()
    r, seconds = cli("nu=0.5,0.7", *BASE, "--out", "s", cwd=cwd)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("dubins-defense: error: --out s: ")
    assert "--overwrite" in lines[0] and "nu=0.5,0.9" in lines[0], lines[0]
    assert (cwd / "s" / "manifest.json").read_text() == manifest
    assert (cwd / "s" / "results.csv").read_text() == table
    r, _ = cli("nu=0.5,0.7", *BASE, "--out", "s", "--overwrite", cwd=cwd)
    assert r.returncode == 0, r.stderr
    axes = json.loads((cwd / "s" / "manifest.json").read_text())["spec"]["axes"]
    assert axes == {"nu": [0.5, 0.7]}
    r, _ = cli("nu=0.5,0.7", *BASE, "--out", "s", cwd=cwd)  # the same grid resumes
    assert r.returncode == 0, r.stderr
    assert "reused     2" in r.stdout


def test_unreachable_scheduler_one_line_nothing_left(tmp_path):
    pytest.importorskip("distributed")
    with socket.socket() as s:  # a free port: nothing listens there
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    r, seconds = cli("nu=0.5,0.9", "--no-checks", "--scheduler", f"tcp://127.0.0.1:{port}",
                     "--out", "s", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(
        f"dubins-defense: error: --scheduler tcp://127.0.0.1:{port}: "), r.stderr
    assert seconds < 10, seconds
    assert list(tmp_path.iterdir()) == []
