"""The four outcomes of a head-on engagement, classified over the engagement radius r.

Frame: the head-on local frame of :mod:`reach.game.setting` (target centre at the
origin, defender at (r, 0) heading 0, intruder at (r + rho_A, 0) heading pi); lengths in the
paper's units. The dominance region at radius r is C(r) = C(0) + (r, 0): both time fields are
translation invariant, so one boundary of C(0) serves every r (as in
:mod:`reach.game.analysis`).

For each r on a grid over [0, r_max], r_max = r_T + rho_T - rho_A:

- *breach possible*: under the ``pointwise`` reading, C(r) meets the target disk, i.e. r is
  not in the feasible set of :func:`reach.game.engagement.engagement_radius` (computed over
  all of C); under the ``head-on`` reading, the straight head-on meeting point lies inside
  the target (r < that reading's r_D*; every r when it is undefined);
- *escape possible*: C(r) reaches beyond the TSR boundary circle (the largest |x| over the
  boundary vertices of C(r) exceeds r_T + rho_T; the same under both readings).

The outcomes (:data:`OUTCOMES`): breach only = breach and not escape; escape only = escape
and not breach; capture only = neither; breach or escape = both.

:func:`classify_outcomes` gives the classification over a grid (:class:`OutcomeScan`);
:func:`outcome_examples` picks one radius per outcome, the midpoint of the longest run of
grid radii in it (:class:`OutcomeExamples`, what the paper's Fig. 4 draws). When no radius
produces an outcome with the given parameters, the TSR width rho_T is reduced step by step
(C does not depend on it) until one does; such parameters need not satisfy the paper's
assumptions.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.game.engagement import head_on_radius, pointwise_radius
from reach.game.readings import PAPER_READINGS, POINTWISE, normalize_reading
from reach.game.setting import engagement_of
from reach.params import GameParams
from reach.sets import DominanceBoundary, ExtremePoint, true_runs

__all__ = [
    "BREACH_ONLY",
    "BREACH_OR_ESCAPE",
    "CAPTURE_ONLY",
    "ESCAPE_ONLY",
    "OUTCOMES",
    "RADIUS_STEP",
    "RHO_T_FALLBACK",
    "OutcomeExample",
    "OutcomeExamples",
    "OutcomeScan",
    "classify_outcomes",
    "outcome_examples",
]

BREACH_ONLY = "breach only"  #: A breach is possible, an escape is not.
ESCAPE_ONLY = "escape only"  #: An escape is possible, a breach is not.
CAPTURE_ONLY = "capture only"  #: Neither a breach nor an escape is possible.
BREACH_OR_ESCAPE = "breach or escape"  #: Both a breach and an escape are possible.
OUTCOMES: tuple[str, ...] = (BREACH_ONLY, ESCAPE_ONLY, CAPTURE_ONLY, BREACH_OR_ESCAPE)
"""The four outcomes, in the order the paper shows them."""

RADIUS_STEP = 0.005
"""Grid step of the engagement radii scanned by :func:`outcome_examples` (length)."""

RHO_T_FALLBACK: tuple[float, ...] = (18.0, 16.0, 14.0, 12.0, 10.0, 8.0, 6.0, 5.0, 4.0)
"""TSR widths tried in turn (length) for an outcome the given parameters never produce."""

_CHUNK = 512  # radii per block of the farthest-vertex computation (memory: CHUNK x vertices)


@dataclass(frozen=True, kw_only=True)
class OutcomeScan:
    """The classification of the head-on engagement over a grid of radii, one reading.

    Attributes
    ----------
    params : GameParams
    reading : str
        ``pointwise`` or ``head-on`` (:mod:`reach.game.readings`).
    radii : ndarray, shape (n,)
        Engagement radii r (length), increasing.
    breach, escape : ndarray of bool, shape (n,)
        Whether a breach (an escape) is possible at each radius (module docstring).
    """

    params: GameParams
    reading: str
    radii: NDArray[np.float64]
    breach: NDArray[np.bool_]
    escape: NDArray[np.bool_]

    def mask(self, outcome: str) -> NDArray[np.bool_]:
        """Which radii have ``outcome`` (one of :data:`OUTCOMES`).

        Raises
        ------
        ValueError
            For a name that is not an outcome; the message lists them.
        """
        if outcome == BREACH_ONLY:
            return self.breach & ~self.escape
        if outcome == ESCAPE_ONLY:
            return self.escape & ~self.breach
        if outcome == CAPTURE_ONLY:
            return ~self.breach & ~self.escape
        if outcome == BREACH_OR_ESCAPE:
            return self.breach & self.escape
        raise ValueError(f"outcome must be one of {', '.join(OUTCOMES)}; got {outcome!r}")

    def runs(self, outcome: str) -> list[tuple[float, float]]:
        """The maximal runs of consecutive grid radii with ``outcome``, as (first, last)
        radius pairs (length), in increasing r."""
        return [(float(self.radii[k[0]]), float(self.radii[k[-1]]))
                for k in true_runs(self.mask(outcome))]

    def __repr__(self) -> str:
        counts = ", ".join(f"{name}: {int(self.mask(name).sum())}" for name in OUTCOMES)
        return (f"OutcomeScan(reading={self.reading!r}, {len(self.radii)} radii in "
                f"[{self.radii[0]:.4g}, {self.radii[-1]:.4g}]; {counts})")


@dataclass(frozen=True, kw_only=True)
class OutcomeExample:
    """One engagement that shows an outcome.

    Attributes
    ----------
    outcome : str
        One of :data:`OUTCOMES`.
    params : GameParams
        The parameters it holds for (rho_T possibly reduced, module docstring).
    r : float
        The engagement radius (length): the midpoint of the longest run of grid radii with
        this outcome.
    interval : tuple of float
        The first and last grid radius of that run (length).
    closest, farthest : ExtremePoint
        The points of C(r) closest to and farthest from the target centre, refined on the
        boundary (local frame at radius r; ``closest.inside`` when C(r) holds the centre).
    """

    outcome: str
    params: GameParams
    r: float
    interval: tuple[float, float]
    closest: ExtremePoint
    farthest: ExtremePoint

    @property
    def clearance(self) -> float:
        """min |x| over C(r) (length): 0 when C(r) holds the target centre."""
        return 0.0 if self.closest.inside else self.closest.distance

    def __repr__(self) -> str:
        return (f"OutcomeExample({self.outcome!r}, r={self.r:.4g} in [{self.interval[0]:.4g}, "
                f"{self.interval[1]:.4g}], rho_T={self.params.rho_T:g}, "
                f"min|x|={self.clearance:.4g}, max|x|={self.farthest.distance:.4g})")


@dataclass(frozen=True, kw_only=True)
class OutcomeExamples:
    """One engagement per outcome under one reading (what the paper's Fig. 4 draws).

    Attributes
    ----------
    reading : str
    params : GameParams
        The parameters asked for (an example may hold for a smaller rho_T).
    base : DominanceBoundary
        C(0), the dominance region at the head-on configuration with r = 0 (local frame).
    meeting_offset : float or None
        How far ahead of the defender (along +x) the two agents meet running straight at
        each other (length), from the head-on reading; None when that reading is undefined.
    examples : Mapping of str to OutcomeExample
        By outcome, in the order of :data:`OUTCOMES`; an outcome no radius produces (even
        with the reduced rho_T) is missing.
    """

    reading: str
    params: GameParams
    base: DominanceBoundary
    meeting_offset: float | None
    examples: Mapping[str, OutcomeExample]

    def __repr__(self) -> str:
        found = ", ".join(f"{k}: r={v.r:.4g}" for k, v in self.examples.items()) or "none"
        return f"OutcomeExamples(reading={self.reading!r}, {found})"


def _farthest_vertex(base: DominanceBoundary, radii: NDArray[np.float64]) -> NDArray[np.float64]:
    """max |v + (r, 0)| over the boundary vertices v of C(0), for each r (length)."""
    v = base.vertices()
    out = np.empty(len(radii))
    for i in range(0, len(radii), _CHUNK):
        r = radii[i:i + _CHUNK, None]
        out[i:i + _CHUNK] = np.sqrt(((v[None, :, 0] + r) ** 2 + v[None, :, 1] ** 2).max(axis=1))
    return out


def _paper_reading(reading: str) -> str:
    reading = normalize_reading(reading)
    if reading not in PAPER_READINGS:
        raise ValueError(f"the outcomes are classified under {', '.join(PAPER_READINGS)}; "
                         f"got {reading!r}")
    return reading


def classify_outcomes(params: GameParams, reading: str, base: DominanceBoundary,
                      radii: ArrayLike) -> OutcomeScan:
    """Classify the head-on engagement at each radius (see the module docstring).

    Parameters
    ----------
    params : GameParams
    reading : str
        ``pointwise`` or ``head-on`` (``head_on`` accepted).
    base : DominanceBoundary
        C(0) for ``params`` (local frame), e.g. :func:`reach.game.analysis.base_boundary`.
    radii : array_like of float
        Engagement radii r (length), increasing.

    Returns
    -------
    OutcomeScan
        Whether a breach and an escape are possible at each radius.

    Raises
    ------
    ValueError
        For a reading other than the paper's two.

    See Also
    --------
    reach.game.outcome_examples : One example radius per outcome.

    Examples
    --------
    >>> from reach.game import base_boundary, classify_outcomes
    >>> from reach.params import GameParams
    >>> p = GameParams.paper()
    >>> scan = classify_outcomes(p, 'head-on', base_boundary(p), [4.0, 15.0, 25.0])
    >>> scan.breach.tolist(), scan.escape.tolist()
    ([True, False, False], [False, False, True])
    """
    reading = _paper_reading(reading)
    rs = np.asarray(radii, dtype=float)
    if reading == POINTWISE:
        er = pointwise_radius(engagement_of(params), base)
        free = np.zeros(len(rs), dtype=bool)
        for lo, hi in er.feasible_set:
            free |= (rs >= lo) & (rs <= hi)
        breach = ~free
    else:
        er = head_on_radius(engagement_of(params))
        breach = rs < er.r_D if er.r_D is not None else np.ones(len(rs), dtype=bool)
    escape = _farthest_vertex(base, rs) > params.r_spawn
    return OutcomeScan(params=params, reading=reading, radii=rs, breach=breach, escape=escape)


def _shifted(point: ExtremePoint, r: float) -> ExtremePoint:
    """An extreme point of C(0) about (-r, 0), moved to the frame of C(r) (centre origin)."""
    x, y = point.point
    return ExtremePoint((x + r, y), point.distance, (0.0, 0.0), inside=point.inside)


def _example(outcome: str, params: GameParams, base: DominanceBoundary,
             run: tuple[float, float], r: float) -> OutcomeExample:
    # C(r) seen from the origin is C(0) seen from (-r, 0)
    return OutcomeExample(outcome=outcome, params=params, r=r, interval=run,
                          closest=_shifted(base.closest_to((-r, 0.0)), r),
                          farthest=_shifted(base.farthest_from((-r, 0.0)), r))


def outcome_examples(params: GameParams, reading: str, base: DominanceBoundary, *,
                     step: float = RADIUS_STEP,
                     rho_T_fallback: Sequence[float] = RHO_T_FALLBACK) -> OutcomeExamples:
    """One engagement radius per outcome: the midpoint of its longest run of grid radii.

    Parameters
    ----------
    params : GameParams
    reading : str
        ``pointwise`` or ``head-on``.
    base : DominanceBoundary
        C(0) for ``params`` (local frame). C does not depend on rho_T, so it serves the
        reduced widths as well.
    step : float
        Grid step of the radii over [0, r_max] (length).
    rho_T_fallback : sequence of float
        TSR widths tried in turn (those not above rho_A are skipped) while an outcome is
        missing.

    Returns
    -------
    OutcomeExamples

    See Also
    --------
    reach.game.classify_outcomes : The classification over a grid of radii.

    Examples
    --------
    >>> from reach.game import base_boundary, outcome_examples
    >>> from reach.params import GameParams
    >>> p = GameParams.paper()
    >>> ex = outcome_examples(p, 'head-on', base_boundary(p))
    >>> sorted(ex.examples)
    ['breach only', 'breach or escape', 'capture only', 'escape only']
    """
    reading = _paper_reading(reading)
    chosen: dict[str, OutcomeExample] = {}
    for rho_T in (params.rho_T, *rho_T_fallback):
        if len(chosen) == len(OUTCOMES):
            break
        if rho_T <= params.rho_A:
            continue
        p = params.replace(rho_T=rho_T)
        scan = classify_outcomes(p, reading, base,
                                 np.arange(0.0, p.r_max + step / 2, step))
        for outcome in OUTCOMES:
            if outcome in chosen:
                continue
            runs = true_runs(scan.mask(outcome))
            if runs:
                k = max(runs, key=len)
                run = (float(scan.radii[k[0]]), float(scan.radii[k[-1]]))
                chosen[outcome] = _example(outcome, p, base, run, float(scan.radii[k].mean()))
    er = head_on_radius(engagement_of(params))
    meet = None if er.r_D is None else er.closest_point[0] - er.r_D
    return OutcomeExamples(reading=reading, params=params, base=base, meeting_offset=meet,
                           examples={k: chosen[k] for k in OUTCOMES if k in chosen})
