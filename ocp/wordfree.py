"""Word-free minimum-time ground truth: exact arcs on a uniform mesh, generic multi-start.

An independent check of the Dubins closed forms (:mod:`reach.dubins`). Nothing here knows a
Dubins word. The path of the vehicle (speed v, turning radius R) has a **piecewise-constant
curvature** on a uniform mesh of N intervals of the free total length L, and each interval
is integrated **exactly** as a circular arc or a straight segment. A converged solution is
therefore an exactly feasible curvature-bounded path, not an approximation of one, and its
length can only be above the true minimum (Dubins 1957). The excess is the discretisation
gap (an optimal switch that falls inside an interval costs a little; see
:func:`discretisation_bound`) plus IPOPT's constraint tolerance. The starts are generic: a
straight line, a left and a right loop, random smooth curves and random smooth curvature
profiles. None of them is a Dubins word.

Units and frames. Inputs and outputs: lengths in the caller's unit, time = length / speed
in the caller's time unit, angles in rad, headings from +x counter-clockwise, global frame.
The NLP is nondimensional: lengths in turning radii R, unit speed, curvature k in [-1, 1]
(turn rate k v / R). Positions are in the **start frame** (origin at the start, +x along the
start heading), and headings are relative to the start heading. The start, the target and R
are NLP parameters and the rotation and scaling happen inside the NLP, so one NLP per (kind,
N) serves every case. It is built once and cached.

Transcription (multiple shooting over exact arcs). The decision vector is ``[L, (k_j,
x_{j+1}, y_{j+1}, psi_{j+1}) for j = 0 .. N-1]``, with node 0 at the start. With h = L / N
and a = k_j h:

    x_{j+1} = x_j + h cos(psi_j + a/2) sinc(a/2),
    y_{j+1} = y_j + h sin(psi_j + a/2) sinc(a/2),   psi_{j+1} = psi_j + a,

where sinc(z) = sin(z) / z (``_sinc``: a Taylor polynomial near 0, smooth and exact to
rounding). Terminal conditions: (x_N, y_N) on the target, and for a pose
``sin((psi_N - psi_goal) / 2) = 0``. The heading is unwrapped; this form accepts every 2 pi k
equivalent with a full-rank Jacobian. The alternative sin(dpsi) = 0 with cos(dpsi) >= 0
(``heading_form="sincos"``) gave the same times on every pose of the convergence study but
took 1.6 to 1.75 times as long. Objective: L. Bounds: |k_j| <= 1, dist <= L <= L_max.

Search (coarse to fine). Every start is solved on a coarse mesh of N_c intervals, a divisor
of N near 20 (``_coarse_count``). There the solves are cheap and, measured, fall into
the optimal basin more often than on the fine mesh. If the best two coarse times disagree
(relative ``agree_rtol``), ``n_extra`` more random starts are run. The distinct coarse minima
within 3 % of the best (at most ``n_refine`` of them) are then refined on the N-interval
mesh. Each is upsampled exactly (every coarse interval becomes N / N_c fine ones with the
same curvature, so the path is the same), and the refinement starts from a feasible path of
the coarse time. By default there are ten starts: the straight line twice (with and without
the phase below), the two loops, two random curves and four random profiles. The
random starts and one of the two straight-line starts first solve a fixed-length
feasibility problem with slack (a path through the target of twice the guess's length plus
pi) and only then release L. Measured, this rescues many starts that would otherwise end
"locally infeasible" on short poses (CCC with a middle arc > pi). Last, an isolated kink of
the best path's control is removed and the result re-solved (``_polish``).

Capture disks (``solve_disk_wordfree``). The same NLP with the terminal equality on the
position replaced by the inequality ``|(x_N, y_N) - P|^2 <= e^2`` (e = eps / R, an NLP
parameter): the minimum length until the vehicle is within eps of P, heading free. The
starts aim at the centre P (they meet the inequality); the length's lower bound is
max(dist - e, 0); the miss of the replay is max(|end - P| - e, 0).

Acceptance. The returned path is the optimiser's control **replayed** in numpy, with the
controls clipped to [-1, 1] (IPOPT may relax bounds by ~1e-8). Its end must meet the target
within :data:`TERMINAL_TOL` turning radii, or the start counts as not converged. When no
start converges, the result has ``success`` False and ``time`` NaN, never a plausible number.

Why this module is long: the independence of this ground truth is checked on one file (its
imports, parsed by the tests), so the NLP, the generic starts, the search and the result
type live together. Each would be short alone, but split up they would be checked
separately.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field
from functools import lru_cache

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "DEFAULT_N",
    "DISCRETISATION_BOUND",
    "HEADING_FORMS",
    "TERMINAL_TOL",
    "WordFreeAttempt",
    "WordFreeResult",
    "discretisation_bound",
    "replay",
    "solve_disk_wordfree",
    "solve_point_wordfree",
    "solve_pose_wordfree",
]

DEFAULT_N = 80
"""Mesh intervals of the result. It is the smallest N of the convergence study (30, 50, 80,
100, 120, 200) with no gap below -1e-7, no failure, at least 99 % of the gaps within 1e-3
and a median gap <= 1e-4 on every case set. The time per case hardly depends on N, because
the coarse search dominates it."""

DISCRETISATION_BOUND = 8.0 / DEFAULT_N**2
"""Relative gap (t_wordfree - t_min) / t_min relied on at :data:`DEFAULT_N`, 1.25e-3
(:func:`discretisation_bound`). The largest gap observed at N = 80 in 620 seeded cases was
9.0e-4, and the smallest was +1.8e-10."""

TERMINAL_TOL = 1e-8
"""Largest accepted miss of the replayed path at the target, in turning radii: the position
miss, plus for a pose 2 |sin(dpsi / 2)| (the chord of the heading miss)."""

HEADING_FORMS = ("half", "sincos")
"""Terminal heading constraint of a pose: ``"half"``: sin((psi_N - psi_g) / 2) = 0 (default);
``"sincos"``: sin(psi_N - psi_g) = 0 and cos(psi_N - psi_g) >= 0."""

_AGREE_RTOL = 1e-3
_REFINE_RTOL = 0.03  # refine coarse minima within this of the best (coarse gap ~1e-2)
_SLACK_FAMILIES = frozenset({"curve", "profile"})  # random starts with a feasibility phase
_SINC_SWITCH = 0.02
_COARSE_TOL, _FINE_TOL = 1e-6, 1e-10

_OPTS = {
    "expand": True,
    "print_time": False,
    "ipopt.print_level": 0,
    "ipopt.sb": "yes",
    "ipopt.mu_strategy": "adaptive",
    # small, well-scaled KKT systems (nondimensional): MUMPS's scaling passes only cost time
    "ipopt.mumps_scaling": 0,
    "ipopt.mumps_permuting_scaling": 0,
}


# ----------------------------------------------------------------------------- transcription


def _sinc(z):
    """sin(z) / z for CasADi. For |z| < 0.02 it is the Taylor series through z^8 (truncation
    below 1e-24), elsewhere the quotient. The branches and their first two derivatives agree
    to rounding at the switch, and the branch in use never divides by 0 (``if_else``
    discards the other branch's value and derivatives)."""
    z2 = z * z
    taylor = 1.0 - z2 / 6.0 * (1.0 - z2 / 20.0 * (1.0 - z2 / 42.0 * (1.0 - z2 / 72.0)))
    return ca.if_else(ca.fabs(z) < _SINC_SWITCH, taylor, ca.sin(z) / z)


@dataclass(frozen=True, eq=False, kw_only=True)
class _Transcription:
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
def _transcription(kind: str, n: int, max_iter: int = 200, heading_form: str = "half",
                   tol: float = _FINE_TOL) -> _Transcription:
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
        chord = h * _sinc(half)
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
    opts = {**_OPTS, "ipopt.max_iter": int(max_iter), "ipopt.tol": tol,
            "ipopt.constr_viol_tol": min(1e-11, 1e-2 * tol)}
    solver = ca.nlpsol(f"wordfree_{kind}_{n}", "ipopt", nlp, opts)
    return _Transcription(kind=kind, n=n, solver=solver, lbg=np.array(lbg),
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


def _miss(end: NDArray, tgt: NDArray) -> float:
    """Terminal miss (radii) of a start-frame end state against a start-frame target."""
    m = math.hypot(end[0] - tgt[0], end[1] - tgt[1])
    if len(tgt) == 3:
        m += abs(2.0 * math.sin(0.5 * (end[2] - tgt[2])))
    return m


def _wrap_pi(a: float) -> float:
    """An angle reduced to [-pi, pi) (the convention of :mod:`reach.dubins`)."""
    return a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))


