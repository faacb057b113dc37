"""The game process simulated directly: a Monte Carlo of consecutive games.

Each game draws one uniform u: the intruder is captured iff u < p1 (the defender at the
target centre, ``S1``) or u < p2 (on the capture circle, ``S2``); a capture puts the
defender in ``S2``, a breach in ``S1``; the first game starts in ``S1``. This is the process
itself, not the chain's matrix (:class:`reach.game.markov.TwoStateChain`), so it checks the
chain's closed forms independently. Probabilities are dimensionless, percentages in [0, 100].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reach.params import check_probability

__all__ = ["ChainSample", "outcomes_from_uniforms", "run_chain", "sample_chain"]


def _readonly(a: NDArray) -> NDArray:
    a.flags.writeable = False
    return a


@dataclass(frozen=True, eq=False)
class ChainSample:
    """Result of :func:`sample_chain` (arrays are read-only).

    Attributes
    ----------
    captures : numpy.ndarray of bool, shape (n_trials, n_games)
        ``captures[t, i]``: intruder ``i + 1`` of trial ``t`` was captured (equivalently, the
        defender is on the capture circle after that game).
    percentage : numpy.ndarray of float, shape (n_trials, n_games)
        Per-trial cumulative capture percentage: ``percentage[t, k]`` is ``100 c / (k + 1)``
        with ``c`` the number of captures in the first ``k + 1`` games of trial ``t``.
    """

    captures: NDArray[np.bool_]
    percentage: NDArray[np.float64]

    def __repr__(self) -> str:
        t, n = self.captures.shape
        return (f"ChainSample({t} trials x {n} games, mean percentage after {n} games "
                f"{float(self.mean()[-1]):.6g})")

    @property
    def n(self) -> NDArray[np.int64]:
        """Game counts ``1..n_games`` matching the columns."""
        return np.arange(1, self.captures.shape[1] + 1)

    def mean(self) -> NDArray[np.float64]:
        """Monte Carlo estimate of ``percentage(n)`` for ``n = 1..n_games``."""
        return self.percentage.mean(axis=0)

    def standard_error(self) -> NDArray[np.float64]:
        """Standard error of :meth:`mean` (sample std with ``ddof=1`` over ``sqrt(trials)``).

        Zero if there is a single trial.
        """
        t = self.percentage.shape[0]
        if t < 2:
            return np.zeros(self.percentage.shape[1])
        return self.percentage.std(axis=0, ddof=1) / math.sqrt(t)


def run_chain(u: NDArray[np.float64], p1: float, p2: float) -> NDArray[np.bool_]:
    """Capture outcomes of the game process driven by uniforms ``u`` (trials x games).

    Game ``i`` captures iff ``u[:, i] < p_s`` with ``s`` the state before the game (``S1``
    before game 0, then ``S2`` iff game ``i - 1`` captured). Each game maps the previous
    outcome ``x`` to ``f_i(x) = (u_i < p1)`` if ``x = 0`` else ``(u_i < p2)``: a constant,
    the identity or the negation. The outcome of game ``i`` is then the value of the last
    constant map at or before ``i`` (0, the start state, if none) flipped once per negation
    since it -- a forward fill and a cumulative sum, with no loop over games.

    Parameters
    ----------
    u : ndarray of float, shape (n_trials, n_games)
        Uniform draws in [0, 1), one per game.
    p1, p2 : float
        Capture probabilities with the defender in ``S1`` (target centre) and in ``S2``
        (capture circle); not validated here.

    Returns
    -------
    ndarray of bool, shape (n_trials, n_games)
        ``True`` where the intruder of that game is captured.
    """
    a = u < p1  # outcome if the defender starts the game in S1
    b = u < p2  # outcome if it starts in S2
    n_games = u.shape[1]
    idx = np.arange(n_games, dtype=np.int64 if n_games > 2**31 - 2 else np.int32)
    last = np.where(a == b, idx, idx.dtype.type(-1))
    np.maximum.accumulate(last, axis=1, out=last)
    has = last >= 0
    at = np.where(has, last, 0)
    x = np.take_along_axis(b, at, axis=1) & has
    neg = a & ~b  # only possible when p1 > p2
    if p1 > p2 and neg.any():
        cn = np.cumsum(neg, axis=1, dtype=idx.dtype)
        flips = cn - np.where(has, np.take_along_axis(cn, at, axis=1), 0)
        x ^= (flips & 1).astype(bool)
    return x


def outcomes_from_uniforms(u: NDArray[np.float64], p1: float, p2: float) -> NDArray[np.bool_]:
    """Capture outcomes (trials x games) of the game process driven by uniforms ``u`` in [0, 1).

    Game ``i`` captures iff ``u[:, i] < p_s``, ``s`` the state before it (``S1`` first).

    Parameters
    ----------
    u : array_like of float, shape (n_trials, n_games) or (n_games,)
        Uniform draws in [0, 1); a 1-D array is one trial.
    p1, p2 : float
        Capture probabilities in ``S1`` and ``S2``, each checked to lie in [0, 1].

    Returns
    -------
    ndarray of bool, shape (n_trials, n_games)
        ``True`` where the intruder of that game is captured.

    See Also
    --------
    reach.game.sample_chain : With its own random numbers.

    Examples
    --------
    >>> import numpy as np
    >>> from reach.game import outcomes_from_uniforms
    >>> outcomes_from_uniforms(np.array([[0.1, 0.9, 0.2]]), 1.0, 0.5).tolist()
    [[True, False, True]]
    """
    u = np.atleast_2d(np.asarray(u, dtype=float))
    return run_chain(u, check_probability("p1", p1), check_probability("p2", p2))


def sample_chain(
    p1: float,
    p2: float,
    n_games: int,
    n_trials: int,
    rng: np.random.Generator | int | None = None,
) -> ChainSample:
    """Simulate the game process directly: ``n_trials`` independent runs of ``n_games``.

    Each run starts with the defender at the target centre (``S1``). In every game one
    uniform draw ``u`` decides the intruder: captured iff ``u < p1`` (defender in ``S1``)
    or ``u < p2`` (defender in ``S2``); a capture puts the defender in ``S2``, a breach in
    ``S1``. This is the process itself, not the chain's matrix, so it checks
    :meth:`TwoStateChain.percentage` independently.

    Parameters
    ----------
    p1, p2 : float
        Capture probabilities from ``S1`` and ``S2``, each in [0, 1].
    n_games : int
        Games (intruders) per trial, ``>= 1``.
    n_trials : int
        Independent trials, ``>= 1``.
    rng : numpy.random.Generator or int or None
        Random source; an int seeds ``numpy.random.default_rng``.

    Returns
    -------
    ChainSample
        Capture booleans, shape ``(n_trials, n_games)``, and the per-trial cumulative
        capture-percentage curves of the same shape.

    Raises
    ------
    ValueError
        For probabilities outside [0, 1] or non-positive counts (the message names them).

    See Also
    --------
    reach.game.TwoStateChain : The chain's expected percentages.

    Notes
    -----
    Vectorized over both trials and games (no Python loop over games): about 10^6 arrivals
    in a few tens of milliseconds.

    Examples
    --------
    >>> from reach.game import sample_chain
    >>> s = sample_chain(1.0, 0.5, n_games=200, n_trials=50, rng=0)
    >>> s.captures.shape
    (50, 200)
    """
    p1 = check_probability("p1", p1)
    p2 = check_probability("p2", p2)
    counts = {}
    for name, value in (("n_games", n_games), ("n_trials", n_trials)):
        if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
            raise ValueError(f"{name} must be an integer, got {value!r}")
        if value < 1:
            raise ValueError(f"{name} must be >= 1, got {value}")
        counts[name] = int(value)
    gen = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    u = gen.random((counts["n_trials"], counts["n_games"]))
    captures = run_chain(u, p1, p2)
    n = np.arange(1, counts["n_games"] + 1, dtype=float)
    pct = np.cumsum(captures, axis=1, dtype=float)
    pct *= 100.0 / n
    return ChainSample(captures=_readonly(captures), percentage=_readonly(pct))
