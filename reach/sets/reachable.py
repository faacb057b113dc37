"""Finite-time reachable sets of a Dubins vehicle, and the holonomic baselines.

The reachable set of a vehicle with speed v and turn-rate bound omega (turning radius
R = v / omega) started at the configuration xi0 = (x0, y0, psi0) is

    R(xi0, T) = {x in the plane : t(x) <= T},

t the minimum time to the point x with the final heading free. Frame: global, headings in
radians from +x, counter-clockwise positive; lengths in the units of ``speed * T``.

Boundary (Cockayne & Hall 1975; optimal words from Bui, Soueres, Boissonnat & Laumond
1994). Write L = v T / R = omega T for the normalised path length and work in the vehicle's
frame at unit radius (start at the origin heading +x, turning circles centred at (0, +-1)).
Every boundary point is either the end of an optimal path of length exactly L, of the words
LS, RS (arc a, then straight L - a) or RL, LR (arc a, then the opposite arc L - a > pi, which
ends inside a turning circle), or a point of a turning circle reached by a plain arc shorter
than L, where t jumps (inside the circle the vehicle needs a loop) and the set stops although
t < T there. The set is symmetric about the start's heading line; in the upper half

- ``L <= pi``: LS front a in [0, L], then the left circle back to the start ("arc");
- ``pi < L <= L_FRONTS_MEET``: LS front, then the RL curve a in [0, a_M] into the left
  circle up to its second crossing M of the circle, then the circle back to the start
  ("notch");
- ``L_FRONTS_MEET < L < 2 pi``: the LS and RS fronts meet behind the start, which encloses one
  hole (region behind the start and the two notches); outer boundary LS a in [0, a_1], hole
  boundary LS a in [a_2, L], RL a in [0, a_M], circle arc ("hole");
- ``2 pi <= L < L_HOLES_END``: two holes, one in each turning circle, each bounded by an RL
  (LR) curve a in [a_P, a_M] and a circle arc ("two-holes");
- ``L >= L_HOLES_END``: simply connected, bounded by the LS and RS fronts ("simple").

Here a_1, a_2 are the roots of the LS front's crossing of the heading line,
``1 - cos a + (L - a) sin a = 0``, and a_P, a_M are the roots of
``2 sin(a / 2) + sin(L - 3 a / 2) = 0`` (the RL end point on the left circle). Every vertex is
evaluated from these closed forms (no grid, no contouring), so its time is T to rounding;
areas and lengths are closed-form integrals (Green's theorem on each piece).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import brentq

from reach.dubins import DubinsTimeField
from reach.params import check_positive_finite

__all__ = [
    "L_FRONTS_MEET",
    "L_HOLES_END",
    "ApolloniusCircle",
    "BoundaryLoop",
    "BoundaryPiece",
    "Disk",
    "ReachableBoundary",
    "apollonius_circle",
    "holonomic_disk",
    "in_reachable_set",
    "reachable_boundary",
]

TWO_PI = 2.0 * math.pi

#: Normalised length omega*T at which the LS and RS fronts first meet behind the start (at
#: (-R, 0) in the vehicle frame): 1 + 3 pi / 2. Beyond it the set has a hole.
L_FRONTS_MEET = 1.0 + 1.5 * math.pi

#: Normalised length omega*T from which the set is simply connected again (the two holes in
#: the turning circles close): the double root of 2 sin(a/2) + sin(L - 3a/2) in a.
L_HOLES_END = 6.59058035826409

_ROOT_XTOL = 1e-15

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


@dataclass(frozen=True)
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

    def closed(self) -> NDArray[np.float64]:
        """Vertices with the first repeated at the end, shape (m + 1, 2)."""
        return np.vstack([self.vertices, self.vertices[:1]])


@dataclass(frozen=True)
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


# --------------------------------------------------------------------------- pieces
#
# Unit radius, vehicle frame. Upper-half pieces are described by (word, p0, p1) with the
# parameter running from p0 to p1 in traversal order (LS, RL: p increasing; "L": p
# decreasing). Lower-half pieces are their mirror images (x, -y), traversed in reverse.


def _ls(a, L):
    """LS end points and the direction of increasing a, as (x, y, tx, ty)."""
    sgm = L - a
    ca, sa = np.cos(a), np.sin(a)
    return sa + sgm * ca, 1.0 - ca + sgm * sa, -sa, ca


def _rl(a, L):
    u = L - 2.0 * a
    ca, sa, cu, su = np.cos(a), np.sin(a), np.cos(u), np.sin(u)
    dx, dy = ca - cu, -(sa + su)
    norm = np.hypot(dx, dy)
    return 2.0 * sa + su, 2.0 * ca - 1.0 - cu, dx / norm, dy / norm


def _arc(phi, L):
    c, s = np.cos(phi), np.sin(phi)
    return s, 1.0 - c, c, s


def _piece_length(word, p0, p1, L):
    if word == "LS":  # speed L - a
        return abs(0.5 * ((L - p0) ** 2 - (L - p1) ** 2))
    if word == "RL":  # speed 4 sin((L - a) / 2), second arc L - a in (pi, 2 pi)
        return abs(8.0 * (math.cos(0.5 * (L - p1)) - math.cos(0.5 * (L - p0))))
    return abs(p1 - p0)


def _piece_param(word, p0, p1, L, sigma):
    """Parameter at arc length ``sigma`` from the piece's first point (towards p1)."""
    sgn = math.copysign(1.0, p1 - p0)
    if word == "LS":
        return L - np.sqrt(np.maximum((L - p0) ** 2 - sgn * 2.0 * sigma, 0.0))
    if word == "RL":
        c = np.clip(math.cos(0.5 * (L - p0)) + sgn * sigma / 8.0, -1.0, 1.0)
        return L - 2.0 * np.arccos(c)
    return p0 + sgn * sigma


