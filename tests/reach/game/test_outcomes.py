"""Tests for reach.game.outcomes: the four outcomes of a head-on engagement over r.

Oracles, independent of the module's translated boundary: the dominance region recomputed
at each spot radius (``head_on(params, r).region``) and sampled densely on the target disk
(breach under the pointwise reading) and on an annulus beyond the TSR boundary circle
(escape); the straight head-on meeting point in closed form, rho_A / (1 + nu) ahead of the
defender (breach under the head-on reading); the boundary of C(r) recomputed at r for the
closest and farthest distances.
"""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest

from reach.game import (
    BREACH_ONLY,
    BREACH_OR_ESCAPE,
    CAPTURE_ONLY,
    ESCAPE_ONLY,
    GUARANTEED,
    HEAD_ON,
    OUTCOMES,
    PAPER_READINGS,
    POINTWISE,
    RHO_T_FALLBACK,
    classify_outcomes,
    head_on,
    outcome_examples,
)
from reach.params import GameParams

PARAMS = {
    "paper": GameParams.paper(),
    # drawn once with numpy.random.default_rng(31), rounded (as in test_engagement.py)
    "random-a": GameParams(r_T=5.358, rho_T=12.648, rho_A=4.915, nu=0.606, omega_A=1.803,
                           omega_D=1.187),
}
STEP = 0.01  # radius grid of the scans here (length)
MARGIN = 0.15  # spot radii keep this far from any change of the classification (length)
SAMPLE = 0.05  # spacing of the oracle's samples (length)
ANNULUS = 5.0  # the escape oracle samples |x| in (r_T + rho_T, r_T + rho_T + ANNULUS]
VERTEX_GAP = 0.05  # how much closer to an extreme the refinement may get than a vertex


@functools.cache
def base(name: str):
    """C(0) of the named parameters (local frame), once per name."""
    return head_on(PARAMS[name], 0.0).region("local").boundary()


@functools.cache
def scan(name: str, reading: str):
    p = PARAMS[name]
    return classify_outcomes(p, reading, base(name), np.arange(0.0, p.r_max, STEP))


def polar_samples(r_lo: float, r_hi: float) -> np.ndarray:
    """Points of the annulus r_lo <= |x| <= r_hi about the origin, about SAMPLE apart."""
    pts = []
    for rho in np.arange(r_lo, r_hi + SAMPLE / 2, SAMPLE):
        n = max(8, int(2 * math.pi * rho / SAMPLE))
        a = np.linspace(0.0, 2 * math.pi, n, endpoint=False)
        pts.append(np.column_stack([rho * np.cos(a), rho * np.sin(a)]))
    return np.concatenate(pts)


def oracle(p: GameParams, reading: str, r: float) -> tuple[bool, bool]:
    """(breach, escape) at radius r from C recomputed at r and sampled, or closed form."""
    region = head_on(p, r).region("local")
    if reading == POINTWISE:
        breach = bool(region.contains(polar_samples(0.0, p.r_T)).any())
    else:
        breach = r + p.rho_A / (1 + p.nu) < p.r_T
    beyond = polar_samples(p.r_spawn + SAMPLE, p.r_spawn + ANNULUS)
    return breach, bool(region.contains(beyond).any())


def on_edge(region, point, eps: float = 1e-6) -> bool:
    """Points of C and points outside it lie within ``eps`` of ``point``."""
    a = np.linspace(0.0, 2 * math.pi, 16, endpoint=False)
    inside = region.contains(np.asarray(point) + eps * np.column_stack([np.cos(a), np.sin(a)]))
    return bool(inside.any() and not inside.all())


def outcome_of(breach: bool, escape: bool) -> str:
    return {(True, False): BREACH_ONLY, (False, True): ESCAPE_ONLY,
            (False, False): CAPTURE_ONLY, (True, True): BREACH_OR_ESCAPE}[(breach, escape)]


def spot_radii(s, n_random: int = 6) -> list[float]:
    """Radii at least MARGIN from every change of the classification: the midpoint of each
    long enough run of each outcome, and a few seeded random ones."""
    change = s.radii[1:][(np.diff(s.breach.astype(int)) != 0)
                         | (np.diff(s.escape.astype(int)) != 0)]
    lo, hi = s.radii[0], s.radii[-1]

    def safe(r):
        return not len(change) or np.abs(change - r).min() > MARGIN

    spots = [0.5 * (a + b) for o in OUTCOMES for a, b in s.runs(o) if b - a > 2 * MARGIN]
    rng = np.random.default_rng(7)
    spots += [r for r in rng.uniform(lo, hi, 200) if safe(r)][:n_random]
    return sorted(r for r in spots if safe(r))


