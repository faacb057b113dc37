"""The two-state Markov chain of the sequential game and its capture percentage.

Model (paper, Section "Analysis of the Game"). Before each game (one intruder) the defender
is in one of two states:

* ``S1`` (index 0): at the target centre. The intruder is captured with probability ``p1``
  (the defender then ends on the capture circle, ``S2``); otherwise it breaches and the
  defender stays in ``S1``.
* ``S2`` (index 1): on the capture circle. The intruder is captured with probability ``p2``
  (the defender stays in ``S2``); otherwise it breaches and the defender resets to ``S1``.

The defender is in ``S1`` before game 1. Hence "captured in game i" and "in S2 after game i"
are the same event, and the probability that intruder ``i`` is captured is
``q_i = p^T eta_{i-1} = eta_i(2)`` with ``eta_k`` the state distribution after ``k`` games
(``eta_0 = [1, 0]``).

Indexing of the paper's Lemma
-----------------------------
The Lemma states ``percentage(n) = 100/n * sum_{i=1}^n p^T eta_i`` with (Remark)
``eta_i = M^i [1, 0]^T``, the distribution *at the end of* game ``i``. The intruder of game
``i`` meets the defender in the state it had at the *start* of game ``i``, i.e. after game
``i-1``, so the expected number of captures after ``n`` games is
``E[c_n] = sum_{i=1}^n p^T eta_{i-1} = sum_{i=1}^n eta_i(2)``.
The Lemma's sum is the same sum shifted one game ahead (its ``n = 1`` value is the capture
probability of the *second* intruder, ``p^T M [1, 0]^T``, not ``p1``). The slip is in the
proof: from the (correct) recursion ``E[c_{n+1}] = E[c_n] + p^T eta_n`` and ``c_0 = 0`` one
gets ``E[c_n] = sum_{i=0}^{n-1} p^T eta_i``; the paper writes ``sum_{i=1}^n``. A direct
Monte Carlo of the game process (:mod:`reach.game.chain_sampling`) agrees with the
start-of-game indexing and rejects the literal one (see ``tests/reach/game/test_markov.py``).
``percentage(n, indexing="start-of-game")`` is the correct value (default);
``indexing="paper"`` reproduces the Lemma literally. Both have the same limit
``percentage_inf``.

The paper's figure (Fig. "markovfig") labels the self-loop of ``S1`` with ``p1*`` and the
edge ``S1 -> S2`` with ``1 - p1*``; the text and the Remark's matrix say the opposite
(``S1 -> S2`` with probability ``p1*``). The text and matrix are what is implemented.

Closed forms
------------
With ``lambda = p2 - p1`` (the second eigenvalue of the transition matrix) and
``d = 1 - lambda = 1 + p1 - p2``::

    eta_n(2) = p1 * G_n,        G_n = sum_{j=0}^{n-1} lambda^j = (1 - lambda^n) / d
    E[c_n]   = p1 * H_n,        H_n = sum_{i=1}^{n} G_i       = (n - lambda * G_n) / d
    paper:  sum_{i=1}^n p^T eta_i = p1 * (H_{n+1} - 1)
    percentage(inf) = 100 * p^T eta* = 100 * p1 / d

evaluated without cancellation when ``d`` is small (``expm1``/``log1p`` for ``G_n``, a
binomial series for ``H_n`` when ``n d < 1e-2``), and with ``G_n = n`` when ``d = 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.game.chain_sampling import ChainSample, sample_chain
from reach.params import check_probability

__all__ = ["INDEXINGS", "Indexing", "TwoStateChain"]

#: How the Lemma's sum is indexed: ``start-of-game`` (correct) or ``paper`` (as printed).
Indexing = Literal["start-of-game", "paper"]
INDEXINGS: tuple[str, ...] = ("start-of-game", "paper")  #: The values of :data:`Indexing`.

# Below this value of n * d the closed form of H_n loses digits to cancellation; a short
# alternating binomial series is used instead (its terms shrink by a factor < n d / 3).
_SERIES_ND = 1e-2
_SERIES_TERMS = 12


def _game_counts(name: str, n: ArrayLike, minimum: int) -> NDArray[np.float64]:
    """Validate integer-valued counts ``>= minimum``; return them as a float array."""
    arr = np.asarray(n)
    if arr.dtype == np.bool_ or not (
        np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)
    ):
        raise ValueError(f"{name} must be integer-valued, got {n!r}")
    f = arr.astype(float)
    if not np.all(np.isfinite(f)):
        raise ValueError(f"{name} must be finite, got {n!r}")
    if not np.all(f == np.floor(f)):
        raise ValueError(f"{name} must be integer-valued, got {n!r}")
    if not np.all(f >= minimum):
        raise ValueError(f"{name} must be >= {minimum}, got {n!r}")
    if np.any(f > 2.0**53):
        raise ValueError(f"{name} must be <= 2**53, got {n!r}")
    return f


def _out(x: NDArray[np.float64], scalar: bool) -> float | NDArray[np.float64]:
    return float(x) if scalar else x


@dataclass(frozen=True)
class TwoStateChain:
    """The defender's two-state Markov chain (``S1`` = target centre, ``S2`` = capture circle).

    Parameters
    ----------
    p1 : float
        Capture probability of an intruder when the defender starts the game at the target
        centre (``S1``); the paper's ``p1*``. In [0, 1].
    p2 : float
        Capture probability when the defender starts the game on the capture circle
        (``S2``); the paper's ``p2*``. In [0, 1].

    Raises
    ------
    ValueError
        If ``p1`` or ``p2`` is not a finite real number in [0, 1] (the message names it).

    See Also
    --------
    reach.game.sample_chain : The same process, sampled.
    reach.game.analyze : The analysis that gives p1* and p2*.

    Notes
    -----
    State index 0 is ``S1``, index 1 is ``S2``. The chain starts in ``S1`` before game 1.
    Game counts ``n`` may be scalars or arrays (integer-valued); results broadcast over them.
    See the module docstring for the indexing of the paper's Lemma.

    Examples
    --------
    >>> from reach.game import TwoStateChain
    >>> chain = TwoStateChain(1.0, 0.499)
    >>> round(chain.percentage(1), 2), round(chain.percentage(10), 2)
    (100.0, 68.84)
    >>> round(chain.percentage_inf, 2)
    66.62
    """

    p1: float
    p2: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "p1", check_probability("p1", self.p1))
        object.__setattr__(self, "p2", check_probability("p2", self.p2))

    # ------------------------------------------------------------------ structure
    @property
    def p(self) -> NDArray[np.float64]:
        """The capture-probability vector ``[p1, p2]`` (the paper's bold ``p``)."""
        return np.array([self.p1, self.p2])

    @property
    def second_eigenvalue(self) -> float:
        """``lambda = p2 - p1``, the transition matrix's eigenvalue other than 1."""
        return self.p2 - self.p1

    @property
    def _d(self) -> float:
        # 1 - lambda = 1 + p1 - p2, formed as (1 - p2) + p1 so that it is exact when tiny.
        return (1.0 - self.p2) + self.p1

    @property
    def transition_matrix(self) -> NDArray[np.float64]:
        """Row-stochastic transition matrix ``P[i, j] = P(next state j | state i)``.

        Returns
        -------
        numpy.ndarray, shape (2, 2)
            ``[[1 - p1, p1], [1 - p2, p2]]``: rows are the from-state (``S1``, ``S2``),
            columns the to-state. Row distributions propagate as ``eta_{n+1} = eta_n @ P``.
        """
        return np.array([[1.0 - self.p1, self.p1], [1.0 - self.p2, self.p2]])

    @property
    def transition_matrix_paper(self) -> NDArray[np.float64]:
        """The paper's column-stochastic matrix ``M = P^T`` (Remark).

        Returns
        -------
        numpy.ndarray, shape (2, 2)
            ``[[1 - p1, 1 - p2], [p1, p2]]``: columns are the from-state, so column
            distributions propagate as ``eta_{n+1} = M @ eta_n``.
        """
        return self.transition_matrix.T.copy()

    @property
    def is_irreducible(self) -> bool:
        """True iff each state is reachable from the other (``p1 > 0`` and ``p2 < 1``)."""
        return self.p1 > 0.0 and self.p2 < 1.0

    @property
    def stationary(self) -> NDArray[np.float64]:
        """The stationary distribution ``eta*`` (as ``[P(S1), P(S2)]``).

        Returns
        -------
        numpy.ndarray, shape (2,)
            ``[(1 - p2) / (1 + p1 - p2), p1 / (1 + p1 - p2)]`` (the paper's Remark), the
            unique solution of ``eta* P = eta*`` whenever it is unique, i.e. unless
            ``p1 = 0`` and ``p2 = 1``. In that case both states are absorbing, every
            distribution is stationary, and the value returned is the one reached from the
            start state ``S1``: ``[1, 0]``. In general the value is the Cesaro limit of the
            state distribution started from ``S1``; it is also the ordinary limit except for
            ``p1 = 1, p2 = 0`` (period 2, the distribution alternates between ``[1, 0]``
            and ``[0, 1]``; ``eta* = [1/2, 1/2]``).
        """
        d = self._d
        if d == 0.0:
            return np.array([1.0, 0.0])
        return np.array([(1.0 - self.p2) / d, self.p1 / d])

    # ------------------------------------------------------------------ closed forms
    def _geometric(self, n: NDArray[np.float64]) -> NDArray[np.float64]:
        """``G_n = sum_{j=0}^{n-1} lambda^j`` (so that ``eta_n(2) = p1 G_n``)."""
        lam, d = self.second_eigenvalue, self._d
        if d == 0.0:
            return n.copy()
        if d < 1.0:  # lambda > 0: avoid the cancellation in 1 - lambda^n
            return -np.expm1(n * math.log1p(-d)) / d
        return (1.0 - np.power(lam, n)) / d

    def _cumulative_geometric(self, n: NDArray[np.float64]) -> NDArray[np.float64]:
        """``H_n = sum_{i=1}^{n} G_i`` (so that ``E[c_n] = p1 H_n``)."""
        lam, d = self.second_eigenvalue, self._d
        if d == 0.0:
            return n * (n + 1.0) / 2.0
        closed = np.atleast_1d((n - lam * self._geometric(n)) / d)
        small = np.atleast_1d(n * d < _SERIES_ND)
        if lam > 0.0 and np.any(small):
            # H_n = sum_{k>=1} (-1)^(k+1) C(n+1, k+1) d^(k-1), a finite alternating series.
            ns = np.atleast_1d(n)[small]
            term = ns * (ns + 1.0) / 2.0
            total = term.copy()
            for k in range(1, _SERIES_TERMS):
                term = -term * (ns - k) / (k + 2) * d
                total += term
            closed[small] = total
        return closed.reshape(np.shape(n))

    def state_distribution(self, n: ArrayLike) -> NDArray[np.float64]:
        """Distribution of the state after ``n`` games (at the start of game ``n + 1``).

        Parameters
        ----------
        n : int or array_like of int
            Number of games played, ``>= 0``; ``n = 0`` gives the start state ``[1, 0]``.

        Returns
        -------
        numpy.ndarray, shape ``np.shape(n) + (2,)``
            ``[P(S1), P(S2)]`` after ``n`` games, i.e. the paper's ``eta_n = M^n [1, 0]^T``.
        """
        nn = _game_counts("n", n, 0)
        q = self.p1 * self._geometric(nn)
        return np.stack([1.0 - q, q], axis=-1)

    def capture_probability(self, i: ArrayLike) -> float | NDArray[np.float64]:
        """Probability that the ``i``-th intruder (game ``i``, 1-based) is captured.

        Parameters
        ----------
        i : int or array_like of int
            Game index, ``>= 1``.

        Returns
        -------
        float or numpy.ndarray
            ``p^T eta_{i-1} = eta_i(2)``; ``p1`` for ``i = 1``.
        """
        ii = _game_counts("i", i, 1)
        return _out(self.p1 * self._geometric(ii), np.ndim(i) == 0)

    def expected_captures(
        self, n: ArrayLike, indexing: Indexing = "start-of-game"
    ) -> float | NDArray[np.float64]:
        """Expected number of captures after ``n`` games, ``E[c_n]``.

        Parameters
        ----------
        n : int or array_like of int
            Number of games, ``>= 1``.
        indexing : {"start-of-game", "paper"}
            ``"start-of-game"`` (correct): ``sum_{i=1}^n p^T eta_{i-1}``.
            ``"paper"``: the Lemma literally, ``sum_{i=1}^n p^T eta_i`` with
            ``eta_i = M^i [1, 0]^T``.

        Returns
        -------
        float or numpy.ndarray
            Same shape as ``n``.
        """
        nn = _game_counts("n", n, 1)
        if indexing == "start-of-game":
            c = self.p1 * self._cumulative_geometric(nn)
        elif indexing == "paper":
            # sum_{i=1}^n p^T eta_i = sum_{i=2}^{n+1} eta_i(2) = p1 (H_{n+1} - G_1), G_1 = 1.
            c = self.p1 * (self._cumulative_geometric(nn + 1.0) - 1.0)
        else:
            raise ValueError(f"indexing must be one of {INDEXINGS}, got {indexing!r}")
        return _out(c, np.ndim(n) == 0)

    def percentage(
        self, n: ArrayLike, indexing: Indexing = "start-of-game"
    ) -> float | NDArray[np.float64]:
        """Expected capture percentage after ``n`` games, ``100 E[c_n] / n``.

        Parameters
        ----------
        n : int or array_like of int
            Number of games, ``>= 1``. Vectorized (closed form, no loop over ``n``).
        indexing : {"start-of-game", "paper"}
            ``"start-of-game"`` (default, correct; matches a Monte Carlo of the game) or
            ``"paper"`` (the Lemma's formula taken literally, shifted one game ahead).

        Returns
        -------
        float or numpy.ndarray
            Percentage in [0, 100], same shape as ``n``.

        Raises
        ------
        ValueError
            If ``n`` is not integer-valued and ``>= 1``, or ``indexing`` is unknown.
        """
        nn = _game_counts("n", n, 1)
        c = np.asarray(self.expected_captures(nn, indexing), dtype=float)
        return _out(100.0 * c / nn, np.ndim(n) == 0)

    @property
    def percentage_inf(self) -> float:
        """``lim_{n -> inf} percentage(n) = 100 p^T eta* = 100 p1 / (1 + p1 - p2)``.

        The same for both indexings (they differ by ``O(1/n)``); 0 when ``p1 = 0``
        (including the reducible case ``p1 = 0, p2 = 1``, where the chain stays in ``S1``).
        """
        d = self._d
        return 0.0 if d == 0.0 else 100.0 * self.p1 / d

    def sample(
        self,
        n_games: int,
        n_trials: int,
        rng: np.random.Generator | int | None = None,
    ) -> ChainSample:
        """Monte Carlo of the game process; see :func:`reach.game.chain_sampling.sample_chain`."""
        return sample_chain(self.p1, self.p2, n_games, n_trials, rng)
