"""The anchor field and the gate refinement at many points: batched kernels, run in threads.

Frame: that of the lattice; lengths, times, radians. The field's anchors and lattice states
come as one :class:`reach.certify.kernel_records.FieldRecord`, the gate search's settings as a
:class:`reach.certify.kernel_records.GateSearch`; the points as a pair of arrays (x, y).
:class:`reach.certify.anchor_field.AnchorField` builds the records and calls these.
"""

from __future__ import annotations

import math

import numpy as np

from reach.certify.defender_kernels import t_D
from reach.certify.gates import refine_gate
from reach.certify.legs import far, leg_margin
from reach.dubins.jit import compiled, in_threads

__all__ = ["PARALLEL_MIN", "anchor_field", "gate_field"]

PARALLEL_MIN = 64
"""Batches at least this large run in threads on every core; smaller ones in one (a thread
hand-off costs tens of microseconds, a point of these fields about a millisecond)."""


@compiled
def _gate_field(points, gates, ia, dfd, search, out, lo, hi):
    """:func:`reach.certify.gates.refine_gate` at the points ``lo`` to ``hi`` of ``points``
    = (px, py), from the gates (circle, theta, psi): (value, theta, psi) into ``out``."""
    px, py = points
    c, theta, psi = gates
    value, th, ps = out
    for q in range(lo, hi):
        tdp = t_D(dfd, px[q], py[q])
        value[q], th[q], ps[q] = refine_gate(ia, dfd, c[q], theta[q], psi[q],
                                             (px[q], py[q], tdp), search)


def gate_field(points, gates, ia, dfd, search):
    """:func:`reach.certify.gates.refine_gate` at many points (threads from
    ``PARALLEL_MIN``).

    Parameters
    ----------
    points : tuple of ndarray
        (px, py), shape (n,) each, frame of the lattice (length).
    gates : tuple of ndarray
        The starting gate poses: circle (int, 0 left, 1 right), theta and psi (rad), (n,).
    ia : IntruderRecord
    dfd : DefenderRecord
    search : GateSearch

    Returns
    -------
    tuple of ndarray
        (value (time), theta, psi (rad)) of the refined gates, (n,) each.
    """
    n = points[0].shape[0]
    out = (np.empty(n), np.empty(n), np.empty(n))
    in_threads(_gate_field, n, points, gates, ia, dfd, search, out, parallel_min=PARALLEL_MIN)
    return out


@compiled
def _anchor_field(points, field, floor, out, lo, hi):
    """f(p) = max(floor, max over anchors a of min(margin of a, certified margin of the
    shortest leg a -> p)), for the points ``lo`` to ``hi`` of ``points`` = (px, py).

    Anchors: the global ones of ``field`` (sorted by decreasing margin, with the turning
    circle (0, 1) they lie in, or -1) and every lattice state in the cells within
    ``field.neighbourhood`` cells of p's cell. Writes into ``out`` = (f, which anchor (global
    anchor g >= 0, lattice state -(s + 2), or -1 when nothing beats ``floor``), per circle
    the best global anchor in it ((n, 2); -1: none)).
    """
    px, py = points
    res, arg, glob = out
    gx, gy, gpsi, gt, gm, gc = (field.anchor_x, field.anchor_y, field.anchor_heading,
                                field.anchor_time, field.anchor_margin, field.anchor_circle)
    sx, sy, spsi, st, sm = (field.state_x, field.state_y, field.state_heading,
                            field.state_time, field.state_margin)
    cell_start, cell_order = field.cell_start, field.cell_order
    x0, y0, h, nx, ny = (field.lattice.x0, field.lattice.y0, field.lattice.spacing,
                         field.lattice.nx, field.lattice.ny)
    w, n_per_RD, ia, dfd = field.neighbourhood, field.samples, field.intruder, field.defender
    nu = ia.speed
    for q in range(lo, hi):
        b3 = np.full(3, floor)  # best per class: circle 0, circle 1, elsewhere
        i3 = np.full(3, -1, np.int64)
        tdp = t_D(dfd, px[q], py[q])
        target = (px[q], py[q], tdp)
        for g in range(gx.shape[0]):
            k = gc[g] if gc[g] >= 0 else 2
            if gm[g] <= b3[k] or far(px[q] - gx[g], py[q] - gy[g], tdp - gt[g], b3[k], nu):
                continue
            v = leg_margin((gx[g], gy[g], gpsi[g], gt[g], gm[g]), ia, target, dfd, n_per_RD,
                           b3[k])
            if v > b3[k]:
                b3[k] = v
                i3[k] = g
        best = floor
        bi = -1
        for k in range(3):
            if b3[k] > best:
                best = b3[k]
                bi = i3[k]
        glob[q, 0] = i3[0]
        glob[q, 1] = i3[1]
        i0 = int(math.floor((px[q] - x0) / h))
        j0 = int(math.floor((py[q] - y0) / h))
        for j in range(max(j0 - w, 0), min(j0 + w + 1, ny)):
            for i in range(max(i0 - w, 0), min(i0 + w + 1, nx)):
                c = j * nx + i
                for r in range(cell_start[c], cell_start[c + 1]):
                    a = cell_order[r]
                    if far(px[q] - sx[a], py[q] - sy[a], tdp - st[a], best, nu):
                        continue
                    v = leg_margin((sx[a], sy[a], spsi[a], st[a], sm[a]), ia, target, dfd,
                                   n_per_RD, best)
                    if v > best:
                        best = v
                        bi = -(a + 2)
        res[q] = best
        arg[q] = bi


def anchor_field(points, field, floor):
    """The anchor field f at many points (threads from ``PARALLEL_MIN``).

    Parameters
    ----------
    points : tuple of ndarray
        (px, py), shape (n,) each, frame of the lattice (length).
    field : FieldRecord
    floor : float
        Clamp of f from below (time).

    Returns
    -------
    tuple of ndarray
        f (n,) (time), which anchor (n,) and the best global anchor per circle (n, 2), as the
        kernel ``_anchor_field`` describes.
    """
    n = points[0].shape[0]
    out = (np.empty(n), np.empty(n, np.int64), np.full((n, 2), -1, np.int64))
    in_threads(_anchor_field, n, points, field, floor, out, parallel_min=PARALLEL_MIN)
    return out
