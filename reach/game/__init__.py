"""The paper's game: r_D* under each reading, capture point, guarding arcs, the chain.

Frame: the head-on local frame (:mod:`reach.sets.head_on`) unless a function says global;
lengths in the paper's units, times with the defender's speed 1, angles in radians.

- :mod:`~reach.game.readings`: the registry of readings; :mod:`~reach.game.reading_result`:
  :class:`ReadingResult`, everything under one reading;
- :mod:`~reach.game.engagement`: r_D* under the ``pointwise`` and ``head-on`` readings;
- :mod:`~reach.game.guaranteed_reading`: r_D* under the ``guaranteed`` reading;
- :mod:`~reach.game.capture`: the intruder's capture-point problem;
- :mod:`~reach.game.guarding`: the guarding arc theta_G;
- :mod:`~reach.game.markov`: the two-state Markov chain of consecutive games;
- :mod:`~reach.game.pipeline`, :mod:`~reach.game.analysis`: everything for one reading,
  and :func:`analyze` for all;
- :mod:`~reach.game.assumptions`: the paper's assumptions and the exact conditions.
"""

from reach.game.analysis import Analysis, analyze, analyze_reading, base_boundary
from reach.game.assumptions import (
    TOUCH_TOL,
    AssumptionReport,
    Check,
    SearchOptions,
    Witness,
    assumption2_sides,
    check_assumptions,
    reading_slug,
    return_time,
    rho_hat,
)
from reach.game.capture import CapturePoint, capture_point
from reach.game.engagement import EngagementRadius, engagement_radius
from reach.game.guaranteed_reading import analyze_guaranteed, guaranteed_engagement_radius
from reach.game.guarding import GuardingArc, engagement_time, guarding_arc
from reach.game.markov import (
    INDEXINGS,
    ChainSample,
    Indexing,
    TwoStateChain,
    outcomes_from_uniforms,
    sample_chain,
)
from reach.game.pipeline import reading_from_radius
from reach.game.reading_result import ReadingResult
from reach.game.readings import (
    GUARANTEED,
    HEAD_ON,
    PAPER_READINGS,
    POINTWISE,
    READING_GROUPS,
    READINGS,
    normalize_reading,
    resolve_readings,
)

__all__ = [
    "GUARANTEED",
    "HEAD_ON",
    "INDEXINGS",
    "PAPER_READINGS",
    "POINTWISE",
    "READINGS",
    "READING_GROUPS",
    "TOUCH_TOL",
    "Analysis",
    "AssumptionReport",
    "CapturePoint",
    "ChainSample",
    "Check",
    "EngagementRadius",
    "GuardingArc",
    "Indexing",
    "ReadingResult",
    "SearchOptions",
    "TwoStateChain",
    "Witness",
    "analyze",
    "analyze_guaranteed",
    "analyze_reading",
    "assumption2_sides",
    "base_boundary",
    "capture_point",
    "check_assumptions",
    "engagement_radius",
    "engagement_time",
    "guaranteed_engagement_radius",
    "guarding_arc",
    "normalize_reading",
    "outcomes_from_uniforms",
    "reading_from_radius",
    "reading_slug",
    "resolve_readings",
    "return_time",
    "rho_hat",
    "sample_chain",
]
