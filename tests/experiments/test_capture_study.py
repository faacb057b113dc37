"""Issue 21's study: the capture radius as a sweep axis, the capture-radius study, its figure."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from experiments.present import capture_study_to_json, format_capture_study, to_json, to_text
from experiments.studies.capture_study import run_capture_study
from experiments.studies.sweep import SweepSpec, evaluate_point, point_key
from paper_figures.capture_plot import capture_figure
from reach.params import GameParams

ROOT = Path(__file__).resolve().parents[2]
PAPER = GameParams.paper()


def _head_on_r(eps):
    return PAPER.r_T - (PAPER.rho_A + PAPER.nu * eps) / (1 + PAPER.nu)


def test_capture_radius_is_sweepable_and_point_keys_keep_eps_0():
    spec = SweepSpec((("capture_radius", (0.0, 0.5)),), checks=False)
    pts = spec.points()
    assert [p["capture_radius"] for p in pts] == [0.0, 0.5]
    old = {k: v for k, v in pts[0].items() if k != "capture_radius"}
    assert point_key(pts[0], spec.readings, False) == point_key(old, spec.readings, False)
    assert point_key(pts[1], spec.readings, False) != point_key(pts[0], spec.readings, False)
    row = evaluate_point(pts[1], ("head-on",), checks=False)
    assert row["status"] == "ok", row
    assert row["head-on.r_D_star"] == pytest.approx(_head_on_r(0.5), abs=1e-12)
    bad = evaluate_point({**pts[1], "capture_radius": 3.0}, ("head-on",), checks=False)
    assert bad["status"] == "invalid" and "capture_radius" in bad["reason"]


@pytest.mark.slow
def test_sweep_cli_over_capture_radius(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.run([sys.executable, "-m", "experiments.cli", "sweep",
                           "capture_radius=0:1:3", "--no-checks", "--reading", "head-on",
                           "--workers", "1", "--out", str(tmp_path / "sw"), "--json"],
                          capture_output=True, text=True, timeout=900, env=env)
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout)
    assert out["computed"] == 3 and out["errors"] == 0 and out["invalid"] == 0
    with open(out["table"], newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [float(r["capture_radius"]) for r in rows] == [0.0, 0.5, 1.0]
    for r in rows:
        eps = float(r["capture_radius"])
        assert float(r["head-on.r_D_star"]) == pytest.approx(_head_on_r(eps), abs=1e-12)


@pytest.fixture(scope="module")
def study():
    return run_capture_study([0.0, 0.05])


@pytest.mark.slow
def test_study_rows(study):
    r0, r1 = study.rows
    assert r0["margin"] == pytest.approx(0.2242796441665309, abs=1e-9)  # point capture
    assert 0.0 < r1["margin"] < r0["margin"]
    assert r1["head-on.r_D"] == pytest.approx(_head_on_r(0.05), abs=1e-12)
    assert r1["pointwise.r_D"] < r0["pointwise.r_D"]
    assert study.threshold is None  # no sign change on this grid
    text = format_capture_study(study)
    assert "0.050" in text and "threshold" in text
    assert to_text(study) == text and to_json(study) == capture_study_to_json(study)


@pytest.mark.slow
def test_study_json_and_figure(study, tmp_path):
    data = json.loads(json.dumps(capture_study_to_json(study), allow_nan=False))
    data["threshold"] = 0.04  # the figure draws what it is given
    fig = capture_figure(data)
    assert len(fig.axes) == 6  # five quantities and the legends' panel
    fig.savefig(tmp_path / "c.png")
    assert (tmp_path / "c.png").stat().st_size > 10_000
