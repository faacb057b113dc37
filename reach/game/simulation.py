"""Trajectory-level simulation of the sequential game (the paper's Algorithm 1).

:func:`simulate` plays the games one after the other (:func:`reach.game.game_play.play_game`:
exact Dubins paths, events by root finding) under one reading's analysis and records them
(:mod:`reach.game.simulation_records`). Frame: global, target at the origin; times absolute,
with the defender's speed 1.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from reach.dubins.angles import wrap_to_pi
from reach.game.analysis import analyze
from reach.game.game_play import play_game
from reach.game.reading_result import ReadingResult
from reach.game.readings import HEAD_ON
from reach.game.simulation_records import CAPTURE_SIDES, Simulation
from reach.params import GameParams
from reach.params.arrivals import ArrivalModel

__all__ = ["simulate"]


def simulate(
    arrivals: ArrayLike,
    params: GameParams | None = None,
    reading: str = HEAD_ON,
    capture_side: str = "ccw",
    seed: int | np.random.Generator | None = 0,
    result: ReadingResult | None = None,
    drawn_from: ArrivalModel | None = None,
) -> Simulation:
    """Play the sequence of games for the given arrival angles (rad).

    Parameters
    ----------
    arrivals : array_like of float
        Arrival angles phi of the intruders, in order.
    params : GameParams, optional
        Default: the paper's.
    reading : str
        Reading of r_D* ('pointwise' or 'head-on').
    capture_side : str
        'ccw' (the paper's choice in its example), 'cw', or 'random' (seeded by ``seed``).
    seed : int or numpy.random.Generator or None
        Randomness of ``capture_side='random'``.
    result : ReadingResult, optional
        A precomputed analysis for ``reading`` (saves recomputing it per call); a
        ``ValueError`` when it was computed for other parameters than ``params``.
    drawn_from : ArrivalModel, optional
        The law ``arrivals`` were drawn from (:meth:`ArrivalModel.sample`), recorded in the
        result for its outputs; None when the angles were given.

    Returns
    -------
    Simulation
        The games (global frame; times with the defender's speed 1).

    Examples
    --------
    >>> from reach.game import simulate
    >>> from reach.params import GameParams
    >>> sim = simulate([1.1, 0.2, -2.0], GameParams.paper(), "head-on")  # the paper's Fig. 8
    >>> [g.outcome for g in sim.games]
    ['capture', 'capture', 'breach']
    """
    params = GameParams.paper() if params is None else params
    phis = np.asarray(arrivals, dtype=float).ravel()
    if not np.all(np.isfinite(phis)):
        raise ValueError("arrivals must be finite numbers (radians)")
    if capture_side not in CAPTURE_SIDES:
        raise ValueError(f"capture_side must be one of {', '.join(CAPTURE_SIDES)}, "
                         f"got {capture_side!r}")
    if result is not None and result.engagement is not None and result.engagement.params != params:
        raise ValueError("result was computed for other parameters than params")
    res = result if result is not None else analyze(params, reading)[reading]
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    xi_D = (0.0, 0.0, 0.0)
    t = 0.0
    games = []
    for i, phi in enumerate(phis):
        phi = wrap_to_pi(float(phi))
        rec, xi_D = play_game(params, res, i, phi, t, xi_D, capture_side, rng)
        games.append(rec)
        t = rec.t_end
    return Simulation(params=params, reading=reading, analysis=res, games=tuple(games),
                      capture_side=capture_side, drawn_from=drawn_from)
