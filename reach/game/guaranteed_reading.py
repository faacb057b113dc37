"""The ``guaranteed`` reading of r_D*: the first head-on radius at which the breach search
found no certified breach, and the paper's pipeline at that radius.

What is computed is the smallest head-on engagement radius whose guaranteed region G
(:mod:`reach.certify.guaranteed`, found by a lattice search) misses the target disk: the
smallest radius at which the search found no certified breach. That is a lower bound on any
radius at which capture could be guaranteed, not a proof that capture is guaranteed there;
and the certificates are for the capture radius of the parameters
(:data:`reach.params.CERTIFICATE_STATEMENT`; the default 0 is point capture, the paper's
model). Frame: the head-on local frame (:mod:`reach.game.setting`).
"""

from __future__ import annotations

import numpy as np

from reach.certify.guaranteed import DEFAULT_RESOLUTION, GuaranteedRegion, LatticeResolution
from reach.game.certified import head_on_guaranteed
from reach.game.engagement import EngagementRadius, radius_from_free_radii
from reach.game.pipeline import reading_from_radius
from reach.game.reading_result import ReadingResult
from reach.game.readings import GUARANTEED
from reach.game.setting import HeadOnEngagement, engagement_of
from reach.params import GameParams
from reach.sets.target_clearance import first_free_radius

__all__ = ["analyze_guaranteed", "guaranteed_engagement_radius"]


NOTE_LOWER_BOUND = (
    "; the smallest head-on radius at which the breach search found no certified breach: "
    "a lower bound on any radius where capture could be guaranteed, for {capture}")
"""What the guaranteed r_D* is and is not, in every note that reports it; ``{capture}`` is
the parameters' :func:`~reach.params.capture_condition`."""


def guaranteed_engagement_radius(
    game: GameParams | HeadOnEngagement,
    resolution: LatticeResolution = DEFAULT_RESOLUTION,
    region: GuaranteedRegion | None = None,
    tol: float = 1e-8,
) -> EngagementRadius:
    """r_D* under the ``guaranteed`` reading: the smallest head-on engagement radius r in
    [0, r_max] whose guaranteed region G misses the target disk.

    G at radius r is G at radius 0 translated by (r, 0) (both agents move along the axis
    together; local frame), so one lattice at r = 0 serves every r: the disk of radius r_T
    about the origin meets G(r) iff the disk about (-r, 0) meets G(0). Each boundary vertex
    y of G(0) blocks r in [-y1 - w, -y1 + w], w = sqrt(r_T^2 - y2^2), the centre lying in G
    blocks r, and r_D* is the first free radius; it is then refined on G's boundary by
    maximizing -y1 + sqrt(r_T^2 - y2^2) with the anchor field (the touching point;
    :func:`reach.sets.target_clearance.first_free_radius`, as the pointwise reading).

    Parameters
    ----------
    game : GameParams or HeadOnEngagement
        The game's parameters, or an engagement whose time fields are used.
    resolution : LatticeResolution
    region : GuaranteedRegion, optional
        G at the head-on configuration with r = 0 (local frame); computed when not given.
    tol : float
        Tolerance of the refinement along the boundary (length).

    Returns
    -------
    reach.game.engagement.EngagementRadius
        Reading ``guaranteed``; ``closest_point`` is the touching point in the local frame
        at r_D*; ``feasible_set`` the radii whose G misses the target (ends other than r_D*
        to the boundary's accuracy).

    See Also
    --------
    reach.game.analyze_guaranteed : The analysis under this reading.
    reach.game.engagement_radius : The paper's readings.

    Examples
    --------
    >>> from reach.certify import LatticeResolution
    >>> from reach.game import guaranteed_engagement_radius
    >>> from reach.params import GameParams
    >>> coarse = LatticeResolution(spacing=0.25, headings=16)  # fast, approximate
    >>> rad = guaranteed_engagement_radius(GameParams.paper(), coarse)
    >>> rad.r_D > 25.0 / 3.0  # well beyond the head-on reading's
    True
    """
    engagement = engagement_of(game)
    params = engagement.params
    if region is None:
        region = head_on_guaranteed(engagement.at(0.0), resolution)
    rT, rmax = params.r_T, params.r_max
    h = region.spacing

    def margin(pt):
        return float(region.certified_margin(np.asarray(pt, float)[None])[0][0])

    first = first_free_radius([lp.vertices for lp in region.loops if not lp.is_hole], rT, h,
                              region.contains, margin, rmax, 1, tol)
    note = ("G from the lattice search with the anchor field "
            f"({resolution.label()})"
            + NOTE_LOWER_BOUND.format(capture=params.capture_condition))

    def touching(r0: float):
        if first.point is None:
            return np.array([-r0 + rT, 0.0]), r0
        return first.point, max(first.radius, r0)

    return radius_from_free_radii(
        GUARANTEED, params, first.free, touching, note,
        note + "; no head-on radius in [0, r_max] keeps G off the target")


def analyze_guaranteed(
    game: GameParams | HeadOnEngagement | None = None,
    resolution: LatticeResolution = DEFAULT_RESOLUTION,
    region: GuaranteedRegion | None = None,
) -> ReadingResult:
    """The analysis pipeline under the ``guaranteed`` reading of r_D*.

    r_D* is :func:`guaranteed_engagement_radius`: the smallest head-on engagement radius at
    which the intruder has no certified (open-loop, positive-margin) breach. It is a lower
    bound on any radius at which the defender can guarantee a capture, and at most the
    pointwise r_D* (G is a subset of C). The rest of the pipeline is the paper's, unchanged,
    at that r_D* and t_A*: the capture point solves the paper's capture-point problem on the
    boundary of C at the engagement (the paper's model of the full-information phase, where
    the intruder picks where on dC it is met), then the guarding arcs and the Markov chain.
    Note that at this r_D* C still meets the target (r_D* < pointwise r_D*): the capture
    point answers "where would the meeting be", not "can the intruder be kept out".

    Parameters
    ----------
    game : GameParams or HeadOnEngagement, optional
        The game's parameters, or an engagement whose time fields are used. Default: the
        paper's simulation values.
    resolution : LatticeResolution
        Resolution of the lattice breach search behind G.
    region : GuaranteedRegion, optional
        G at the head-on configuration with r = 0 (local frame); computed when not given.

    Returns
    -------
    reach.game.analysis.ReadingResult
        Reading ``guaranteed``, ``boundary`` the boundary of C at r_D* (local frame).

    See Also
    --------
    reach.game.guaranteed_engagement_radius : Its r_D*.
    reach.game.analyze : The paper's readings.

    Examples
    --------
    >>> from reach.certify import LatticeResolution
    >>> from reach.game import analyze_guaranteed
    >>> from reach.params import GameParams
    >>> coarse = LatticeResolution(spacing=0.25, headings=16)  # fast, approximate
    >>> res = analyze_guaranteed(GameParams.paper(), coarse)
    >>> res.reading, res.p1
    ('guaranteed', 0.0)
    """
    engagement = engagement_of(GameParams.paper() if game is None else game)
    rad = guaranteed_engagement_radius(engagement, resolution, region)
    notes = [
        "capture point: the paper's capture-point problem on dC at the guaranteed r_D*; "
        "C meets the target there (only certified breaches count under this reading)"
    ]
    if rad.r_D is None:
        notes.append(f"r_D* undefined: {rad.note}")
        return ReadingResult.undefined(GUARANTEED, rad, notes)
    at_r = engagement.at(rad.r_D)
    return reading_from_radius(at_r, GUARANTEED, rad, at_r.region("local").boundary(), notes)
