"""The guaranteed region G and the breach certificate of one head-on engagement.

``run_guaranteed(params, r)`` computes, in the head-on local frame at engagement radius r
(target at the origin, defender (r, 0, 0), intruder (r + rho_A, 0, pi)): G by the lattice
search (:mod:`reach.certify.guaranteed`), its boundary, area and closest approach to the target,
C for comparison, the breach certificate search (:mod:`reach.certify.breach`), and optionally the
guaranteed reading of r_D*. :mod:`experiments.present` reads the report (JSON and text); the
CLI subcommand ``dubins-defense guaranteed`` runs it.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

from experiments.io.checkpoint import Checkpoint, kept_or_computed
from reach.certify.breach import BreachSearch
from reach.certify.breach_candidates import BreachCandidate
from reach.certify.guaranteed import DEFAULT_RESOLUTION, GuaranteedRegion, LatticeResolution
from reach.game import guaranteed_engagement_radius, head_on, head_on_breach, head_on_guaranteed
from reach.game.engagement import EngagementRadius, engagement_radius
from reach.game.readings import HEAD_ON
from reach.params import GameParams
from reach.sets.dominance import DominanceBoundary

__all__ = ["STAGES", "STAGE_KEYS", "TIE_TOL", "GuaranteedReport", "run_guaranteed"]

STAGES = ("lattice of G", "dominance region C", "breach search", "guaranteed r_D*")
"""The stages of :func:`run_guaranteed`, in order (the last only ``with_radius``)."""
STAGE_KEYS = ("G0", "C", "breach", "radius")
"""The key of each stage's unit in a :class:`~experiments.io.checkpoint.Checkpoint`: ``G0``
keeps G of the engagement at r = 0 (the lattice built once; G at r is it moved by (r, 0)),
under its own name so that no store holding G at r is read as it."""
TIE_TOL = 1e-9
"""Breach paths whose margins are within this of the best (time units) tie with it: the
best path is then not unique (at the paper's engagement the pose, gate and field families'
best paths agree to about 1e-13 and enter the target at different points)."""


@dataclass(frozen=True, kw_only=True)
class GuaranteedReport:
    """Everything ``dubins-defense guaranteed`` reports (local frame at radius ``r``).

    Attributes
    ----------
    params : GameParams
    r : float
        Engagement radius (defender at (r, 0, 0)).
    r_source : str
        Where ``r`` came from (``"--r"`` or the head-on reading of r_D*).
    region : GuaranteedRegion
        G at the engagement.
    dominance : DominanceBoundary
        C at the engagement.
    closest_point : tuple of float
        Point of G closest to the target centre (the centre itself when it lies in G).
    closest_distance : float
        Its distance from the centre.
    meets_target : bool
        G meets the open target disk (|x| < r_T).
    breach : BreachSearch
    radius : EngagementRadius or None
        The guaranteed reading of r_D* (None when not requested).
    wall_time : float
    """

    params: GameParams
    r: float
    r_source: str
    region: GuaranteedRegion
    dominance: DominanceBoundary
    closest_point: tuple[float, float]
    closest_distance: float
    meets_target: bool
    breach: BreachSearch
    radius: EngagementRadius | None
    wall_time: float

    @property
    def area(self) -> float:
        return self.region.area

    @property
    def area_C(self) -> float:
        return self.dominance.area

    @property
    def tied(self) -> tuple[BreachCandidate, ...]:
        """The families' best breach paths within :data:`TIE_TOL` of the best margin, best
        first (the best itself among them; empty without a candidate): more than one says
        the best path is not unique."""
        best = self.breach.best
        if best is None:
            return ()
        return tuple(sorted((c for c in self.breach.by_family.values()
                             if c.value >= best.value - TIE_TOL), key=lambda c: -c.value))

    def __repr__(self) -> str:
        verdict = "meets" if self.meets_target else "misses"
        margin = "none" if self.breach.best is None else f"{self.breach.best.value:+.4g}"
        return (f"GuaranteedReport(r={self.r:.6g} ({self.r_source}): G area {self.area:.4f}, "
                f"{verdict} the target; best breach margin {margin}, "
                f"{'certified' if self.breach.breached else 'not certified'})")


def run_guaranteed(
    params: GameParams | None = None,
    r: float | None = None,
    resolution: LatticeResolution = DEFAULT_RESOLUTION,
    *,
    with_radius: bool = True,
    on_stage: Callable[[str], object] | None = None,
    store: Checkpoint | None = None,
) -> GuaranteedReport:
    """G, C and the breach search at the head-on engagement with radius ``r``.

    Parameters
    ----------
    params : GameParams, optional
        Default: the paper's.
    r : float, optional
        Engagement radius (length); default: the head-on reading of r_D* (the paper's 8.33
        for its parameters), i.e. the paper's engagement.
    resolution : LatticeResolution
        The lattice's resolution.
    with_radius : bool
        Also compute the guaranteed reading of r_D* (from the same lattice, built at r = 0).
    on_stage : callable, optional
        Called with the name of each stage as it starts (:data:`STAGES`, the last only with
        ``with_radius``), e.g. for a progress bar.
    store : Checkpoint, optional
        Keeps each finished stage (:data:`STAGE_KEYS`) and reuses the stages it holds, so
        that an interrupted run's rerun resumes (the inputs are the store's to check).

    Returns
    -------
    GuaranteedReport
        G, C, the point of G closest to the target centre and the best breach path (head-on
        local frame at radius ``r``), with the guaranteed r_D* when ``with_radius``.
    """
    t0 = time.perf_counter()
    params = GameParams.paper() if params is None else params
    base = head_on(params, 0.0)  # both time fields, once
    if r is None:
        rad = engagement_radius(base, HEAD_ON)
        if rad.r_D is None:
            raise ValueError(f"no head-on r_D* for these parameters ({rad.note}); pass r")
        r, source = float(rad.r_D), "head-on r_D*"
    else:
        r = float(r)
        if not math.isfinite(r) or r < 0:
            raise ValueError(f"r must be finite and >= 0, got {r}")
        source = "--r"
    def stage(name: str) -> None:
        if on_stage is not None:
            on_stage(name)

    def run(i: int, compute: Callable[[], object]):
        stage(STAGES[i])
        return kept_or_computed(store, STAGE_KEYS[i], compute)

    at_r = base.at(r)
    # one lattice, at r = 0, serves the engagement at r (G moves with both agents) and the
    # guaranteed reading of r_D*; the store keeps that lattice
    region0 = run(0, lambda: head_on_guaranteed(base, resolution))
    region = region0.translated(r, 0.0)
    dominance = run(1, lambda: at_r.region("local").boundary())
    point, dist = region.closest_to((0.0, 0.0))
    breach = run(2, lambda: head_on_breach(at_r, lattice=region))
    radius = (run(3, lambda: guaranteed_engagement_radius(base, resolution, region=region0))
              if with_radius else None)
    return GuaranteedReport(params=params, r=r, r_source=source, region=region,
                            dominance=dominance, closest_point=point, closest_distance=dist,
                            meets_target=bool(dist < params.r_T), breach=breach, radius=radius,
                            wall_time=time.perf_counter() - t0)

