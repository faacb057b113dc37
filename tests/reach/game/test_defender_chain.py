"""Tests for reach.game.defender_chain: the chain on the defender's configuration under
an arrival model, against the two-state chain (uniform), a direct simulation of the process
(any law), the trajectory simulator (the moves), and its own grid refinement."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from reach.game import analyze, configuration_chain, simulate
from reach.game.defender_chain import ConfigurationChain, mirrored
from reach.game.defender_chain_sampling import configuration_outcomes, sample_configuration_chain
from reach.game.markov import TwoStateChain
from reach.params.arrivals import UNIFORM, ArrivalModel

VM2 = ArrivalModel.von_mises(0.0, 2.0)
HIST = ArrivalModel.histogram([1, 0, 3, 2, 0.5, 0, 0, 4, 1, 1])
# a made-up geometry whose centre arc is not the whole circle (the centre's heading matters)
# and whose capture arc has two pieces: every part of the kernel is used
SYNTHETIC = dict(arc_centre=((-1.2, 1.2),), arc_capture=((-0.5, 2.0), (2.5, 3.0)),
                 delta=0.3, beta=2.0)
NS = np.array([1, 2, 3, 5, 10, 20, 30])


@functools.cache
def _paper():
    return analyze(reading="head-on")["head-on"]


def _synthetic(law, n_grid=4096, side="ccw"):
    return ConfigurationChain(arrivals=law, n_grid=n_grid, side=side, **SYNTHETIC)


def test_uniform_reproduces_the_two_state_chain_at_the_paper():
    res = _paper()
    chain = configuration_chain(res, UNIFORM, 512)
    n = np.arange(1, 201)
    assert chain.p_start == pytest.approx(res.p1, abs=1e-12)
    assert np.abs(chain.p_circle - res.p2).max() < 1e-12
    assert np.abs(chain.percentage(200) - res.chain.percentage(n)).max() < 1e-12
    assert abs(chain.percentage_inf - res.chain.percentage_inf) < 1e-12


@pytest.mark.parametrize("side", ["ccw", "cw"])
def test_uniform_reproduces_the_two_state_chain_with_a_partial_centre_arc(side):
    chain = _synthetic(UNIFORM, 300, side)
    p1 = 2.4 / (2 * math.pi)
    p2 = 3.0 / (2 * math.pi)
    two = TwoStateChain(p1, p2)
    assert np.abs(chain.p_centre - p1).max() < 1e-12
    assert np.abs(chain.p_circle - p2).max() < 1e-12
    assert np.abs(chain.percentage(60) - two.percentage(np.arange(1, 61))).max() < 1e-12
    assert abs(chain.percentage_inf - two.percentage_inf) < 1e-12


def test_halving_the_spacing_changes_percentage_inf_by_less_than_1e6():
    res = _paper()
    values = [configuration_chain(res, VM2, n).percentage_inf for n in (2048, 4096, 8192, 16384)]
    steps = np.abs(np.diff(values))
    assert steps[-1] < 1e-6, values  # the default grid (16384) against its half
    assert np.all(steps[1:] < steps[:-1]), values  # refinement converges


@pytest.mark.parametrize("law", [VM2, ArrivalModel.von_mises(2.0, 6.0), HIST],
                         ids=["vm2", "vm6", "hist"])
@pytest.mark.parametrize("side", ["ccw", "cw"])
def test_the_kernel_matches_a_direct_simulation_of_the_process(law, side):
    # the oracle: the process with exact angles, the cw side played with the mirrored
    # geometry (the chain uses the mirrored law)
    chain = _synthetic(law, 4096, side)
    s = sample_configuration_chain(chain, int(NS[-1]), 40_000, rng=31)
    mean, se = s.mean()[NS - 1], s.standard_error()[NS - 1]
    theory = chain.percentage(int(NS[-1]))[NS - 1]
    assert np.all(np.abs(mean - theory) <= 3 * se), (mean, theory, se)
    if law.kappa > 5:
        return  # a centre heading that almost never captures: the limit is too far away
    # and the limit: the last 200 of 400 games of 4000 trials, after the transient
    long = sample_configuration_chain(chain, 400, 4000, rng=32).captures[:, 200:].mean(axis=1)
    se_inf = long.std(ddof=1) / math.sqrt(len(long))
    assert abs(100 * long.mean() - chain.percentage_inf) <= 3 * 100 * se_inf


def test_the_direct_simulation_detects_a_wrong_capture_angle():
    # the oracle can fail: a chain whose capture point is off by 0.5 rad is rejected
    law = ArrivalModel.von_mises(0.0, 6.0)
    wrong = ConfigurationChain(arrivals=law, n_grid=2048, side="ccw",
                               **{**SYNTHETIC, "delta": SYNTHETIC["delta"] + 0.5})
    s = sample_configuration_chain(_synthetic(law, 2048), 10, 40_000, rng=5)
    z = (s.mean() - wrong.percentage(10)) / s.standard_error()
    assert np.max(np.abs(z[1:])) > 3


def test_the_moves_are_the_simulators():
    # the chain's geometry (capture at theta + delta, arcs turned, return heading beta)
    # predicts every outcome of the trajectory simulator, game by game
    res = _paper()
    chain = configuration_chain(res, VM2, 64)
    thetas = VM2.sample(40, np.random.default_rng(2)).reshape(4, 10)
    for row, predicted in zip(thetas, configuration_outcomes(chain, thetas), strict=True):
        sim = simulate(row, res.engagement.params, "head-on", result=res)
        assert [g.outcome == "capture" for g in sim.games] == predicted.tolist()
    assert not any(g.violations for g in sim.games)


def test_mirrored_laws():
    assert mirrored(ArrivalModel.von_mises(0.4, 3.0)) == ArrivalModel.von_mises(-0.4, 3.0)
    h = ArrivalModel.histogram([1, 2, 3])
    m = mirrored(h)
    assert m.arc_probability(-1.0, 0.5) == pytest.approx(h.arc_probability(-0.5, 1.0), abs=1e-15)
    assert mirrored(UNIFORM) is UNIFORM


def test_undefined_and_bad_inputs():
    res = analyze(reading="pointwise")["pointwise"]
    with pytest.raises(ValueError, match="no unique capture point"):
        configuration_chain(res, VM2)
    with pytest.raises(ValueError, match="n_grid must be"):
        _synthetic(VM2, 4)
    with pytest.raises(ValueError, match="side must be one of"):
        _synthetic(VM2, 64, "random")
    with pytest.raises(ValueError, match="n_games must be"):
        _synthetic(VM2, 64).percentage(0)
