"""The minimum-time NLP: multi-phase direct collocation, built once per (target kind, mesh).

Units and frame (nondimensional): lengths in turning radii R, time in units of 1 / omega,
so the vehicle moves at unit speed with |turn rate| <= 1, and one NLP serves every vehicle
(the caller scales). Positions are relative to the start (the start is at the origin), the
heading is absolute and **unwrapped** (no bounds, no reduction mod 2*pi).

Transcription: ``n_phase`` phases (2 for a point, 3 for a pose: one per segment of a
Dubins word), each with its own duration T_p >= 0 and ``mesh.intervals`` intervals on
tau in [0, 1]; dynamics times T_p (time scaling); piecewise-constant control per interval;
collocation equations at the mesh's points; state continuity between intervals and phases.
Objective: the total time sum(T_p). Parameters ``p``: start heading, target (2 or 3 numbers),
lower and upper bounds on the total time. Terminal heading of a pose target:
``sin((psi(T) - psi_f) / 2) = 0``, which admits every 2*pi*k equivalent with a full-rank
Jacobian. A disk target (kind ``"disk"``, 2 phases, heading free) is the point (x, y) and a
radius e (in radii), with the terminal inequality ``|x(T) - (x, y)|^2 - e^2 <= 0``; with the
controls fixed its equations are not a square system (one terminal equation, two
durations), so a disk NLP has no word projection (``project`` None) and a fixed word is
solved by IPOPT. Per-interval control bounds are passed at solve time, so the same NLP is solved
with a fixed bang/straight control per phase (a word) or with the control free in [-1, 1].
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import cached_property, lru_cache

import casadi as ca
import numpy as np
from numpy.typing import NDArray

from .mesh import Mesh

__all__ = ["Transcription", "get_transcription", "phase_blocks"]

_BASE_OPTS = {
    "expand": True,
    "print_time": False,
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "ipopt.tol": 1e-10,
    "ipopt.constr_viol_tol": 1e-10,
    "ipopt.max_iter": 300,
    "ipopt.mu_strategy": "adaptive",
    # MUMPS's scaling passes cost ~8 % of a solve on these small, well-scaled KKT systems
    # (nondimensional: unit speed and turn rate) and changed no result in the validation
    "ipopt.mumps_scaling": 0,
    "ipopt.mumps_permuting_scaling": 0,
}
_WARM_OPTS = {
    "ipopt.warm_start_init_point": "yes",
    "ipopt.mu_init": 1e-8,
    "ipopt.warm_start_bound_push": 1e-9,
    "ipopt.warm_start_bound_frac": 1e-9,
    "ipopt.warm_start_slack_bound_push": 1e-9,
    "ipopt.warm_start_slack_bound_frac": 1e-9,
    "ipopt.warm_start_mult_bound_push": 1e-9,
}


@dataclass(frozen=True, eq=False, kw_only=True)
class Transcription:
    """A built NLP and its two IPOPT solvers (cold start, warm start).

    Decision vector layout: ``[T_0 .. T_{P-1}]`` then, per phase and interval, the control
    ``u`` (1), the collocation states (3 * degree) and the interval-end state (3).

    Attributes
    ----------
    kind : {"point", "pose", "disk"}
    mesh : Mesh
    n_phase : int
    cold, warm : casadi.Function
        ``nlpsol`` instances of the same NLP (warm: IPOPT warm-start options).
    lbx, ubx, lbg, ubg : ndarray
        Default bounds (control free in [-1, 1]).
    project : casadi.Function or None
        ``(z0, p, u) -> (z, residual, lam_eq, lam_u)``: Newton on the equality constraints
        in the non-control variables ``z`` (durations and states) with the controls ``u``
        fixed, and the multipliers there (see :meth:`project_word`).
    build_time : float
        Seconds spent building (symbolic NLP plus both solvers).
    """

    kind: str
    mesh: Mesh
    n_phase: int
    cold: ca.Function
    warm: ca.Function
    lbx: NDArray[np.float64]
    ubx: NDArray[np.float64]
    lbg: NDArray[np.float64]
    ubg: NDArray[np.float64]
    project: ca.Function | None
    build_time: float

    @cached_property
    def default_bounds(self) -> dict[str, ca.DM]:
        """lbx, ubx, lbg, ubg as CasADi matrices, converted once (not per solve: a
        conversion from numpy costs time on every argument of every solve)."""
        return {k: ca.DM(getattr(self, k)) for k in ("lbx", "ubx", "lbg", "ubg")}

    @property
    def n_var(self) -> int:
        return len(self.lbx)

    @property
    def block(self) -> int:
        """Variables per interval: u, collocation states, end state."""
        return 1 + 3 * self.mesh.degree + 3

    def u_index(self) -> NDArray[np.int64]:
        """Indices of the controls, shape (n_phase, intervals)."""
        n = self.mesh.intervals
        return self.n_phase + self.block * np.arange(self.n_phase * n).reshape(self.n_phase, n)

    def pack(
        self, durations: NDArray, controls: NDArray, states: NDArray
    ) -> NDArray[np.float64]:
        """Decision vector from phase durations (P,), controls (P, N) and states at every
        point of :meth:`Mesh.node_tau` per phase, shape (P, N * (d + 1) + 1, 3)."""
        return np.concatenate([np.asarray(durations, float),
                               *phase_blocks(self.mesh, self.n_phase, controls, states)])

    def z_index(self) -> NDArray[np.int64]:
        """Indices of the non-control variables (durations and states), increasing."""
        mask = np.ones(self.n_var, bool)
        mask[self.u_index().ravel()] = False
        return np.flatnonzero(mask)

    def project_word(self, x0: NDArray, par: NDArray, controls: NDArray, tol: float = 1e-12):
        """The discrete solution of a fixed word, and its KKT multipliers, by Newton.

        With every interval's control fixed (``controls``, shape (n_phase, intervals)), the
        collocation, continuity and terminal equations determine the durations and states;
        Newton from ``x0`` finds them, and the multipliers of the minimum-time NLP at that
        point follow from the stationarity condition grad f + J^T lam_g + lam_x = 0 with
        ``lam_x`` zero on the durations and states (their bounds inactive). This replaces an
        IPOPT solve of the fixed-control problem, whose setup dominates on a problem that has
        a single feasible point.

        Returns
        -------
        (x, lam_x, lam_g) or None
            Decision vector and multipliers in the NLP's layout, or None when Newton did not
            bring the residual (max norm) below ``tol`` or a duration came out negative.
        """
        if self.project is None:
            return None  # a disk: no square system (module docstring)
        zi, ui = self.z_index(), self.u_index().ravel()
        u = np.asarray(controls, float).ravel()
        try:
            z, res, lam_eq, lam_u = (np.asarray(v).ravel()
                                     for v in self.project(np.asarray(x0)[zi], par, u))
        except RuntimeError:
            return None
        ok = np.all(np.isfinite(z)) and np.all(np.isfinite(lam_eq))
        if not ok or np.max(np.abs(res)) > tol or np.min(z[: self.n_phase]) < -tol:
            return None
        x = np.empty(self.n_var)
        x[zi], x[ui] = z, u
        lam_x = np.zeros(self.n_var)
        lam_x[ui] = lam_u
        lam_g = np.zeros(len(self.lbg))
        lam_g[: len(lam_eq)] = lam_eq  # the two total-time bounds are inactive
        return x, lam_x, lam_g

    def unpack(self, w: NDArray, start_heading: float):
        """Inverse of :meth:`pack`: (durations, controls, states) from a decision vector."""
        d, n, P = self.mesh.degree, self.mesh.intervals, self.n_phase
        w = np.asarray(w, float).ravel()
        durations = w[:P].copy()
        blocks = w[P:].reshape(P, n, self.block)
        controls = blocks[:, :, 0].copy()
        states = np.empty((P, n * (d + 1) + 1, 3))
        prev = np.array([0.0, 0.0, start_heading])
        for p in range(P):
            for k in range(n):
                states[p, k * (d + 1)] = prev
                col = blocks[p, k, 1 : 1 + 3 * d].reshape(d, 3)
                states[p, k * (d + 1) + 1 : (k + 1) * (d + 1)] = col
                prev = blocks[p, k, 1 + 3 * d :]
            states[p, n * (d + 1)] = prev
        return durations, controls, states


def phase_blocks(mesh: Mesh, n_phase: int, controls: NDArray, states: NDArray
                 ) -> list[NDArray[np.float64]]:
    """The per-interval blocks of a decision vector, in order: per phase and interval the
    control, the collocation states and the end state (the layout of
    :attr:`Transcription.block`; the certified NLP's too).

    Parameters
    ----------
    mesh : Mesh
        The collocation mesh of every phase.
    n_phase : int
        Phases P.
    controls : ndarray, shape (P, N)
        Control per phase and interval.
    states : ndarray, shape (P, N * (d + 1) + 1, 3)
        States at every point of :meth:`Mesh.node_tau` per phase.

    Returns
    -------
    list of ndarray
        The blocks, to concatenate after the vector's leading variables.
    """
    d, n = mesh.degree, mesh.intervals
    parts = []
    for p in range(n_phase):
        for k in range(n):
            col = states[p, k * (d + 1) + 1 : (k + 1) * (d + 1)]
            end = states[p, (k + 1) * (d + 1)]
            parts += [np.atleast_1d(controls[p, k]), col.ravel(), end]
    return parts


def _build(kind: str, mesh: Mesh) -> Transcription:
    t0 = time.perf_counter()
    n_phase = 3 if kind == "pose" else 2
    n_tgt = 2 if kind == "point" else 3  # a disk's target: x, y, e
    d, n = mesh.degree, mesh.intervals
    lo, hi = mesh.interval_bounds()
    par = ca.SX.sym("p", 1 + n_tgt + 2)  # start heading, target, T_lo, T_hi
    T = ca.SX.sym("T", n_phase)
    w, g = [T], []
    us, zs = [], [T]
    lbx, ubx = [0.0] * n_phase, [np.inf] * n_phase
    xk = ca.vertcat(0.0, 0.0, par[0])
    for p in range(n_phase):
        h = T[p] / n
        for k in range(n):
            u, xc, xe, _, residuals = mesh.interval(ca.SX, f"{p}_{k}", xk, h)
            w += [u, xc, xe]
            us.append(u)
            zs += [xc, xe]
            lbx += lo
            ubx += hi
            g += residuals
            xk = xe
    n_eq = 3 * (d + 1) * n * n_phase
    ineq_lo, ineq_hi = [0.0, -np.inf], [np.inf, 0.0]  # the total-time bounds
    if kind == "disk":  # within e of the point: one inequality, after the equations
        g.append(ca.sumsqr(xk[0:2] - par[1:3]) - par[3] ** 2)
        ineq_lo, ineq_hi = [-np.inf, *ineq_lo], [0.0, *ineq_hi]
    else:
        g.append(xk[0:2] - par[1:3])
        n_eq += 2
    if kind == "pose":
        g.append(ca.sin(0.5 * (xk[2] - par[3])))
        n_eq += 1
    total = ca.sum1(T)
    g.append(total - par[-2])
    g.append(total - par[-1])
    lbg = [0.0] * n_eq + ineq_lo
    ubg = [0.0] * n_eq + ineq_hi
    nlp = {"x": ca.vertcat(*w), "f": total, "g": ca.vertcat(*g), "p": par}
    cold = ca.nlpsol(f"ocp_{kind}_cold", "ipopt", nlp, dict(_BASE_OPTS))
    warm = ca.nlpsol(f"ocp_{kind}_warm", "ipopt", nlp, {**_BASE_OPTS, **_WARM_OPTS})
    project = None if kind == "disk" else _word_projection(
        kind, ca.vertcat(*zs), par, ca.vertcat(*us), ca.vertcat(*g)[:n_eq], n_phase)
    return Transcription(
        kind=kind, mesh=mesh, n_phase=n_phase, cold=cold, warm=warm,
        lbx=np.array(lbx), ubx=np.array(ubx), lbg=np.array(lbg), ubg=np.array(ubg),
        project=project, build_time=time.perf_counter() - t0,
    )


def _word_projection(kind, z, par, u, eq, n_phase) -> ca.Function:
    """``(z0, p, u) -> (z, residual, lam_eq, lam_u)`` for a fixed control ``u``.

    Newton (dense-free: CasADi's sparse LU) solves eq(z; p, u) = 0 from ``z0``; the
    multipliers solve J_z^T lam_eq = -grad_z f, with f = sum of the durations (the first
    ``n_phase`` entries of z), and lam_u = -J_u^T lam_eq.
    """
    residual = ca.Function(f"eq_{kind}", [z, par, u], [eq])
    newton = ca.rootfinder(f"newton_{kind}", "newton", residual,
                           {"abstol": 1e-13, "max_iter": 30, "error_on_fail": False})
    jac = ca.Function(f"eq_jac_{kind}", [z, par, u],
                      [eq, ca.jacobian(eq, z), ca.jacobian(eq, u)])
    z0 = ca.MX.sym("z0", z.shape[0])
    p = ca.MX.sym("p", par.shape[0])
    uu = ca.MX.sym("u", u.shape[0])
    zs = newton(z0, p, uu)
    res, jz, ju = jac(zs, p, uu)
    grad = ca.DM.zeros(z.shape[0])
    grad[:n_phase] = 1.0
    lam_eq = ca.solve(jz.T, -grad, "csparse")
    return ca.Function(f"project_{kind}", [z0, p, uu], [zs, res, lam_eq, -ju.T @ lam_eq])


@lru_cache(maxsize=16)
def get_transcription(kind: str, mesh: Mesh) -> Transcription:
    """The cached NLP for ``kind`` ("point", "pose" or "disk") on ``mesh``; built on first use.

    Parameters
    ----------
    kind : {"point", "pose", "disk"}
        Target kind: a point (final heading free; 2 phases), a pose (3 phases) or a disk
        about a point (heading free; 2 phases).
    mesh : Mesh
        Collocation mesh of each phase.

    Returns
    -------
    Transcription
        The NLP and its solvers, nondimensional (module docstring); shared by every caller
        with the same ``kind`` and ``mesh``.
    """
    if kind not in ("point", "pose", "disk"):
        raise ValueError(f"kind must be 'point', 'pose' or 'disk', got {kind!r}")
    return _build(kind, mesh)
