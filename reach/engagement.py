"""Head-on engagement: configuration, the engagement radius r_D*, and the capture point.

Frames. The *local* frame has the target at the origin and the intruder's arrival angle
phi = 0: defender at (r, 0) heading 0 (radially out), intruder at (r + rho_A, 0) heading pi.
The *global* frame is the local one rotated by phi. Angles in radians, lengths in the
paper's units, the defender's speed 1.

Two readings of r_D* (paper, eq. (optimization): the smallest r whose dominance region at the
head-on configuration misses the target disk):

- ``pointwise``: computed as defined, over the whole dominance region C with exact Dubins
  times, without assuming where C comes closest to the target;
- ``head-on``: only the straight head-on meeting point (where the two agents meet moving
  straight at each other) is kept out of the target, r_D* = r_T - rho_A / (1 + nu). The
  paper's printed numbers (r_D* = 8.33, t_A* = 23.33) correspond to this one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import brentq

from .dominance import (
    DominanceBoundary,
    DominanceRegion,
    ResolutionError,
    dominance_region,
    refine_along_boundary,
)
from .params import GameParams

__all__ = [
    "READINGS",
    "EngagementRadius",
    "HeadOnEngagement",
    "engagement_radius",
    "head_on",
]

READINGS = ("pointwise", "head-on")


@dataclass(frozen=True)
class HeadOnEngagement:
    """The head-on configuration with the defender at radius ``r`` on the ray at ``phi``."""

    params: GameParams
    r: float
    phi: float = 0.0

    @property
    def xi_D_local(self) -> tuple[float, float, float]:
        return (self.r, 0.0, 0.0)

    @property
    def xi_A_local(self) -> tuple[float, float, float]:
        return (self.r + self.params.rho_A, 0.0, math.pi)

    @property
    def xi_D(self) -> tuple[float, float, float]:
        """Defender configuration, global frame."""
        c, s = math.cos(self.phi), math.sin(self.phi)
        return (self.r * c, self.r * s, self.phi)

    @property
    def xi_A(self) -> tuple[float, float, float]:
        """Intruder configuration, global frame."""
        c, s = math.cos(self.phi), math.sin(self.phi)
        ra = self.r + self.params.rho_A
        return (ra * c, ra * s, math.remainder(self.phi + math.pi, 2 * math.pi))

    @property
    def t_A(self) -> float:
        """Time from the intruder's appearance to this engagement (time)."""
        p = self.params
        return (p.r_T + p.rho_T - p.rho_A - self.r) / p.nu

    def region(self, frame: str = "local") -> DominanceRegion:
        """The intruder's dominance region C in the ``local`` or ``global`` frame."""
        if frame == "local":
            return dominance_region(self.params, self.xi_A_local, self.xi_D_local)
        if frame == "global":
            return dominance_region(self.params, self.xi_A, self.xi_D)
        raise ValueError(f"frame must be 'local' or 'global', got {frame!r}")


def head_on(params: GameParams, r: float, phi: float = 0.0) -> HeadOnEngagement:
    return HeadOnEngagement(params, float(r), float(phi))


@dataclass(frozen=True)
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
    feasible_set: tuple[tuple[float, float], ...]
    note: str = ""


def r_max(params: GameParams) -> float:
    """Largest engagement radius: the intruder senses the defender on appearing."""
    return params.r_T + params.rho_T - params.rho_A


def engagement_radius(
    params: GameParams, reading: str = "pointwise", boundary: DominanceBoundary | None = None
) -> EngagementRadius:
    """r_D* under ``reading`` (see the module docstring).

    ``boundary``, for the pointwise reading, is the boundary of C at the head-on
    configuration with r = 0 (local frame); it is computed when not given.
    """
    if reading == "head-on":
        return _head_on_radius(params)
    if reading == "pointwise":
        return _pointwise_radius(params, boundary)
    raise ValueError(f"reading must be one of {', '.join(READINGS)}, got {reading!r}")


def _t_A(params: GameParams, r: float) -> float:
    return (params.r_T + params.rho_T - params.rho_A - r) / params.nu


