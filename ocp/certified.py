"""The intruder's path-constrained problem: ground truth of the guaranteed region G.

For a target point p the NLP finds the intruder trajectory to p with the largest
certificate margin m (:mod:`reach.certify.certificate`):

    max m   s.t.  intruder dynamics, x(0) = xi_A, x(T) = p,
                  t_D~(x(t)) - t >= m  at every collocation point and interval end,

with t_D~ a smooth surrogate of the defender's free-heading time (below); a tiny multiple
of T is added to the objective as a tie-break (the fastest of the max-margin paths). Units
and frame: the inputs are in any frame shared by both agents (e.g. head-on local); the NLP
is nondimensional (lengths / R_A, time * omega_A, the intruder at unit speed with
|turn rate| <= 1, positions relative to the start). Transcription as
:mod:`ocp.transcription`: ``n_phase`` phases of ``mesh.intervals`` intervals, Gauss-Legendre
collocation, piecewise-constant control, free phase durations.

Events and phases. t_D is discontinuous only across the defender's two turning circles
(it jumps up entering one), and outside them the margin strictly decreases along any
intruder path (:mod:`reach.certify.lattice`), so the path's structure is set by its circle
crossings. Each seed fixes one of three structures, and the phases follow it: ``direct``
(three phases outside), ``via c`` (outside up to a point *on* circle c, inside c, outside
again from a point on c) or ``into c`` (ending inside c). Phase ends at a crossing are
constrained onto the circle, the phases' points to their side of it.

Surrogates (stated). Outside phases use a bicubic interpolating spline of t_D over the
window, its nodes inside a circle replaced by min(t_D(node), t_D(radial projection just
outside the circle)): smooth across the circles and equal to the lower, outside limit on
them, which is the value the certificate needs at an entry. An inside phase of circle c uses
a spline over c's box of the inside values, extended outward by the value just inside the
circle. The splines interpolate t_D at the nodes (spacing ``spacing``) and round its kinks
(word switches, e.g. behind the defender along its axis) by O(spacing).

The answer is never the surrogate's: the optimal control (piecewise constant) is replayed
exactly as a :class:`reach.certify.certificate.CurvaturePath` and its margin is computed with the
closed form by :func:`reach.certify.certificate.path_margin`. ``in_G`` is True only when that exact
margin is > 0 and the replayed path ends within ``ENDPOINT_TOL`` R_A of p, so a True answer
is a proof (the OCP, like the lattice, gives an inner approximation of G); a False answer
means no seed converged to a certified path.

Seeds (multi-start): the intruder's paths of every point word to p (LS, RS, LR+-, RL+-),
its shortest paths to the poses (p, psi_f) for ``n_headings`` arrival headings, two-leg
Dubins paths through ``n_gates`` points of each defender turning circle, and the straight
line. The seeds are ranked by their own exact certificate margin and the best
``max_seeds`` (plus the straight line) are solved, the control free.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from functools import lru_cache

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import RectBivariateSpline

from reach.certify.certificate import CurvaturePath, Margin, path_margin
from reach.dubins import DubinsPath, DubinsTimeField, path_to_point, path_to_pose

from .mesh import Mesh
from .words import point_seeds

__all__ = [
    "DEFAULT_CERTIFIED_MESH",
    "ENDPOINT_TOL",
    "CertifiedResult",
    "TDSurrogate",
    "solve_certified",
    "td_surrogate",
]

DEFAULT_CERTIFIED_MESH = Mesh(intervals=20, degree=3)
ENDPOINT_TOL = 1e-6
"""Largest accepted endpoint miss of the exactly replayed control, in intruder radii."""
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


@dataclass(frozen=True, eq=False)
class Spline2D:
    """A bicubic interpolating spline on a grid (scipy) and its CasADi twin."""

    knots: tuple[NDArray[np.float64], NDArray[np.float64]]
    coefficients: NDArray[np.float64]
    _scipy: RectBivariateSpline = field(repr=False)
    _fn: dict = field(default_factory=dict, repr=False)

    @classmethod
    def fit(cls, xs, ys, values) -> Spline2D:
        sp = RectBivariateSpline(xs, ys, values, kx=3, ky=3, s=0)
        tx, ty = sp.get_knots()
        coef = sp.get_coeffs().reshape(len(tx) - 4, len(ty) - 4).ravel(order="F")
        return cls((tx, ty), coef, sp)

    def __call__(self, points: ArrayLike) -> NDArray[np.float64]:
        p = np.asarray(points, float)
        return self._scipy.ev(p[..., 0], p[..., 1])

    def casadi(self) -> ca.Function:
        """One CasADi function (2,) -> value, shared by every call site of an NLP."""
        if "fn" not in self._fn:
            tx, ty = self.knots
            xy = ca.MX.sym("xy", 2)
            e = ca.bspline(xy, ca.DM(self.coefficients), [list(tx), list(ty)], [3, 3], 1, {})
            self._fn["fn"] = ca.Function("spline", [xy], [e])
        return self._fn["fn"]


@dataclass(frozen=True, eq=False)
class TDSurrogate:
    """Smooth surrogates of the defender's free-heading time t_D (module docstring).

    Attributes
    ----------
    xi_D : tuple of float
        Defender configuration (frame of the problem).
    field_D : DubinsTimeField
    lower, upper : tuple of float
        Window of the outside spline; beyond it the spline extrapolates (not meaningful).
    spacing : float
        Grid spacing (length).
    centres : tuple of (float, float)
        The defender's left and right turning-circle centres.
    outside : Spline2D
        For the outside phases.
    inside : tuple of Spline2D
        For the inside phases of circle 0 (left) and 1 (right).
    """

    xi_D: tuple[float, float, float]
    field_D: DubinsTimeField
    lower: tuple[float, float]
    upper: tuple[float, float]
    spacing: float
    centres: tuple[tuple[float, float], tuple[float, float]]
    outside: Spline2D
    inside: tuple[Spline2D, Spline2D]

    @property
    def radius(self) -> float:
        return self.field_D.radius

    def __call__(self, points: ArrayLike) -> NDArray[np.float64]:
        """The outside surrogate at ``points`` (..., 2)."""
        return self.outside(points)


def _project(X, Y, cx, cy, r):
    d = np.hypot(X - cx, Y - cy)
    k = r / np.where(d > 0, d, 1.0)
    return np.stack([cx + (X - cx) * k, cy + (Y - cy) * k], -1), d


def td_surrogate(
    xi_D: ArrayLike,
    field_D: DubinsTimeField,
    lower: ArrayLike,
    upper: ArrayLike,
    spacing: float = 0.0125,
) -> TDSurrogate:
    """Build the t_D surrogates; the outside one over the window [lower, upper]."""
    xi_D = tuple(float(v) for v in np.asarray(xi_D, float))
    lo = np.asarray(lower, float)
    hi = np.asarray(upper, float)
    R = field_D.radius
    s, c = math.sin(xi_D[2]), math.cos(xi_D[2])
    centres = ((xi_D[0] - R * s, xi_D[1] + R * c), (xi_D[0] + R * s, xi_D[1] - R * c))
    xs = np.arange(lo[0], hi[0] + spacing, spacing)
    ys = np.arange(lo[1], hi[1] + spacing, spacing)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    T, _ = field_D(xi_D, np.stack([X, Y], -1))
    for cx, cy in centres:
        proj, d = _project(X, Y, cx, cy, R * (1 + 1e-12))
        ins = d < R
        if ins.any():
            Tp, _ = field_D(xi_D, proj[ins])
            T[ins] = np.minimum(T[ins], Tp)
    outside = Spline2D.fit(xs, ys, T)
    inside = []
    for cx, cy in centres:
        bx = np.arange(cx - 1.25 * R, cx + 1.25 * R + spacing, spacing)
        by = np.arange(cy - 1.25 * R, cy + 1.25 * R + spacing, spacing)
        X, Y = np.meshgrid(bx, by, indexing="ij")
        proj, d = _project(X, Y, cx, cy, R * (1 - 1e-6))
        P = np.where((d < R * (1 - 1e-6))[..., None], np.stack([X, Y], -1), proj)
        Ti, _ = field_D(xi_D, P)
        inside.append(Spline2D.fit(bx, by, Ti))
    return TDSurrogate(xi_D, field_D, (float(lo[0]), float(lo[1])), (float(hi[0]), float(hi[1])),
                       float(spacing), centres, outside, tuple(inside))


# ------------------------------------------------------------------------------- the NLP


@dataclass(frozen=True, eq=False)
class _NLP:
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
        d, n = self.mesh.degree, self.mesh.intervals
        parts = [np.atleast_1d(float(m)), np.asarray(durations, float)]
        for p in range(self.n_phase):
            for k in range(n):
                col = states[p, k * (d + 1) + 1 : (k + 1) * (d + 1)]
                end = states[p, (k + 1) * (d + 1)]
                parts += [np.atleast_1d(controls[p, k]), col.ravel(), end]
        return np.concatenate(parts)

    def unpack(self, w):
        P, n = self.n_phase, self.mesh.intervals
        w = np.asarray(w, float).ravel()
        m = float(w[0])
        durations = w[1 : 1 + P].copy()
        blocks = w[1 + P :].reshape(P, n, self.block)
        return m, durations, blocks[:, :, 0].copy()


STRUCTURES = ("direct", "via0", "via1", "into0", "into1")


def _kinds(structure: str) -> tuple[str, str, str]:
    if structure == "direct":
        return ("out", "out", "out")
    c = structure[-1]
    if structure.startswith("via"):
        return ("out", "in" + c, "out")
    return ("out", "in" + c, "in" + c)


@lru_cache(maxsize=16)
def _build(surrogate: TDSurrogate, structure: str, mesh: Mesh, radius_A: float,
           turn_rate_A: float) -> _NLP:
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
    return _NLP(solver, np.array(lbx), np.array(ubx), np.array(lbg), np.array(ubg), n_phase,
                mesh)


# ------------------------------------------------------------------------------- results


@dataclass(frozen=True)
class SeedRun:
    """One start of the multi-start: label, IPOPT status, the surrogate margin, and the
    exact margin of the replayed path (time units; NaN when IPOPT failed)."""

    label: str
    status: str
    nlp_margin: float
    margin: float
    endpoint_error: float
    wall_time: float


@dataclass(frozen=True)
class CertifiedResult:
    """The best certified path to a target point (module docstring).

    Attributes
    ----------
    target : tuple of float
    xi_A, xi_D : tuple of float
        Intruder and defender configurations (frame of the problem).
    in_G : bool
        A path with exact certificate margin > 0 reaching the target was found.
    margin : float
        Exact certificate margin of the best replayed path (time; NaN when none).
    nlp_margin : float
        The NLP's own (surrogate) margin for that path.
    time : float
        Its arrival time (time units).
    path : CurvaturePath or None
        The replayed path (exact integration of the piecewise-constant control).
    certificate : Margin or None
        :func:`reach.certify.certificate.path_margin` of ``path``.
    endpoint_error : float
        Distance between the replayed end and the target (length).
    seed : str
        Label of the winning seed.
    runs : tuple of SeedRun
    wall_time : float
    """

    target: tuple[float, float]
    xi_A: tuple[float, float, float]
    xi_D: tuple[float, float, float]
    in_G: bool
    margin: float
    nlp_margin: float
    time: float
    path: CurvaturePath | None
    certificate: Margin | None
    endpoint_error: float
    seed: str
    runs: tuple[SeedRun, ...]
    wall_time: float


def _seeds(xi_A, target, radius, n_headings, xi_D, radius_D, n_gates):
    """Every point word to the target, the shortest paths to the target poses with
    ``n_headings`` arrival headings, and two-leg paths through ``n_gates`` points of each
    defender turning circle (heading at the gate: towards the target, or along the approach
    from the start)."""
    out = [(sd.label, sd.path) for sd in point_seeds(xi_A, target, radius)]
    for k in range(n_headings):
        psi = -math.pi + 2 * math.pi * k / n_headings
        out.append((f"pose{k}", path_to_pose(xi_A, (target[0], target[1], psi), radius)))
    s, c = math.sin(xi_D[2]), math.cos(xi_D[2])
    centres = ((xi_D[0] - radius_D * s, xi_D[1] + radius_D * c),
               (xi_D[0] + radius_D * s, xi_D[1] - radius_D * c))
    for ci, (cx, cy) in enumerate(centres):
        for k in range(n_gates):
            th = 2 * math.pi * k / n_gates
            gx, gy = cx + radius_D * math.cos(th), cy + radius_D * math.sin(th)
            for hk, psi in enumerate((math.atan2(target[1] - gy, target[0] - gx),
                                      math.atan2(gy - xi_A[1], gx - xi_A[0]))):
                a = path_to_pose(xi_A, (gx, gy, psi), radius)
                b = path_to_point((gx, gy, psi), target, radius)
                out.append((f"gate{ci}.{k}.{hk}",
                            DubinsPath(xi_A, radius, a.word + b.word, a.segments + b.segments)))
    return out


def _straight(xi_A, target):
    """The straight-line guess as a configuration function of arc length, and its length;
    the heading turns evenly from the start heading to the bearing."""
    dx, dy = target[0] - xi_A[0], target[1] - xi_A[1]
    dist = math.hypot(dx, dy)
    bearing = xi_A[2] + math.remainder(math.atan2(dy, dx) - xi_A[2], 2 * math.pi)

    def cfg(sv):
        f = np.asarray(sv, float) / max(dist, 1e-12)
        return np.stack([xi_A[0] + f * dx, xi_A[1] + f * dy, xi_A[2] + f * (bearing - xi_A[2])],
                        -1)

    return cfg, dist


def _structure(cfg, length, surrogate, step):
    """(structure, phase boundaries in arc length) from the circle crossings of a guess."""
    sv = np.linspace(0.0, length, max(int(math.ceil(length / step)), 2) + 1)
    xy = cfg(sv)[:, :2]
    R = surrogate.radius
    flags = np.zeros(len(sv), np.int64)
    for c, (cx, cy) in enumerate(surrogate.centres):
        flags[np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) < R] = c + 1
    ent = np.flatnonzero((flags[1:] != 0) & (flags[:-1] == 0))
    if ent.size == 0:
        return "direct", (0.0, length / 3, 2 * length / 3, length)
    i = int(ent[0]) + 1
    c = int(flags[i]) - 1
    out = np.flatnonzero(flags[i:] != c + 1)
    s_in = float(sv[i - 1])
    if out.size == 0:
        return f"into{c}", (0.0, s_in, 0.5 * (s_in + length), length)
    s_out = float(sv[i + int(out[0]) - 1])
    return f"via{c}", (0.0, s_in, max(s_out, s_in), length)


def _guess(nlp: _NLP, cfg, bounds, xi_A, radius):
    """Durations, controls, states (nondimensional) of a guess, phase p covering the arc
    lengths [bounds[p], bounds[p + 1]]."""
    P, n = nlp.n_phase, nlp.mesh.intervals
    node = nlp.mesh.node_tau()
    durations = np.empty(P)
    states = np.empty((P, len(node), 3))
    controls = np.empty((P, n))
    for p in range(P):
        a, b = bounds[p], max(bounds[p + 1], bounds[p] + 1e-3 * radius)
        c = cfg(a + node * (b - a))
        states[p] = np.column_stack([(c[:, 0] - xi_A[0]) / radius, (c[:, 1] - xi_A[1]) / radius,
                                     c[:, 2]])
        psi = cfg(a + np.linspace(0.0, 1.0, n + 1) * (b - a))[:, 2]
        durations[p] = (b - a) / radius
        controls[p] = np.clip(np.diff(psi) / (durations[p] / n), -1.0, 1.0)
    return durations, controls, states


def _replay(nlp: _NLP, durations, controls, xi_A, radius) -> CurvaturePath:
    n = nlp.mesh.intervals
    seg = np.repeat(np.maximum(durations, 0.0) / n, n) * radius
    kap = controls.ravel() / radius
    return CurvaturePath(tuple(float(v) for v in xi_A), tuple(float(k) for k in kap),
                         tuple(float(s) for s in seg))


def solve_certified(
    xi_A: ArrayLike,
    field_A: DubinsTimeField,
    surrogate: TDSurrogate,
    target: ArrayLike,
    *,
    mesh: Mesh | None = None,
    n_headings: int = 8,
    n_gates: int = 8,
    max_seeds: int | None = 8,
    t_max: float | None = None,
    stop_at: float | None = None,
) -> CertifiedResult:
    """Largest-margin path from ``xi_A`` to ``target`` against the surrogate's defender.

    Parameters
    ----------
    xi_A : array_like, shape (3,)
        The intruder's configuration at time 0.
    field_A : DubinsTimeField
        The intruder's speed and turn rate.
    surrogate : TDSurrogate
        The defender's smoothed time field (:func:`td_surrogate`); its window must contain
        the paths.
    target : array_like, shape (2,)
    mesh : Mesh, optional
        Collocation mesh of each of the three phases (default
        :data:`DEFAULT_CERTIFIED_MESH`).
    n_headings : int
        Arrival headings of the pose-word seeds.
    n_gates : int
        Points of each defender turning circle used by the two-leg seeds.
    max_seeds : int or None
        Run only this many seeds, those whose own exact certificate margin is largest (the
        straight line always runs); None runs them all.
    t_max : float, optional
        Upper bound on the arrival time (time units); default: t_D~ at the target, plus one.
    stop_at : float, optional
        Stop the multi-start once a seed reaches this exact margin (e.g. 0 for a pure
        classification); default: run every seed.
    """
    wall0 = time.perf_counter()
    xi_A = tuple(float(v) for v in np.asarray(xi_A, float))
    tgt = tuple(float(v) for v in np.asarray(target, float).reshape(2))
    mesh = DEFAULT_CERTIFIED_MESH if mesh is None else mesh
    R, w = field_A.radius, field_A.turn_rate
    if t_max is None:
        t_max = float(surrogate(np.array(tgt))) + 1.0
    par = np.array([xi_A[0], xi_A[1], xi_A[2], (tgt[0] - xi_A[0]) / R, (tgt[1] - xi_A[1]) / R,
                    t_max * w, 0.0])
    fD = surrogate.field_D
    runs = []
    best = None
    cands = _seeds(xi_A, tgt, R, n_headings, surrogate.xi_D, fD.radius, n_gates)
    prior = [path_margin(pa, field_A.speed, fD, surrogate.xi_D, step=fD.radius / 20).value
             for _, pa in cands]
    order = np.argsort(-np.asarray(prior), kind="stable")
    if max_seeds is not None:
        order = order[:max_seeds]
    guesses = [(cands[i][0], cands[i][1].at, cands[i][1].length) for i in order]
    guesses.append(("straight", *_straight(xi_A, tgt)))
    for label, cfg, length in guesses:
        t0 = time.perf_counter()
        structure, bounds = _structure(cfg, length, surrogate, min(R, fD.radius) / 40)
        nlp = _build(surrogate, structure, mesh, R, w)
        dur, ctl, sts = _guess(nlp, cfg, bounds, xi_A, R)
        x0 = nlp.pack(0.0, dur, ctl, sts)
        out = nlp.solver(x0=x0, p=par, lbx=nlp.lbx, ubx=nlp.ubx, lbg=nlp.lbg, ubg=nlp.ubg)
        status = str(nlp.solver.stats()["return_status"])
        margin = nlp_m = miss = math.nan
        cert = None
        cp = None
        if status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
            m, dur, ctl = nlp.unpack(np.asarray(out["x"]).ravel())
            nlp_m = m / w
            cp = _replay(nlp, dur, ctl, xi_A, R)
            end = cp.end
            miss = math.hypot(end[0] - tgt[0], end[1] - tgt[1])
            cert = path_margin(cp, field_A.speed, fD, surrogate.xi_D)
            margin = cert.value
        label = f"{label}/{structure}"
        runs.append(SeedRun(label, status, nlp_m, margin, miss, time.perf_counter() - t0))
        ok = math.isfinite(margin) and miss <= ENDPOINT_TOL * R * max(1.0, cp.length / R)
        if ok and (best is None or margin > best[0]):
            best = (margin, nlp_m, cp, cert, miss, label)
        if stop_at is not None and best is not None and best[0] > stop_at:
            break
    if best is None:
        return CertifiedResult(tgt, xi_A, surrogate.xi_D, False, math.nan, math.nan, math.nan,
                               None, None, math.nan, "", tuple(runs),
                               time.perf_counter() - wall0)
    margin, nlp_m, cp, cert, miss, label = best
    return CertifiedResult(tgt, xi_A, surrogate.xi_D, bool(margin > 0), float(margin),
                           float(nlp_m), cp.length / field_A.speed, cp, cert, float(miss),
                           label, tuple(runs), time.perf_counter() - wall0)
