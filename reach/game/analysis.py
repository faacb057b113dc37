"""The whole pipeline in one call: r_D*, capture point, guarding arcs, Markov chain.

For each reading of r_D* (:data:`reach.game.readings.READINGS`) the rest of the pipeline is
run on that reading's r_D* and t_A*, so the effect of the paper's shortcut is visible end to
end. Frame of every boundary: the head-on local frame at the engagement.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from reach.game.certified import check_engagement
from reach.game.engagement import head_on_radius, pointwise_radius
from reach.game.guaranteed_reading import analyze_guaranteed
from reach.game.pipeline import reading_from_radius
from reach.game.reading_result import ReadingResult
from reach.game.readings import GUARANTEED, HEAD_ON, POINTWISE, normalize_reading, resolve_readings
from reach.game.setting import HeadOnEngagement, engagement_of
from reach.params import GameParams
from reach.sets.contour import Loop
from reach.sets.dominance import DominanceBoundary

__all__ = ["Analysis", "analyze", "analyze_reading", "base_boundary"]


@dataclass(frozen=True)
class Analysis:
    """Results of :func:`analyze` for one parameter set.

    Attributes
    ----------
    params : GameParams
        The parameters analysed.
    readings : dict of str to ReadingResult
        One result per reading, keyed by the registry's names
        (:data:`reach.game.readings.READINGS`); ``analysis["head_on"]`` also works.
    """

    params: GameParams
    readings: dict[str, ReadingResult]

    def __getitem__(self, reading: str) -> ReadingResult:
        name = normalize_reading(reading)
        if name not in self.readings:
            raise KeyError(f"reading {name!r} was not analysed; this analysis has "
                           f"{', '.join(self.readings)} (analyze(..., reading='all') has all)")
        return self.readings[name]

    def __repr__(self) -> str:
        lines = [f"Analysis({self.params!r},"]
        lines += [f"  {r!r}," for r in self.readings.values()]
        return "\n".join(lines) + "\n)"


def base_boundary(game: GameParams | HeadOnEngagement) -> DominanceBoundary:
    """C at the head-on configuration with r = 0 (local frame). C at radius r is this set
    translated by (r, 0), so one boundary serves every reading.

    Parameters
    ----------
    game : GameParams or HeadOnEngagement
        The game's parameters, or an engagement whose time fields are used.

    Returns
    -------
    DominanceBoundary
        The boundary loops of C(0) in the head-on local frame (lengths).

    See Also
    --------
    reach.game.head_on : The head-on engagement at any radius.

    Examples
    --------
    >>> from reach.game import base_boundary
    >>> from reach.params import GameParams
    >>> b = base_boundary(GameParams.paper())
    >>> round(b.closest_to((0.0, 0.0)).distance, 4)  # C(0) holds the centre
    0.0
    """
    return engagement_of(game).at(0.0).region("local").boundary()


def analyze_reading(
    game: GameParams | HeadOnEngagement, reading: str, base: DominanceBoundary | None = None
) -> ReadingResult:
    """Run the pipeline for one of the paper's readings (``pointwise`` or ``head-on``).

    Parameters
    ----------
    game : GameParams or HeadOnEngagement
        The game's parameters, or an engagement whose time fields are used.
    reading : str
        ``pointwise`` or ``head-on``.
    base : DominanceBoundary, optional
        :func:`base_boundary` of ``game``, computed when not given.

    Returns
    -------
    ReadingResult
        r_D*, t_A*, the capture point, guarding arcs, p1*, p2* and the chain for the
        reading (:meth:`ReadingResult.undefined` when r_D* is undefined).

    Raises
    ------
    ValueError
        For ``guaranteed`` (:func:`reach.game.analyze_guaranteed`) or a name that is not a
        reading.

    See Also
    --------
    reach.game.analyze : Several readings at once.

    Examples
    --------
    >>> from reach.game import analyze_reading
    >>> from reach.params import GameParams
    >>> res = analyze_reading(GameParams.paper(), 'head-on')
    >>> round(res.r_D, 4), round(res.t_A, 4), round(res.percentage_inf, 2)
    (8.3333, 23.3333, 66.62)
    """
    reading = normalize_reading(reading)
    if reading not in (POINTWISE, HEAD_ON):
        raise ValueError(f"reading must be {POINTWISE!r} or {HEAD_ON!r} here, got {reading!r} "
                         "(the guaranteed reading is reach.game.analyze_guaranteed)")
    engagement = engagement_of(game)
    return paper_reading(engagement, reading,
                         base_boundary(engagement) if base is None else base)


def paper_reading(engagement: HeadOnEngagement, reading: str,
                  base: DominanceBoundary) -> ReadingResult:
    """:func:`analyze_reading` for a reading name already checked (``pointwise`` or
    ``head-on``, the registry's spelling) and the base boundary C(0) of ``engagement``.

    Parameters
    ----------
    engagement : HeadOnEngagement
        The game's engagement at any radius (its fields are used).
    reading : str
        :data:`reach.game.readings.POINTWISE` or :data:`reach.game.readings.HEAD_ON`.
    base : DominanceBoundary
        C at r = 0 (local frame) of ``engagement``'s fields.

    Returns
    -------
    ReadingResult
        As :func:`analyze_reading`.
    """
    notes = []
    rad = pointwise_radius(engagement, base) if reading == POINTWISE else head_on_radius(engagement)
    if rad.r_D is None:
        notes.append(f"r_D* undefined: {rad.note}")
        return ReadingResult.undefined(reading, rad, notes)
    at_r = engagement.at(rad.r_D)
    return reading_from_radius(at_r, reading, rad, _translated(base, at_r), notes)


def _translated(b0: DominanceBoundary, eng: HeadOnEngagement) -> DominanceBoundary:
    shift = [eng.r, 0.0]
    loops = tuple(Loop(lp.vertices + shift, lp.residual) for lp in b0.loops)
    return DominanceBoundary(eng.region("local"), loops, b0.spacing)


def analyze(game: GameParams | HeadOnEngagement | None = None, reading: str = "both", *,
            on_reading: Callable[[str], object] | None = None) -> Analysis:
    """Run the analysis under ``reading``.

    The game's setting is built once: both time fields, then the head-on engagement at each
    radius the readings visit (:meth:`reach.game.HeadOnEngagement.at`).

    Parameters
    ----------
    game : GameParams or HeadOnEngagement, optional
        The game's parameters, or an engagement whose time fields are used (e.g. fields of
        another model). Default: the paper's simulation values.
    reading : str
        'pointwise', 'head-on', 'guaranteed', 'both' (pointwise and head-on, the default:
        the two readings of the paper's definition) or 'all' (the three; the guaranteed
        reading runs lattice searches and takes tens of seconds).
    on_reading : callable, optional
        Called with each reading's name as its analysis starts (e.g. a progress bar).

    Returns
    -------
    Analysis

    See Also
    --------
    reach.game.analyze_reading : One reading.
    reach.game.analyze_guaranteed : The guaranteed reading.
    reach.game.check_assumptions : The paper's assumptions on the analysis.

    Examples
    --------
    >>> from reach.game import analyze
    >>> a = analyze()  # the paper's parameters, both readings
    >>> for name, res in a.readings.items():
    ...     print(name, round(res.r_D, 4), round(res.p1, 3), round(res.p2, 3))
    pointwise 22.643 0.0 0.0
    head-on 8.3333 1.0 0.499
    """
    engagement = engagement_of(GameParams.paper() if game is None else game).at(0.0)
    names = resolve_readings(reading)
    if GUARANTEED in names:
        check_engagement(engagement)  # refuses holonomic agents before any work
    b0 = base_boundary(engagement)
    out = {}
    for name in names:
        if on_reading is not None:
            on_reading(name)
        if name == GUARANTEED:
            out[name] = analyze_guaranteed(engagement)
        else:
            out[name] = paper_reading(engagement, name, b0)
    return Analysis(engagement.params, out)