# ----------------------------------------------------------------------------- results


@dataclass(frozen=True, kw_only=True)
class WordFreeAttempt:
    """One IPOPT solve of the multi-start.

    Attributes
    ----------
    label : str
        ``"<level>:<start>"``. Level ``coarse`` means the search mesh and ``fine`` the
        result's mesh. The start is ``straight``, ``straight_slack``, ``left_loop``,
        ``right_loop``, ``curve_<j>`` or ``profile_<j>``. A fine attempt keeps the name of
        the coarse start it refines, with ``+polish`` appended for the re-solve of
        ``_polish``.
    success : bool
        IPOPT returned ``Solve_Succeeded`` and the replayed path meets the target within
        :data:`TERMINAL_TOL`.
    status : str
        IPOPT's return status, or ``"terminal_miss"`` when IPOPT succeeded but the replay
        missed the target.
    time : float
        Time of the converged path (time unit); NaN unless ``success``.
    iterations : int
        IPOPT iterations, including a feasibility phase if there was one.
    n_intervals : int
        Mesh intervals of this solve.
    terminal_error : float
        Miss of the replayed path (length unit; see :data:`TERMINAL_TOL`).
    wall_time : float
        Seconds spent.
    """

    label: str
    success: bool
    status: str
    time: float
    iterations: int
    n_intervals: int
    terminal_error: float
    wall_time: float


