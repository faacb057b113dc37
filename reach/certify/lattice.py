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
from reach.dubins.jit import compiled, in_threads

LAYER_PARALLEL_MIN = 256
"""Primitives of one layer from which their certificates run in threads on every core (one
costs about half a microsecond)."""


@compiled
def heading_tables(psiA, nk):
    """cos and sin of the lattice's headings psi_A + k 2 pi / nk."""
    dpsi = 2.0 * math.pi / nk
    cs = np.empty(nk)
    sn = np.empty(nk)
    for k in range(nk):
        cs[k] = math.cos(psiA + k * dpsi)
        sn[k] = math.sin(psiA + k * dpsi)
    return cs, sn


@compiled
def _layer_candidates(lat, tables, queue, lo, hi, visited, rank, cand):
    """The primitives out of the states ``lo`` to ``hi`` of the queue (one layer), in the
    order the sweep tries them: candidate 3 (p - lo) + (c + 1) for state p and turn c. Writes
    each one's end state id (-1: outside the window, or settled before this layer), end
    position and heading index, and its rank among this layer's candidates for the same id
    (``rank`` counts them per id); returns how many have rank 0."""
    x0, y0, h, nx, ny, nk, m, _ = lat
    cs, sn, RA, ell = tables
    qx, qy, qk = queue
    csid, cx, cy, ck, crank = cand
    n0 = 0
    for p in range(lo, hi):
        x = qx[p]
        y = qy[p]
        k = qk[p]
        for ci in range(3):
            c = ci - 1
            q = 3 * (p - lo) + ci
            k2 = (k + c * m) % nk
            if c == 0:
                x2 = x + ell * cs[k]
                y2 = y + ell * sn[k]
            else:
                x2 = x + c * RA * (sn[k2] - sn[k])
                y2 = y - c * RA * (cs[k2] - cs[k])
            i = int(math.floor((x2 - x0) / h))
            j = int(math.floor((y2 - y0) / h))
            csid[q] = -1
            if i < 0 or j < 0 or i >= nx or j >= ny:
                continue
            sid = (j * nx + i) * nk + k2
            if visited[sid]:
                continue
            csid[q] = sid
            cx[q] = x2
            cy[q] = y2
            ck[q] = k2
            crank[q] = rank[sid]
            if rank[sid] == 0:
                n0 += 1
            rank[sid] += 1
    return n0


@compiled
def _round_work(cand, n_cand, visited, r, work):
    """The candidates of rank ``r`` whose end state is still unsettled, in order, into
    ``work``; returns how many."""
    csid, _, _, _, crank = cand
    n = 0
    for q in range(n_cand):
        sid = csid[q]
        if sid >= 0 and crank[q] == r and not visited[sid]:
            work[n] = q
            n += 1
    return n


@compiled
def _certify_work(ia, dfd, lat, queue, lo, eps, work, out, a, b):
    """:func:`piece_margin` of the candidates ``work[a:b]`` (their primitives from their
    states), into ``out`` = (lower, end margin)."""
    _, _, psiA, RA, nu = ia
    nk, m, n_sub = lat.headings, lat.bins, lat.substeps
    dpsi = 2.0 * math.pi / nk
    ell = m * RA * dpsi
    dt = ell / nu
    qx, qy, qk, qs = queue
    low, mend = out
    for w in range(a, b):
        q = work[w]
        p = lo + q // 3
        c = q % 3 - 1
        arc = (c, ell, NO_SEGMENT, 0.0, NO_SEGMENT, 0.0)
        low[q], mend[q] = piece_margin((qx[p], qy[p], psiA + qk[p] * dpsi), arc, qs[p] * dt,
                                       ia, dfd, n_sub, eps)


@compiled
def _settle_round(cand, work, n_work, low, eps, visited, settles):
    """The certified candidates of a round settle their end states (the first admissible
    arrival, as the candidates are tried in order)."""
    csid = cand[0]
    for w in range(n_work):
        q = work[w]
        if low[q] > eps:
            visited[csid[q]] = 1
            settles[q] = True


@compiled
def _append_layer(cand, n_cand, low, mend, settles, rank, lo, queue, n, max_states):
    """Append the settled end states in the order the sweep settles them; reset ``rank``.
    Returns (states now, truncated)."""
    csid, cx, cy, ck, _ = cand
    qx, qy, qk, qs, qp, qm, qd = queue
    truncated = False
    for q in range(n_cand):
        sid = csid[q]
        if sid < 0:
            continue
        rank[sid] = 0
        if not settles[q] or truncated:
            continue
        if n >= max_states:
            truncated = True
            continue
        p = lo + q // 3
        qx[n] = cx[q]
        qy[n] = cy[q]
        qk[n] = ck[q]
        qs[n] = qs[p] + 1
        qp[n] = p
        qm[n] = min(low[q], qm[p])
        qd[n] = mend[q]
        n += 1
    return n, truncated


