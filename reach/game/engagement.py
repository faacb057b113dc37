"""The engagement radius r_D* under the paper's two readings, with the evidence for it.

Frame: the head-on local frame of :mod:`reach.game.setting` (target at the
origin, arrival angle 0); lengths in the paper's units, the defender's speed 1.

Two readings of r_D* (paper, eq. (optimization): the smallest r whose dominance region at the
head-on configuration misses the target disk):

- ``pointwise``: computed as defined, over the whole dominance region C with exact Dubins
  times, without assuming where C comes closest to the target;
- ``head-on``: only the straight head-on meeting point (where the two agents meet moving
  straight at each other) is kept out of the target, r_D* = r_T - rho_A / (1 + nu). The
  paper's printed numbers (r_D* = 8.33, t_A* = 23.33) correspond to this one.

The third reading, ``guaranteed``, is :mod:`reach.game.guaranteed_reading`; the names come
from :mod:`reach.game.readings`. :func:`engagement_radius` checks the name; the analysis,
which has checked it already, calls :func:`pointwise_radius` and :func:`head_on_radius`.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from reach.game.readings import HEAD_ON, POINTWISE, normalize_reading
from reach.game.setting import HeadOnEngagement, engagement_of
from reach.params import DUBINS, GameParams
from reach.sets.dominance import DominanceBoundary, ResolutionError
from reach.sets.target_clearance import first_free_radius

__all__ = ["EngagementRadius", "engagement_radius", "head_on_radius", "pointwise_radius",
           "radius_from_free_radii"]


@dataclass(frozen=True, kw_only=True)
class EngagementRadius:
    """r_D* under one reading, with the evidence for it.

    Attributes
    ----------
    reading : str
        ``pointwise`` or ``head-on``.
    r_D : float or None
        The engagement radius; None when no head-on engagement keeps C off the target.
    t_A : float or None
        The intruder's time from appearance to the engagement, (r_T + rho_T - rho_A - r_D)/nu.
    closest_point : tuple or None
        The point that touches the target circle at r_D* (local frame).
    feasible_set : tuple of (float, float)
        Radii r in [0, r_max] whose C misses the target (pointwise reading only; from the
        boundary vertices, so the ends other than r_D* are to the grid's accuracy).
    note : str
    """

    reading: str
    r_D: float | None
    t_A: float | None
    closest_point: tuple[float, float] | None
    feasible_set: tuple[tuple[float, float], ...] = ()
    note: str = ""

    def __repr__(self) -> str:
        r = "undefined" if self.r_D is None else f"{self.r_D:.6g}"
        return f"EngagementRadius(reading={self.reading!r}, r_D={r}, note={self.note!r})"


def engagement_radius(
    game: GameParams | HeadOnEngagement, reading: str = POINTWISE,
    boundary: DominanceBoundary | None = None,
) -> EngagementRadius:
    """r_D* under ``reading`` (see the module docstring).

    Parameters
    ----------
    game : GameParams or HeadOnEngagement
        The game's parameters, or an engagement whose time fields are used
        (:func:`reach.game.setting.engagement_of`).
    reading : str
        ``pointwise`` or ``head-on`` (:mod:`reach.game.readings`).
    boundary : DominanceBoundary, optional
        For the pointwise reading, the boundary of C at the head-on configuration with r = 0
        (local frame); computed when not given. Unused by the head-on reading.

    Returns
    -------
    EngagementRadius
        r_D* (length) and t_A* (time), None when undefined, with the evidence for it.

    Raises
    ------
    ValueError
        For ``guaranteed`` or a name that is not a reading.

    See Also
    --------
    reach.game.analyze : The whole analysis built on r_D*.
    reach.game.guaranteed_engagement_radius : Under the guaranteed reading.

    Examples
    --------
    >>> from reach.game import engagement_radius
    >>> from reach.params import GameParams
    >>> round(engagement_radius(GameParams.paper(), 'head-on').r_D, 4)
    8.3333
    >>> round(engagement_radius(GameParams.paper(), 'pointwise').r_D, 4)
    22.643
    """
    reading = normalize_reading(reading)
    if reading == HEAD_ON:
        return head_on_radius(engagement_of(game))
    if reading == POINTWISE:
        return pointwise_radius(engagement_of(game), boundary)
    raise ValueError(f"reading must be {POINTWISE!r} or {HEAD_ON!r} here, got {reading!r} "
                     "(the guaranteed reading is reach.game.guaranteed_engagement_radius)")


def head_on_radius(engagement: HeadOnEngagement) -> EngagementRadius:
    """r_D* under the ``head-on`` reading, from the straight head-on meeting point.

    Parameters
    ----------
    engagement : HeadOnEngagement
        The game's engagement at any radius (its fields are used at r = 0).

    Returns
    -------
    EngagementRadius
        Reading ``head-on``: r_D* = r_T - s with s the meeting point's distance ahead of the
        defender (rho_A / (1 + nu) for straight runs); None outside [0, r_max].

    Examples
    --------
    >>> from reach.game import head_on
    >>> from reach.game.engagement import head_on_radius
    >>> from reach.params import GameParams
    >>> round(head_on_radius(head_on(GameParams.paper())).r_D, 4)  # r_T - rho_A / (1 + nu)
    8.3333
    """
    # the straight head-on meeting point, from the Dubins times along the axis (both agents
    # go straight there); it lies rho_A / (1 + nu) ahead of the defender
    params = engagement.params
    reg = engagement.at(0.0).region("local")
    s = brentq(lambda x: reg.margin_at((x, 0.0)), 0.0, params.rho_A, xtol=1e-15, rtol=1e-15)
    r = params.r_T - s
    note = "keeps only the straight head-on meeting point out of the target"
    if not 0.0 <= r <= params.r_max:
        return EngagementRadius(reading=HEAD_ON, r_D=None, t_A=None, closest_point=None,
                                note=note + "; outside [0, r_max]")
    return EngagementRadius(reading=HEAD_ON, r_D=r, t_A=params.time_to_engagement(r),
                            closest_point=(params.r_T, 0.0), note=note)


def pointwise_radius(engagement: HeadOnEngagement,
                     boundary: DominanceBoundary | None = None) -> EngagementRadius:
    """r_D* under the ``pointwise`` reading: the first radius whose C misses the target.

    Parameters
    ----------
    engagement : HeadOnEngagement
        The game's engagement at any radius (its fields are used at r = 0).
    boundary : DominanceBoundary, optional
        The boundary of C at r = 0 (local frame); computed when not given.

    Returns
    -------
    EngagementRadius
        Reading ``pointwise``, with the touching point and the feasible radii.

    Examples
    --------
    >>> from reach.game import head_on
    >>> from reach.game.engagement import pointwise_radius
    >>> from reach.params import GameParams
    >>> round(pointwise_radius(head_on(GameParams.paper())).r_D, 2)  # over all of C
    22.64
    """
    params = engagement.params
    if boundary is None:
        boundary = engagement.at(0.0).region("local").boundary()
    reg = boundary.region
    rT, rmax = params.r_T, params.r_max
    h = boundary.spacing
    first = first_free_radius([lp.vertices for lp in boundary.loops], rT, h, reg.contains,
                              reg.margin_at, rmax, 3, 1e-12)
    models = {params.intruder_model, params.defender_model}
    note = "computed over all of C, exact " + (
        "Dubins times" if models == {DUBINS} else
        f"times (intruder {params.intruder_model}, defender {params.defender_model})")

    def touching(r0: float):
        if first.point is None:
            # no boundary vertex near the end of the blocked interval lies within r_T of the
            # axis (r_T below the grid spacing): bracket where the gap closes instead
            p, r = _touching_by_distance(boundary, rT, r0, h, rmax)
        else:
            p, r = first.point, first.radius
        if abs(r - r0) > 2 * h:
            raise RuntimeError(f"pointwise r_D*: refinement moved {r0} to {r}; boundary too "
                               "coarse")
        return p, r

    return radius_from_free_radii(
        POINTWISE, params, first.free, touching, note,
        note + "; no head-on engagement radius in [0, r_max] keeps C off the target")


def radius_from_free_radii(
    reading: str,
    params: GameParams,
    free: Sequence[tuple[float, float]],
    touching: Callable[[float], tuple[ArrayLike, float]],
    note: str,
    note_if_none: str,
) -> EngagementRadius:
    """A region reading's r_D* from the radii at which its region misses the target.

    Parameters
    ----------
    reading : str
        The reading's name (``pointwise``, ``guaranteed``).
    params : GameParams
        The game.
    free : sequence of (float, float)
        The intervals of head-on radii (length) at which the region (local frame, r = 0)
        moved to r misses the target, increasing; empty when none does.
    touching : callable
        ``touching(r0) -> (p, r)``: the refined first free radius r near the first
        interval's start r0 > 0 and the point p of the region (local frame at r = 0) that
        touches the target there.
    note, note_if_none : str
        The result's note when a radius is found, and when none is.

    Returns
    -------
    EngagementRadius
        r_D* = r (0 when the region misses the target at r = 0, None when no radius in
        [0, r_max] does); ``closest_point`` p moved to r; ``feasible_set`` ``free`` with
        its first start replaced by r.
    """
    if not free:
        return EngagementRadius(reading=reading, r_D=None, t_A=None, closest_point=None,
                                note=note_if_none)
    r0 = free[0][0]
    if r0 == 0.0:
        return EngagementRadius(reading=reading, r_D=0.0,
                                t_A=params.time_to_engagement(0.0), closest_point=None,
                                feasible_set=tuple(free), note=note)
    p, r = touching(r0)
    free = ((r, free[0][1]),) + tuple(free[1:])
    closest = (float(p[0] + r), float(p[1]))
    return EngagementRadius(reading=reading, r_D=float(r), t_A=float(params.time_to_engagement(r)),
                            closest_point=closest, feasible_set=free, note=note)


def _touching_by_distance(boundary, rT, r0, h, rmax):
    """(point of C_0, r) where the distance from (-r, 0) to C_0 rises through r_T near r0."""

    def gap(r):
        return boundary.closest_to((-r, 0.0)).distance - rT

    a, b = max(r0 - 2 * h, 0.0), min(r0 + 2 * h, rmax)
    if not gap(a) <= 0.0 < gap(b):
        raise ResolutionError(
            f"pointwise r_D*: cannot locate where C leaves the target near r = {r0:.6g} "
            f"(r_T = {rT:.3g} against a boundary grid spacing of {h:.3g})"
        )
    r = brentq(gap, a, b, xtol=1e-12, rtol=1e-14)
    q = boundary.closest_to((-r, 0.0)).point
    return np.asarray(q, float), r
