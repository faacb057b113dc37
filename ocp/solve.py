"""Multi-start minimum-time solves to a point (free final heading), to a pose, or into a disk.

Frame: global; physical units (lengths, time units, rad). Each solve scales to the
nondimensional NLP of :mod:`ocp.transcription` (lengths / R, time * omega, start at the
origin), runs every seed, and keeps the shortest converged solution.

A seed is the path of one Dubins word (:mod:`ocp.words`), every word, optimal or not, plus a
generic straight-line guess. A word seed is solved in two stages on the same NLP:

1. ``word``: the control of each phase fixed to the word's letter (L: +omega, R: -omega,
   S: 0); the durations and states then solve a square system (one duration per phase, as
   many terminal equations), which Newton solves from the sampled path
   (:meth:`ocp.transcription.Transcription.project_word`), giving the word's discrete
   geometry with the switches exactly on phase boundaries, and the multipliers there.
   Where Newton fails, IPOPT solves this fixed-control problem instead.
2. ``free``: warm-started from stage 1, every interval's control is released to
   [-omega, omega]. The NLP is then the full minimum-time problem (any piecewise-constant
   control) and IPOPT either certifies the word's path as a local minimum or descends to a
   better one.

The generic seed runs stage 2 only, from the straight line to the target.

A disk (:func:`solve_to_disk`: within eps of a point, heading free; the terminal
inequality of :mod:`ocp.transcription`) is seeded by every point word's path to its centre
and to the closed form's arrival point, each cut at its first entry into the disk
(:func:`ocp.words.disk_seeds`), and solved by stage 2 alone, from the cut path sampled
(cold, the control free). There is no square system for a Newton stage 1, and IPOPT on the
fixed word can leave a zero-length segment's bound and converge to a collocation artifact
(a looping arc the exact replay rejects), losing the seed; solved cold with the control
free, the same path converges.

The seed guesses are in :mod:`ocp.seed_guess`, the exact replay of the control in
:mod:`ocp.replay`.
"""

from __future__ import annotations

import math
import time as _time
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from reach.dubins.angles import wrap_angles
from reach.params import check_positive_finite

from .mesh import Mesh
from .replay import endpoint_miss, replay_control, to_global
from .result import OCPResult, SeedAttempt
from .seed_guess import generic_guess, seed_guess
from .transcription import Transcription, get_transcription
from .words import Seed, disk_seeds, point_seeds, pose_seeds

__all__ = ["DEFAULT_MESH", "ENDPOINT_TOL", "default_time_bound", "solve_to_disk",
           "solve_to_point", "solve_to_pose"]

DEFAULT_MESH = Mesh(intervals=4, degree=4)
"""Collocation mesh of each phase of the minimum-time NLP (4 intervals, degree 4)."""
ENDPOINT_TOL = 1e-7
"""Largest accepted endpoint miss of the exactly replayed control, in turning radii."""

_TIE_RTOL = 1e-9
"""A later seed replaces the best only if shorter by more than this (relative): ties within
collocation noise keep the earlier seed, so word seeds win over the generic guess and the
reported trajectory has its switches on phase boundaries."""


def default_time_bound(distance: float, speed: float, turn_rate: float) -> float:
    """Upper bound on the minimum time to any point or pose at ``distance`` (time units).

    The LSL path always exists and is at most 2*pi*R + (distance + 2R) + 2*pi*R long, so
    ``(distance + (4*pi + 2) R) / speed``, plus 1 % and 1e-3 / omega of margin, bounds the
    minimum time to a pose and a fortiori to a point.

    Parameters
    ----------
    distance : float
        Distance from the start to the target (length), >= 0.
    speed : float
        Forward speed (length / time), > 0.
    turn_rate : float
        Turn-rate bound omega (rad / time), > 0.

    Returns
    -------
    float
        The bound (time units).

    See Also
    --------
    ocp.solve_to_point : The solves it bounds.

    Examples
    --------
    >>> from ocp import default_time_bound
    >>> default_time_bound(5.0, 1.0, 0.5) > 5.0
    True
    """
    R = speed / turn_rate
    return 1.01 * (distance + (4.0 * math.pi + 2.0) * R) / speed + 1e-3 / turn_rate


