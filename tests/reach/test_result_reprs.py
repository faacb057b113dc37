"""Every result type of reach.sets, reach.certify and reach.game prints in a few lines.

Each is built at the paper's parameters (small lattices and searches where the defaults are
slow), including the cases that make a result large: C with several loops, a reachable set
with two holes, a non-unique capture point with ranges, guarding arcs with several
intervals, a lattice of tens of thousands of states, a long curvature path, every reading.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from reach.certify import (
    DefenderModel,
    LatticeResolution,
    path_margin,
)
from reach.dubins import CurvaturePath, DubinsTimeField, path_to_point
from reach.game import (
    GUARANTEED,
    HEAD_ON,
    POINTWISE,
    Analysis,
    SearchOptions,
    TwoStateChain,
    analyze,
    analyze_guaranteed,
    check_assumptions,
    guarding_arc,
    head_on,
    head_on_breach,
    head_on_guaranteed,
)
from reach.params import GameParams
from reach.sets import apollonius_circle, holonomic_disk, reachable_boundary

P = GameParams.paper()
MAX_CHARS = 2000
MAX_LINES = 8


def _results():
    a = analyze(P)
    g = head_on_guaranteed(head_on(P, 25 / 3), LatticeResolution(0.15, 16))
    guaranteed = analyze_guaranteed(P, LatticeResolution(0.2, 16))
    everything = Analysis(P, {**a.readings, GUARANTEED: guaranteed})
    b = head_on_breach(head_on(P, 25 / 3), n_angles=30, n_headings=12, n_aims=4)
    report = check_assumptions(P, a, SearchOptions(n_shapes=2, n_refine=1, max_evals=3,
                                                   n_verify=1))
    point, head = a[POINTWISE], a[HEAD_ON]
    fD = DubinsTimeField(1.0, P.omega_D)
    rng = np.random.default_rng(0)
    long_path = CurvaturePath((20.0, 0.0, math.pi), tuple(rng.uniform(-1, 1, 400)),
                              tuple(rng.uniform(0.01, 0.1, 400)))
    two_holes = reachable_boundary((0.0, 0.0, 0.0), 6.3, 1.0, 1.0)
    many = guarding_arc((-3.89, -6.83, -1.45), 8.34, 14.56, P.omega_D)
    return {
        "GameParams": P,
        "Analysis": everything,
        "ReadingResult": point,
        "EngagementRadius": point.radius,
        "DominanceBoundary": point.boundary,
        "DominanceRegion": point.boundary.region,
        "Loop": point.boundary.loops[0],
        "ExtremePoint": point.boundary.closest_to((0.0, 0.0)),
        "HeadOnEngagement": head_on(P, 8.0),
        "CapturePoint (ranges)": point.capture,
        "CapturePoint": head.capture,
        "GuardingArc": head.arc_centre,
        "GuardingArc (intervals)": many,
        "TwoStateChain": head.chain,
        "ChainSample": TwoStateChain(0.4, 0.7).sample(500, 50, 0),
        "ReachableBoundary": two_holes,
        "BoundaryLoop": two_holes.loops[1],
        "BoundaryPiece": two_holes.loops[0].pieces[0],
        "Disk": holonomic_disk(np.zeros((50, 2)), np.ones(50), 1.0),
        "ApolloniusCircle": apollonius_circle(np.ones((40, 2)), (0.0, 0.0), 0.5),
        "GuaranteedRegion": g,
        "LatticeStates": g.states,
        "Anchors": g.field.anchors,
        "AnchorField": g.field,
        "LatticeTimings": g.timings,
        "LatticeResolution": g.resolution,
        "DefenderModel": DefenderModel.from_field(g.xi_D, fD),
        "BreachSearch": b,
        "BreachCandidate": b.best,
        "Margin": b.best.margin,
        "CurvaturePath": long_path,
        "Margin (long path)": path_margin(path_to_point((20.0, 0.0, math.pi), (0.0, 0.0),
                                                        P.R_A), P.nu, fD, (8.0, 0.0, 0.0)),
        "AssumptionReport": report,
        "Check": report["assumption1_as_worded"],
        "Witness": report["assumption1_as_worded"].witness,
        "SearchOptions": SearchOptions(),
    }


@pytest.fixture(scope="module")
def results():
    return _results()


@pytest.mark.slow
def test_the_large_cases_are_large(results):
    # the cases that would print long if the repr listed their arrays or intervals
    assert len(results["DominanceBoundary"].loops) >= 1
    assert results["DominanceBoundary"].vertices().shape[0] > 200
    assert results["GuaranteedRegion"].n_states > 10_000
    assert results["ReachableBoundary"].regime == "two-holes"
    assert not results["CapturePoint (ranges)"].unique and results["CapturePoint (ranges)"].ranges
    assert len(results["GuardingArc (intervals)"].intervals) >= 3
    assert set(results["Analysis"].readings) == {POINTWISE, HEAD_ON, GUARANTEED}


NAMES = (
    "GameParams", "Analysis", "ReadingResult", "EngagementRadius", "DominanceBoundary",
    "DominanceRegion", "Loop", "ExtremePoint", "HeadOnEngagement", "CapturePoint (ranges)",
    "CapturePoint", "GuardingArc", "GuardingArc (intervals)", "TwoStateChain", "ChainSample",
    "ReachableBoundary", "BoundaryLoop", "BoundaryPiece", "Disk", "ApolloniusCircle",
    "GuaranteedRegion", "LatticeStates", "Anchors", "AnchorField", "LatticeTimings",
    "LatticeResolution", "DefenderModel", "BreachSearch", "BreachCandidate", "Margin",
    "CurvaturePath", "Margin (long path)", "AssumptionReport", "Check", "Witness",
    "SearchOptions",
)


def test_every_result_type_is_listed(results):
    assert set(results) == set(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_result_prints_in_a_few_lines(results, name):
    text = repr(results[name])
    assert text.startswith(name.split(" (")[0] + "("), text[:200]
    assert len(text) < MAX_CHARS, len(text)
    assert text.count("\n") + 1 <= MAX_LINES, text
