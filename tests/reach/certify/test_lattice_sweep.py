"""Tests for reach.certify.lattice: the compiled sweep is the sweep its docstring describes.

The oracle is a plain Python transcription of the breadth-first sweep (each primitive
tried in queue order, a state settled by its first admissible arrival), calling the same
compiled :func:`~reach.certify.piece_events.piece_margin`. Every settled state, its order,
parent and margins must agree exactly, also when the state budget truncates the sweep.
Coarse lattices (h = 0.2, K = 8 and h = 0.1, K = 16).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.certify import lattice
from reach.certify.defender import DefenderModel
from reach.certify.defender_kernels import t_D
from reach.certify.guaranteed import LatticeResolution
from reach.certify.kernel_records import IntruderRecord, LatticeRecord
from reach.certify.piece_events import NO_SEGMENT, piece_margin
from reach.game import head_on, head_on_guaranteed
from reach.params import GameParams


def one_at_a_time_sweep(ia, dfd, lat, eps, max_states):
    """The sweep as a FIFO queue, one primitive at a time (the order of the docstring)."""
    xA, yA, psiA, RA, nu = ia
    x0, y0, h, nx, ny, nk, m, n_sub = lat
    dpsi = 2.0 * math.pi / nk
    ell = m * RA * dpsi
    dt = ell / nu
    cs = [math.cos(psiA + k * dpsi) for k in range(nk)]
    sn = [math.sin(psiA + k * dpsi) for k in range(nk)]
    visited = set()
    d0 = t_D(dfd, xA, yA)
    i0, j0 = math.floor((xA - x0) / h), math.floor((yA - y0) / h)
    Q = []  # (x, y, k, s, parent, margin, node margin)
    if d0 > eps and 0 <= i0 < nx and 0 <= j0 < ny:
        visited.add((j0 * nx + i0) * nk)
        Q.append((xA, yA, 0, 0, -1, d0, d0))
    head = 0
    while head < len(Q):
        x, y, k, s, _, qm, _ = Q[head]
        for c in (-1, 0, 1):
            k2 = (k + c * m) % nk
            if c == 0:
                x2, y2 = x + ell * cs[k], y + ell * sn[k]
            else:
                x2 = x + c * RA * (sn[k2] - sn[k])
                y2 = y - c * RA * (cs[k2] - cs[k])
            i, j = math.floor((x2 - x0) / h), math.floor((y2 - y0) / h)
            if i < 0 or j < 0 or i >= nx or j >= ny:
                continue
            sid = (j * nx + i) * nk + k2
            if sid in visited:
                continue
            lower, m_end = piece_margin((x, y, psiA + k * dpsi),
                                        (c, ell, NO_SEGMENT, 0.0, NO_SEGMENT, 0.0), s * dt, ia,
                                        dfd, n_sub, eps)
            if lower <= eps:
                continue
            if len(Q) >= max_states:
                return Q, True
            visited.add(sid)
            Q.append((x2, y2, k2, s + 1, head, min(lower, qm), m_end))
        head += 1
    return Q, False


@pytest.mark.parametrize(("capture_radius", "resolution", "max_states"), [
    (0.0, LatticeResolution(0.2, 8), 400_000_000),
    (0.1, LatticeResolution(0.2, 8), 400_000_000),
    (0.0, LatticeResolution(0.1, 16), 20_000),  # truncated
])
def test_the_compiled_sweep_is_the_one_at_a_time_sweep(capture_radius, resolution,
                                                        max_states):
    params = GameParams(r_T=10.0, rho_T=20.0, rho_A=3.0, nu=0.8, omega_A=1.5, omega_D=0.5,
                        capture_radius=capture_radius)
    s = head_on_guaranteed(head_on(params, 0.0), resolution, boundary="cells").states
    ia = IntruderRecord.of(s.xi_A, s.field_A)
    dfd = DefenderModel.from_field(s.xi_D, s.field_D).record()
    lat = LatticeRecord.on(s.origin, s.shape, resolution, s.field_A.radius)
    got = lattice.lattice_search(ia, dfd, lat, 0.0, max_states)
    want, truncated = one_at_a_time_sweep(ia, dfd, lat, 0.0, max_states)
    assert got[7] == truncated == (max_states < 400_000_000)
    assert got[0].size == len(want) > 1000
    cols = [np.array([q[i] for q in want]) for i in range(7)]
    for name, a, b in zip(("x", "y", "heading", "steps", "parent", "margin", "node margin"),
                          got[:7], cols, strict=True):
        assert np.array_equal(a, b), name
