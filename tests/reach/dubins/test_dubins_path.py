"""DubinsPath: sampled endpoints hit the goal, and at(s) is a unit-speed Dubins motion.

- 2000 seeded random pose cases and 2000 point cases: ``path.sample(step)[-1]`` and
  ``path.end`` are the goal to 1e-9 (position, and heading mod 2 pi; for points the arrival
  heading that ``length_to_point`` reports);
- ``at(s)`` is continuous across the segment joints, moves at unit speed (|d pos / ds| = 1)
  along its heading, and turns at +1/R, 0, -1/R per letter;
- ``sample`` starts at the start, is ordered, includes every joint, ends at the end.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import reach.dubins as D

TWO_PI = 2.0 * math.pi
N_CASES = 2000


def _random_cases(seed: int, n: int):
    rng = np.random.default_rng(seed)
    R = 10 ** rng.uniform(-1, 1, n)
    start = np.column_stack(
        [rng.uniform(-50, 50, n), rng.uniform(-50, 50, n), rng.uniform(-math.pi, math.pi, n)]
    )
    dist = R * np.where(
        rng.uniform(size=n) < 0.6, 4 * np.sqrt(rng.uniform(size=n)), rng.uniform(4, 60, n)
    )
    ang = rng.uniform(-math.pi, math.pi, n)
    goal = np.column_stack(
        [
            start[:, 0] + dist * np.cos(ang),
            start[:, 1] + dist * np.sin(ang),
            rng.uniform(-math.pi, math.pi, n),
        ]
    )
    return start, goal, R


def _check_end(cfg, goal, R, heading=None):
    pos = math.hypot(cfg[0] - goal[0], cfg[1] - goal[1])
    assert pos <= 1e-9 * max(1.0, R), (cfg, goal, pos)
    if heading is not None:
        assert abs(math.remainder(cfg[2] - heading, TWO_PI)) <= 1e-9, (cfg, heading)


def test_sampled_endpoints_hit_pose_goals():
    start, goal, R = _random_cases(21, N_CASES)
    L = D.length_to_pose(start, goal, R)
    rng = np.random.default_rng(22)
    for i in range(N_CASES):
        p = D.path_to_pose(start[i], goal[i], R[i])
        assert abs(p.length - L[i]) <= 1e-12 * max(1.0, L[i])
        _check_end(p.end, goal[i], R[i], goal[i, 2])
        step = float(R[i] * rng.uniform(0.05, 2.0))
        pts = p.sample(step)
        _check_end(pts[-1], goal[i], R[i], goal[i, 2])
        assert np.allclose(pts[0], start[i], rtol=0, atol=1e-12 * max(1, np.abs(start[i]).max()))


def test_sampled_endpoints_hit_points():
    start, goal, R = _random_cases(23, N_CASES)
    pts_goal = goal[:, :2]
    L, h = D.length_to_point(start, pts_goal, R)
    rng = np.random.default_rng(24)
    for i in range(N_CASES):
        p = D.path_to_point(start[i], pts_goal[i], R[i])
        assert abs(p.length - L[i]) <= 1e-12 * max(1.0, L[i])
        _check_end(p.end, pts_goal[i], R[i], h[i])
        pts = p.sample(float(R[i] * rng.uniform(0.05, 2.0)))
        _check_end(pts[-1], pts_goal[i], R[i], h[i])


def _paths(seed: int, n: int):
    start, goal, R = _random_cases(seed, n)
    out = [D.path_to_pose(start[i], goal[i], R[i]) for i in range(n)]
    out += [D.path_to_point(start[i], goal[i, :2], R[i]) for i in range(n)]
    return out


PATHS = _paths(31, 60)


@pytest.mark.parametrize("path", PATHS, ids=lambda p: f"{p.word}")
def test_at_is_continuous_across_joints(path):
    joints = np.cumsum(path.segments)[:-1]
    eps = 1e-9 * path.radius
    for sj in joints:
        a, b, c = path.at(np.array([sj - eps, sj, sj + eps]))
        assert np.hypot(*(a[:2] - b[:2])) <= 1.01 * eps + 1e-12 * path.radius
        assert np.hypot(*(c[:2] - b[:2])) <= 1.01 * eps + 1e-12 * path.radius
        assert abs(a[2] - b[2]) <= 1.01 * eps / path.radius + 1e-12
        assert abs(c[2] - b[2]) <= 1.01 * eps / path.radius + 1e-12


@pytest.mark.parametrize("path", PATHS, ids=lambda p: f"{p.word}")
def test_at_is_unit_speed_dubins_motion(path):
    R = path.radius
    ds = 1e-4 * R
    s0 = 0.0
    for letter, seg in zip(path.word, path.segments, strict=True):
        if seg < 4 * ds:
            s0 += seg
            continue
        s = np.linspace(s0 + ds, s0 + seg - ds, 50)
        a, b = path.at(s - ds / 2), path.at(s + ds / 2)
        mid = path.at(s)
        speed = np.hypot(b[:, 0] - a[:, 0], b[:, 1] - a[:, 1]) / ds
        np.testing.assert_allclose(speed, 1.0, rtol=0, atol=1e-6)
        # moving along the heading
        dirx, diry = (b[:, 0] - a[:, 0]) / ds, (b[:, 1] - a[:, 1]) / ds
        np.testing.assert_allclose(dirx, np.cos(mid[:, 2]), rtol=0, atol=1e-6)
        np.testing.assert_allclose(diry, np.sin(mid[:, 2]), rtol=0, atol=1e-6)
        # turning at the letter's rate
        rate = (b[:, 2] - a[:, 2]) / ds
        k = {"L": 1.0, "S": 0.0, "R": -1.0}[letter]
        np.testing.assert_allclose(rate, k / R, rtol=0, atol=1e-6 / R)
        s0 += seg


@pytest.mark.parametrize("path", PATHS[::6], ids=lambda p: f"{p.word}")
def test_sample_contents(path):
    step = path.radius / 3
    pts = path.sample(step)
    s = np.concatenate([[0.0], np.cumsum(path.segments)])
    # first row the start, every joint present, last row the end
    np.testing.assert_allclose(pts[0], path.start, atol=1e-12 * max(1, np.abs(path.start).max()))
    for sj in s[1:]:
        q = path.at(sj)
        assert np.min(np.hypot(pts[:, 0] - q[0], pts[:, 1] - q[1])) <= 1e-12 * max(1, path.length)
    np.testing.assert_allclose(pts[-1, :2], path.end[:2], atol=1e-12 * max(1, path.length))
    # consecutive samples no farther apart than the step
    gaps = np.hypot(*np.diff(pts[:, :2], axis=0).T)
    assert np.all(gaps <= step + 1e-12)
    assert len(pts) >= math.ceil(path.length / step)


def test_at_clips_and_keeps_shape():
    p = D.path_to_pose((0, 0, 0), (3, 4, 1), 1.0)
    np.testing.assert_allclose(p.at(-1.0), p.at(0.0))
    np.testing.assert_allclose(p.at(p.length + 5), p.at(p.length))
    assert p.at(np.zeros((2, 4))).shape == (2, 4, 3)
    assert p.at(0.5).shape == (3,)


def test_path_object_is_a_frozen_value():
    p = D.path_to_pose((0, 0, 0), (3, 4, 1), 2.0)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.word = "LSL"
    assert p.length == pytest.approx(sum(p.segments), abs=0)
    assert p.time(2.0) == pytest.approx(p.length / 2.0)
    assert p.word in D.POSE_WORDS and len(p.segments) == 3
    q = D.path_to_point((0, 0, 0), (3, 4), 2.0)
    assert q.word in D.POINT_WORDS and len(q.segments) == 2
    sol = D.solve_to_pose((0, 0, 0), (3, 4, 1), 2.0)
    assert D.POSE_WORDS[int(sol.word)] == p.word
    np.testing.assert_allclose(sol.segments, p.segments, rtol=0, atol=0)


@pytest.mark.parametrize("step", [0.0, -1.0, math.nan, math.inf])
def test_sample_rejects_bad_step(step):
    p = D.path_to_pose((0, 0, 0), (3, 4, 1), 1.0)
    with pytest.raises(ValueError, match="step"):
        p.sample(step)
