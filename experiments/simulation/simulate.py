"""Trajectory-level simulation of the sequential game (the paper's Algorithm 1).

Every motion is an exact Dubins path (segments integrated in closed form); events are found
by root finding on the distance functions, never by a fixed time step. Frame: global,
target at the origin; the defender's speed is 1, so its path length equals its travel time.

One game, for an intruder appearing at angle phi at time t0:

- the intruder moves radially in at speed nu until it senses the defender (distance
  <= rho_A) or breaches (|x_A| < r_T);
- if tau(xi_D, phi) <= t_A* (phi in the guarding arc), the defender follows a path of length
  exactly t_A* (a Dubins vehicle cannot wait: loiter prefix, :func:`reach.dubins.path_of_length`)
  to the engagement pose (r_D* e_phi, phi), and must stay out of the intruder's sensing disk
  until then (checked); then both go to the capture point on their free-heading shortest
  paths and meet there (checked: the meeting time, no earlier meeting, no breach); with a
  capture radius eps > 0 the intruder goes to the capture point and the defender on its
  shortest path into the eps-disk about it (:func:`reach.dubins.solve_to_disk`), and the
  capture is when their distance reaches eps (checked the same way);
- otherwise the defender returns to the target centre, arriving exactly when the intruder
  breaches, and the next intruder appears then.

Why this module is long: one game's play and the event search it relies on (the separation
bounds and :func:`first_crossing`) are kept together, and its public records are documented
field by field (about a fifth of the lines). The event search is the piece to split off
first.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize_scalar

from reach.dubins import DubinsPath, path_to_point, path_to_pose, solve_to_disk
from reach.dubins.given_length import path_of_length
from reach.dubins.separation import separation_bounds
from reach.game import ReadingResult, analyze
from reach.game.readings import HEAD_ON
from reach.params import GameParams

__all__ = ["CAPTURE_SIDES", "GameRecord", "Piece", "Separation", "Simulation", "first_crossing",
           "simulate"]

CAPTURE_SIDES = ("ccw", "cw", "random")  #: Which mirror capture point the intruder takes.

SENSE_TOL = 1e-9  # distance slack in the sensing check (length)
MEET_TOL = 1e-6  # the two agents coincide at capture to this (length)


@dataclass(frozen=True)
class Piece:
    """Motion on [t0, t0 + path.length / speed] along ``path`` at ``speed``.

    Attributes
    ----------
    t0 : float
        Start time (time, absolute).
    speed : float
        Speed along the path (length / time).
    path : DubinsPath
        The path (global frame).
    """

    t0: float
    speed: float
    path: DubinsPath

    @property
    def t1(self) -> float:
        return self.t0 + self.path.length / self.speed

    def at(self, t: ArrayLike) -> np.ndarray:
        """Configurations at times ``t`` (clipped to the piece), shape t.shape + (3,)."""
        return self.path.at((np.asarray(t, float) - self.t0) * self.speed)


@dataclass(frozen=True, kw_only=True)
class GameRecord:
    """One game of the sequence.

    Times are absolute (the first intruder appears at 0); points are global.

    Attributes
    ----------
    index : int
        Position in the sequence, from 0.
    phi : float
        The intruder's arrival angle (rad, in [-pi, pi]).
    outcome : str
        ``"capture"`` or ``"breach"``.
    t_appear, t_end : float
        When the intruder appears on the TSR boundary and when the game ends (capture or
        breach) (time).
    t_engage : float or None
        Time of the head-on engagement; None when the defender does not engage.
    x_engage : tuple of float or None
        The defender's engagement point (length); None without an engagement.
    x_end : tuple of float
        Capture point (the intruder's position at capture), or the breach point on the
        target circle (length).
    defender_heading_end : float
        The defender's heading when the game ends (rad).
    predicted_capture_time : float or None
        t_engage plus the analysis' capture time (time); None for a breach.
    violations : tuple of str
        What departed from the analysis (early sensing, arrival-time mismatch, ...).
    defender, intruder : tuple of Piece
        The agents' motions during the game.
    """

    index: int
    phi: float
    outcome: str  # "capture" or "breach"
    t_appear: float
    t_engage: float | None
    t_end: float
    x_engage: tuple[float, float] | None
    x_end: tuple[float, float]
    defender_heading_end: float
    predicted_capture_time: float | None
    violations: tuple[str, ...]
    defender: tuple[Piece, ...] = field(repr=False)
    intruder: tuple[Piece, ...] = field(repr=False)


@dataclass(frozen=True)
class Simulation:
    """A played sequence of games under one reading of r_D*.

    Attributes
    ----------
    params : GameParams
        The game's parameters.
    reading : str
        ``pointwise`` or ``head-on`` (:mod:`reach.game.readings`).
    analysis : ReadingResult
        The reading's analysis the games follow.
    games : tuple of GameRecord
        The games, in order.
    capture_side : str
        One of :data:`CAPTURE_SIDES`.
    """

    params: GameParams
    reading: str
    analysis: ReadingResult = field(repr=False)
    games: tuple[GameRecord, ...]
    capture_side: str

    @property
    def outcomes(self) -> tuple[str, ...]:
        return tuple(g.outcome for g in self.games)

    def __repr__(self) -> str:
        n_cap = self.outcomes.count("capture")
        n_viol = sum(1 for g in self.games if g.violations)
        return (f"Simulation({self.reading}, {len(self.games)} games: {n_cap} captures, "
                f"{len(self.games) - n_cap} breaches, {n_viol} with violations; "
                f"capture side {self.capture_side})")


def _wrap(angle: float) -> float:
    """An angle (rad) reduced to [-pi, pi]."""
    return math.remainder(angle, 2 * math.pi)


def _rot(p, phi):
    c, s = math.cos(phi), math.sin(phi)
    return (c * p[0] - s * p[1], s * p[0] + c * p[1])


def _radial_piece(params: GameParams, phi: float, t0: float, r0: float, r1: float) -> Piece:
    start = (r0 * math.cos(phi), r0 * math.sin(phi), _wrap(phi + math.pi))
    return Piece(t0, params.nu, DubinsPath(start, params.R_A, "S", (r0 - r1,)))


class Separation:
    """f(t) = |x_a(t) - x_b(t)| - offset for two motions (``b`` None: the origin).

    Calling it gives f at the times; :meth:`with_bounds` also gives, per interval between
    consecutive times, a lower bound of f over the interval: the Lipschitz bound, and the
    second-order expansion |d(t)| >= |d(a) + d'(a) (t - a)| - A (t - a)^2 / 2 from either
    end, A bounding |d''| (a Dubins motion at speed v on radius R accelerates by at most
    v^2 / R); see :func:`reach.dubins.separation.separation_bounds`. Near a contact at a window
    end, where the Lipschitz bound alone needs levels of resampling, the expansion certifies
    the approach in one pass.

    Parameters
    ----------
    a : Piece
        The first motion.
    b : Piece or None
        The second motion; None for the fixed origin (target centre).
    offset : float
        Subtracted from the distance (length): a sensing radius, or r_T for a breach.
    """

    def __init__(self, a: Piece, b: Piece | None, offset: float) -> None:
        self.offset = float(offset)
        self._a = _motion(a)
        self._b = _motion(b) if b is not None else self._a
        self._has_b = b is not None
        self.lipschitz = a.speed + (b.speed if b is not None else 0.0)

    def with_bounds(self, ts):
        """f at the times and a lower bound of f on each interval between them.

        Parameters
        ----------
        ts : array_like, shape (n,)
            Increasing times (time units).

        Returns
        -------
        f : ndarray, shape (n,)
            f at ``ts`` (length).
        bound : ndarray, shape (n - 1,)
            A lower bound of f on each [ts[i], ts[i + 1]] (length).
        """
        ts = np.ascontiguousarray(ts, dtype=float)
        f = np.empty(ts.shape[0])
        bound = np.empty(max(ts.shape[0] - 1, 0))
        separation_bounds(ts, *self._a, *self._b, self._has_b, self.offset, f, bound)
        return f, bound

    def __call__(self, ts):
        return self.with_bounds(np.atleast_1d(ts))[0]


# The kernels' code of a segment's turn (reach.dubins.kernels.sample_path: +1 L, -1 R, 0 S).
# DubinsPath keeps the same arrays privately; until it makes them public, build them here.
_TURN = {"L": 1, "R": -1, "S": 0}


def _motion(piece: Piece):
    """``piece`` as :func:`reach.dubins.separation_bounds` takes a motion."""
    p = piece.path
    kinds = np.array([_TURN[c] for c in p.word], dtype=np.int64)
    segs = np.array(p.segments, dtype=float)
    return ((float(p.start[0]), float(p.start[1]), float(p.start[2]), float(p.radius),
             kinds, segs), (float(piece.t0), float(piece.speed)))


def first_crossing(f, t0, t1, lipschitz, n=256, tol=1e-10, depth=0):
    """The first t in [t0, t1] where f(t) <= 0, to ``tol``, or None.

    ``f`` is vectorized with Lipschitz constant ``lipschitz`` (for a distance between the
    agents, the sum of their speeds). On a sample interval [a, b], f >= (f(a) + f(b)) / 2 -
    lipschitz (b - a) / 2, so an interval whose bound is positive holds no crossing; an ``f``
    with a ``with_bounds(ts) -> (values, interval lower bounds)`` method (a
    :class:`Separation`) supplies sharper bounds itself. Runs of the other intervals are
    resampled in time order; after two levels (where a near-touch of 0 would otherwise
    multiply the intervals) a run is settled by a bounded minimization. A sampled sign change
    is refined by bisection (the returned time has f <= 0). Touches of 0 narrower than
    ``tol`` are not reported.

    Parameters
    ----------
    f : callable or Separation
        Vectorized f(t) over an array of times.
    t0, t1 : float
        The time window (time).
    lipschitz : float
        Lipschitz constant of f (length / time for a distance).
    n : int
        Samples per level of the search.
    tol : float
        Accuracy of the returned time (time).
    depth : int
        Recursion level (0 for a caller).

    Returns
    -------
    float or None
        The first time with f <= 0, None when there is none.
    """
    if t1 <= t0:
        return None
    ts = np.linspace(t0, t1, n + 1)
    if hasattr(f, "with_bounds"):
        v, bound = f.with_bounds(ts)
    else:
        v = f(ts)
        bound = 0.5 * (v[:-1] + v[1:]) - 0.5 * lipschitz * (ts[1] - ts[0])
    if v[0] <= 0:
        return float(t0)

    def scalar(t):
        return float(f(np.array([t]))[0])

    def root(a, b):  # f(a) > 0 >= f(b): bisect, keeping the end where f <= 0
        while b - a > tol:
            m = 0.5 * (a + b)
            if scalar(m) <= 0:
                b = m
            else:
                a = m
        return float(b)

    sus = np.flatnonzero(bound <= 0)
    if sus.size == 0:
        return None
    for run in np.split(sus, np.flatnonzero(np.diff(sus) > 1) + 1):
        a, b = ts[run[0]], ts[run[-1] + 1]
        neg = np.flatnonzero(v[run[0] + 1 : run[-1] + 2] <= 0)
        if neg.size:  # a sampled sign change: v > 0 at the sample before
            j = run[0] + 1 + neg[0]
            return root(ts[j - 1], ts[j])
        if b - a <= tol:
            continue
        if depth >= 2:
            res = minimize_scalar(scalar, bounds=(a, b), method="bounded",
                                  options={"xatol": max(tol, 1e-7 * (b - a))})
            if res.fun <= 0:
                return root(a, res.x)
            continue
        hit = first_crossing(f, a, b, lipschitz, 16, tol, depth + 1)
        if hit is not None:
            return hit
    return None


def _play_game(params, res: ReadingResult, index, phi, t0, xi_D, side, rng):
    r_s = params.r_T + params.rho_T
    r_D, t_A = res.r_D, res.t_A
    violations: list[str] = []
    # the decision at appearance: can the defender reach the engagement pose in time?
    engage = r_D is not None and res.capture is not None and res.capture.unique
    tau = None
    if engage:
        goal = (r_D * math.cos(phi), r_D * math.sin(phi), phi)
        tau = path_to_pose(xi_D, goal, params.R_D).length  # speed 1: length = time
        engage = tau <= t_A
    if engage:
        te = t0 + t_A
        lp = path_of_length(xi_D, goal, params.R_D, t_A)
        if not lp.success:
            violations.append(f"no defender path of length t_A* to the engagement pose: "
                              f"{lp.message}")
            engage = False
    if engage:
        d_piece = Piece(t0, 1.0, lp.path)
        a_piece = _radial_piece(params, phi, t0, r_s, r_D + params.rho_A)

        gap = Separation(d_piece, a_piece, params.rho_A + SENSE_TOL)
        t_sense = first_crossing(gap, t0, te - 1e-9, gap.lipschitz)
        if t_sense is not None:
            violations.append(f"defender sensed by the intruder at t={t_sense:.6f} "
                              f"before the engagement at t={te:.6f}")
        # full information: both to the capture point
        cap = res.capture
        pick = side if side != "random" else ("ccw" if rng.random() < 0.5 else "cw")
        x_loc = cap.point if pick == "ccw" else cap.mirror
        x_cap = _rot(x_loc, phi)
        xi_A_e = tuple(float(v) for v in a_piece.at(te))
        xi_D_e = tuple(float(v) for v in d_piece.at(te))
        eps = params.capture_radius
        pa = path_to_point(xi_A_e, x_cap, params.R_A)
        if eps == 0.0:
            pd = path_to_point(xi_D_e, x_cap, params.R_D)
        else:  # to where its shortest path enters the eps-disk about x_cap
            q = solve_to_disk(xi_D_e, x_cap, params.R_D, eps).hit
            pd = path_to_point(xi_D_e, (float(q[0]), float(q[1])), params.R_D)
        ta_piece = Piece(te, params.nu, pa)
        td_piece = Piece(te, 1.0, pd)
        t_cap = td_piece.t1
        pred = te + cap.capture_time
        if abs(ta_piece.t1 - td_piece.t1) > 1e-6:
            violations.append(f"arrival times differ: intruder {ta_piece.t1:.9f}, "
                              f"defender {td_piece.t1:.9f}")
        if abs(t_cap - pred) > 1e-6:
            violations.append(f"capture at t={t_cap:.9f}, predicted {pred:.9f}")
        end_a = ta_piece.at(ta_piece.t1)[:2]
        end_d = td_piece.at(td_piece.t1)[:2]
        if abs(np.linalg.norm(end_a - end_d) - eps) > MEET_TOL:
            violations.append(f"agents do not meet: distance {np.linalg.norm(end_a - end_d):.3e}"
                              + (f" (capture radius {eps:g})" if eps else ""))
        t_stop = min(ta_piece.t1, td_piece.t1)

        sep = Separation(td_piece, ta_piece, eps + 1e-7)
        t_meet = first_crossing(sep, te + 1e-6, t_stop - 1e-3, sep.lipschitz)
        if t_meet is not None:
            violations.append(f"agents meet early at t={t_meet:.6f}")

        outside = Separation(ta_piece, None, params.r_T)
        t_br = first_crossing(outside, te, ta_piece.t1, outside.lipschitz)
        if t_br is not None:
            violations.append(f"intruder breaches at t={t_br:.6f} before the capture")
        heading = _wrap(float(td_piece.at(t_cap)[2]))
        x_end = end_d if eps == 0.0 else end_a  # the capture point: the intruder's position
        rec = GameRecord(
            index=index, phi=phi, outcome="capture", t_appear=t0, t_engage=te, t_end=t_cap,
            x_engage=(goal[0], goal[1]), x_end=(float(x_end[0]), float(x_end[1])),
            defender_heading_end=heading, predicted_capture_time=pred,
            violations=tuple(violations), defender=(d_piece, td_piece),
            intruder=(a_piece, ta_piece),
        )
        return rec, (float(end_d[0]), float(end_d[1]), heading)
    # breach: the intruder goes straight in; the defender returns to the centre on time
    t_breach = t0 + params.rho_T / params.nu
    a_piece = _radial_piece(params, phi, t0, r_s, params.r_T)
    back = path_to_point(xi_D, (0.0, 0.0), params.R_D)
    need = params.rho_T / params.nu
    pieces = []
    if back.length > need + 1e-9:
        violations.append(f"defender reaches the centre at t={t0 + back.length:.6f}, after the "
                          f"breach at t={t_breach:.6f} (reset fails)")
        pieces.append(Piece(t0, 1.0, back))
        end_state = back.end
    else:
        # arrive exactly at the breach time: loiter first, then the shortest path in
        lp = path_of_length(xi_D, (0.0, 0.0, back.end[2]), params.R_D, need)
        p = lp.path if lp.success else back
        if not lp.success:
            violations.append(f"no return path of the exact length: {lp.message}")
        pieces.append(Piece(t0, 1.0, p))
        end_state = p.end
    d_piece = pieces[0]

    gap = Separation(d_piece, a_piece, params.rho_A + SENSE_TOL)
    t_sense = first_crossing(gap, t0, t_breach, gap.lipschitz)
    if t_sense is not None:
        violations.append(f"returning defender sensed by the intruder at t={t_sense:.6f}")
    x_b = (params.r_T * math.cos(phi), params.r_T * math.sin(phi))
    rec = GameRecord(
        index=index, phi=phi, outcome="breach", t_appear=t0, t_engage=None, t_end=t_breach,
        x_engage=None, x_end=x_b, defender_heading_end=float(end_state[2]),
        predicted_capture_time=None, violations=tuple(violations), defender=tuple(pieces),
        intruder=(a_piece,),
    )
    return rec, tuple(float(v) for v in end_state)


def simulate(
    arrivals: ArrayLike,
    params: GameParams | None = None,
    reading: str = HEAD_ON,
    capture_side: str = "ccw",
    seed: int | np.random.Generator | None = 0,
    result: ReadingResult | None = None,
) -> Simulation:
    """Play the sequence of games for the given arrival angles (rad).

    Parameters
    ----------
    arrivals : array_like of float
        Arrival angles phi of the intruders, in order.
    params : GameParams, optional
        Default: the paper's.
    reading : str
        Reading of r_D* ('pointwise' or 'head-on').
    capture_side : str
        'ccw' (the paper's choice in its example), 'cw', or 'random' (seeded by ``seed``).
    seed : int or numpy.random.Generator or None
        Randomness of ``capture_side='random'``.
    result : ReadingResult, optional
        A precomputed analysis for ``reading`` (saves recomputing it per call).

    Returns
    -------
    Simulation
        The games (global frame; times with the defender's speed 1).
    """
    params = GameParams.paper() if params is None else params
    phis = np.asarray(arrivals, dtype=float).ravel()
    if not np.all(np.isfinite(phis)):
        raise ValueError("arrivals must be finite numbers (radians)")
    if capture_side not in CAPTURE_SIDES:
        raise ValueError(f"capture_side must be one of {', '.join(CAPTURE_SIDES)}, "
                         f"got {capture_side!r}")
    res = result if result is not None else analyze(params, reading)[reading]
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    xi_D = (0.0, 0.0, 0.0)
    t = 0.0
    games = []
    for i, phi in enumerate(phis):
        phi = _wrap(float(phi))
        rec, xi_D = _play_game(params, res, i, phi, t, xi_D, capture_side, rng)
        games.append(rec)
        t = rec.t_end
    return Simulation(params, reading, res, tuple(games), capture_side)
