"""Tests for reach.game.analysis.analyze and its JSON form (experiments.present.analysis_to_json).

p1* and p2* are recomputed from guarding arcs and from dense sampling of tau; the chain's
limit from the stationary distribution of the transition matrix (numpy eigenvectors) and a
seeded Monte Carlo of the game process written here.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from experiments.present import analysis_to_json, format_analysis
from reach.game import PAPER_READINGS as READINGS
from reach.game.analysis import analyze
from reach.game.guarding import engagement_time, guarding_arc
from reach.game.markov import TwoStateChain
from reach.params import GameParams

TWO_PI = 2 * math.pi
N_DENSE = 20_000
PHI = -math.pi + TWO_PI * np.arange(N_DENSE) / N_DENSE
READING_KEYS = {
    "r_D_star", "t_A_star", "p1", "p2", "percentage_inf", "capture_circle_radius", "theta_cap",
    "capture_time", "capture_point_local", "guarding_arc_centre", "note",
}


@pytest.fixture(scope="module")
def paper():
    return analyze(GameParams.paper())


@pytest.fixture(scope="module")
def no_pointwise():
    """A TSR too thin for the pointwise reading: r_max = 17 < pointwise r_D* (C reaches
    12.6 behind the defender), so r_D* and everything after it is undefined."""
    return analyze(GameParams.paper().replace(rho_T=10.0), "pointwise")


def _sampled_fraction(xi, r_D, t_A, omega_D):
    return float(np.mean(engagement_time(np.asarray(xi, float), PHI, r_D, omega_D) <= t_A))


def test_both_readings_present(paper):
    assert tuple(paper.readings) == READINGS == ("pointwise", "head-on")
    for name, r in paper.readings.items():
        assert r.reading == name and paper[name] is r
        assert r.r_D is not None and r.t_A is not None
    coarse = GameParams.paper().replace(omega_A=0.6)  # larger R_A: a cheaper boundary grid
    assert analyze(coarse, "head-on").readings.keys() == {"head-on"}
    with pytest.raises(ValueError, match="reading"):
        analyze(GameParams.paper(), "neither")


@pytest.mark.parametrize("reading", READINGS)
def test_p1_is_centre_guarding_arc_fraction(paper, reading):
    p = paper.params
    r = paper[reading]
    arc = guarding_arc((0.0, 0.0, 0.0), r.r_D, r.t_A, p.omega_D)
    assert r.p1 == pytest.approx(arc.measure / TWO_PI, abs=1e-12)
    assert r.p1 == pytest.approx(_sampled_fraction((0, 0, 0), r.r_D, r.t_A, p.omega_D),
                                 abs=4 / N_DENSE)
    # any heading at the centre gives the same p1 (checked in test_guarding too)
    assert guarding_arc((0.0, 0.0, 2.2), r.r_D, r.t_A, p.omega_D).fraction == pytest.approx(
        r.p1, abs=1e-9)


@pytest.mark.parametrize("reading", READINGS)
def test_p2_is_guarding_arc_fraction_at_capture_state(paper, reading):
    p = paper.params
    r = paper[reading]
    cap = r.capture
    assert cap is not None
    if not cap.unique:
        # a tied minimum (pointwise reading, paper's parameters): p2* is the common minimum
        assert cap.point is None and cap.ranges
        assert r.p2 * TWO_PI == pytest.approx(cap.guarding_measure, abs=1e-12)
        return
    state = (cap.capture_circle_radius, 0.0, -cap.theta_cap)
    arc = guarding_arc(state, r.r_D, r.t_A, p.omega_D)
    assert r.p2 == pytest.approx(arc.fraction, abs=1e-12)
    assert r.p2 == pytest.approx(_sampled_fraction(state, r.r_D, r.t_A, p.omega_D),
                                 abs=4 / N_DENSE)
    # the same as at the capture state itself, (x_cap, psi_cap): rotation by angle(x_cap)
    at_cap = guarding_arc((*cap.point, cap.heading), r.r_D, r.t_A, p.omega_D)
    assert r.p2 == pytest.approx(at_cap.fraction, abs=1e-9)
    assert r.p2 * TWO_PI == pytest.approx(cap.guarding_measure, abs=1e-9)


@pytest.mark.parametrize("reading", READINGS)
def test_percentage_inf_is_chain_limit(paper, reading):
    r = paper[reading]
    p1, p2 = r.p1, r.p2
    m = np.array([[1 - p1, 1 - p2], [p1, p2]])  # column-stochastic (paper's Remark)
    w, v = np.linalg.eig(m)
    if p1 == 0.0:
        eta = np.array([1.0, 0.0])  # absorbed in S1 from the start
    else:
        eta = np.real(v[:, np.argmin(np.abs(w - 1))])
        eta = eta / eta.sum()
    assert r.percentage_inf == pytest.approx(100 * (p1 * eta[0] + p2 * eta[1]), abs=1e-9)
    assert r.chain.percentage(10**7) == pytest.approx(r.percentage_inf, abs=1e-4)
    assert isinstance(r.chain, TwoStateChain)


def test_percentage_matches_monte_carlo_of_the_game(paper):
    """Algorithm 1 of the paper with the head-on reading's p1*, p2*: the defender starts at
    the centre; capture with p1 there, with p2 on the capture circle; a breach resets it."""
    r = paper["head-on"]
    rng = np.random.default_rng(2024)
    trials, games = 40_000, 12
    on_circle = np.zeros(trials, bool)
    captures = np.zeros((games, trials))
    for g in range(games):
        u = rng.random(trials)
        caught = u < np.where(on_circle, r.p2, r.p1)
        captures[g] = caught
        on_circle = caught
    cum = np.cumsum(captures, axis=0) / np.arange(1, games + 1)[:, None] * 100
    for n in (1, 2, 3, 12):
        mean = cum[n - 1].mean()
        se = cum[n - 1].std(ddof=1) / math.sqrt(trials)
        assert abs(r.percentage(n) - mean) <= 4 * max(se, 1e-12), (n, r.percentage(n), mean, se)


def test_json_shape_and_values(paper):
    out = analysis_to_json(paper)
    text = json.dumps(out, allow_nan=False)
    back = json.loads(text)
    assert {"params", "readings"} <= set(back)
    assert back["params"] == GameParams.paper().as_dict()
    assert set(back["readings"]) == set(READINGS)
    for name, rec in back["readings"].items():
        assert READING_KEYS <= set(rec), READING_KEYS - set(rec)
        r = paper[name]
        assert rec["r_D_star"] == r.r_D and rec["t_A_star"] == r.t_A
        assert rec["p1"] == r.p1 and rec["p2"] == r.p2
        assert rec["percentage_inf"] == r.percentage_inf
        if r.capture.unique:
            assert rec["capture_point_local"] == list(r.capture.point)
            assert rec["capture_circle_radius"] == r.capture.capture_circle_radius
            assert rec["theta_cap"] == r.capture.theta_cap
            assert rec["capture_time"] == r.capture.capture_time
        else:  # undefined: null, with the note and the ranges
            assert rec["capture_point_local"] is None and rec["capture_circle_radius"] is None
            assert "not unique" in rec["note"]
            assert set(rec["capture_ranges"]) == {"capture_circle_radius", "theta_cap",
                                                  "capture_time"}
        assert rec["guarding_arc_centre"] == [list(iv) for iv in r.arc_centre.intervals]
        for iv in rec["guarding_arc_centre"]:
            assert len(iv) == 2 and iv[0] < iv[1]
        assert isinstance(rec["note"], str)


def test_json_nulls_with_a_note_where_undefined(no_pointwise):
    out = analysis_to_json(no_pointwise)
    json.dumps(out, allow_nan=False)
    rec = out["readings"]["pointwise"]
    for k in READING_KEYS - {"note"}:
        assert rec[k] is None, k
    assert "undefined" in rec["note"]


def test_human_report_has_both_readings_side_by_side(paper):
    text = format_analysis(paper)
    header = next(line for line in text.splitlines() if line.startswith("quantity"))
    assert "pointwise" in header and "head-on" in header and "paper" in header
    assert "r_D*" in text and "percentage(inf)" in text
