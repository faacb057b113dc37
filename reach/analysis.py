"""The whole pipeline in one call: r_D*, capture point, guarding arcs, Markov chain.

For each reading of r_D* (:data:`reach.engagement.READINGS`) the rest of the pipeline is run
on that reading's r_D* and t_A*, so the effect of the paper's shortcut is visible end to end.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .capture import CapturePoint, capture_point
from .dominance import DominanceBoundary
from .engagement import READINGS, EngagementRadius, engagement_radius, head_on
from .guarding import GuardingArc, guarding_arc
from .markov import TwoStateChain
from .params import GameParams

__all__ = ["Analysis", "ReadingResult", "analyze"]


@dataclass(frozen=True)
class ReadingResult:
    """Every quantity of the analysis under one reading of r_D*.

    Attributes
    ----------
    reading : str
    radius : EngagementRadius
        r_D*, t_A* and the evidence for them.
    boundary : DominanceBoundary or None
        C at the engagement configuration, local frame (None when r_D* is undefined).
    capture : CapturePoint or None
    arc_centre : GuardingArc or None
        theta_G of a defender at the target centre (heading 0): p1* = |arc| / 2 pi.
    arc_capture : GuardingArc or None
        theta_G of a defender on the capture circle, (r_cap, 0, -theta_cap) in the local
        frame: p2* = |arc| / 2 pi.
    p1, p2 : float or None
    chain : TwoStateChain or None
    notes : tuple of str
        Why a quantity is undefined, or what it rests on.
    """

    reading: str
    radius: EngagementRadius
    boundary: DominanceBoundary | None
    capture: CapturePoint | None
    arc_centre: GuardingArc | None
    arc_capture: GuardingArc | None
    p1: float | None
    p2: float | None
    chain: TwoStateChain | None
    notes: tuple[str, ...]

    @property
    def r_D(self) -> float | None:
        return self.radius.r_D

    @property
    def t_A(self) -> float | None:
        return self.radius.t_A

    @property
    def percentage_inf(self) -> float | None:
        return None if self.chain is None else self.chain.percentage_inf

    def percentage(self, n):
        """Expected capture percentage after n games (start-of-game indexing), or None."""
        return None if self.chain is None else self.chain.percentage(n)


@dataclass(frozen=True)
class Analysis:
    """Results of :func:`analyze` for one parameter set."""

    params: GameParams
    readings: dict[str, ReadingResult]

    def __getitem__(self, reading: str) -> ReadingResult:
        return self.readings[reading]


def base_boundary(params: GameParams) -> DominanceBoundary:
    """C at the head-on configuration with r = 0 (local frame). C at radius r is this set
    translated by (r, 0), so one boundary serves every reading."""
    return head_on(params, 0.0).region("local").boundary()


def analyze_reading(
    params: GameParams, reading: str, base: DominanceBoundary | None = None
) -> ReadingResult:
    """Run the pipeline for one reading of r_D*.

    ``base``: :func:`base_boundary` of ``params``, computed when not given.
    """
    notes = []
    b0 = base_boundary(params) if base is None else base
    if reading == "pointwise":
        rad = engagement_radius(params, "pointwise", boundary=b0)
    else:
        rad = engagement_radius(params, reading)
    if rad.r_D is None:
        notes.append(f"r_D* undefined: {rad.note}")
        return ReadingResult(reading, rad, None, None, None, None, None, None, None, tuple(notes))
    boundary = _translated(b0, head_on(params, rad.r_D))
    return reading_from_radius(params, reading, rad, boundary, notes)


def reading_from_radius(
    params: GameParams,
    reading: str,
    rad: EngagementRadius,
    boundary: DominanceBoundary,
    notes: list[str] | None = None,
) -> ReadingResult:
    """The rest of the pipeline once a reading has fixed r_D* (``rad``, defined): the
    capture point on ``boundary`` (C at the engagement, local frame), the guarding arcs,
    p1*, p2* and the chain."""
    notes = list(notes or [])
    r_D, t_A = rad.r_D, rad.t_A
    cap = capture_point(params, r_D, t_A, boundary=boundary)
    arc0 = guarding_arc((0.0, 0.0, 0.0), r_D, t_A, params.omega_D)
    p1 = arc0.fraction
    arc_cap = None
    p2 = None
    if cap.unique:
        arc_cap = guarding_arc((cap.radius, 0.0, -cap.theta_cap), r_D, t_A, params.omega_D)
        p2 = arc_cap.fraction
    elif cap.guarding_measure is not None:
        p2 = cap.guarding_measure / (2 * math.pi)
        notes.append("p2* is the minimum |theta_G|, attained along a stretch of the boundary "
                     "(the capture point is not unique)")
    else:
        notes.append(f"no capture point: {cap.note}")
    chain = None
    if p2 is not None:
        chain = TwoStateChain(p1, p2)
    elif p1 == 0.0:
        chain = TwoStateChain(0.0, 0.0)
        notes.append("p1* = 0: the chain never leaves S1, so p2* does not matter")
    return ReadingResult(reading, rad, boundary, cap, arc0, arc_cap, p1, p2, chain, tuple(notes))


def _translated(b0: DominanceBoundary, eng) -> DominanceBoundary:
    from .contour import Loop

    shift = [eng.r, 0.0]
    loops = tuple(Loop(lp.vertices + shift, lp.residual) for lp in b0.loops)
    return DominanceBoundary(eng.region("local"), loops, b0.spacing)


def analyze(params: GameParams | None = None, reading: str = "both") -> Analysis:
    """Run the analysis under ``reading``.

    ``reading``: 'pointwise', 'head-on', 'guaranteed', 'both' (pointwise and head-on, the
    default: the two readings of the paper's definition) or 'all' (the three; the
    guaranteed reading runs lattice searches and takes tens of seconds).
    """
    params = GameParams.paper() if params is None else params
    groups = {"both": READINGS, "all": (*READINGS, "guaranteed")}
    if reading in groups:
        names = groups[reading]
    elif reading in (*READINGS, "guaranteed"):
        names = (reading,)
    else:
        raise ValueError(
            "reading must be one of pointwise, head-on, guaranteed, both, all; "
            f"got {reading!r}"
        )
    b0 = base_boundary(params)
    out = {}
    for name in names:
        if name == "guaranteed":
            from .guaranteed import analyze_guaranteed

            out[name] = analyze_guaranteed(params)
        else:
            out[name] = analyze_reading(params, name, b0)
    return Analysis(params, out)