@dataclass(frozen=True, kw_only=True, repr=False)
class WordFreeResult:
    """The best converged path of a word-free minimum-time solve.

    Global frame and the caller's units (lengths; time = length / speed; rad). A failed
    solve has ``success`` False, NaN ``time``, ``length`` and ``heading_final``, and empty
    ``controls`` and ``states``; ``status`` and ``message`` say why.

    Attributes
    ----------
    kind : {"point", "pose", "disk"}
    start : tuple of float
        Start configuration (x, y, heading).
    target : tuple of float
        Target point (x, y), pose (x, y, heading) or disk (x, y, eps).
    radius, speed : float
        Turning radius R (length) and speed v (length / time).
    time : float
        Time of the best path, ``length / speed``.
    length : float
        Its length L.
    heading_final : float
        Heading on arrival, wrapped to [-pi, pi).
    success : bool
    status : str
        ``"ok"``, ``"no_start_converged"`` or ``"time_bound_below_distance"``.
    message : str
        Summary (on failure, the status of every attempt).
    n_intervals : int
        Mesh intervals N of the path.
    starts_tried, starts_converged : int
        Attempts (coarse starts and fine refinements), and how many converged.
    best_start : str
        Start whose refinement won ("" on failure).
    controls : ndarray, shape (N,)
        Curvature of each interval in units of 1 / R, in [-1, 1] (see :attr:`turn_rates`).
    states : ndarray, shape (N + 1, 3)
        (x, y, heading) at the interval ends of the exactly replayed path; heading
        unwrapped.
    terminal_error : float
        Miss of the replayed path at the target (length; for a pose, plus R times the chord
        of the heading miss).
    wall_time : float
        Seconds for the whole multi-start.
    attempts : tuple of WordFreeAttempt
        Every solve, in the order run.
    """

    kind: str
    start: tuple[float, float, float]
    target: tuple[float, ...]
    radius: float
    speed: float
    time: float
    length: float
    heading_final: float
    success: bool
    status: str
    message: str
    n_intervals: int
    starts_tried: int
    starts_converged: int
    best_start: str
    controls: NDArray[np.float64] = field(compare=False)
    states: NDArray[np.float64] = field(compare=False)
    terminal_error: float = math.nan
    wall_time: float = 0.0
    attempts: tuple[WordFreeAttempt, ...] = ()

    def __repr__(self) -> str:
        head = (f"WordFreeResult({self.kind} {self.start} -> {self.target}, R={self.radius:g}, "
                f"v={self.speed:g}, N={self.n_intervals})")
        if not self.success:
            return f"{head}\n  FAILED {self.status}: {self.message}"
        return (f"{head}\n  time={self.time:.12g} length={self.length:.12g} "
                f"heading_final={self.heading_final:.6f} miss={self.terminal_error:.1e}\n"
                f"  best={self.best_start!r}, {self.starts_converged}/{self.starts_tried} "
                f"attempts converged, {self.wall_time:.3f} s")

    @property
    def turn_rates(self) -> NDArray[np.float64]:
        """Turn rate of each interval (rad / time unit): ``controls * speed / radius``."""
        return self.controls * (self.speed / self.radius)

    def path_points(self, n: int = 200) -> NDArray[np.float64]:
        """``n`` configurations (x, y, heading) equally spaced in arc length along the exact
        path, start and end included; shape (n, 3), global frame (empty on failure)."""
        if not self.success:
            return np.empty((0, 3))
        N, L, R = self.n_intervals, self.length, self.radius
        s = np.linspace(0.0, L, int(n))
        j = np.minimum((s / (L / N)).astype(int), N - 1)
        ds = s - j * (L / N)
        a = self.controls[j] * ds / R
        mid = self.states[j, 2] + 0.5 * a
        chord = ds * np.sinc(0.5 * a / np.pi)
        return np.column_stack([self.states[j, 0] + chord * np.cos(mid),
                                self.states[j, 1] + chord * np.sin(mid),
                                self.states[j, 2] + a])


# ----------------------------------------------------------------------------- starts
#
# A start is a guess (L, k, states) in the start frame (radii), built without any knowledge
# of Dubins words.


def _blend(states: NDArray, tgt: NDArray) -> NDArray:
    """Shift the states linearly in the node index so that the last one is on the target
    position; the guess then meets the terminal condition, with small defects."""
    frac = np.linspace(0.0, 1.0, len(states))[:, None]
    out = states.copy()
    out[:, :2] += frac * (tgt[:2] - states[-1, :2])
    return out


def _guess_straight(n: int, tgt: NDArray):
    """Straight line to the target, the heading turning evenly from 0 to the bearing."""
    dist = math.hypot(tgt[0], tgt[1])
    bearing = math.atan2(tgt[1], tgt[0]) if dist > 0 else 0.0
    L = dist + abs(bearing) + 1e-3
    frac = np.linspace(0.0, 1.0, n + 1)
    states = np.column_stack([frac * tgt[0], frac * tgt[1], frac * bearing])
    return L, np.full(n, np.clip(bearing / L, -1.0, 1.0)), states


