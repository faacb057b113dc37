"""The lane kernels (:mod:`reach.dubins.lanes`) against the pruned scalar kernels.

The oracles are :func:`reach.dubins.kernels.pose_length_batch` and
:func:`reach.dubins.kernels.point_batch`, which evaluate the words one at a time and skip those
a lower bound excludes; the lane kernels evaluate every word without branches. They share
each word's expressions, so they must agree bit for bit: on random inputs, on the
degenerate configurations (which the lane kernels hand back to the scalar ones), at block
edges, and in both the serial and the parallel variants. Agreement with independent
methods (OMPL; the minimum over final headings) is tested through the public API in
``test_dubins_peer.py`` and ``test_dubins_free_heading.py``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reach.dubins import kernels as K
from reach.dubins import lanes as P


def _scalar(start, goal, radius):
    out = np.empty(len(radius))
    K.pose_length_batch.serial(start, goal, radius, out)
    return out


def _lanes(start, goal, radius, mode="serial"):
    out = np.empty(len(radius))
    getattr(P.pose_length_lanes, mode)(start, goal, radius, out)
    return out


def _flags(start, goal, radius):
    """The lane loop's flags (pairs handed back to the scalar kernel), for one block."""
    n = len(radius)
    rows = [np.ascontiguousarray(a) for a in (*start.T, *goal.T, radius)]
    out = np.empty(n)
    flag = np.empty(n, np.uint8)
    P._lengths_in_lanes(*rows, out, flag)
    return flag.astype(bool)


def _random_pairs(rng, n, side):
    start = np.column_stack([rng.uniform(-50, 50, (n, 2)), rng.uniform(-math.pi, math.pi, n)])
    goal = np.column_stack([start[:, :2] + rng.uniform(-side / 2, side / 2, (n, 2)),
                            rng.uniform(-4 * math.pi, 4 * math.pi, n)])
    radius = np.exp(rng.uniform(math.log(0.2), math.log(5.0), n))
    return start, goal, radius


def _to_global(rng, local, b):
    """Pairs from goals (x, y, b) in the start's frame at unit radius: random start poses
    and radii, goal positions and headings rotated, scaled and translated accordingly."""
    n = len(b)
    start = np.column_stack([rng.uniform(-20, 20, (n, 2)), rng.uniform(-math.pi, math.pi, n)])
    radius = np.exp(rng.uniform(math.log(0.5), math.log(3.0), n))
    c, s = np.cos(start[:, 2]), np.sin(start[:, 2])
    gx = start[:, 0] + radius * (c * local[:, 0] - s * local[:, 1])
    gy = start[:, 1] + radius * (s * local[:, 0] + c * local[:, 1])
    return start, np.column_stack([gx, gy, start[:, 2] + b]), radius


_EPS = np.array([0.0, 1e-15, -1e-15, 1e-10, -1e-10, 1e-9, -1e-9, 1e-6, -1e-6, 1e-4, -1e-4,
                 1e-3, -1e-3])


