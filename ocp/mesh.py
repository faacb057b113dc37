"""Collocation mesh: intervals per phase, polynomial degree, point family, and coefficients.

Frame: none (normalised time). Each phase runs over tau in [0, 1], split into ``intervals``
equal intervals; inside an interval the state is the Lagrange polynomial through the interval
start (tau = 0) and the ``degree`` collocation points of ``scheme``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import casadi as ca
import numpy as np
from numpy.typing import NDArray

__all__ = ["Mesh"]


@dataclass(frozen=True)
class Mesh:
    """A uniform collocation mesh, the same in every phase.

    Parameters
    ----------
    intervals : int
        Intervals per phase (>= 1). The control is constant on each interval.
    degree : int
        Collocation polynomial degree (>= 3; Gauss-Legendre is of order 2 * degree).
    scheme : {"legendre", "radau"}
        Collocation point family.
    """

    intervals: int = 4
    degree: int = 4
    scheme: str = "legendre"

    def __post_init__(self) -> None:
        if not (isinstance(self.intervals, int) and self.intervals >= 1):
            raise ValueError(f"intervals must be an integer >= 1, got {self.intervals!r}")
        if not (isinstance(self.degree, int) and 3 <= self.degree <= 9):
            raise ValueError(f"degree must be an integer in [3, 9], got {self.degree!r}")
        if self.scheme not in ("legendre", "radau"):
            raise ValueError(f"scheme must be 'legendre' or 'radau', got {self.scheme!r}")

    @cached_property
    def tau(self) -> NDArray[np.float64]:
        """Interpolation points in [0, 1] of one interval: 0, then the collocation points."""
        return np.array([0.0] + list(ca.collocation_points(self.degree, self.scheme)))

    @cached_property
    def coefficients(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """``(C, D)``: ``C[r, j]`` = derivative at tau_j of the r-th Lagrange basis
        polynomial; ``D[r]`` = its value at tau = 1 (continuity)."""
        tau = self.tau
        n = len(tau)
        C = np.zeros((n, n))
        D = np.zeros(n)
        for r in range(n):
            basis = np.poly1d([1.0])
            for s in range(n):
                if s != r:
                    basis *= np.poly1d([1.0, -tau[s]]) / (tau[r] - tau[s])
            D[r] = basis(1.0)
            deriv = np.polyder(basis)
            C[r] = deriv(tau)
        return C, D

    def node_tau(self) -> NDArray[np.float64]:
        """Normalised times in [0, 1] of every state point of one phase (interval starts,
        collocation points, and the end), sorted; length intervals * (degree + 1) + 1."""
        k = np.arange(self.intervals)[:, None]
        pts = ((k + self.tau[None, :]) / self.intervals).ravel()
        return np.append(pts, 1.0)
