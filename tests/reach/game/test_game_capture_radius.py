"""The game under a capture radius eps (issue 21): C_eps = {t_A <= t_D,eps}, r_D* of the paper's
readings, the capture point and the defender's state at capture, p1*, p2*, the chain.

Oracles: the head-on meeting point in closed form (both go straight: x - eps = (rho_A - x) /
nu), the inclusion C_eps in C (r_D* cannot grow with eps), the capture point's defender state
(on the eps-circle, reached in exactly t_D,eps), and the eps-disk times at boundary vertices by
brute force over the circle."""

from __future__ import annotations

import math

import numpy as np
import pytest

import reach
from reach.dubins import solve_to_point
from reach.game import head_on
from reach.game.engagement import engagement_radius
from reach.game.guarding import guarding_arc

PAPER = reach.GameParams.paper()


@pytest.mark.parametrize("eps", [0.01, 0.1, 0.5, 1.5])
def test_head_on_radius_closed_form(eps):
    p = PAPER.replace(capture_radius=eps)
    r = engagement_radius(p, "head-on").r_D
    assert r == pytest.approx(p.r_T - (p.rho_A + p.nu * eps) / (1 + p.nu), abs=1e-12)


@pytest.fixture(scope="module")
def analyses():
    return {eps: reach.analyze(PAPER.replace(capture_radius=eps)) for eps in (0.0, 0.1, 0.5)}


@pytest.mark.slow
def test_radii_do_not_grow_with_eps(analyses):
    for reading in ("pointwise", "head-on"):
        r = [analyses[e][reading].r_D for e in (0.0, 0.1, 0.5)]
        assert r[0] > r[1] > r[2], (reading, r)


def test_boundary_vertices_are_disk_level_points():
    eps = 0.3
    p = PAPER.replace(capture_radius=eps)
    reg = head_on(p, 8.0).region("local")
    b = reg.boundary()
    V = b.vertices()
    lvl = V[np.flatnonzero(np.abs(reg.margin(V)) < 1e-9)][:: max(1, len(V) // 12)]
    assert len(lvl) >= 5
    phi = np.linspace(0, 2 * np.pi, 20000, endpoint=False)
    ring = eps * np.column_stack([np.cos(phi), np.sin(phi)])
    tA, _ = reg.field_A(reg.xi_A, lvl)
    for v, ta in zip(lvl, tA, strict=True):
        brute = solve_to_point(reg.xi_D, v + ring, p.R_D).length.min()
        assert ta == pytest.approx(brute, abs=2e-4)  # t_A = t_D,eps at a level vertex


@pytest.mark.slow
def test_capture_state_of_the_head_on_reading(analyses):
    for eps in (0.1, 0.5):
        res = analyses[eps]["head-on"]
        cap = res.capture
        assert cap.unique and cap.defender is not None
        qx, qy, qh = cap.defender
        # x_cap is (radius, 0) in the turned frame; the defender is on the eps-circle about it
        assert math.hypot(qx - cap.capture_circle_radius, qy) == pytest.approx(eps, abs=1e-9)
        # reached in exactly t_D,eps = t_A(x_cap) from the engagement (local frame, turned)
        ang = math.atan2(cap.point[1], cap.point[0])
        c, s = math.cos(ang), math.sin(ang)
        q_local = (c * qx - s * qy, s * qx + c * qy)
        sol = solve_to_point((res.r_D, 0.0, 0.0), q_local, PAPER.R_D)
        assert float(sol.length) == pytest.approx(cap.capture_time, abs=1e-8)
        assert math.cos(float(sol.heading) - (qh + ang)) == pytest.approx(1.0, abs=1e-9)
        # p2* is the guarding fraction of that state; the chain uses it
        arc = guarding_arc(cap.defender, res.r_D, res.t_A, PAPER.omega_D)
        assert res.p2 == pytest.approx(arc.fraction, abs=1e-12)
        assert res.chain.p2 == res.p2


@pytest.mark.slow
def test_point_capture_has_no_defender_state(analyses):
    assert analyses[0.0]["head-on"].capture.defender is None