def _degenerate_local(rng, n_each=300):
    """Goals in the start's frame near every configuration the gate or a tolerance decides:
    b ~ 2 pi k, LSR / RSL centre distance ~ 2, LRL / RLR centre distance ~ 0 and ~ 4, goals
    on a start circle, co-located start and goal."""
    goals = []

    def eps():
        return rng.choice(_EPS, n_each)

    def phi():
        return rng.uniform(-math.pi, math.pi, n_each)

    def heading():
        return rng.uniform(-math.pi, math.pi, n_each)

    # b near a multiple of 2 pi, positions near the start
    b = 2 * math.pi * rng.integers(-2, 3, n_each) + eps()
    goals.append(np.column_stack([rng.uniform(-5, 5, (n_each, 2)), b]))
    # centre of a goal circle at a given offset from a start circle
    for start_centre, goal_side, radius_to in (((0.0, -1.0), +1, 2.0),   # LSR ~ LR
                                               ((0.0, 1.0), -1, 2.0),    # RSL ~ RL
                                               ((0.0, 1.0), -1, 0.0),    # LRL D ~ 0
                                               ((0.0, -1.0), +1, 0.0),   # RLR D ~ 0
                                               ((0.0, 1.0), -1, 4.0),    # LRL D ~ 4
                                               ((0.0, -1.0), +1, 4.0)):  # RLR D ~ 4
        b = heading()
        f = phi()
        rho = radius_to + eps()
        cx = start_centre[0] + rho * np.cos(f)
        cy = start_centre[1] + rho * np.sin(f)
        # the goal circle of side goal_side (-1 left, +1 right) has centre
        # (x, y) + goal_side * (sin b, -cos b)
        x = cx - goal_side * np.sin(b)
        y = cy + goal_side * np.cos(b)
        goals.append(np.column_stack([x, y, b]))
    # goals on a start circle, and at the start itself
    th = phi()
    side = rng.choice([-1.0, 1.0], n_each)
    goals.append(np.column_stack([np.sin(th), side * (1 - np.cos(th)), heading()]))
    goals.append(np.column_stack([rng.choice(_EPS, (n_each, 2)), rng.choice(
        [0.0, 1e-12, -1e-12, math.pi, -math.pi, 2 * math.pi], n_each)]))
    local = np.concatenate(goals)
    return local[:, :2], local[:, 2]


@pytest.mark.parametrize("side", [10.0, 100.0, 1000.0])
def test_lanes_equal_scalar_kernel_on_random_pairs(side):
    rng = np.random.default_rng(int(side))
    start, goal, radius = _random_pairs(rng, 200_000, side)
    ref = _scalar(start, goal, radius)
    np.testing.assert_array_equal(_lanes(start, goal, radius), ref)
    np.testing.assert_array_equal(_lanes(start, goal, radius, "parallel"), ref)


def test_lanes_equal_scalar_kernel_on_degenerate_pairs():
    rng = np.random.default_rng(11)
    local, b = _degenerate_local(rng)
    for _ in range(3):
        start, goal, radius = _to_global(rng, local, b)
        np.testing.assert_array_equal(_lanes(start, goal, radius), _scalar(start, goal, radius))
    # and in the start's own frame, where no rounding moves the configuration off its edge
    n = len(b)
    start = np.zeros((n, 3))
    goal = np.column_stack([local, b])
    radius = np.ones(n)
    np.testing.assert_array_equal(_lanes(start, goal, radius), _scalar(start, goal, radius))


def test_gate_flags_degenerate_pairs_and_few_random_ones():
    """Near b = 2 pi k (within the gate's 1e-4, b not 0 mod 2 pi) every pair whose CCC words
    are feasible is handed back; on random pairs hardly any are."""
    rng = np.random.default_rng(5)
    n = 200
    b = rng.choice([1e-9, -3e-5, -5e-11, 2 * math.pi + 5e-5], n)
    start = np.zeros((n, 3))
    goal = np.column_stack([rng.uniform(-1.5, 1.5, (n, 2)), b])  # both D <= 4 here
    assert _flags(start, goal, np.ones(n)).all()
    s, g, r = _random_pairs(rng, 100_000, 10.0)
    assert _flags(s, g, r).mean() < 1e-3


