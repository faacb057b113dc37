"""The lattice sweep of the guaranteed region (:mod:`reach.certify.guaranteed`), compiled.

Frame: whatever frame the intruder and the defender share (the callers use the head-on local
frame); lengths, times, radians. Each primitive of the sweep is certified by
:func:`reach.certify.piece_events.piece_margin`; the states it settles are held by
:class:`reach.certify.lattice_states.LatticeStates`.
"""

from __future__ import annotations

import math

import numpy as np

from reach.certify.defender_kernels import t_D
from reach.certify.piece_events import NO_SEGMENT, piece_margin
from reach.dubins.jit import compiled


@compiled
def _grow(a, n):
    b = np.empty(n, a.dtype)
    # a loop, not b[:len(a)] = a: the slice assignment's shape-error message alone took
    # numba longer to compile than the whole sweep
    for i in range(a.shape[0]):
        b[i] = a[i]
    return b


@compiled
def lattice_search(ia, dfd, lat, eps, max_states):
    """Breadth-first minimum-time sweep over the (cell, heading) lattice ``lat`` (a
    :class:`~reach.certify.kernel_records.LatticeRecord`) of the intruder ``ia`` (an
    :class:`~reach.certify.kernel_records.IntruderRecord`) against the defender ``dfd``.

    Headings are exact: psi_A + k 2 pi / nk. Every primitive (right arc, straight, left arc)
    has length m R_A 2 pi / nk, so all edges cost the same time and a FIFO queue visits
    states in order of arrival time (Dijkstra with equal weights). A state (cell, heading) is
    settled by its first admissible arrival; its exact continuous position is kept
    (hybrid-A*-style). A primitive is admissible when :func:`piece_margin` over it is > eps.

    Returns the visited states in visiting (time) order: x, y, heading index, step count,
    parent (index into the same arrays, -1 for the start), the running certified margin of
    the path (min over all its pieces), the margin at the state, and ``truncated`` (True when
    ``max_states`` was reached).
    """
    xA, yA, psiA, RA, nu = ia
    x0, y0, h, nx, ny, nk, m, n_sub = lat
    dpsi = 2.0 * math.pi / nk
    ell = m * RA * dpsi
    dt = ell / nu
    cs = np.empty(nk)
    sn = np.empty(nk)
    for k in range(nk):
        cs[k] = math.cos(psiA + k * dpsi)
        sn[k] = math.sin(psiA + k * dpsi)
    visited = np.zeros(nx * ny * nk, np.uint8)
    cap = 1 << 16
    qx = np.empty(cap)
    qy = np.empty(cap)
    qk = np.empty(cap, np.int32)
    qs = np.empty(cap, np.int32)
    qp = np.empty(cap, np.int64)
    qm = np.empty(cap)
    qd = np.empty(cap)
    i0 = int(math.floor((xA - x0) / h))
    j0 = int(math.floor((yA - y0) / h))
    qx[0] = xA
    qy[0] = yA
    qk[0] = 0
    qs[0] = 0
    qp[0] = -1
    qd[0] = t_D(dfd, xA, yA)
    qm[0] = qd[0]
    truncated = False
    n = 0
    if qd[0] > eps and 0 <= i0 < nx and 0 <= j0 < ny:
        visited[(j0 * nx + i0) * nk] = 1
        n = 1
    head = 0
    while head < n:
        x = qx[head]
        y = qy[head]
        k = qk[head]
        s = qs[head]
        psi = psiA + k * dpsi
        t0 = s * dt
        for c in (-1, 0, 1):
            k2 = (k + c * m) % nk
            if c == 0:
                x2 = x + ell * cs[k]
                y2 = y + ell * sn[k]
            else:
                x2 = x + c * RA * (sn[k2] - sn[k])
                y2 = y - c * RA * (cs[k2] - cs[k])
            i = int(math.floor((x2 - x0) / h))
            j = int(math.floor((y2 - y0) / h))
            if i < 0 or j < 0 or i >= nx or j >= ny:
                continue
            sid = (j * nx + i) * nk + k2
            if visited[sid]:
                continue
            arc = (c, ell, NO_SEGMENT, 0.0, NO_SEGMENT, 0.0)
            lower, m_end = piece_margin((x, y, psi), arc, t0, ia, dfd, n_sub, eps)
            if lower <= eps:
                continue
            if n >= max_states:
                truncated = True
                break
            visited[sid] = 1
            if n >= cap:
                cap *= 2
                qx = _grow(qx, cap)
                qy = _grow(qy, cap)
                qk = _grow(qk, cap)
                qs = _grow(qs, cap)
                qp = _grow(qp, cap)
                qm = _grow(qm, cap)
                qd = _grow(qd, cap)
            qx[n] = x2
            qy[n] = y2
            qk[n] = k2
            qs[n] = s + 1
            qp[n] = head
            qm[n] = min(lower, qm[head])
            qd[n] = m_end
            n += 1
        if truncated:
            break
        head += 1
    return (qx[:n].copy(), qy[:n].copy(), qk[:n].copy(), qs[:n].copy(), qp[:n].copy(),
            qm[:n].copy(), qd[:n].copy(), truncated)
