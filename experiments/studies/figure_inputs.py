"""The results the paper's figures draw, computed with the toolkit (``figures``).

:class:`FigureInputs` computes each shared result once per run, on first use (the analysis
serves Figs. 4-9): the analysis under the paper's two readings (:func:`reach.game.analyze`),
reachable sets (:func:`reach.sets.reachable_boundary`) with the OCP ground truth
(:func:`ocp_front_check`, :class:`ocp.OCPTimeField`), the outcome examples
(:func:`reach.game.outcome_examples`), Dubins paths (:mod:`reach.dubins`), the paper's
assumptions checked on the analysis, the trajectory simulator and the Monte Carlo
(:mod:`experiments.simulation`). ``quick`` reduces the sizes for tests and previews: 3 OCP
points per reachable set instead of 12, a coarser boundary of C for Fig. 4, 12 Monte Carlo
trials of 40 arrivals instead of 100 of 200. The parameters are the paper's simulation
values (:meth:`reach.params.GameParams.paper`); frames and units are those of the modules
named. :mod:`experiments.studies.figures` draws and writes the figures.
"""

from __future__ import annotations

import math
from functools import cached_property

import numpy as np

from experiments.simulation.montecarlo import MonteCarloResult, run_montecarlo
from ocp import OCPTimeField
from paper_figures.fig03_reachable_sets import OCPFrontCheck
from paper_figures.fig05_critical import CriticalConfiguration
from paper_figures.fig06_capture_and_arc import CapturePaths
from reach.dubins import path_to_point, path_to_pose
from reach.game import (
    Analysis,
    AssumptionReport,
    OutcomeExamples,
    SearchOptions,
    Simulation,
    analyze,
    check_assumptions,
    head_on,
    outcome_examples,
    simulate,
)
from reach.game.readings import HEAD_ON, reading_slug
from reach.params import GameParams
from reach.sets import DominanceBoundary, ReachableBoundary, reachable_boundary

__all__ = [
    "ARRIVALS",
    "MONTE_CARLO",
    "PAPER_FIG8_TIMES",
    "FigureInputs",
    "ocp_front_check",
    "simulation_problems",
]

# Fig. 2: the start, the two free-heading ends and the pose (unit turning radius)
PATH_RADIUS = 1.0
PATH_START = (0.0, 0.0, math.pi / 2)
POINT_CS = (3.4, 2.6)
POINT_CC = (-1.35, 0.45)  # inside the left turning circle (centre (-1, 0))
POSE = (3.2, 2.2, -math.pi / 3)
# Fig. 3: the paper's reachable sets (nu_A, omega_A), horizon and start
REACH_T = 5.0
REACH_START = (0.0, 0.0, math.pi / 2)
REACH_LEFT = tuple((0.9, w) for w in (1.0, 1.5, 2.0))
REACH_RIGHT = tuple((nu, 1.0) for nu in (0.9, 0.6, 0.3))
REACH_VERTICES = 800
OCP_POINTS = {False: 12, True: 3}  # OCP solves per reachable set, by quick
# Fig. 4: grid spacing of the boundary of C (None: the analysis's default), by quick
OUTCOME_SPACING = {False: None, True: 0.12}
# Fig. 5: the paper's first arrival and the defender's start
CRITICAL_PHI = 1.1
CRITICAL_START = (0.0, 0.0, 0.0)
CHEAP_SEARCH = SearchOptions(n_shapes=1, n_refine=1, max_evals=1, n_verify=1)
#: Fig. 8: the paper's three arrival angles (rad).
ARRIVALS = (1.1, 0.2, -2.0)
#: The times the paper's Fig. 8 prints (its labels), by (game index, event), for the head-on
#: reading (whose numbers the paper's are): t_0 = 0, t_A* = 23.33, t_cap = 30.45, then
#: t_0 = 30.45, t_A* = 53.78, t_cap = 60.90, and t_0 = 60.90.
PAPER_FIG8_TIMES = {HEAD_ON: {
    (0, "t_appear"): 0.0, (0, "t_engage"): 23.33, (0, "t_end"): 30.45,
    (1, "t_appear"): 30.45, (1, "t_engage"): 53.78, (1, "t_end"): 60.90,
    (2, "t_appear"): 60.90,
}}
CENTRE_TOL = 1e-6  # a breach game's defender ends at the centre to this (length)
#: Fig. 9: (trials, arrivals) of the Monte Carlo, by ``quick`` (full: the paper's).
MONTE_CARLO = {False: (100, 200), True: (12, 40)}
# trials when p1* = 0 in full mode (no game can end in a capture: all trials are alike, more
# would only cost time)
DEGENERATE_TRIALS = 10
SEED = 0


