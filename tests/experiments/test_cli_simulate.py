"""Tests for the `simulate` and `montecarlo` subcommands of the dubins-defense CLI."""

from __future__ import annotations

import json
import math

import pytest

from experiments.cli import main

RECORD_KEYS = {"phi", "outcome", "t_appear", "t_engage", "t_end", "x_engage", "x_end",
               "defender_heading_end", "violations"}


def _run(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def test_simulate_json_paper_example(capsys):
    code, out, err = _run(capsys, ["simulate", "--json"])
    assert code == 0
    data = json.loads(out)
    games = data["games"]
    assert isinstance(games, list) and len(games) == 3
    for rec, phi in zip(games, [1.1, 0.2, -2.0], strict=True):
        assert RECORD_KEYS <= set(rec)
        assert rec["phi"] == pytest.approx(phi, abs=1e-15)
        assert rec["violations"] == []
    assert [g["outcome"] for g in games] == ["capture", "capture", "breach"]
    assert games[0]["t_engage"] == pytest.approx(23.33, abs=0.01)
    assert games[0]["x_engage"] == pytest.approx([3.77, 7.42], abs=0.01)
    assert games[2]["x_end"] == pytest.approx([-4.16, -9.09], abs=0.01)
    assert games[2]["t_engage"] is None and games[2]["x_engage"] is None
    for g, h in zip(games[:-1], games[1:], strict=True):
        assert h["t_appear"] == g["t_end"]
    assert data["reading"] == "head-on"


def test_simulate_explicit_arrivals_match_default(capsys):
    _, out_default, _ = _run(capsys, ["simulate", "--json"])
    code, out, _ = _run(capsys, ["simulate", "--arrivals", "1.1", "0.2", "-2", "--json"])
    assert code == 0
    explicit, default = json.loads(out), json.loads(out_default)
    assert explicit.pop("provenance")["argv"] != default.pop("provenance")["argv"]
    assert explicit == default


@pytest.mark.parametrize("argv,flag", [
    (["simulate", "--arrivals", "nan"], "--arrivals"),
    (["simulate", "--arrivals", "1.1", "inf"], "--arrivals"),
    (["simulate", "--arrivals", "abc"], "--arrivals"),
    (["simulate", "--n", "0"], "--n"),
    (["montecarlo", "--trials", "0"], "--trials"),
    (["montecarlo", "--trials", "-4"], "--trials"),
    (["montecarlo", "--arrivals", "0"], "--arrivals"),
    (["montecarlo", "--arrivals", "2.5"], "--arrivals"),
    (["montecarlo", "--workers", "0"], "--workers"),
])
def test_invalid_input_exit_2_one_line_naming_the_flag(capsys, argv, flag):
    code, out, err = _run(capsys, argv)
    assert code == 2
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert flag in lines[0]


def test_montecarlo_chain_json(capsys):
    argv = ["montecarlo", "--mode", "chain", "--trials", "50", "--arrivals", "20", "--json"]
    code, out, err = _run(capsys, argv)
    assert code == 0
    data = json.loads(out)
    for key in ("empirical_mean", "stderr", "theory"):
        assert isinstance(data[key], list) and len(data[key]) == 20
        assert all(math.isfinite(v) for v in data[key])
    assert data["trials"] == 50 and data["arrivals"] == 20 and data["mode"] == "chain"
    assert data["theory"][0] == pytest.approx(100.0 * data["p1"])
    assert math.isfinite(data["percentage_inf"])  # once (issue 30), not once per n
    # reproducible: same default seed, same numbers (the provenance's time aside)
    code2, out2, _ = _run(capsys, argv)
    again = json.loads(out2)
    assert code2 == 0 and again.pop("provenance")["seed"] == data.pop("provenance")["seed"] == 0
    assert again == data
