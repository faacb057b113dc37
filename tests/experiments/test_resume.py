"""Every finished unit of work kept (issue 30): validate resumes from its kept cases and an
interrupt never leaves a smaller partial than the one before; capture-study reuses its
kept rows; a folder holding another run's work is refused in one line; and the resumed
output equals a fresh run's. (Ctrl-C of the real commands, then a rerun, is in the
closing note; the slow lane runs guaranteed and analyze --reading all through it.)
"""

from __future__ import annotations

import csv
import json

import pytest

from experiments.cli import main
from experiments.io.checkpoint import STATE_ENV, Checkpoint
from experiments.studies import capture_study
from experiments.studies import validate as validate_study
from reach.params import GameParams


@pytest.fixture(autouse=True)
def state(tmp_path, monkeypatch):
    """Each test's own state folder (the kept work of commands without --out)."""
    monkeypatch.setenv(STATE_ENV, str(tmp_path / "state"))
    return tmp_path / "state"


VALIDATE = ["--n", "8", "--independent", "0", "--disk", "0", "--workers", "1", "--quiet"]


REAL_RUN_CASE = validate_study.run_case


def interrupt_after(monkeypatch, k: int) -> None:
    """Ctrl-C when the run starts its (k+1)-th case (inline: workers 1)."""
    real = REAL_RUN_CASE
    count = {"n": 0}

    def run_case(job):
        if count["n"] == k:
            raise KeyboardInterrupt
        count["n"] += 1
        return real(job)

    monkeypatch.setattr(validate_study, "run_case", run_case)


def rows(path) -> int:
    with open(path, newline="") as fh:
        return len(list(csv.DictReader(fh)))


def test_validate_resumes_and_never_shrinks_its_partial(tmp_path, monkeypatch, capsys):
    """The rerun used to start from case 0, and its own interrupt overwrote an 87-case partial
    with a 12-case one. Now it reuses the kept cases, says how many, and its partial holds
    them all; the resumed report equals an uninterrupted run's."""
    out = tmp_path / "v"
    interrupt_after(monkeypatch, 5)
    assert main(["validate", *VALIDATE, "--out", str(out), "--json"]) == 130
    err = capsys.readouterr().err
    assert "5 of 8 cases finished, kept in" in err
    assert rows(out / "validation_cases.partial.csv") == 5
    interrupt_after(monkeypatch, 1)  # the rerun is stopped sooner than the first run
    assert main(["validate", *VALIDATE, "--out", str(out), "--json"]) == 130
    err = capsys.readouterr().err
    assert "--quiet" in VALIDATE and "resuming" not in err  # quiet: no note
    assert "6 of 8 cases finished" in err
    assert rows(out / "validation_cases.partial.csv") == 6  # never fewer than before
    monkeypatch.undo()
    monkeypatch.setenv(STATE_ENV, str(tmp_path / "state"))
    assert main(["validate", *VALIDATE[:-1], "--out", str(out), "--json"]) == 0
    captured = capsys.readouterr()
    assert "resuming: 6 of 8 cases kept by an interrupted run" in captured.err
    resumed = json.loads(captured.out)
    assert not (out / "validation_cases.partial").exists()  # the whole run: kept work gone
    assert not (out / "validation_cases.partial.csv").exists()
    assert main(["validate", *VALIDATE, "--json"]) == 0  # fresh, without --out
    fresh = json.loads(capsys.readouterr().out)
    assert _results(resumed) == _results(fresh)


def _results(report: dict) -> dict:
    timings = {"wall_time", "cpu_time", "build_time", "median_solve_time", "median_seed_time",
               "provenance", "timings"}

    def strip(x):
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k not in timings}
        return [strip(v) for v in x] if isinstance(x, list) else x

    return strip(report)


def test_a_partial_of_other_inputs_is_refused_in_one_line(tmp_path, capsys):
    out = tmp_path / "v"
    Checkpoint(out / "validation_cases.partial", "validate",
               {"n": 8, "seed": 0, "independent": 0, "knockout": 0, "disk": 0}).save("case-0", 1)
    assert main(["validate", *VALIDATE, "--seed", "1", "--out", str(out)]) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"dubins-defense: error: --out {out}: ")
    assert "seed 0 there, 1 now" in lines[0] and "remove" in lines[0]


def test_capture_study_reuses_its_kept_rows(tmp_path):
    """capture-study threw away finished eps rows on Ctrl-C; rows kept in its store are not
    computed again (here they are made up: reusing them is all the run does)."""
    params = GameParams.paper()
    inputs = {"params": params.as_dict(), "eps": [0.0, 0.1], "r": None, "r_other": None}
    store = Checkpoint(tmp_path / "cs", "capture-study", inputs)
    made_up = [{"eps": e, "margin": -1.0 - e, "family": "x",
                **{f"{r}.{f}": 1.0 for r in ("pointwise", "head-on")
                   for f in capture_study.READING_FIELDS}} for e in (0.0, 0.1)]
    for i, row in enumerate(made_up):
        store.save(f"row-{i}", row)
    again = Checkpoint(tmp_path / "cs", "capture-study", inputs)
    study = capture_study.run_capture_study([0.0, 0.1], params, store=again)
    assert list(study.rows) == made_up and again.reused == 2
    assert study.threshold is None  # no sign change: no bisection was run


def test_capture_study_refuses_what_it_would_ignore_or_misread(capsys):
    """It silently ignored --capture-radius, and printed a margin at --r -5 (issue 31, item
    12); both refused before any work."""
    for argv, words in ((["--capture-radius", "0.1"], "--capture-radius: capture-study sets"),
                        (["--r", "-5"], "--r must be in (r_T - rho_A"),
                        (["--r-other", "100"], "--r-other must be in"),
                        (["--eps", "0:0.2:1"], "one value cannot span")):
        assert main(["capture-study", *argv]) == 2
        lines = capsys.readouterr().err.strip().splitlines()
        assert len(lines) == 1 and words in lines[0], lines


@pytest.mark.slow
@pytest.mark.parametrize("argv, unit, total", [
    (["guaranteed", "--json"], "G0", 4),
    (["analyze", "--reading", "all", "--json"], "pointwise", 3),
], ids=["guaranteed", "analyze-all"])
def test_a_kept_stage_is_reused_and_the_output_is_unchanged(argv, unit, total, state, capsys):
    """The stages of guaranteed and the readings of analyze --reading all: a fresh run, then
    the same run with one stage kept (as an interrupted run leaves it): it says so, reuses
    it, and prints the same result."""
    assert main(argv) == 0
    fresh = json.loads(capsys.readouterr().out)
    from experiments.commands.resume import open_checkpoint
    from reach.game import analyze, head_on, head_on_guaranteed

    params = GameParams.paper()
    if unit == "G0":  # G at r = 0, which the run moves to the engagement's r
        inputs = {"params": params.as_dict(), "r": None, "with_radius": True}
        store = open_checkpoint("guaranteed", inputs)
        store.save("G0", head_on_guaranteed(head_on(params, 0.0)))
    else:
        inputs = {"params": params.as_dict(),
                  "readings": ["pointwise", "head-on", "guaranteed"]}
        store = open_checkpoint("analyze", inputs)
        store.save("pointwise", analyze(params, "pointwise")["pointwise"])
    assert main(argv) == 0
    captured = capsys.readouterr()
    assert f"resuming: 1 of {total}" in captured.err
    assert _results(json.loads(captured.out)) == _results(fresh)
    assert not store.folder.exists()  # the whole run: the kept stages are gone
