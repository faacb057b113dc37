"""Tests for reach.game.engagement: the head-on configuration and both readings of r_D*.

Oracles: C recomputed at r_D* +- 1e-4 (its closest point to the target and dense sampling
of the target disk), the translation property C(r) = C(0) + (r, 0), a brute-force scan of
radii over dense samples of C(0), straight-line times for the head-on meeting point, and the
rotation between the local and the global frame.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from reach.dubins import time_to_point
from reach.game import PAPER_READINGS as READINGS
from reach.game import head_on
from reach.game.engagement import engagement_radius
from reach.params import GameParams

# Two random valid parameter sets (drawn once with numpy.random.default_rng(31), rounded)
# besides the paper's.
PARAMS = {
    "paper": GameParams.paper(),
    "random-a": GameParams(r_T=5.358, rho_T=12.648, rho_A=4.915, nu=0.606, omega_A=1.803,
                           omega_D=1.187),
    "random-b": GameParams(r_T=10.139, rho_T=20.067, rho_A=3.392, nu=0.712, omega_A=1.197,
                           omega_D=0.714),
}
DR = 1e-4


@functools.cache
def _boundary0(name):
    """Boundary of C at the head-on configuration with r = 0 (local frame), once per name."""
    return head_on(PARAMS[name], 0.0).region("local").boundary()


@pytest.fixture(scope="module", params=list(PARAMS))
def pointwise(request):
    """(params, boundary of C(0), r_D* pointwise, boundaries of C(r_D*) and C(r_D* + DR))."""
    p = PARAMS[request.param]
    b0 = _boundary0(request.param)
    er = engagement_radius(p, "pointwise", boundary=b0)
    assert er.r_D is not None and er.r_D > 0
    bs = {k: head_on(p, er.r_D + k * DR).region("local").boundary() for k in (0, 1)}
    return p, b0, er, bs


def _disk_samples(r_T, n=200_000, seed=0):
    """Uniform points in the open target disk, plus points just inside its circle."""
    rng = np.random.default_rng(seed)
    r = r_T * np.sqrt(rng.random(n))
    a = 2 * np.pi * rng.random(n)
    a2 = 2 * np.pi * rng.random(20_000)
    rim = (r_T - 1e-7) * np.column_stack([np.cos(a2), np.sin(a2)])
    return np.concatenate([np.column_stack([r * np.cos(a), r * np.sin(a)]), rim])


# ----------------------------------------------------------------------------- pointwise


def test_pointwise_closest_point_of_C_at_rD_is_on_target_circle(pointwise):
    p, _, er, bs = pointwise
    ex = bs[0].closest_to((0.0, 0.0))
    assert not ex.inside
    assert abs(ex.distance - p.r_T) <= 1e-8, ex
    # the reported closest point is that point of the target circle, on the edge of C
    cp = np.asarray(er.closest_point)
    assert abs(np.linalg.norm(cp) - p.r_T) <= 1e-8
    assert np.linalg.norm(cp - np.asarray(ex.point)) <= 1e-6
    reg = bs[0].region
    assert abs(reg.margin_at(cp)) <= 1e-8 or reg.contains(cp[None])[0]


def test_pointwise_C_meets_target_just_below_rD(pointwise):
    """C(r_D* - 1e-4) = C(r_D*) - (1e-4, 0) contains the shifted closest point of C(r_D*)
    (or one a hair away from it: the refined point sits on the edge of C), which lies
    inside the target; membership is checked on C(r_D* - 1e-4) itself."""
    p, _, er, bs = pointwise
    ex = bs[0].closest_to((0.0, 0.0))
    reg = head_on(p, er.r_D - DR).region("local")
    rng = np.random.default_rng(1)
    jitter = np.concatenate([np.zeros((1, 2)), 2e-5 * rng.standard_normal((400, 2))])
    q = np.asarray(ex.point) - [DR, 0.0] + jitter
    hit = reg.contains(q) & (np.linalg.norm(q, axis=1) < p.r_T)
    assert hit.any()


def test_pointwise_C_misses_target_just_above_rD(pointwise):
    p, _, er, bs = pointwise
    b = bs[1]
    ex = b.closest_to((0.0, 0.0))
    assert ex.distance > p.r_T
    # brute force: no sampled point of the target disk is in C(r_D* + 1e-4)
    assert not b.region.contains(_disk_samples(p.r_T, seed=2)).any()


def test_pointwise_C_at_rD_does_not_enter_target(pointwise):
    p, _, _, bs = pointwise
    q = _disk_samples(p.r_T - 1e-6, seed=3)
    assert not bs[0].region.contains(q).any()


def test_pointwise_rD_is_the_smallest_feasible_radius_by_dense_sampling(pointwise):
    """Every r in [0, r_D* - 2h] is blocked by some sampled point of C(0) (shifted by r it
    lies in the target), and no sampled point blocks any r in [r_D* + 1e-4, r_max]."""
    p, b0, er, _ = pointwise
    reg0 = b0.region
    h = b0.spacing
    v = b0.vertices()
    lo, hi = v.min(axis=0) - h, v.max(axis=0) + h
    xs = np.arange(lo[0], hi[0], 0.5 * h)
    ys = np.arange(lo[1], hi[1], 0.5 * h)
    X, Y = np.meshgrid(xs, ys)
    g = np.column_stack([X.ravel(), Y.ravel()])
    c = g[reg0.contains(g)]
    c = c[np.abs(c[:, 1]) < p.r_T]
    w = np.sqrt(p.r_T**2 - c[:, 1] ** 2)
    # point y of C(0) is in the target of C(r) = C(0) + (r, 0) iff |r + y1| < w
    rs = np.linspace(0.0, er.r_D - 2 * h, 400)
    blocked = [bool(np.any(np.abs(r + c[:, 0]) < w)) for r in rs]
    assert all(blocked), rs[~np.array(blocked)][:5]
    rs = np.linspace(er.r_D + DR, p.r_max, 400)
    free = [not np.any(np.abs(r + c[:, 0]) < w) for r in rs]
    assert all(free), rs[~np.array(free)][:5]


def test_pointwise_feasible_set_starts_at_rD(pointwise):
    p, _, er, _ = pointwise
    assert er.reading == "pointwise"
    assert er.feasible_set[0][0] == er.r_D
    for a, b in er.feasible_set:
        assert 0.0 <= a < b <= p.r_max + 1e-12
    assert er.t_A == pytest.approx((p.r_T + p.rho_T - p.rho_A - er.r_D) / p.nu, rel=1e-14)


def test_translation_property_C_r_equals_C_0_shifted():
    p = GameParams.paper()
    rng = np.random.default_rng(4)
    reg0 = head_on(p, 0.0).region("local")
    for r in rng.uniform(0.0, p.r_max, 5):
        reg = head_on(p, r).region("local")
        x = rng.uniform(-40, 40, (5000, 2))
        m = reg.margin(x)
        m0 = reg0.margin(x - [r, 0.0])
        assert np.max(np.abs(m - m0)) <= 1e-9
        sure = np.abs(m0) > 1e-9
        assert np.array_equal(reg.contains(x)[sure], reg0.contains(x - [r, 0.0])[sure])


# ----------------------------------------------------------------------------- head-on


@pytest.mark.parametrize("name", list(PARAMS))
def test_head_on_times_equal_at_target_circle_point(name):
    p = PARAMS[name]
    er = engagement_radius(p, "head-on")
    r = er.r_D
    tA, _ = time_to_point(np.array([r + p.rho_A, 0.0, math.pi]), np.array([p.r_T, 0.0]),
                          p.nu, p.omega_A)
    tD, _ = time_to_point(np.array([r, 0.0, 0.0]), np.array([p.r_T, 0.0]), 1.0, p.omega_D)
    assert abs(float(tA) - float(tD)) <= 1e-12
    assert er.closest_point == (p.r_T, 0.0)


def test_head_on_radius_is_straight_meeting_point_on_random_params():
    """Both agents go straight along the axis: they meet rho_A / (1 + nu) ahead of the
    defender, so keeping that point on the target circle gives r_T - rho_A / (1 + nu)."""
    rng = np.random.default_rng(6)
    for _ in range(20):
        rho_T = rng.uniform(5, 30)
        p = GameParams(r_T=rng.uniform(3, 15), rho_T=rho_T, rho_A=rng.uniform(0.1, 0.9) * rho_T,
                       nu=rng.uniform(0.1, 0.95), omega_A=rng.uniform(0.3, 3),
                       omega_D=rng.uniform(0.3, 3))
        er = engagement_radius(p, "head-on")
        expect = p.r_T - p.rho_A / (1 + p.nu)
        if 0.0 <= expect <= p.r_max:
            assert er.r_D == pytest.approx(expect, abs=1e-12)
            # t_A*: the intruder's straight run from the TSR boundary to r_D* + rho_A
            t, _ = time_to_point(np.array([p.r_spawn, 0.0, math.pi]),
                                 np.array([er.r_D + p.rho_A, 0.0]), p.nu, p.omega_A)
            assert er.t_A == pytest.approx(float(t), rel=1e-12)
        else:
            assert er.r_D is None and er.t_A is None


def test_head_on_reproduces_paper_printed_rD_8_33_and_tA_23_33():
    """The paper prints |x_D*| = 8.33 and t_A* = 23.33 (Section "Simulation Results")."""
    er = engagement_radius(GameParams.paper(), "head-on")
    assert round(er.r_D, 2) == 8.33
    assert round(er.t_A, 2) == 23.33


def test_head_on_reproduces_paper_printed_xD_3_77_7_42_for_phi_1_1():
    """To one unit of the last printed digit: r_D* (cos 1.1, sin 1.1) = (3.776, 7.427); the
    paper's figures are those of the rounded r_D* = 8.33, (3.7745, 7.4238)."""
    p = GameParams.paper()
    er = engagement_radius(p, "head-on")
    x, y, psi = head_on(p, er.r_D, 1.1).xi_D
    assert abs(x - 3.77) <= 0.01 and abs(y - 7.42) <= 0.01
    assert psi == 1.1