def _check_inputs(start, target, width, speed, turn_rate):
    s = np.asarray(start, float)
    g = np.asarray(target, float)
    if s.shape != (3,):
        raise ValueError(f"start must have shape (3,), got {s.shape}")
    if g.shape != (width,):
        raise ValueError(f"target must have shape ({width},), got {g.shape}")
    if not (np.all(np.isfinite(s)) and np.all(np.isfinite(g))):
        raise ValueError("start and target must be finite")
    check_positive_finite("speed", speed)
    check_positive_finite("turn_rate", turn_rate)
    return s, g


def _run(tr: Transcription, solver, x0, par, ubound, lam=None):
    if ubound is None:
        args = dict(x0=x0, p=par, **tr.default_bounds)
    else:  # controls fixed to ``ubound``
        lbx, ubx = tr.lbx.copy(), tr.ubx.copy()
        idx = tr.u_index()
        lbx[idx] = ubound
        ubx[idx] = ubound
        args = dict(x0=x0, p=par, lbx=lbx, ubx=ubx, lbg=tr.lbg, ubg=tr.ubg)
    if lam is not None:
        args["lam_x0"], args["lam_g0"] = lam
    out = solver(**args)
    st = solver.stats()
    return out, str(st["return_status"]), int(st["iter_count"])


def _multistart(kind, start, target, speed, turn_rate, mesh, seeds, t_max) -> OCPResult:
    wall0 = _time.perf_counter()
    width = 2 if kind == "point" else 3
    s0, g = _check_inputs(start, target, width, speed, turn_rate)
    mesh = DEFAULT_MESH if mesh is None else mesh
    tr = get_transcription(kind, mesh)
    R = speed / turn_rate
    psi0 = float(s0[2])
    # a disk's radius is a length like the position: scaled to radii too
    tgt_local = np.r_[(g[:2] - s0[:2]) / R, g[2:] / R if kind == "disk" else g[2:]]
    dist = math.hypot(tgt_local[0], tgt_local[1])
    t_lo = max(dist - tgt_local[2], 0.0) if kind == "disk" else dist  # a straight line
    t_hi = default_time_bound(dist * R, speed, turn_rate) if t_max is None else float(t_max)
    par = np.r_[psi0, tgt_local, t_lo, t_hi * turn_rate]

    if kind == "disk":
        all_seeds = disk_seeds(s0, g[:2], float(g[2]), R)
    else:
        all_seeds = (point_seeds if kind == "point" else pose_seeds)(s0, g, R)
    if seeds is None:
        chosen: list[Seed | None] = [*all_seeds, None]
    else:
        chosen = [sd for sd in all_seeds if sd.label in seeds or sd.path.word in seeds]
        if "generic" in seeds:
            chosen.append(None)

    attempts: list[SeedAttempt] = []
    best = None
    for sd in chosen:
        t0 = _time.perf_counter()
        label = "generic" if sd is None else sd.label
        iters = 0
        out = None
        if sd is not None:
            dur, ctl, sts = seed_guess(tr, sd, s0, R)
            x0 = tr.pack(dur, ctl, sts)
            projected = tr.project_word(x0, par, ctl)
            status = "Solve_Succeeded"
            if projected is None and kind != "disk":  # Newton failed: IPOPT, fixed word
                out1, status, it = _run(tr, tr.cold, x0, par, ctl)
                iters += it
                if status == "Solve_Succeeded":
                    projected = (np.asarray(out1["x"]).ravel(),
                                 np.asarray(out1["lam_x"]).ravel(),
                                 np.asarray(out1["lam_g"]).ravel())
            if projected is not None:
                out, status, it = _run(tr, tr.warm, projected[0], par, None, projected[1:])
            else:
                out, status, it = _run(tr, tr.cold, x0, par, None)
            iters += it
        else:
            dur, ctl, sts = generic_guess(tr, psi0, tgt_local)
            out, status, iters = _run(tr, tr.cold, tr.pack(dur, ctl, sts), par, None)
        ok = status == "Solve_Succeeded"
        T = math.nan
        if ok:
            w = np.asarray(out["x"]).ravel()
            dur, ctl, sts = tr.unpack(w, psi0)
            miss = endpoint_miss(kind, replay_control(tr, dur, ctl, psi0), tgt_local)
            ok = miss <= ENDPOINT_TOL * max(1.0, dist)
            if not ok:
                status = "endpoint_miss"
            else:
                dur = np.maximum(dur, 0.0)  # IPOPT may relax the bound T_p >= 0 by ~1e-8
                T = float(np.sum(dur)) / turn_rate
                if best is None or T < best[0] * (1.0 - _TIE_RTOL):
                    best = (T, label, iters, dur, ctl, sts, miss)
        attempts.append(SeedAttempt(label=label, success=ok, status=status, time=T,
                                    iterations=iters, wall_time=_time.perf_counter() - t0))

    base = dict(kind=kind, start=tuple(float(v) for v in s0), target=tuple(float(v) for v in g),
                speed=float(speed), turn_rate=float(turn_rate), mesh=mesh,
                attempts=tuple(attempts))
    if best is None:
        why = "; ".join(f"{a.label}: {a.status}" for a in attempts) or "no seed"
        empty = np.empty(0)
        return OCPResult(**base, success=False, status="no_seed_converged",
                         message=f"no seed converged ({why})", time=math.nan,
                         final_heading=math.nan, t=empty, states=np.empty((0, 3)),
                         control_t=empty, controls=empty, phase_durations=empty,
                         iterations=sum(a.iterations for a in attempts),
                         wall_time=_time.perf_counter() - wall0, seed="",
                         endpoint_error=math.nan)
    T, label, iters, dur, ctl, sts, miss = best
    t, states, ct = to_global(tr, dur, sts, s0, R, turn_rate)
    n_ok = sum(a.success for a in attempts)
    return OCPResult(
        **base, success=True, status="ok",
        message=f"best of {n_ok} converged seed(s) out of {len(attempts)}",
        time=T, final_heading=float(wrap_angles(sts[-1, -1, 2])),
        t=t, states=states, control_t=ct, controls=ctl.ravel() * turn_rate,
        phase_durations=dur / turn_rate, iterations=iters,
        wall_time=_time.perf_counter() - wall0, seed=label, endpoint_error=miss * R,
    )


