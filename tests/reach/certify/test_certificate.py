"""Tests for reach.certify.certificate: the path margin against brute-force dense sampling.

Oracles: a dense sampling of m(u) = t_D(x_A(u)) - u / nu (200 001 samples; the exact
infimum lies within L du of its minimum, L the Lipschitz bound of m between jumps), a
straight head-on path whose margin is known in closed form, and the two structural facts the
lattice relies on: t_D is 1/v_D-Lipschitz outside the defender's turning circles, and above
pi R_D / v_D strictly inside them.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.certify.certificate import margin_profile, path_margin
from reach.dubins import (
    CurvaturePath,
    DubinsTimeField,
    length_to_point,
    path_to_point,
    path_to_pose,
)
from reach.game import head_on
from reach.params import GameParams

P = GameParams.paper()
FD = DubinsTimeField(1.0, P.omega_D)


def _cases():
    """(intruder start, path) pairs, seeded: shortest paths to points and to poses from the
    paper's head-on engagement and from random configurations."""
    rng = np.random.default_rng(7)
    e = head_on(P, 25 / 3)
    out = []
    for _ in range(6):
        pt = rng.uniform([-2, -4], [15, 4])
        out.append((e.xi_D_local, path_to_point(e.xi_A_local, pt, P.R_A)))
    for _ in range(4):
        goal = (*rng.uniform([-2, -4], [15, 4]), rng.uniform(-math.pi, math.pi))
        out.append((e.xi_D_local, path_to_pose(e.xi_A_local, goal, P.R_A)))
    for _ in range(4):
        xi_D = (*rng.uniform(-3, 3, 2), rng.uniform(-math.pi, math.pi))
        xi_A = (*rng.uniform(-6, 6, 2), rng.uniform(-math.pi, math.pi))
        out.append((xi_D, path_to_point(xi_A, rng.uniform(-8, 8, 2), P.R_A)))
    return out


@pytest.mark.parametrize("case", range(14))
def test_margin_matches_dense_sampling(case):
    xi_D, path = _cases()[case]
    m = path_margin(path, P.nu, FD, xi_D)
    u = np.linspace(0.0, path.length, 200_001)
    brute = margin_profile(path, P.nu, FD, xi_D, u)
    L = 2.0 / FD.speed + 1.0 / P.nu
    du = path.length / 200_000
    # the infimum is never above a sample, and never below the samples by more than L du
    assert m.value <= brute.min() + 1e-12
    assert m.value >= brute.min() - 2 * L * du - 1e-12
    # the reported point is on the path, and t_D there matches
    x, y = path.at(np.array([m.arc_length]))[0, :2]
    assert math.hypot(x - m.point[0], y - m.point[1]) < 1e-12
    if not m.at_jump:
        assert FD.at_point(xi_D, x, y)[0] == pytest.approx(m.t_D, abs=1e-9)


def test_straight_head_on_path_closed_form():
    # defender at the origin heading +x; intruder at (d, 0) heading -x, straight for S < d:
    # m(u) = (d - u) - u / nu, smallest at u = S
    d, S = 3.0, 1.2
    path = path_to_pose((d, 0.0, math.pi), (d - S, 0.0, math.pi), P.R_A)
    m = path_margin(path, P.nu, FD, (0.0, 0.0, 0.0))
    assert m.value == pytest.approx((d - S) - S / P.nu, abs=1e-9)
    assert m.at_end


def test_offset_shifts_the_margin():
    xi_D, path = _cases()[0]
    a = path_margin(path, P.nu, FD, xi_D)
    b = path_margin(path, P.nu, FD, xi_D, t_offset=0.5)
    assert b.value == pytest.approx(a.value - 0.5, abs=1e-9)


def test_curvature_path_replays_dubins_exactly():
    _, path = _cases()[7]
    cp = CurvaturePath.from_dubins(path)
    s = np.linspace(0.0, path.length, 101)
    assert np.abs(cp.at(s) - path.at(s)).max() < 1e-12
    assert cp.length == pytest.approx(path.length)


def test_jump_is_kept_at_its_lower_side():
    # a path into the defender's left turning circle: t_D jumps up on entering, and the
    # certificate is the outside (lower) limit at the entry
    e = head_on(P, 25 / 3)
    path = path_to_point(e.xi_A_local, (9.0, 1.5), P.R_A)
    m = path_margin(path, P.nu, FD, e.xi_D_local)
    assert m.at_jump and m.jumps
    x, y = m.point
    cx, cy = e.xi_D_local[0], e.xi_D_local[1] + P.R_D
    assert math.hypot(x - cx, y - cy) == pytest.approx(P.R_D, abs=1e-9)


def test_t_D_is_lipschitz_outside_the_circles():
    rng = np.random.default_rng(3)
    R = P.R_D
    pts = rng.uniform(-12, 12, (20000, 2))
    d = np.minimum(np.hypot(pts[:, 0], pts[:, 1] - R), np.hypot(pts[:, 0], pts[:, 1] + R))
    pts = pts[d > R + 0.01]
    ang = rng.uniform(-math.pi, math.pi, len(pts))
    step = 1e-3
    q = pts + step * np.column_stack([np.cos(ang), np.sin(ang)])
    dq = np.minimum(np.hypot(q[:, 0], q[:, 1] - R), np.hypot(q[:, 0], q[:, 1] + R))
    ok = dq > R
    a, _ = length_to_point(np.zeros(3), pts[ok], R)
    b, _ = length_to_point(np.zeros(3), q[ok], R)
    assert np.all(np.abs(b - a) <= step * (1 + 1e-6))


def test_t_D_inside_the_circles_exceeds_half_a_turn():
    rng = np.random.default_rng(4)
    R = P.R_D
    r = R * (1 - 10 ** rng.uniform(-6, 0, 20000))
    a = rng.uniform(-math.pi, math.pi, 20000)
    for cy in (R, -R):
        pts = np.column_stack([r * np.cos(a), cy + r * np.sin(a)])
        L, _ = length_to_point(np.zeros(3), pts, R)
        assert L.min() > math.pi * R


def test_invalid_inputs():
    xi_D, path = _cases()[0]
    with pytest.raises(ValueError, match="speed_A"):
        path_margin(path, 0.0, FD, xi_D)
    with pytest.raises(ValueError, match="step"):
        path_margin(path, P.nu, FD, xi_D, step=-1.0)
    with pytest.raises(ValueError):
        CurvaturePath((0.0, 0.0, 0.0), (1.0,), (-1.0,))