def _guess_loop(n: int, tgt: NDArray, sign: float):
    """A full turn at curvature ``sign`` (+1 left, -1 right), then straight. L = dist + 2 pi;
    the states are integrated exactly, then blended onto the target."""
    L = math.hypot(tgt[0], tgt[1]) + 2.0 * math.pi
    n_turn = max(1, round(n * 2.0 * math.pi / L))
    k = np.zeros(n)
    k[:n_turn] = sign * min(1.0, 2.0 * math.pi / (n_turn * L / n))
    return L, k, _blend(replay(L, k), tgt)


def _guess_profile(n: int, tgt: NDArray, rng: np.random.Generator):
    """Random smooth curvature profile: an offset plus three low-frequency sines of the
    normalised arc length, times 1.5, clipped to [-1, 1]. L = dist plus the profile's
    turning over a length of dist + pi. The states are integrated exactly, then blended
    onto the target."""
    dist = math.hypot(tgt[0], tgt[1])
    s = (np.arange(n) + 0.5) / n
    amp = rng.uniform(-1.0, 1.0, 3) / np.arange(1, 4)
    phase = rng.uniform(0.0, 2.0 * math.pi, 3)
    prof = rng.uniform(-0.5, 0.5) + sum(amp[m] * np.sin((m + 1) * math.pi * s + phase[m])
                                        for m in range(3))
    k = np.clip(1.5 * prof, -1.0, 1.0)
    L = dist + float(np.mean(np.abs(k))) * (dist + math.pi) + 0.1
    return L, k, _blend(replay(L, k), tgt)


def _guess_curve(n: int, tgt: NDArray, rng: np.random.Generator):
    """Random smooth curve through the target: the cubic Hermite curve from the start
    (heading 0) to the target. Its final heading is the goal heading for a pose and uniform
    random for a point, and its handle lengths are uniform in [0.3, 3] max(dist, 1). It is
    resampled at N + 1 nodes equally spaced in arc length, with k = heading change / h
    clipped to [-1, 1]. The guess meets both boundary conditions; its defects are where the
    curve turns tighter than R."""
    dist = math.hypot(tgt[0], tgt[1])
    a0, a1 = rng.uniform(0.3, 3.0, 2) * max(dist, 1.0)
    psi_end = (math.remainder(float(tgt[2]), 2.0 * math.pi) if len(tgt) == 3
               else rng.uniform(-math.pi, math.pi))
    t = np.linspace(0.0, 1.0, 40 * n + 1)[:, None]
    m0, p1 = np.array([a0, 0.0]), np.asarray(tgt[:2], float)
    m1 = a1 * np.array([math.cos(psi_end), math.sin(psi_end)])
    pts = (t**3 - 2 * t**2 + t) * m0 + (-2 * t**3 + 3 * t**2) * p1 + (t**3 - t**2) * m1
    der = (3 * t**2 - 4 * t + 1) * m0 + (-6 * t**2 + 6 * t) * p1 + (3 * t**2 - 2 * t) * m1
    psi = np.unwrap(np.arctan2(der[:, 1], der[:, 0]))
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    L = float(s[-1])
    sn = np.linspace(0.0, L, n + 1)
    states = np.column_stack([np.interp(sn, s, pts[:, 0]), np.interp(sn, s, pts[:, 1]),
                              np.interp(sn, s, psi - psi[0])])
    return L, np.clip(np.diff(states[:, 2]) / (L / n), -1.0, 1.0), states


def _upsample(L: float, k: NDArray, n: int, tgt: NDArray | None):
    """A coarse solution on ``n`` intervals. Each fine interval takes the curvature of the
    coarse interval that holds its midpoint, which gives the same path exactly when ``n`` is
    a multiple of the coarse count. The states are replayed exactly, then blended onto the
    target; ``tgt`` None (a disk) keeps them as replayed: the path already ends in the disk,
    and blending it onto the centre moved it by up to eps, out of its basin (measured: a
    coarse minimum at the optimum refined to a path 59 % longer, ``validate --n 1000 --seed
    0``, case 139)."""
    kf = k[np.minimum(((np.arange(n) + 0.5) * len(k) / n).astype(int), len(k) - 1)]
    states = replay(L, kf)
    return L, kf, states if tgt is None else _blend(states, tgt)


def _coarse_count(n: int) -> int:
    """Default search mesh: the divisor of ``n`` in [10, 30] nearest 20 (and below ``n``),
    so that a coarse solution is exactly a path of the fine mesh. Without one, ``n`` itself
    (a single level)."""
    divs = [d for d in range(10, min(30, n - 1) + 1) if n % d == 0]
    return min(divs, key=lambda d: (abs(d - 20), d)) if divs else n


def _random_order(n_random: int, n_curves: int) -> list[str]:
    """Random curves ("c") and profiles ("p"), interleaved."""
    out = []
    for i in range(max(n_random, n_curves)):
        out += ["c"] * (i < n_curves) + ["p"] * (i < n_random)
    return out


def _length_bound(dist: float) -> float:
    """Upper bound (radii) on the shortest path to any pose at ``dist`` radii, plus 1 %: a
    path made of a turn of at most 2 pi, a straight of at most dist + 2 and a second turn of
    at most 2 pi (circle to circle, same side) always exists."""
    return 1.01 * (dist + 4.0 * math.pi + 2.0) + 1e-3