def _piece_green(word, p0, p1, L):
    """Closed-form integral of x dy - y dx along the upper piece from p0 to p1."""
    if word == "LS":

        def F(a):
            s = L - a
            return -(s**3) / 3.0 - s * math.cos(a) - math.sin(a)

    elif word == "RL":

        def F(a):
            return -6.0 * a - 6.0 * math.sin(L - a) + 2.0 * math.sin(a) + math.sin(L - 2.0 * a)

    else:

        def F(p):
            return p - math.sin(p)

    return F(p1) - F(p0)


_EVAL = {"LS": _ls, "RL": _rl, "L": _arc}
_MIRROR = {"LS": "RS", "RL": "LR", "L": "R"}


# --------------------------------------------------------------------------- structure


def _y_ls(a, L):
    return 1.0 - math.cos(a) + (L - a) * math.sin(a)


def _g_rl(a, L):
    return 2.0 * math.sin(0.5 * a) + math.sin(L - 1.5 * a)


def _dg_rl(a, L):
    return 0.5 * (2.0 * math.cos(0.5 * a) - 3.0 * math.cos(L - 1.5 * a))


def _rl_circle_angle(a, L, wrap_positive):
    x = 2.0 * math.sin(a) + math.sin(L - 2.0 * a)
    y = 2.0 * math.cos(a) - 1.0 - math.cos(L - 2.0 * a)
    phi = math.atan2(x, 1.0 - y)
    return phi % TWO_PI if wrap_positive else phi


