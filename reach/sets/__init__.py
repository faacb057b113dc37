"""Sets built on time fields: reachable sets, holonomic baselines, dominance regions.

Frame: whatever frame the configurations are given in (global, or the head-on local frame
of :mod:`~reach.sets.head_on`); lengths in the paper's units, times with the defender's
speed 1, angles in radians.

- :mod:`~reach.sets.reachable`: the reachable set of a Dubins vehicle in time T (exact
  boundary from the CS/CC families) and the holonomic disk / Apollonius baselines;
- :mod:`~reach.sets.dominance`: the intruder's dominance region C = {t_A <= t_D};
- :mod:`~reach.sets.contour`, :mod:`~reach.sets.horns`: grid contouring and the horns
  cut in at the agents;
- :mod:`~reach.sets.head_on`: the head-on engagement configuration;
- :mod:`~reach.sets.free_radii`: engagement radii at which a set moved along the head-on
  axis misses the target.
"""

from reach.sets.contour import Loop, bisect_segments, grid_loops
from reach.sets.dominance import (
    MAX_GRID_POINTS,
    DominanceBoundary,
    DominanceRegion,
    ExtremePoint,
    ResolutionError,
    dominance_region,
)
from reach.sets.free_radii import (
    disk_reach,
    free_radii,
    interval_complement,
    touching_candidates,
    true_runs,
)
from reach.sets.head_on import HeadOnEngagement, head_on, r_max, time_to_engagement
from reach.sets.reachable import (
    L_FRONTS_MEET,
    L_HOLES_END,
    ApolloniusCircle,
    BoundaryLoop,
    BoundaryPiece,
    Disk,
    ReachableBoundary,
    apollonius_circle,
    holonomic_disk,
    in_reachable_set,
    reachable_boundary,
)

__all__ = [
    "L_FRONTS_MEET",
    "L_HOLES_END",
    "MAX_GRID_POINTS",
    "ApolloniusCircle",
    "BoundaryLoop",
    "BoundaryPiece",
    "Disk",
    "DominanceBoundary",
    "DominanceRegion",
    "ExtremePoint",
    "HeadOnEngagement",
    "Loop",
    "ReachableBoundary",
    "ResolutionError",
    "apollonius_circle",
    "bisect_segments",
    "disk_reach",
    "dominance_region",
    "free_radii",
    "grid_loops",
    "head_on",
    "holonomic_disk",
    "in_reachable_set",
    "interval_complement",
    "r_max",
    "reachable_boundary",
    "time_to_engagement",
    "touching_candidates",
    "true_runs",
]
