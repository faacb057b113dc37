"""The game process on the defender's configuration, sampled directly (no grid, no kernel).

Each game draws an arrival angle from the arrival model and tests it against the guarding
arc of the defender's exact configuration (an angle, not a cell); a capture moves the
defender to the capture point's angle, a breach to the centre (the moves of
:mod:`reach.game.defender_chain`'s docstring, the simulator's). The mirror capture
point (``cw``) is played with the mirrored geometry itself (capture point at theta - delta,
arcs and beta reflected), not through the mirrored law the chain uses, so the two check each
other. Frame: global, angles in radians; percentages in [0, 100].
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from reach.game.chain_sampling import ChainSample
from reach.game.defender_chain import ConfigurationChain
from reach.params.arrivals import ArrivalModel

__all__ = ["configuration_outcomes", "sample_configuration_chain"]

TWO_PI = 2.0 * math.pi


def _inside(x: NDArray[np.float64], intervals) -> NDArray[np.bool_]:
    """Whether each angle ``x`` lies in the union of ``intervals`` (mod 2 pi)."""
    out = np.zeros(x.shape, dtype=bool)
    for lo, hi in intervals:
        out |= np.mod(x - lo, TWO_PI) <= hi - lo
    return out


def configuration_outcomes(chain: ConfigurationChain,
                           thetas: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Capture outcomes (trials x games) of the game process for given arrival angles.

    Parameters
    ----------
    chain : ConfigurationChain
        The game's geometry: its reference arcs, ``delta``, ``beta`` and ``side`` (its grid
        and kernel are not used).
    thetas : ndarray, shape (n_trials, n_games)
        Arrival angles (rad, global frame), one per game.

    Returns
    -------
    ndarray of bool, shape (n_trials, n_games)
        ``True`` where the intruder of that game is captured. Every trial starts at the
        centre with heading 0.
    """
    th = np.atleast_2d(np.asarray(thetas, dtype=float))
    sign = 1.0 if chain.side == "ccw" else -1.0
    circle_arc = (chain.arc_capture if sign > 0  # the mirror image of the capture config's arc
                  else tuple((-hi, -lo) for lo, hi in chain.arc_capture))
    on_circle = np.zeros(th.shape[0], dtype=bool)
    angle = np.zeros(th.shape[0])  # heading at the centre, or the capture point's angle
    out = np.empty(th.shape, dtype=bool)
    for g in range(th.shape[1]):
        t = th[:, g]
        rel = t - angle
        caught = np.where(on_circle, _inside(rel, circle_arc), _inside(rel, chain.arc_centre))
        out[:, g] = caught
        angle = np.where(caught, t + sign * chain.delta,
                         np.where(on_circle, angle + sign * chain.beta, angle))
        on_circle = caught
    return out


def sample_configuration_chain(chain: ConfigurationChain, n_games: int, n_trials: int,
                               rng: np.random.Generator | int | None = None,
                               arrivals: ArrivalModel | None = None) -> ChainSample:
    """Simulate the game process directly: ``n_trials`` runs of ``n_games`` games.

    Parameters
    ----------
    chain : ConfigurationChain
        The game's geometry (as :func:`configuration_outcomes`).
    n_games, n_trials : int
        Games per trial and trials, each >= 1.
    rng : numpy.random.Generator or int or None
        Random source; an int seeds ``numpy.random.default_rng``.
    arrivals : ArrivalModel, optional
        The law the angles are drawn from; default ``chain.arrivals``.

    Returns
    -------
    ChainSample
        Captures and per-trial cumulative capture percentages, shape (n_trials, n_games).

    Examples
    --------
    >>> from reach.game import analyze, configuration_chain
    >>> from reach.game.defender_chain_sampling import sample_configuration_chain
    >>> from reach.params.arrivals import ArrivalModel
    >>> chain = configuration_chain(analyze(reading="head-on")["head-on"],
    ...                             ArrivalModel.von_mises(0.0, 2.0), 64)
    >>> sample_configuration_chain(chain, 10, 4, rng=0).captures.shape
    (4, 10)
    """
    for name, v in (("n_games", n_games), ("n_trials", n_trials)):
        if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
    law = chain.arrivals if arrivals is None else arrivals
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    thetas = law.sample(int(n_trials) * int(n_games), gen).reshape(int(n_trials), int(n_games))
    caps = configuration_outcomes(chain, thetas)
    pct = 100.0 * np.cumsum(caps, axis=1) / np.arange(1, int(n_games) + 1)
    caps.flags.writeable = False
    pct.flags.writeable = False
    return ChainSample(captures=caps, percentage=pct)
