"""The paper's game: r_D* under each reading, capture point, guarding arcs, the chain.

Frame: the head-on local frame (:mod:`reach.game.setting`) unless a function says global;
lengths in the paper's units, times with the defender's speed 1, angles in radians.

- :mod:`~reach.game.setting`: the game's setting, built once: the parameters' two time
  fields and the :class:`HeadOnEngagement` at a radius (C, t_A; :meth:`HeadOnEngagement.at`
  moves it); :mod:`~reach.game.certified`: G and the breach search at an engagement;
- :mod:`~reach.game.readings`: the registry of readings; :mod:`~reach.game.reading_result`:
  :class:`ReadingResult`, everything under one reading;
- :mod:`~reach.game.engagement`: r_D* under the ``pointwise`` and ``head-on`` readings;
- :mod:`~reach.game.guaranteed_reading`: r_D* under the ``guaranteed`` reading;
- :mod:`~reach.game.capture`: the intruder's capture-point problem;
- :mod:`~reach.game.guarding`: the guarding arc theta_G;
- :mod:`~reach.game.markov`: the two-state Markov chain of consecutive games, and
  :mod:`~reach.game.chain_sampling` the game process simulated directly;
  :mod:`~reach.game.defender_chain`: the chain on the defender's configuration under
  any arrival model (:mod:`reach.params.arrivals`), and
  :mod:`~reach.game.density_analysis` the analysis under one;
- :mod:`~reach.game.pipeline`, :mod:`~reach.game.analysis`: everything for one reading,
  and :func:`analyze` for all;
- :mod:`~reach.game.simulation`: :func:`simulate`, the paper's Algorithm 1 with exact
  trajectories (one game: :mod:`~reach.game.game_play`; the records:
  :mod:`~reach.game.simulation_records`);
- :mod:`~reach.game.assumptions`: the paper's assumptions and the exact conditions
  (:mod:`~reach.game.checks` one check; :mod:`~reach.game.as_worded` the search behind
  Assumption 1 as worded; :mod:`~reach.game.capture_checks` the checks at the capture
  point); angle wrapping for arrays is :func:`reach.dubins.wrap_angles`.
"""

from reach.exports import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(__name__, {
    "reach.game.analysis": ("Analysis", "analyze", "analyze_reading", "base_boundary",
                            "paper_reading",),
    "reach.game.as_worded": ("SearchOptions", "as_worded_check",),
    "reach.game.assumptions": (
        "AssumptionReport", "TOUCH_TOL", "assumption2_check", "assumption2_sides",
        "check_assumptions",
    ),
    "reach.game.capture_checks": ("return_time",),
    "reach.game.capture": ("CapturePoint", "capture_point",),
    "reach.game.certified": ("check_engagement", "head_on_breach", "head_on_guaranteed",),
    "reach.game.chain_sampling": ("ChainSample", "outcomes_from_uniforms", "sample_chain",),
    "reach.game.checks": ("Check", "Witness",),
    "reach.game.defender_chain": ("ConfigurationChain", "configuration_chain",),
    "reach.game.density_analysis": ("DensityAnalysis", "analyze_arrivals", "with_arrivals",),
    "reach.game.engagement": ("EngagementRadius", "engagement_radius", "head_on_radius",
                              "pointwise_radius",),
    "reach.game.guaranteed_reading": ("analyze_guaranteed", "guaranteed_engagement_radius",),
    "reach.game.guarding": ("GuardingArc", "engagement_time", "guarding_arc",
                            "guarding_arc_unchecked",),
    "reach.game.markov": ("INDEXINGS", "Indexing", "TwoStateChain",),
    "reach.game.outcomes": (
        "BREACH_ONLY", "BREACH_OR_ESCAPE", "CAPTURE_ONLY", "ESCAPE_ONLY", "OUTCOMES",
        "OutcomeExample", "OutcomeExamples", "OutcomeScan", "RADIUS_STEP", "RHO_T_FALLBACK",
        "classify_outcomes", "outcome_examples",
    ),
    "reach.game.pipeline": ("reading_from_radius",),
    "reach.game.reading_result": ("ReadingResult",),
    "reach.game.game_play": ("play_game",),
    "reach.dubins.angles": ("wrap_to_pi",),
    "reach.game.simulation": ("simulate",),
    "reach.game.simulation_records": ("CAPTURE_SIDES", "GameRecord", "Simulation",),
    "reach.game.setting": ("HeadOnEngagement", "defender_field", "engagement_of", "head_on",
                           "intruder_field",),
    "reach.game.readings": (
        "GUARANTEED", "HEAD_ON", "PAPER_READINGS", "POINTWISE", "READINGS", "READING_GROUPS",
        "normalize_reading", "reading_slug", "resolve_readings",
    ),
})
