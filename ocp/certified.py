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
intruder path (:mod:`reach.certify.piece_events`), so the path's structure is set by its circle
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
exactly as a :class:`CurvaturePath` (start, curvatures, piece lengths) and its margin is
computed by the caller's exact margin function ``margin`` (e.g. the closed-form
:func:`reach.certify.certificate.path_margin` on the same pieces; ``ocp`` imports nothing of
``reach.certify``, the layers forbid it). ``in_G`` is True only when that exact
margin is > 0 and the replayed path ends within ``ENDPOINT_TOL`` R_A of p, so a True answer
is a proof (the OCP, like the lattice, gives an inner approximation of G); a False answer
means no seed converged to a certified path.

Seeds (multi-start): the intruder's paths of every point word to p (LS, RS, LR+-, RL+-),
its shortest paths to the poses (p, psi_f) for ``n_headings`` arrival headings, two-leg
Dubins paths through ``n_gates`` points of each defender turning circle, and the straight
line. The seeds are ranked by their own exact certificate margin (``margin`` with a coarse
step) and the best ``max_seeds`` (plus the straight line) are solved, the control free.
"""


from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from reach.dubins import CurvaturePath, DubinsPath, DubinsTimeField, path_to_point, path_to_pose
from reach.dubins.angles import wrap_to_pi

from .certified_nlp import CertifiedNLP, build_certified_nlp
from .mesh import Mesh
from .surrogate import TDSurrogate, td_surrogate
from .words import point_seeds

__all__ = [
    "DEFAULT_CERTIFIED_MESH",
    "ENDPOINT_TOL",
    "CertifiedResult",
    "MarginFunction",
    "TDSurrogate",
    "solve_certified",
    "td_surrogate",
]

DEFAULT_CERTIFIED_MESH = Mesh(intervals=20, degree=3)
"""Collocation mesh of each phase of the certified NLP (20 intervals, degree 3)."""
ENDPOINT_TOL = 1e-6
"""Largest accepted endpoint miss of the exactly replayed control, in intruder radii."""


MarginFunction = Callable[[DubinsPath | CurvaturePath, float | None], float]
"""``margin(path, step) -> float``: the exact certificate margin (time units) of an intruder
path against the surrogate's defender; ``step`` a sampling step (length) for a coarse
ranking, None for the exact value."""


# ------------------------------------------------------------------------------- results


@dataclass(frozen=True, kw_only=True)
class SeedRun:
    """One start of the multi-start: label, IPOPT status, the surrogate margin, and the
    exact margin of the replayed path (time units; NaN when IPOPT failed)."""

    label: str
    status: str
    nlp_margin: float
    margin: float
    endpoint_error: float
    wall_time: float


@dataclass(frozen=True, kw_only=True)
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
    bearing = xi_A[2] + wrap_to_pi(math.atan2(dy, dx) - xi_A[2])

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


def _guess(nlp: CertifiedNLP, cfg, bounds, xi_A, radius):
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


def _replay(nlp: CertifiedNLP, durations, controls, xi_A, radius) -> CurvaturePath:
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
    margin: MarginFunction,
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
    margin : MarginFunction
        The exact certificate margin of a path (:data:`MarginFunction`); it is the answer,
        the surrogate only steers the NLP.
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

    Returns
    -------
    CertifiedResult
        The best seed's replayed path and its exact margin (time units), frame of the
        inputs; ``in_G`` only when that margin is > 0; margin NaN and no path when no seed
        converged to the target.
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
    prior = [margin(pa, fD.radius / 20) for _, pa in cands]
    order = np.argsort(-np.asarray(prior), kind="stable")
    if max_seeds is not None:
        order = order[:max_seeds]
    guesses = [(cands[i][0], cands[i][1].at, cands[i][1].length) for i in order]
    guesses.append(("straight", *_straight(xi_A, tgt)))
    for label, cfg, length in guesses:
        t0 = time.perf_counter()
        structure, bounds = _structure(cfg, length, surrogate, min(R, fD.radius) / 40)
        nlp = build_certified_nlp(surrogate, structure, mesh, R, w)
        dur, ctl, sts = _guess(nlp, cfg, bounds, xi_A, R)
        x0 = nlp.pack(0.0, dur, ctl, sts)
        out = nlp.solver(x0=x0, p=par, lbx=nlp.lbx, ubx=nlp.ubx, lbg=nlp.lbg, ubg=nlp.ubg)
        status = str(nlp.solver.stats()["return_status"])
        m_exact = nlp_m = miss = math.nan
        cp = None
        if status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"):
            m, dur, ctl = nlp.unpack(np.asarray(out["x"]).ravel())
            nlp_m = m / w
            cp = _replay(nlp, dur, ctl, xi_A, R)
            end = cp.end
            miss = math.hypot(end[0] - tgt[0], end[1] - tgt[1])
            m_exact = float(margin(cp, None))
        label = f"{label}/{structure}"
        runs.append(SeedRun(label=label, status=status, nlp_margin=nlp_m, margin=m_exact,
                            endpoint_error=miss, wall_time=time.perf_counter() - t0))
        ok = math.isfinite(m_exact) and miss <= ENDPOINT_TOL * R * max(1.0, cp.length / R)
        if ok and (best is None or m_exact > best[0]):
            best = (m_exact, nlp_m, cp, miss, label)
        if stop_at is not None and best is not None and best[0] > stop_at:
            break
    if best is None:
        return CertifiedResult(target=tgt, xi_A=xi_A, xi_D=surrogate.xi_D, in_G=False,
                               margin=math.nan, nlp_margin=math.nan, time=math.nan, path=None,
                               endpoint_error=math.nan, seed="", runs=tuple(runs),
                               wall_time=time.perf_counter() - wall0)
    m_best, nlp_m, cp, miss, label = best
    return CertifiedResult(target=tgt, xi_A=xi_A, xi_D=surrogate.xi_D, in_G=bool(m_best > 0),
                           margin=float(m_best), nlp_margin=float(nlp_m),
                           time=cp.length / field_A.speed, path=cp, endpoint_error=float(miss),
                           seed=label, runs=tuple(runs), wall_time=time.perf_counter() - wall0)
