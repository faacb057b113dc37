"""dubins-defense: target defense against sequentially arriving Dubins intruders.

The mathematics of the toolkit, in layers that import downward only::

    reach.params    GameParams: r_T, rho_T, rho_A, nu, omega_A, omega_D (validated)
      -> reach.dubins   closed-form Dubins times and paths; the TimeField contract
      -> reach.sets     reachable sets, holonomic baselines, dominance regions C
      -> reach.certify  path certificates, the guaranteed region G, breach search
      -> reach.game     the game's setting (both time fields, the head-on engagement),
                        r_D* under each reading, capture point, guarding arcs, the chain,
                        analyze, the simulator (Algorithm 1), the paper's assumptions

``ocp`` (CasADi minimum-time problems) plugs in wherever a :class:`TimeField` is expected;
``experiments`` runs studies and the CLI; ``paper_figures`` draws results.

Conventions: angles in radians, headings from +x counter-clockwise; lengths in the paper's
units; the defender's speed is 1. Every function says its frame (global, or the head-on
local frame with the target at the origin and the intruder arriving along +x).

Example
-------
>>> import reach
>>> a = reach.analyze(reach.GameParams.paper())
>>> round(a["head-on"].r_D, 4)
8.3333
"""

from reach.exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "reach.dubins": (
        "DubinsPath", "DubinsTimeField", "TimeField", "length_to_point", "length_to_pose",
        "path_of_length", "path_to_point", "path_to_pose", "time_to_point", "time_to_pose",
    ),
    "reach.game": (
        "Analysis", "AssumptionReport", "EngagementRadius", "HeadOnEngagement", "PAPER_READINGS",
        "READINGS", "ReadingResult", "TwoStateChain", "analyze", "check_assumptions",
        "engagement_radius", "head_on", "simulate",
    ),
    "reach.params": ("GameParams",),
    "reach.sets": ("DominanceRegion", "dominance_region", "reachable_boundary",),
})
