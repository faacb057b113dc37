"""Named regression tests for the ways Dubins code is known to fail.

- spurious 2*pi loops at the mod-2*pi wrap (goal heading = start heading +- 1e-15, goals
  straight ahead, goals exactly on a turning circle, goals just behind the start);
- goals on a turning circle with the final heading free (the arc, not arc + 2*pi);
- sqrt/acos arguments at their bounds: end circles tangent (D = 2R, LSR/RSL), CCC end circles
  4R apart, a point 3R from a circle centre (CC), each within and beyond CLIP_TOL;
- co-located start and goal (length 0, or the loop: a closed form derived below);
- radius-vs-curvature unit mistakes;
- a goal directly behind the start with the same heading (once a bug in the LSL/RSR wedge
  test, which gave the straight-ahead length).

Oracles: OMPL (skipped cleanly without it), the shooting brute force of conftest, closed
forms, and explicit feasible paths (upper bounds).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import reach.dubins as D

TWO_PI = 2.0 * math.pi


def _ompl():
    return pytest.importorskip("ompl")


def _assert_path_ends_on(path, goal, R, pos_tol=1e-9, head_tol=1e-9):
    x, y, psi = path.end
    assert math.hypot(x - goal[0], y - goal[1]) <= pos_tol * max(1.0, R), (path, goal)
    if len(goal) == 3:
        assert abs(math.remainder(psi - goal[2], TWO_PI)) <= head_tol, (path, goal)
    last = path.sample(max(path.length, R) / 7)[-1]
    assert math.hypot(last[0] - goal[0], last[1] - goal[1]) <= pos_tol * max(1.0, R)


def _local_to_global(start, R, lx, ly):
    c, s = math.cos(start[2]), math.sin(start[2])
    return start[0] + R * (c * lx - s * ly), start[1] + R * (s * lx + c * ly)


def _pose_with_circle_centre(centre, heading, k, R):
    """The pose of heading ``heading`` whose left (k=+1) / right (k=-1) circle is ``centre``."""
    return (centre[0] + k * R * math.sin(heading), centre[1] - k * R * math.cos(heading), heading)


STARTS = [(0.0, 0.0, 0.0), (1.5, -2.0, 0.7), (-3.0, 4.0, math.pi), (2.0, 1.0, -math.pi / 2)]


# --------------------------------------------------------------------------- the wrap


@pytest.mark.parametrize("h0", [0.0, 1.0, -2.5, math.pi, -math.pi, math.pi - 1e-15, 7.0, 1e3])
@pytest.mark.parametrize(
    "dh",
    [
        0.0,
        1e-15,
        -1e-15,
        1e-13,
        -1e-13,
        1e-12,
        -1e-12,
        TWO_PI,
        -TWO_PI,
        TWO_PI + 1e-15,
        -TWO_PI - 1e-15,
        2 * TWO_PI,
    ],
)
def test_no_spurious_loop_goal_straight_ahead(h0, dh):
    """Goal straight ahead, heading = start heading (+- rounding, +- 2 pi k): the straight."""
    for R in (0.25, 1.0, 4.0):
        for d in (1e-3, 0.5, 1.0, 3.0, 10.0, 1e3):
            s = (1.5, -2.0, h0)
            g = (1.5 + d * math.cos(h0), -2.0 + d * math.sin(h0), h0 + dh)
            L = float(D.length_to_pose(s, g, R))
            assert abs(L - d) <= 1e-9 * max(1.0, d), (s, g, R, L)
            Lp, hp = D.length_to_point(s, g[:2], R)
            assert abs(float(Lp) - d) <= 1e-9 * max(1.0, d)
            assert abs(math.remainder(float(hp) - h0, TWO_PI)) <= 1e-9
    p = D.path_to_pose(s, g, R)
    _assert_path_ends_on(p, g, R)


@pytest.mark.parametrize("k", [1, -1], ids=["left", "right"])
@pytest.mark.parametrize("R", [0.25, 1.0, 4.0])
def test_no_spurious_loop_goal_on_turning_circle(k, R):
    """Goal on a start circle with the tangent heading: never longer than the arc.

    Angles all round the circle, including just ahead of the start (1e-15 .. 1e-6) and just
    behind it (2 pi - 1e-3 .. 2 pi - 1e-9); for arcs up to pi the arc itself is optimal.
    """
    alphas = np.concatenate(
        [
            np.linspace(0, TWO_PI, 73)[1:-1],
            [1e-15, 1e-12, 1e-9, 1e-6, math.pi - 1e-12, math.pi, math.pi + 1e-12],
            TWO_PI - np.array([1e-3, 1e-6, 1e-8, 1e-9]),
        ]
    )
    for s in STARTS:
        for a in alphas:
            psi = s[2] + k * a
            g = (
                s[0] + k * R * (math.sin(psi) - math.sin(s[2])),
                s[1] - k * R * (math.cos(psi) - math.cos(s[2])),
                psi,
            )
            L = float(D.length_to_pose(s, g, R))
            assert L <= a * R + 1e-9 * R, (s, g, R, a, L)
            if a <= math.pi:
                assert abs(L - a * R) <= 1e-9 * R, (s, g, R, a, L)
            _assert_path_ends_on(D.path_to_pose(s, g, R), g, R)


def _on_circle(s, k, a, R, radial=0.0):
    """Point at arc ``a`` along the start's left (k=1) / right (k=-1) circle, moved
    ``radial`` (radii) away from the centre."""
    cx, cy = s[0] - k * R * math.sin(s[2]), s[1] + k * R * math.cos(s[2])
    phi = s[2] - k * math.pi / 2 + k * a  # position angle of the point about the centre
    r = R * (1.0 + radial)
    return (cx + r * math.cos(phi), cy + r * math.sin(phi))


ON_CIRCLE_ARCS = np.concatenate(
    [
        np.linspace(0, TWO_PI, 49)[1:-1],
        [1e-12, 1e-9, 1e-6, math.pi],
        TWO_PI - np.array([1e-3, 1e-6, 1e-8, 1e-9]),
    ]
)


@pytest.mark.parametrize("k", [1, -1], ids=["left", "right"])
@pytest.mark.parametrize("radial", [0.0, 1e-12, -1e-12, 1e-14])
def test_point_on_turning_circle_is_the_arc(k, radial):
    """Free heading, point on a start circle (to within CLIP_TOL): the arc, not arc + 2 pi."""
    for R in (0.25, 4.0):
        for s in STARTS:
            p = [_on_circle(s, k, a, R, radial) for a in ON_CIRCLE_ARCS]
            L, _ = D.length_to_point(s, p, R)
            err = np.abs(L - ON_CIRCLE_ARCS * R)
            assert np.all(err <= 1e-9 * R), (s, R, ON_CIRCLE_ARCS[np.argmax(err)], err.max())
            for q in p[::4]:
                _assert_path_ends_on(D.path_to_point(s, q, R), q, R)


@pytest.mark.parametrize("k", [1, -1], ids=["left", "right"])
def test_point_just_inside_turning_circle_needs_cc(k):
    """1e-6 R inside a circle (beyond CLIP_TOL) the arc is infeasible: a CC path whose
    second arc exceeds pi (the free-heading length jumps at the circle)."""
    R = 1.3
    for s in STARTS:
        for a in np.linspace(0.05, TWO_PI - 0.05, 25):
            p = _on_circle(s, k, a, R, -1e-6)
            path = D.path_to_point(s, p, R)
            assert path.word == ("RL" if k == 1 else "LR"), (s, a, path)
            assert path.segments[1] > math.pi * R
            _assert_path_ends_on(path, p, R)


@pytest.mark.parametrize("k", [1, -1], ids=["left", "right"])
def test_goal_on_turning_circle_agrees_with_ompl(k, oracles):
    _ompl()
    ompl_length = oracles.ompl_length

    R = 1.7
    for s in STARTS:
        for a in np.linspace(math.pi, TWO_PI - 1e-4, 40):
            psi = s[2] + k * a
            g = (
                s[0] + k * R * (math.sin(psi) - math.sin(s[2])),
                s[1] - k * R * (math.cos(psi) - math.cos(s[2])),
                psi,
            )
            L = float(D.length_to_pose(s, g, R))
            assert abs(L - ompl_length(s, g, R)[0]) <= 1e-9 * R, (s, g, a)


def test_goal_just_behind_on_circle_within_snap():
    """Arc within ANGLE_SNAP of 2 pi: either the loop or (snapped) nothing; the path still
    ends on the goal to ANGLE_SNAP * R."""
    R = 2.0
    for s in STARTS:
        for k in (1, -1):
            for eps in (1e-11, 1e-12, 1e-15):
                psi = s[2] + k * (TWO_PI - eps)
                g = (
                    s[0] + k * R * (math.sin(psi) - math.sin(s[2])),
                    s[1] - k * R * (math.cos(psi) - math.cos(s[2])),
                    psi,
                )
                p = D.path_to_pose(s, g, R)
                assert p.length <= TWO_PI * R + 1e-9
                _assert_path_ends_on(p, g, R, pos_tol=2 * D.ANGLE_SNAP, head_tol=2 * D.ANGLE_SNAP)


@pytest.mark.parametrize("d", [0.5, 1.0, 4.0, 100.0])
@pytest.mark.parametrize("dh", [0.0, 1e-13, TWO_PI])
def test_goal_directly_behind_same_heading(d, dh):
    for s in STARTS:
        for R in (1.0, 2.5):
            g = (s[0] - d * math.cos(s[2]), s[1] - d * math.sin(s[2]), s[2] + dh)
            L = float(D.length_to_pose(s, g, R))
            assert abs(L - (d + TWO_PI * R)) <= 1e-9 * max(1.0, d), (s, g, R, L)
            _assert_path_ends_on(D.path_to_pose(s, g, R), g, R)


def test_goal_directly_behind_same_heading_brute_force(oracles):
    """The expected value of the test above, from two independent oracles."""
    s, g, R = (0.0, 0.0, 0.0), (-4.0, 0.0, 0.0), 1.0
    bf, _ = oracles.brute_force_pose(s, g, R)
    assert abs(bf - (4.0 + TWO_PI)) <= 1e-9
    assert abs(oracles.ref_word_lengths(s, g, R).min() - (4.0 + TWO_PI)) <= 1e-9


@pytest.mark.parametrize("offset", [1e-6, -1e-6, 1e-3])
def test_goal_behind_same_heading_off_axis(offset, oracles):
    """Just off the line behind (beyond the wedge tolerance) the loop is found."""
    _ompl()
    ompl_length = oracles.ompl_length

    for s in STARTS:
        d, R = 4.0, 1.0
        c, sn = math.cos(s[2]), math.sin(s[2])
        g = (s[0] - d * c - offset * sn, s[1] - d * sn + offset * c, s[2])
        L = float(D.length_to_pose(s, g, R))
        assert abs(L - ompl_length(s, g, R)[0]) <= 1e-9
        assert L > d + 6.0
        _assert_path_ends_on(D.path_to_pose(s, g, R), g, R)


# --------------------------------------------------------------------------- bounds of sqrt/acos

BOUND_PHIS = np.linspace(-math.pi, math.pi, 12, endpoint=False) + 0.1
BOUND_HEADINGS = (0.3, 2.0, -2.5)
WITHIN_CLIP = (0.0, 1e-13, -1e-13, 1e-12, -1e-12)


def _tangent_goal(s, R, phi, rel, h, word):
    """Goal whose final circle touches the start circle (centre distance 2R (1 + rel))."""
    k1 = 1.0 if word[0] == "L" else -1.0
    dd = 2.0 * (1.0 + rel)
    centre = _local_to_global(s, R, dd * math.cos(phi), k1 + dd * math.sin(phi))
    return _pose_with_circle_centre(centre, s[2] + h, -k1, R)


def _explicit_cc(word, phi, h):
    """(t, q) of the two-arc path through the tangency point, unit radius, local frame."""
    if word == "LSR":
        return (phi + math.pi / 2) % TWO_PI, (phi + math.pi / 2 - h) % TWO_PI
    return (math.pi / 2 - phi) % TWO_PI, (h - phi + math.pi / 2) % TWO_PI


@pytest.mark.parametrize("word", ["LSR", "RSL"])
@pytest.mark.parametrize("rel", WITHIN_CLIP)
def test_tangent_end_circles_inner_tangent_at_bound(word, rel, oracles):
    """D = 2R: the straight of LSR/RSL has zero length; no NaN, no loss of the word."""
    R, s = 1.7, (0.3, -0.2, 0.4)
    for phi in BOUND_PHIS:
        for h in BOUND_HEADINGS:
            g = _tangent_goal(s, R, phi, rel, h, word)
            sol = D.solve_to_pose(s, g, R)
            L = float(sol.length)
            assert np.isfinite(L) and np.all(np.isfinite(sol.segments))
            t, q = _explicit_cc(word, phi, h)
            if rel == 0.0:
                end = oracles.endpoint(s, word, np.array([t * R, 0.0, q * R]), R)
                assert max(oracles.pose_error(end, g)) <= 1e-12
            assert L <= (t + q) * R + 1e-9 * R, (phi, h, L, (t + q) * R)
            _assert_path_ends_on(D.path_to_pose(s, g, R), g, R)


@pytest.mark.parametrize("word", ["LSR", "RSL"])
@pytest.mark.parametrize("rel", [0.0, 1e-12, -1e-12, -1e-6, 1e-6])
def test_tangent_end_circles_agree_with_ompl(word, rel, oracles):
    _ompl()
    ompl_length = oracles.ompl_length

    R, s = 1.7, (0.3, -0.2, 0.4)
    for phi in BOUND_PHIS:
        for h in BOUND_HEADINGS:
            g = _tangent_goal(s, R, phi, rel, h, word)
            L = float(D.length_to_pose(s, g, R))
            assert abs(L - ompl_length(s, g, R)[0]) <= 1e-9 * R, (phi, h)


def _ccc_goal(s, R, phi, rel, h, word):
    """Goal whose final circle is 4R (1 + rel) from the start circle (same turn sense)."""
    k1 = 1.0 if word[0] == "L" else -1.0
    dd = 4.0 * (1.0 + rel)
    centre = _local_to_global(s, R, dd * math.cos(phi), k1 + dd * math.sin(phi))
    return _pose_with_circle_centre(centre, s[2] + h, k1, R)


def _explicit_ccc(word, phi, h):
    """(t, p, q) of the CCC path whose middle circle sits midway (p = pi), unit radius."""
    if word == "RLR":
        return (math.pi / 2 - phi) % TWO_PI, math.pi, (phi + math.pi / 2 - h) % TWO_PI
    return (phi + math.pi / 2) % TWO_PI, math.pi, (h - phi + math.pi / 2) % TWO_PI


@pytest.mark.parametrize("word", ["RLR", "LRL"])
@pytest.mark.parametrize("rel", (0.0, 1e-13, -1e-13, 1e-12))
def test_ccc_end_circles_4R_apart(word, rel, oracles):
    """D = 4R: acos(D / 4R) at its bound, both CCC roots coincide; no NaN."""
    R, s = 1.7, (0.3, -0.2, 0.4)
    for phi in BOUND_PHIS:
        for h in BOUND_HEADINGS:
            g = _ccc_goal(s, R, phi, rel, h, word)
            sol = D.solve_to_pose(s, g, R)
            L = float(sol.length)
            assert np.isfinite(L) and np.all(np.isfinite(sol.segments))
            seg = np.array(_explicit_ccc(word, phi, h))
            if rel == 0.0:
                end = oracles.endpoint(s, word, seg * R, R)
                assert max(oracles.pose_error(end, g)) <= 1e-12
            assert L <= seg.sum() * R + 1e-9 * R
            _assert_path_ends_on(D.path_to_pose(s, g, R), g, R)


@pytest.mark.parametrize("word", ["RLR", "LRL"])
@pytest.mark.parametrize("rel", [0.0, 1e-12, 1e-6])
def test_ccc_end_circles_4R_apart_agree_with_ompl(word, rel, oracles):
    _ompl()
    ompl_length = oracles.ompl_length

    R, s = 1.7, (0.3, -0.2, 0.4)
    for phi in BOUND_PHIS:
        for h in BOUND_HEADINGS:
            g = _ccc_goal(s, R, phi, rel, h, word)
            L = float(D.length_to_pose(s, g, R))
            assert abs(L - ompl_length(s, g, R)[0]) <= 1e-9 * R, (phi, h)


@pytest.mark.parametrize("side", [1.0, -1.0], ids=["left", "right"])
@pytest.mark.parametrize("rel", (0.0, 1e-13, -1e-13, 1e-11, -1e-6))
def test_point_3R_from_circle_centre(side, rel):
    """rho = 3R: the CC acos argument (rho^2 + 3) / 4 rho = 1; and rho = R for LS/RS."""
    R, s = 1.7, (0.3, -0.2, 0.4)
    for phi in np.linspace(-math.pi, math.pi, 24, endpoint=False):
        rho = 3.0 * (1.0 + rel)
        p = _local_to_global(s, R, rho * math.cos(phi), side + rho * math.sin(phi))
        sol = D.solve_to_point(s, p, R)
        L = float(sol.length)
        assert np.isfinite(L) and np.isfinite(sol.heading) and np.all(np.isfinite(sol.segments))
        # at rho = 3R the two-arc path through the touching circle (second arc a half
        # turn) is feasible (a point moved inwards may fall inside the other circle)
        t = ((phi + math.pi / 2) if side > 0 else (math.pi / 2 - phi)) % TWO_PI
        if abs(rel) <= 1e-11:
            assert L <= (t + math.pi) * R + 1e-9 * R
        assert L >= math.dist(s[:2], p) - 1e-12
        Lpose = float(D.length_to_pose(s, (*p, float(sol.heading)), R))
        assert abs(Lpose - L) <= 1e-9 * R
        _assert_path_ends_on(D.path_to_point(s, p, R), p, R)


# --------------------------------------------------------------------------- co-located


def colocated_loop(delta: float, R: float) -> float:
    """Shortest path from (0, 0, 0) to (0, 0, delta), derived by hand.

    The end circles (same sense as the turn, LRL for delta > 0) have centres 2R sin(|d|/2)
    apart; the middle circle touches both, its tangency points are an angle 2 eps apart with
    sin(eps) = sin(|d|/2) / 2, and t = q = |d|/2 - eps, p = 2 pi - 2 eps:
    L = R (2 pi + |d| - 4 asin(sin(|d| / 2) / 2)), |d| = |delta| reduced to [0, pi].
    """
    d = abs(math.remainder(delta, TWO_PI))
    return R * (TWO_PI + d - 4.0 * math.asin(math.sin(d / 2.0) / 2.0))


COLOC_DELTAS = [
    1e-9,
    -1e-9,
    1e-6,
    -1e-6,
    1e-3,
    0.1,
    -0.1,
    1.0,
    -1.0,
    math.pi / 2,
    2.5,
    -3.0,
    math.pi,
    -math.pi,
    TWO_PI - 1e-3,
    1.0 + TWO_PI,
    -1.0 - 2 * TWO_PI,
]


def test_colocated_point_is_zero():
    rng = np.random.default_rng(11)
    for _ in range(20):
        s = (rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-10, 10))
        R = rng.uniform(0.1, 10)
        L, h = D.length_to_point(s, s[:2], R)
        assert float(L) == 0.0
        assert abs(math.remainder(float(h) - s[2], TWO_PI)) <= 1e-12
        p = D.path_to_point(s, s[:2], R)
        assert p.length == 0.0
        _assert_path_ends_on(p, s[:2], R, pos_tol=1e-12)


@pytest.mark.parametrize("dk", [0, 1, -1, 3])
def test_colocated_pose_same_heading_is_zero(dk):
    rng = np.random.default_rng(12 + dk)
    for _ in range(20):
        s = (rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-10, 10))
        g = (s[0], s[1], s[2] + dk * TWO_PI)
        R = rng.uniform(0.1, 10)
        assert float(D.length_to_pose(s, g, R)) == 0.0
        p = D.path_to_pose(s, g, R)
        assert p.length == 0.0
        _assert_path_ends_on(p, g, R, pos_tol=1e-12, head_tol=1e-12)


@pytest.mark.parametrize("delta", COLOC_DELTAS)
@pytest.mark.parametrize("R", [0.25, 1.0, 4.0])
def test_colocated_pose_heading_change_is_the_loop(delta, R):
    for s in STARTS:
        g = (s[0], s[1], s[2] + delta)
        sol = D.solve_to_pose(s, g, R)
        assert abs(float(sol.length) - colocated_loop(delta, R)) <= 1e-9 * R, (s, delta, R)
        d = math.remainder(delta, TWO_PI)
        if 0.05 <= abs(d) <= math.pi - 0.1:  # below, other words tie to O(d^3)
            assert D.POSE_WORDS[int(sol.word)] == ("LRL" if d > 0 else "RLR")
        _assert_path_ends_on(D.path_to_pose(s, g, R), g, R)


@pytest.mark.parametrize("delta", [1e-4, -1e-3, 0.1, -1.0, 2.5, math.pi, -3.0])
def test_colocated_loop_agrees_with_ompl(delta, oracles):
    _ompl()
    ompl_length = oracles.ompl_length

    R, s = 1.3, (0.5, -0.7, 0.9)
    g = (s[0], s[1], s[2] + delta)
    om = ompl_length(s, g, R)[0]
    assert abs(float(D.length_to_pose(s, g, R)) - om) <= 1e-9 * R
    assert abs(colocated_loop(delta, R) - om) <= 1e-9 * R


@pytest.mark.parametrize("delta", [1e-3, 0.7, -2.0, math.pi])
def test_colocated_loop_agrees_with_brute_force(delta, oracles):
    R, s = 1.3, (0.5, -0.7, 0.9)
    g = (s[0], s[1], s[2] + delta)
    bf, _ = oracles.brute_force_pose(s, g, R)
    assert abs(float(D.length_to_pose(s, g, R)) - bf) <= 1e-9 * R
    assert abs(colocated_loop(delta, R) - bf) <= 1e-9 * R


def test_brute_force_oracle_matches_reference_on_random_cases(oracles):
    """The shooting brute force used above agrees with the (d, alpha, beta) reference."""
    rng = np.random.default_rng(14)
    for _ in range(6):
        s = (rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-math.pi, math.pi))
        g = (rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-math.pi, math.pi))
        R = rng.uniform(0.5, 2.0)
        bf, _ = oracles.brute_force_pose(s, g, R)
        ref = oracles.ref_word_lengths(s, g, R).min()
        assert abs(bf - ref) <= 1e-9 * R
        assert abs(float(D.length_to_pose(s, g, R)) - bf) <= 1e-9 * R


@pytest.mark.parametrize("delta", [1e-15, -1e-15, 1e-12, -1e-12, 5e-11, -5e-11])
def test_colocated_heading_change_within_snap(delta):
    """|delta| below ANGLE_SNAP: 0 (the snap) or the loop; either way the path ends on the
    goal to ANGLE_SNAP (position in radii, heading)."""
    for s in STARTS:
        R = 2.0
        g = (s[0], s[1], s[2] + delta)
        p = D.path_to_pose(s, g, R)
        assert p.length <= D.ANGLE_SNAP * R or abs(p.length - TWO_PI * R) <= 1e-9 * R
        _assert_path_ends_on(p, g, R, pos_tol=D.ANGLE_SNAP, head_tol=D.ANGLE_SNAP)


# --------------------------------------------------------------------------- units


@pytest.mark.parametrize("R", [0.25, 4.0])
def test_radius_not_curvature_half_turn(R):
    """A half turn to (0, 2R, pi) is pi R: pi/4 for R = 0.25, 4 pi for R = 4 (a curvature
    read as a radius would swap them)."""
    assert abs(float(D.length_to_pose((0, 0, 0), (0, 2 * R, math.pi), R)) - math.pi * R) <= 1e-12
    assert abs(float(D.length_to_pose((0, 0, 0), (0, -2 * R, math.pi), R)) - math.pi * R) <= 1e-12
    L, h = D.length_to_point((0, 0, 0), (0, 2 * R), R)
    assert abs(float(L) - math.pi * R) <= 1e-12
    assert abs(math.remainder(float(h) - math.pi, TWO_PI)) <= 1e-9
    p = D.path_to_pose((0, 0, 0), (0, 2 * R, math.pi), R)
    assert p.radius == R
    assert abs(p.segments[0] - math.pi * R) <= 1e-12  # segments in length units, not radians


def test_radius_025_vs_4_by_scaling():
    rng = np.random.default_rng(13)
    s = np.column_stack(
        [rng.uniform(-5, 5, 500), rng.uniform(-5, 5, 500), rng.uniform(-math.pi, math.pi, 500)]
    )
    g = np.column_stack(
        [rng.uniform(-5, 5, 500), rng.uniform(-5, 5, 500), rng.uniform(-math.pi, math.pi, 500)]
    )
    k = 16.0
    sk, gk = s.copy(), g.copy()
    sk[:, :2] *= k
    gk[:, :2] *= k
    L1 = D.length_to_pose(s, g, 0.25)
    L2 = D.length_to_pose(sk, gk, 4.0)
    assert np.all(np.abs(L2 - k * L1) <= 1e-9 * k * np.maximum(1, L1))
    P1, _ = D.length_to_point(s, g[:, :2], 0.25)
    P2, _ = D.length_to_point(sk, gk[:, :2], 4.0)
    assert np.all(np.abs(P2 - k * P1) <= 1e-9 * k * np.maximum(1, P1))
    # and the two radii really differ: a tight turn is much shorter than a wide one
    assert np.mean(D.length_to_pose(s, g, 4.0) > L1) > 0.9


def test_time_forms_use_radius_speed_over_rate():
    s, g = (0.0, 0.0, 0.0), (3.0, -2.0, 1.0)
    speed, rate = 2.0, 0.5  # R = speed / rate = 4
    L = float(D.length_to_pose(s, g, 4.0))
    assert abs(float(D.time_to_pose(s, g, speed, rate)) - L / speed) <= 1e-12
    Lp, hp = D.length_to_point(s, g[:2], 4.0)
    tp, htp = D.time_to_point(s, g[:2], speed, rate)
    assert abs(float(tp) - float(Lp) / speed) <= 1e-12 and float(htp) == float(hp)
    field = D.DubinsTimeField(speed=speed, turn_rate=rate)
    assert field.radius == 4.0
    tf, hf = field(s, g[:2])
    assert abs(float(tf) - float(Lp) / speed) <= 1e-12 and float(hf) == float(hp)
    assert abs(float(field.to_pose(s, g)) - L / speed) <= 1e-12
    assert abs(float(D.length_to_pose(s, g, 0.25)) - L) > 1.0


@pytest.mark.parametrize("call", ["length_to_pose", "solve_to_pose", "length_to_point"])
def test_batched_forms_refuse_a_goal_whose_squares_overflow(call):
    """Regression: 1e160 turning radii away, the batched forms returned inf (the squares in
    the kernels overflow); they now raise, naming the goal's index, as the single-path forms
    do. Just below the overflow the length is the distance."""
    start = np.zeros((3, 3))
    goal = np.array([[1.0, 0.0, 0.0], [1e160, 0.0, 0.0], [1e153, 0.0, 0.0]])
    target = goal if call != "length_to_point" else goal[:, :2]
    with pytest.raises(ValueError, match=r"(goal|point) 1 \(flattened\) is 1e\+160 turning radii"):
        getattr(D, call)(start, target, 1.0)
    L = D.length_to_pose(start[[0, 2]], goal[[0, 2]], 1.0)
    assert L[1] == 1e153
    # the same through a tiny radius
    with pytest.raises(ValueError, match="turning radii"):
        getattr(D, call)(start[:1], target[:1], 1e-160)


def test_points_just_ahead_of_the_start_take_the_straight():
    """Regression: for points ~2e-8 radii straight ahead the free-heading length was a full
    loop (2 pi R). r2 = |q|^2 - 1 lost an ulp of 1 to cancellation, the straight came out
    1e-9 too long and the first arc just below 2 pi instead of 0. Seen as a jump of t_D to
    2 pi R_D right in front of the defender in the dominance region."""
    rng = np.random.default_rng(23)
    d = np.logspace(-12, -3, 181)
    for psi in rng.uniform(-math.pi, math.pi, 60):
        for R in (0.8, 1.0, 3.7):
            pts = np.column_stack([d * math.cos(psi), d * math.sin(psi)])
            start = np.array([0.3, -0.2, psi])
            L, h = D.length_to_point(start, start[:2] + pts, R)
            assert np.all(np.abs(L - d) <= 1e-9 * d + 1e-15), (psi, R, d[np.argmax(L - d)])
            assert np.all(np.abs(np.angle(np.exp(1j * (h - psi)))) <= 1e-6)
            g = np.column_stack([start[:2] + pts, np.full(len(d), psi)])
            assert np.all(np.abs(D.length_to_pose(start, g, R) - d) <= 1e-9 * d + 1e-15)
