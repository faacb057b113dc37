"""The game as a Markov chain on the defender's configuration, for any arrival model.

Under the paper's uniform arrivals only |theta_G| matters, so two states suffice
(:class:`~reach.game.markov.TwoStateChain`). Under another law of the arrival angle
(:class:`~reach.params.arrivals.ArrivalModel`) the defender's angle matters too. By the
game's rotational symmetry a configuration is one of (global frame, angles in rad):

- ``start``: the target centre with heading 0 (before game 1);
- ``centre(h)``: the target centre with heading h;
- ``circle(phi)``: on the capture circle at the capture point's polar angle phi, in the
  capture configuration turned by phi.

From a configuration rotated by an angle s the guarding arc is the reference arc (the
pipeline's ``arc_centre``, heading 0; ``arc_capture``, capture point on +x) turned by s. An
arrival at theta inside it is captured, and the capture point lies at theta + delta
(delta = angle(x_cap) in the head-on local frame, the counter-clockwise capture point): the
defender moves to ``circle(theta + delta)``. An arrival outside it breaches; the defender
returns to the centre on its shortest path, so ``circle(phi)`` goes to ``centre(phi + beta)``
(beta: the arrival heading of the shortest path from the capture configuration to the
centre, local frame) and ``centre(h)`` and ``start`` stay where they are. These are the
simulator's moves (:mod:`reach.game.game_play`).

Discretisation. The capture circle is cut into ``n_grid`` cells of width h = 2 pi / n_grid;
cell j holds the angles [j h, (j + 1) h) and stands for its midpoint phi_j = (j + 1/2) h;
``centre`` state j stands for heading phi_j + beta. The kernel's entries are exact
probabilities of arcs (:meth:`ArrivalModel.arc_probability`): from a state at phi_i, the
mass landing in cell j is P(theta in (arc + phi_i) and theta + delta in cell j). Only the
placement of a state at its cell's midpoint is approximate (midpoint rule, error O(h^2) for
a smooth density); under the uniform law every state of a kind has the same capture
probability, the chain lumps to the two-state one and the results agree with it to
rounding. The kernel is applied without being stored: the cells an arc covers fully form
a window that moves with i (a circular window sum), the two cells cut by the arc's ends are
added apart, so a step costs O(n_grid) per interval of the arc.

The limit. Balance at centre state i gives pi_C[i] p_centre[i] = pi_Q[i] (1 - p_circle[i]),
so the circle's part of the limit law is stationary for the chain embedded at the captures
(where the next capture lands, from the cell of the last one), which mixes in a few steps
because each of its steps is a fresh arrival; the centre's part follows. Power iteration of
the many-state chain itself would crawl where a centre heading almost never captures.

The mirror capture point (``side="cw"``) is the mirror image of the whole game: the chain
with ``side="cw"`` under a law is the ``ccw`` chain under the mirrored law.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import path_to_point
from reach.game.reading_result import ReadingResult
from reach.params.arrivals import ArrivalModel

__all__ = ["CHAIN_SIDES", "DEFAULT_GRID", "MAX_STEPS", "STATIONARY_TOL", "ConfigurationChain",
           "configuration_chain", "mirrored"]

TWO_PI = 2.0 * math.pi
DEFAULT_GRID = 16384
"""Cells on the capture circle: at the paper's parameters (head-on, von Mises KAPPA = 2)
halving the spacing from here changes percentage(inf) by less than 1e-6."""
CHAIN_SIDES = ("ccw", "cw")  #: Capture points the chain follows (not ``random``).
STATIONARY_TOL = 1e-15
"""The power iteration stops when the L1 change of the distribution is below this."""
MAX_STEPS = 20_000
"""The power iteration gives up after this many steps (the result then says so)."""


def mirrored(model: ArrivalModel) -> ArrivalModel:
    """The law of -theta when theta follows ``model`` (global frame).

    Parameters
    ----------
    model : ArrivalModel
        An arrival model.

    Returns
    -------
    ArrivalModel
        Its mirror image across the x axis (von Mises MEAN -> -MEAN, histogram bins
        reversed).
    """
    if model.kind == "von-mises":
        return ArrivalModel.von_mises(-model.mean, model.kappa)
    if model.kind == "histogram":
        return ArrivalModel.histogram(model.probabilities[::-1], source=model.source)
    return model


class _ArcOperator:
    """The captures from the ``n`` states at phi_i + offset with reference arc
    ``intervals``: ``apply(eta)[j]`` = sum_i eta_i P(theta in arc + phi_i + offset,
    theta + delta in cell j); ``capture`` = P(arc + phi_i + offset) per state."""

    def __init__(self, model, intervals, offset, delta, n):
        h = TWO_PI / n
        self.n = n
        self.i = np.arange(n)
        phi = (self.i + 0.5) * h + offset
        edge = np.arange(n + 1) * h - delta  # cell j of the landing angle, in theta
        self.cell = np.asarray(model.arc_probability(edge[:-1], edge[1:]))
        self.parts = []
        cap = np.zeros(n)
        for lo, hi in intervals:
            a, b = lo + phi, hi + phi
            cap += model.arc_probability(a, b)
            # the cells of the arc's ends: i + m (one constant m per end, so that the
            # fully covered cells i + m_a + 1 .. i + m_b - 1 move with i)
            m_a = math.floor((lo + offset + delta) / h + 0.5)
            m_b = math.floor((hi + offset + delta) / h + 0.5)
            ja, jb = self.i + m_a, self.i + m_b
            if m_a == m_b:
                first, last = model.arc_probability(a, b), np.zeros(n)
            else:
                first = model.arc_probability(a, np.maximum(a, (ja + 1) * h - delta))
                last = model.arc_probability(np.minimum(b, jb * h - delta), b)
            d0, width = m_a + 1, max(m_b - m_a - 1, 0)
            self.parts.append((m_a, first, m_b, last, d0, width))
        self.capture = np.minimum(cap, 1.0)

    def apply(self, eta: NDArray[np.float64]) -> NDArray[np.float64]:
        n = self.n
        out = np.zeros(n)
        ext = np.concatenate([[0.0], np.cumsum(np.concatenate([eta, eta]))])
        for m_a, first, m_b, last, d0, width in self.parts:
            out += np.roll(eta * first, m_a)  # state i's first cut cell is i + m_a
            out += np.roll(eta * last, m_b)
            if width:
                # sum of eta_{j - d} for d = d0 .. d0 + width - 1 (indices mod n)
                start = (self.i - d0 - width + 1) % n
                out += self.cell * (ext[start + width] - ext[start])
        return out


@dataclass(frozen=True, eq=False, kw_only=True)
class ConfigurationChain:
    """The chain on the defender's configuration under an arrival model (module docstring).

    Attributes
    ----------
    arrivals : ArrivalModel
        The law of the arrival angle (global frame).
    n_grid : int
        Cells on the capture circle.
    side : str
        The capture point followed: ``ccw`` or ``cw``.
    arc_centre, arc_capture : tuple of (float, float)
        The reference guarding arcs (rad): from the centre with heading 0, and from the
        capture configuration with the capture point on +x.
    delta : float
        Polar angle of the capture point in the head-on local frame (rad).
    beta : float
        Arrival heading at the centre of the shortest path from the capture configuration
        (capture point on +x) (rad).
    p_start : float
        Capture probability of the first intruder (the defender at the centre, heading 0).
    p_centre, p_circle : numpy.ndarray, shape (n_grid,)
        Capture probabilities from ``centre`` state j (heading phi_j + beta) and from
        ``circle`` cell j (phi_j = (j + 1/2) 2 pi / n_grid).
    stationary : numpy.ndarray, shape (2 n_grid + 1,)
        The limit (Cesaro) law over (start, centre states, circle cells) reached from
        ``start``, through the chain embedded at the captures (module docstring).
    converged : bool
        Whether the iteration met :data:`STATIONARY_TOL` within :data:`MAX_STEPS` steps.
    """

    arrivals: ArrivalModel
    n_grid: int
    side: str
    arc_centre: tuple[tuple[float, float], ...]
    arc_capture: tuple[tuple[float, float], ...]
    delta: float
    beta: float
    p_start: float = field(init=False)
    p_centre: NDArray[np.float64] = field(init=False, repr=False)
    p_circle: NDArray[np.float64] = field(init=False, repr=False)
    stationary: NDArray[np.float64] = field(init=False, repr=False)
    converged: bool = field(init=False)
    _ops: tuple = field(init=False, repr=False)  # the three arc operators of the kernel

    def __post_init__(self) -> None:
        if self.side not in CHAIN_SIDES:
            raise ValueError(f"side must be one of {', '.join(CHAIN_SIDES)}, got {self.side!r}")
        if isinstance(self.n_grid, bool) or not isinstance(self.n_grid, int | np.integer) \
                or not 8 <= self.n_grid <= 1 << 22:
            raise ValueError(f"n_grid must be an integer in [8, 2**22], got {self.n_grid!r}")
        law = self.arrivals if self.side == "ccw" else mirrored(self.arrivals)
        n = int(self.n_grid)
        ops = (_ArcOperator(law, self.arc_centre, -0.5 * TWO_PI / n, self.delta, n),  # start
               _ArcOperator(law, self.arc_centre, self.beta, self.delta, n),
               _ArcOperator(law, self.arc_capture, 0.0, self.delta, n))
        object.__setattr__(self, "_ops", ops)
        object.__setattr__(self, "p_start", float(ops[0].capture[0]))
        object.__setattr__(self, "p_centre", _readonly(ops[1].capture))
        object.__setattr__(self, "p_circle", _readonly(ops[2].capture))
        eta, ok = self._stationary()
        object.__setattr__(self, "stationary", _readonly(eta))
        object.__setattr__(self, "converged", ok)

    # ------------------------------------------------------------------ the kernel
    def step(self, eta: ArrayLike) -> NDArray[np.float64]:
        """One game: the distribution over (start, centre states, circle cells) after it.

        Parameters
        ----------
        eta : array_like, shape (2 n_grid + 1,)
            The distribution before the game.

        Returns
        -------
        numpy.ndarray, shape (2 n_grid + 1,)
            ``eta @ K`` with ``K`` the transition kernel.
        """
        e = np.asarray(eta, dtype=float)
        n = self.n_grid
        s, c, q = e[0], e[1:n + 1], e[n + 1:]
        start, centre, circle = self._ops
        first = np.zeros(n)
        first[0] = s
        out = np.empty_like(e)
        out[0] = s * (1.0 - self.p_start)
        out[1:n + 1] = c * (1.0 - self.p_centre) + q * (1.0 - self.p_circle)
        out[n + 1:] = start.apply(first) + centre.apply(c) + circle.apply(q)
        return out

    @property
    def capture_vector(self) -> NDArray[np.float64]:
        """Capture probability of each state, shape (2 n_grid + 1,)."""
        return np.concatenate([[self.p_start], self.p_centre, self.p_circle])

    def _stationary(self) -> tuple[NDArray[np.float64], bool]:
        """The limit law from ``start``, through the chain embedded at the captures.

        Balance at centre state i gives pi_C[i] p_centre[i] = pi_Q[i] (1 - p_circle[i]); so
        the circle's law is stationary for M = diag((1 - p_circle) / p_centre) T_centre +
        T_circle (where the next capture lands, from the cell of the last one; rows sum to
        1), which mixes in a few steps: each of its steps is a fresh arrival. M's law is
        found by power iteration (lazy, so periodic cases converge to the Cesaro limit)
        from the first capture's landing law; pi_C follows, and ``start`` is transient
        unless p_start = 0. A reachable centre state with p_centre = 0 absorbs the chain.
        """
        n = self.n_grid
        start, centre, circle = self._ops
        out = np.zeros(2 * n + 1)
        first = np.zeros(n)
        first[0] = 1.0
        mu = start.apply(first)
        if self.p_start == 0.0 or mu.sum() == 0.0:
            out[0] = 1.0  # the first intruder is never captured: the defender stays
            return out, True
        mu /= mu.sum()
        leave = 1.0 - self.p_circle
        with np.errstate(divide="ignore"):
            wait = np.where(leave > 0, leave / np.where(self.p_centre > 0, self.p_centre, 0.0),
                            0.0)
        ok = False
        for _ in range(MAX_STEPS):
            if np.any(np.isinf(wait) & (mu > 0)):  # absorbed at a centre state
                stuck = np.flatnonzero(np.isinf(wait) & (mu > 0))
                out[1 + stuck] = mu[stuck] / mu[stuck].sum()
                return out, True
            nxt = 0.5 * (mu + centre.apply(mu * wait) + circle.apply(mu))
            nxt /= nxt.sum()
            done = np.abs(nxt - mu).sum() < STATIONARY_TOL
            mu = nxt
            if done:
                ok = True
                break
        out[1:n + 1] = mu * wait
        out[n + 1:] = mu
        return out / out.sum(), ok

    # ------------------------------------------------------------------ percentages
    def capture_probabilities(self, n_games: int) -> NDArray[np.float64]:
        """Probability that intruder i is captured, i = 1..n_games (start-of-game indexing,
        as :meth:`TwoStateChain.capture_probability`)."""
        if isinstance(n_games, bool) or not isinstance(n_games, int | np.integer) \
                or n_games < 1:
            raise ValueError(f"n_games must be an integer >= 1, got {n_games!r}")
        c = self.capture_vector
        eta = np.zeros(2 * self.n_grid + 1)
        eta[0] = 1.0
        out = np.empty(int(n_games))
        for k in range(int(n_games)):
            out[k] = eta @ c
            eta = self.step(eta)
        return out

    def percentage(self, n_games: int) -> NDArray[np.float64]:
        """Expected capture percentage after n = 1..n_games games, shape (n_games,)."""
        q = self.capture_probabilities(n_games)
        return 100.0 * np.cumsum(q) / np.arange(1, len(q) + 1)

    @property
    def percentage_inf(self) -> float:
        """``100 eta* . c``: the capture percentage over an infinite sequence."""
        return 100.0 * float(self.stationary @ self.capture_vector)

    @property
    def mean_circle_capture(self) -> float:
        """Capture probability from the capture circle averaged under the stationary law
        (the analogue of p2*; NaN when the circle has no stationary mass)."""
        q = self.stationary[self.n_grid + 1:]
        return float(q @ self.p_circle / q.sum()) if q.sum() > 0 else math.nan

    def __repr__(self) -> str:
        return (f"ConfigurationChain({self.arrivals.describe()}, n_grid={self.n_grid}, "
                f"side={self.side!r}, p_start={self.p_start:.6g}, "
                f"percentage_inf={self.percentage_inf:.6g}, converged={self.converged})")


def _readonly(a: NDArray) -> NDArray:
    a = np.array(a, dtype=float)
    a.flags.writeable = False
    return a


def configuration_chain(result: ReadingResult, arrivals: ArrivalModel,
                        n_grid: int = DEFAULT_GRID, side: str = "ccw") -> ConfigurationChain:
    """The chain on the defender's configuration for one reading's analysis.

    Parameters
    ----------
    result : ReadingResult
        One reading's analysis with a unique capture point (its guarding arcs, capture
        point and capture configuration are used; the density does not change them).
    arrivals : ArrivalModel
        The law of the arrival angle.
    n_grid : int
        Cells on the capture circle.
    side : str
        ``ccw`` (the simulator's default) or ``cw``.

    Returns
    -------
    ConfigurationChain

    Raises
    ------
    ValueError
        When the reading has no unique capture point (the capture configuration, hence
        the chain, is undefined), or for a bad ``n_grid`` or ``side``.

    Examples
    --------
    >>> from reach.game import analyze, configuration_chain
    >>> from reach.params.arrivals import UNIFORM
    >>> chain = configuration_chain(analyze(reading="head-on")["head-on"], UNIFORM, 256)
    >>> round(chain.percentage_inf, 2)
    66.62
    """
    cap = result.capture
    if result.arc_centre is None or result.arc_capture is None or cap is None \
            or not cap.unique:
        raise ValueError(f"reading {result.reading!r}: no unique capture point, so the "
                         "defender's configuration after a capture is undefined")
    params = result.engagement.params
    xi = ((cap.capture_circle_radius, 0.0, -cap.theta_cap) if cap.defender is None
          else cap.defender)
    beta = 0.0 if params.omega_D == math.inf else float(
        path_to_point(xi, (0.0, 0.0), params.R_D).end[2])
    return ConfigurationChain(arrivals=arrivals, n_grid=n_grid, side=side,
                              arc_centre=result.arc_centre.intervals,
                              arc_capture=result.arc_capture.intervals,
                              delta=math.atan2(cap.point[1], cap.point[0]), beta=beta)