def solve_to_point(
    start: ArrayLike,
    point: ArrayLike,
    speed: float,
    turn_rate: float,
    *,
    mesh: Mesh | None = None,
    seeds: Sequence[str] | None = None,
    t_max: float | None = None,
) -> OCPResult:
    """Minimum time from ``start`` to ``point`` with the final heading free.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    point : array_like, shape (2,)
        Target point, global frame.
    speed : float
        Forward speed (length / time), > 0.
    turn_rate : float
        Turn-rate bound omega (rad / time), > 0.
    mesh : Mesh, optional
        Collocation mesh (default :data:`DEFAULT_MESH`).
    seeds : sequence of str, optional
        Restrict the multi-start to these seed labels or words (``"LS"``, ``"LR+"``,
        ``"LR"``, ``"generic"``, ...). Default: every feasible word and the generic guess.
    t_max : float, optional
        Upper bound on the time (time units); default :func:`default_time_bound`.

    Returns
    -------
    OCPResult
        The best converged seed; ``success`` False (time NaN) if none converged.

    See Also
    --------
    reach.dubins.time_to_point : The closed form it checks.
    ocp.solve_to_pose : The final heading fixed.
    ocp.OCPTimeField : As a time field.

    Examples
    --------
    >>> from ocp import solve_to_point
    >>> from reach.dubins import time_to_point
    >>> r = solve_to_point((0.0, 0.0, 0.0), (3.0, 4.0), 1.0, 0.5)
    >>> r.success, round(r.time, 5)
    (True, 5.35201)
    >>> round(float(time_to_point((0.0, 0.0, 0.0), (3.0, 4.0), 1.0, 0.5)[0]), 5)  # closed form
    5.35201
    """
    return _multistart("point", start, point, speed, turn_rate, mesh, seeds, t_max)


