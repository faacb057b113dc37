"""Tests for reach.dubins.given_length.path_of_length: Dubins paths of an exactly prescribed length.

Every returned path is checked by integrating its segments twice: with the path's own
``at`` (the compiled kernel) and with the closed-form oracle ``endpoint`` of
``tests/reach/conftest.py``, which does not call :mod:`reach`. Refusals are checked against
an independent witness construction (a straight prefix followed by a shortest tail, the
whole path verified by integration), so a refused length that is in fact feasible is
caught.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.dubins import length_to_pose, path_to_pose
from reach.dubins.given_length import path_of_length

TWO_PI = 2.0 * math.pi
TOL = 1e-9


def _random_case(rng):
    radius = float(rng.uniform(0.5, 3.0))
    start = np.r_[rng.uniform(-10, 10, 2), rng.uniform(-math.pi, math.pi)]
    goal = np.r_[rng.uniform(-10, 10, 2), rng.uniform(-math.pi, math.pi)]
    return start, goal, radius


def _check_exact(path, start, goal, radius, length, oracles):
    """The path is a valid Dubins path from start to the pose goal of the given length."""
    assert path is not None
    assert tuple(path.start) == pytest.approx(tuple(start), abs=0.0)
    assert path.radius == radius
    assert len(path.word) == len(path.segments) >= 1
    assert set(path.word) <= set("LSR"), path.word
    assert min(path.segments) >= 0.0, path.segments
    assert all(math.isfinite(s) for s in path.segments)
    assert abs(path.length - length) <= TOL, (path.length, length)
    assert abs(sum(path.segments) - length) <= TOL
    for end in (path.at(path.length), oracles.endpoint(start, path.word, path.segments, radius)):
        pos = math.hypot(end[0] - goal[0], end[1] - goal[1])
        head = abs(math.remainder(float(end[2] - goal[2]), TWO_PI))
        assert pos <= TOL, (pos, path.word, path.segments)
        assert head <= TOL, (head, path.word, path.segments)


# ----------------------------------------------------------------------- exact lengths
def _generic_cases(n=240, seed=20240605):
    rng = np.random.default_rng(seed)
    cases = []
    for i in range(n):
        start, goal, radius = _random_case(rng)
        circle = TWO_PI * radius
        if i % 8 == 0:
            extra = 0.0  # exactly the shortest
        elif i % 8 == 1:
            extra = float(rng.integers(1, 6)) * circle  # whole loops only
        elif i % 8 == 2:
            extra = float(rng.uniform(0.0, 1e-3))  # barely longer
        else:
            extra = float(rng.uniform(0.0, 5.0 * circle))
        cases.append((start, goal, radius, extra))
    return cases


def test_path_of_length_successes_are_exact(oracles):
    """Random poses, L = shortest + extra, extra in [0, 5 * 2 pi R]: every path is exact."""
    n_ok = 0
    refused = []
    for start, goal, radius, extra in _generic_cases():
        shortest = path_to_pose(start, goal, radius).length
        length = shortest + extra
        res = path_of_length(start, goal, radius, length)
        if not res.success:
            # a refusal is never a plausible path
            assert res.path is None and math.isnan(res.error) and res.message
            refused.append((start, goal, radius, length))
            continue
        n_ok += 1
        assert res.error <= TOL
        assert res.family in ("shortest", "loiter-L", "loiter-R", "straight")
        _check_exact(res.path, start, goal, radius, length, oracles)
        if extra == 0.0:
            assert res.family == "shortest"
    # some lengths are genuinely infeasible (bounded-curvature paths between nearby poses
    # have a gap in their lengths), but the construction must cover the vast majority
    assert n_ok >= 0.95 * len(_generic_cases()), (n_ok, len(refused))


@pytest.mark.parametrize("delta", [1e-6, 0.5, "half", "all"])
def test_lengths_below_the_shortest_are_refused(delta):
    rng = np.random.default_rng(3)
    for _ in range(20):
        start, goal, radius = _random_case(rng)
        shortest = path_to_pose(start, goal, radius).length
        if delta == "half":
            length = 0.5 * shortest
        elif delta == "all":
            length = -1.0
        else:
            length = shortest - delta
        res = path_of_length(start, goal, radius, length)
        assert not res.success
        assert res.path is None
        assert math.isnan(res.error)
        assert "below the shortest" in res.message


def test_length_within_tol_of_the_shortest_gives_the_shortest(oracles):
    start, goal, radius = (1.0, -2.0, 0.4), (4.0, 3.0, -2.0), 1.3
    shortest = path_to_pose(start, goal, radius)
    for length in (shortest.length, shortest.length + 5e-10, shortest.length - 5e-10):
        res = path_of_length(start, goal, radius, length)
        assert res.success and res.family == "shortest"
        assert res.path.word == shortest.word
        _check_exact(res.path, start, goal, radius, shortest.length, oracles)


# -------------------------------------------------------- refusals of feasible lengths
# Found by the generic random run above (seed 1 of an exploration, R in [0.5, 3]); each
# has a witness: a straight prefix longer than one loiter circle, then a shortest tail.
# path_of_length scans a straight prefix only up to the remainder after whole loops
# (< 2 pi R), and its loiter families (whole loops first) miss these lengths.
REFUSED_FEASIBLE = [
    ((2.26006602, 8.3459541, -2.89282327), (0.57178527, -0.81328234, -2.74983869),
     2.441707785855745, 60.18282333195945),
    ((-2.3915146, 4.50587876, 0.96676866), (-1.37546502, 7.34641011, 0.83022943),
     2.0828998650913944, 56.08434067674799),
    ((-6.48782472, -8.58099379, -2.67388141), (-8.61819579, -8.20162467, 2.09876792),
     1.0354077158266075, 19.176937942878418),
]


def _straight_prefix_witness(start, goal, radius, length, oracles):
    """A path S(b) + shortest(b) of total ``length``, verified by integration, or None."""
    start = np.asarray(start, float)
    goal = np.asarray(goal, float)

    def total(b):
        b = np.atleast_1d(np.asarray(b, float))
        st = oracles.endpoint(np.broadcast_to(start, (b.size, 3)), "S", b[:, None], radius)
        tail = oracles.ref_word_lengths(st, np.broadcast_to(goal, st.shape), radius).min(1)
        return b + tail

    bs = np.linspace(0.0, length, 4001)
    g = total(bs) - length
    for k in np.flatnonzero((g[:-1] < 0) & (g[1:] >= 0)):
        lo, hi = bs[k], bs[k + 1]
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if mid in (lo, hi):
                break
            if total(mid)[0] - length < 0:
                lo = mid
            else:
                hi = mid
        prefix_end = oracles.endpoint(start, "S", [hi], radius)
        tail = path_to_pose(prefix_end, goal, radius)
        word, segs = "S" + tail.word, (float(hi),) + tuple(tail.segments)
        end = oracles.endpoint(start, word, segs, radius)
        pos = math.hypot(end[0] - goal[0], end[1] - goal[1])
        head = abs(math.remainder(float(end[2] - goal[2]), TWO_PI))
        if abs(sum(segs) - length) <= TOL and pos <= TOL and head <= TOL:
            return word, segs
    return None


@pytest.mark.parametrize("start,goal,radius,length", REFUSED_FEASIBLE)
def test_refused_lengths_have_a_witness(start, goal, radius, length, oracles):
    """The independent construction proves these lengths feasible (checked by integration)."""
    assert length > path_to_pose(start, goal, radius).length
    assert _straight_prefix_witness(start, goal, radius, length, oracles) is not None


@pytest.mark.parametrize("start,goal,radius,length", REFUSED_FEASIBLE)
def test_feasible_lengths_are_constructed(start, goal, radius, length, oracles):
    res = path_of_length(start, goal, radius, length)
    assert res.success, res.message
    _check_exact(res.path, start, goal, radius, length, oracles)


# ------------------------------------------------------------------- start == goal
def test_start_equal_goal_zero_length_and_whole_loops():
    """From a pose back to itself: length 0 (the empty path) and whole loiter circles."""
    start = (1.0, 2.0, 0.7)
    radius = 2.0
    res = path_of_length(start, start, radius, 0.0)
    assert res.success and res.path.length == 0.0
    res = path_of_length(start, start, radius, TWO_PI * radius)  # exactly one loop
    assert res.success
    end = res.path.at(res.path.length)
    assert math.hypot(end[0] - 1.0, end[1] - 2.0) <= TOL


@pytest.mark.parametrize("loops", [0.5, 1.5, 2.5])
def test_start_equal_goal_paths_end_on_the_goal(loops, oracles):
    """From a pose back to itself no length in (0, 2 pi R) exists (Fenchel: a closed curve
    turns by >= 2 pi in total, so its length is >= 2 pi R): refuse it. Longer lengths exist
    (a straight out, then the turn back; its length is continuous in the straight)."""
    start = (1.0, 2.0, 0.7)
    radius = 2.0
    length = loops * TWO_PI * radius
    res = path_of_length(start, start, radius, length)
    if loops < 1:
        assert not res.success  # infeasible (see the test above)
    else:
        assert res.success, res.message  # feasible: a straight, then a loop back
        _check_exact(res.path, start, start, radius, length, oracles)


@pytest.mark.parametrize("d", [0.5, 6.1, 20.0])
def test_root_cause_shortest_path_to_a_pose_directly_behind(d, oracles):
    radius = 1.0
    start, goal = (d, 0.0, 0.0), (0.0, 0.0, 0.0)
    ref = float(oracles.ref_word_lengths(np.array(start), np.array(goal), radius).min())
    assert ref >= TWO_PI * radius  # the oracle: at least one full turn
    assert float(length_to_pose(np.array(start), np.array(goal), radius)) == pytest.approx(ref)
    p = path_to_pose(start, goal, radius)
    end = p.at(p.length)
    assert math.hypot(end[0], end[1]) <= TOL
