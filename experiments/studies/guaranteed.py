"""The guaranteed region G and the breach certificate of one head-on engagement.

``run_guaranteed(params, r)`` computes, in the head-on local frame at engagement radius r
(target at the origin, defender (r, 0, 0), intruder (r + rho_A, 0, pi)): G by the lattice
search (:mod:`reach.certify.guaranteed`), its boundary, area and closest approach to the target,
C for comparison, the breach certificate search (:mod:`reach.certify.breach`), and optionally the
guaranteed reading of r_D*. ``report_to_json`` and ``format_report`` read the report; they
recompute nothing. The CLI subcommand ``dubins-defense guaranteed`` wraps these.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

from reach.certify.breach import BreachSearch, head_on_breach
from reach.certify.guaranteed import (
    DEFAULT_RESOLUTION,
    GuaranteedRegion,
    LatticeResolution,
    head_on_guaranteed,
)
from reach.game import guaranteed_engagement_radius
from reach.game.engagement import EngagementRadius, engagement_radius
from reach.params import GameParams
from reach.sets import head_on
from reach.sets.dominance import DominanceBoundary

__all__ = ["GuaranteedReport", "format_report", "report_to_json", "run_guaranteed"]


@dataclass(frozen=True)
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


def run_guaranteed(
    params: GameParams | None = None,
    r: float | None = None,
    resolution: LatticeResolution = DEFAULT_RESOLUTION,
    *,
    with_radius: bool = True,
) -> GuaranteedReport:
    """G, C and the breach search at the head-on engagement with radius ``r``.

    Parameters
    ----------
    params : GameParams, optional
        Default: the paper's.
    r : float, optional
        Engagement radius; default: the head-on reading of r_D* (the paper's 8.33 for its
        parameters), i.e. the paper's engagement.
    resolution : LatticeResolution
    with_radius : bool
        Also compute the guaranteed reading of r_D* (one more lattice, at r = 0).
    """
    t0 = time.perf_counter()
    params = GameParams.paper() if params is None else params
    if r is None:
        rad = engagement_radius(params, "head-on")
        if rad.r_D is None:
            raise ValueError(f"no head-on r_D* for these parameters ({rad.note}); pass r")
        r, source = float(rad.r_D), "head-on r_D*"
    else:
        r = float(r)
        if not math.isfinite(r) or r < 0:
            raise ValueError(f"r must be finite and >= 0, got {r}")
        source = "--r"
    region = head_on_guaranteed(params, r, resolution)
    dominance = head_on(params, r).region("local").boundary()
    point, dist = region.closest_to((0.0, 0.0))
    breach = head_on_breach(params, r, lattice=region)
    radius = guaranteed_engagement_radius(params, resolution) if with_radius else None
    return GuaranteedReport(params, r, source, region, dominance, point, dist,
                            bool(dist < params.r_T), breach, radius, time.perf_counter() - t0)


def _f(x):
    return None if x is None or (isinstance(x, float) and not math.isfinite(x)) else float(x)


def _path_json(path):
    return {"start": list(path.start), "radius": path.radius, "word": path.word,
            "segments": [float(s) for s in path.segments], "end": list(path.end),
            "length": path.length}


def report_to_json(rep: GuaranteedReport) -> dict:
    """The report as a JSON-ready dict (local frame; ``null`` where undefined)."""
    g = rep.region
    b = rep.breach
    best = b.best
    out = {
        "params": rep.params.as_dict(),
        "frame": "head-on local: target at the origin, defender (r, 0, 0), intruder "
                 "(r + rho_A, 0, pi)",
        "r": rep.r,
        "r_source": rep.r_source,
        "resolution": {"spacing": g.resolution.spacing, "headings": g.resolution.headings,
                       "primitive_length": g.primitive_length},
        "G": {
            "area": g.area,
            "n_loops": len(g.loops),
            "loops": [lp.vertices.tolist() for lp in g.loops],
            "closest_point": list(rep.closest_point),
            "closest_distance": _f(rep.closest_distance),
            "meets_target": rep.meets_target,
            "n_states": g.n_states,
            "truncated": g.truncated,
            "timings": g.timings,
        },
        "C": {"area": rep.area_C, "n_loops": len(rep.dominance.loops)},
        "breach": {
            "breached": b.breached,
            "margin": _f(b.margin),
            "family": best.family if best else None,
            "parameters": list(best.parameters) if best else None,
            "entry_point": list(best.entry) if best else None,
            "min_at": list(best.margin.point) if best else None,
            "min_at_jump": best.margin.at_jump if best else None,
            "path": _path_json(best.path) if best else None,
            "by_family": {k: _f(v.value) for k, v in b.by_family.items()},
            "n_candidates": b.n_candidates,
        },
        "guaranteed_r_D_star": None,
        "wall_time": rep.wall_time,
    }
    if rep.radius is not None:
        out["guaranteed_r_D_star"] = {
            "r_D_star": _f(rep.radius.r_D), "t_A_star": _f(rep.radius.t_A),
            "closest_point_local": list(rep.radius.closest_point)
            if rep.radius.closest_point else None,
            "feasible_radii": [list(iv) for iv in rep.radius.feasible_set],
            "note": rep.radius.note,
        }
    return out


def format_report(rep: GuaranteedReport) -> str:
    """A short human-readable summary."""
    p = rep.params
    g = rep.region
    b = rep.breach
    lines = [
        f"parameters: r_T={p.r_T:g} rho_T={p.rho_T:g} rho_A={p.rho_A:g} nu={p.nu:g} "
        f"omega_A={p.omega_A:g} omega_D={p.omega_D:g}",
        f"engagement radius r = {rep.r:.6g} ({rep.r_source}); head-on local frame",
        f"lattice: {g.resolution.label()}, primitive {g.primitive_length:.4g}, "
        f"{g.n_states} states, {g.timings['total']:.2f} s"
        + (" (TRUNCATED)" if g.truncated else ""),
        f"G: area {g.area:.4f} (C: {rep.area_C:.4f}), {len(g.loops)} boundary loop(s)",
        f"closest approach of G to the target centre: {rep.closest_distance:.6g} at "
        f"({rep.closest_point[0]:.6g}, {rep.closest_point[1]:.6g}); r_T = {p.r_T:g}: "
        + ("G MEETS the target" if rep.meets_target else "G misses the target"),
    ]
    if b.best is None:
        lines.append("breach search: no candidate path enters the target")
    else:
        best = b.best
        verdict = ("certified breach (no defender strategy can stop it)" if b.breached
                   else "no certified breach found")
        lines += [
            f"breach search: best margin {best.value:+.6g} ({best.family}), {verdict}",
            f"  path {best.path.word} segments "
            + "(" + ", ".join(f"{s:.6g}" for s in best.path.segments) + ")"
            + f", enters the target at ({best.entry[0]:.6g}, {best.entry[1]:.6g})",
            f"  tightest at ({best.margin.point[0]:.6g}, {best.margin.point[1]:.6g}), "
            f"t = {best.margin.time:.6g}" + (" (turning-circle entry)"
                                             if best.margin.at_jump else ""),
            "  by family: " + ", ".join(f"{k} {v.value:+.4g}" for k, v in b.by_family.items()),
        ]
    if rep.radius is not None:
        rr = rep.radius
        lines.append("guaranteed r_D*: " + ("undefined" if rr.r_D is None else
                                            f"{rr.r_D:.6g} (t_A* = {rr.t_A:.6g})")
                     + f"; {rr.note}")
    return "\n".join(lines)
