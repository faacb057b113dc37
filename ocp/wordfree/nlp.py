"""The word-free NLP: exact arcs on a uniform mesh (multiple shooting), and its exact replay.

Units and frames. The NLP is nondimensional: lengths in turning radii R, unit speed,
curvature k in [-1, 1] (turn rate k v / R). Positions are in the **start frame** (origin at
the start, +x along the start heading), and headings are relative to the start heading. The
start, the target and R are NLP parameters and the rotation and scaling happen inside the
NLP, so one NLP per (kind, N) serves every case. It is built once and cached
(``transcription``). :func:`replay` integrates a path in the caller's units and frame.

Transcription. The decision vector is ``[L, (k_j, x_{j+1}, y_{j+1}, psi_{j+1}) for j = 0 ..
N-1]``, with node 0 at the start. With h = L / N and a = k_j h:

    x_{j+1} = x_j + h cos(psi_j + a/2) sinc(a/2),
    y_{j+1} = y_j + h sin(psi_j + a/2) sinc(a/2),   psi_{j+1} = psi_j + a,

where sinc(z) = sin(z) / z (``sinc``: a Taylor polynomial near 0, smooth and exact to
rounding). Terminal conditions: (x_N, y_N) on the target, and for a pose
``sin((psi_N - psi_goal) / 2) = 0``. The heading is unwrapped; this form accepts every 2 pi k
equivalent with a full-rank Jacobian. The alternative sin(dpsi) = 0 with cos(dpsi) >= 0
(``heading_form="sincos"``) gave the same times on every pose of the convergence study but
took 1.6 to 1.75 times as long. For a capture disk the terminal equality on the position is
the inequality ``|(x_N, y_N) - P|^2 <= e^2`` (e = eps / R, an NLP parameter). Objective: L.
Bounds: |k_j| <= 1, L in the caller's [L_lo, L_hi].
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["HEADING_FORMS", "TERMINAL_TOL", "replay"]

TERMINAL_TOL = 1e-8
"""Largest accepted miss of the replayed path at the target, in turning radii: the position
miss, plus for a pose 2 |sin(dpsi / 2)| (the chord of the heading miss)."""

HEADING_FORMS = ("half", "sincos")
"""Terminal heading constraint of a pose: ``"half"``: sin((psi_N - psi_g) / 2) = 0 (default);
``"sincos"``: sin(psi_N - psi_g) = 0 and cos(psi_N - psi_g) >= 0."""

SINC_SWITCH = 0.02  # |z| below which sinc is its Taylor polynomial
COARSE_TOL, FINE_TOL = 1e-6, 1e-10  # IPOPT tolerances of the search mesh and the result's

IPOPT_OPTIONS = {
    "expand": True,
    "print_time": False,
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "ipopt.mu_strategy": "adaptive",
    # small, well-scaled KKT systems (nondimensional): MUMPS's scaling passes only cost time
    "ipopt.mumps_scaling": 0,
    "ipopt.mumps_permuting_scaling": 0,
}


def sinc(z):
    """sin(z) / z for CasADi. For |z| < 0.02 it is the Taylor series through z^8 (truncation
    below 1e-24), elsewhere the quotient. The branches and their first two derivatives agree
    to rounding at the switch, and the branch in use never divides by 0 (``if_else``
    discards the other branch's value and derivatives)."""
    z2 = z * z
    taylor = 1.0 - z2 / 6.0 * (1.0 - z2 / 20.0 * (1.0 - z2 / 42.0 * (1.0 - z2 / 72.0)))
    return ca.if_else(ca.fabs(z) < SINC_SWITCH, taylor, ca.sin(z) / z)


@dataclass(frozen=True, eq=False, kw_only=True)
class Transcription:
    """A built NLP and its IPOPT solver; see the module docstring for the layout."""

    kind: str
    n: int
    solver: ca.Function
    lbg: NDArray[np.float64]
    ubg: NDArray[np.float64]
    build_time: float

    def pack(self, L: float, k: NDArray, states: NDArray) -> NDArray[np.float64]:
        """Decision vector from L, controls (N,) and node states (N + 1, 3), start frame."""
        return np.concatenate([[L], np.column_stack([k, states[1:]]).ravel()])

    def unpack(self, w) -> tuple[float, NDArray[np.float64]]:
        w = np.asarray(w, float).ravel()
        return float(w[0]), w[1:].reshape(self.n, 4)[:, 0].copy()

    def bounds(self, L_lo: float, L_hi: float) -> tuple[NDArray, NDArray]:
        lbx, ubx = np.full(1 + 4 * self.n, -np.inf), np.full(1 + 4 * self.n, np.inf)
        lbx[0], ubx[0] = L_lo, L_hi
        lbx[1::4], ubx[1::4] = -1.0, 1.0
        return lbx, ubx


@lru_cache(maxsize=32)
def transcription(kind: str, n: int, max_iter: int = 200, heading_form: str = "half",
                  tol: float = FINE_TOL) -> Transcription:
    """The NLP for (kind, N) and its IPOPT solver (options: max_iter, tol), built once.

    Parameters ``p``: start (x, y, psi), target (x, y[, psi | eps]), radius, in the caller's
    units (``kind`` "point", "pose" or "disk")."""
    t0 = _time.perf_counter()
    par = ca.SX.sym("p", 3 + (2 if kind == "point" else 3) + 1)
    c0, s0 = ca.cos(par[2]), ca.sin(par[2])
    dx, dy = (par[3] - par[0]) / par[-1], (par[4] - par[1]) / par[-1]
    tx, ty = c0 * dx + s0 * dy, -s0 * dx + c0 * dy  # target in the start frame, radii
    L = ca.SX.sym("L")
    h = L / n
    w, g = [L], []
    x, y, psi = ca.SX(0.0), ca.SX(0.0), ca.SX(0.0)
    for j in range(n):
        k = ca.SX.sym(f"k_{j}")
        nxt = ca.SX.sym(f"s_{j + 1}", 3)
        half = 0.5 * k * h
        chord = h * sinc(half)
        g.append(nxt - ca.vertcat(x + chord * ca.cos(psi + half),
                                  y + chord * ca.sin(psi + half), psi + 2.0 * half))
        w += [k, nxt]
        x, y, psi = nxt[0], nxt[1], nxt[2]
    if kind == "disk":  # within e = eps / R of the target, heading free
        e = par[5] / par[-1]
        g.append((x - tx) ** 2 + (y - ty) ** 2 - e * e)
        lbg, ubg = [0.0] * (3 * n) + [-np.inf], [0.0] * (3 * n + 1)
    else:
        g.append(ca.vertcat(x - tx, y - ty))
        lbg, ubg = [0.0] * (3 * n + 2), [0.0] * (3 * n + 2)
    if kind == "pose":
        dpsi = psi - (par[5] - par[2])
        if heading_form == "half":
            g.append(ca.sin(0.5 * dpsi))
            lbg, ubg = lbg + [0.0], ubg + [0.0]
        else:
            g.append(ca.vertcat(ca.sin(dpsi), ca.cos(dpsi)))
            lbg, ubg = lbg + [0.0, 0.0], ubg + [0.0, np.inf]
    nlp = {"x": ca.vertcat(*w), "f": L, "g": ca.vertcat(*g), "p": par}
    opts = {**IPOPT_OPTIONS, "ipopt.max_iter": int(max_iter), "ipopt.tol": tol,
            "ipopt.constr_viol_tol": min(1e-11, 1e-2 * tol)}
    solver = ca.nlpsol(f"wordfree_{kind}_{n}", "ipopt", nlp, opts)
    return Transcription(kind=kind, n=n, solver=solver, lbg=np.array(lbg),
                         ubg=np.array(ubg), build_time=_time.perf_counter() - t0)


# ----------------------------------------------------------------------------- exact replay


def replay(length: float, controls: ArrayLike, start: ArrayLike = (0.0, 0.0, 0.0),
           radius: float = 1.0) -> NDArray[np.float64]:
    """Node states of a piecewise-constant curvature path, integrated exactly.

    Parameters
    ----------
    length : float
        Total path length L (length unit), split into ``len(controls)`` equal intervals.
    controls : array_like, shape (N,)
        Curvature of each interval in units of 1 / ``radius`` ([-1, 1] for a feasible path);
        positive turns left (counter-clockwise).
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    radius : float
        Turning radius R (length unit).

    Returns
    -------
    ndarray, shape (N + 1, 3)
        (x, y, heading) at the interval ends, global frame; heading unwrapped.
    """
    k = np.asarray(controls, float).ravel()
    x0, y0, psi0 = (float(v) for v in start)
    h = float(length) / len(k)
    a = k * h / radius  # heading change per interval, rad
    psi = psi0 + np.concatenate([[0.0], np.cumsum(a)])
    chord = h * np.sinc(0.5 * a / np.pi)  # np.sinc(x) = sin(pi x) / (pi x)
    mid = psi[:-1] + 0.5 * a
    xs = x0 + np.concatenate([[0.0], np.cumsum(chord * np.cos(mid))])
    ys = y0 + np.concatenate([[0.0], np.cumsum(chord * np.sin(mid))])
    return np.column_stack([xs, ys, psi])


def terminal_miss(end: NDArray, tgt: NDArray) -> float:
    """Terminal miss (radii) of a start-frame end state against a start-frame target."""
    m = math.hypot(end[0] - tgt[0], end[1] - tgt[1])
    if len(tgt) == 3:
        m += abs(2.0 * math.sin(0.5 * (end[2] - tgt[2])))
    return m


def wrap_pi(a: float) -> float:
    """An angle reduced to [-pi, pi) (the convention of :mod:`reach.dubins`)."""
    return a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))
