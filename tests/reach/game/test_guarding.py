"""Tests for reach.game.guarding: theta_G(xi_D) = {phi : tau(xi_D, phi) <= t_A*}.

Oracles: dense sampling of tau (20000 arrival angles through engagement_time), the sign of
tau - t_A* on both sides of every interval end, and the rotational symmetry of the game
(rotating the defender by alpha about the target rotates the arc by alpha).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.game.engagement import engagement_radius
from reach.game.guarding import engagement_time, guarding_arc
from reach.params import GameParams

TWO_PI = 2 * math.pi
N_DENSE = 20_000
STEP = TWO_PI / N_DENSE
PHI = -math.pi + STEP * np.arange(N_DENSE)
N_GRID = 1440  # guarding_arc's default: sub-intervals narrower than 2 pi / N_GRID may be missed


def _random_cases(n, seed):
    """(xi_D, r_D, t_A, omega_D): defender anywhere in a disk of radius 25, any heading."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        r, a = rng.uniform(0, 25), rng.uniform(-math.pi, math.pi)
        xi = (r * math.cos(a), r * math.sin(a), rng.uniform(-math.pi, math.pi))
        out.append((xi, rng.uniform(3, 15), rng.uniform(2, 25), rng.uniform(0.3, 1.2)))
    return out


def _paper_cases():
    p = GameParams.paper()
    er = engagement_radius(p, "head-on")
    return [
        ((0.0, 0.0, 0.0), er.r_D, er.t_A, p.omega_D),  # p1 of the head-on reading (full)
        ((0.0, 0.0, 0.0), er.r_D, 12.0, p.omega_D),  # partial arc from the centre
        ((15.72, 0.0, 0.18), er.r_D, er.t_A, p.omega_D),  # about the head-on capture state
    ]


CASES = _paper_cases() + _random_cases(150, seed=3)


@pytest.fixture(scope="module")
def arcs():
    """(case, arc, dense inside-mask) for every case, computed once."""
    out = []
    for xi, r_D, t_A, w in CASES:
        arc = guarding_arc(xi, r_D, t_A, w)
        tau = engagement_time(np.asarray(xi), PHI, r_D, w)
        out.append(((xi, r_D, t_A, w), arc, tau <= t_A))
    return out


def _runs(mask):
    """Cyclic runs of True in ``mask``: list of (start index, length)."""
    n = len(mask)
    if mask.all():
        return [(0, n)]
    k0 = int(np.argmin(mask))  # start the scan at a False
    m = np.roll(mask, -k0)
    runs, i = [], 0
    while i < n:
        if m[i]:
            j = i
            while j < n and m[j]:
                j += 1
            runs.append(((i + k0) % n, j - i))
            i = j
        else:
            i += 1
    return runs


def _ends(arc):
    return np.array([e for iv in arc.intervals for e in iv])


def _near_end(phi, arc, dist):
    if not arc.intervals or arc.is_full:
        return np.zeros(phi.shape, bool)
    e = _ends(arc)
    d = np.abs(np.remainder(phi[:, None] - e[None, :] + math.pi, TWO_PI) - math.pi)
    return d.min(axis=1) <= dist


def test_cases_cover_partial_full_empty_and_multi_interval(arcs):
    kinds = {"full": 0, "empty": 0, "partial": 0, "multi": 0}
    for _, arc, _ in arcs:
        if arc.is_full:
            kinds["full"] += 1
        elif not arc.intervals:
            kinds["empty"] += 1
        else:
            kinds["partial"] += 1
            kinds["multi"] += len(arc.intervals) >= 2
    assert all(v >= 3 for v in kinds.values()), kinds


def test_measure_agrees_with_dense_sampling(arcs):
    """Within the sampling resolution, except for sampled sub-intervals narrower than the
    documented resolution 2 pi / n_grid of guarding_arc (those may be missed)."""
    for case, arc, inside in arcs:
        sampled = inside.mean() * TWO_PI
        narrow = [n * STEP for _, n in _runs(inside) if n * STEP < 2 * TWO_PI / N_GRID]
        tol = (2 * len(arc.intervals) + 2) * STEP + sum(narrow)
        assert abs(arc.measure - sampled) <= tol, (case, arc.measure, sampled)
        assert arc.fraction == pytest.approx(arc.measure / TWO_PI, rel=1e-15)


def test_membership_agrees_with_dense_sampling(arcs):
    for case, arc, inside in arcs:
        narrow = np.zeros(N_DENSE, bool)
        for k, n in _runs(inside):
            if n * STEP < 2 * TWO_PI / N_GRID:
                narrow[(k + np.arange(n)) % N_DENSE] = True
        ok = (arc.contains(PHI) == inside) | _near_end(PHI, arc, 2 * STEP) | narrow
        assert ok.all(), (case, PHI[~ok][:5])


def test_interval_ends_are_sign_changes_of_tau_minus_tA(arcs):
    d = 1e-9
    n_ends = 0
    for (xi, r_D, t_A, w), arc, _ in arcs:
        if arc.is_full or not arc.intervals:
            continue
        for lo, hi in arc.intervals:
            tau = engagement_time(np.asarray(xi), np.array([lo - d, lo + d, hi - d, hi + d]),
                                  r_D, w)
            assert tau[0] > t_A and tau[1] <= t_A, (xi, lo, tau[:2] - t_A)
            assert tau[2] <= t_A and tau[3] > t_A, (xi, hi, tau[2:] - t_A)
            n_ends += 2
    assert n_ends >= 100


