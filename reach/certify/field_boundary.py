"""The boundary of the guaranteed region G: loops of {f >= 0} of the anchor field, or of
the reached cells.

``field_loops``: f (:mod:`reach.certify.anchor_field`) is evaluated at the cell centres in a
band around the reached cells, flood-filled outward while f > 0 and inward while f <= 0 (the
gate poses refined wherever the sign changes), and the loops of {f >= 0} are traced by
:func:`reach.sets.contour.grid_loops` on the bilinear interpolant of those values (vertices at
the linear zero of f on each grid edge; in cells across which f jumps, the defender's turning
circles, on f itself). ``cell_loops``: the reached-cell indicator instead (vertices half-way
between a reached and an unreached centre). Frame: that of the lattice; lengths.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from reach.certify.anchor_field import AnchorField
from reach.certify.lattice_states import LatticeStates
from reach.sets.contour import Loop, grid_loops

__all__ = ["cell_loops", "field_loops"]


def _padded_nodes(states: LatticeStates, pad: int = 2):
    """Cell centres of the window padded by ``pad`` cells, and the reached-cell indicator."""
    nx, ny = states.shape
    h = states.spacing
    xs = states.origin[0] + (np.arange(-pad, nx + pad) + 0.5) * h
    ys = states.origin[1] + (np.arange(-pad, ny + pad) + 0.5) * h
    ind = np.zeros((ny + 2 * pad, nx + 2 * pad), bool)
    ind[pad:-pad, pad:-pad] = states.reached
    return xs, ys, ind


def _bilinear(xs, ys, V):
    h = xs[1] - xs[0]

    def f(points):
        p = np.asarray(points, float)
        u = (p[..., 0] - xs[0]) / h
        v = (p[..., 1] - ys[0]) / h
        i = np.clip(np.floor(u).astype(np.int64), 0, len(xs) - 2)
        j = np.clip(np.floor(v).astype(np.int64), 0, len(ys) - 2)
        a = u - i
        b = v - j
        return ((1 - a) * (1 - b) * V[j, i] + a * (1 - b) * V[j, i + 1]
                + (1 - a) * b * V[j + 1, i] + a * b * V[j + 1, i + 1])

    return f


def cell_loops(states: LatticeStates) -> list[Loop]:
    """Boundary of the reached cells (no anchor field): the plain lattice's answer.

    Parameters
    ----------
    states : LatticeStates
        The states a lattice sweep settled.

    Returns
    -------
    list of Loop
        Loops half-way between reached and unreached cell centres (frame of the lattice;
        lengths), reached cells on the left.
    """
    xs, ys, ind = _padded_nodes(states)
    V = np.where(ind, 1.0, -1.0)
    return grid_loops(_bilinear(xs, ys, V), xs, ys, values=V)


def _neighbours(mask: NDArray[np.bool_]) -> NDArray[np.bool_]:
    out = mask.copy()
    out[1:] |= mask[:-1]
    out[:-1] |= mask[1:]
    out[:, 1:] |= mask[:, :-1]
    out[:, :-1] |= mask[:, 1:]
    return out


def _sign_change(V: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Evaluated nodes with an evaluated 4-neighbour of the other sign."""
    pos = V > 0
    neg = V <= 0
    ev = ~np.isnan(V)
    out = np.zeros_like(ev)
    for a, b in ((slice(1, None), slice(None, -1)), (slice(None, -1), slice(1, None))):
        out[a, :] |= ev[a, :] & ev[b, :] & (pos[a, :] != pos[b, :])
        out[:, a] |= ev[:, a] & ev[:, b] & (pos[:, a] != pos[:, b])
    return out & (pos | neg)


def field_loops(field: AnchorField) -> tuple[list[Loop], int]:
    """Loops of {f >= 0} (module docstring) and the number of field evaluations spent.

    Parameters
    ----------
    field : AnchorField
        The anchor field over a lattice's settled states.

    Returns
    -------
    loops : list of Loop
        The boundary of G (frame of the lattice; lengths), G on the left.
    n_eval : int
        Field evaluations spent.
    """
    xs, ys, ind = _padded_nodes(field.states)
    ny, nx = ind.shape
    V = np.full((ny, nx), np.nan)
    A = np.full((ny, nx, 2), -1, np.int64)
    refined = np.zeros((ny, nx), bool)
    X, Y = np.meshgrid(xs, ys)
    # the band: nodes next to a change of the reached-cell indicator
    todo = _neighbours(ind) & _neighbours(~ind)
    n_eval = 0
    for _ in range(10 * max(nx, ny)):
        todo = todo & np.isnan(V)
        todo[[0, -1], :] = False
        todo[:, [0, -1]] = False
        if todo.any():
            jj, ii = np.nonzero(todo)
            f, _, glob = field.evaluate(np.column_stack([X[jj, ii], Y[jj, ii]]))
            V[jj, ii] = f
            A[jj, ii] = glob
            n_eval += len(f)
        # refine the gate poses where the sign changes (only f near 0 decides the boundary)
        sc = _sign_change(V) & ~refined & (A >= 0).any(axis=-1)
        if sc.any():
            jj, ii = np.nonzero(sc)
            pts = np.column_stack([X[jj, ii], Y[jj, ii]])
            V[jj, ii] = field.refine(pts, V[jj, ii], A[jj, ii])[0]
            refined[jj, ii] = True
        ev = ~np.isnan(V)
        pos = ev & (V > 0)
        neg = ev & (V <= 0)
        # grow outward where the field still certifies, inward where it does not
        todo = (_neighbours(pos) & ~ind) | (_neighbours(neg) & ind)
        todo &= np.isnan(V)
        todo[[0, -1], :] = False
        todo[:, [0, -1]] = False
        if not todo.any() and not (_sign_change(V) & ~refined & (A >= 0).any(axis=-1)).any():
            break
    V = np.where(np.isnan(V), np.where(ind, 1.0, -1.0), V)
    V[[0, -1], :] = np.minimum(V[[0, -1], :], -1.0)
    V[:, [0, -1]] = np.minimum(V[:, [0, -1]], -1.0)
    bil = _bilinear(xs, ys, V)
    big = field.floor  # several times what f changes over a cell where continuous
    h = xs[1] - xs[0]
    counter = [0]

    def f(points):
        # bilinear, except in cells across which f jumps (the defender's turning circles):
        # there the field itself, so the vertex lands on the jump, not between the nodes
        p = np.asarray(points, float)
        out = bil(p)
        i = np.clip(np.floor((p[..., 0] - xs[0]) / h).astype(np.int64), 0, len(xs) - 2)
        j = np.clip(np.floor((p[..., 1] - ys[0]) / h).astype(np.int64), 0, len(ys) - 2)
        c = np.stack([V[j, i], V[j, i + 1], V[j + 1, i], V[j + 1, i + 1]], -1)
        sel = (c.max(-1) > big) & (c.min(-1) <= 0)
        if sel.any():
            q = p[sel]
            out[sel] = field.evaluate(q.reshape(-1, 2))[0]
            counter[0] += int(sel.sum())
        return out

    loops = grid_loops(f, xs, ys, values=V, tol=1e-6 * h)
    return loops, n_eval + counter[0]
