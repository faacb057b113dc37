"""The readings of r_D*: one registry of their names, and the per-reading result.

- ``pointwise``: r_D* as the paper defines it, over the whole dominance region C with exact
  Dubins times (:mod:`reach.game.engagement`);
- ``head-on``: only the straight head-on meeting point kept out of the target, which the
  paper's printed r_D* = 8.33 and t_A* = 23.33 follow (:mod:`reach.game.engagement`);
- ``guaranteed``: beyond the paper, the smallest radius at which the breach search found no
  certified breach (:mod:`reach.game.guaranteed_reading`): a lower bound on any radius at
  which capture could be guaranteed, for the parameters' capture radius (point capture by
  default).

Everything that names a reading (``analyze``, the CLI choices, the sweep, the figures) takes
the names from here; the per-reading result is :class:`reach.game.reading_result.ReadingResult`.
"""

from __future__ import annotations

__all__ = [
    "GUARANTEED",
    "HEAD_ON",
    "PAPER_READINGS",
    "POINTWISE",
    "READINGS",
    "READING_GROUPS",
    "normalize_reading",
    "reading_slug",
    "resolve_readings",
]

POINTWISE = "pointwise"  #: r_D* over the whole dominance region C, exact Dubins times.
HEAD_ON = "head-on"  #: r_D* keeping only the straight head-on meeting point off the target.
GUARANTEED = "guaranteed"  #: Smallest radius with no certified breach (beyond the paper).

READINGS: tuple[str, ...] = (POINTWISE, HEAD_ON, GUARANTEED)
"""Every reading of r_D*, in the order results are reported."""

PAPER_READINGS: tuple[str, ...] = (POINTWISE, HEAD_ON)
"""The two readings of the paper's own definition (fast: no lattice search)."""

READING_GROUPS: dict[str, tuple[str, ...]] = {"both": PAPER_READINGS, "all": READINGS}
"""Names that stand for several readings."""

_ALIASES = {"head_on": HEAD_ON}


def normalize_reading(name: str) -> str:
    """The registry's spelling of one reading (``head_on`` is accepted as ``head-on``).

    Parameters
    ----------
    name : str
        A reading's name or alias.

    Returns
    -------
    str
        One of :data:`READINGS`.

    Raises
    ------
    ValueError
        For a name that is not a reading; the message lists the valid ones.

    See Also
    --------
    reach.game.resolve_readings : Readings and groups.
    reach.game.reading_slug : A reading as an identifier.

    Examples
    --------
    >>> from reach.game import normalize_reading
    >>> normalize_reading('head_on')
    'head-on'
    """
    name = _ALIASES.get(name, name)
    if name not in READINGS:
        raise ValueError(f"reading must be one of {', '.join(READINGS)}; got {name!r}")
    return name


def resolve_readings(name: str) -> tuple[str, ...]:
    """The readings a name stands for: one reading, or a group (``both``, ``all``).

    Parameters
    ----------
    name : str
        A reading (or alias) or a group name of :data:`READING_GROUPS`.

    Returns
    -------
    tuple of str
        The readings, in the order of :data:`READINGS`.

    Raises
    ------
    ValueError
        For an unknown name; the message lists the readings and the groups.

    See Also
    --------
    reach.game.normalize_reading : One reading's spelling.

    Examples
    --------
    >>> from reach.game import resolve_readings
    >>> resolve_readings('both'), resolve_readings('pointwise')
    (('pointwise', 'head-on'), ('pointwise',))
    """
    if name in READING_GROUPS:
        return READING_GROUPS[name]
    try:
        return (normalize_reading(name),)
    except ValueError:
        raise ValueError(
            f"reading must be one of {', '.join((*READINGS, *READING_GROUPS))}; got {name!r}"
        ) from None


def reading_slug(reading: str) -> str:
    """The reading's name as an identifier, as in the names of the assumption checks
    (``head-on`` -> ``head_on``).

    Parameters
    ----------
    reading : str
        A reading of :data:`READINGS`.

    Returns
    -------
    str
        ``reading`` with ``-`` replaced by ``_``.

    See Also
    --------
    reach.game.normalize_reading : The registry's spelling.

    Examples
    --------
    >>> from reach.game import reading_slug
    >>> reading_slug('head-on')
    'head_on'
    """
    return reading.replace("-", "_")
