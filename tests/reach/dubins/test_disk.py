"""The defender's time to an eps-disk (reach.dubins.disk) against independent oracles:
brute force over a fine grid of the circle and of the disk's interior, eps -> 0, monotonicity
in eps, the mirror y -> -y, and the achieved path (its end is on the circle, its length is
the free-heading length there). The OCP with a terminal disk constraint is in
tests/ocp/test_disk_ocp.py."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.dubins import solve_to_point
from reach.dubins.disk import DiskTimeField, solve_to_disk

R = 1.0


def _cases(rng, n):
    """Points of every kind, start frame in radii: far, near a turning circle (within 1.5
    eps of it), inside one, behind the start."""
    far = rng.uniform(-8, 8, (n, 2))
    ang = rng.uniform(0, 2 * np.pi, n)
    side = rng.choice([-1.0, 1.0], n)
    rad = 1.0 + rng.uniform(-0.6, 0.6, n)
    near = np.column_stack([rad * np.cos(ang), side + rad * np.sin(ang)])
    inside = np.column_stack([0.6 * np.cos(ang), side * (1 + 0.6 * np.sin(ang))])
    behind = np.column_stack([rng.uniform(-4, -0.5, n), rng.uniform(-1.5, 1.5, n)])
    return np.concatenate([far, near, inside, behind])


def _brute(start, P, eps, m=40000):
    """min of the free-heading length over m points of the circle and a polar grid of the
    disk's interior (0 when the start is in the disk)."""
    if math.hypot(P[0] - start[0], P[1] - start[1]) <= eps:
        return 0.0
    phi = np.linspace(0, 2 * np.pi, m, endpoint=False)
    circ = np.asarray(P) + eps * np.column_stack([np.cos(phi), np.sin(phi)])
    r, a = np.meshgrid(np.linspace(0, eps, 30)[:-1], np.linspace(0, 2 * np.pi, 400))
    disk = np.asarray(P) + np.column_stack([(r * np.cos(a)).ravel(), (r * np.sin(a)).ravel()])
    return float(solve_to_point(start, np.concatenate([circ, disk]), R).length.min())


@pytest.mark.parametrize("eps", [0.05, 0.3, 1.0])
def test_brute_force(eps):
    rng = np.random.default_rng(21)
    P = _cases(rng, 15)
    sol = solve_to_disk((0.0, 0.0, 0.0), P, R, eps)
    worst = 0.0
    for i, p in enumerate(P):
        bf = _brute((0.0, 0.0, 0.0), p, eps)
        # never above the brute force; below it by at most its grid's resolution
        assert sol.length[i] <= bf + 1e-9, (p, sol.length[i], bf)
        assert sol.length[i] >= bf - 4 * eps * 2 * np.pi / 40000, (p, sol.length[i], bf)
        worst = max(worst, bf - sol.length[i])
    assert worst < 1e-3


def test_brute_force_global_frame_and_radius():
    rng = np.random.default_rng(3)
    starts = np.column_stack([rng.uniform(-5, 5, (12, 2)), rng.uniform(-np.pi, np.pi, 12)])
    for s in starts:
        P = s[:2] + rng.uniform(-6, 6, 2)
        sol = solve_to_disk(s, P, 2.5, 0.4)
        bf = solve_to_point(s, P + 0.4 * np.column_stack(
            [np.cos(np.linspace(0, 2 * np.pi, 40000)), np.sin(np.linspace(0, 2 * np.pi, 40000))]
        ), 2.5).length.min()
        bf = 0.0 if np.hypot(*(P - s[:2])) <= 0.4 else bf
        assert bf - 2e-4 <= float(sol.length) <= bf + 1e-9