def test_equal_headings_stay_in_lanes():
    """b = 0 (mod 2 pi) to rounding snaps nothing (snap_turn): such near pairs are not handed
    back for the turn alone, and give the scalar kernel's numbers."""
    rng = np.random.default_rng(6)
    n = 2000
    start = np.column_stack([rng.uniform(-9, 9, (n, 2)), rng.uniform(-math.pi, math.pi, n)])
    goal = np.column_stack([start[:, :2] + rng.uniform(-1.5, 1.5, (n, 2)), start[:, 2]])
    goal[1::2, 2] += 2 * math.pi * rng.choice([-2, -1, 1, 3], n // 2)
    assert _flags(start, goal, np.ones(n)).mean() < 0.01
    goal[:, 2] += 1e-9  # within the gate again
    assert _flags(start, goal, np.ones(n)).all()
    np.testing.assert_array_equal(_lanes(start, goal, np.ones(n)), _scalar(start, goal, np.ones(n)))


def test_headings_beyond_the_branch_free_sincos_range_are_handed_back():
    rng = np.random.default_rng(3)
    n = 1000
    start, goal, radius = _random_pairs(rng, n, 10.0)
    start[:, 2] += 1e6 * rng.choice([-1.0, 1.0], n)
    goal[:, 2] = start[:, 2] + rng.uniform(-math.pi, math.pi, n)
    goal[::2, 2] += 3e5  # b itself beyond the range for half of them
    assert _flags(start, goal, radius).all()
    np.testing.assert_array_equal(_lanes(start, goal, radius), _scalar(start, goal, radius))


@pytest.mark.parametrize("n", [0, 1, P.BLOCK - 1, P.BLOCK, P.BLOCK + 1, 3 * P.BLOCK + 7])
def test_block_edges(n):
    rng = np.random.default_rng(n)
    start, goal, radius = _random_pairs(rng, n, 10.0)
    ref = _scalar(start, goal, radius)
    np.testing.assert_array_equal(_lanes(start, goal, radius), ref)
    np.testing.assert_array_equal(_lanes(start, goal, radius, "parallel"), ref)


_coord = st.one_of(st.floats(-30, 30), st.sampled_from([0.0, 1.0, -1.0, 2.0, -2.0, 4.0]))
_angle = st.one_of(st.floats(-20, 20),
                   st.sampled_from([0.0, math.pi, -math.pi, 2 * math.pi, 1e-12, -1e-12]))


@settings(max_examples=300, deadline=None, derandomize=True)
@given(x0=_coord, y0=_coord, p0=_angle, x1=_coord, y1=_coord, p1=_angle,
       r=st.floats(0.05, 20.0))
def test_lanes_equal_scalar_kernel_on_single_pairs(x0, y0, p0, x1, y1, p1, r):
    start = np.array([[x0, y0, p0]])
    goal = np.array([[x1, y1, p1]])
    radius = np.array([r])
    assert _lanes(start, goal, radius)[0] == _scalar(start, goal, radius)[0]


def test_acos01_lanes_equals_acos01_bit_for_bit():
    import numba as nb

    @nb.njit
    def both(x, a, b):
        for i in range(x.shape[0]):
            a[i] = P.acos01_lanes(x[i])
            b[i] = K.acos01(x[i])

    rng = np.random.default_rng(2)
    x = np.concatenate([rng.uniform(0, 1, 100_000), [0.0, 0.5, np.nextafter(0.5, 1), 1.0,
                                                     np.nextafter(1.0, 0), 5e-324]])
    a = np.empty_like(x)
    b = np.empty_like(x)
    both(x, a, b)
    np.testing.assert_array_equal(a, b)


# ---- free final heading -------------------------------------------------------------


def _point_outputs(kernel, start, point, radius):
    n = len(radius)
    out = (np.empty(n), np.empty(n), np.empty(n, np.int64), np.empty((n, 2)))
    kernel(start, point, radius, *out)
    return out


def _assert_points_equal(start, point, radius):
    ref = _point_outputs(K.point_batch.serial, start, point, radius)
    for mode in ("serial", "parallel"):
        got = _point_outputs(getattr(P.point_lanes, mode), start, point, radius)
        for name, g, r in zip(("length", "heading", "word", "segments"), got, ref, strict=True):
            np.testing.assert_array_equal(g, r, err_msg=f"{name} ({mode})")


def _point_flags(start, point, radius):
    n = len(radius)
    rows = [np.ascontiguousarray(a) for a in (*start.T, *point.T, radius)]
    outs = [np.empty(n), np.empty(n), np.empty(n, np.int64), np.empty(n), np.empty(n)]
    flag = np.empty(n, np.uint8)
    P._points_in_lanes(*rows, *outs, flag)
    return flag.astype(bool)


@pytest.mark.parametrize("side", [3.0, 10.0, 100.0])
def test_point_lanes_equal_scalar_kernel_on_random_points(side):
    rng = np.random.default_rng(int(10 * side))
    start, goal, radius = _random_pairs(rng, 200_000, side)
    _assert_points_equal(start, goal[:, :2].copy(), radius)


def test_point_lanes_equal_scalar_kernel_on_degenerate_points():
    """Points on and near the turning circles (CC's margin and the CS feasibility edge
    included), at the start, and on the circles' axis."""
    rng = np.random.default_rng(17)
    n = 400
    side = rng.choice([-1.0, 1.0], n)
    th = rng.uniform(-math.pi, math.pi, n)
    rho = np.concatenate([1.0 + rng.choice(_EPS, n // 2),
                          math.sqrt(K.CC_MARGIN) * (1.0 + rng.choice(_EPS, n // 2))])
    local = [np.column_stack([rho * np.sin(th), side * (1.0 - rho * np.cos(th))]),
             rng.choice(_EPS, (n, 2)),
             np.column_stack([rng.choice(_EPS, n), rng.choice([2.0, -2.0, 1.0, -1.0], n)])]
    local = np.concatenate(local)
    b = np.zeros(len(local))
    for _ in range(3):
        start, goal, radius = _to_global(rng, local, b)
        _assert_points_equal(start, goal[:, :2].copy(), radius)
    m = len(local)
    _assert_points_equal(np.zeros((m, 3)), local, np.ones(m))


def test_point_flags_inside_the_circles_and_few_far_ones():
    rng = np.random.default_rng(8)
    n = 300
    side = rng.choice([-1.0, 1.0], n)
    th = rng.uniform(-math.pi, math.pi, n)
    rho = rng.uniform(0.0, 0.99, n)  # inside a circle: no CS path, CC needed
    point = np.column_stack([rho * np.sin(th), side * (1.0 - rho * np.cos(th))])
    assert _point_flags(np.zeros((n, 3)), point, np.ones(n)).all()
    # elsewhere only points in or at a circle: a small share, none farther than its margin
    s, g, r = _random_pairs(rng, 100_000, 100.0)
    flagged = _point_flags(s, g[:, :2].copy(), r)
    assert 0 < flagged.mean() < 1e-2
    normal = np.column_stack([-np.sin(s[:, 2]), np.cos(s[:, 2])])
    dist = np.minimum(np.linalg.norm(g[:, :2] - (s[:, :2] + r[:, None] * normal), axis=1),
                      np.linalg.norm(g[:, :2] - (s[:, :2] - r[:, None] * normal), axis=1))
    assert np.all(dist[flagged] <= r[flagged] * (1.0 + 1e-6) + 1e-9)


def test_point_headings_beyond_the_branch_free_sincos_range_are_handed_back():
    rng = np.random.default_rng(4)
    start, goal, radius = _random_pairs(rng, 500, 10.0)
    start[:, 2] += 3e5 * rng.choice([-1.0, 1.0], 500)
    point = goal[:, :2].copy()
    assert _point_flags(start, point, radius).all()
    _assert_points_equal(start, point, radius)


@pytest.mark.parametrize("n", [0, 1, P.BLOCK - 1, P.BLOCK, P.BLOCK + 1, 2 * P.BLOCK + 3])
def test_point_block_edges(n):
    rng = np.random.default_rng(100 + n)
    start, goal, radius = _random_pairs(rng, n, 3.0)
    _assert_points_equal(start, goal[:, :2].copy(), radius)


@settings(max_examples=300, deadline=None, derandomize=True)
@given(x0=_coord, y0=_coord, p0=_angle, x1=_coord, y1=_coord, r=st.floats(0.05, 20.0))
def test_point_lanes_equal_scalar_kernel_on_single_points(x0, y0, p0, x1, y1, r):
    _assert_points_equal(np.array([[x0, y0, p0]]), np.array([[x1, y1]]), np.array([r]))