def _structure(L):
    """Regime and loops as lists of upper-half pieces (word, p0, p1, first_on_level_set).

    Each loop is ``(upper pieces, mirrored)``: ``mirrored`` True means the loop continues with
    the mirror images of its upper pieces in reverse order (a loop symmetric about the
    heading line); False means the loop is made of its listed pieces alone; ``"lower"`` means
    it is made of the mirror images of its listed pieces, in the listed order.
    """
    pi = math.pi
    if L >= 7.0:  # well past L_HOLES_END; below it the holes are found, not assumed
        a1 = brentq(_y_ls, pi, 1.5 * pi, args=(L,), xtol=_ROOT_XTOL)
        return "simple", [([("LS", 0.0, a1, True)], True)]
    if L >= TWO_PI:
        a1 = brentq(_y_ls, pi, 1.5 * pi, args=(L,), xtol=_ROOT_XTOL)
        # g is unimodal on [L - 2 pi, pi] with g' < 0 at the left end and g' > 0 at a = 2.
        lo, hi = L - TWO_PI, pi
        a_min = brentq(_dg_rl, lo, 2.0, args=(L,), xtol=_ROOT_XTOL)
        loops = [([("LS", 0.0, a1, True)], True)]
        if _g_rl(a_min, L) < 0.0:
            g_lo = _g_rl(lo, L)
            a_p = lo if g_lo <= 0.0 else brentq(_g_rl, lo, a_min, args=(L,), xtol=_ROOT_XTOL)
            a_m = brentq(_g_rl, a_min, hi, args=(L,), xtol=_ROOT_XTOL)
            phi_p = _rl_circle_angle(a_p, L, False)
            phi_m = _rl_circle_angle(a_m, L, False)
            loops.append(([("RL", a_p, a_m, False), ("L", phi_m, phi_p, False)], False))
            loops.append(([("L", phi_p, phi_m, False), ("RL", a_m, a_p, False)], "lower"))
            return "two-holes", loops
        return "simple", loops
    if L <= pi:
        return "arc", [([("LS", 0.0, L, True), ("L", L, 0.0, True)], True)]
    g0 = _g_rl(0.0, L)
    a_m = 0.0 if g0 >= 0.0 else brentq(_g_rl, 0.0, L - pi, args=(L,), xtol=_ROOT_XTOL)
    phi_m = _rl_circle_angle(a_m, L, True)
    inner = [("RL", 0.0, a_m, True), ("L", phi_m, 0.0, False)]
    if L <= L_FRONTS_MEET:
        return "notch", [([("LS", 0.0, L, True), *inner], True)]
    a1 = brentq(_y_ls, pi, 1.5 * pi, args=(L,), xtol=_ROOT_XTOL)
    a2 = brentq(_y_ls, 1.5 * pi, L, args=(L,), xtol=_ROOT_XTOL)
    return "hole", [([("LS", 0.0, a1, True)], True), ([("LS", a2, L, True), *inner], True)]


def _expand(upper, mirrored):
    """Full piece list: (word_upper, p0, p1, first_on_level_set, mirror) in loop order."""
    if mirrored == "lower":  # a loop made of mirror images only (the lower hole)
        return [(w, p0, p1, f, True) for (w, p0, p1, f) in upper]
    pieces = [(w, p0, p1, f, False) for (w, p0, p1, f) in upper]
    if mirrored:
        for w, p0, p1, _ in reversed(upper):
            # It starts at the upper piece's last point: for LS (J or X_1) t = T; for RL (M,
            # on the circle) and for a circle arc (the start) t < T.
            pieces.append((w, p1, p0, w == "LS", True))
    return pieces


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
    lengths = [_piece_length(w, p0, p1, L) for (w, p0, p1, _, _) in pieces]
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
        p = _piece_param(w, p0, p1, L, np.arange(k) * (ell / k))
        p[0] = p0
        x, y, tx, ty = _EVAL[w](p, L)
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
        green += ymir * _piece_green(w, p0, p1, L)
        word = _MIRROR[w] if mirror else w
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
    regime, loops = _structure(L)
    outer = _expand(*loops[0])
    outer_len = sum(_piece_length(w, p0, p1, L) for (w, p0, p1, _, _) in outer)
    spacing = outer_len / n_vertices
    built = [_build_loop(outer, L, n_vertices, spacing, False, R, rot, origin)]
    for upper, mirrored in loops[1:]:
        built.append(_build_loop(_expand(upper, mirrored), L, None, spacing, True, R, rot, origin))
    s = s.copy()
    s.flags.writeable = False
    return ReachableBoundary(s, T, speed, turn_rate, regime, tuple(built))


# --------------------------------------------------------------------------- holonomic


@dataclass(frozen=True)
class Disk:
    """A closed disk (or a batch of disks), global frame.

    Attributes
    ----------
    center : ndarray, shape (..., 2)
        Centre(s) (length units).
    radius : ndarray, shape (...)
        Radius (length units), >= 0.
    """

    center: NDArray[np.float64]
    radius: NDArray[np.float64]

    @property
    def area(self) -> NDArray[np.float64]:
        return np.pi * np.asarray(self.radius) ** 2

    def contains(self, points: ArrayLike) -> NDArray[np.bool_]:
        """Whether ``points`` (..., 2) lie in the closed disk(s); broadcasts."""
        p = np.asarray(points, dtype=float)
        d = np.hypot(p[..., 0] - self.center[..., 0], p[..., 1] - self.center[..., 1])
        return d <= self.radius

    def boundary(self, n_vertices: int = 1000) -> NDArray[np.float64]:
        """Counter-clockwise circle polyline, shape (..., n, 2), first vertex not repeated."""
        th = np.linspace(0.0, TWO_PI, int(n_vertices), endpoint=False)
        r = np.asarray(self.radius)[..., None]
        return np.stack(
            [self.center[..., :1] + r * np.cos(th), self.center[..., 1:] + r * np.sin(th)],
            axis=-1,
        )


