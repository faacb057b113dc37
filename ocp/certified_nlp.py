"""The NLP of :mod:`ocp.certified`: one phase structure, built once and cached.

``n_phase`` phases of ``mesh.intervals`` intervals (:class:`ocp.mesh.Mesh` collocation),
piecewise-constant control, free phase durations; the decision vector is
``[m, durations, (u, collocation states, end state) per interval]``. Nondimensional: lengths
/ R_A, time * omega_A, positions relative to the start. The parameters ``p`` are the start
(x0, y0, psi0), the target relative to the start (nondimensional), the time bound T_hi and
one unused slot.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from .mesh import Mesh
from .surrogate import TDSurrogate
from .transcription import phase_blocks

__all__ = ["STRUCTURES", "TIE_BREAK", "CertifiedNLP", "build_certified_nlp"]

TIE_BREAK = 1e-4
"""Weight of the total (nondimensional) time in the objective."""

_OPTS = {
    "expand": False,  # the spline is an MX node (no SX expansion)
    "print_time": False,
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "ipopt.tol": 1e-9,
    "ipopt.constr_viol_tol": 1e-9,
    "ipopt.max_iter": 500,
    "ipopt.mu_strategy": "adaptive",
}




@dataclass(frozen=True, eq=False, kw_only=True)
class CertifiedNLP:
    """The certified NLP of one phase structure (module docstring), ready to solve.

    Attributes
    ----------
    solver : casadi.Function
        The IPOPT ``nlpsol`` instance; its parameters ``p`` as in the module docstring.
    lbx, ubx : ndarray
        Bounds of the decision vector ``[m, durations, (u, collocation states, end state)
        per interval]`` (nondimensional; each control in [-1, 1], durations >= 0).
    lbg, ubg : ndarray
        Bounds of the constraints (dynamics, margin, circle sides, endpoint, time bound).
    n_phase : int
        Number of phases (3).
    mesh : Mesh
        Collocation mesh of each phase.
    """

    solver: ca.Function
    lbx: NDArray[np.float64]
    ubx: NDArray[np.float64]
    lbg: NDArray[np.float64]
    ubg: NDArray[np.float64]
    n_phase: int
    mesh: Mesh

    @property
    def block(self) -> int:
        return 1 + 3 * self.mesh.degree + 3

    def pack(self, m, durations, controls, states):
        return np.concatenate([np.atleast_1d(float(m)), np.asarray(durations, float),
                               *phase_blocks(self.mesh, self.n_phase, controls, states)])

    def unpack(self, w):
        P, n = self.n_phase, self.mesh.intervals
        w = np.asarray(w, float).ravel()
        m = float(w[0])
        durations = w[1 : 1 + P].copy()
        blocks = w[1 + P :].reshape(P, n, self.block)
        return m, durations, blocks[:, :, 0].copy()


STRUCTURES = ("direct", "via0", "via1", "into0", "into1")
"""The phase structures (:mod:`ocp.certified`): outside only, through circle c (0 left,
1 right), or ending inside circle c."""


def _kinds(structure: str) -> tuple[str, str, str]:
    if structure == "direct":
        return ("out", "out", "out")
    c = structure[-1]
    if structure.startswith("via"):
        return ("out", "in" + c, "out")
    return ("out", "in" + c, "in" + c)


@lru_cache(maxsize=16)
def build_certified_nlp(surrogate: TDSurrogate, structure: str, mesh: Mesh, radius_A: float,
           turn_rate_A: float) -> CertifiedNLP:
    """Build (or take from the cache) the certified NLP of one phase structure.

    Parameters
    ----------
    surrogate : TDSurrogate
        The defender's smoothed time field (:func:`ocp.surrogate.td_surrogate`); its
        splines enter the NLP as CasADi functions.
    structure : str
        One of :data:`STRUCTURES`.
    mesh : Mesh
        Collocation mesh of each phase.
    radius_A : float
        The intruder's turning radius R_A (length): the NLP's length scale.
    turn_rate_A : float
        The intruder's turn rate omega_A (rad / time): the NLP's time scale.

    Returns
    -------
    CertifiedNLP
        The solver and its bounds, nondimensional (lengths / R_A, time * omega_A).
    """
    d, n = mesh.degree, mesh.intervals
    lo, hi = mesh.interval_bounds()
    tau = mesh.tau
    kinds = _kinds(structure)
    n_phase = len(kinds)
    R2 = surrogate.radius ** 2
    circ = None if structure == "direct" else int(structure[-1])
    par = ca.MX.sym("p", 7)  # x0, y0, psi0, target x, y (nondim), T_hi, unused
    m = ca.MX.sym("m")
    T = ca.MX.sym("T", n_phase)
    w, g, lbg, ubg = [m, T], [], [], []
    lbx = [-np.inf] + [0.0] * n_phase
    ubx = [np.inf] + [np.inf] * n_phase
    xk = ca.vertcat(0.0, 0.0, par[2])
    t_acc = 0
    fns = {"out": surrogate.outside.casadi(), "in0": surrogate.inside[0].casadi(),
           "in1": surrogate.inside[1].casadi()}

    def phys(state):
        return ca.vertcat(par[0] + radius_A * state[0], par[1] + radius_A * state[1])

    def circle(state):  # (|x - c|^2 - R^2) / R^2 for the structure's circle
        cx, cy = surrogate.centres[circ]
        xy = phys(state)
        return ((xy[0] - cx) ** 2 + (xy[1] - cy) ** 2 - R2) / R2

    def add(expr, lo, hi):
        g.append(expr)
        lbg.append(lo)
        ubg.append(hi)

    for p, kind in enumerate(kinds):
        h = T[p] / n
        td = fns[kind]
        for k in range(n):
            u, xc, xe, pts, residuals = mesh.interval(ca.MX, f"{p}_{k}", xk, h)
            w += [u, xc, xe]
            lbx += lo
            ubx += hi
            g += residuals
            lbg += [0.0] * (3 * len(residuals))
            ubg += [0.0] * (3 * len(residuals))
            times = [t_acc + (k + tau[j]) * h for j in range(1, d + 1)] + [t_acc + (k + 1) * h]
            for st, tt in zip([*pts[1:], xe], times, strict=True):
                add(td(phys(st)) * turn_rate_A - tt - m, 0.0, np.inf)
                if circ is not None:
                    if kind == "out":
                        add(circle(st), 0.0, np.inf)
                    else:
                        add(circle(st), -np.inf, 0.0)
            xk = xe
        t_acc = t_acc + T[p]
        if circ is not None and p < n_phase - 1 and kinds[p] != kinds[p + 1]:
            add(circle(xk), 0.0, 0.0)  # the crossing lies on the circle
    g.append(xk[0:2] - par[3:5])
    lbg += [0.0, 0.0]
    ubg += [0.0, 0.0]
    total = ca.sum1(T)
    add(total - par[5], -np.inf, 0.0)
    nlp = {"x": ca.vertcat(*w), "f": -m + TIE_BREAK * total, "g": ca.vertcat(*g), "p": par}
    solver = ca.nlpsol(f"certified_{structure}", "ipopt", nlp, dict(_OPTS))
    return CertifiedNLP(solver=solver, lbx=np.array(lbx), ubx=np.array(ubx), lbg=np.array(lbg),
                        ubg=np.array(ubg), n_phase=n_phase, mesh=mesh)
