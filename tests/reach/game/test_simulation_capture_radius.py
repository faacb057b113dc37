"""The simulator with a capture radius eps > 0 (issue 21): capture when the agents' distance
reaches eps, never earlier; Monte Carlo against the chain under each reading, seeded."""

from __future__ import annotations

import math

import numpy as np
import pytest

from experiments.simulation.montecarlo import run_montecarlo
from reach.game import simulate
from reach.game.analysis import analyze
from reach.params import GameParams

EPS = 0.5
PARAMS = GameParams.paper().replace(capture_radius=EPS)


@pytest.fixture(scope="module")
def analysis():
    return analyze(PARAMS)


def test_three_arrivals_capture_at_distance_eps(analysis):
    sim = simulate([1.1, 0.2, -2.0], PARAMS, "head-on", result=analysis["head-on"])
    assert sim.outcomes[:2] == ("capture", "capture")
    for g in sim.games:
        assert g.violations == (), g.violations
        if g.outcome == "capture":
            d_end, a_end = g.defender[-1], g.intruder[-1]
            pd, pa = d_end.at(g.t_end)[:2], a_end.at(g.t_end)[:2]
            assert math.dist(pd, pa) == pytest.approx(EPS, abs=1e-6)
            assert tuple(pa) == pytest.approx(g.x_end, abs=1e-9)  # x_end: the intruder
            assert g.t_end == pytest.approx(g.predicted_capture_time, abs=1e-6)
            # the distance is above eps before (sampled; the simulator checks it exactly)
            ts = np.linspace(g.t_engage, g.t_end - 1e-3, 400)
            gaps = np.linalg.norm(d_end.at(ts)[:, :2] - a_end.at(ts)[:, :2], axis=1)
            assert gaps.min() > EPS


@pytest.mark.slow
@pytest.mark.parametrize("reading", ["head-on", "pointwise"])
def test_montecarlo_agrees_with_the_chain(reading, analysis):
    res = analysis[reading]
    mc = run_montecarlo(PARAMS, reading, trials=40, arrivals=60, seed=21, mode="trajectory",
                        workers=1, result=res)
    assert mc.violations == 0
    diff = np.abs(mc.empirical_mean - mc.theory)
    assert np.all(diff <= 3.0 * mc.stderr + 1e-9), mc.z_scores()
    caps = mc.captures
    if res.p1 == 0.0:
        assert not caps.any()
        return
    after = caps[:, 1:][caps[:, :-1]]
    se = math.sqrt(res.p2 * (1 - res.p2) / after.size)
    assert abs(after.mean() - res.p2) <= 3 * se
    # not vacuous: the point-capture p2* is far outside this band
    p2_point = analyze(GameParams.paper(), reading)[reading].p2
    assert abs(after.mean() - p2_point) > 3 * se
