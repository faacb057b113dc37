"""The trajectory simulator with holonomic agents (issue 34): a holonomic agent moves on
straight segments at its speed, its heading free.

Oracles independent of the simulator: the Apollonius circle's closed form for the capture
point of two holonomic agents (the farthest point of the disk from the target, on the ray
of arrival, r_D* + rho_A / (1 - nu), reached rho_A / (1 - nu) after the engagement); the
guarding arc's law-of-cosines form for a holonomic defender's decision; positions sampled
densely here, in closed form, for the sensing and meeting checks.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.game import guarding_arc, simulate
from reach.game.analysis import analyze
from reach.params import GameParams

INF = math.inf


def straight_at(piece, t):
    """A straight piece's position at times t (clipped to the piece), integrated here."""
    assert piece.path.word == "S"
    x0, y0, h = piece.path.start
    s = np.clip((np.asarray(t, float) - piece.t0) * piece.speed, 0.0, piece.path.length)
    return np.column_stack([x0 + s * math.cos(h), y0 + s * math.sin(h)])


def agent_at(pieces, t):
    out = straight_at(pieces[0], t)
    for p in pieces[1:]:
        later = t >= p.t0
        out[later] = straight_at(p, t[later])
    return out


def run(omega_A, omega_D, n=30, nu=0.8, seed=11):
    p = GameParams.paper().replace(omega_A=omega_A, omega_D=omega_D, nu=nu)
    res = analyze(p, "head-on")["head-on"]
    phis = np.random.default_rng(seed).uniform(-math.pi, math.pi, n)
    return p, res, simulate(phis, p, "head-on", result=res)


# speeds where the disk's far point lies inside the TSR and leaves the defender less than
# the whole circle (slower intruders leave it the whole circle everywhere: a plateau)
@pytest.mark.parametrize("nu", [0.75, 0.8])
def test_two_holonomic_agents_meet_at_the_apollonius_point(nu):
    p, res, sim = run(INF, INF, nu=nu)
    assert res.capture.unique and res.p2 < 1.0
    r_D = p.r_T - p.rho_A / (1.0 + p.nu)  # the head-on meeting, closed form
    ahead = p.rho_A / (1.0 - p.nu)  # the disk's far point beyond the defender
    caps = [g for g in sim.games if g.outcome == "capture"]
    assert len(caps) >= 5
    for g in caps:
        assert not g.violations, g.violations
        assert g.t_engage == pytest.approx(g.t_appear + (p.r_max - r_D) / p.nu, abs=1e-9)
        want = (r_D + ahead) * np.array([math.cos(g.phi), math.sin(g.phi)])
        np.testing.assert_allclose(g.x_end, want, atol=1e-9)
        assert g.t_end == pytest.approx(g.t_engage + ahead, abs=1e-9)
        # both agents are there at the end (straight motion integrated here)
        end = np.array([g.t_end])
        np.testing.assert_allclose(agent_at(g.intruder, end)[0], want, atol=1e-9)
        np.testing.assert_allclose(agent_at(g.defender, end)[0], want, atol=1e-9)


@pytest.mark.parametrize("omega_A", [1.5, INF])
def test_a_holonomic_defender_engages_exactly_on_its_guarding_arc(omega_A):
    p, res, sim = run(omega_A, INF, n=40)
    xi = (0.0, 0.0, 0.0)
    engaged = []
    for g in sim.games:
        arc = guarding_arc(xi, res.r_D, res.t_A, INF)
        engaged.append(g.outcome == "capture")
        assert engaged[-1] == bool(arc.contains(g.phi)), (g.index, g.phi, arc)
        end = g.defender[-1]
        xi = (*agent_at(g.defender, np.array([end.t1]))[0], 0.0) if g.outcome == "capture" \
            else (0.0, 0.0, 0.0)
    assert any(engaged) and (omega_A == 1.5 or not all(engaged))


@pytest.mark.parametrize("omega_A, omega_D", [(INF, INF), (1.5, INF), (INF, 0.5)])
def test_holonomic_motion_is_straight_at_speed_and_keeps_out_of_sensing(omega_A, omega_D):
    p, res, sim = run(omega_A, omega_D, n=16)
    for g in sim.games:
        for who, pieces, speed, holo in (("intruder", g.intruder, p.nu, omega_A == INF),
                                         ("defender", g.defender, 1.0, omega_D == INF)):
            for piece in pieces:
                assert piece.speed == speed
                if holo:  # one straight segment per piece, no turn
                    assert piece.path.word == "S" and piece.path.radius == INF, who
        if omega_D == INF and g.outcome == "capture":
            # the defender, waiting at its engagement point, is outside the intruder's
            # sensing disk until the engagement (dense samples, closed form)
            t = np.linspace(g.t_appear, g.t_engage, 4001)[:-1]
            a = straight_at(g.intruder[0], t)
            d = agent_at(g.defender[:1], t)
            assert np.min(np.hypot(*(a - d).T)) > p.rho_A - 1e-9
            assert not g.violations, g.violations
