"""Sizes and extreme values (issue 18, item 4; issue 31, item 7): refused up front in one
line that names the option (or the method's limit), with exit status 2 for invalid input
and 3 for valid input beyond the method or the machine; never a traceback, never a silent
run into a memory error.

Each case runs the real command (a subprocess). "Up front" is checked by what the process
did, not by how long it took (issue 30): a refusal before any work loads none of the heavy
layers (the compiled kernels, CasADi, matplotlib); the old code ran for minutes, allocated
petabytes or overflowed with a traceback.
"""

from __future__ import annotations

import pytest
from testkit.cli import run_cli


def cli(*args, cwd=None):
    return run_cli(*args, cwd=cwd), None


def one_line(r) -> str:
    lines = [x for x in r.stderr.splitlines() if "compiling kernels" not in x]
    assert len(lines) == 1, r.stderr
    assert "Traceback" not in r.stderr
    assert r.stdout == ""
    return lines[0]


@pytest.mark.parametrize("argv, words", [
    (["guaranteed", "--r", "0"], ("--r must be in", "(7, 27]")),
    (["guaranteed", "--r", "1000"], ("--r must be in", "(7, 27]")),
    (["validate", "--seed", "-1"], ("--seed", ">= 0")),
    (["montecarlo", "--seed", "-3"], ("--seed",)),
    (["simulate", "--n", "3", "--seed", "-3"], ("--seed",)),
], ids=lambda v: " ".join(v) if isinstance(v, list) else None)
def test_invalid_sizes_refused_at_once(argv, words):
    r, _ = cli(*argv)
    assert r.returncode == 2, r.stderr
    line = one_line(r)
    assert line.startswith("dubins-defense: error: "), line
    for w in words:
        assert w in line, (w, line)
    assert r.heavy() == [], r.heavy()  # refused before any heavy import or work


def test_params_file_table_is_named_as_a_table(tmp_path):
    f = tmp_path / "p.toml"
    f.write_text("[game]\nnu = 0.5\n")
    r, _ = cli("analyze", "--params", str(f))
    assert r.returncode == 2
    line = one_line(r)
    assert "[game] is a table" in line and "top level" in line, line
    assert "must be a number" not in line


@pytest.mark.slow
@pytest.mark.parametrize("argv", [["analyze", "--nu", "1e-12"], ["analyze", "--r-T", "1e300"]],
                         ids=" ".join)
def test_valid_extremes_the_method_cannot_resolve(argv):
    r, _ = cli(*argv)
    assert r.returncode == 3, r.stderr
    line = one_line(r)
    assert line.startswith("dubins-defense: cannot compute: "), line
    assert "samples" in line and "grid method" in line, line


@pytest.mark.parametrize("argv, words", [
    (["montecarlo", "--trials", "100000000", "--mode", "chain"],
     ("--trials x --arrivals", "GiB of memory", "limit")),
    # issue 31, item 7: at the old documented limit ("about 1.16 GiB"), 6 GiB were passed
    (["montecarlo", "--mode", "chain", "--trials", "50000000", "--arrivals", "1"],
     ("50000000 x 1", "GiB of memory")),
    (["montecarlo", "--trials", "1000000000000"], ("--trials x --arrivals", "limit")),
    (["montecarlo", "--trials", "1", "--arrivals", "100000000000"], ("--arrivals", "limit")),
    # within memory, beyond the time budget (one worker playing 3.5e7 games)
    (["montecarlo", "--trials", "35000", "--arrivals", "1000", "--workers", "1"],
     ("would take about", "days", "split the run")),
    (["sweep", "nu=0.5:0.9:100000000"], ("1e+08 grid points", "at most")),
    (["sweep", "nu=0.5:0.9:1000", "omega_D=0.3:1:1000"], ("1e+06 grid points",)),
    (["capture-study", "--eps", "0:0.1:100000000"], ("--eps", "100000000 values")),
    (["validate", "--n", "100000000"], ("--n", "1e+08 cases", "memory")),
    (["validate", "--workers", "40"], ("--workers 40", "core(s)")),
    (["montecarlo", "--workers", "40"], ("--workers 40", "core(s)")),
    (["sweep", "nu=0.5", "--workers", "40"], ("--workers 40", "core(s)")),
    (["simulate", "--n", "100000000"], ("--n", "games", "memory")),
], ids=lambda v: " ".join(v) if isinstance(v, list) else None)
def test_sizes_beyond_memory_or_time_refused_at_once(argv, words, tmp_path):
    """Issue 31, item 7: each of these passed 3 GiB within seconds (or would run for a day);
    now one line, exit 3, saying what the run would need, before any heavy import."""
    r, _ = cli(*argv, cwd=tmp_path)
    assert r.returncode == 3, r.stderr
    line = one_line(r)
    assert line.startswith("dubins-defense: cannot compute: "), line
    for w in words:
        assert w in line, (w, line)
    assert r.heavy() == [], r.heavy()
    assert list(tmp_path.iterdir()) == []  # nothing written