@pytest.mark.parametrize("name", sorted(PARAMS))
@pytest.mark.parametrize("reading", PAPER_READINGS)
def test_classification_matches_the_recomputed_region(name, reading):
    s = scan(name, reading)
    spots = spot_radii(s)
    assert len(spots) >= 4
    for r in spots:
        k = int(np.argmin(np.abs(s.radii - r)))
        got = (bool(s.breach[k]), bool(s.escape[k]))
        assert got == oracle(PARAMS[name], reading, float(s.radii[k])), (r, got)


@pytest.mark.parametrize("name", sorted(PARAMS))
def test_head_on_breach_is_the_straight_meeting_point_inside_the_target(name):
    p = PARAMS[name]
    s = scan(name, HEAD_ON)
    r_meet = p.r_T - p.rho_A / (1 + p.nu)  # defender radius whose meeting point is on r_T
    away = np.abs(s.radii - r_meet) > 1e-9
    assert np.array_equal(s.breach[away], (s.radii < r_meet)[away])
    ex = outcome_examples(p, HEAD_ON, base(name))
    assert ex.meeting_offset == pytest.approx(p.rho_A / (1 + p.nu), abs=1e-9)


def test_the_outcomes_partition_the_radii():
    s = scan("paper", POINTWISE)
    masks = np.stack([s.mask(o) for o in OUTCOMES])
    assert np.array_equal(masks.sum(axis=0), np.ones(len(s.radii)))
    for o in OUTCOMES:
        for a, b in s.runs(o):
            inside = (s.radii >= a) & (s.radii <= b)
            assert s.mask(o)[inside].all()
            k0, k1 = np.flatnonzero(inside)[[0, -1]]
            # maximal: the grid radii just outside have another outcome
            assert k0 == 0 or not s.mask(o)[k0 - 1]
            assert k1 == len(s.radii) - 1 or not s.mask(o)[k1 + 1]


@pytest.mark.parametrize("reading", PAPER_READINGS)
def test_examples_show_their_outcome(reading):
    p = PARAMS["paper"]
    exs = outcome_examples(p, reading, base("paper"))
    assert list(exs.examples) == list(OUTCOMES)  # the paper's parameters give all four
    for outcome, ex in exs.examples.items():
        lo, hi = ex.interval
        assert 0.0 <= lo <= ex.r <= hi <= ex.params.r_max + 1e-12
        assert ex.params.replace(rho_T=p.rho_T) == p  # only rho_T may be reduced
        assert outcome_of(*oracle(ex.params, reading, ex.r)) == outcome
        # closest and farthest points of C(r), against C's boundary recomputed at r: on
        # its edge, no vertex beyond them, the nearest vertex within the grid's reach
        region = head_on(ex.params, ex.r).region("local")
        d = np.linalg.norm(region.boundary().vertices(), axis=1)
        assert on_edge(region, ex.farthest.point)
        assert np.hypot(*ex.farthest.point) == pytest.approx(ex.farthest.distance, abs=1e-9)
        assert -1e-9 <= ex.farthest.distance - d.max() < VERTEX_GAP
        if bool(region.contains(np.zeros(2))):
            assert ex.closest.inside and ex.clearance == 0.0
        else:
            assert on_edge(region, ex.closest.point)
            assert -1e-9 <= d.min() - ex.clearance < VERTEX_GAP


@pytest.mark.parametrize("reading", PAPER_READINGS)
def test_a_missing_outcome_is_sought_with_a_narrower_tsr(reading):
    p = PARAMS["paper"]
    ex = outcome_examples(p, reading, base("paper")).examples[BREACH_OR_ESCAPE]
    assert ex.params.rho_T in RHO_T_FALLBACK
    # every width tried before it (the given one first) produces no such radius
    for rho_T in (p.rho_T, *RHO_T_FALLBACK):
        if rho_T == ex.params.rho_T:
            break
        q = p.replace(rho_T=rho_T)
        rs = np.arange(0.0, q.r_max, STEP)
        assert not classify_outcomes(q, reading, base("paper"), rs).mask(BREACH_OR_ESCAPE).any()


def test_errors_name_the_valid_choices():
    s = scan("paper", POINTWISE)
    with pytest.raises(ValueError, match="breach only"):
        s.mask("capture")
    with pytest.raises(ValueError, match="pointwise"):
        classify_outcomes(PARAMS["paper"], GUARANTEED, base("paper"), [1.0])
    alias = classify_outcomes(PARAMS["paper"], "head_on", base("paper"), s.radii)
    assert alias.reading == HEAD_ON


def test_results_have_short_reprs():
    exs = outcome_examples(PARAMS["paper"], HEAD_ON, base("paper"))
    for obj in (scan("paper", HEAD_ON), exs, *exs.examples.values()):
        assert len(repr(obj)) < 300 and repr(obj).count("\n") == 0
