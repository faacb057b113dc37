"""Trajectory Monte Carlo under a von Mises arrival law against the chain on the defender's
configuration (issue 34's "Done when"): every game played with exact Dubins trajectories,
the angles drawn from the law, the mean capture percentage within 3 standard errors of the
chain's percentage(n) at every n."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from experiments.simulation.montecarlo import run_montecarlo
from reach.game import analyze
from reach.params import GameParams
from reach.params.arrivals import ArrivalModel

VM2 = ArrivalModel.von_mises(0.0, 2.0)


@functools.cache
def _head_on():
    return analyze(GameParams.paper(), "head-on")["head-on"]


def _check(mc):
    z = mc.z_scores()
    ok = np.abs(mc.empirical_mean - mc.theory) <= 3.0 * mc.stderr + 1e-9
    assert ok.all(), (np.flatnonzero(~ok) + 1, z[~ok])
    assert mc.violations == 0
    assert np.all(mc.stderr[1:] > 0)  # not vacuous: the trials differ after game 1
    return z


@pytest.mark.slow
def test_trajectory_monte_carlo_100_x_200_meets_the_von_mises_chain():
    mc = run_montecarlo(GameParams.paper(), "head-on", trials=100, arrivals=200, seed=0,
                        mode="trajectory", workers=2, result=_head_on(), density=VM2)
    _check(mc)
    assert mc.percentage_inf == pytest.approx(84.9448, abs=1e-4)


def test_trajectory_monte_carlo_small_meets_the_von_mises_chain():
    mc = run_montecarlo(GameParams.paper(), "head-on", trials=24, arrivals=40, seed=3,
                        mode="trajectory", workers=1, result=_head_on(), density=VM2,
                        n_grid=4096)
    _check(mc)
    # the check can fail: the same games are far from the uniform law's chain
    uniform = _head_on().chain.percentage(np.arange(1, 41))
    z_uniform = (mc.empirical_mean - uniform)[1:] / mc.stderr[1:]
    assert np.max(np.abs(z_uniform)) > 10
