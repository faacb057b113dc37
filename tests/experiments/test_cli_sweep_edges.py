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
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BASE = ["--no-checks", "--workers", "1"]


def cli(*args, cwd):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
    r = subprocess.run([sys.executable, "-m", "experiments.cli", "sweep", *args, "--quiet"],
                       capture_output=True, text=True, timeout=600, env=env, cwd=cwd)
    return r, None


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    """nu = 0.5, 0.9 into s/: at nu = 0.9 the pointwise r_D* is undefined."""
    cwd = tmp_path_factory.mktemp("sweep")
    r, _ = cli("nu=0.5,0.9", *BASE, "--out", "s", cwd=cwd)
    assert r.returncode == 0, r.stderr
    return cwd, r


@pytest.mark.slow
def test_prints_a_table_of_the_swept_values(swept):
    _, r = swept
    lines = r.stdout.splitlines()
    header = next(x for x in lines if x.split()[:2] == ["nu", "status"])
    assert "head-on r_D*" in header and "pointwise pct(inf)" in header
    rows = lines[lines.index(header) + 1:]
    assert [x.split()[0] for x in rows] == ["0.5", "0.9"]
    assert rows[1].split()[1] == "ok" and rows[1].split()[2] == "-"  # pointwise undefined


@pytest.mark.slow
def test_blank_reading_gives_its_reason(swept):
    cwd, _ = swept
    with open(cwd / "s" / "results.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    row = next(x for x in rows if float(x["nu"]) == 0.9)
    assert row["status"] == "ok" and row["pointwise.r_D_star"] == ""
    assert row["pointwise.note"].strip(), row  # the reason, not a silent blank
    ok = next(x for x in rows if float(x["nu"]) == 0.5)
    assert ok["head-on.r_D_star"] != ""


@pytest.mark.slow
def test_other_grid_in_out_is_refused_unless_overwrite(swept, tmp_path):
    cwd, _ = swept
    manifest = (cwd / "s" / "manifest.json").read_text()
    table = (cwd / "s" / "results.csv").read_text()
    r, _ = cli("nu=0.5,0.7", *BASE, "--out", "s", cwd=cwd)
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
    r, _ = cli("nu=0.5,0.9", "--no-checks", "--scheduler", f"tcp://127.0.0.1:{port}",
               "--out", "s", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(
        f"dubins-defense: error: --scheduler tcp://127.0.0.1:{port}: "), r.stderr
    assert "answered within 3 s" in lines[0]  # the command's own timeout, not the test's
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_two_axis_heatmaps_readable(tmp_path):
    """Issue 18 item 8 (sweep heatmaps): words, not column names; ticks at the sampled
    values; no colour bar for a constant field; no hatching legend under --no-checks; a
    readable size. The command runs for real; the figures are then rebuilt from its output
    (every point reused) to read their texts."""
    r, _ = cli("nu=0.5,0.9", "omega_D=0.5,1", "--reading", "head-on", *BASE, "--out", "s",
               cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    pngs = sorted(p.name for p in (tmp_path / "s" / "heatmaps").iterdir())
    assert "head-on_r_D_star.png" in pngs and not any("note" in p for p in pngs)
    with open(tmp_path / "s" / "heatmaps" / "head-on_percentage_inf.png", "rb") as fh:
        head = fh.read(24)
    width, height = int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")
    assert width >= 700 and height >= 550, (width, height)

    from experiments.studies.sweep import SweepSpec, run_sweep
    from paper_figures.sweep_plot import heatmap_figures
    from reach.params import GameParams

    fixed = tuple((k, v) for k, v in GameParams.paper().as_dict().items()
                  if k not in ("nu", "omega_D"))  # as the command builds it
    spec = SweepSpec((("nu", (0.5, 0.9)), ("omega_D", (0.5, 1.0))), fixed,
                     readings=("head-on",), checks=False)
    res = run_sweep(spec, tmp_path / "s", workers=1)
    assert res.n_reused == 4 and res.n_computed == 0
    figs = heatmap_figures(res)
    for name, fig in figs.items():
        ax = fig.axes[0]
        title = ax.get_title()
        assert "head-on reading" in title and "." not in title.split("\n")[0].split(" (")[0]
        assert "hatched" not in title
        assert [t.get_text() for t in ax.get_xticklabels()] == ["0.5", "0.9"]
        assert [t.get_text() for t in ax.get_yticklabels()] == ["0.5", "1"]
        if "at every defined point" in title:
            assert len(fig.axes) == 1, name  # constant: no colour bar
        else:
            assert len(fig.axes) == 2, name
    assert "at every defined point" in figs["head-on_p1.png"].axes[0].get_title()


@pytest.mark.slow
def test_refusal_is_one_line_without_quiet_too(swept):
    """The start note is printed only once the run starts: a refused --out leaves one line."""
    cwd, _ = swept
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
    r = subprocess.run([sys.executable, "-m", "experiments.cli", "sweep", "nu=0.6,0.7", *BASE,
                        "--out", "s"], capture_output=True, text=True, timeout=300, env=env,
                       cwd=cwd)
    assert r.returncode == 2
    assert len(r.stderr.splitlines()) == 1, r.stderr
