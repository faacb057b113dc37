"""The game with holonomic agents (issue 34): with both agents holonomic C is the Apollonius
disk (the paper's closed form, centre alpha x_A - beta x_D and radius gamma |x_A - x_D|) and
the pointwise and head-on readings coincide; the guarding arc of a holonomic defender
against a brute-force scan of the distance; every pairing runs through the pipeline; the
certificates refuse a holonomic agent, naming its turn rate."""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach import GameParams, analyze, head_on
from reach.game import guarding_arc, head_on_breach
from reach.sets.holonomic import apollonius_circle

INF = math.inf
BOTH = GameParams.paper().replace(omega_A=INF, omega_D=INF)


def closed_form(params, r):
    """The Apollonius disk at the head-on engagement at r (local frame), from the paper."""
    nu, xA, xD = params.nu, np.array([r + params.rho_A, 0.0]), np.array([r, 0.0])
    alpha = 1.0 / (1.0 - nu**2)
    beta, gamma = nu**2 * alpha, nu * alpha
    return alpha * xA - beta * xD, gamma * float(np.linalg.norm(xA - xD))


@pytest.mark.parametrize("r", [0.0, 5.0, 8.0, 20.0])
@pytest.mark.parametrize("nu", [0.3, 0.8, 0.95])
def test_C_is_the_apollonius_disk(r, nu):
    p = BOTH.replace(nu=nu)
    reg = head_on(p, r).region("local")
    centre, radius = closed_form(p, r)
    # the field itself, on points: t_A <= t_D exactly inside the closed-form disk (points
    # off the circle by more than rounding)
    pts = np.random.default_rng(7).uniform(-40, 60, (20000, 2))
    off = np.hypot(*(pts - centre).T) - radius
    keep = np.abs(off) > 1e-9
    np.testing.assert_array_equal(reg.contains(pts[keep]), off[keep] < 0)
    # on the circle the two times agree to rounding
    th = np.linspace(0, 2 * np.pi, 97)
    circ = centre + radius * np.column_stack([np.cos(th), np.sin(th)])
    tA, tD, _, _ = reg.times(circ)
    np.testing.assert_allclose(tA, tD, rtol=1e-12, atol=1e-12)
    # the traced boundary: every vertex on the circle to 1e-12, one loop, the disk's area
    b = reg.boundary()
    assert len(b.loops) == 1 and b.n_components == 1
    v = b.vertices()
    assert np.max(np.abs(np.hypot(*(v - centre).T) - radius)) < 1e-12
    assert b.area == pytest.approx(np.pi * radius**2, rel=2e-2)  # a polygon inscribed
    # and the toolkit's own holonomic baseline agrees with the closed form
    ap = apollonius_circle(reg.xi_A[:2], reg.xi_D[:2], nu)
    np.testing.assert_allclose(ap.center, centre, atol=1e-12)
    assert float(ap.radius) == pytest.approx(radius, abs=1e-12)


def test_the_readings_coincide_at_the_closed_form():
    a = analyze(BOTH)
    pw, ho = a["pointwise"], a["head-on"]
    s = BOTH.rho_A / (1 + BOTH.nu)  # the meeting point's distance ahead of the defender
    assert ho.r_D == pytest.approx(BOTH.r_T - s, abs=1e-12)
    assert pw.r_D == pytest.approx(ho.r_D, abs=1e-12)
    for q in ("p1", "p2", "percentage_inf"):
        assert getattr(pw, q) == pytest.approx(getattr(ho, q), abs=1e-9), q
    # the capture point: the disk's farthest point from the target, on the axis behind the
    # intruder, r_D + rho_A / (1 - nu); the defender gets there in a straight line
    centre, radius = closed_form(BOTH, ho.r_D)
    assert ho.capture.capture_circle_radius == pytest.approx(centre[0] + radius, abs=1e-9)
    assert ho.capture.capture_time == pytest.approx(centre[0] + radius - ho.r_D, abs=1e-9)
    # p2*: the arc of a holonomic defender at that radius, by the law of cosines
    d0, rD, reach = ho.capture.capture_circle_radius, ho.r_D, ho.t_A
    assert ho.p2 == pytest.approx(math.acos((d0**2 + rD**2 - reach**2) / (2 * d0 * rD)) / math.pi,
                                  abs=1e-9)


@pytest.mark.parametrize("xi", [(0.0, 0.0, 0.0), (15.0, 4.0, 2.0), (-3.0, 20.0, -1.0),
                                (40.0, 0.0, 0.0)])
@pytest.mark.parametrize("t_A", [0.5, 10.0, 23.3, 60.0])
def test_the_holonomic_arc_against_a_brute_force_scan(xi, t_A):
    r_D = 8.0
    arc = guarding_arc(xi, r_D, t_A, INF)
    phi = np.linspace(-np.pi, np.pi, 200001)
    ok = np.hypot(xi[0] - r_D * np.cos(phi), xi[1] - r_D * np.sin(phi)) <= t_A
    assert arc.measure == pytest.approx(ok.mean() * 2 * np.pi, abs=1e-4)
    inside = arc.contains(phi)
    wrong = inside != ok
    assert wrong.sum() <= 4  # only at the ends, to the scan's spacing


@pytest.mark.parametrize("oa, od", [(INF, 0.5), (1.5, INF)])
def test_each_mixed_pairing_runs_through_the_pipeline(oa, od):
    p = GameParams.paper().replace(omega_A=oa, omega_D=od)
    a = analyze(p)
    for r in a.readings.values():
        assert r.r_D is not None and r.chain is not None
        assert 0.0 <= r.percentage_inf <= 100.0


def test_the_certificates_refuse_a_holonomic_agent_naming_its_rate():
    for name in ("omega_A", "omega_D"):
        p = GameParams.paper().replace(**{name: INF})
        with pytest.raises(ValueError, match=name):
            head_on_breach(head_on(p, 8.0))
        with pytest.raises(ValueError, match=name):
            analyze(p, "all")
