"""Tests for experiments.simulation.montecarlo: both modes against the Markov analysis; seeding."""

from __future__ import annotations

import math

import numpy as np
import pytest

from experiments.present import to_json
from experiments.simulation.montecarlo import run_montecarlo, trial_uniforms
from reach.game.analysis import analyze
from reach.game.chain_sampling import outcomes_from_uniforms
from reach.params import GameParams

PAPER = GameParams.paper()


@pytest.fixture(scope="module")
def head_on():
    return analyze(PAPER, "head-on")["head-on"]


@pytest.fixture(scope="module")
def trajectory_mc(head_on):
    return run_montecarlo(PAPER, "head-on", trials=40, arrivals=60, seed=0,
                          mode="trajectory", workers=1, result=head_on)


@pytest.fixture(scope="module")
def chain_mc(head_on):
    return run_montecarlo(PAPER, "head-on", trials=2000, arrivals=200, seed=0,
                          mode="chain", result=head_on)


def _within_3_se(mc):
    diff = np.abs(mc.empirical_mean - mc.theory)
    return diff <= 3.0 * mc.stderr + 1e-9


@pytest.mark.slow
@pytest.mark.parametrize("which", ["trajectory_mc", "chain_mc"])
def test_empirical_mean_within_3_standard_errors_at_every_n(which, request, head_on):
    mc = request.getfixturevalue(which)
    n = np.arange(1, mc.percentage.shape[1] + 1)
    np.testing.assert_allclose(mc.theory, head_on.chain.percentage(n), rtol=1e-14)
    assert mc.percentage_inf == pytest.approx(head_on.chain.percentage_inf, rel=1e-14)
    ok = _within_3_se(mc)
    z = mc.z_scores()
    assert ok.all(), (np.flatnonzero(~ok) + 1, z[~ok])
    # the comparison is not vacuous: the standard errors are small against the signal
    assert np.all(mc.stderr[1:] > 0)
    assert np.max(mc.stderr[9:]) < 5.0


def test_trajectory_mode_first_game_and_conditional_capture_rate(trajectory_mc, head_on):
    """p1* = 1 head-on: every first intruder is captured; after a capture the rate is p2*."""
    assert head_on.p1 == 1.0
    assert trajectory_mc.violations == 0
    caps = trajectory_mc.captures
    assert caps[:, 0].all()
    after_capture = caps[:, 1:][caps[:, :-1]]
    after_breach = caps[:, 1:][~caps[:, :-1]]
    p2 = head_on.p2
    se = math.sqrt(p2 * (1 - p2) / after_capture.size)
    assert abs(after_capture.mean() - p2) <= 3 * se, (after_capture.mean(), p2, se)
    assert after_breach.all()  # from the centre the whole circle is guarded


def test_chain_mode_is_the_chain_on_the_trial_uniforms(head_on):
    mc = run_montecarlo(PAPER, "head-on", trials=30, arrivals=40, seed=9, mode="chain",
                        result=head_on)
    us = np.array(trial_uniforms(9, 30, 40))
    np.testing.assert_array_equal(mc.captures, outcomes_from_uniforms(us, mc.p1, mc.p2))
    n = np.arange(1, 41)
    np.testing.assert_allclose(mc.percentage, 100 * np.cumsum(mc.captures, 1) / n)


def test_workers_do_not_change_the_result(head_on):
    kw = dict(trials=6, arrivals=12, seed=3, mode="trajectory", result=head_on)
    one = run_montecarlo(PAPER, "head-on", workers=1, **kw)
    two = run_montecarlo(PAPER, "head-on", workers=2, **kw)
    np.testing.assert_array_equal(one.captures, two.captures)
    np.testing.assert_array_equal(one.percentage, two.percentage)
    assert one.violations == two.violations == 0
    assert to_json(one) == to_json(two)


def test_trial_i_does_not_depend_on_the_number_of_trials(head_on):
    kw = dict(seed=4, mode="trajectory", workers=1, result=head_on)
    small = run_montecarlo(PAPER, "head-on", trials=3, arrivals=8, **kw)
    big = run_montecarlo(PAPER, "head-on", trials=5, arrivals=10, **kw)
    np.testing.assert_array_equal(small.captures, big.captures[:3, :8])


@pytest.mark.parametrize("mode,trials,arrivals", [("trajectory", 4, 10), ("chain", 50, 50)])
def test_same_seed_same_result_other_seed_differs(mode, trials, arrivals, head_on):
    kw = dict(trials=trials, arrivals=arrivals, mode=mode, workers=1, result=head_on)
    a = run_montecarlo(PAPER, "head-on", seed=11, **kw)
    b = run_montecarlo(PAPER, "head-on", seed=11, **kw)
    c = run_montecarlo(PAPER, "head-on", seed=12, **kw)
    np.testing.assert_array_equal(a.captures, b.captures)
    assert to_json(a) == to_json(b)
    assert not np.array_equal(a.captures, c.captures)
    assert c.seed == 12 and a.seed == 11


@pytest.mark.parametrize("name", ["trials", "arrivals"])
@pytest.mark.parametrize("bad", [0, -1, 2.5, True, "3"])
def test_invalid_counts_raise_naming_the_parameter(name, bad, head_on):
    kw = {"trials": 2, "arrivals": 2, name: bad}
    for mode in ("chain", "trajectory"):
        with pytest.raises(ValueError, match=name):
            run_montecarlo(PAPER, "head-on", mode=mode, workers=1, result=head_on, **kw)


def test_invalid_mode_and_workers(head_on):
    with pytest.raises(ValueError, match="mode"):
        run_montecarlo(PAPER, trials=2, arrivals=2, mode="markov", result=head_on)
    with pytest.raises(ValueError, match="workers"):
        run_montecarlo(PAPER, trials=2, arrivals=2, workers=0, result=head_on)


def test_json_lists_indexed_by_n_and_no_repeated_constant(chain_mc):
    js = to_json(chain_mc)
    for key in ("empirical_mean", "stderr", "theory"):
        assert len(js[key]) == 200
    assert js["trials"] == 2000 and js["arrivals"] == 200 and js["mode"] == "chain"
    assert js["percentage_inf"] == chain_mc.percentage_inf  # once, not once per n (issue 30)
    # no list in the record repeats one value throughout (a constant belongs once)
    assert not [k for k, v in js.items() if isinstance(v, list) and len(v) > 1
                and len(set(v)) == 1], js.keys()
    assert js["empirical_mean"] == chain_mc.empirical_mean.tolist()


def test_pointwise_reading_trajectory_mode_never_captures():
    pw = analyze(PAPER, "pointwise")["pointwise"]
    mc = run_montecarlo(PAPER, "pointwise", trials=3, arrivals=10, seed=0, workers=1, result=pw)
    assert mc.p1 == 0.0
    assert not mc.captures.any()
    np.testing.assert_array_equal(mc.theory, 0.0)
