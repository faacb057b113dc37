"""The intruder's dominance region C(xi_A, xi_D) = {x : t_A(x) <= t_D(x)}.

t_A and t_D are the two vehicles' minimum times, from any :class:`reach.dubins.TimeField`
(closed form or OCP; the defender's with its capture radius: then C is C_eps). Frame:
whatever frame the two configurations are given in (global or the head-on local frame);
results are in it.

For Dubins agents C is not the Apollonius-like lobe of the holonomic case: it can have several
components and holes, horns, and parts beside and behind the defender. Its boundary is
located on a grid and refined onto the set's edge (:mod:`reach.sets.contour`), never traced by rays
from one agent; the horns at the two agents, thinner than any grid near their tips, are then
cut in along the agents' heading rays (:mod:`reach.sets.horns`).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq, minimize_scalar

from reach.dubins import TimeField
from reach.sets.contour import Loop, grid_loops
from reach.sets.horns import cut_horns

__all__ = [
    "MAX_GRID_POINTS",
    "DominanceBoundary",
    "DominanceRegion",
    "ExtremePoint",
    "ResolutionError",
    "dominance_region",
]

MAX_GRID_POINTS = 4_000_000  #: largest fine grid _boundary builds (about 0.5 GB peak)


class ResolutionError(RuntimeError):
    """Valid parameters whose dominance region the grid method cannot resolve.

    Raised, instead of allocating an unbounded grid, when resolving C at the requested
    spacing would need more than :data:`MAX_GRID_POINTS` grid points (a region much larger
    than the turning radii: nu close to 1, a turning radius tiny or huge compared to the
    region). The message names the sizes involved.
    """


@dataclass(frozen=True)
class DominanceRegion:
    """C(xi_A, xi_D) for two vehicles with given time fields.

    Parameters
    ----------
    xi_A, xi_D : tuple of float
        Intruder and defender configurations (x, y, heading).
    field_A, field_D : TimeField
        Time fields (start, points) -> (times, arrival headings).
    """

    xi_A: tuple[float, float, float]
    xi_D: tuple[float, float, float]
    field_A: TimeField
    field_D: TimeField

    def times(self, points: ArrayLike) -> tuple[NDArray, NDArray, NDArray, NDArray]:
        """(t_A, t_D, psi_A, psi_D) at ``points`` (..., 2): times and arrival headings."""
        tA, hA = self.field_A(self.xi_A, points)
        tD, hD = self.field_D(self.xi_D, points)
        return tA, tD, hA, hD

    def margin(self, points: ArrayLike) -> NDArray[np.float64]:
        """t_D - t_A at ``points`` (..., 2): >= 0 exactly on C."""
        tA, _ = self.field_A(self.xi_A, points)
        tD, _ = self.field_D(self.xi_D, points)
        return tD - tA

    def margin_at(self, p: ArrayLike) -> float:
        """Scalar t_D - t_A at one point (fast path for root finding)."""
        x, y = float(p[0]), float(p[1])
        return self.field_D.at_point(self.xi_D, x, y)[0] - self.field_A.at_point(self.xi_A, x, y)[0]

    def contains(self, points: ArrayLike) -> NDArray[np.bool_]:
        """Membership of C (batched)."""
        return self.margin(points) >= 0

    def bounding_radius(self) -> float:
        """A radius about x_A that contains C (length).

        From t_A >= |x - x_A| / v_A and t_D <= |x - x_D| + (2 pi + 2) R_D (turn, then go
        straight): x in C implies |x - x_A| (1/v_A - 1/v_D) <= |x_A - x_D|/v_D + (2 pi + 2)
        R_D / v_D.
        """
        vA, vD = self.field_A.speed, self.field_D.speed
        if vA >= vD:
            return math.inf
        d = math.dist(self.xi_A[:2], self.xi_D[:2])
        slack = (d + (2 * math.pi + 2) * self.field_D.radius) / vD
        return slack / (1 / vA - 1 / vD)

    def boundary(self, spacing: float | None = None) -> DominanceBoundary:
        """Every boundary curve of C, refined onto the set's edge.

        Parameters
        ----------
        spacing : float, optional
            Grid spacing (length) used to locate the boundary; components thinner than
            about this can be missed. Default: min(R_A, R_D, extent) / 12, the turning radii
            of holonomic vehicles (0) left out.
        """
        return _boundary(self, spacing)


def dominance_region(
    xi_A: ArrayLike, xi_D: ArrayLike, field_A: TimeField, field_D: TimeField
) -> DominanceRegion:
    """C = {x : t_A(x) <= t_D(x)} for an intruder and a defender with given time fields.

    Parameters
    ----------
    xi_A, xi_D : array_like, shape (3,)
        Intruder and defender configurations (x, y, heading): lengths, heading in radians
        from +x counter-clockwise, in any one frame (global or head-on local).
    field_A, field_D : TimeField
        The intruder's and the defender's time fields; with a capture radius eps > 0 on the
        defender's, t_D is its time to come within eps of x: C_eps. The game's two fields
        are :func:`reach.game.intruder_field` and :func:`reach.game.defender_field`.

    Returns
    -------
    DominanceRegion
        C in the frame of ``xi_A`` and ``xi_D``.

    See Also
    --------
    reach.game.head_on : C at the head-on engagement, by its radius.
    reach.sets.apollonius_circle : The holonomic counterpart.

    Examples
    --------
    >>> import math
    >>> from reach.game import defender_field, intruder_field
    >>> from reach.params import GameParams
    >>> from reach.sets import dominance_region
    >>> p = GameParams.paper()
    >>> C = dominance_region((11.0, 0.0, math.pi), (8.0, 0.0, 0.0), intruder_field(p),
    ...                      defender_field(p))
    >>> C.contains([(12.0, 0.0), (0.0, 0.0)]).tolist()
    [True, True]
    """
    return DominanceRegion(
        tuple(float(v) for v in np.asarray(xi_A, float)),
        tuple(float(v) for v in np.asarray(xi_D, float)),
        field_A,
        field_D,
    )


@dataclass(frozen=True)
class ExtremePoint:
    """The point of C closest to (or farthest from) a centre.

    Attributes
    ----------
    point : tuple of float
        The extreme point (frame of the region).
    distance : float
        Its distance from ``centre``.
    centre : tuple of float
    inside : bool
        True when the centre itself lies in C (closest distance 0).
    """

    point: tuple[float, float]
    distance: float
    centre: tuple[float, float]
    inside: bool = False


@dataclass(frozen=True)
class DominanceBoundary:
    """The boundary of C as closed loops (outer loops CCW, holes CW).

    Attributes
    ----------
    region : DominanceRegion
    loops : tuple of Loop
        Vertices lie on the edge of C: where the edge is the level curve t_A = t_D their
        residual |t_A - t_D| is at rounding level; where a time jumps across the edge
        (turning circles) the residual is the jump.
    spacing : float
        Grid spacing used to locate the loops (length).
    """

    region: DominanceRegion
    loops: tuple[Loop, ...]
    spacing: float

    def __repr__(self) -> str:
        return (f"DominanceBoundary({self.region!r}, {len(self.loops)} loop(s), "
                f"{self.n_components} component(s), area {self.area:.6g}, "
                f"spacing {self.spacing:.3g})")

    @property
    def area(self) -> float:
        """Area of C from the refined polygons (chordal error O(spacing^2 * curvature))."""
        return float(sum(lp.signed_area for lp in self.loops))

    @property
    def n_components(self) -> int:
        """Number of connected components (outer loops)."""
        return sum(not lp.is_hole for lp in self.loops)

    def vertices(self) -> NDArray[np.float64]:
        """All boundary vertices stacked, shape (n, 2)."""
        if not self.loops:
            return np.empty((0, 2))
        return np.concatenate([lp.vertices for lp in self.loops])

    def closest_to(self, centre: ArrayLike = (0.0, 0.0), tol: float = 1e-10) -> ExtremePoint:
        """The point of C closest to ``centre``, refined on the boundary to ``tol``."""
        return self._extreme(centre, tol, closest=True)

    def farthest_from(self, centre: ArrayLike = (0.0, 0.0), tol: float = 1e-10) -> ExtremePoint:
        """The point of C farthest from ``centre``, refined on the boundary to ``tol``."""
        return self._extreme(centre, tol, closest=False)

    def _extreme(self, centre, tol, closest):
        c = np.asarray(centre, dtype=float)
        cc = (float(c[0]), float(c[1]))
        if closest and bool(self.region.contains(c)):
            return ExtremePoint(cc, 0.0, cc, inside=True)
        best = None
        for lp in self.loops:
            d = np.linalg.norm(lp.vertices - c, axis=1)
            k = int(np.argmin(d) if closest else np.argmax(d))
            cand = refine_along_boundary(
                self.region.margin_at, lp.vertices, k,
                lambda p: float(np.hypot(*(p - c))) * (1 if closest else -1),
                self.spacing, tol,
            )
            if best is None or cand[1] < best[1]:
                best = cand
        point, val = best
        return ExtremePoint(tuple(float(v) for v in point), abs(val), cc)


def _boundary(region: DominanceRegion, spacing: float | None) -> DominanceBoundary:
    rA, rD = region.field_A.radius, region.field_D.radius
    xA = np.asarray(region.xi_A[:2])
    # a coarse pass over the provable bounding disk locates C; the fine grid covers it
    Rb = region.bounding_radius()
    if not math.isfinite(Rb):
        raise ValueError("dominance region: the intruder must be slower than the defender")
    coarse_h = max(min(rA, rD) / 3.0, Rb / 200.0)
    n = int(math.ceil(2 * Rb / coarse_h)) + 1
    xs = np.linspace(xA[0] - Rb, xA[0] + Rb, n)
    ys = np.linspace(xA[1] - Rb, xA[1] + Rb, n)
    X, Y = np.meshgrid(xs, ys)
    ins = region.contains(np.stack([X, Y], -1))
    if not ins.any():
        # C can be smaller than the coarse cells near x_A; fall back to a local window
        lo = xA - 2 * max(rA + rD, coarse_h)
        hi = xA + 2 * max(rA + rD, coarse_h)
    else:
        pad = 2 * coarse_h
        lo = np.array([X[ins].min(), Y[ins].min()]) - pad
        hi = np.array([X[ins].max(), Y[ins].max()]) + pad
    extent = float(np.max(hi - lo))
    # a holonomic vehicle (radius 0) has no features of its own size: the extent rules
    h = spacing if spacing is not None else min(r for r in (rA, rD, extent) if r > 0) / 12.0
    if not (np.isfinite(h) and h > 0):
        raise ValueError(f"spacing must be > 0, got {spacing}")
    nx = int(math.ceil((hi[0] - lo[0]) / h)) + 3
    ny = int(math.ceil((hi[1] - lo[1]) / h)) + 3
    if nx * ny > MAX_GRID_POINTS:
        raise ResolutionError(
            f"dominance region: resolving C needs a {nx} x {ny} grid (spacing {h:.3g} over a "
            f"{extent:.3g}-wide window; R_A={rA:.3g}, R_D={rD:.3g}), more than "
            f"{MAX_GRID_POINTS} points; these parameters are outside what the grid method "
            "resolves"
        )
    xs = lo[0] - h + h * np.arange(nx)
    ys = lo[1] - h + h * np.arange(ny)
    try:
        loops = grid_loops(region.margin, xs, ys)
    except ValueError as exc:  # C reaches past the window the coarse pass located
        raise ResolutionError(
            f"dominance region: {exc} (the coarse pass, spacing {coarse_h:.3g}, missed part "
            f"of C; R_A={rA:.3g}, R_D={rD:.3g})"
        ) from None
    loops = cut_horns(region, loops, h)  # thinner than the grid near x_D and x_A
    return DominanceBoundary(region, tuple(loops), float(h))


def _point_on_normal(margin, base, normal, span):
    """The edge of {margin >= 0} on the line base + eta * normal, |eta| <= span, or None."""

    def g(eta):
        return float(margin(base + eta * normal))

    ga, gb = g(-span), g(span)
    if (ga >= 0) == (gb >= 0):
        return None
    eta = brentq(g, -span, span, xtol=1e-14, rtol=4 * np.finfo(float).eps, maxiter=200)
    # brentq returns a point of the bracket; keep the inside one
    p = base + eta * normal
    return p


def refine_along_boundary(
    margin: Callable[[NDArray], NDArray],
    vertices: NDArray[np.float64],
    k: int,
    objective: Callable[[NDArray], float],
    spacing: float,
    tol: float = 1e-10,
) -> tuple[NDArray[np.float64], float]:
    """Minimize ``objective`` over the boundary near vertex ``k`` of a loop.

    The boundary is parametrized locally as a graph over the chord through the neighbouring
    vertices: for s in [-w, w], the edge point on the normal line at vertices[k] + s u is
    found by root bracketing on ``margin``; ``objective`` is then minimized over s (bounded
    Brent, to ``tol`` in s). Falls back to the vertex if the local graph breaks down.

    Returns (point, objective value).
    """
    n = len(vertices)
    v = vertices[k]
    chord = vertices[(k + 1) % n] - vertices[(k - 1) % n]
    w = float(np.linalg.norm(chord))
    best = (v, objective(v))
    if w == 0:
        return best
    u = chord / w
    nrm = np.array([-u[1], u[0]])
    span = 2.0 * spacing

    def point(s):
        return _point_on_normal(margin, v + s * u, nrm, span)

    def obj(s):
        p = point(s)
        return 1e30 if p is None else objective(p)  # finite: Brent interpolates

    res = minimize_scalar(obj, bounds=(-w, w), method="bounded", options={"xatol": tol})
    if np.isfinite(res.fun) and res.fun < best[1]:
        p = point(res.x)
        if p is not None:
            best = (p, float(res.fun))
    return best
