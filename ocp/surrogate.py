"""Smooth surrogates of the defender's free-heading time t_D for :mod:`ocp.certified`.

t_D is discontinuous across the defender's two turning circles and kinked at word switches,
so the certified NLP sees bicubic interpolating splines of it instead (the surrogates are
described in :mod:`ocp.certified`). Positions in the problem's frame (length units), times
in time units. :func:`td_surrogate` builds them from any time field with the
``__call__(start, points) -> (times, headings)`` shape.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import casadi as ca
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.interpolate import RectBivariateSpline

from reach.dubins import DubinsTimeField

__all__ = ["Spline2D", "TDSurrogate", "td_surrogate"]


@dataclass(frozen=True, eq=False)
class Spline2D:
    """A bicubic interpolating spline on a grid (scipy) and its CasADi twin.

    Built by :meth:`fit`; called on points (..., 2) in the grid's frame and units.

    Attributes
    ----------
    knots : tuple of ndarray
        The spline's knot vectors in x and y (length units).
    coefficients : ndarray
        Its B-spline coefficients, flattened column-major (CasADi's ``bspline`` order).
    """

    knots: tuple[NDArray[np.float64], NDArray[np.float64]]
    coefficients: NDArray[np.float64]
    _scipy: RectBivariateSpline = field(repr=False)
    _fn: dict = field(default_factory=dict, repr=False)

    @classmethod
    def fit(cls, xs, ys, values) -> Spline2D:
        """The interpolating bicubic spline (no smoothing) of ``values`` on the grid.

        Parameters
        ----------
        xs, ys : ndarray
            Increasing grid coordinates (length units), at least 4 each.
        values : ndarray, shape (len(xs), len(ys))
            The values at the grid nodes (``indexing="ij"``).

        Returns
        -------
        Spline2D
        """
        sp = RectBivariateSpline(xs, ys, values, kx=3, ky=3, s=0)
        tx, ty = sp.get_knots()
        coef = sp.get_coeffs().reshape(len(tx) - 4, len(ty) - 4).ravel(order="F")
        return cls((tx, ty), coef, sp)

    def __call__(self, points: ArrayLike) -> NDArray[np.float64]:
        p = np.asarray(points, float)
        return self._scipy.ev(p[..., 0], p[..., 1])

    def casadi(self) -> ca.Function:
        """One CasADi function (2,) -> value, shared by every call site of an NLP."""
        if "fn" not in self._fn:
            tx, ty = self.knots
            xy = ca.MX.sym("xy", 2)
            e = ca.bspline(xy, ca.DM(self.coefficients), [list(tx), list(ty)], [3, 3], 1, {})
            self._fn["fn"] = ca.Function("spline", [xy], [e])
        return self._fn["fn"]


@dataclass(frozen=True, eq=False, kw_only=True)
class TDSurrogate:
    """Smooth surrogates of the defender's free-heading time t_D (module docstring).

    Attributes
    ----------
    xi_D : tuple of float
        Defender configuration (frame of the problem).
    field_D : DubinsTimeField
    lower, upper : tuple of float
        Window of the outside spline; beyond it the spline extrapolates (not meaningful).
    spacing : float
        Grid spacing (length).
    centres : tuple of (float, float)
        The defender's left and right turning-circle centres.
    outside : Spline2D
        For the outside phases.
    inside : tuple of Spline2D
        For the inside phases of circle 0 (left) and 1 (right).
    """

    xi_D: tuple[float, float, float]
    field_D: DubinsTimeField
    lower: tuple[float, float]
    upper: tuple[float, float]
    spacing: float
    centres: tuple[tuple[float, float], tuple[float, float]]
    outside: Spline2D
    inside: tuple[Spline2D, Spline2D]

    @property
    def radius(self) -> float:
        return self.field_D.radius

    def __call__(self, points: ArrayLike) -> NDArray[np.float64]:
        """The outside surrogate at ``points`` (..., 2)."""
        return self.outside(points)


def _project(X, Y, cx, cy, r):
    d = np.hypot(X - cx, Y - cy)
    k = r / np.where(d > 0, d, 1.0)
    return np.stack([cx + (X - cx) * k, cy + (Y - cy) * k], -1), d


def td_surrogate(
    xi_D: ArrayLike,
    field_D: DubinsTimeField,
    lower: ArrayLike,
    upper: ArrayLike,
    spacing: float = 0.0125,
) -> TDSurrogate:
    """Build the t_D surrogates; the outside one over the window [lower, upper].

    Parameters
    ----------
    xi_D : array_like, shape (3,)
        Defender configuration (x, y, heading), frame of the problem.
    field_D : DubinsTimeField
        The defender's free-heading time field (speed and turn rate).
    lower, upper : array_like, shape (2,)
        Corners of the outside spline's window (length units); it must contain the paths.
    spacing : float
        Grid spacing of every spline (length units).

    Returns
    -------
    TDSurrogate
        The outside spline and one inside spline per turning circle (times in time units).
    """
    xi_D = tuple(float(v) for v in np.asarray(xi_D, float))
    lo = np.asarray(lower, float)
    hi = np.asarray(upper, float)
    R = field_D.radius
    s, c = math.sin(xi_D[2]), math.cos(xi_D[2])
    centres = ((xi_D[0] - R * s, xi_D[1] + R * c), (xi_D[0] + R * s, xi_D[1] - R * c))
    xs = np.arange(lo[0], hi[0] + spacing, spacing)
    ys = np.arange(lo[1], hi[1] + spacing, spacing)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    T, _ = field_D(xi_D, np.stack([X, Y], -1))
    for cx, cy in centres:
        proj, d = _project(X, Y, cx, cy, R * (1 + 1e-12))
        ins = d < R
        if ins.any():
            Tp, _ = field_D(xi_D, proj[ins])
            T[ins] = np.minimum(T[ins], Tp)
    outside = Spline2D.fit(xs, ys, T)
    inside = []
    for cx, cy in centres:
        bx = np.arange(cx - 1.25 * R, cx + 1.25 * R + spacing, spacing)
        by = np.arange(cy - 1.25 * R, cy + 1.25 * R + spacing, spacing)
        X, Y = np.meshgrid(bx, by, indexing="ij")
        proj, d = _project(X, Y, cx, cy, R * (1 - 1e-6))
        P = np.where((d < R * (1 - 1e-6))[..., None], np.stack([X, Y], -1), proj)
        Ti, _ = field_D(xi_D, P)
        inside.append(Spline2D.fit(bx, by, Ti))
    return TDSurrogate(xi_D=xi_D, field_D=field_D, lower=(float(lo[0]), float(lo[1])),
                       upper=(float(hi[0]), float(hi[1])), spacing=float(spacing),
                       centres=centres, outside=outside, inside=tuple(inside))


# ------------------------------------------------------------------------------- the NLP
