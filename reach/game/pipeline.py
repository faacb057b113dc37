"""The rest of the pipeline once a reading has fixed r_D*: capture point, guarding arcs, chain.

Frame: the head-on local frame at the engagement (:mod:`reach.game.setting`);
lengths in the paper's units, times with the defender's speed 1, angles in radians."""

from __future__ import annotations

import math

from reach.game.capture import capture_point
from reach.game.engagement import EngagementRadius
from reach.game.guarding import guarding_arc
from reach.game.markov import TwoStateChain
from reach.game.reading_result import ReadingResult
from reach.game.setting import HeadOnEngagement
from reach.params import HOLONOMIC
from reach.sets.dominance import DominanceBoundary
from reach.sets.holonomic import apollonius_circle

__all__ = ["apollonius_note", "reading_from_radius"]


def apollonius_note(engagement: HeadOnEngagement) -> str:
    """What C is when both agents are holonomic (point capture): the Apollonius disk of the
    engagement, its centre and radius in the head-on local frame
    (:func:`reach.sets.apollonius_circle`), and its far point on the axis, where the
    intruder is captured when that point is the capture point.

    Parameters
    ----------
    engagement : HeadOnEngagement
        The engagement at r (both agents holonomic, point capture).

    Returns
    -------
    str
        The note (lengths).
    """
    reg = engagement.region("local")
    disk = apollonius_circle(reg.xi_A[:2], reg.xi_D[:2], engagement.params.nu)
    cx, cy = (float(v) for v in disk.center)
    radius = float(disk.radius)
    return (f"both agents holonomic: C is the Apollonius disk, centre ({cx:.6f}, {cy:.6f}), "
            f"radius {radius:.6f} (local frame); its far point on the axis is at "
            f"{cx + radius:.6f}")


def reading_from_radius(
    engagement: HeadOnEngagement,
    reading: str,
    rad: EngagementRadius,
    boundary: DominanceBoundary,
    notes: list[str] | None = None,
) -> ReadingResult:
    """The rest of the pipeline once a reading has fixed r_D* (``rad``, defined): the
    capture point on ``boundary`` (C at the engagement, local frame), the guarding arcs,
    p1*, p2* and the chain.

    Parameters
    ----------
    engagement : HeadOnEngagement
        The engagement at the reading's r_D* (its radius ``rad.r_D``).
    reading : str
        The reading's name (:mod:`reach.game.readings`).
    rad : EngagementRadius
        The reading's r_D* and t_A* (defined, not None).
    boundary : DominanceBoundary
        C at the engagement radius r_D*, head-on local frame (lengths).
    notes : list of str, optional
        Notes gathered so far; the pipeline's own are appended.

    Returns
    -------
    ReadingResult
        The reading's full result; p2* and the chain are None when no capture point exists.

    See Also
    --------
    reach.game.analyze_reading : The whole pipeline, r_D* included.

    Examples
    --------
    >>> from reach.game import engagement_radius, head_on, reading_from_radius
    >>> from reach.params import GameParams
    >>> p = GameParams.paper()
    >>> rad = engagement_radius(p, 'head-on')
    >>> eng = head_on(p, rad.r_D)
    >>> C = eng.region('local').boundary()  # C at the engagement
    >>> round(reading_from_radius(eng, 'head-on', rad, C).p2, 3)
    0.499
    """
    notes = list(notes or [])
    params = engagement.params
    r_D, t_A = rad.r_D, rad.t_A
    if engagement.r != r_D:
        raise ValueError(f"engagement is at r = {engagement.r}, the reading's r_D* is {r_D}")
    cap = capture_point(engagement, boundary=boundary)
    arc0 = guarding_arc((0.0, 0.0, 0.0), r_D, t_A, params.omega_D)
    p1 = arc0.fraction
    arc_cap = None
    p2 = None
    if cap.unique:
        # the defender at capture: at x_cap (turned onto +x) for point capture, else on the
        # eps-circle about it (CapturePoint.defender)
        xi_cap = ((cap.capture_circle_radius, 0.0, -cap.theta_cap) if cap.defender is None
                  else cap.defender)
        arc_cap = guarding_arc(xi_cap, r_D, t_A, params.omega_D)
        p2 = arc_cap.fraction
    elif cap.guarding_measure is not None:
        p2 = cap.guarding_measure / (2 * math.pi)
        notes.append("p2* is the minimum |theta_G|, attained along a stretch of the boundary "
                     "(the capture point is not unique)")
    else:
        notes.append(f"no capture point: {cap.note}")
    holonomic = params.intruder_model == params.defender_model == HOLONOMIC
    if holonomic and engagement.capture_radius == 0.0:
        notes.append(apollonius_note(engagement))
    chain = None
    if p2 is not None:
        chain = TwoStateChain(p1, p2)
    elif p1 == 0.0:
        chain = TwoStateChain(0.0, 0.0)
        notes.append("p1* = 0: the chain never leaves S1, so p2* does not matter")
    return ReadingResult(reading=reading, radius=rad, engagement=engagement,
                         boundary=boundary, capture=cap,
                         arc_centre=arc0, arc_capture=arc_cap, p1=p1, p2=p2, chain=chain,
                         notes=tuple(notes))
