"""The eps-disk time (reach.dubins.disk) against the word-free OCP with the terminal disk
constraint |x(T) - P|^2 <= eps^2 (ocp.wordfree.solve_disk_wordfree), on every kind of case:
far, near a turning circle, inside one, behind the start, in the disk's reach of the start;
and against the word-seeded OCP with the same constraint (ocp.solve.solve_to_disk) on a
seeded sample of each regime."""

from __future__ import annotations

import numpy as np
import pytest

from ocp.solve import solve_to_disk as ocp_disk
from ocp.wordfree import DISCRETISATION_BOUND, solve_disk_wordfree
from ocp.words import disk_seeds, first_entry, point_seeds
from reach.dubins import solve_to_point as cf_point
from reach.dubins.disk import solve_to_disk

CASES = {
    "far": ((0.0, 0.0, 0.0), (6.0, 3.0), 0.3, 1.0),
    "far_global": ((1.0, -2.0, 2.0), (-4.0, 5.0), 0.5, 2.0),
    "near_left": ((0.0, 0.0, 0.0), (0.5, 1.2), 0.3, 1.0),
    "near_right": ((0.0, 0.0, 0.0), (1.8, -1.5), 0.5, 1.0),
    "on_circle": ((0.0, 0.0, 0.0), (1.0, 1.0), 0.2, 1.0),
    "inside_left": ((0.0, 0.0, 0.0), (-0.2, 1.3), 0.2, 1.0),
    "inside_right_R2": ((0.0, 0.0, 0.5), (0.3, -1.0), 0.4, 2.0),
    "behind": ((0.0, 0.0, 0.0), (-1.0, 0.5), 0.2, 1.0),
    "behind_far": ((0.0, 0.0, 0.0), (-3.0, -0.4), 0.6, 1.0),
    "close_ahead": ((0.0, 0.0, 0.0), (0.3, 0.05), 0.1, 1.0),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(CASES))
def test_closed_form_against_ocp(name):
    start, P, eps, R = CASES[name]
    ocp = solve_disk_wordfree(start, P, eps, R)
    assert ocp.success, ocp.message
    t = float(solve_to_disk(start, P, R, eps).length)
    # the OCP's path is feasible: never (beyond IPOPT's tolerance) below the minimum, and at
    # most its discretisation gap above it
    assert ocp.time >= t - 1e-7 * max(t, 1.0), (ocp.time, t)
    assert ocp.time <= t * (1 + DISCRETISATION_BOUND) + 1e-9, (ocp.time, t)


# ------------------------------------------------------------------ the word-seeded OCP

def regime_sample(regime, k, seed):
    """k seeded disks (start, centre, eps, R) of one regime, start frame in radii rotated
    and scaled to a random global frame: "far" (the disk misses both turning disks),
    "near" (it meets one, the centre outside both circles), "inside" (the centre inside
    one), "straight_edge" (eps within 1 % of the centre path's straight part)."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < k:
        R = rng.uniform(0.5, 3.0)
        start = np.r_[rng.uniform(-10, 10, 2), rng.uniform(-np.pi, np.pi)]
        x, y = rng.uniform(-4.0, 4.0, 2)
        e = rng.uniform(0.02, 1.2)
        d = min(np.hypot(x, y - 1), np.hypot(x, y + 1))
        if regime == "straight_edge":
            sol = cf_point(np.zeros(3), np.array([x, y]), 1.0)
            if not (str(sol.words).endswith("S") and sol.segments[1] > 0.05):
                continue
            e = float(sol.segments[1]) * (1 + rng.uniform(-0.01, 0.01))
        ok = {"far": d > 1 + e, "near": 1 < d <= 1 + e, "inside": d < 1,
              "straight_edge": d > 1}[regime]
        if not ok or np.hypot(x, y) <= 1.05 * e:
            continue
        c, s = np.cos(start[2]), np.sin(start[2])
        P = start[:2] + R * np.array([c * x - s * y, s * x + c * y])
        out.append((start, P, e * R, R))
    return out


@pytest.mark.parametrize("regime", ["far", "near", "inside", "straight_edge"])
def test_word_seeded_ocp_agrees_with_the_closed_form(regime):
    for start, P, eps, R in regime_sample(regime, 5, seed=21):
        res = ocp_disk(start, P, eps, 1.0, 1.0 / R)
        assert res.success, res.message
        t = float(solve_to_disk(start, P, R, eps).length)
        assert res.kind == "disk" and res.target == (*map(float, P), eps)
        # collocation noise only: the OCP path is within 1e-7 of the disk (replayed)
        assert abs(res.time - t) <= 1e-6 * t, (regime, res.time, t, res.seed)
        end = res.states[-1]
        assert np.hypot(*(end[:2] - P)) <= eps + 1e-6 * R


def test_word_seeded_ocp_fails_as_a_failure_never_a_number():
    # a time bound below the minimum time: the NLP is infeasible, no seed converges
    res = ocp_disk((0.0, 0.0, 0.0), (-1.0, 0.5), 0.2, 1.0, 1.0, t_max=0.1)
    assert not res.success and np.isnan(res.time) and res.status == "no_seed_converged"


@pytest.mark.parametrize("bad", [0.0, -0.1, float("nan"), 5.0])
def test_word_seeded_ocp_rejects_a_bad_eps(bad):
    with pytest.raises(ValueError, match="eps"):
        ocp_disk((0.0, 0.0, 0.0), (3.0, 0.0), bad, 1.0, 1.0)


def test_first_entry_is_the_first_point_within_eps():
    rng = np.random.default_rng(3)
    for _ in range(40):
        start = (0.0, 0.0, float(rng.uniform(-np.pi, np.pi)))
        P = rng.uniform(-4, 4, 2)
        eps = float(rng.uniform(0.05, 1.0))
        if np.hypot(*P) <= eps:
            continue
        for sd in point_seeds(start, P, 1.0):
            cut = first_entry(sd.path, P, eps)
            s = np.linspace(0.0, cut.length, 2001)
            dist = np.hypot(*(sd.path.at(s)[:, :2] - P).T)
            assert abs(dist[-1] - eps) <= 1e-9  # ends on the circle (the centre is on it)
            assert np.all(dist[:-1] > eps - 1e-9)  # and is outside before
        assert disk_seeds(start, P, eps, 1.0)  # at least one seed


@pytest.mark.parametrize("regime", ["far", "near", "inside", "straight_edge"])
def test_word_free_ocp_agrees_on_each_regime(regime):
    for start, P, eps, R in regime_sample(regime, 2, seed=22):
        ocp = solve_disk_wordfree(start, P, eps, R)
        assert ocp.success, ocp.message
        t = float(solve_to_disk(start, P, R, eps).length)
        assert t * (1 - 1e-7) <= ocp.time <= t * (1 + DISCRETISATION_BOUND) + 1e-9, (
            regime, ocp.time, t)


def test_word_free_refinement_keeps_the_coarse_path_in_the_disk():
    # validate --n 1000 --seed 0, case 139: the coarse search found the optimum, and its
    # refinement, blended onto the centre, converged to a path 59 % longer
    start = (11.325410014199148, -25.023543078973297, -2.249536009319695)
    P, eps, R = (18.439087800616367, -20.412166828429644), 0.521229664132392, 1 / 0.9874137924
    t = float(solve_to_disk(start, P, R, eps).length)
    res = solve_disk_wordfree(start, P, eps, R, seed=139)
    assert res.success and t * (1 - 1e-7) <= res.time <= t * (1 + DISCRETISATION_BOUND)
