"""Finite-time reachable sets of a Dubins vehicle: membership and the exact boundary.

The reachable set of a vehicle with speed v and turn-rate bound omega (turning radius
R = v / omega) started at the configuration xi0 = (x0, y0, psi0) is

    R(xi0, T) = {x in the plane : t(x) <= T},

t the minimum time to the point x with the final heading free. Frame: global, headings in
radians from +x, counter-clockwise positive; lengths in the units of ``speed * T``.

:func:`reachable_boundary` builds the boundary from the extremal path families (CS and CC,
Cockayne & Hall 1975): in the vehicle's frame at unit radius it is made of closed-form
pieces whose layout depends only on L = omega T (the regimes "arc", "notch", "hole",
"two-holes", "simple"; :mod:`reach.sets.reachable_pieces`). Every vertex is evaluated from
these closed forms (no grid, no contouring), so its time is T to rounding; areas and lengths
are closed-form integrals (Green's theorem on each piece). The holonomic baselines are
:mod:`reach.sets.holonomic`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import DubinsTimeField
from reach.params import check_positive_finite
from reach.sets.reachable_pieces import (
    MIRROR_WORD,
    loop_pieces,
    piece_green,
    piece_length,
    piece_parameter,
    piece_points,
    regime_loops,
)

__all__ = ["BoundaryLoop", "BoundaryPiece", "ReachableBoundary", "in_reachable_set",
           "reachable_boundary"]

TimeField = Callable[[ArrayLike, ArrayLike], tuple[NDArray[np.float64], NDArray[np.float64]]]


# --------------------------------------------------------------------------- membership


def in_reachable_set(
    start: ArrayLike,
    points: ArrayLike,
    T: ArrayLike,
    speed: float,
    turn_rate: float,
    time_field: TimeField | None = None,
    *,
    tol: float = 0.0,
) -> NDArray[np.bool_]:
    """Whether ``points`` lie in the reachable set R(start, T) = {x : t(x) <= T}.

    Parameters
    ----------
    start : array_like, shape (..., 3)
        Start configurations (x, y, heading), global frame, heading in radians from +x.
    points : array_like, shape (..., 2)
        Points, global frame; broadcast with ``start``.
    T : array_like
        Time horizon(s) (time units), >= 0; broadcast with the leading axes.
    speed : float
        Forward speed v (length / time), > 0.
    turn_rate : float
        Turn-rate bound omega (rad / time), > 0.
    time_field : callable, optional
        ``time_field(start, points) -> (times, headings)``, the free-heading minimum time.
        Defaults to the closed form ``DubinsTimeField(speed, turn_rate)``; pass the OCP
        adapter to get the same set from the optimal-control ground truth. If it has
        ``speed`` / ``turn_rate`` attributes they must match the arguments.
    tol : float, optional
        Time tolerance (time units), >= 0: a point counts as reachable if t <= T + tol.
        Use it with a numerical time field; the closed form needs none.

    Returns
    -------
    ndarray of bool, shape (...)
        True where t(x) <= T + tol. A time field that reports failure by NaN gives False.

    Examples
    --------
    >>> from reach.sets import in_reachable_set
    >>> in_reachable_set((0.0, 0.0, 0.0), [(4.0, 0.0), (-4.0, 0.0)], 5.0, 0.9, 1.0).tolist()
    [True, False]
    """
    speed = check_positive_finite("speed", speed)
    turn_rate = check_positive_finite("turn_rate", turn_rate)
    T = np.asarray(T, dtype=float)
    if not np.all(np.isfinite(T)) or np.any(T < 0):
        raise ValueError(f"T must be finite and >= 0, got {T!r}")
    tol = float(tol)
    if not (math.isfinite(tol) and tol >= 0):
        raise ValueError(f"tol must be finite and >= 0, got {tol}")
    if time_field is None:
        time_field = DubinsTimeField(speed, turn_rate)
    else:
        for name, value in (("speed", speed), ("turn_rate", turn_rate)):
            other = getattr(time_field, name, None)
            if other is not None and not math.isclose(float(other), value, rel_tol=1e-12):
                raise ValueError(f"time_field.{name} = {other} does not match {name} = {value}")
    times, _ = time_field(start, points)
    with np.errstate(invalid="ignore"):
        return np.asarray(times, dtype=float) <= T + tol


# --------------------------------------------------------------------------- result types


@dataclass(frozen=True)
class BoundaryPiece:
    """One smooth piece of a boundary loop.

    Attributes
    ----------
    word : str
        ``"LS"``, ``"RS"``, ``"RL"``, ``"LR"``: end points of paths of that word with total
        length v*T (on the level set t = T); ``"L"``, ``"R"``: an arc of the left / right
        turning circle, where t < T on the arc and jumps above T just inside the circle.
    parameter : tuple of float
        Parameter (radians) at the piece's first and last point, in traversal order: the first
        arc of the path for path words, the arc angle along the turning circle from the start
        for ``"L"`` / ``"R"``.
    start, stop : int
        The piece's vertices are ``loop.vertices[start:stop]``; its last point is the next
        piece's first vertex (cyclically), not repeated.
    length : float
        Exact arc length of the piece (length units).
    """

    word: str
    parameter: tuple[float, float]
    start: int
    stop: int
    length: float


@dataclass(frozen=True, kw_only=True)
class BoundaryLoop:
    """One closed boundary curve of a reachable set, global frame.

    Traversed with the set on the left: counter-clockwise for the outer boundary, clockwise
    for a hole. The polyline is closed by the implied edge from the last vertex to the first
    (the first vertex is not repeated).

    Attributes
    ----------
    vertices : ndarray, shape (m, 2)
        Exact boundary points (length units), roughly uniform in arc length.
    normals : ndarray, shape (m, 2)
        Unit normals pointing out of the set (into the hole for a hole). At a corner or cusp
        (a piece's first vertex) it is the normal of the piece that starts there.
    level_set : ndarray of bool, shape (m,)
        True where the vertex is the end of an optimal path of length v*T (t = T to
        rounding); False on turning-circle arcs (t < T there; the set ends because t jumps).
    pieces : tuple of BoundaryPiece
        The smooth pieces, in traversal order.
    hole : bool
        Whether the loop bounds a hole.
    length : float
        Exact length of the closed curve.
    signed_area : float
        Exact signed area enclosed (positive for the outer loop, negative for a hole).
    """

    vertices: NDArray[np.float64]
    normals: NDArray[np.float64]
    level_set: NDArray[np.bool_]
    pieces: tuple[BoundaryPiece, ...]
    hole: bool
    length: float
    signed_area: float

    def __repr__(self) -> str:
        words = "".join(p.word for p in self.pieces)
        return (f"BoundaryLoop({'hole' if self.hole else 'outer'}, {len(self.vertices)} "
                f"vertices, pieces {words}, length {self.length:.6g}, signed area "
                f"{self.signed_area:.6g})")

    def closed(self) -> NDArray[np.float64]:
        """Vertices with the first repeated at the end, shape (m + 1, 2)."""
        return np.vstack([self.vertices, self.vertices[:1]])


@dataclass(frozen=True, kw_only=True)
class ReachableBoundary:
    """The exact boundary of the Dubins reachable set R(start, T), global frame.

    Attributes
    ----------
    start : ndarray, shape (3,)
        Start configuration (x, y, heading), global frame.
    T : float
        Time horizon (time units).
    speed : float
        Forward speed (length / time).
    turn_rate : float
        Turn-rate bound (rad / time).
    regime : str
        ``"arc"``, ``"notch"``, ``"hole"``, ``"two-holes"`` or ``"simple"`` (module docstring).
    loops : tuple of BoundaryLoop
        The outer boundary first, then the holes (zero, one or two).
    """

    start: NDArray[np.float64]
    T: float
    speed: float
    turn_rate: float
    regime: str
    loops: tuple[BoundaryLoop, ...]

    def __repr__(self) -> str:
        x, y, p = (float(v) for v in self.start)
        return (f"ReachableBoundary(start=({x:.6g}, {y:.6g}, {p:.6g}), T={self.T:.6g}, "
                f"speed={self.speed:.6g}, turn_rate={self.turn_rate:.6g}, "
                f"regime={self.regime!r}, {len(self.loops)} loop(s), area {self.area:.6g})")

    @property
    def radius(self) -> float:
        """Minimum turning radius R = speed / turn_rate (length)."""
        return self.speed / self.turn_rate

    @property
    def path_length(self) -> float:
        """Length v*T of the paths whose end points form the front (length)."""
        return self.speed * self.T

    @property
    def vertices(self) -> NDArray[np.float64]:
        """Outer boundary, (n, 2), counter-clockwise, closed by the implied last edge."""
        return self.loops[0].vertices

    @property
    def holes(self) -> tuple[NDArray[np.float64], ...]:
        """Hole boundaries, each (m, 2), clockwise; empty when simply connected."""
        return tuple(loop.vertices for loop in self.loops[1:])

    @property
    def polylines(self) -> tuple[NDArray[np.float64], ...]:
        """All boundary curves, outer first."""
        return tuple(loop.vertices for loop in self.loops)

    @property
    def area(self) -> float:
        """Exact area of the set (outer area minus the holes), length^2."""
        return float(sum(loop.signed_area for loop in self.loops))

    @property
    def perimeter(self) -> float:
        """Exact total length of all boundary curves (length)."""
        return float(sum(loop.length for loop in self.loops))


def _allocate(lengths, total):
    """Integer vertex counts, each >= 1, summing to ``total``, proportional to ``lengths``."""
    lengths = np.asarray(lengths, float)
    k = len(lengths)
    if total < k:
        raise ValueError(f"n_vertices too small for {k} boundary pieces")
    share = lengths / lengths.sum() * (total - k)
    counts = 1 + np.floor(share).astype(int)
    rest = total - counts.sum()
    if rest > 0:
        counts[np.argsort(-(share - np.floor(share)))[:rest]] += 1
    return counts


def _build_loop(pieces, L, n, spacing, hole, R, rot, origin):
    lengths = [piece_length(w, p0, p1, L) for (w, p0, p1, _, _) in pieces]
    keep = [i for i, ell in enumerate(lengths) if ell > 1e-14 * max(L, 1.0)]
    pieces = [pieces[i] for i in keep]
    lengths = [lengths[i] for i in keep]
    total_len = float(sum(lengths))
    if n is None:
        n = max(8, len(pieces), int(round(total_len / spacing)))
    counts = _allocate(lengths, n)
    xs, ys, txs, tys, flags, out_pieces = [], [], [], [], [], []
    green = 0.0
    idx = 0
    for (w, p0, p1, first_flag, mirror), ell, k in zip(pieces, lengths, counts, strict=True):
        p = piece_parameter(w, p0, p1, L, np.arange(k) * (ell / k))
        p[0] = p0
        x, y, tx, ty = piece_points(w, p, L)
        sgn = math.copysign(1.0, p1 - p0)  # traversal direction along the parameter
        ymir = -1.0 if mirror else 1.0
        xs.append(x)
        ys.append(ymir * y)
        txs.append(sgn * tx)
        tys.append((sgn * ymir) * ty)
        flag = np.full(k, w != "L")
        flag[0] = first_flag
        flags.append(flag)
        # (p0, p1) is already in traversal order; the mirror y -> -y flips x dy - y dx.
        green += ymir * piece_green(w, p0, p1, L)
        word = MIRROR_WORD[w] if mirror else w
        k = int(k)
        out_pieces.append(BoundaryPiece(word, (float(p0), float(p1)), idx, idx + k, ell * R))
        idx += k
    x, y = np.concatenate(xs), np.concatenate(ys)
    tx, ty = np.concatenate(txs), np.concatenate(tys)
    (c, s), (ox, oy) = rot, origin
    vertices = np.empty((idx, 2))
    vertices[:, 0] = ox + R * (c * x - s * y)
    vertices[:, 1] = oy + R * (s * x + c * y)
    normals = np.empty((idx, 2))  # (ty, -tx), rotated by the start heading
    normals[:, 0] = c * ty + s * tx
    normals[:, 1] = s * ty - c * tx
    level_set = np.concatenate(flags)
    for arr in (vertices, normals, level_set):
        arr.flags.writeable = False  # results are values
    return BoundaryLoop(
        vertices=vertices,
        normals=normals,
        level_set=level_set,
        pieces=tuple(out_pieces),
        hole=hole,
        length=total_len * R,
        signed_area=0.5 * green * R * R,
    )


def reachable_boundary(
    start: ArrayLike,
    T: float,
    speed: float,
    turn_rate: float,
    n_vertices: int = 1000,
) -> ReachableBoundary:
    """Exact boundary of the Dubins reachable set R(start, T) = {x : t(x) <= T}.

    Built from the extremal path families (CS and CC, Cockayne & Hall 1975) in closed form,
    not from a grid; see the module docstring for the pieces in each regime of omega*T.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame, heading in radians from +x.
    T : float
        Time horizon (time units), > 0.
    speed : float
        Forward speed v (length / time), > 0.
    turn_rate : float
        Turn-rate bound omega (rad / time), > 0; turning radius R = v / omega.
    n_vertices : int, optional
        Number of vertices of the outer boundary (>= 16). Holes are sampled at the same
        spacing (at least 8 vertices each). Vertices are nearly uniform in arc length, and
        every piece's end points (corners, cusps) are vertices.

    Returns
    -------
    ReachableBoundary
        Outer loop (counter-clockwise) and holes (clockwise), exact area and perimeter.

    Notes
    -----
    The outer boundary passes through the start itself when omega*T <= 1 + 3 pi / 2: there
    the set is the thin cusp between the two turning circles ahead of the vehicle.

    Examples
    --------
    >>> from reach.sets import reachable_boundary
    >>> b = reachable_boundary((0.0, 0.0, 0.0), 5.0, 0.9, 1.0, n_vertices=400)
    >>> len(b.loops), round(b.area, 3)
    (1, 35.465)
    """
    s = np.asarray(start, dtype=float)
    if s.shape != (3,) or not np.all(np.isfinite(s)):
        raise ValueError(f"start must be a finite (x, y, heading) of shape (3,), got {start!r}")
    T = check_positive_finite("T", T)
    speed = check_positive_finite("speed", speed)
    turn_rate = check_positive_finite("turn_rate", turn_rate)
    if isinstance(n_vertices, bool) or int(n_vertices) != n_vertices or n_vertices < 16:
        raise ValueError(f"n_vertices must be an integer >= 16, got {n_vertices!r}")
    n_vertices = int(n_vertices)
    R = speed / turn_rate
    L = turn_rate * T
    rot = (math.cos(s[2]), math.sin(s[2]))
    origin = (float(s[0]), float(s[1]))
    regime, loops = regime_loops(L)
    outer = loop_pieces(*loops[0])
    outer_len = sum(piece_length(w, p0, p1, L) for (w, p0, p1, _, _) in outer)
    spacing = outer_len / n_vertices
    built = [_build_loop(outer, L, n_vertices, spacing, False, R, rot, origin)]
    for upper, mirrored in loops[1:]:
        built.append(_build_loop(loop_pieces(upper, mirrored), L, None, spacing, True, R, rot,
                                 origin))
    s = s.copy()
    s.flags.writeable = False
    return ReachableBoundary(start=s, T=T, speed=speed, turn_rate=turn_rate, regime=regime,
                             loops=tuple(built))
