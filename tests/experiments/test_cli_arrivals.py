"""Tests for ``--arrivals-density`` on analyze, simulate and montecarlo: the uniform law
prints what the commands printed before the option existed, another law is said in the
outputs, bad values give one line and exit 2 with nothing written."""

from __future__ import annotations

import contextlib
import io
import json

import numpy as np
import pytest

from experiments.cli import main
from experiments.simulation.montecarlo import run_montecarlo, trial_angles, trial_uniforms
from reach.params.arrivals import ArrivalModel


def _run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(list(argv))
        except SystemExit as exc:  # argparse's own errors
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


def _json(*argv: str) -> dict:
    rc, out, err = _run(*argv, "--json")
    assert rc == 0, err
    data = json.loads(out)
    data.pop("provenance", None)  # the command line and the time differ
    return data


def test_analyze_uniform_prints_exactly_the_output_without_the_option():
    plain = _run("analyze")
    uniform = _run("analyze", "--arrivals-density", "uniform")
    assert plain[0] == uniform[0] == 0
    assert uniform[1] == plain[1] and uniform[2] == plain[2]
    assert _json("analyze", "--arrivals-density", "uniform") == _json("analyze")


def test_analyze_von_mises_says_the_law_and_keeps_the_readings():
    plain = _json("analyze", "--reading", "head-on")
    vm = _json("analyze", "--reading", "head-on", "--arrivals-density", "von-mises", "0",
               "2")
    assert vm["readings"] == plain["readings"]  # r_D*, capture point, arcs: unchanged
    assert vm["arrivals"]["model"] == "von-mises" and vm["arrivals"]["kappa"] == 2.0
    chain = vm["arrival_chains"]["head-on"]
    assert chain["p_first"] == pytest.approx(1.0)
    assert chain["percentage_inf"] == pytest.approx(84.9448, abs=1e-4)
    rc, text, _ = _run("analyze", "--reading", "head-on", "--arrivals-density", "von-mises",
                       "0", "2")
    assert rc == 0 and "von-mises MEAN=0 rad KAPPA=2" in text


def test_simulate_and_montecarlo_uniform_are_unchanged():
    assert _run("simulate", "--n", "6", "--seed", "3") == _run(
        "simulate", "--n", "6", "--seed", "3", "--arrivals-density", "uniform")
    base = ("montecarlo", "--mode", "chain", "--trials", "50", "--arrivals", "20", "--quiet")
    assert _json(*base) == _json(*base, "--arrivals-density", "uniform")
    # and the draws are the former ones: -pi + 2 pi u from each trial's stream
    for a, u in zip(trial_angles(4, 3, 7), trial_uniforms(4, 3, 7), strict=True):
        assert np.array_equal(a, -np.pi + 2 * np.pi * u)


def test_simulate_and_montecarlo_say_the_law(tmp_path):
    rc, text, _ = _run("simulate", "--n", "3", "--arrivals-density", "von-mises", "1", "4")
    assert rc == 0 and text.startswith("arrivals drawn from von-mises MEAN=1 rad KAPPA=4")
    data = _json("simulate", "--n", "3", "--arrivals-density", "von-mises", "1", "4")
    assert data["arrivals"]["mean"] == 1.0
    hist = tmp_path / "h.txt"
    hist.write_text("# bins from 0\n1\n0\n3\n2\n")
    mc = _json("montecarlo", "--mode", "chain", "--trials", "200", "--arrivals", "20",
               "--quiet", "--arrivals-density", "file", str(hist))
    assert mc["arrivals"]["model"] == "histogram"
    assert mc["arrivals"]["probabilities"] == [1 / 6, 0.0, 0.5, 1 / 3]


BAD = [
    (["--arrivals-density", "von-mises", "0", "-1"], "KAPPA must be >= 0"),
    (["--arrivals-density", "von-mises", "0"], "wrong number of values"),
    (["--arrivals-density", "von-mises", "x", "1"], "MEAN must be a number"),
    (["--arrivals-density", "von-mises", "inf", "1"], "MEAN must be finite"),
    (["--arrivals-density", "gaussian", "0", "1"], "unknown model 'gaussian'"),
    (["--arrivals-density", "file", "{missing}"], "cannot read"),
    (["--arrivals-density", "file", "{negative}"], "must be >= 0"),
    (["--arrivals-density", "file", "{nan}"], "must be finite"),
    (["--arrivals-density", "file", "{zero}"], "positive sum"),
    (["--arrivals-density", "file", "{table}"], "wrong shape"),
]


@pytest.mark.parametrize("command", [
    ["analyze"], ["simulate", "--n", "3"],
    ["montecarlo", "--mode", "chain", "--trials", "2", "--arrivals", "3", "--table", "{out}"]])
@pytest.mark.parametrize("flags,message", BAD)
def test_bad_values_one_line_exit_2_nothing_written(tmp_path, command, flags, message):
    files = {"missing": tmp_path / "none.txt", "negative": tmp_path / "neg.txt",
             "nan": tmp_path / "nan.txt", "zero": tmp_path / "zero.txt",
             "table": tmp_path / "table.txt", "out": tmp_path / "out.csv"}
    files["negative"].write_text("1\n-0.5\n")
    files["nan"].write_text("1\nnan\n")
    files["zero"].write_text("0 0 0\n")
    files["table"].write_text("1 2\n3 4\n")
    argv = [a.format(**{k: str(v) for k, v in files.items()}) for a in [*command, *flags]]
    rc, out, err = _run(*argv)
    assert rc == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and message in err, err
    assert not files["out"].exists()


def test_simulate_refuses_a_law_for_given_arrivals():
    rc, out, err = _run("simulate", "--arrivals", "1.0", "--arrivals-density", "von-mises",
                        "0", "1")
    assert rc == 2 and out == "" and "--n draws from" in err


def test_montecarlo_chain_mode_meets_its_theory_under_von_mises():
    mc = run_montecarlo(trials=4000, arrivals=30, seed=8, mode="chain",
                        density=ArrivalModel.von_mises(0.5, 2.0), n_grid=4096)
    z = mc.z_scores()
    assert np.nanmax(np.abs(z)) < 3.5 and mc.density.kappa == 2.0
