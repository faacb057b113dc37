"""Tests for experiments.present: the JSON-number rule, dispatch on the result type, the
tables."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from experiments.present import (
    analysis_to_json,
    format_analysis,
    format_montecarlo,
    json_number,
    montecarlo_to_json,
    to_json,
    to_text,
)
from experiments.present.layout import table
from experiments.simulation.montecarlo import run_montecarlo
from reach.dubins import path_to_pose
from reach.game import analyze, simulate
from reach.game.readings import HEAD_ON
from reach.params import GameParams

PAPER = GameParams.paper()


@pytest.fixture(scope="module")
def head_on_analysis():
    return analyze(PAPER, HEAD_ON)


@pytest.mark.parametrize("x, want", [
    (None, None), (float("nan"), None), (float("inf"), None), (-math.inf, None),
    (np.float64("nan"), None), (np.float32(2.5), 2.5), (3, 3.0), (np.int64(-4), -4.0),
    (0.1, 0.1), (-0.0, 0.0),
])
def test_json_number(x, want):
    got = json_number(x)
    assert got == want
    assert got is None or type(got) is float


def test_json_number_refuses_what_float_refuses():
    with pytest.raises(ValueError):
        json_number("abc")
    with pytest.raises(TypeError):
        json_number([1.0])


def test_unknown_type_has_no_presentation():
    with pytest.raises(TypeError, match="object"):
        to_json(object())
    with pytest.raises(TypeError, match="object"):
        to_text(object())


def test_dispatch_is_the_per_type_function(head_on_analysis):
    assert to_json(head_on_analysis) == analysis_to_json(head_on_analysis)
    assert to_text(head_on_analysis) == format_analysis(head_on_analysis)
    rec = to_json(head_on_analysis[HEAD_ON])  # a ReadingResult alone: its record
    assert rec == analysis_to_json(head_on_analysis)["readings"][HEAD_ON]
    assert rec["r_D_star"] == head_on_analysis[HEAD_ON].r_D


def test_analysis_table_has_a_column_per_reading_and_paper_only_for_paper(head_on_analysis):
    lines = to_text(head_on_analysis).splitlines()
    header = next(line for line in lines if line.startswith("quantity"))
    assert header.split() == ["quantity", HEAD_ON, "paper"]
    other = analyze(PAPER.replace(nu=0.6), HEAD_ON)
    header = next(line for line in to_text(other).splitlines() if line.startswith("quantity"))
    assert header.split() == ["quantity", HEAD_ON]


def test_table_aligns_columns_under_a_rule():
    lines = table([("a", "bbb"), ("cccc", "d"), ("", "")])
    assert lines[1] == "----  ---"
    assert lines[0] == "a     bbb"
    assert lines[2] == "cccc  d"
    assert all(line == line.rstrip() for line in lines)


def test_path_json_is_the_path():
    path = path_to_pose((0.0, 0.0, 0.0), (3.0, 4.0, 1.0), 1.0)
    rec = to_json(path)
    assert rec["word"] == path.word and rec["length"] == path.length
    assert rec["segments"] == list(path.segments) and rec["end"] == list(path.end)
    assert rec["final_heading"] == path.end[2]
    assert "length" in to_text(path)


def test_simulation_json_is_strict_json(head_on_analysis):
    sim = simulate([1.1, -2.0], PAPER, HEAD_ON, result=head_on_analysis[HEAD_ON])
    rec = json.loads(json.dumps(to_json(sim), allow_nan=False))
    assert [g["outcome"] for g in rec["games"]] == list(sim.outcomes)
    assert rec["games"][1]["t_engage"] is None  # a breach has no engagement
    assert len(to_text(sim).splitlines()) == 2 + len(sim.games)
    assert repr(sim).startswith(f"Simulation({HEAD_ON}, 2 games: 1 captures, 1 breaches")


def test_montecarlo_with_one_trial_has_no_z(head_on_analysis):
    """One trial: standard error 0, every z undefined; the text says so instead of nan."""
    mc = run_montecarlo(PAPER, HEAD_ON, trials=1, arrivals=5, mode="chain",
                        result=head_on_analysis[HEAD_ON])
    assert np.all(mc.stderr == 0) and np.all(np.isnan(mc.z_scores()))
    assert "max |z| over n: -;" in format_montecarlo(mc)
    rec = montecarlo_to_json(mc)
    assert rec["trials"] == 1 and rec["arrivals"] == 5
    json.dumps(rec, allow_nan=False)
