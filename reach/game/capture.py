"""The intruder's capture-point problem (paper, eq. (intruder_optimization)).

At the engagement the intruder picks the point x of the boundary of C where it is captured
so as to minimize |theta_G(x, psi_D(x))|, the guarding arc of the defender it leaves behind
(psi_D(x): the defender's arrival heading on its free-heading shortest path to x). Frame: the
head-on local frame (target at the origin, arrival angle 0); angles in radians.

Candidates are the boundary points where both agents arrive together (t_A = t_D: the
level-curve part of the boundary, not the jumps of a time across a turning circle), outside
the target and inside the TSR boundary circle. All boundary components are considered.
When the objective is constant over the candidates (for example a guarding arc that is the
whole circle everywhere), the minimizer is not unique; the result says so and gives the
range of the dependent quantities instead of one arbitrary point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from reach.dubins import wrap_angles
from reach.game.guarding import engagement_time, guarding_arc_unchecked
from reach.game.setting import HeadOnEngagement
from reach.sets.dominance import DominanceBoundary, refine_along_boundary

__all__ = ["CapturePoint", "capture_point"]

LEVEL_TOL = 1e-9  # |t_A - t_D| below which a boundary vertex is a simultaneous arrival
COARSE_ANGLES = 360  # arrival angles per candidate in the first (coarse) pass
MAX_EXACT = 300  # candidates evaluated exactly after the coarse pass (a subsample beyond)
FLAT_TOL = 1e-9  # |theta_G| values within this (rad) tie
PLATEAU_SPACINGS = 3.0  # ties farther apart than this many grid spacings: not unique


@dataclass(frozen=True, kw_only=True)
class CapturePoint:
    """Solution of the capture-point problem.

    Attributes
    ----------
    point : tuple of float or None
        x_cap, local frame, the counter-clockwise (y >= 0) of the two mirror solutions;
        None when no boundary point qualifies or the minimizer is not unique.
    mirror : tuple of float or None
        The clockwise mirror solution (x, -y).
    heading : float or None
        psi_cap, the defender's heading on arrival at ``point`` (local frame).
    capture_circle_radius : float or None
        The capture circle's radius |x_cap| (length; not the capture radius eps).
    theta_cap : float or None
        angle(x_cap) - psi_cap, wrapped to [-pi, pi).
    capture_time : float or None
        t_D(x_cap): time from the engagement to the capture.
    guarding_measure : float or None
        The minimum |theta_G(x, psi_D(x))| (rad); defined even when the minimizer is not.
    unique : bool
        False when the objective is flat over the candidates (then point etc. are None).
    ranges : dict of str to (float, float)
        For a non-unique minimizer: (min, max) of ``capture_circle_radius``, ``theta_cap`` and
        ``capture_time`` over the minimizing candidates; empty otherwise.
    defender : tuple of float or None
        With a capture radius eps > 0: the defender's configuration (x, y, heading) at the
        capture of ``point``, in the frame turned so that ``point`` lies on +x (it is on the
        circle of radius eps about the capture point); None for point capture (the defender
        is at the capture point) and when ``point`` is None.
    minimizers : tuple of (float, float)
        For a non-unique minimizer: the exactly evaluated candidates (local frame) on which
        |theta_G| takes its minimum (what Fig. 6 marks); empty otherwise. Not in the repr.
    n_candidates : int
    note : str
    """

    point: tuple[float, float] | None = None
    mirror: tuple[float, float] | None = None
    heading: float | None = None
    capture_circle_radius: float | None = None
    theta_cap: float | None = None
    capture_time: float | None = None
    guarding_measure: float | None = None
    unique: bool = False
    ranges: dict[str, tuple[float, float]] = field(default_factory=dict)
    defender: tuple[float, float, float] | None = None
    minimizers: tuple[tuple[float, float], ...] = field(default=(), repr=False)
    n_candidates: int = 0
    note: str = ""


def _coarse_measures(xi, r_D, t_A, omega_D):
    """|theta_G| on a grid of COARSE_ANGLES arrival angles for many defender states (K, 3)."""
    phi = -math.pi + 2 * math.pi * np.arange(COARSE_ANGLES) / COARSE_ANGLES
    tau = engagement_time(xi[:, None, :], phi[None], r_D, omega_D)
    return (tau <= t_A).sum(axis=1) * (2 * math.pi / COARSE_ANGLES)


def capture_point(
    engagement: HeadOnEngagement,
    boundary: DominanceBoundary | None = None,
    tol: float = 1e-9,
) -> CapturePoint:
    """Solve the capture-point problem at the head-on engagement.

    Parameters
    ----------
    engagement : HeadOnEngagement
        The engagement at r_D* (one reading's): its radius r_D, the intruder's time t_A to
        it, the defender's field and capture radius.
    boundary : DominanceBoundary, optional
        Boundary of C at the engagement (local frame); computed when not given.
    tol : float
        Tolerance of the boundary refinement (length along the boundary).

    Returns
    -------
    CapturePoint
        The capture point x_cap (local frame), its radius, angle and guarding measure.

    See Also
    --------
    reach.game.guarding_arc : The guarding arc of the state it leaves the defender in.

    Examples
    --------
    >>> from reach.game import capture_point, head_on
    >>> from reach.params import GameParams
    >>> cap = capture_point(head_on(GameParams.paper(), 25.0 / 3.0))
    >>> round(cap.capture_circle_radius, 4), round(cap.heading, 4), round(cap.capture_time, 4)
    (15.7248, 0.3356, 7.6074)
    """
    params = engagement.params
    r_D, t_A = engagement.r, engagement.t_A
    if boundary is None:
        boundary = engagement.region("local").boundary()
    reg = boundary.region
    wD = params.omega_D
    cands = []
    for li, lp in enumerate(boundary.loops):
        rad = np.hypot(lp.vertices[:, 0], lp.vertices[:, 1])
        ok = (lp.residual <= LEVEL_TOL) & (rad > params.r_T) & (rad < params.r_spawn)
        cands += [(li, int(k)) for k in np.flatnonzero(ok)]
    if not cands:
        return CapturePoint(note="no simultaneous-arrival boundary point of C lies outside "
                            "the target and inside the TSR boundary")
    pts = np.array([boundary.loops[li].vertices[k] for li, k in cands])
    eps = engagement.capture_radius
    if eps == 0.0:
        _, _, _, psi = reg.times(pts)
        xi = np.column_stack([pts, psi])
    else:  # the defender is where it enters the eps-disk about the capture point
        xi = reg.field_D.arrival_states(reg.xi_D, pts)
        psi = xi[:, 2]
    J = _coarse_measures(xi, r_D, t_A, wD)
    # The coarse pass resolves |theta_G| to one grid step: every candidate within that of
    # the coarse minimum is evaluated exactly (a subsample when there are very many).
    step = 2 * math.pi / COARSE_ANGLES
    tied = np.flatnonzero(J <= float(J.min()) + 1.5 * step)
    rad_all = np.hypot(pts[:, 0], pts[:, 1])
    thc_all = wrap_angles(np.arctan2(pts[:, 1], pts[:, 0]) - psi)
    tD_all = reg.times(pts)[1]
    if len(tied) > MAX_EXACT:
        # an even subsample, the coarse minimizer, and the tied candidates at the extremes
        # of the reported ranges (so a plateau's ranges are those of the whole tie)
        keep = np.unique(np.linspace(0, len(tied) - 1, MAX_EXACT).round().astype(int))
        ext = [tied[f(v[tied])] for v in (rad_all, thc_all, tD_all) for f in (np.argmin, np.argmax)]
        tied = np.union1d(tied[keep], [int(np.argmin(J)), *ext])
    exact = np.array([guarding_arc_unchecked(xi[k], r_D, t_A, wD).measure for k in tied])
    emin = float(exact.min())
    flat = tied[exact <= emin + FLAT_TOL]
    # A plateau: minimizers spread along the boundary (mirror pairs folded onto y >= 0)
    # farther than a few grid spacings; then the capture point is not unique.
    fold = np.column_stack([pts[:, 0], np.abs(pts[:, 1])])
    spread = float(np.max(np.linalg.norm(fold[flat] - fold[flat[0]], axis=1)))
    if spread > PLATEAU_SPACINGS * boundary.spacing:
        rads, thc, tD = rad_all[flat], thc_all[flat], tD_all[flat]
        ranges = {
            "capture_circle_radius": (float(rads.min()), float(rads.max())),
            "theta_cap": (float(thc.min()), float(thc.max())),
            "capture_time": (float(tD.min()), float(tD.max())),
        }
        return CapturePoint(
            guarding_measure=emin, unique=False, ranges=ranges, n_candidates=len(cands),
            minimizers=tuple((float(x), float(y)) for x, y in pts[flat]),
            note=f"|theta_G| takes its minimum {emin:.6g} rad on {len(flat)} of "
            f"{len(tied)} exactly evaluated candidates spread over {spread:.3g} along the "
            "boundary: the capture point is not unique",
        )
    # refine the best exact candidates along the boundary
    best = None
    for idx in tied[np.argsort(exact, kind="stable")][:3]:
        li, k = cands[idx]
        lp = boundary.loops[li]

        def objective(p):
            if eps > 0.0:
                return guarding_arc_unchecked(reg.field_D.arrival_states(reg.xi_D, p), r_D,
                                              t_A, wD).measure
            h = reg.field_D.at_point(reg.xi_D, float(p[0]), float(p[1]))[1]
            return guarding_arc_unchecked((p[0], p[1], h), r_D, t_A, wD).measure

        p, v = refine_along_boundary(reg.margin_at, lp.vertices, k, objective, boundary.spacing,
                                     tol)
        if best is None or v < best[1] - 1e-12:
            best = (np.asarray(p, float), v)
    p, v = best
    if p[1] < 0:
        p = np.array([p[0], -p[1]])  # the counter-clockwise one of the mirror pair
    tA_, tD_, _, h = reg.times(p[None])
    psi_cap = float(h[0])
    ang = math.atan2(p[1], p[0])
    theta_cap = float(wrap_angles(ang - psi_cap))
    defender = None
    if eps > 0.0:  # the defender at capture, turned by -angle(x_cap) as the arc at capture
        qx, qy, qh = reg.field_D.arrival_states(reg.xi_D, p)
        c, s = math.cos(ang), math.sin(ang)
        defender = (float(c * qx + s * qy), float(-s * qx + c * qy),
                    float(wrap_angles(qh - ang)))
    return CapturePoint(
        point=(float(p[0]), float(p[1])),
        mirror=(float(p[0]), float(-p[1])),
        heading=psi_cap,
        capture_circle_radius=float(math.hypot(*p)),
        theta_cap=theta_cap,
        capture_time=float(tD_[0]),
        guarding_measure=float(v),
        unique=True,
        defender=defender,
        n_candidates=len(cands),
        note=f"|t_A - t_D| = {abs(float(tA_[0] - tD_[0])):.2e} at x_cap",
    )
