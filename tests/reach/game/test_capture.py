"""Tests for reach.game.capture: the intruder's choice of capture point on the boundary of C.

The objective |theta_G(x, psi_D(x))| is recomputed here for boundary vertices with
reach.game.guarding.guarding_arc and the defender's arrival heading from reach.dubins.time_to_point;
the boundary near x_cap is re-parametrized here (root bracketing of t_D - t_A on normal lines).
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from reach.dubins import time_to_point
from reach.game.analysis import analyze_reading
from reach.game.guarding import guarding_arc
from reach.params import GameParams

LEVEL = 1e-9
PARAMS = {
    "paper": GameParams.paper(),
    # drawn once with numpy.random.default_rng(31), rounded; both readings have a capture point
    "random-b": GameParams(r_T=10.139, rho_T=20.067, rho_A=3.392, nu=0.712, omega_A=1.197,
                           omega_D=0.714),
}
CASES = [(n, r) for n in PARAMS for r in ("pointwise", "head-on")]
# Known failures of the minimization (found by these tests; see the report).
SUBOPTIMAL: dict = {}  # (params, reading) -> reason, for known suboptimal results


@functools.cache
def _result(name, reading):
    return analyze_reading(PARAMS[name], reading)


@pytest.fixture(scope="module", params=CASES, ids=[f"{n}-{r}" for n, r in CASES])
def case(request):
    name, reading = request.param
    res = _result(name, reading)
    if res.capture is None or not res.capture.unique:
        pytest.skip(f"no unique capture point under {reading} for {name}")
    return PARAMS[name], res, (name, reading)


def _known_suboptimal(request, key):
    if key in SUBOPTIMAL:
        request.applymarker(pytest.mark.xfail(strict=True, reason=SUBOPTIMAL[key]))


def _psi_D(p, reg, pts):
    _, h = time_to_point(np.asarray(reg.xi_D), np.atleast_2d(pts), 1.0, p.omega_D)
    return h


def _J(p, res, pts):
    """|theta_G(x, psi_D(x))| at each point, from guarding_arc directly."""
    reg = res.boundary.region
    pts = np.atleast_2d(pts)
    h = _psi_D(p, reg, pts)
    return np.array([guarding_arc((x, y, hh), res.r_D, res.t_A, p.omega_D).measure
                     for (x, y), hh in zip(pts, h, strict=True)])


def _candidates(p, res):
    """Level boundary vertices in the annulus r_T < |x| < r_T + rho_T, per loop."""
    out = []
    for lp in res.boundary.loops:
        rad = np.hypot(lp.vertices[:, 0], lp.vertices[:, 1])
        ok = (lp.residual <= LEVEL) & (rad > p.r_T) & (rad < p.r_T + p.rho_T)
        out.append(lp.vertices[ok])
    return np.concatenate(out)


@pytest.mark.slow
def test_capture_point_beats_every_sampled_boundary_vertex(case, request):
    p, res, key = case
    _known_suboptimal(request, key)
    cap = res.capture
    V = _candidates(p, res)
    assert len(V) > 50
    d = np.linalg.norm(V - np.asarray(cap.point), axis=1)
    dm = np.linalg.norm(V - np.asarray(cap.mirror), axis=1)
    pick = np.unique(np.concatenate([
        np.linspace(0, len(V) - 1, 100).astype(int),  # spread along the boundary
        np.flatnonzero((d < 0.5) | (dm < 0.5)),  # everything near x_cap and its mirror
    ]))
    J = _J(p, res, V[pick])
    J_cap = _J(p, res, cap.point)[0]
    assert J_cap == pytest.approx(cap.guarding_measure, abs=1e-9)
    assert np.all(J_cap <= J + 1e-9), (J_cap, J.min(), V[pick][np.argmin(J)])


def _boundary_near(reg, x0, u, s, span):
    """The edge point of C on the normal line through x0 + s u (u the unit tangent)."""
    n = np.array([-u[1], u[0]])
    base = np.asarray(x0) + s * u

    def g(eta):
        return reg.margin_at(base + eta * n)

    etas = np.linspace(-span, span, 41)
    vals = np.array([g(e) for e in etas])
    k = np.flatnonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))
    if k.size == 0:
        return None
    # the crossing nearest the chord
    k = k[np.argmin(np.abs(etas[k]))]
    eta = brentq(g, etas[k], etas[k + 1], xtol=1e-14)
    return base + eta * n


def test_capture_point_is_a_local_minimum_along_the_boundary(case, request):
    p, res, key = case
    _known_suboptimal(request, key)
    cap = res.capture
    reg = res.boundary.region
    x = np.asarray(cap.point)
    V = res.boundary.vertices()
    near = V[np.argsort(np.linalg.norm(V - x, axis=1))[:6]]
    # tangent: principal direction of the nearest vertices
    c = near - near.mean(axis=0)
    u = np.linalg.svd(c)[2][0]
    J_cap = cap.guarding_measure
    span = 2 * res.boundary.spacing
    pts = []
    for s in (1e-5, 1e-4, 1e-3, 1e-2, 3e-2):
        for sgn in (-1, 1):
            q = _boundary_near(reg, x, u, sgn * s, span)
            assert q is not None
            tA, tD = (time_to_point(np.asarray(xi), q, v, w)[0]
                      for xi, v, w in ((reg.xi_A, p.nu, p.omega_A), (reg.xi_D, 1.0, p.omega_D)))
            assert abs(float(tA - tD)) <= 1e-9
            pts.append(q)
    J = _J(p, res, np.array(pts))
    assert np.all(J >= J_cap - 1e-9), (J_cap, J)


def test_mirror_point_gives_the_same_measure(case):
    p, res, _ = case
    cap = res.capture
    assert cap.mirror == (cap.point[0], -cap.point[1])
    J = _J(p, res, np.array([cap.point, cap.mirror]))
    assert abs(J[0] - J[1]) <= 1e-9
    reg = res.boundary.region
    assert abs(reg.margin_at(cap.mirror)) <= 1e-9


def test_simultaneous_arrival_at_capture_point(case):
    p, res, _ = case
    cap = res.capture
    reg = res.boundary.region
    x = np.asarray(cap.point)
    tA, _ = time_to_point(np.asarray(reg.xi_A), x, p.nu, p.omega_A)
    tD, hD = time_to_point(np.asarray(reg.xi_D), x, 1.0, p.omega_D)
    assert abs(float(tA) - float(tD)) <= 1e-9
    assert cap.capture_time == pytest.approx(float(tD), abs=1e-12)
    assert abs(math.remainder(cap.heading - float(hD), 2 * math.pi)) <= 1e-12


def test_theta_cap_radius_and_annulus(case):
    p, res, _ = case
    cap = res.capture
    x, y = cap.point
    assert y >= 0  # the counter-clockwise one of the mirror pair
    expect = math.remainder(math.atan2(y, x) - cap.heading, 2 * math.pi)
    assert abs(math.remainder(cap.theta_cap - expect, 2 * math.pi)) <= 1e-12
    assert -math.pi <= cap.theta_cap <= math.pi
    assert cap.capture_circle_radius == pytest.approx(math.hypot(x, y), abs=1e-12)
    assert p.r_T < cap.capture_circle_radius < p.r_T + p.rho_T


def test_capture_measure_is_that_of_the_arc_at_the_capture_state(case):
    """|theta_G(x_cap, psi_cap)| (local frame) equals the measure reported and the measure
    of the state rotated onto the x axis, (r_cap, 0, -theta_cap)."""
    p, res, _ = case
    cap = res.capture
    a = guarding_arc((*cap.point, cap.heading), res.r_D, res.t_A, p.omega_D)
    b = guarding_arc((cap.capture_circle_radius, 0.0, -cap.theta_cap), res.r_D, res.t_A, p.omega_D)
    assert a.measure == pytest.approx(cap.guarding_measure, abs=1e-9)
    assert b.measure == pytest.approx(a.measure, abs=1e-8)


def test_flat_objective_is_reported_not_unique():
    """A parameter set where every candidate's arc is the whole circle (random-a of
    test_engagement): no arbitrary point, the constant measure and ranges instead."""
    p = GameParams(r_T=5.358, rho_T=12.648, rho_A=4.915, nu=0.606, omega_A=1.803,
                   omega_D=1.187)
    res = analyze_reading(p, "head-on")
    cap = res.capture
    assert not cap.unique and cap.point is None
    assert cap.guarding_measure == pytest.approx(2 * math.pi)
    V = _candidates(p, res)
    J = _J(p, res, V[:: max(1, len(V) // 40)])
    assert np.allclose(J, 2 * math.pi)
    lo, hi = cap.ranges["capture_circle_radius"]
    rad = np.hypot(V[:, 0], V[:, 1])
    assert lo == pytest.approx(rad.min()) and hi == pytest.approx(rad.max())


def test_pointwise_capture_point_with_tied_minimum_is_not_unique():
    p = PARAMS["paper"]
    res = _result("paper", "pointwise")
    cap = res.capture
    V = _candidates(p, res)
    J = _J(p, res, V[:: max(1, len(V) // 150)])
    ties = V[:: max(1, len(V) // 150)][J <= J.min() + 1e-9]
    # the tied minimizers spread over a long piece of the boundary, not one mirror pair
    assert len(ties) >= 10 and np.ptp(ties, axis=0).max() > 2.0
    assert not cap.unique
