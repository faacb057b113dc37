"""Tests for reach.game.simulate: the paper's Algorithm 1 with exact trajectories.

The trajectories are checked independently of the simulator's own checks: every Piece is
re-integrated here in closed form (:func:`_pose_at`, no call into :mod:`reach`) and sampled
densely, so the simulator's root finding (:func:`first_crossing`) is not what decides the
sensing, meeting and breach checks. :func:`first_crossing` itself is tested on synthetic
functions whose first root is known exactly (piecewise-linear) or found by brute force.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from experiments.present import to_json
from reach.dubins.events import first_crossing
from reach.game import simulate
from reach.game.analysis import analyze
from reach.params import GameParams

TWO_PI = 2.0 * math.pi
PAPER = GameParams.paper()
ARRIVALS = [1.1, 0.2, -2.0]
# the paper's printed values (Section "Simulation Results" and Fig. "Simulation")
PAPER_T_ENGAGE_1 = 23.33
PAPER_X_ENGAGE_1 = (3.77, 7.42)
PAPER_BREACH = (-4.16, -9.09)
N_DENSE = 20_001


@pytest.fixture(scope="module")
def analysis():
    return analyze(PAPER, "both")


@pytest.fixture(scope="module")
def head_on(analysis):
    return analysis["head-on"]


@pytest.fixture(scope="module")
def example(head_on):
    return simulate(ARRIVALS, PAPER, "head-on", result=head_on)


@pytest.fixture(scope="module")
def random_run(head_on):
    """A longer head-on sequence, for the trajectory checks on many games."""
    phis = np.random.default_rng(2024).uniform(-math.pi, math.pi, 24)
    return simulate(phis, PAPER, "head-on", result=head_on)


# --------------------------------------------------------------------------- helpers
def _pose_at(piece, t):
    """Exact configuration(s) of a Piece at times t (clipped), integrated here."""
    path = piece.path
    s = np.clip((np.asarray(t, float) - piece.t0) * piece.speed, 0.0, path.length)
    x = np.full(s.shape, float(path.start[0]))
    y = np.full(s.shape, float(path.start[1]))
    psi = np.full(s.shape, float(path.start[2]))
    acc = 0.0
    for letter, seg in zip(path.word, path.segments, strict=True):
        ds = np.clip(s - acc, 0.0, seg)
        if letter == "S":
            x, y = x + ds * np.cos(psi), y + ds * np.sin(psi)
        else:
            k = 1.0 if letter == "L" else -1.0
            psi1 = psi + k * ds / path.radius
            x = x + k * path.radius * (np.sin(psi1) - np.sin(psi))
            y = y - k * path.radius * (np.cos(psi1) - np.cos(psi))
            psi = psi1
        acc += seg
    return np.stack([x, y, psi], axis=-1)


def _agent_at(pieces, t):
    """Configuration of an agent made of consecutive pieces, at times t."""
    t = np.asarray(t, float)
    out = _pose_at(pieces[0], t)
    for p in pieces[1:]:
        later = t >= p.t0
        out[later] = _pose_at(p, t[later])
    return out


def _rot(p, phi):
    c, s = math.cos(phi), math.sin(phi)
    return (c * p[0] - s * p[1], s * p[0] + c * p[1])


def _angle_diff(a, b):
    return abs(math.remainder(float(a) - float(b), TWO_PI))


def _all_games(example, random_run):
    return list(example.games) + list(random_run.games)


def test_own_integration_agrees_with_piece_at(example):
    for g in example.games:
        for p in g.defender + g.intruder:
            ts = np.linspace(p.t0 - 1.0, p.t1 + 1.0, 101)
            np.testing.assert_allclose(_pose_at(p, ts), p.at(ts), atol=1e-9)


# ------------------------------------------------------------- the paper's example
def test_paper_example_outcomes_and_no_violations(example):
    assert example.outcomes == ("capture", "capture", "breach")
    for g in example.games:
        assert g.violations == ()


def test_first_engagement_reproduces_paper_within_0_01(example):
    g = example.games[0]
    assert g.t_appear == 0.0
    assert g.t_engage == pytest.approx(PAPER_T_ENGAGE_1, abs=0.01)
    # per coordinate (printed to two decimals; the paper's point lies ~0.01 inside r_D*)
    assert g.x_engage[0] == pytest.approx(PAPER_X_ENGAGE_1[0], abs=0.01)
    assert g.x_engage[1] == pytest.approx(PAPER_X_ENGAGE_1[1], abs=0.01)


def test_breach_reproduces_paper_within_0_01(example):
    g = example.games[2]
    assert g.outcome == "breach" and g.t_engage is None and g.x_engage is None
    assert g.x_end[0] == pytest.approx(PAPER_BREACH[0], abs=0.01)
    assert g.x_end[1] == pytest.approx(PAPER_BREACH[1], abs=0.01)
    # straight in from r_T + rho_T to r_T at speed nu
    assert g.t_end - g.t_appear == pytest.approx(PAPER.rho_T / PAPER.nu, abs=1e-12)
    assert g.x_end == pytest.approx(_rot((PAPER.r_T, 0.0), -2.0), abs=1e-12)


def test_engagement_and_capture_follow_the_analysis(example, random_run, head_on):
    """Capture time/point = analysis' capture point (not the paper's printed ones), 1e-6."""
    cap = head_on.capture
    n_cap = 0
    for g in _all_games(example, random_run):
        if g.outcome != "capture":
            continue
        n_cap += 1
        assert g.t_engage == pytest.approx(g.t_appear + head_on.t_A, abs=1e-9)
        assert g.x_engage == pytest.approx(_rot((head_on.r_D, 0.0), g.phi), abs=1e-9)
        assert g.t_end == pytest.approx(g.t_engage + cap.capture_time, abs=1e-6)
        assert g.predicted_capture_time == pytest.approx(g.t_end, abs=1e-6)
        assert g.x_end == pytest.approx(_rot(cap.point, g.phi), abs=1e-6)
        assert _angle_diff(g.defender_heading_end, cap.heading + g.phi) <= 1e-6
    assert n_cap >= 10


# ------------------------------------------------------ independent trajectory checks
def test_defender_at_engagement_pose_intruder_at_sensing_range(example, random_run, head_on):
    r_D, rho_A = head_on.r_D, PAPER.rho_A
    for g in _all_games(example, random_run):
        if g.outcome != "capture":
            continue
        d = _agent_at(g.defender, g.t_engage)
        a = _agent_at(g.intruder, g.t_engage)
        assert d[:2] == pytest.approx(_rot((r_D, 0.0), g.phi), abs=1e-9)
        assert _angle_diff(d[2], g.phi) <= 1e-9
        assert a[:2] == pytest.approx(_rot((r_D + rho_A, 0.0), g.phi), abs=1e-9)
        assert math.hypot(*(d[:2] - a[:2])) == pytest.approx(rho_A, abs=1e-9)
        # the defender's first piece ends exactly at the engagement, on the exact length
        assert g.defender[0].t1 == pytest.approx(g.t_engage, abs=1e-9)
        assert g.defender[0].path.length == pytest.approx(head_on.t_A, abs=1e-9)


def test_no_sensing_before_engagement_dense(example, random_run):
    """Dense sampling: defender-intruder distance stays > rho_A before t_engage."""
    for g in _all_games(example, random_run):
        t_stop = g.t_engage if g.outcome == "capture" else g.t_end
        ts = np.linspace(g.t_appear, t_stop, N_DENSE)
        if g.outcome == "capture":
            ts = ts[:-1]
        dist = np.hypot(*(_agent_at(g.defender, ts)[:, :2] - _agent_at(g.intruder, ts)[:, :2]).T)
        assert np.all(dist > PAPER.rho_A), (g.index, float(dist.min()))


def test_intruder_moves_radially_at_speed_nu(example, random_run):
    r_s = PAPER.r_T + PAPER.rho_T
    for g in _all_games(example, random_run):
        t_stop = g.t_engage if g.outcome == "capture" else g.t_end
        ts = np.linspace(g.t_appear, t_stop, 501)
        a = _agent_at(g.intruder, ts)
        r = r_s - PAPER.nu * (ts - g.t_appear)
        np.testing.assert_allclose(a[:, 0], r * math.cos(g.phi), atol=1e-9)
        np.testing.assert_allclose(a[:, 1], r * math.sin(g.phi), atol=1e-9)


def test_capture_agents_meet_only_at_the_end_outside_the_target(example, random_run):
    for g in _all_games(example, random_run):
        if g.outcome != "capture":
            continue
        d_end = _agent_at(g.defender, g.t_end)
        a_end = _agent_at(g.intruder, g.t_end)
        assert math.hypot(*(d_end[:2] - a_end[:2])) <= 1e-6
        assert d_end[:2] == pytest.approx(g.x_end, abs=1e-9)
        assert _angle_diff(d_end[2], g.defender_heading_end) <= 1e-9
        # both arrive at the capture point at the same time
        assert g.defender[-1].t1 == pytest.approx(g.intruder[-1].t1, abs=1e-6)
        # intruder outside the target disk all along
        ts = np.linspace(g.t_appear, g.t_end, N_DENSE)
        a = _agent_at(g.intruder, ts)
        assert np.all(np.hypot(a[:, 0], a[:, 1]) > PAPER.r_T)
        # no earlier meeting: the distance shrinks to 0 only at the end
        ts = np.linspace(g.t_engage, g.t_end, N_DENSE)[:-1]
        sep = np.hypot(*(_agent_at(g.defender, ts)[:, :2] - _agent_at(g.intruder, ts)[:, :2]).T)
        closing = (1.0 + PAPER.nu) * (g.t_end - ts)  # the most they can close in the time left
        assert np.all(sep > 0.0)
        assert np.all(sep <= closing + 1e-6)


def test_breach_defender_reaches_centre_by_breach_time(example, random_run):
    n = 0
    for g in _all_games(example, random_run):
        if g.outcome != "breach":
            continue
        n += 1
        a = _agent_at(g.intruder, g.t_end)
        assert a[:2] == pytest.approx(g.x_end, abs=1e-9)
        assert math.hypot(*a[:2]) == pytest.approx(PAPER.r_T, abs=1e-9)
        d = _agent_at(g.defender, g.t_end)
        assert math.hypot(*d[:2]) <= 1e-9
        assert g.defender[-1].t1 == pytest.approx(g.t_end, abs=1e-9)
    assert n >= 3


def test_games_chain_in_time_and_defender_state(example, random_run):
    for sim in (example, random_run):
        games = sim.games
        assert games[0].t_appear == 0.0
        assert games[0].defender[0].path.start == (0.0, 0.0, 0.0)
        for g in games:
            # pieces are contiguous in time and state
            for agent in (g.defender, g.intruder):
                assert agent[0].t0 == g.t_appear
                for p, q in zip(agent[:-1], agent[1:], strict=True):
                    assert q.t0 == pytest.approx(p.t1, abs=1e-12)
                    e, s = _pose_at(p, p.t1), np.asarray(q.path.start)
                    assert e[:2] == pytest.approx(s[:2], abs=1e-9)
                    assert _angle_diff(e[2], s[2]) <= 1e-9
        for g, h in zip(games[:-1], games[1:], strict=True):
            assert h.t_appear == g.t_end
            end = _agent_at(g.defender, g.t_end)
            start = np.asarray(h.defender[0].path.start)
            assert start[:2] == pytest.approx(end[:2], abs=1e-9)
            assert _angle_diff(start[2], end[2]) <= 1e-9
            assert _angle_diff(start[2], g.defender_heading_end) <= 1e-9
            if g.outcome == "capture":
                assert tuple(start[:2]) == pytest.approx(g.x_end, abs=1e-9)


def test_random_run_has_both_outcomes_and_no_violations(random_run):
    outs = set(random_run.outcomes)
    assert outs == {"capture", "breach"}
    assert all(g.violations == () for g in random_run.games)


def test_json_records(example):
    js = to_json(example)
    assert js["reading"] == "head-on" and js["capture_side"] == "ccw"
    assert len(js["games"]) == 3
    for rec, g in zip(js["games"], example.games, strict=True):
        assert rec["phi"] == g.phi and rec["outcome"] == g.outcome
        assert rec["t_end"] == g.t_end and rec["x_end"] == list(g.x_end)
        assert rec["violations"] == []


def test_engagement_paths_of_length_t_A_over_the_guarding_arcs(head_on):
    """From both chain states, every guarded phi gets an exact path of length t_A*."""
    from reach.dubins import time_to_pose
    from reach.dubins.given_length import path_of_length

    cap = head_on.capture
    states = {"centre": (0.0, 0.0, 0.0), "capture": (*cap.point, cap.heading)}
    for name, xi in states.items():
        n_guarded = 0
        for phi in np.linspace(-math.pi, math.pi, 181, endpoint=False):
            goal = (*_rot((head_on.r_D, 0.0), phi), phi)
            if float(time_to_pose(xi, goal, 1.0, PAPER.omega_D)) > head_on.t_A:
                continue
            n_guarded += 1
            res = path_of_length(xi, goal, PAPER.R_D, head_on.t_A)
            assert res.success, (name, phi, res.message)
            end = res.path.at(res.path.length)
            assert math.hypot(end[0] - goal[0], end[1] - goal[1]) <= 1e-9
            assert _angle_diff(end[2], phi) <= 1e-9
            assert abs(res.path.length - head_on.t_A) <= 1e-9
        expect = head_on.p1 if name == "centre" else head_on.p2
        assert n_guarded / 181 == pytest.approx(expect, abs=2.0 / 181)


# --------------------------------------------------------------------- capture side
def test_capture_side_cw_takes_the_mirror_point(head_on):
    cap = head_on.capture
    assert cap.mirror == pytest.approx((cap.point[0], -cap.point[1]))
    cw = simulate(ARRIVALS[:1], PAPER, "head-on", capture_side="cw", result=head_on)
    ccw = simulate(ARRIVALS[:1], PAPER, "head-on", capture_side="ccw", result=head_on)
    g, h = cw.games[0], ccw.games[0]
    assert g.outcome == h.outcome == "capture" and g.violations == ()
    assert g.x_end == pytest.approx(_rot(cap.mirror, 1.1), abs=1e-6)
    assert h.x_end == pytest.approx(_rot(cap.point, 1.1), abs=1e-6)
    assert g.t_end == pytest.approx(h.t_end, abs=1e-6)  # same capture time by symmetry
    assert _angle_diff(g.defender_heading_end, 1.1 - cap.heading) <= 1e-6
    d, a = _agent_at(g.defender, g.t_end), _agent_at(g.intruder, g.t_end)
    assert math.hypot(*(d[:2] - a[:2])) <= 1e-6


def test_capture_side_random_is_seeded(head_on):
    phis = np.random.default_rng(5).uniform(-math.pi, math.pi, 30)
    cap = head_on.capture

    def sides(sim):
        out = []
        for g in sim.games:
            if g.outcome != "capture":
                out.append(None)
                continue
            ccw = np.allclose(g.x_end, _rot(cap.point, g.phi), atol=1e-6)
            cw = np.allclose(g.x_end, _rot(cap.mirror, g.phi), atol=1e-6)
            assert ccw != cw
            out.append("ccw" if ccw else "cw")
        return out

    a = simulate(phis, PAPER, "head-on", capture_side="random", seed=7, result=head_on)
    b = simulate(phis, PAPER, "head-on", capture_side="random", seed=7, result=head_on)
    c = simulate(phis, PAPER, "head-on", capture_side="random", seed=8, result=head_on)
    g = simulate(phis, PAPER, "head-on", capture_side="random",
                 seed=np.random.default_rng(7), result=head_on)
    assert [to_json(r) for r in a.games] == [to_json(r) for r in b.games]
    assert [to_json(r) for r in a.games] == [to_json(r) for r in g.games]
    assert sides(a) == sides(b)
    assert sides(a) != sides(c)
    assert {"ccw", "cw"} <= set(sides(a))
    assert all(r.violations == () for r in a.games + c.games)


def test_invalid_inputs_raise(head_on):
    with pytest.raises(ValueError, match="capture_side"):
        simulate(ARRIVALS, capture_side="left", result=head_on)
    for bad in ([1.0, math.nan], [math.inf]):
        with pytest.raises(ValueError, match="arrivals"):
            simulate(bad, result=head_on)


# ------------------------------------------------------------------ pointwise reading
@pytest.fixture(scope="module")
def pointwise_run(analysis):
    pw = analysis["pointwise"]
    return pw, simulate(ARRIVALS, PAPER, "pointwise", result=pw)


def test_pointwise_every_game_breaches_without_violations(pointwise_run):
    pw, sim = pointwise_run
    assert pw.p1 == 0.0
    assert sim.outcomes == ("breach", "breach", "breach")
    for g, phi in zip(sim.games, ARRIVALS, strict=True):
        assert g.violations == ()
        assert g.t_end - g.t_appear == pytest.approx(PAPER.rho_T / PAPER.nu, abs=1e-12)
        assert g.x_end == pytest.approx(_rot((PAPER.r_T, 0.0), phi), abs=1e-12)


def test_pointwise_defender_at_centre_at_each_breach(pointwise_run):
    _, sim = pointwise_run
    far = []
    for g in sim.games:
        d = _agent_at(g.defender, g.t_end)
        if math.hypot(*d[:2]) > 1e-9 and not g.violations:
            far.append((g.index, float(math.hypot(*d[:2]))))
    assert far == []


# ------------------------------------------------------------------- first_crossing
def _pl(knots_t, knots_v):
    kt, kv = np.asarray(knots_t, float), np.asarray(knots_v, float)
    lip = float(np.max(np.abs(np.diff(kv) / np.diff(kt))))

    def f(t):
        return np.interp(t, kt, kv)

    return f, lip


def _pl_first_root(knots_t, knots_v):
    """Exact first t with f(t) <= 0 of the piecewise-linear interpolant, or None."""
    if knots_v[0] <= 0:
        return float(knots_t[0])
    for k in range(len(knots_t) - 1):
        a, b = knots_v[k], knots_v[k + 1]
        if a > 0 and b <= 0:
            return float(knots_t[k] + a / (a - b) * (knots_t[k + 1] - knots_t[k]))
    return None


def testfirst_crossing_random_piecewise_linear():
    rng = np.random.default_rng(11)
    n_root = 0
    for _ in range(200):
        m = int(rng.integers(3, 40))
        # knots at least half the mean spacing apart (a moderate Lipschitz constant)
        kt = np.linspace(0.0, 10.0, m)
        kt[1:-1] += rng.uniform(-0.25, 0.25, m - 2) * (10.0 / (m - 1))
        kv = rng.uniform(0.02, 3.0, m)
        # a few dips, some narrower than the sample spacing 10 / 256
        for _ in range(int(rng.integers(0, 3))):
            j = int(rng.integers(1, m - 1))
            kv[j] = -rng.uniform(1e-4, 1.0)
        f, lip = _pl(kt, kv)
        expect = _pl_first_root(kt, kv)
        got = first_crossing(f, 0.0, 10.0, lip)
        if expect is None:
            assert got is None
        else:
            n_root += 1
            assert got is not None
            assert expect - 1e-12 <= got <= expect + 1e-10 + 1e-12, (expect, got)
            assert f(got) <= 0
    assert n_root > 80


def testfirst_crossing_between_samples():
    # a narrow dip (width 2e-4) centred between the samples of the 256-point first pass
    h = 1.0 / 256
    c = 100.5 * h
    f, lip = _pl([0.0, c - 1e-3, c, c + 1e-3, 1.0], [1.0, 0.01, -1e-3, 0.01, 1.0])
    samples = f(np.linspace(0.0, 1.0, 257))
    assert np.all(samples > 0)  # invisible to the samples
    expect = _pl_first_root([0.0, c - 1e-3, c, c + 1e-3, 1.0], [1.0, 0.01, -1e-3, 0.01, 1.0])
    got = first_crossing(f, 0.0, 1.0, lip)
    assert got is not None and 0.0 <= got - expect <= 1e-10 + 1e-15


def testfirst_crossing_takes_the_first_of_several_roots():
    kt = [0.0, 1.0, 1.3, 2.0, 3.0, 5.0]
    kv = [2.0, 0.5, -0.01, 1.0, -5.0, 1.0]
    f, lip = _pl(kt, kv)
    got = first_crossing(f, 0.0, 5.0, lip)
    assert got == pytest.approx(_pl_first_root(kt, kv), abs=1e-10)
    assert got < 1.3


def testfirst_crossing_touch_without_crossing():
    c = math.pi / 10  # not a sample point
    # a V whose minimum is just above 0: no crossing
    assert first_crossing(lambda t: 3.0 * np.abs(t - c) + 1e-9, 0.0, 1.0, 3.0) is None
    # a smooth tangency from above
    assert first_crossing(lambda t: (t - c) ** 2 + 1e-6, 0.0, 1.0, 2.0) is None
    # touching exactly 0 at one point: documented as not reported (narrower than tol);
    # reporting c itself would also be honest
    got = first_crossing(lambda t: 3.0 * np.abs(t - c), 0.0, 1.0, 3.0)
    assert got is None or abs(got - c) <= 1e-10


def testfirst_crossing_jump():
    c = math.e / 3.0
    got = first_crossing(lambda t: np.where(t < c, 1.0, -1.0), 0.0, 2.0, 1.0)
    assert got is not None and 0.0 <= got - c <= 1e-10
    # a jump down that stays positive is no crossing
    assert first_crossing(lambda t: np.where(t < c, 1.0, 0.25), 0.0, 2.0, 1.0) is None


def testfirst_crossing_edge_cases():
    f = lambda t: np.asarray(t) - 0.5  # noqa: E731
    assert first_crossing(f, 1.0, 1.0, 1.0) is None  # empty interval
    assert first_crossing(f, 2.0, 1.0, 1.0) is None
    assert first_crossing(f, 0.7, 2.0, 1.0) is None  # positive throughout
    assert first_crossing(lambda t: 0.5 - np.asarray(t), 0.7, 2.0, 1.0) == 0.7  # at t0
    g = lambda t: 0.5 - np.asarray(t)  # noqa: E731
    assert first_crossing(g, 0.0, 0.5, 1.0) == pytest.approx(0.5, abs=1e-10)  # at t1


def testfirst_crossing_smooth_against_brute_force():
    """Sums of sinusoids; oracle: a fine grid (curvature-certified) plus bisection."""
    rng = np.random.default_rng(5)
    checked = 0
    for _ in range(40):
        k = int(rng.integers(1, 4))
        amp, w, ph = rng.uniform(0.2, 1.0, k), rng.uniform(0.5, 6.0, k), rng.uniform(0, 6.3, k)
        off = float(rng.uniform(0.3, 1.0) * amp.sum())
        lip = float(np.sum(amp * w))

        def f(t, amp=amp, w=w, ph=ph, off=off):
            t = np.asarray(t, float)[..., None]
            return off + np.sum(amp * np.sin(w * t + ph), axis=-1)

        curv = float(np.sum(amp * w**2))  # |f''| bound
        grid = np.linspace(0.0, 10.0, 200_001)
        v = f(grid)
        neg = np.flatnonzero(v <= 0)
        h = grid[1] - grid[0]
        first = neg[0] if neg.size else len(grid)
        # certified: on a grid interval f >= min(end values) - curv h^2 / 8, so no dip
        # below 0 hides between the grid points before `first` (else: a near-tangency, skip)
        if np.any(v[:first] <= curv * h * h / 8):
            continue
        checked += 1
        got = first_crossing(f, 0.0, 10.0, lip)
        if not neg.size:
            assert got is None
            continue
        if first == 0:
            assert got == 0.0
            continue
        lo, hi = grid[first - 1], grid[first]
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if f(mid) <= 0:
                hi = mid
            else:
                lo = mid
        assert got is not None and abs(got - hi) <= 1e-9, (got, hi)
    assert checked >= 20


# ------------------------------------------------------------------- Separation bounds
def _random_piece(rng, t_lo, t_hi):
    from reach.dubins import DubinsPath
    from reach.dubins.motion import Piece

    word = "".join(rng.choice(list("LSR"), size=int(rng.integers(1, 4))))
    segs = tuple(float(v) for v in rng.uniform(0.0, 4.0, len(word)))
    start = (float(rng.uniform(-5, 5)), float(rng.uniform(-5, 5)),
             float(rng.uniform(-math.pi, math.pi)))
    path = DubinsPath(start, float(rng.uniform(0.2, 3.0)), word, segs)
    return Piece(float(rng.uniform(t_lo, t_hi)), float(rng.uniform(0.2, 1.5)), path)


def test_separation_bounds_are_lower_bounds_of_the_exact_distance():
    """Each interval bound is below the distance sampled densely with the independent
    integrator, on random motions that start, turn, switch and stop inside the window."""
    from reach.dubins.motion import Separation

    rng = np.random.default_rng(23)
    tight = 0
    for _ in range(300):
        a = _random_piece(rng, -1.0, 2.0)
        b = _random_piece(rng, -1.0, 2.0) if rng.random() < 0.8 else None
        offset = float(rng.uniform(0.0, 3.0))
        t0, t1 = sorted(rng.uniform(-1.0, 8.0, 2))
        ts = np.sort(np.r_[t0, t1, rng.uniform(t0, t1, int(rng.integers(0, 30)))])
        f, bound = Separation(a, b, offset).with_bounds(ts)
        for i in range(len(ts) - 1):
            dense = np.linspace(ts[i], ts[i + 1], 400)
            xa = _pose_at(a, dense)[:, :2]
            xb = _pose_at(b, dense)[:, :2] if b is not None else 0.0 * xa
            true_min = float(np.min(np.linalg.norm(xa - xb, axis=1)) - offset)
            assert bound[i] <= true_min + 1e-9, (i, bound[i], true_min)
            tight += bound[i] > true_min - 1e-3
        xa = _pose_at(a, ts)[:, :2]
        xb = _pose_at(b, ts)[:, :2] if b is not None else 0.0 * xa
        np.testing.assert_allclose(f, np.linalg.norm(xa - xb, axis=1) - offset, atol=1e-9)
    assert tight > 100  # the bounds are not vacuous


def test_separation_certifies_an_approach_to_contact_in_one_pass():
    """Head-on approach to distance exactly rho at the window end (the engagement): the
    expansion bound proves no earlier contact from the first 257 samples."""
    from reach.dubins import DubinsPath
    from reach.dubins.motion import Piece, Separation

    d = Piece(0.0, 1.0, DubinsPath((0.0, 0.0, 0.0), 2.0, "S", (10.0,)))
    a = Piece(0.0, 0.8, DubinsPath((3.0 + 18.0, 0.0, math.pi), 0.5, "S", (8.0,)))
    sep = Separation(d, a, 3.0)
    calls = []
    orig = sep.with_bounds
    sep.with_bounds = lambda ts: calls.append(len(ts)) or orig(ts)
    assert first_crossing(sep, 0.0, 10.0 - 1e-9, sep.lipschitz) is None
    assert calls == [257]
    # and the contact itself is found when the window reaches it
    hit = first_crossing(sep, 0.0, 10.0, sep.lipschitz)
    assert hit is not None and abs(hit - 10.0) <= 1e-9
