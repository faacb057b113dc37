"""The checks of :mod:`reach.game.assumptions` that read the capture point: reset, capture
inside the TSR, deadlock; and the defender's return time to the target centre they use.

Each check is defined in the docstring of :mod:`reach.game.assumptions` (``reset_<reading>``,
``capture_inside_tsr_<reading>``, ``deadlock_<reading>``), worst case over a capture point
that is not unique, moot in its note when p1* = 0. Frame: the head-on local frame of
:mod:`reach.game.engagement` (target at the origin); lengths in the paper's units, times
with the defender's speed 1.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from reach.dubins import wrap_angles
from reach.game.capture import LEVEL_TOL
from reach.game.checks import DEPENDS, Check, undefined_check
from reach.game.reading_result import ReadingResult
from reach.game.setting import vehicle_field
from reach.params import GameParams

__all__ = ["capture_inside_check", "deadlock_check", "reset_check", "return_time"]


def return_time(params: GameParams, xi_D) -> NDArray[np.float64]:
    """Free-heading time from ``xi_D`` (..., 3) to the target centre (time): Dubins, or the
    distance for a holonomic defender.

    Parameters
    ----------
    params : GameParams
        The game's parameters (the defender's turn rate omega_D; speed 1).
    xi_D : array_like, shape (..., 3)
        Defender states (x, y, heading): lengths, heading in radians from +x
        counter-clockwise; the target centre is the origin.

    Returns
    -------
    ndarray, shape (...)
        Shortest Dubins time to reach the origin with a free final heading (time).

    See Also
    --------
    reach.game.check_assumptions : The reset check built on it.

    Examples
    --------
    >>> from reach.game import return_time
    >>> from reach.params import GameParams
    >>> round(float(return_time(GameParams.paper(), (15.0, 0.0, 0.0))), 4)
    21.8134
    """
    t, _ = vehicle_field(1.0, params.omega_D)(np.asarray(xi_D, float), (0.0, 0.0))
    return t


def _moot(rr: ReadingResult) -> str:
    """The note's tail saying a check is moot for a reading with p1* = 0, else ''."""
    if rr.p1 == 0.0:
        return ("; moot for this reading: p1* = 0, so no intruder is ever captured and the "
                "defender never reaches the capture circle")
    return ""


def _capture_radii(rr: ReadingResult):
    """(min, max) radius of the capture point(s) and a note; None when undefined."""
    cap = rr.capture
    if cap is None:
        return None
    if cap.unique:
        return cap.capture_circle_radius, cap.capture_circle_radius, ""
    if cap.ranges:
        lo, hi = cap.ranges["capture_circle_radius"]
        return lo, hi, (f"capture point not unique ({cap.note}); r_cap over the minimizers in "
                        f"[{lo:.6g}, {hi:.6g}], worst case used")
    return None


def _capture_states(params: GameParams, rr: ReadingResult):
    """(radii, theta_caps) of the capture configuration(s) and a note; None when undefined.

    For a non-unique capture point: every capture candidate (a simultaneous-arrival boundary
    point of C outside the target and inside the TSR, as in :mod:`reach.game.capture`), a superset
    of the minimizers; without the boundary, the box of the minimizers' ranges.
    """
    cap = rr.capture
    if cap is None:
        return None
    if cap.unique:
        return np.array([cap.capture_circle_radius]), np.array([cap.theta_cap]), ""
    if not cap.ranges:
        return None
    b = rr.boundary
    if b is not None:
        pts = []
        for lp in b.loops:
            rad = np.hypot(lp.vertices[:, 0], lp.vertices[:, 1])
            ok = (lp.residual <= LEVEL_TOL) & (rad > params.r_T) & (rad < params.r_spawn)
            pts.append(lp.vertices[ok])
        pts = np.concatenate(pts) if pts else np.empty((0, 2))
        if len(pts):
            psi = b.region.times(pts)[3]
            theta = wrap_angles(np.arctan2(pts[:, 1], pts[:, 0]) - psi)
            return (np.hypot(pts[:, 0], pts[:, 1]), theta,
                    f"capture point not unique ({cap.note}); worst case over all {len(pts)} "
                    "capture candidates (simultaneous-arrival boundary points of C inside the "
                    "TSR), a superset of the minimizers: conservative")
    rlo, rhi = cap.ranges["capture_circle_radius"]
    tlo, thi = cap.ranges["theta_cap"]
    R, T = np.meshgrid(np.linspace(rlo, rhi, 61), np.linspace(tlo, thi, 61))
    return (R.ravel(), T.ravel(),
            f"capture point not unique ({cap.note}); worst case over the box of its radius range "
            f"[{rlo:.6g}, {rhi:.6g}] and theta_cap range [{tlo:.6g}, {thi:.6g}] (conservative)")


