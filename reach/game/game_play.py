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
"""

from __future__ import annotations

import math

import numpy as np

from reach.dubins import DubinsPath, path_to_point, path_to_pose, solve_to_disk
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
    return Piece(t0, params.nu, DubinsPath(start, params.R_A, "S", (r0 - r1,)))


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
    engage = r_D is not None and res.capture is not None and res.capture.unique
    if engage:
        goal = (r_D * math.cos(phi), r_D * math.sin(phi), phi)
        tau = path_to_pose(xi_D, goal, params.R_D).length  # speed 1: length = time
        engage = tau <= t_A
    if engage:
        lp = path_of_length(xi_D, goal, params.R_D, t_A)
        if not lp.success:
            violations.append(f"no defender path of length t_A* to the engagement pose: "
                              f"{lp.message}")
            engage = False
    if engage:
        return _captured(params, res, index, phi, t0, goal, lp.path, side, rng, violations)
    return _breached(params, index, phi, t0, xi_D, violations)


def _captured(params, res, index, phi, t0, goal, path, side, rng, violations):
    """The engaged game: the defender on ``path`` (length t_A*) to the engagement pose
    ``goal``, then both agents to the capture point."""
    r_s = params.r_spawn
    r_D, t_A = res.r_D, res.t_A
    te = t0 + t_A
    d_piece = Piece(t0, 1.0, path)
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


