"""One game of the sequence (the paper's Algorithm 1): engagement and capture, or breach.

Every motion is an exact Dubins path (segments integrated in closed form); events are found
by root finding on the distance functions (:func:`reach.dubins.events.first_crossing`), never
by a fixed time step. Frame: global, target at the origin; the defender's speed is 1, so its
path length equals its travel time.

For an intruder appearing at angle phi at time t0:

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

A holonomic agent (omega = inf) moves on straight segments at its speed, its heading free
(:func:`reach.dubins.straight_path`): a holonomic defender engages when the distance to the
engagement point is at most t_A* (its time field's closed form, the guarding arc's test),
goes straight there and waits; after a breach it goes straight to the centre and waits.
When the capture point is one of a plateau of minimizers (``CapturePoint.unique`` False,
e.g. a holonomic intruder against a Dubins defender) the intruder plays the first of the
exactly evaluated minimizers, on the counter-clockwise side: each leaves the same
|theta_G| (to ``reach.game.capture.FLAT_TOL``), the p2* the chain uses.
"""

from __future__ import annotations

import math

import numpy as np

from reach.dubins import (
    DubinsPath,
    HolonomicTimeField,
    path_to_point,
    path_to_pose,
    solve_to_disk,
    straight_path,
)
from reach.dubins.angles import wrap_to_pi
from reach.dubins.events import first_crossing
from reach.dubins.given_length import path_of_length
from reach.dubins.motion import Piece, Separation
from reach.game.reading_result import ReadingResult
from reach.game.simulation_records import GameRecord
from reach.params import GameParams

__all__ = ["MEET_TOL", "SENSE_TOL", "play_game"]

SENSE_TOL = 1e-9  #: Distance slack in the sensing check (length).
MEET_TOL = 1e-6  #: The two agents coincide at capture to this (length).

State = tuple[float, float, float]


def _rot(p, phi):
    c, s = math.cos(phi), math.sin(phi)
    return (c * p[0] - s * p[1], s * p[0] + c * p[1])


def _radial_piece(params: GameParams, phi: float, t0: float, r0: float, r1: float) -> Piece:
    start = (r0 * math.cos(phi), r0 * math.sin(phi), wrap_to_pi(phi + math.pi))
    radius = params.R_A if params.R_A > 0.0 else math.inf  # holonomic: no turn at all
    return Piece(t0, params.nu, DubinsPath(start, radius, "S", (r0 - r1,)))


def _to_point(start: State, point, radius: float) -> DubinsPath:
    """The free-heading shortest path of a vehicle of turning radius ``radius`` (length; 0:
    holonomic, a straight segment) from ``start`` to ``point``, global frame."""
    if radius == 0.0:
        return straight_path(start, point)
    return path_to_point(start, point, radius)


def _played_capture(res: ReadingResult) -> tuple[tuple[float, float], float] | None:
    """The capture point the intruder plays (local frame, y >= 0) and the defender's time
    to it from the engagement (time), or None when there is none (module docstring)."""
    cap = res.capture
    if cap is None:
        return None
    if cap.unique:
        return cap.point, float(cap.capture_time)
    if not cap.minimizers or res.engagement is None:
        return None
    x, y = cap.minimizers[0]
    point = (float(x), abs(float(y)))
    t_D = res.engagement.region("local").times(np.array([point]))[1]
    return point, float(t_D[0])


def play_game(params: GameParams, res: ReadingResult, index: int, phi: float, t0: float,
              xi_D: State, side: str, rng: np.random.Generator) -> tuple[GameRecord, State]:
    """Play one game: the defender's decision at the intruder's appearance, then the
    engagement and capture, or the breach and the defender's return to the centre.

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    res : ReadingResult
        The analysis under the reading played (r_D*, t_A*, the capture point).
    index : int
        The game's position in the sequence.
    phi : float
        The intruder's arrival angle (rad, in [-pi, pi]).
    t0 : float
        When the intruder appears (time, absolute).
    xi_D : tuple of float
        The defender's configuration at t0 (global frame).
    side : str
        ``ccw``, ``cw`` or ``random``: which mirror capture point the intruder takes.
    rng : numpy.random.Generator
        Randomness of ``side="random"``.

    Returns
    -------
    tuple
        The game's :class:`GameRecord` and the defender's configuration when it ends.
    """
    r_D, t_A = res.r_D, res.t_A
    violations: list[str] = []
    # the decision at appearance: can the defender reach the engagement pose in time?
    played = _played_capture(res) if r_D is not None else None
    engage = played is not None
    if engage:
        goal = (r_D * math.cos(phi), r_D * math.sin(phi), phi)
        if params.R_D == 0.0:  # holonomic: straight to the point (time = distance), waits
            path = straight_path(xi_D, goal[:2])
            engage = path.length <= t_A
        else:
            tau = path_to_pose(xi_D, goal, params.R_D).length  # speed 1: length = time
            engage = tau <= t_A
    if engage and params.R_D > 0.0:
        lp = path_of_length(xi_D, goal, params.R_D, t_A)
        path = lp.path
        if not lp.success:
            violations.append(f"no defender path of length t_A* to the engagement pose: "
                              f"{lp.message}")
            engage = False
    if engage:
        return _captured(params, res, played, index, phi, t0, goal, path, side, rng, violations)
    return _breached(params, index, phi, t0, xi_D, violations)


