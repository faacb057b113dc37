"""The analysis under an arrival model: the readings as :func:`~reach.game.analyze` gives
them, and per reading the chain on the defender's configuration under the model.

The readings, capture point and guarding arcs do not depend on the law of the arrival angle,
so they are computed once (an :class:`~reach.game.Analysis`) and the model enters only the
chain (:mod:`reach.game.defender_chain`). Frame: global, angles in radians; percentages in
[0, 100].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reach.game.analysis import Analysis, analyze
from reach.game.defender_chain import DEFAULT_GRID, ConfigurationChain, configuration_chain
from reach.game.setting import HeadOnEngagement
from reach.params import GameParams
from reach.params.arrivals import UNIFORM, ArrivalModel

__all__ = ["GAMES", "DensityAnalysis", "analyze_arrivals", "with_arrivals"]

GAMES = 100  #: Games of the percentage curve kept per reading.


@dataclass(frozen=True)
class DensityAnalysis:
    """An analysis and, per reading, its chain under an arrival model.

    Attributes
    ----------
    analysis : Analysis
        The readings (unchanged by the model).
    arrivals : ArrivalModel
        The law of the arrival angle.
    chains : dict of str to ConfigurationChain or None
        Per reading, the chain on the defender's configuration; None where it is undefined
        (see ``notes``).
    notes : dict of str to str
        Per reading without a chain, why.
    percentages : dict of str to numpy.ndarray
        Per reading with a chain, the expected capture percentage after n = 1..games games
        (read-only; start-of-game indexing).
    """

    analysis: Analysis
    arrivals: ArrivalModel
    chains: dict[str, ConfigurationChain | None]
    notes: dict[str, str]
    percentages: dict[str, NDArray[np.float64]]

    @property
    def params(self) -> GameParams:
        """The parameters analysed."""
        return self.analysis.params

    def __repr__(self) -> str:
        cells = ", ".join(f"{k}: " + ("-" if c is None else f"{c.percentage_inf:.6g} %")
                          for k, c in self.chains.items())
        return f"DensityAnalysis({self.arrivals.describe()}; percentage(inf) {cells})"


def with_arrivals(analysis: Analysis, arrivals: ArrivalModel, n_grid: int = DEFAULT_GRID,
                  side: str = "ccw", games: int = GAMES) -> DensityAnalysis:
    """The chains of an existing analysis under ``arrivals``.

    Parameters
    ----------
    analysis : Analysis
        The readings' results.
    arrivals : ArrivalModel
        The law of the arrival angle.
    n_grid : int
        Cells on the capture circle (:data:`reach.game.defender_chain.DEFAULT_GRID`).
    side : str
        The capture point the intruder takes: ``ccw`` (the simulator's default) or ``cw``.
    games : int
        The percentage curve's length (games).

    Returns
    -------
    DensityAnalysis

    Examples
    --------
    >>> from reach.game import analyze, with_arrivals
    >>> from reach.params.arrivals import ArrivalModel
    >>> a = with_arrivals(analyze(reading="head-on"), ArrivalModel.von_mises(0.0, 2.0), 1024)
    >>> round(float(a.percentages["head-on"][1]), 2)  # percentage(2)
    89.86
    """
    chains: dict[str, ConfigurationChain | None] = {}
    notes: dict[str, str] = {}
    for name, res in analysis.readings.items():
        if res.p1 == 0.0:
            chains[name] = None
            notes[name] = "p1* = 0 from every heading: no intruder is ever captured"
            continue
        try:
            chains[name] = configuration_chain(res, arrivals, n_grid, side)
        except ValueError as exc:
            chains[name] = None
            notes[name] = str(exc)
    curves = {}
    for name, chain in chains.items():
        if chain is not None:
            curves[name] = chain.percentage(games)
            curves[name].flags.writeable = False
    return DensityAnalysis(analysis, arrivals, chains, notes, curves)


def analyze_arrivals(game: GameParams | HeadOnEngagement | None = None,
                     reading: str = "both", arrivals: ArrivalModel = UNIFORM,
                     n_grid: int = DEFAULT_GRID, side: str = "ccw") -> DensityAnalysis:
    """:func:`~reach.game.analyze` under ``reading``, then each reading's chain under
    ``arrivals``.

    Parameters
    ----------
    game : GameParams or HeadOnEngagement, optional
        As :func:`~reach.game.analyze` (default: the paper's parameters).
    reading : str
        As :func:`~reach.game.analyze`.
    arrivals : ArrivalModel
        The law of the arrival angle (default: the paper's uniform law).
    n_grid, side
        As :func:`with_arrivals`.

    Returns
    -------
    DensityAnalysis

    Examples
    --------
    >>> from reach.game import analyze_arrivals
    >>> from reach.params.arrivals import ArrivalModel
    >>> a = analyze_arrivals(reading="head-on", arrivals=ArrivalModel.von_mises(0.0, 2.0))
    >>> round(a.chains["head-on"].percentage_inf, 4)
    84.9448
    """
    return with_arrivals(analyze(game, reading), arrivals, n_grid, side)