def ocp_front_check(b: ReachableBoundary, n: int) -> OCPFrontCheck:
    """The OCP ground truth at ``n`` vertices of the CS fronts of ``b``'s outer loop.

    The vertices are spread over the LS and RS pieces where the boundary is the level set
    t = T (pieces' ends skipped). At each, the minimum time t_OCP is solved by collocation
    (:class:`ocp.OCPTimeField`, multi-start), and the point where the OCP puts the level
    set t = T is the vertex moved along the outward normal by (T - t_OCP) nu (on a CS front
    the time grows at 1 / nu along the normal). Global frame.

    Parameters
    ----------
    b : ReachableBoundary
        A closed-form reachable-set boundary (global frame).
    n : int
        Number of front vertices checked.

    Returns
    -------
    OCPFrontCheck
        The OCP's level-set points (length), their time errors |t_OCP - T| (time) and
        the number of failed solves.
    """
    loop = b.loops[0]
    idx = np.concatenate([np.arange(p.start, p.stop) for p in loop.pieces
                          if p.word in ("LS", "RS")])
    idx = idx[loop.level_set[idx]]
    if len(idx):
        idx = idx[np.linspace(0, len(idx) - 1, n + 2)[1:-1].round().astype(int)]
    pts = loop.vertices[idx]
    t, _ = OCPTimeField(b.speed, b.turn_rate)(np.asarray(b.start), pts)
    ok = np.isfinite(t)
    moved = pts + ((b.T - t) * b.speed)[:, None] * loop.normals[idx]
    return OCPFrontCheck(points=moved[ok], abs_error=np.abs(t[ok] - b.T),
                         n_failed=int((~ok).sum()))


def simulation_problems(sim: Simulation) -> list[str]:
    """What a simulation gets wrong by its own rules (empty when nothing).

    The violations each game recorded, and a breach game whose defender does not end at
    the target centre (to ``CENTRE_TOL`` = 1e-6, length). Identical messages of several games are
    merged ("games 1, 2: ...").

    Parameters
    ----------
    sim : Simulation
        A played sequence of games.

    Returns
    -------
    list of str
        One message per distinct problem, naming its games (1-based).
    """
    found: dict[str, list[int]] = {}
    for g in sim.games:
        msgs = list(g.violations)
        if g.outcome == "breach":
            end = g.defender[-1].path.end
            d = math.hypot(end[0], end[1])
            if d > CENTRE_TOL:
                msgs.append(f"the defender ends at |x| = {d:.2f}, not at the centre "
                            f"({g.defender[-1].path.word})")
        for m in msgs:
            found.setdefault(m, []).append(g.index + 1)
    out = []
    for m, games in found.items():
        which = ("game " if len(games) == 1 else "games ") + ", ".join(map(str, games))
        out.append(f"{which}: {m}")
    return out


