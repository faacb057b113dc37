"""Certificates and the breach search under a capture radius eps (issue 21), at the paper's
engagement r = r_T - rho_A / (1 + nu) = 8.333 (the head-on r_D* of point capture).

Oracles: the certified margin of a reported path against dense samples of t_D,eps along it
(the batch of the disk kernel the certificate calls: this checks the certificate's events,
the disk time itself is checked against brute force in tests/reach/dubins/test_disk_exact.py); a
fixed path's margin cannot grow with eps; and the one-row and batched disk times agree."""

from __future__ import annotations

import numpy as np
import pytest

from reach.certify.certificate import path_margin
from reach.dubins import DiskTimeField, solve_to_disk
from reach.dubins.disk import disk_length
from reach.game import head_on, head_on_breach
from reach.params import GameParams

PAPER = GameParams.paper()
R_PAPER = PAPER.r_T - PAPER.rho_A / (1 + PAPER.nu)
XI_D = (R_PAPER, 0.0, 0.0)


def _dense_margin(path, eps):
    u = np.linspace(0.0, path.length, 20001)
    pts = path.at(u)[:, :2]
    tD = solve_to_disk(XI_D, pts, PAPER.R_D, eps).length  # defender speed 1
    return float(np.min(tD - u / PAPER.nu))


@pytest.fixture(scope="module")
def search_01():
    return head_on_breach(head_on(PAPER.replace(capture_radius=0.1), R_PAPER))


@pytest.mark.slow
def test_certified_breach_at_eps_0_1(search_01):
    s = search_01
    assert s.breached and s.margin >= 0.099, s
    dense = _dense_margin(s.best.path, 0.1)
    assert s.margin <= dense + 1e-9  # exact infimum: never above the samples
    assert dense - s.margin < 1e-4


@pytest.mark.slow
def test_certified_breach_at_eps_0_179():
    s = head_on_breach(head_on(PAPER.replace(capture_radius=0.179), R_PAPER))
    assert s.breached and s.margin > 0.0, s
    assert s.margin <= _dense_margin(s.best.path, 0.179) + 1e-9


@pytest.mark.slow
def test_a_path_margin_does_not_grow_with_eps(search_01):
    path = search_01.best.path
    prev = np.inf
    for eps in (0.0, 0.01, 0.05, 0.1, 0.15, 0.2):
        field = DiskTimeField(1.0, PAPER.omega_D, eps)
        m = path_margin(path, PAPER.nu, field, XI_D).value
        assert m <= prev + 1e-9
        prev = m


def test_point_capture_search_unchanged_in_its_best_margin():
    s = head_on_breach(head_on(PAPER, R_PAPER))
    assert s.margin == pytest.approx(0.2242796441665309, abs=1e-9)  # as before eps existed


def test_compiled_twin_agrees_with_the_batched_construction():
    rng = np.random.default_rng(11)
    P = np.concatenate([rng.uniform(-6, 6, (400, 2)), rng.uniform(-2.5, 2.5, (400, 2))])
    start = (0.4, -0.3, 1.1)
    for eps in (0.05, 0.4, 1.2):
        sol = solve_to_disk(start, P, 1.3, eps)
        twin = np.array([disk_length(*start, 1.3, eps, *p) for p in P])
        assert np.allclose(twin[:, 0], sol.length, atol=1e-12)
        assert np.allclose(np.cos(twin[:, 1] - sol.heading), 1.0, atol=1e-12)