def _captured(params, res, played, index, phi, t0, goal, path, side, rng, violations):
    """The engaged game: the defender on ``path`` (length t_A*; a holonomic one's straight
    segment, at most t_A*, then it waits) to the engagement pose ``goal``, then both agents
    to the capture point ``played`` (:func:`_played_capture`)."""
    r_s = params.r_spawn
    r_D, t_A = res.r_D, res.t_A
    te = t0 + t_A
    d_piece = Piece(t0, 1.0, path)
    a_piece = _radial_piece(params, phi, t0, r_s, r_D + params.rho_A)

    gap = Separation(d_piece, a_piece, params.rho_A + SENSE_TOL)
    # up to where the distance, closing at nu at least (the intruder's own speed: a waiting
    # defender does not close it), comes within the slack of rho_A by itself
    t_sense = first_crossing(gap, t0, te - 2.0 * SENSE_TOL / params.nu, gap.lipschitz)
    if t_sense is not None:
        violations.append(f"defender sensed by the intruder at t={t_sense:.6f} "
                          f"before the engagement at t={te:.6f}")
    # full information: both to the capture point
    point, capture_time = played
    pick = side if side != "random" else ("ccw" if rng.random() < 0.5 else "cw")
    x_loc = point if pick == "ccw" else (point[0], -point[1])
    x_cap = _rot(x_loc, phi)
    xi_A_e = tuple(float(v) for v in a_piece.at(te))
    xi_D_e = tuple(float(v) for v in d_piece.at(te))
    eps = params.capture_radius
    pa = _to_point(xi_A_e, x_cap, params.R_A)
    if eps == 0.0:
        pd = _to_point(xi_D_e, x_cap, params.R_D)
    else:  # to where its shortest path enters the eps-disk about x_cap
        if params.R_D == 0.0:
            q = HolonomicTimeField(1.0, eps).arrival_states(xi_D_e, x_cap)
        else:
            q = solve_to_disk(xi_D_e, x_cap, params.R_D, eps).hit
        pd = _to_point(xi_D_e, (float(q[0]), float(q[1])), params.R_D)
    ta_piece = Piece(te, params.nu, pa)
    td_piece = Piece(te, 1.0, pd)
    t_cap = td_piece.t1
    pred = te + capture_time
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
    heading = wrap_to_pi(float(td_piece.at(t_cap)[2]))
    x_end = end_d if eps == 0.0 else end_a  # the capture point: the intruder's position
    rec = GameRecord(
        index=index, phi=phi, outcome="capture", t_appear=t0, t_engage=te, t_end=t_cap,
        x_engage=(goal[0], goal[1]), x_end=(float(x_end[0]), float(x_end[1])),
        defender_heading_end=heading, predicted_capture_time=pred,
        violations=tuple(violations), defender=(d_piece, td_piece),
        intruder=(a_piece, ta_piece),
    )
    return rec, (float(end_d[0]), float(end_d[1]), heading)


def _breached(params, index, phi, t0, xi_D, violations):
    """The game the defender does not engage: the intruder breaches, the defender returns
    to the centre, arriving when the intruder breaches."""
    r_s = params.r_spawn
    t_breach = t0 + params.rho_T / params.nu
    a_piece = _radial_piece(params, phi, t0, r_s, params.r_T)
    back = _to_point(xi_D, (0.0, 0.0), params.R_D)
    need = params.rho_T / params.nu
    pieces = []
    if back.length > need + 1e-9 or params.R_D == 0.0:  # (holonomic: it waits there)
        if back.length > need + 1e-9:
            violations.append(f"defender reaches the centre at t={t0 + back.length:.6f}, "
                              f"after the breach at t={t_breach:.6f} (reset fails)")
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


