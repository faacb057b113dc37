"""The engagement radius r_D* under the paper's two readings, with the evidence for it.

Frame: the head-on local frame of :mod:`reach.sets.head_on_configuration` (target at the
origin, arrival angle 0); lengths in the paper's units, the defender's speed 1.

Two readings of r_D* (paper, eq. (optimization): the smallest r whose dominance region at the
head-on configuration misses the target disk):

- ``pointwise``: computed as defined, over the whole dominance region C with exact Dubins
  times, without assuming where C comes closest to the target;
- ``head-on``: only the straight head-on meeting point (where the two agents meet moving
  straight at each other) is kept out of the target, r_D* = r_T - rho_A / (1 + nu). The
  paper's printed numbers (r_D* = 8.33, t_A* = 23.33) correspond to this one.

The third reading, ``guaranteed``, is :mod:`reach.game.guaranteed_reading`; the names come
from :mod:`reach.game.readings`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from reach.game.readings import HEAD_ON, POINTWISE, normalize_reading
from reach.params import GameParams
from reach.sets.dominance import DominanceBoundary, ResolutionError, refine_along_boundary
from reach.sets.head_on_configuration import head_on, r_max, time_to_engagement
from reach.sets.target_clearance import free_radii, touching_candidates

__all__ = ["EngagementRadius", "engagement_radius"]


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
    params: GameParams, reading: str = POINTWISE, boundary: DominanceBoundary | None = None
) -> EngagementRadius:
    """r_D* under ``reading`` (see the module docstring).

    Parameters
    ----------
    params : GameParams
        The game's parameters.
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
        return _head_on_radius(params)
    if reading == POINTWISE:
        return _pointwise_radius(params, boundary)
    raise ValueError(f"reading must be {POINTWISE!r} or {HEAD_ON!r} here, got {reading!r} "
                     "(the guaranteed reading is reach.game.guaranteed_engagement_radius)")


def _head_on_radius(params: GameParams) -> EngagementRadius:
    # the straight head-on meeting point, from the Dubins times along the axis (both agents
    # go straight there); it lies rho_A / (1 + nu) ahead of the defender
    reg = head_on(params, 0.0).region("local")
    s = brentq(lambda x: reg.margin_at((x, 0.0)), 0.0, params.rho_A, xtol=1e-15, rtol=1e-15)
    r = params.r_T - s
    note = "keeps only the straight head-on meeting point out of the target"
    if not 0.0 <= r <= r_max(params):
        return EngagementRadius(reading=HEAD_ON, r_D=None, t_A=None, closest_point=None,
                                note=note + "; outside [0, r_max]")
    return EngagementRadius(reading=HEAD_ON, r_D=r, t_A=time_to_engagement(params, r),
                            closest_point=(params.r_T, 0.0), note=note)


def _pointwise_radius(params: GameParams, boundary: DominanceBoundary | None) -> EngagementRadius:
    if boundary is None:
        boundary = head_on(params, 0.0).region("local").boundary()
    reg = boundary.region
    rT, rmax = params.r_T, r_max(params)
    h = boundary.spacing
    free = free_radii((lp.vertices for lp in boundary.loops), rT, h, reg.contains, rmax)
    note = "computed over all of C, exact Dubins times"
    if not free:
        return EngagementRadius(
            reading=POINTWISE, r_D=None, t_A=None, closest_point=None,
            note=note + "; no head-on engagement radius in [0, r_max] keeps C off the target",
        )
    r0 = free[0][0]
    if r0 == 0.0:
        return EngagementRadius(reading=POINTWISE, r_D=0.0,
                                t_A=time_to_engagement(params, 0.0), closest_point=None,
                                feasible_set=tuple(free), note=note)

    def neg_upper(p):
        return -(-p[0] + math.sqrt(max(rT**2 - p[1] ** 2, 0.0)))

    # refine: r_D* is the largest -y1 + sqrt(r_T^2 - y2^2) over the boundary piece that
    # ends the blocked interval; maximize it along the boundary from the best vertices
    best = None
    for lp in boundary.loops:
        y = lp.vertices
        for k in touching_candidates(y, rT, r0, h, 3):
            p, v = refine_along_boundary(reg.margin_at, y, int(k), neg_upper, h, 1e-12)
            if best is None or v < best[1]:
                best = (p, v)
    if best is None:
        # no boundary vertex near the end of the blocked interval lies within r_T of the
        # axis (r_T below the grid spacing): bracket where the gap closes instead
        best = _touching_by_distance(boundary, rT, r0, h, rmax)
    p, v = best
    r = -v
    if abs(r - r0) > 2 * h:
        raise RuntimeError(f"pointwise r_D*: refinement moved {r0} to {r}; boundary too coarse")
    free = ((r, free[0][1]),) + tuple(free[1:])
    closest = (float(p[0] + r), float(p[1]))
    return EngagementRadius(reading=POINTWISE, r_D=r, t_A=time_to_engagement(params, r),
                            closest_point=closest, feasible_set=free, note=note)


def _touching_by_distance(boundary, rT, r0, h, rmax):
    """(point of C_0, -r) where the distance from (-r, 0) to C_0 rises through r_T near r0."""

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
    return np.asarray(q, float), -r