def test_intervals_are_sorted_disjoint_and_in_range(arcs):
    for _, arc, _ in arcs:
        iv = arc.intervals
        for lo, hi in iv:
            assert -math.pi <= lo < math.pi and lo < hi <= lo + TWO_PI
        for (_, b0), (a1, _) in zip(iv, iv[1:], strict=False):
            assert b0 < a1
        if len(iv) >= 2:  # the last one may wrap past pi but not onto the first
            assert iv[-1][1] < iv[0][0] + TWO_PI
        assert arc.measure <= TWO_PI + 1e-12


@pytest.mark.parametrize("alpha", [0.9, -2.4, math.pi])
def test_rotating_the_defender_rotates_the_arc(arcs, alpha):
    c, s = math.cos(alpha), math.sin(alpha)
    for (xi, r_D, t_A, w), arc, inside in arcs[:60]:
        if any(n * STEP < 2 * TWO_PI / N_GRID for _, n in _runs(inside)):
            continue  # below the documented resolution (see test_narrow_arc_is_not_missed)
        xr = (c * xi[0] - s * xi[1], s * xi[0] + c * xi[1], xi[2] + alpha)
        rot = guarding_arc(xr, r_D, t_A, w)
        assert rot.measure == pytest.approx(arc.measure, abs=1e-8)
        assert len(rot.intervals) == len(arc.intervals)
        if arc.is_full or not arc.intervals:
            continue
        e0 = np.sort(np.remainder(_ends(arc) + alpha, TWO_PI))
        e1 = np.sort(np.remainder(_ends(rot), TWO_PI))
        gap = np.abs(np.remainder(e0[:, None] - e1[None, :] + math.pi, TWO_PI) - math.pi)
        assert gap.min(axis=1).max() <= 1e-8, (xi, alpha)


@pytest.mark.parametrize("t_A", [10.0, 12.0, 14.0, 23.3333])
def test_defender_at_centre_measure_is_heading_independent(t_A):
    """The paper ("Probability of a Single Capture"): at the target centre |theta_G| does not
    depend on the heading. Checked, not assumed: 24 headings, and against dense sampling."""
    p = GameParams.paper()
    r_D = engagement_radius(p, "head-on").r_D
    headings = np.linspace(-math.pi, math.pi, 24, endpoint=False) + 0.013
    m = [guarding_arc((0.0, 0.0, h), r_D, t_A, p.omega_D).measure for h in headings]
    assert max(m) - min(m) <= 1e-8, m
    for h in headings[::6]:
        inside = engagement_time(np.array([0.0, 0.0, h]), PHI, r_D, p.omega_D) <= t_A
        assert abs(inside.mean() * TWO_PI - m[0]) <= 4 * STEP


def test_centre_arc_is_centred_on_the_heading():
    """From the centre the arc is symmetric about the defender's heading (mirror symmetry)."""
    p = GameParams.paper()
    r_D = engagement_radius(p, "head-on").r_D
    for h in (0.0, 1.0, -2.5):
        arc = guarding_arc((0.0, 0.0, h), r_D, 12.0, p.omega_D)
        assert len(arc.intervals) == 1
        lo, hi = arc.intervals[0]
        assert abs(math.remainder(0.5 * (lo + hi) - h, TWO_PI)) <= 1e-8


def test_bad_inputs_raise_naming_the_argument():
    with pytest.raises(ValueError, match="r_D"):
        guarding_arc((0, 0, 0), 0.0, 1.0, 0.5)
    with pytest.raises(ValueError, match="omega_D"):
        guarding_arc((0, 0, 0), 1.0, 1.0, -1.0)
    with pytest.raises(ValueError, match="t_A"):
        guarding_arc((0, 0, 0), 1.0, -1.0, 0.5)
    with pytest.raises(ValueError, match="xi_D"):
        guarding_arc((0, 0, math.nan), 1.0, 1.0, 0.5)


def test_narrow_arc_is_not_missed():
    """An arc 0.0019 rad wide, narrower than the grid step 2 pi / 1440 = 0.0044 (was missed
    before the local-minimum search)."""
    xi = (-0.25636131116937666, -10.402784399299932, -1.7438196924917424)
    r_D, t_A, w = 10.81103237259816, 3.1002815863702766, 0.5200087718951762
    inside = engagement_time(np.asarray(xi), PHI, r_D, w) <= t_A
    assert inside.sum() >= 5  # the dense samples see an arc
    arc = guarding_arc(xi, r_D, t_A, w)
    assert abs(arc.measure - inside.mean() * TWO_PI) <= 4 * STEP


def test_single_reachable_angle_is_not_the_whole_circle():
    """A defender already at the engagement pose of phi = 0, with the pointwise t_A*: only
    angles near 0 qualify; a single inside sample once became the whole circle."""
    p = GameParams.paper()
    e = engagement_radius(p, "pointwise")
    arc = guarding_arc((e.r_D, 0.0, 0.0), e.r_D, e.t_A, p.omega_D)
    dense = engagement_time(np.array([e.r_D, 0.0, 0.0]), PHI, e.r_D, p.omega_D) <= e.t_A
    assert arc.fraction <= dense.mean() + 4 / len(PHI)
    assert arc.contains(np.array([0.0]))[0]
