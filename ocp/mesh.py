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
        polynomial; ``D[r]`` = its value at tau = 1 (continuity).

        From the barycentric weights w_r = 1 / prod_{s != r} (tau_r - tau_s): off the
        diagonal C[r, j] = (w_r / w_j) / (tau_j - tau_r), on it minus the rest of its column
        (the basis sums to 1, so each column of C sums to 0); D[r] as a product of ratios.
        Accurate to a few ulp at every degree, where expanding the basis polynomials'
        coefficients lost digits (1e-12 at degree 6, 5e-10 at 9).
        """
        tau = self.tau
        n = len(tau)
        diff = tau[:, None] - tau[None, :]  # tau_r - tau_s
        np.fill_diagonal(diff, 1.0)
        w = 1.0 / np.prod(diff, axis=1)
        C = (w[:, None] / w[None, :]) / (-diff)  # [r, j]: (w_r / w_j) / (tau_j - tau_r)
        np.fill_diagonal(C, 0.0)
        C[np.diag_indices(n)] = -C.sum(axis=0)
        ratio = (1.0 - tau[None, :]) / diff  # (1 - tau_s) / (tau_r - tau_s)
        np.fill_diagonal(ratio, 1.0)
        D = np.prod(ratio, axis=1)
        return C, D

    def interval(self, sym, tag: str, x_start, h):
        """One interval of the unit-speed Dubins model x' = cos psi, y' = sin psi, psi' = u
        collocated on this mesh (nondimensional: lengths in turning radii).

        Parameters
        ----------
        sym : casadi.SX or casadi.MX
            Symbol class of the new variables.
        tag : str
            Suffix of their names (``u_tag``, ``xc_tag``, ``xe_tag``).
        x_start : casadi expression, shape (3,)
            State (x, y, psi) at the interval start.
        h : casadi expression
            Interval duration.

        Returns
        -------
        u, xc, xe : symbols
            The interval's constant control, its ``degree`` collocation states (stacked,
            3 * degree) and its end state (3).
        points : list
            The interval's ``degree + 1`` states: ``x_start``, then the collocation states.
        residuals : list
            The ``degree`` collocation residuals, then the continuity residual (3 each),
            all to be 0, in this order.
        """
        C, D = self.coefficients
        d = self.degree
        u = sym.sym(f"u_{tag}")
        xc = sym.sym(f"xc_{tag}", 3 * d)
        xe = sym.sym(f"xe_{tag}", 3)
        points = [x_start] + [xc[3 * j : 3 * j + 3] for j in range(d)]
        residuals = []
        for j in range(1, d + 1):
            slope = sum(C[r, j] * points[r] for r in range(d + 1))
            f = ca.vertcat(ca.cos(points[j][2]), ca.sin(points[j][2]), u)
            residuals.append(slope - h * f)
        residuals.append(sum(D[r] * points[r] for r in range(d + 1)) - xe)
        return u, xc, xe, points, residuals

    def interval_bounds(self) -> tuple[list[float], list[float]]:
        """Bounds of (u, xc, xe) of one interval, as :meth:`interval` orders them: |u| <= 1,
        states free."""
        free = 3 * self.degree + 3
        return [-1.0] + [-np.inf] * free, [1.0] + [np.inf] * free

    def node_tau(self) -> NDArray[np.float64]:
        """Normalised times in [0, 1] of every state point of one phase (interval starts,
        collocation points, and the end), sorted; length intervals * (degree + 1) + 1."""
        k = np.arange(self.intervals)[:, None]
        pts = ((k + self.tau[None, :]) / self.intervals).ravel()
        return np.append(pts, 1.0)