@pytest.mark.parametrize("eps", [0.05, 0.3, 1.0])
def test_the_path_is_achieved(eps):
    rng = np.random.default_rng(5)
    P = _cases(rng, 40)
    sol = solve_to_disk((0.0, 0.0, 0.0), P, R, eps)
    out = sol.length > 0
    d = np.hypot(*(sol.hit - P).T)
    assert np.allclose(d[out], eps, atol=1e-9)
    to_hit = solve_to_point((0.0, 0.0, 0.0), sol.hit[out], R)
    assert np.allclose(to_hit.length, sol.length[out], atol=1e-8)
    assert np.allclose(np.cos(to_hit.heading - sol.heading[out]), 1.0, atol=1e-8)


def test_far_points_are_the_centre_time_less_eps():
    rng = np.random.default_rng(8)
    P = rng.uniform(-10, 10, (4000, 2))
    eps = 0.4
    far = (np.hypot(P[:, 0], P[:, 1] - 1) > 1 + eps) & (np.hypot(P[:, 0], P[:, 1] + 1) > 1 + eps)
    sol = solve_to_disk((0.0, 0.0, 0.0), P[far], R, eps)
    base = solve_to_point((0.0, 0.0, 0.0), P[far], R)
    assert np.array_equal(sol.length, base.length - eps)
    # and the closed form is what brute force gives (fact 3 of the module docstring)
    for p, L in zip(P[far][:25], sol.length[:25], strict=True):
        assert abs(_brute((0.0, 0.0, 0.0), p, eps, m=20000) - L) < 2e-4


def test_eps_to_zero_is_the_point_time():
    rng = np.random.default_rng(1)
    P = _cases(rng, 100)
    dl = np.hypot(P[:, 0], P[:, 1] - 1) - 1
    dr = np.hypot(P[:, 0], P[:, 1] + 1) - 1
    P = P[(np.abs(dl) > 0.05) & (np.abs(dr) > 0.05)]  # steep and jumping near the circles
    base = solve_to_point((0.0, 0.0, 0.0), P, R).length
    for eps in (1e-4, 1e-6):
        sol = solve_to_disk((0.0, 0.0, 0.0), P, R, eps)
        assert np.max(np.abs(sol.length - base)) <= 5 * eps


def test_monotone_in_eps():
    rng = np.random.default_rng(2)
    P = _cases(rng, 30)
    prev = solve_to_point((0.0, 0.0, 0.0), P, R).length
    for eps in np.linspace(0.02, 1.5, 25):
        cur = solve_to_disk((0.0, 0.0, 0.0), P, R, eps).length
        assert np.all(cur <= prev + 1e-9)
        prev = cur


def test_mirror_symmetry():
    rng = np.random.default_rng(4)
    P = _cases(rng, 30)
    a = solve_to_disk((0.0, 0.0, 0.0), P, R, 0.3)
    b = solve_to_disk((0.0, 0.0, 0.0), P * [1, -1], R, 0.3)
    assert np.allclose(a.length, b.length, atol=1e-9)


def test_start_in_disk_is_zero_and_shapes():
    sol = solve_to_disk((1.0, 1.0, 0.3), [[1.05, 1.0], [5.0, 5.0]], 2.0, 0.1)
    assert sol.length[0] == 0.0 and sol.length[1] > 0 and sol.hit.shape == (2, 2)
    assert solve_to_disk((0.0, 0.0, 0.0), np.zeros((3, 4, 2)) + 3, 1.0, 0.2).length.shape == (3, 4)


def test_time_field():
    f = DiskTimeField(0.8, 1.5, 0.2)
    P = np.array([[3.0, 1.0], [0.2, 0.5], [-2.0, 0.0]])
    t, h = f((0.0, 0.0, 0.0), P)
    sol = solve_to_disk((0.0, 0.0, 0.0), P, 0.8 / 1.5, 0.2)
    assert np.allclose(t, sol.length / 0.8) and np.allclose(h, sol.heading)
    assert f.at_point((0.0, 0.0, 0.0), 3.0, 1.0) == pytest.approx((t[0], h[0]))
    with pytest.raises(TypeError):
        f.to_pose((0.0, 0.0, 0.0), (1.0, 1.0, 0.0))
    with pytest.raises(ValueError, match="capture_radius"):
        DiskTimeField(1.0, 1.0, -0.1)