# ----------------------------------------------------------------------------- multi-start


class _Case:
    """One case in the start frame: its NLP parameters and bounds, and the IPOPT runs."""

    def __init__(self, kind, s0, g, radius, L_hi, max_iter, heading_form):
        self.kind, self.max_iter, self.heading_form = kind, max_iter, heading_form
        c, s = math.cos(s0[2]), math.sin(s0[2])
        d = (g[:2] - s0[:2]) / radius
        tgt = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])
        self.tgt = np.r_[tgt, g[2] - s0[2]] if kind == "pose" else tgt
        self.e = g[2] / radius if kind == "disk" else 0.0
        self.dist = max(math.hypot(tgt[0], tgt[1]) - self.e, 0.0)
        self.L_hi = _length_bound(self.dist) if L_hi is None else L_hi
        self.par = np.r_[s0, g, radius]

    def slack(self, guess) -> float:
        """Length of the feasibility phase: twice the guess's, plus pi, capped by L_max."""
        return min(2.0 * guess[0] + math.pi, self.L_hi)

    def solve(self, n, guess, tol, feasibility_length=None):
        """IPOPT from ``guess`` on ``n`` intervals. With ``feasibility_length`` it first
        finds a path of that fixed length through the target, then releases the length.

        Returns (status, iterations, L, k, miss): k clipped to [-1, 1], and ``miss`` the
        terminal miss (radii) of the exact replay."""
        tr = _transcription(self.kind, n, self.max_iter, self.heading_form, tol)
        lbx, ubx = tr.bounds(self.dist, self.L_hi)
        L0, k0, st0 = guess
        x0 = tr.pack(min(max(L0, self.dist), self.L_hi), k0, st0)
        iters = 0
        if feasibility_length is not None and self.dist <= feasibility_length <= self.L_hi:
            lb, ub = lbx.copy(), ubx.copy()
            lb[0] = ub[0] = feasibility_length
            try:
                out = tr.solver(x0=tr.pack(feasibility_length, k0, st0), p=self.par,
                                lbx=lb, ubx=ub, lbg=tr.lbg, ubg=tr.ubg)
                iters += int(tr.solver.stats()["iter_count"])
                if tr.solver.stats()["success"]:
                    x0 = np.asarray(out["x"]).ravel()
            except RuntimeError:  # the phase only improves the guess: keep the raw one
                pass
        try:
            out = tr.solver(x0=x0, p=self.par, lbx=lbx, ubx=ubx, lbg=tr.lbg, ubg=tr.ubg)
        except RuntimeError as exc:  # e.g. a NaN in a function evaluation
            return f"solver_error: {str(exc).splitlines()[-1]}", iters, math.nan, None, math.nan
        stats = tr.solver.stats()
        status, iters = str(stats["return_status"]), iters + int(stats["iter_count"])
        L, k = tr.unpack(out["x"])
        k = np.clip(k, -1.0, 1.0)
        miss = math.nan
        if math.isfinite(L) and L >= 0.0 and np.all(np.isfinite(k)):
            miss = _miss(replay(L, k)[-1], self.tgt)
            if self.kind == "disk":
                miss = max(miss - self.e, 0.0)
        if status == "Solve_Succeeded" and not miss <= TERMINAL_TOL:
            status = "terminal_miss"
        return status, iters, L, k, miss


