"""A path of constant-curvature pieces (arcs of any radius and straights), exactly sampled.

Frame: whatever frame its start is given in; lengths in the caller's unit, headings in rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import kernels as K
from reach.dubins.path import DubinsPath

__all__ = ["CurvaturePath"]


@dataclass(frozen=True)
class CurvaturePath:
    """A path of constant-curvature pieces (arcs of any radius and straights).

    The exact replay of a piecewise-constant turn-rate control (an OCP solution) is one;
    a :class:`reach.dubins.DubinsPath` is the special case |curvature| in {0, 1/R}.

    Attributes
    ----------
    start : tuple of float
        Start configuration (x, y, heading), any frame.
    curvatures : tuple of float
        Signed curvature of each piece (1 / length; > 0 turns left, 0 is straight).
    segments : tuple of float
        Piece lengths (length units), >= 0.
    """

    start: tuple[float, float, float]
    curvatures: tuple[float, ...]
    segments: tuple[float, ...]

    def __post_init__(self) -> None:
        if len(self.curvatures) != len(self.segments) or not self.segments:
            raise ValueError("curvatures and segments must be non-empty and of equal length")
        if not all(math.isfinite(s) and s >= 0 for s in self.segments):
            raise ValueError("segments must be finite and >= 0")

    def __repr__(self) -> str:
        x, y, p = self.start
        return (f"CurvaturePath(start=({x:.6g}, {y:.6g}, {p:.6g}), {len(self.segments)} pieces, "
                f"length {self.length:.6g})")

    @classmethod
    def from_dubins(cls, path: DubinsPath) -> CurvaturePath:
        k = {"L": 1.0 / path.radius, "R": -1.0 / path.radius, "S": 0.0}
        return cls(path.start, tuple(k[c] for c in path.word), tuple(path.segments))

    @property
    def length(self) -> float:
        return float(sum(self.segments))

    @cached_property
    def _arrays(self):
        """Turn signs, radii (1 / |curvature|; 1 for straights, unused) and lengths."""
        kap = np.array(self.curvatures, float)
        radii = np.where(kap != 0.0, 1.0 / np.where(kap != 0.0, np.abs(kap), 1.0), 1.0)
        return np.sign(kap), radii, np.array(self.segments, float)

    def at(self, s: ArrayLike) -> NDArray[np.float64]:
        """Configurations at arc lengths ``s`` (clipped to [0, length]); shape s.shape + (3,),
        headings unwrapped."""
        s = np.asarray(s, dtype=float)
        flat = np.ascontiguousarray(s.reshape(-1))
        out = np.empty((flat.size, 3))
        K.sample_pieces(*(float(v) for v in self.start), *self._arrays, flat, out)
        return out.reshape(s.shape + (3,))

    @property
    def end(self) -> tuple[float, float, float]:
        x, y, p = self.at(self.length)
        return (float(x), float(y), float(p))