def _grown(arrays, cap):
    out = []
    for a in arrays:
        b = np.empty(cap, a.dtype)
        b[: a.shape[0]] = a
        out.append(b)
    return tuple(out)


def lattice_search(ia, dfd, lat, eps, max_states):
    """Breadth-first minimum-time sweep over the (cell, heading) lattice ``lat`` (a
    :class:`~reach.certify.kernel_records.LatticeRecord`) of the intruder ``ia`` (an
    :class:`~reach.certify.kernel_records.IntruderRecord`) against the defender ``dfd``.

    Headings are exact: psi_A + k 2 pi / nk. Every primitive (right arc, straight, left arc)
    has length m R_A 2 pi / nk, so all edges cost the same time and a FIFO queue visits
    states in order of arrival time (Dijkstra with equal weights). A state (cell, heading) is
    settled by its first admissible arrival; its exact continuous position is kept
    (hybrid-A*-style). A primitive is admissible when :func:`piece_margin` over it is > eps.

    The queue is one layer of equal arrival time after another, and a layer's certificates
    do not depend on each other: they are computed in threads (``LAYER_PARALLEL_MIN``), in
    rounds so that no more are computed than the one-at-a-time sweep computes (round r
    certifies, for each end state not yet settled, its r-th candidate in the sweep's order),
    and the layer's settled states are then appended in the sweep's order. The states, their
    order and their values are those of the one-at-a-time sweep.

    Returns the visited states in visiting (time) order: x, y, heading index, step count,
    parent (index into the same arrays, -1 for the start), the running certified margin of
    the path (min over all its pieces), the margin at the state, and ``truncated`` (True when
    ``max_states`` was reached).
    """
    xA, yA, psiA, RA, nu = ia
    x0, y0, h, nx, ny, nk, m, _ = lat
    dpsi = 2.0 * math.pi / nk
    ell = m * RA * dpsi
    tables = (*heading_tables(psiA, nk), RA, ell)
    visited = np.zeros(nx * ny * nk, np.uint8)
    rank = np.zeros(nx * ny * nk, np.int32)
    cap = 1 << 16
    queue = (np.empty(cap), np.empty(cap), np.empty(cap, np.int32), np.empty(cap, np.int32),
             np.empty(cap, np.int64), np.empty(cap), np.empty(cap))
    qx, qy, qk, qs, qp, qm, qd = queue
    i0 = int(math.floor((xA - x0) / h))
    j0 = int(math.floor((yA - y0) / h))
    qx[0], qy[0], qk[0], qs[0], qp[0] = xA, yA, 0, 0, -1
    qd[0] = t_D(dfd, xA, yA)
    qm[0] = qd[0]
    n = 0
    if qd[0] > eps and 0 <= i0 < nx and 0 <= j0 < ny:
        visited[(j0 * nx + i0) * nk] = 1
        n = 1
    truncated = False
    head = 0
    while head < n and not truncated:
        lo, hi = head, n
        n_cand = 3 * (hi - lo)
        cand = (np.empty(n_cand, np.int64), np.empty(n_cand), np.empty(n_cand),
                np.empty(n_cand, np.int32), np.empty(n_cand, np.int32))
        _layer_candidates(lat, tables, queue[:3], lo, hi, visited, rank, cand)
        low = np.empty(n_cand)
        mend = np.empty(n_cand)
        settles = np.zeros(n_cand, np.bool_)
        work = np.empty(n_cand, np.int64)
        r = 0
        while True:
            n_work = _round_work(cand, n_cand, visited, r, work)
            if n_work == 0:
                break
            in_threads(_certify_work, n_work, ia, dfd, lat, queue[:4], lo, eps, work,
                       (low, mend), parallel_min=LAYER_PARALLEL_MIN)
            _settle_round(cand, work, n_work, low, eps, visited, settles)
            r += 1
        if n + n_cand > cap:
            while n + n_cand > cap:
                cap *= 2
            queue = _grown(queue, cap)
        n, truncated = _append_layer(cand, n_cand, low, mend, settles, rank, lo, queue, n,
                                     max_states)
        head = hi
    qx, qy, qk, qs, qp, qm, qd = queue
    return (qx[:n].copy(), qy[:n].copy(), qk[:n].copy(), qs[:n].copy(), qp[:n].copy(),
            qm[:n].copy(), qd[:n].copy(), bool(truncated))