def solve_to_disk(
    start: ArrayLike,
    point: ArrayLike,
    eps: float,
    speed: float,
    turn_rate: float,
    *,
    mesh: Mesh | None = None,
    seeds: Sequence[str] | None = None,
    t_max: float | None = None,
) -> OCPResult:
    """Minimum time from ``start`` until within ``eps`` of ``point`` (final heading free).

    The terminal constraint is |x(T) - point|^2 <= eps^2; the seeds are every point word's
    path to the centre and to the closed form's arrival point, cut at their first entry
    into the disk (:func:`ocp.words.disk_seeds`), and the generic straight line.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame, outside the closed disk.
    point : array_like, shape (2,)
        Disk centre, global frame.
    eps : float
        Capture radius (length), > 0 and less than the start's distance to ``point``.
    speed, turn_rate : float
        Forward speed (length / time) and turn-rate bound (rad / time), > 0.
    mesh, seeds, t_max
        As :func:`solve_to_point` (seed labels ``"LS"``, ``"LR+@hit"``, ..., ``"generic"``).

    Returns
    -------
    OCPResult
        ``kind`` "disk", ``target`` (x, y, eps); ``endpoint_error`` how far (length) the
        exactly replayed path ends outside the disk. The best converged seed; ``success``
        False (time NaN) if none converged.

    Raises
    ------
    ValueError
        For a start, point, speed or turn rate as :func:`solve_to_point`, or an eps not in
        (0, distance from the start to ``point``).

    See Also
    --------
    reach.dubins.solve_to_disk : The closed form it checks.

    Examples
    --------
    >>> from ocp import solve_to_disk
    >>> r = solve_to_disk((0.0, 0.0, 0.0), (5.0, 0.0), 0.5, 1.0, 0.5)
    >>> r.success, round(r.time, 4)
    (True, 4.5)
    """
    p = np.asarray(point, float)
    if p.shape != (2,):
        raise ValueError(f"point must have shape (2,), got {p.shape}")
    e = float(eps)
    s = np.asarray(start, float)
    d = math.hypot(*(p - s[:2])) if s.shape == (3,) else math.nan
    if not (math.isfinite(e) and 0.0 < e < d):
        raise ValueError(f"eps must be > 0 and less than the start's distance to the point "
                         f"({d}), got {eps}")
    return _multistart("disk", start, np.r_[p, e], speed, turn_rate, mesh, seeds, t_max)


def solve_to_pose(
    start: ArrayLike,
    goal: ArrayLike,
    speed: float,
    turn_rate: float,
    *,
    mesh: Mesh | None = None,
    seeds: Sequence[str] | None = None,
    t_max: float | None = None,
) -> OCPResult:
    """Minimum time from ``start`` to the pose ``goal`` (x, y, heading), global frame.

    The final heading is met modulo 2*pi. The word seeds are LSL, LSR, RSL, RSR and both
    roots of RLR and LRL.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    goal : array_like, shape (3,)
        Target pose (x, y, heading), global frame.
    speed, turn_rate : float
        Forward speed (length / time) and turn-rate bound (rad / time), > 0.
    mesh, seeds, t_max
        As :func:`solve_to_point` (seed labels ``"LSL"``, ``"RLR+"``, ..., ``"generic"``).

    Returns
    -------
    OCPResult
        The best converged seed; ``success`` False (time NaN) if none converged.

    See Also
    --------
    reach.dubins.time_to_pose : The closed form it checks.
    ocp.solve_to_point : The final heading free.

    Examples
    --------
    >>> from ocp import solve_to_pose
    >>> r = solve_to_pose((0.0, 0.0, 0.0), (3.0, 4.0, 0.0), 1.0, 0.5)
    >>> r.success, round(r.time, 4)
    (True, 17.5664)
    """
    return _multistart("pose", start, goal, speed, turn_rate, mesh, seeds, t_max)

