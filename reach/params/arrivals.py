"""Arrival models: the law of the angle at which an intruder appears on the TSR boundary.

The paper draws every arrival angle uniformly and independently; this module makes that law a
value. Three models, each a frozen :class:`ArrivalModel`:

- ``uniform`` (the paper; the default): density 1 / (2 pi);
- ``von-mises MEAN KAPPA``: density exp(KAPPA cos(theta - MEAN)) / (2 pi I_0(KAPPA)),
  MEAN in rad, KAPPA >= 0 (KAPPA = 0 is uniform);
- ``histogram``: equal-width bins over [0, 2 pi), the first starting at angle 0, constant
  density within a bin, weights normalised to probabilities.

Frame: global, angles in radians measured from +x counter-clockwise; densities in 1 / rad.
It lives in :mod:`reach.params` because it is a parameter of the game beside
:class:`~reach.params.GameParams`: every layer may take it, none below the game uses it. No
file I/O here: a histogram file's text is parsed by :func:`histogram_weights_from_text`, its
reading is the caller's.

Arc probabilities
-----------------
``uniform`` and ``histogram`` are exact up to rounding (a linear and a piecewise-linear
cumulative distribution). ``von-mises`` uses the Fourier series of its density,
P([a, b]) = (b - a) / (2 pi) + (1 / pi) sum_k r_k (sin k(b - MEAN) - sin k(a - MEAN)) / k with
r_k = I_k(KAPPA) / I_0(KAPPA), truncated at the first k >= max(KAPPA, 1) with
r_k < :data:`SERIES_TAIL`. For k >= KAPPA, r_{k+1} / r_k < 1/2 (Amos' bound
I_{k+1}(x) / I_k(x) < x / (k + 1/2 + sqrt(x^2 + (k + 3/2)^2))), so the neglected tail is below
(2 / pi) * 2 * SERIES_TAIL < 1e-17; with rounding the absolute error is below 1e-14 for
KAPPA <= 100 (checked against adaptive quadrature in the tests).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.params.checks import check_finite, check_nonnegative_finite

__all__ = ["ARRIVAL_MODELS", "MAX_BINS", "MAX_KAPPA", "SERIES_TAIL", "UNIFORM", "ArrivalModel",
           "histogram_weights_from_text"]

TWO_PI = 2.0 * math.pi
ARRIVAL_MODELS: tuple[str, ...] = ("uniform", "von-mises", "histogram")
"""The arrival models' names, as the command line spells them (``file PATH`` reads a
``histogram``)."""
MAX_BINS = 100_000  #: Most bins a histogram takes.
MAX_KAPPA = 1.0e4  #: Largest von Mises concentration accepted (the series' length grows ~kappa).
SERIES_TAIL = 1.0e-17  #: The von Mises series stops at the first coefficient below this.


@dataclass(frozen=True)
class ArrivalModel:
    """The law of an intruder's arrival angle (global frame, rad).

    Build one with :meth:`uniform`, :meth:`von_mises` or :meth:`histogram`.

    Parameters
    ----------
    kind : str
        One of :data:`ARRIVAL_MODELS`.
    mean : float
        von Mises mean direction MEAN (rad); 0 otherwise.
    kappa : float
        von Mises concentration KAPPA >= 0 (dimensionless); 0 otherwise.
    probabilities : tuple of float
        Histogram bin probabilities (normalised, >= 0, summing to 1), bins of width
        2 pi / len over [0, 2 pi) from angle 0; empty otherwise.
    source : str or None
        Where a histogram came from (a file name), for the outputs; not compared.

    Raises
    ------
    ValueError
        Naming the parameter: an unknown ``kind``, a non-finite ``mean``, ``kappa < 0``,
        bad histogram weights.

    Examples
    --------
    >>> from reach.params.arrivals import ArrivalModel
    >>> m = ArrivalModel.von_mises(0.0, 2.0)
    >>> round(float(m.arc_probability(-1.0, 1.0)), 6)
    0.779155
    >>> ArrivalModel.uniform().arc_probability(0.0, math.pi)
    0.5
    """

    kind: str = "uniform"
    mean: float = 0.0
    kappa: float = 0.0
    probabilities: tuple[float, ...] = ()
    source: str | None = field(default=None, compare=False)

    def __post_init__(self) -> None:
        if self.kind not in ARRIVAL_MODELS:
            raise ValueError(f"arrival model must be one of {', '.join(ARRIVAL_MODELS)}, "
                             f"got {self.kind!r}")
        mean = check_finite("MEAN", self.mean)
        kappa = check_nonnegative_finite("KAPPA", self.kappa)
        if kappa > MAX_KAPPA:
            raise ValueError(f"KAPPA must be <= {MAX_KAPPA:g}, got {kappa:g}")
        if self.kind != "von-mises" and (mean != 0.0 or kappa != 0.0):
            raise ValueError(f"MEAN and KAPPA are von Mises parameters, not {self.kind}'s")
        object.__setattr__(self, "mean", mean)
        object.__setattr__(self, "kappa", kappa)
        if self.kind == "histogram":
            object.__setattr__(self, "probabilities", _normalised(self.probabilities))
        elif self.probabilities:
            raise ValueError(f"bin weights belong to a histogram, not to {self.kind}")

    # ------------------------------------------------------------------ constructors
    @classmethod
    def uniform(cls) -> ArrivalModel:
        """The paper's model: every angle equally likely."""
        return cls()

    @classmethod
    def von_mises(cls, mean: float, kappa: float) -> ArrivalModel:
        """The von Mises law with mean direction ``mean`` (rad) and concentration
        ``kappa`` >= 0."""
        return cls("von-mises", mean, kappa)

    @classmethod
    def histogram(cls, weights: ArrayLike, source: str | None = None) -> ArrivalModel:
        """A histogram over [0, 2 pi): ``weights`` of equal-width bins from angle 0
        (finite, >= 0, positive sum; normalised here)."""
        w = np.asarray(weights, dtype=float) if _numeric(weights) else weights
        if not isinstance(w, np.ndarray) or w.ndim != 1:
            raise ValueError(f"histogram weights must be a 1-D list of numbers, got shape "
                             f"{getattr(w, 'shape', '?')}")
        return cls("histogram", probabilities=tuple(float(v) for v in w), source=source)

    # ------------------------------------------------------------------ description
    @property
    def is_uniform(self) -> bool:
        """True for the paper's model (``uniform``)."""
        return self.kind == "uniform"

    def describe(self) -> str:
        """One line saying which model this is (what the outputs print)."""
        if self.kind == "von-mises":
            return f"von-mises MEAN={self.mean:g} rad KAPPA={self.kappa:g}"
        if self.kind == "histogram":
            src = f" from {self.source}" if self.source else ""
            return f"histogram of {len(self.probabilities)} bins over [0, 2 pi){src}"
        return "uniform"

    def as_dict(self) -> dict:
        """JSON-ready record of the model (probabilities as a list)."""
        out: dict = {"model": self.kind}
        if self.kind == "von-mises":
            out.update(mean=self.mean, kappa=self.kappa)
        if self.kind == "histogram":
            out.update(probabilities=list(self.probabilities), source=self.source)
        return out

    # ------------------------------------------------------------------ the law
    def density(self, theta: ArrayLike) -> NDArray[np.float64]:
        """The density (1 / rad) at angle(s) ``theta`` (rad, any real; periodic)."""
        t = np.asarray(theta, dtype=float)
        if self.kind == "uniform":
            return np.full(t.shape, 1.0 / TWO_PI)
        if self.kind == "von-mises":
            from scipy.special import ive  # light imports for the command line

            return np.exp(self.kappa * (np.cos(t - self.mean) - 1.0)) / (
                TWO_PI * float(ive(0, self.kappa)))
        p = np.asarray(self.probabilities)
        width = TWO_PI / len(p)
        k = np.minimum((np.mod(t, TWO_PI) / width).astype(np.int64), len(p) - 1)
        return p[k] / width

    def arc_probability(self, a: ArrayLike, b: ArrayLike) -> float | NDArray[np.float64]:
        """Probability of the arc from ``a`` counter-clockwise to ``b`` (rad, ``b >= a``;
        an arc of length >= 2 pi is the whole circle). Broadcasts; exact for ``uniform`` and
        ``histogram``, the series of the module docstring for ``von-mises``."""
        aa, bb = np.broadcast_arrays(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
        if not (np.all(np.isfinite(aa)) and np.all(np.isfinite(bb))):
            raise ValueError("arc ends must be finite (rad)")
        if np.any(bb < aa):
            raise ValueError("arc ends must satisfy b >= a (the arc runs counter-clockwise)")
        length = bb - aa
        if self.kind == "uniform":
            out = np.minimum(length, TWO_PI) / TWO_PI
        else:
            out = self._unwrapped_cdf(bb) - self._unwrapped_cdf(aa)
            out = np.where(length >= TWO_PI, 1.0, np.clip(out, 0.0, 1.0))
        return float(out) if out.ndim == 0 else out

    def _unwrapped_cdf(self, x: NDArray[np.float64]) -> NDArray[np.float64]:
        """G(x) = P(angle in [0, x]) extended so that G(x + 2 pi) = G(x) + 1."""
        if self.kind == "von-mises":
            r = self.series_coefficients()
            k = np.arange(1, len(r) + 1)
            s = np.sin(np.multiply.outer(x - self.mean, k)) - np.sin(-self.mean * k)
            return x / TWO_PI + (s * (r / k)).sum(axis=-1) / math.pi
        p = np.asarray(self.probabilities)
        edges = np.concatenate([[0.0], np.cumsum(p)])
        turns = np.floor(x / TWO_PI)
        u = (x - turns * TWO_PI) * (len(p) / TWO_PI)  # position in bin units, [0, bins]
        k = np.minimum(u.astype(np.int64), len(p) - 1)
        return turns + edges[k] + p[k] * (u - k)

    def series_coefficients(self) -> NDArray[np.float64]:
        """von Mises: r_k = I_k(KAPPA) / I_0(KAPPA), k = 1..K (module docstring); empty for
        KAPPA = 0 and for the other models."""
        if self.kind != "von-mises" or self.kappa == 0.0:
            return np.zeros(0)
        from scipy.special import ive  # lazily, as in density()

        k_max = int(self.kappa) + 64
        while True:
            r = ive(np.arange(1, k_max + 1), self.kappa) / ive(0, self.kappa)
            ok = np.flatnonzero((r < SERIES_TAIL) & (np.arange(1, k_max + 1)
                                                     >= max(self.kappa, 1.0)))
            if ok.size:
                return r[: ok[0] + 1]
            k_max *= 2

    def sample(self, n: int, rng: np.random.Generator) -> NDArray[np.float64]:
        """``n`` independent arrival angles (rad, in [-pi, pi]) drawn with ``rng``.

        ``uniform`` draws ``rng.uniform(-pi, pi, n)`` (the simulator's and Monte Carlo's
        draws before arrival models existed, so seeded runs are unchanged); ``von-mises``
        ``rng.vonmises(MEAN, KAPPA, n)``; ``histogram`` one uniform per arrival through the
        inverse of its piecewise-linear distribution function.
        """
        if self.kind == "uniform":
            return rng.uniform(-math.pi, math.pi, n)
        if self.kind == "von-mises":
            return rng.vonmises(self.mean, self.kappa, n)
        p = np.asarray(self.probabilities)
        upper = np.cumsum(p)
        u = rng.random(n) * upper[-1]
        k = np.minimum(np.searchsorted(upper, u, side="right"), len(p) - 1)
        within = (u - (upper[k] - p[k])) / np.where(p[k] > 0, p[k], 1.0)
        theta = (k + np.clip(within, 0.0, 1.0)) * (TWO_PI / len(p))
        return np.mod(theta + math.pi, TWO_PI) - math.pi


def _numeric(w) -> bool:
    try:
        return np.asarray(w).dtype.kind in "biuf"
    except (TypeError, ValueError):
        return False


def _normalised(weights: Sequence[float]) -> tuple[float, ...]:
    w = np.asarray(weights, dtype=float)
    if w.ndim != 1 or w.size == 0:
        raise ValueError(f"histogram weights must be a non-empty 1-D list, got shape {w.shape}")
    if w.size > MAX_BINS:
        raise ValueError(f"histogram weights: at most {MAX_BINS} bins, got {w.size}")
    if not np.all(np.isfinite(w)):
        raise ValueError("histogram weights must be finite")
    if np.any(w < 0):
        raise ValueError(f"histogram weights must be >= 0, got {float(w.min()):g}")
    total = float(w.sum())
    if not total > 0:
        raise ValueError("histogram weights must have a positive sum")
    return tuple(float(v) for v in w / total)


def histogram_weights_from_text(text: str, source: str = "histogram file") -> NDArray[np.float64]:
    """Bin weights from a histogram file's text: one number per bin, in order from angle 0,
    as one column (a number per line) or one row (separated by whitespace or commas);
    ``#`` starts a comment.

    Parameters
    ----------
    text : str
        The file's text.
    source : str
        Its name, for the error message.

    Returns
    -------
    numpy.ndarray, shape (bins,)
        The weights as written (not yet checked or normalised: :meth:`ArrivalModel.histogram`
        does that).

    Raises
    ------
    ValueError
        For text that is not a list of numbers, has no number, or is a table of several
        rows and columns (the message names ``source``).
    """
    rows = [r for r in (line.split("#", 1)[0].replace(",", " ").split()
                        for line in text.splitlines()) if r]
    if len(rows) > 1 and max(len(r) for r in rows) > 1:
        raise ValueError(f"{source}: wrong shape, {len(rows)} rows of up to "
                         f"{max(len(r) for r in rows)} numbers (one row or one column of "
                         "bin weights expected)")
    words = [w for r in rows for w in r]
    if not words:
        raise ValueError(f"{source}: no bin weights (one number per bin expected)")
    if len(words) > MAX_BINS:
        raise ValueError(f"{source}: at most {MAX_BINS} bins, got {len(words)}")
    try:
        return np.array([float(w) for w in words])
    except ValueError:
        bad = next(w for w in words if not _is_float(w))
        raise ValueError(f"{source}: bin weights must be numbers, got {bad!r}") from None


def _is_float(w: str) -> bool:
    try:
        float(w)
    except ValueError:
        return False
    return True


UNIFORM = ArrivalModel.uniform()  #: The paper's arrival model.