@dataclass(frozen=True)
class ApolloniusCircle(Disk):
    """The holonomic dominance region of an intruder: the Apollonius disk.

    The circle is the set of points the intruder (speed ``nu``) and a unit-speed defender
    reach at the same time, |x - x_A| / nu = |x - x_D|; the disk is where the intruder is
    first or tied (it contains x_A). Global frame.

    Attributes
    ----------
    center, radius
        As for :class:`Disk`: centre alpha x_A - beta x_D, radius gamma |x_A - x_D|, with
        alpha = 1 / (1 - nu^2), beta = nu^2 alpha, gamma = nu alpha.
    x_A, x_D : ndarray, shape (..., 2)
        Intruder and defender positions (length units).
    nu : ndarray
        Intruder speed as a fraction of the defender's, in (0, 1).
    """

    x_A: NDArray[np.float64]
    x_D: NDArray[np.float64]
    nu: NDArray[np.float64]


def _points(name: str, a: ArrayLike) -> NDArray[np.float64]:
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != 2:
        raise ValueError(f"{name} must have shape (..., 2), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def holonomic_disk(center: ArrayLike, T: ArrayLike, speed: ArrayLike) -> Disk:
    """Reachable set of a holonomic (heading-free) agent: the disk of radius v T.

    Parameters
    ----------
    center : array_like, shape (..., 2)
        Start position(s), global frame (length units).
    T : array_like
        Time horizon(s) (time units), >= 0.
    speed : array_like
        Speed(s) (length / time), > 0.

    Returns
    -------
    Disk
        Centre ``center`` and radius ``speed * T``, broadcast over the leading axes.
    """
    c = _points("center", center)
    T = np.asarray(T, dtype=float)
    v = np.asarray(speed, dtype=float)
    if not np.all(np.isfinite(T)) or np.any(T < 0):
        raise ValueError(f"T must be finite and >= 0, got {T!r}")
    if not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise ValueError(f"speed must be finite and > 0, got {v!r}")
    r = v * T
    shape = np.broadcast_shapes(c.shape[:-1], r.shape)
    return Disk(np.broadcast_to(c, shape + (2,)).copy(), np.broadcast_to(r, shape).copy())


def apollonius_circle(x_A: ArrayLike, x_D: ArrayLike, nu: ArrayLike) -> ApolloniusCircle:
    """The Apollonius circle of an intruder (speed nu) against a unit-speed defender.

    Parameters
    ----------
    x_A, x_D : array_like, shape (..., 2)
        Intruder and defender positions, global frame (length units); broadcast.
    nu : array_like
        Speed ratio in (0, 1).

    Returns
    -------
    ApolloniusCircle
        Centre alpha x_A - beta x_D and radius gamma |x_A - x_D|, alpha = 1 / (1 - nu^2),
        beta = nu^2 alpha, gamma = nu alpha (the paper's statement).
    """
    a = _points("x_A", x_A)
    d = _points("x_D", x_D)
    nu = np.asarray(nu, dtype=float)
    if not np.all(np.isfinite(nu)) or np.any((nu <= 0) | (nu >= 1)):
        raise ValueError(f"nu must be in (0, 1), got {nu!r}")
    alpha = 1.0 / (1.0 - nu**2)
    beta = nu**2 * alpha
    gamma = nu * alpha
    center = alpha[..., None] * a - beta[..., None] * d
    radius = gamma * np.hypot(a[..., 0] - d[..., 0], a[..., 1] - d[..., 1])
    shape = np.broadcast_shapes(center.shape[:-1], radius.shape)
    a, d = np.broadcast_to(a, shape + (2,)).copy(), np.broadcast_to(d, shape + (2,)).copy()
    return ApolloniusCircle(
        np.broadcast_to(center, shape + (2,)).copy(),
        np.broadcast_to(radius, shape).copy(),
        a,
        d,
        np.broadcast_to(nu, shape).copy(),
    )