def _head_on_radius(params: GameParams) -> EngagementRadius:
    # the straight head-on meeting point, from the Dubins times along the axis (both agents
    # go straight there); it lies rho_A / (1 + nu) ahead of the defender
    reg = head_on(params, 0.0).region("local")
    s = brentq(lambda x: reg.margin_at((x, 0.0)), 0.0, params.rho_A, xtol=1e-15, rtol=1e-15)
    r = params.r_T - s
    note = "keeps only the straight head-on meeting point out of the target"
    if not 0.0 <= r <= r_max(params):
        return EngagementRadius("head-on", None, None, None, (), note + "; outside [0, r_max]")
    return EngagementRadius("head-on", r, _t_A(params, r), (params.r_T, 0.0), (), note)


def _pointwise_radius(params: GameParams, boundary: DominanceBoundary | None) -> EngagementRadius:
    if boundary is None:
        boundary = head_on(params, 0.0).region("local").boundary()
    reg = boundary.region
    rT, rmax = params.r_T, r_max(params)
    # C(r) = C_0 + (r, 0). The disk of radius r_T about the origin meets C(r) iff the disk
    # about (-r, 0) meets C_0: iff it meets a boundary point of C_0, or its centre lies in
    # C_0. A boundary point y gives the blocked radii r in [-y1 - w, -y1 + w],
    # w = sqrt(r_T^2 - y2^2).
    blocked = []
    for lp in boundary.loops:
        y = lp.vertices
        near = np.abs(y[:, 1]) <= rT
        if not near.any():
            continue
        # consecutive runs of blocking vertices give one interval each (a continuous curve
        # piece blocks an interval of r)
        w = np.sqrt(np.maximum(rT**2 - y[:, 1] ** 2, 0.0))
        lo, hi = -y[:, 0] - w, -y[:, 0] + w
        for run in _runs(near):
            blocked.append((float(lo[run].min()), float(hi[run].max())))
    h = boundary.spacing
    rs = np.arange(0.0, rmax + h, h)
    centre_in = reg.contains(np.stack([-rs, np.zeros_like(rs)], axis=-1))
    for run in _runs(centre_in):
        blocked.append((float(rs[run].min()) - h, float(rs[run].max()) + h))
    free = _complement(blocked, 0.0, rmax)
    note = "computed over all of C, exact Dubins times"
    if not free:
        return EngagementRadius(
            "pointwise", None, None, None, (),
            note + "; no head-on engagement radius in [0, r_max] keeps C off the target",
        )
    r0 = free[0][0]
    if r0 == 0.0:
        return EngagementRadius("pointwise", 0.0, _t_A(params, 0.0), None, tuple(free), note)
    # refine: r_D* is the largest -y1 + sqrt(r_T^2 - y2^2) over the boundary piece that
    # ends the blocked interval; maximize it along the boundary from the best vertex
    best = None
    for lp in boundary.loops:
        y = lp.vertices
        ok = np.abs(y[:, 1]) <= rT
        if not ok.any():
            continue
        u = np.where(ok, -y[:, 0] + np.sqrt(np.maximum(rT**2 - y[:, 1] ** 2, 0.0)), -np.inf)
        cand = np.flatnonzero(np.abs(u - r0) <= 2 * h + 1e-12)
        for k in cand[np.argsort(-u[cand])][:3]:

            def neg_upper(p):
                return -(-p[0] + math.sqrt(max(rT**2 - p[1] ** 2, 0.0)))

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
    return EngagementRadius("pointwise", r, _t_A(params, r), closest, free, note)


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


def _runs(mask: NDArray[np.bool_]) -> list[NDArray[np.intp]]:
    """Index arrays of the maximal runs of True in ``mask`` (not cyclic)."""
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    cuts = np.flatnonzero(np.diff(idx) > 1) + 1
    return np.split(idx, cuts)


def _complement(intervals, lo, hi):
    """[lo, hi] minus the union of closed ``intervals``, as sorted (a, b) pairs."""
    out = []
    cur = lo
    for a, b in sorted(intervals):
        if a > cur:
            out.append((cur, min(a, hi)))
        cur = max(cur, b)
        if cur >= hi:
            break
    if cur < hi:
        out.append((cur, hi))
    return [(a, b) for a, b in out if b > a]