def reset_check(params: GameParams, rr: ReadingResult | None, slug: str, why: str) -> Check:
    """The check ``reset_<slug>`` (:mod:`reach.game.assumptions`).

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    rr : ReadingResult or None
        The reading (r_D*, its boundary and capture point); None when it was not computed.
    slug : str
        The reading's slug in the check's name (:func:`reach.game.readings.reading_slug`).
    why : str
        Why ``rr`` is None or undefined ('' when it is not).

    Returns
    -------
    Check
        The check; ``holds`` None, with the reason in the note, when it cannot be evaluated.
    """
    name = f"reset_{slug}"
    if rr is None or rr.capture is None:
        return undefined_check(name, "reset", why or "no capture point (r_D* undefined)")
    cc = _capture_states(params, rr)
    if cc is None:
        return undefined_check(name, "reset", f"no capture point: {rr.capture.note}")
    radii, thetas, extra = cc
    # local frame with x_cap on the +x axis: (r_cap, 0, -theta_cap); the time to the centre
    # depends only on |x_cap| and angle(x_cap) - psi_cap
    xi = np.stack([radii, np.zeros_like(radii), -thetas], axis=-1)
    times = return_time(params, xi)
    k = int(np.argmax(times))
    lhs = float(times[k])
    rhs = params.rho_T / params.nu
    note = ("free-heading Dubins time from the capture configuration "
            f"(r_cap = {radii[k]:.6g}, theta_cap = {thetas[k]:.6g}) to the target centre, "
            "against rho_T / nu, the intruder's time from the TSR boundary circle to the target "
            "circle (radius r_T)")
    if extra:
        note += f"; {extra}; return times in [{times.min():.6g}, {lhs:.6g}]"
    note += _moot(rr)
    return Check(name=name, holds=bool(lhs <= rhs), lhs=lhs, rhs=rhs, margin=rhs - lhs,
                 note=note, depends_on=DEPENDS["reset"])


def capture_inside_check(params: GameParams, rr: ReadingResult | None, slug: str,
                         why: str) -> Check:
    """The check ``capture_inside_tsr_<slug>`` (:mod:`reach.game.assumptions`).

    Parameters
    ----------
    params, rr, slug, why
        As :func:`reset_check`.

    Returns
    -------
    Check
        As :func:`reset_check`.
    """
    name = f"capture_inside_tsr_{slug}"
    if rr is None or rr.capture is None:
        return undefined_check(name, "inside", why or "no capture point (r_D* undefined)")
    cr = _capture_radii(rr)
    if cr is None:
        return undefined_check(name, "inside", f"no capture point: {rr.capture.note}")
    lo, hi, extra = cr
    rhs = params.r_spawn
    margin = min(rhs - hi, lo - params.r_T)
    note = f"r_T = {params.r_T:.6g} < r_cap < r_T + rho_T"
    if extra:
        note += "; " + extra
    lhs = hi if lo - params.r_T > rhs - hi else lo  # the end nearer its bound
    return Check(name=name, holds=bool(margin > 0), lhs=lhs, rhs=rhs, margin=margin,
                 note=note + _moot(rr), depends_on=DEPENDS["inside"])


def deadlock_check(params: GameParams, rr: ReadingResult | None, slug: str, why: str) -> Check:
    """The check ``deadlock_<slug>`` (:mod:`reach.game.assumptions`).

    Parameters
    ----------
    params, rr, slug, why
        As :func:`reset_check`.

    Returns
    -------
    Check
        As :func:`reset_check`.
    """
    name = f"deadlock_{slug}"
    if rr is None or rr.r_D is None:
        return undefined_check(name, "deadlock", why or "r_D* undefined")
    rh = params.r_max
    r_D = float(rr.r_D)
    cr = _capture_radii(rr) if rr.capture is not None else None
    if cr is None:
        return undefined_check(name, "deadlock", "no capture point, so the defender's radius when "
                          "the next intruder appears is not defined")
    _, r_cap, extra = cr
    lhs = max(r_D, r_cap)
    holds = r_D <= rh and r_cap < rh
    note = (f"defender radius when an intruder is on the TSR boundary circle: r_D* = {r_D:.6g} "
            f"(engaging an intruder at r_D* + rho_A = {r_D + params.rho_A:.6g} <= r_T + rho_T = "
            f"{params.r_spawn:.6g}) and r_cap = {r_cap:.6g} (at the next appearance; sensed "
            "iff r_cap >= rho_hat); rhs = rho_hat")
    if extra:
        note += "; " + extra
    if r_cap >= rh:
        note += _moot(rr)
    return Check(name=name, holds=bool(holds), lhs=lhs, rhs=rh, margin=rh - lhs, note=note,
                 depends_on=DEPENDS["deadlock"])
