"""OCP ground truth vs the closed form (quick, seeded): accuracy, multi-start, failures, adapter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ocp import Mesh, OCPSolveError, OCPTimeField, solve_to_point, solve_to_pose
from ocp.words import point_seeds, pose_seeds
from reach.dubins import DubinsTimeField
from reach.dubins import solve_to_point as cf_point
from reach.dubins import solve_to_pose as cf_pose

PAPER = [(1.0, 0.5), (0.8, 1.5)]  # defender, intruder (GameParams.paper())
TOL = 1e-5


def _global(start, xl, yl, R):
    c, s = math.cos(start[2]), math.sin(start[2])
    return np.array([start[0] + R * (c * xl - s * yl), start[1] + R * (s * xl + c * yl)])


def _point_cases():
    rng = np.random.default_rng(7)
    local = {
        "far": [(8.0, 3.0), (-6.0, -7.0)],
        "near": [(2.5, -1.5), (0.3, 2.6)],
        "inside": [(0.4, 0.6), (0.2, -1.3)],
        "behind": [(-2.0, 0.5), (-0.5, -2.5)],
        "on_circle": [(1.0, 1.0), (0.0, -2.0)],
    }
    cases = []
    for kind, pts in local.items():
        for j, (xl, yl) in enumerate(pts):
            v, w = PAPER[j % 2] if j == 0 else (rng.uniform(0.3, 2), rng.uniform(0.3, 3))
            start = np.r_[rng.uniform(-20, 20, 2), rng.uniform(-math.pi, math.pi)]
            cases.append(pytest.param(start, _global(start, xl, yl, v / w), v, w,
                                      id=f"{kind}{j}"))
    return cases


@pytest.mark.parametrize("start, point, v, w", _point_cases())
def test_point_matches_closed_form(start, point, v, w):
    res = solve_to_point(start, point, v, w)
    t_cf = float(cf_point(start, point, v / w).length) / v
    assert res.success, res.message
    assert abs(res.time - t_cf) <= TOL * t_cf
    assert res.endpoint_error < 1e-6 * max(1.0, v / w)
    assert np.allclose(res.states[-1, :2], point, atol=1e-6 * max(1.0, v / w))
    assert np.all(np.abs(res.controls) <= w * (1 + 1e-9))


@pytest.mark.parametrize("j", range(5))
def test_pose_matches_closed_form(j):
    rng = np.random.default_rng(100 + j)
    v, w = PAPER[j % 2] if j < 2 else (rng.uniform(0.3, 2), rng.uniform(0.3, 3))
    R = v / w
    start = np.r_[rng.uniform(-20, 20, 2), rng.uniform(-math.pi, math.pi)]
    goal = np.r_[start[:2] + rng.uniform(-4 * R, 4 * R, 2), rng.uniform(-7, 7)]
    res = solve_to_pose(start, goal, v, w)
    t_cf = float(cf_pose(start, goal, R).length) / v
    assert res.success, res.message
    assert abs(res.time - t_cf) <= TOL * t_cf
    assert abs(math.sin(0.5 * (res.states[-1, 2] - goal[2]))) < 1e-7


def test_multistart_beats_single_cs_seed_inside_turning_circle():
    start = np.array([1.0, -2.0, 0.7])
    point = _global(start, 0.3, 0.8, 1.0)  # inside the left circle: LS infeasible
    single = solve_to_point(start, point, 1.0, 1.0, seeds=["RS"])
    multi = solve_to_point(start, point, 1.0, 1.0)
    t_cf = float(cf_point(start, point, 1.0).length)
    assert single.success and multi.success
    assert single.time > 1.05 * multi.time
    assert abs(multi.time - t_cf) <= TOL * t_cf
    assert multi.seed.startswith("RL")
    assert len(multi.attempts) > 1


def test_infeasible_time_bound_is_a_failed_result():
    res = solve_to_point((0.0, 0.0, 0.0), (3.0, 1.0), 1.0, 1.0, t_max=2.0)
    assert not res.success
    assert math.isnan(res.time) and math.isnan(res.final_heading)
    assert res.status == "no_seed_converged"
    assert "no seed converged" in res.message
    assert res.states.shape == (0, 3)
    assert all(not a.success for a in res.attempts)


def test_adapter_has_the_closed_form_call_shape():
    ocp_tf, cf_tf = OCPTimeField(0.8, 1.5), DubinsTimeField(0.8, 1.5)
    start = np.array([0.5, -0.2, 0.3])
    pts = np.random.default_rng(1).uniform(-2, 2, (2, 3, 2))
    t_o, h_o = ocp_tf(start, pts)
    t_c, h_c = cf_tf(start, pts)
    assert t_o.shape == t_c.shape == (2, 3) and h_o.shape == h_c.shape
    assert np.allclose(t_o, t_c, rtol=TOL)
    assert np.allclose(np.sin(h_o - h_c), 0.0, atol=1e-5)
    goals = np.array([[1.0, 1.0, 2.0], [-1.0, 0.5, -1.0]])
    assert np.allclose(ocp_tf.to_pose(start, goals), cf_tf.to_pose(start, goals), rtol=TOL)
    assert len(ocp_tf.results) == 2 and not ocp_tf.failures


def test_adapter_failure_policy():
    bad = OCPTimeField(1.0, 1.0, seeds=["LS"])  # the only seed is infeasible inside the circle
    t, h = bad((0.0, 0.0, 0.0), np.array([[0.2, 0.5], [5.0, 0.0]]))
    assert math.isnan(t[0]) and math.isclose(t[1], 5.0, rel_tol=TOL)
    assert len(bad.failures) == 1
    strict = OCPTimeField(1.0, 1.0, seeds=["LS"], on_failure="raise")
    with pytest.raises(OCPSolveError):
        strict((0.0, 0.0, 0.0), np.array([0.2, 0.5]))
    with pytest.raises(ValueError, match="turn_rate"):
        OCPTimeField(1.0, 0.0)


def test_word_seeds_contain_the_closed_form_optimum():
    rng = np.random.default_rng(3)
    for _ in range(200):
        start = np.r_[rng.uniform(-3, 3, 2), rng.uniform(-4, 4)]
        R = rng.uniform(0.3, 3)
        p = start[:2] + rng.uniform(-4 * R, 4 * R, 2)
        best = min(s.path.length for s in point_seeds(start, p, R))
        assert math.isclose(best, float(cf_point(start, p, R).length), rel_tol=1e-9)
        g = np.r_[p, rng.uniform(-7, 7)]
        best = min(s.path.length for s in pose_seeds(start, g, R))
        assert math.isclose(best, float(cf_pose(start, g, R).length), rel_tol=1e-9)


def test_mesh_is_validated():
    with pytest.raises(ValueError, match="degree"):
        Mesh(degree=2)
    with pytest.raises(ValueError, match="scheme"):
        Mesh(scheme="chebyshev")
    res = solve_to_point((0.0, 0.0, 0.0), (2.0, 2.5), 1.0, 1.0, mesh=Mesh(3, 5, "radau"))
    assert res.success and res.mesh == Mesh(3, 5, "radau")
    assert abs(res.time - float(cf_point((0, 0, 0), (2.0, 2.5), 1.0).length)) < 1e-5 * res.time
