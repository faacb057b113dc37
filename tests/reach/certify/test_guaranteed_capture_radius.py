"""The guaranteed region G under a capture radius eps (issue 21), on a coarse lattice: every
settled state is reached strictly before the defender can come within eps of it (checked
with the batched eps-disk times, not the compiled twin the lattice uses), and G shrinks."""

from __future__ import annotations

import functools

import numpy as np
import pytest

from reach.certify import LatticeResolution
from reach.certify.certificate import path_margin
from reach.dubins import DiskTimeField, solve_to_disk
from reach.game import head_on, head_on_guaranteed
from reach.params import GameParams

P = GameParams.paper()
RES = LatticeResolution(0.1, 16)
R_PAPER = 25 / 3
EPS = 0.2


@functools.cache
def region(eps):
    return head_on_guaranteed(head_on(P.replace(capture_radius=eps), R_PAPER), RES)


def test_states_are_reached_before_the_defender_comes_within_eps():
    g = region(EPS)
    pts = g.states.node_positions()
    tD = solve_to_disk(g.xi_D, pts, P.R_D, EPS).length
    assert np.all(g.states.times < tD)
    assert not g.truncated


@pytest.mark.slow
def test_G_shrinks_with_eps():
    g0, g1 = region(0.0), region(EPS)
    assert g1.n_states < g0.n_states
    assert g1.area < g0.area


@pytest.mark.parametrize("k", [0, 1, 2])
def test_lattice_paths_are_certified_under_eps(k):
    g = region(EPS)
    s = g.states
    idx = np.argsort(-s.margin)[[10, len(s.margin) // 2, len(s.margin) - 10]][k]
    m = path_margin(s.path_to_state(int(idx)), P.nu, DiskTimeField(1.0, P.omega_D, EPS),
                    g.xi_D)
    assert m.value > 0.0