def test_readings_differ_on_paper_params():
    """The issue expects the two readings to differ; say by how much, without fixing it."""
    p = GameParams.paper()
    pw = engagement_radius(p, "pointwise", boundary=_boundary0("paper"))
    ho = engagement_radius(p, "head-on")
    assert pw.r_D is not None and ho.r_D is not None
    # the pointwise radius is feasible by construction; the head-on one is not pointwise
    # feasible (C(r_D*head-on) enters the target), so pointwise >= head-on
    assert pw.r_D > ho.r_D
    reg = head_on(p, ho.r_D).region("local")
    assert reg.contains(_disk_samples(p.r_T, n=50_000, seed=8)).any()


# ----------------------------------------------------------------------------- frames


@pytest.mark.parametrize("phi", [1.1, -2.0, 3.0])
def test_global_frame_is_local_frame_rotated_by_phi(phi):
    p = GameParams.paper()
    r = 8.0
    e = head_on(p, r, phi)
    c, s = math.cos(phi), math.sin(phi)
    rot = np.array([[c, -s], [s, c]])

    def rotate(xi):
        xy = rot @ np.asarray(xi[:2])
        return np.array([*xy, xi[2] + phi])

    for g, loc in ((e.xi_D, e.xi_D_local), (e.xi_A, e.xi_A_local)):
        q = rotate(loc)
        assert np.allclose(g[:2], q[:2], atol=1e-12)
        assert abs(math.remainder(g[2] - q[2], 2 * math.pi)) <= 1e-12
    rng = np.random.default_rng(9)
    x = rng.uniform(-30, 30, (4000, 2))
    m_loc = e.region("local").margin(x)
    m_glob = e.region("global").margin(x @ rot.T)
    assert np.max(np.abs(m_loc - m_glob)) <= 1e-9


def test_global_boundary_matches_local_boundary_rotated():
    p = GameParams.paper()
    phi = 1.1
    e = head_on(p, 8.0, phi)
    bl = e.region("local").boundary(spacing=0.1)
    bg = e.region("global").boundary(spacing=0.1)
    rot = np.array([[math.cos(phi), -math.sin(phi)], [math.sin(phi), math.cos(phi)]])
    # level vertices of the global boundary, rotated back, satisfy t_A = t_D locally
    reg_l = bl.region
    for lp in bg.loops:
        v = lp.vertices[lp.residual <= 1e-9] @ rot
        assert np.max(np.abs(reg_l.margin(v))) <= 1e-9
    assert bg.area == pytest.approx(bl.area, rel=5e-3)
    el, eg = bl.closest_to((0, 0)), bg.closest_to((0, 0))
    assert eg.distance == pytest.approx(el.distance, abs=1e-8)


def test_bad_reading_and_frame_raise_naming_them():
    p = GameParams.paper()
    with pytest.raises(ValueError, match="reading"):
        engagement_radius(p, "sideways")
    with pytest.raises(ValueError, match="frame"):
        head_on(p, 1.0).region("polar")
    assert READINGS == ("pointwise", "head-on")
