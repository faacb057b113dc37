"""--capture-radius and the params file key through the real CLI (a subprocess): bad values
give one line on stderr naming capture_radius and exit status 2; a good value is accepted."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def cli(*args: str, cwd=None) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "experiments.cli", *args], capture_output=True,
                          text=True, timeout=600, env=env, cwd=cwd)


@pytest.mark.parametrize("command", [["analyze"], ["check"], ["simulate"], ["montecarlo"],
                                     ["guaranteed"], ["sweep", "nu=0.5"]])
@pytest.mark.parametrize("bad", ["-0.1", "3", "3.5", "nan", "inf"])
def test_bad_flag_rejected(command, bad, tmp_path):
    proc = cli(*command, f"--capture-radius={bad}", cwd=tmp_path)
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and "capture_radius" in lines[0], proc.stderr
    assert list(tmp_path.iterdir()) == []  # nothing written


@pytest.mark.parametrize("bad", ["-0.1", "3.0", "nan"])
def test_bad_params_file_rejected(bad, tmp_path):
    f = tmp_path / "p.toml"
    f.write_text(f"capture_radius = {bad}\n")
    proc = cli("analyze", "--params", str(f))
    assert proc.returncode == 2 and proc.stdout == ""
    lines = proc.stderr.splitlines()
    assert len(lines) == 1 and "capture_radius" in lines[0], proc.stderr


def test_rho_A_bound_follows_the_flag():
    proc = cli("analyze", "--rho-A", "1", "--capture-radius", "1.5")
    assert proc.returncode == 2 and "capture_radius must be < rho_A" in proc.stderr


@pytest.mark.slow
def test_good_value_in_params_file_reaches_the_result(tmp_path):
    f = tmp_path / "p.toml"
    f.write_text("capture_radius = 0.25\n")
    proc = cli("analyze", "--reading", "head-on", "--params", str(f), "--json")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["params"]["capture_radius"] == 0.25
