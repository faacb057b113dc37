"""One Dubins path as an object: its word, its segment lengths, its exact samples.

Frame: global; a configuration is ``(x, y, heading)``, heading in radians from +x,
counter-clockwise positive; ``radius`` is the turning radius (length) and segment lengths are
in the same unit. The shortest paths of :mod:`reach.dubins.shortest` and the paths of given
length of :mod:`reach.dubins.given_length` are returned as :class:`DubinsPath`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import kernels as K
from reach.dubins.vecmath import reduced

__all__ = ["TURN_CODES", "DubinsPath"]


TURN_CODES = {"L": 1, "R": -1, "S": 0}  #: A segment's turn as the kernels code it.


@dataclass(frozen=True)
class DubinsPath:
    """One Dubins path: a word over {L, S, R} and its segment lengths.

    Attributes
    ----------
    start : tuple of float
        Start configuration (x, y, heading), global frame.
    radius : float
        Turning radius (length).
    word : str
        E.g. "LSR" or "RL"; one letter per segment.
    segments : tuple of float
        Segment lengths (length units), same order as ``word``.
    """

    start: tuple[float, float, float]
    radius: float
    word: str
    segments: tuple[float, ...]

    @property
    def length(self) -> float:
        return float(sum(self.segments))

    def time(self, speed: float) -> float:
        return self.length / speed

    @cached_property
    def end(self) -> tuple[float, float, float]:
        """End configuration (heading wrapped to [-pi, pi)), by exact segment integration."""
        x, y, psi = self._start
        for kind, seg in zip(self.word, self.segments, strict=True):
            x, y, psi = K.advance(x, y, psi, TURN_CODES[kind], seg, self.radius)
        return (x, y, float(K.wrap_pi(psi)))  # psi starts reduced (_start)

    def at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Configurations at arc lengths ``s`` (clipped to [0, length]); shape s.shape + (3,).

        Headings are unwrapped (continuous along the path), not reduced mod 2*pi. Each
        point is integrated exactly from the start through the segments it passes.
        """
        s = np.asarray(s, dtype=float)
        flat = np.ascontiguousarray(s.reshape(-1))
        out = np.empty((flat.size, 3))
        K.sample_path(*self._start, self.radius, self._kinds, self._segs, flat, out)
        return out.reshape(s.shape + (3,))

    @cached_property
    def _start(self) -> tuple[float, float, float]:
        """``start`` with its heading reduced where it is beyond ``vecmath.SINCOS_MAX`` (the
        arcs added to a heading of 1e15 rad would be lost to rounding)."""
        return self.start[0], self.start[1], float(reduced(self.start[2]))

    @property
    def turn_codes(self) -> tuple[int, ...]:
        """Each segment's turn as the kernels code it (:data:`TURN_CODES`)."""
        return tuple(TURN_CODES[c] for c in self.word)

    @cached_property
    def _kinds(self) -> NDArray[np.int64]:
        return np.array(self.turn_codes, dtype=np.int64)

    @cached_property
    def _segs(self) -> NDArray[np.float64]:
        return np.array(self.segments, dtype=float)

    def sample(self, step: float) -> NDArray[np.float64]:
        """Configurations every ``step`` (length) plus each segment end; (n, 3).

        The last row is the end configuration, computed by exact segment integration.
        """
        if not (np.isfinite(step) and step > 0):
            raise ValueError(f"step must be > 0 and finite, got {step}")
        n = max(int(math.ceil(self.length / step)), 1)
        ends = np.cumsum(self.segments)
        s = np.unique(np.concatenate([np.linspace(0.0, self.length, n + 1), ends]))
        return self.at(s)
