"""Sizes and extreme values (issue 18, item 4): refused up front in one line that names the
option (or the method's limit), with exit status 2 for invalid input and 3 for valid input
the method cannot resolve; never a traceback, never a silent run into a memory error.

Each case runs the real command (a subprocess) and must answer within its time limit; the
old code ran for minutes, allocated petabytes or overflowed with a traceback.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def cli(*args, timeout=120, cwd=None):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "experiments.cli", *args], capture_output=True,
                       text=True, timeout=timeout, env=env, cwd=cwd or ROOT)
    return r, time.perf_counter() - t0


def one_line(r) -> str:
    lines = [x for x in r.stderr.splitlines() if "compiling kernels" not in x]
    assert len(lines) == 1, r.stderr
    assert "Traceback" not in r.stderr
    assert r.stdout == ""
    return lines[0]


@pytest.mark.parametrize("argv, words", [
    (["montecarlo", "--trials", "100000000", "--mode", "chain"],
     ("--trials x --arrivals", "limit", "GiB")),
    (["montecarlo", "--trials", "1000000000000"], ("--trials x --arrivals", "limit")),
    (["montecarlo", "--trials", "1", "--arrivals", "100000000000"], ("--arrivals", "limit")),
    (["guaranteed", "--r", "0"], ("--r must be in", "(7, 27]")),
    (["guaranteed", "--r", "1000"], ("--r must be in", "(7, 27]")),
    (["validate", "--seed", "-1"], ("--seed", ">= 0")),
    (["montecarlo", "--seed", "-3"], ("--seed",)),
    (["simulate", "--n", "3", "--seed", "-3"], ("--seed",)),
], ids=lambda v: " ".join(v) if isinstance(v, list) else None)
def test_invalid_sizes_refused_at_once(argv, words):
    r, seconds = cli(*argv)
    assert r.returncode == 2, r.stderr
    line = one_line(r)
    assert line.startswith("dubins-defense: error: "), line
    for w in words:
        assert w in line, (w, line)
    assert seconds < 1.5, seconds  # before any heavy import or work


def test_params_file_table_is_named_as_a_table(tmp_path):
    f = tmp_path / "p.toml"
    f.write_text("[game]\nnu = 0.5\n")
    r, _ = cli("analyze", "--params", str(f))
    assert r.returncode == 2
    line = one_line(r)
    assert "[game] is a table" in line and "top level" in line, line
    assert "must be a number" not in line


@pytest.mark.parametrize("argv", [["analyze", "--nu", "1e-12"], ["analyze", "--r-T", "1e300"]],
                         ids=" ".join)
def test_valid_extremes_the_method_cannot_resolve(argv):
    r, seconds = cli(*argv)
    assert r.returncode == 3, r.stderr
    line = one_line(r)
    assert line.startswith("dubins-defense: cannot compute: "), line
    assert "samples" in line and "grid method" in line, line
    assert seconds < 60, seconds
