"""Trajectory Monte Carlo against the chain for each pairing of vehicle models (issue 34):
Dubins or holonomic intruder, Dubins or holonomic defender, the paper's other parameters,
head-on reading. The mean capture percentage after n games meets the chain's percentage(n)
within 3 standard errors at every n; where every trial agrees (the standard error 0) the
mean must be the chain's to rounding. A fast variant here, the paper's 100 x 200 marked
slow."""

from __future__ import annotations

import math

import numpy as np
import pytest

from experiments.simulation.montecarlo import run_montecarlo
from reach import GameParams

INF = math.inf
PAIRINGS = {"dubins-dubins": (1.5, 0.5), "holonomic-dubins": (INF, 0.5),
            "dubins-holonomic": (1.5, INF), "holonomic-holonomic": (INF, INF)}


def assert_within_three_standard_errors(mc) -> None:
    gap = np.abs(mc.empirical_mean - mc.theory)
    bad = np.flatnonzero(gap > 3.0 * mc.stderr + 1e-9)
    assert bad.size == 0, (bad + 1, gap[bad], mc.stderr[bad])


def run(pairing: str, trials: int, arrivals: int):
    oa, od = PAIRINGS[pairing]
    p = GameParams.paper().replace(omega_A=oa, omega_D=od)
    return run_montecarlo(p, "head-on", trials=trials, arrivals=arrivals, seed=5, workers=1)


def check_pairing(pairing: str, mc) -> None:
    assert_within_three_standard_errors(mc)
    caps = mc.captures
    assert caps[:, 0].all()  # p1* = 1 in every pairing: the first intruder is captured
    if pairing == "holonomic-dubins":
        # p2* = 0: capture and breach alternate; the intruder's capture point is so far out
        # that the Dubins defender cannot be back at the centre by the next breach (a reset
        # failure the simulator records in every breached game)
        assert mc.p2 == 0.0
        assert not caps[:, 1::2].any() and caps[:, ::2].all()
        assert mc.violations == caps.size // 2
    else:
        # the comparison is not vacuous: the outcomes vary between the trials
        assert 0.0 < mc.p2 < 1.0 and np.all(mc.stderr[2:] > 0)
        assert mc.violations == 0


@pytest.mark.parametrize("pairing", PAIRINGS)
def test_trajectory_monte_carlo_meets_the_chain(pairing):
    check_pairing(pairing, run(pairing, 30, 40))


@pytest.mark.slow
@pytest.mark.parametrize("pairing", PAIRINGS)
def test_trajectory_monte_carlo_meets_the_chain_at_the_papers_size(pairing):
    check_pairing(pairing, run(pairing, 100, 200))


@pytest.mark.parametrize("pairing", ["dubins-holonomic", "holonomic-holonomic"])
def test_a_holonomic_defender_with_a_capture_radius_meets_the_chain(pairing):
    # it stops eps short of the capture point on its straight segment (the field's
    # arrival state); the analysis's p2* is of the defender there
    oa, od = PAIRINGS[pairing]
    p = GameParams.paper().replace(omega_A=oa, omega_D=od, capture_radius=0.1)
    mc = run_montecarlo(p, "head-on", trials=30, arrivals=40, seed=5, workers=1)
    assert_within_three_standard_errors(mc)
    assert mc.violations == 0 and 0.0 < mc.p2 < 1.0
