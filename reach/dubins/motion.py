"""A vehicle moving along a Dubins path in time, and the distance between two such motions.

Frame: global; physical units. A :class:`Piece` travels a :class:`~reach.dubins.DubinsPath`
from time ``t0`` at constant ``speed``; before t0 and after its end it rests at its first /
last configuration. :class:`Separation` is the distance between two pieces (or a piece and
the origin) less an offset, with lower bounds over time intervals from the compiled kernel
:func:`reach.dubins.separation.separation_bounds`: what the event search
(:func:`reach.dubins.events.first_crossing`) needs to find sensing, meeting and breach times.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from reach.dubins.path import DubinsPath
from reach.dubins.separation import separation_bounds

__all__ = ["Piece", "Separation"]


@dataclass(frozen=True)
class Piece:
    """Motion on [t0, t0 + path.length / speed] along ``path`` at ``speed``.

    Attributes
    ----------
    t0 : float
        Start time (time, absolute).
    speed : float
        Speed along the path (length / time).
    path : DubinsPath
        The path (global frame).
    """

    t0: float
    speed: float
    path: DubinsPath

    @property
    def t1(self) -> float:
        return self.t0 + self.path.length / self.speed

    def at(self, t: ArrayLike) -> np.ndarray:
        """Configurations at times ``t`` (clipped to the piece), shape t.shape + (3,)."""
        return self.path.at((np.asarray(t, float) - self.t0) * self.speed)


class Separation:
    """f(t) = |x_a(t) - x_b(t)| - offset for two motions (``b`` None: the origin).

    Calling it gives f at the times; :meth:`with_bounds` also gives, per interval between
    consecutive times, a lower bound of f over the interval: the Lipschitz bound, and the
    second-order expansion |d(t)| >= |d(a) + d'(a) (t - a)| - A (t - a)^2 / 2 from either
    end, A bounding |d''| (a Dubins motion at speed v on radius R accelerates by at most
    v^2 / R); see :func:`reach.dubins.separation.separation_bounds`. Near a contact at a window
    end, where the Lipschitz bound alone needs levels of resampling, the expansion certifies
    the approach in one pass.

    Parameters
    ----------
    a : Piece
        The first motion.
    b : Piece or None
        The second motion; None for the fixed origin (target centre).
    offset : float
        Subtracted from the distance (length): a sensing radius, or r_T for a breach.
    """

    def __init__(self, a: Piece, b: Piece | None, offset: float) -> None:
        self.offset = float(offset)
        self._a = _motion(a)
        self._b = _motion(b) if b is not None else self._a
        self._has_b = b is not None
        self.lipschitz = a.speed + (b.speed if b is not None else 0.0)

    def with_bounds(self, ts):
        """f at the times and a lower bound of f on each interval between them.

        Parameters
        ----------
        ts : array_like, shape (n,)
            Increasing times (time units).

        Returns
        -------
        f : ndarray, shape (n,)
            f at ``ts`` (length).
        bound : ndarray, shape (n - 1,)
            A lower bound of f on each [ts[i], ts[i + 1]] (length).
        """
        ts = np.ascontiguousarray(ts, dtype=float)
        f = np.empty(ts.shape[0])
        bound = np.empty(max(ts.shape[0] - 1, 0))
        separation_bounds(ts, *self._a, *self._b, self._has_b, self.offset, f, bound)
        return f, bound

    def __call__(self, ts):
        return self.with_bounds(np.atleast_1d(ts))[0]


def _motion(piece: Piece):
    """``piece`` as :func:`reach.dubins.separation_bounds` takes a motion."""
    p = piece.path
    kinds = np.array(p.turn_codes, dtype=np.int64)
    segs = np.array(p.segments, dtype=float)
    return ((float(p.start[0]), float(p.start[1]), float(p.start[2]), float(p.radius),
             kinds, segs), (float(piece.t0), float(piece.speed)))