class FigureInputs:
    """The results the figures draw, each computed on first use and kept for the run.

    Parameters
    ----------
    params : GameParams
        The game (the paper's simulation values for the paper's figures).
    quick : bool
        Reduced sizes (module docstring).
    """

    def __init__(self, params: GameParams, quick: bool = False) -> None:
        self.params = params
        self.quick = quick

    def __repr__(self) -> str:
        return f"FigureInputs(quick={self.quick}, params={self.params!r})"

    @cached_property
    def analysis(self) -> Analysis:
        """:func:`reach.game.analyze` under the paper's two readings."""
        return analyze(self.params, "both")

    @cached_property
    def base_boundary(self) -> DominanceBoundary:
        """C at the head-on configuration with r = 0 (local frame), for Fig. 4."""
        region = head_on(self.params, 0.0).region("local")
        return region.boundary(spacing=OUTCOME_SPACING[self.quick])

    @cached_property
    def outcomes(self) -> list[OutcomeExamples]:
        """One engagement per outcome under each reading of the analysis (Fig. 4)."""
        return [outcome_examples(self.params, name, self.base_boundary)
                for name in self.analysis.readings]

    @cached_property
    def reachable_sets(self) -> tuple[list, list]:
        """Fig. 3's two panels of (boundary, OCP check) pairs."""
        n = OCP_POINTS[self.quick]
        panels = []
        for sets in (REACH_LEFT, REACH_RIGHT):
            panel = []
            for nu, w in sets:
                b = reachable_boundary(REACH_START, REACH_T, nu, w, n_vertices=REACH_VERTICES)
                panel.append((b, ocp_front_check(b, n)))
            panels.append(panel)
        return panels[0], panels[1]

    @cached_property
    def assumptions(self) -> AssumptionReport:
        """The paper's assumptions checked on the analysis (Fig. 5 reads the per-reading
        checks of Assumption 1, which do not depend on the search effort: the search behind
        the "as worded" check, drawn nowhere, runs at its smallest)."""
        return check_assumptions(self.params, self.analysis, search=CHEAP_SEARCH)

    @cached_property
    def critical(self) -> list[CriticalConfiguration]:
        """Fig. 5's panels: each reading's engagement on the paper's first arrival."""
        out = []
        for res in self.analysis.readings.values():
            path = closest = farthest = disjoint = check = None
            if res.r_D is not None:
                xd = (res.r_D * math.cos(CRITICAL_PHI), res.r_D * math.sin(CRITICAL_PHI))
                path = path_to_pose(CRITICAL_START, (*xd, CRITICAL_PHI), self.params.R_D)
                closest = res.boundary.closest_to((0.0, 0.0))
                farthest = res.boundary.farthest_from((0.0, 0.0))
                base = f"assumption1_head_on_{reading_slug(res.reading)}"
                disjoint = self.assumptions[base + "_disjoint"]
                check = self.assumptions[base + "_max_radius"]
            out.append(CriticalConfiguration(result=res, phi=CRITICAL_PHI,
                                             start=CRITICAL_START, path=path, closest=closest,
                                             farthest=farthest, disjoint=disjoint,
                                             max_radius=check))
        return out

    @cached_property
    def capture_paths(self) -> dict[str, CapturePaths | None]:
        """Both agents' shortest paths to the unique capture point, by reading (Fig. 6)."""
        p = self.params
        out: dict[str, CapturePaths | None] = {}
        for name, res in self.analysis.readings.items():
            cap = res.capture
            if cap is None or cap.point is None:
                out[name] = None
                continue
            out[name] = CapturePaths(
                path_to_point((res.r_D, 0.0, 0.0), cap.point, p.R_D),
                path_to_point((res.r_D + p.rho_A, 0.0, math.pi), cap.point, p.R_A))
        return out

    @cached_property
    def simulations(self) -> dict[str, Simulation]:
        """The paper's three-arrival example under each reading (Fig. 8)."""
        an = self.analysis
        return {name: simulate(ARRIVALS, an.params, name, capture_side="ccw", result=res)
                for name, res in an.readings.items()}

    @cached_property
    def montecarlo(self) -> dict[str, MonteCarloResult | None]:
        """The Monte Carlo under each reading, trajectory mode (None: chain undefined)."""
        an = self.analysis
        trials, arrivals = MONTE_CARLO[self.quick]
        out: dict[str, MonteCarloResult | None] = {}
        for name, res in an.readings.items():
            if res.chain is None:
                out[name] = None
                continue
            n = min(trials, DEGENERATE_TRIALS) if res.p1 == 0 else trials
            out[name] = run_montecarlo(an.params, name, n, arrivals, SEED, "trajectory",
                                       result=res)
        return out