def _solve(kind, start, target, radius, speed, *, n_intervals, seed, n_random, n_curves,
           n_extra, coarse_intervals, n_refine, agree_rtol, t_max, max_iter,
           heading_form="half") -> WordFreeResult:
    wall0 = _time.perf_counter()
    s0, g = np.asarray(start, float), np.asarray(target, float)
    width = 2 if kind == "point" else 3  # a disk's target is (x, y, eps)
    if s0.shape != (3,):
        raise ValueError(f"start must have shape (3,), got {s0.shape}")
    if g.shape != (width,):
        raise ValueError(f"target must have shape ({width},), got {g.shape}")
    if not (np.all(np.isfinite(s0)) and np.all(np.isfinite(g))):
        raise ValueError("start and target must be finite")
    radius, speed = float(radius), float(speed)
    for name, v in (("radius", radius), ("speed", speed)):
        if not (math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be > 0 and finite, got {v}")
    n = int(n_intervals)
    if n < 1 or n != n_intervals:
        raise ValueError(f"n_intervals must be an integer >= 1, got {n_intervals!r}")
    nc = _coarse_count(n) if coarse_intervals is None else int(coarse_intervals)
    if not 1 <= nc <= n:
        raise ValueError(f"coarse_intervals must be in [1, n_intervals], got {nc}")
    if heading_form not in HEADING_FORMS:
        raise ValueError(f"heading_form must be one of {HEADING_FORMS}, got {heading_form!r}")
    case = _Case(kind, s0, g, radius, None if t_max is None else float(t_max) * speed / radius,
                 int(max_iter), heading_form if kind == "pose" else "half")
    tgt = case.tgt
    rng = np.random.default_rng(seed)
    attempts: list[WordFreeAttempt] = []
    found: list[tuple[float, str, NDArray]] = []  # converged coarse (L, label, k)
    best = None  # converged fine (L, label, k, miss)

    def run(label, level, nn, guess, tol, feas=None):
        nonlocal best
        t0 = _time.perf_counter()
        status, iters, L, k, miss = case.solve(nn, guess, tol, feas)
        ok = status == "Solve_Succeeded"
        attempts.append(WordFreeAttempt(
            label=f"{level}:{label}", success=ok, status=status,
            time=L * radius / speed if ok else math.nan, iterations=iters, n_intervals=nn,
            terminal_error=miss * radius, wall_time=_time.perf_counter() - t0))
        if ok and level == "coarse":
            found.append((L, label, k))
        if ok and level == "fine" and (best is None or L < best[0]):
            best = (L, label, k, miss)

    def random_start(j, family):
        if family == "c":
            gs = _guess_curve(nc, tgt, rng)
            return f"curve_{j}", gs, case.slack(gs) if "curve" in _SLACK_FAMILIES else None
        gs = _guess_profile(nc, tgt, rng)
        return f"profile_{j}", gs, case.slack(gs) if "profile" in _SLACK_FAMILIES else None

    base = dict(kind=kind, start=tuple(float(v) for v in s0),
                target=tuple(float(v) for v in g), radius=radius, speed=speed, n_intervals=n)
    if case.L_hi < case.dist:
        return _failed(base, attempts, "time_bound_below_distance",
                       f"t_max = {t_max} is below the straight-line time "
                       f"{case.dist * radius / speed:.6g}", wall0)

    level, tol = ("coarse", _COARSE_TOL) if nc < n else ("fine", _FINE_TOL)
    straight = _guess_straight(nc, tgt)
    starts = [("straight", straight, None), ("straight_slack", straight, case.slack(straight)),
              ("left_loop", _guess_loop(nc, tgt, 1.0), None),
              ("right_loop", _guess_loop(nc, tgt, -1.0), None)]
    order = _random_order(n_random, n_curves)
    starts += [random_start(j, fam) for j, fam in enumerate(order)]
    for lab, gs, feas in starts:
        run(lab, level, nc, gs, tol, feas)
    if n_extra > 0 and not _agree(attempts, agree_rtol):
        for j in range(len(order), len(order) + n_extra):
            lab, gs, feas = random_start(j, "c" if j % 2 == 0 else "p")
            run(lab, level, nc, gs, tol, feas)
    if level == "coarse":
        cands = sorted(found, key=lambda f: f[0])
        chosen: list[tuple[float, str, NDArray]] = []
        for c in cands:  # the shortest distinct coarse minima, within the coarse gap
            if len(chosen) >= max(1, n_refine) or c[0] > (1.0 + _REFINE_RTOL) * cands[0][0]:
                break
            if all(abs(c[0] - o[0]) > 1e-6 * c[0] for o in chosen):
                chosen.append(c)
        on = None if kind == "disk" else tgt  # a disk's path stays as it is (_upsample)
        for L, lab, k in chosen:
            run(lab, "fine", n, _upsample(L, k, n, on), _FINE_TOL)
        if not chosen:  # nothing converged on the coarse mesh: the straight, on the fine one
            gs = _guess_straight(n, tgt)
            run("straight_slack", "fine", n, gs, _FINE_TOL, case.slack(gs))

    polished = None if best is None else _polish(best[2])
    if polished is not None:  # one more start: the best path without its isolated kinks
        st = replay(best[0], polished)
        run(f"{best[1]}+polish", "fine", n,
            (best[0], polished, st if kind == "disk" else _blend(st, tgt)), _FINE_TOL)
    if best is None:
        why = "; ".join(f"{a.label}: {a.status}" for a in attempts)
        return _failed(base, attempts, "no_start_converged", f"no start converged ({why})",
                       wall0)
    L, label, k, miss = best
    states = replay(L * radius, k, s0, radius)
    n_ok = sum(a.success for a in attempts)
    return WordFreeResult(
        **base, time=L * radius / speed, length=L * radius,
        heading_final=_wrap_pi(float(states[-1, 2])), success=True, status="ok",
        message=f"best of {n_ok} converged attempt(s) out of {len(attempts)}",
        starts_tried=len(attempts), starts_converged=n_ok, best_start=label, controls=k,
        states=states, terminal_error=miss * radius, wall_time=_time.perf_counter() - wall0,
        attempts=tuple(attempts))


def _polish(k: NDArray, jump: float = 0.5) -> NDArray | None:
    """The controls with their isolated kinks removed, or None if there are none.

    A kink is an end interval whose curvature differs from its neighbour's by more than
    ``jump``, or an inner interval that differs by more than ``jump`` from two neighbours
    that agree. Each takes its neighbour's curvature. On a uniform mesh such a kink can be a
    strict local minimum that the fine mesh inherits from the coarse one. For example, the
    half circle to (0, -2R, -pi) has one at straight + 18 arcs + straight, 10 pi / 9 R long
    on 20 intervals: the two straights cancel, and no small change of one control shortens
    the path."""
    out = np.array(k, float)
    if len(out) < 3:
        return None
    for end, nb in ((0, 1), (len(out) - 1, len(out) - 2)):
        if abs(out[end] - out[nb]) > jump:
            out[end] = out[nb]
    inner = np.flatnonzero((np.abs(k[:-2] - k[2:]) < 1e-3) & (np.abs(k[1:-1] - k[:-2]) > jump))
    out[inner + 1] = k[inner]
    return None if np.array_equal(out, k) else out


def _failed(base: dict, attempts: list, status: str, message: str,
            wall0: float) -> WordFreeResult:
    return WordFreeResult(
        **base, time=math.nan, length=math.nan, heading_final=math.nan, success=False,
        status=status, message=message, starts_tried=len(attempts),
        starts_converged=sum(a.success for a in attempts), best_start="",
        controls=np.empty(0), states=np.empty((0, 3)), wall_time=_time.perf_counter() - wall0,
        attempts=tuple(attempts))


def _agree(attempts, rtol) -> bool:
    """True if the two shortest converged attempts agree within ``rtol`` (relative)."""
    times = sorted(a.time for a in attempts if a.success)
    return len(times) >= 2 and times[1] - times[0] <= rtol * times[0]


# ----------------------------------------------------------------------------- public


_GAP_C = 8.0
"""The constant of :func:`discretisation_bound`: the largest gap * N^2 observed in the
convergence study was 6.2 (N = 50), so this keeps a margin of 1.3."""


def discretisation_bound(n_intervals: int) -> float:
    """Relative gap (t_wordfree - t_min) / t_min relied on for a mesh of ``n_intervals``.

    The bound is ``8 / N^2``. It is empirical. The convergence study ran 108 (N = 100) to
    620 (N = 80) seeded cases per N: points far, near, inside a turning circle and behind,
    and poses near and far. The largest gap times N^2 was 4.4 (N = 30), 6.2 (50), 5.7 (80),
    4.0 (100), 6.1 (120) and 4.6 (200), and no gap was negative.

    It rests on this: a piecewise-constant curvature on a uniform mesh represents every
    optimal path except at its switches. A switch that falls inside an interval of length
    h = L / N costs O(h^2) relative, and the optimal paths have at most two switches. The
    gap is largest for the switches that reverse the curvature (CC to a point inside or
    near a turning circle, CCC to a near pose). It is much smaller for C to S; far points
    decay about as N^-3.

    Parameters
    ----------
    n_intervals : int
        Mesh intervals N (>= 1).

    Returns
    -------
    float
        The bound (dimensionless). The word-free time can also undercut the true minimum,
        by IPOPT's tolerance only (observed below 1e-9 relative; tested against 1e-7).
    """
    return _GAP_C / float(n_intervals) ** 2


def solve_point_wordfree(
    start: ArrayLike,
    point: ArrayLike,
    radius: float,
    speed: float = 1.0,
    *,
    n_intervals: int = DEFAULT_N,
    seed: int = 0,
    n_random: int = 4,
    n_curves: int = 2,
    n_extra: int = 4,
    coarse_intervals: int | None = None,
    n_refine: int = 2,
    agree_rtol: float = _AGREE_RTOL,
    t_max: float | None = None,
    max_iter: int = 200,
) -> WordFreeResult:
    """Minimum time from ``start`` to ``point`` with the final heading free, without
    Dubins words.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame; heading in rad from +x,
        counter-clockwise.
    point : array_like, shape (2,)
        Target point (x, y), global frame.
    radius : float
        Minimum turning radius R (length), > 0.
    speed : float, optional
        Forward speed v (length / time), > 0; default 1 (times are lengths).
    n_intervals : int, optional
        Mesh intervals N of the path (default :data:`DEFAULT_N`); the gap to the true
        minimum is bounded by :func:`discretisation_bound` ``(N)``.
    seed : int, optional
        Seed of the random starts (``numpy.random.default_rng``).
    n_random, n_curves : int, optional
        Random curvature profiles and random Hermite curves among the starts (besides the
        straight line, the straight line with a feasibility phase, and the left and right
        loops).
    n_extra : int, optional
        Extra random starts when the best two coarse times differ by more than
        ``agree_rtol`` (relative).
    coarse_intervals : int, optional
        Intervals of the search mesh (default: a divisor of N near 20; N itself disables
        the coarse stage).
    n_refine : int, optional
        Distinct coarse minima (within 3 % of the best) refined on the N-interval mesh.
    agree_rtol : float, optional
        Agreement tolerance of the extra-start rule.
    t_max : float, optional
        Upper bound on the time (time units); default: a bound above every shortest path.
        A bound below the minimum yields ``success`` False.
    max_iter : int, optional
        IPOPT iteration limit per solve.

    Returns
    -------
    WordFreeResult
        The shortest converged path: an exactly feasible path of N arcs and straights.
        Its time is at least the true minimum (to IPOPT's tolerance) and at most
        ``1 + discretisation_bound(N)`` times it. ``success`` False (time NaN) if no start
        converged.

    Raises
    ------
    ValueError
        For bad shapes, non-finite inputs, or a non-positive radius, speed or N.
    """
    return _solve("point", start, point, radius, speed, n_intervals=n_intervals, seed=seed,
                  n_random=n_random, n_curves=n_curves, n_extra=n_extra,
                  coarse_intervals=coarse_intervals, n_refine=n_refine,
                  agree_rtol=agree_rtol, t_max=t_max, max_iter=max_iter)


def solve_pose_wordfree(
    start: ArrayLike,
    goal: ArrayLike,
    radius: float,
    speed: float = 1.0,
    *,
    n_intervals: int = DEFAULT_N,
    seed: int = 0,
    n_random: int = 4,
    n_curves: int = 2,
    n_extra: int = 4,
    coarse_intervals: int | None = None,
    n_refine: int = 2,
    agree_rtol: float = _AGREE_RTOL,
    t_max: float | None = None,
    max_iter: int = 200,
    heading_form: str = "half",
) -> WordFreeResult:
    """Minimum time from ``start`` to the pose ``goal`` (final heading met modulo 2 pi),
    without Dubins words.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame; heading in rad from +x,
        counter-clockwise.
    goal : array_like, shape (3,)
        Target pose (x, y, heading), global frame.
    radius : float
        Minimum turning radius R (length), > 0.
    speed : float, optional
        Forward speed v (length / time), > 0; default 1 (times are lengths).
    n_intervals : int, optional
        Mesh intervals N of the path (default :data:`DEFAULT_N`); the gap to the true
        minimum is bounded by :func:`discretisation_bound` ``(N)``.
    seed : int, optional
        Seed of the random starts (``numpy.random.default_rng``).
    n_random, n_curves : int, optional
        Random curvature profiles and random Hermite curves among the starts (besides the
        straight line, the straight line with a feasibility phase, and the left and right
        loops).
    n_extra : int, optional
        Extra random starts when the best two coarse times differ by more than
        ``agree_rtol`` (relative).
    coarse_intervals : int, optional
        Intervals of the search mesh (default: a divisor of N near 20; N itself disables
        the coarse stage).
    n_refine : int, optional
        Distinct coarse minima (within 3 % of the best) refined on the N-interval mesh.
    agree_rtol : float, optional
        Agreement tolerance of the extra-start rule.
    t_max : float, optional
        Upper bound on the time (time units); default: a bound above every shortest path.
        A bound below the minimum yields ``success`` False.
    max_iter : int, optional
        IPOPT iteration limit per solve.
    heading_form : {"half", "sincos"}, optional
        Terminal heading constraint (:data:`HEADING_FORMS`).

    Returns
    -------
    WordFreeResult
        As :func:`solve_point_wordfree`.

    Raises
    ------
    ValueError
        As :func:`solve_point_wordfree`, and for an unknown ``heading_form``.
    """
    return _solve("pose", start, goal, radius, speed, n_intervals=n_intervals, seed=seed,
                  n_random=n_random, n_curves=n_curves, n_extra=n_extra,
                  coarse_intervals=coarse_intervals, n_refine=n_refine,
                  agree_rtol=agree_rtol, t_max=t_max, max_iter=max_iter,
                  heading_form=heading_form)


def solve_disk_wordfree(
    start: ArrayLike,
    point: ArrayLike,
    eps: float,
    radius: float,
    speed: float = 1.0,
    *,
    n_intervals: int = DEFAULT_N,
    seed: int = 0,
    n_random: int = 4,
    n_curves: int = 2,
    n_extra: int = 4,
    max_iter: int = 200,
) -> WordFreeResult:
    """Minimum time from ``start`` until the vehicle is within ``eps`` of ``point`` (final
    heading free), without Dubins words: the terminal constraint |x(T) - P|^2 <= eps^2.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    point : array_like, shape (2,)
        Disk centre P (x, y), global frame.
    eps : float
        Capture radius (length), > 0 (use :func:`solve_point_wordfree` for 0).
    radius, speed, n_intervals, seed, n_random, n_curves, n_extra, max_iter
        As :func:`solve_point_wordfree`.

    Returns
    -------
    WordFreeResult
        ``kind`` "disk", ``target`` (x, y, eps); the time is at least the true minimum (to
        IPOPT's tolerance) and, measured, within the discretisation bound above it.

    Raises
    ------
    ValueError
        As :func:`solve_point_wordfree`, and for eps not > 0 and finite.
    """
    eps = float(eps)
    if not (math.isfinite(eps) and eps > 0):
        raise ValueError(f"eps must be > 0 and finite, got {eps}")
    p = np.asarray(point, float)
    if p.shape != (2,):
        raise ValueError(f"point must have shape (2,), got {p.shape}")
    return _solve("disk", start, np.r_[p, eps], radius, speed, n_intervals=n_intervals,
                  seed=seed, n_random=n_random, n_curves=n_curves, n_extra=n_extra,
                  coarse_intervals=None, n_refine=2, agree_rtol=_AGREE_RTOL, t_max=None,
                  max_iter=max_iter)
