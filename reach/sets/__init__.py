"""Sets built on time fields: reachable sets, holonomic baselines, dominance regions.

Frame: whatever frame the configurations are given in (global, or the head-on local frame of
:mod:`reach.game.setting`); lengths in the paper's units, times with the defender's speed 1,
angles in radians. The sets take time fields and configurations, never the game's
parameters: :mod:`reach.game.setting` builds those.

- :mod:`~reach.sets.reachable`: the reachable set of a Dubins vehicle in time T (exact
  boundary from the CS/CC families, whose closed-form pieces and regimes are
  :mod:`~reach.sets.reachable_pieces`); :mod:`~reach.sets.holonomic`: the holonomic disk
  and Apollonius baselines;
- :mod:`~reach.sets.dominance`: the intruder's dominance region C = {t_A <= t_D};
- :mod:`~reach.sets.contour`, :mod:`~reach.sets.horns`: grid contouring and the horns
  cut in at the agents;
- :mod:`~reach.sets.target_clearance`: engagement radii at which a set moved along the head-on
  axis misses the target.
"""

from reach.exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "reach.sets.contour": ("Loop", "bisect_segments", "grid_loops", "vertex_normals",),
    "reach.sets.dominance": (
        "DominanceBoundary", "DominanceRegion", "ExtremePoint", "MAX_GRID_POINTS",
        "ResolutionError", "dominance_region",
    ),
    "reach.sets.target_clearance": (
        "disk_reach", "free_radii", "interval_complement", "touching_candidates", "true_runs",
    ),
    "reach.sets.holonomic": ("ApolloniusCircle", "Disk", "apollonius_circle", "holonomic_disk",),
    "reach.sets.reachable": (
        "BoundaryLoop", "BoundaryPiece", "ReachableBoundary", "in_reachable_set",
        "reachable_boundary",
    ),
    "reach.sets.reachable_pieces": ("L_FRONTS_MEET", "L_HOLES_END",),
})
