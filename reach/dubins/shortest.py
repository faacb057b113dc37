"""Closed-form Dubins shortest paths: to a pose (CSC/CCC) and to a point (CS/CC).

Frame: global. A configuration is ``(x, y, heading)``, heading in radians from +x,
counter-clockwise positive. ``radius`` is the minimum turning radius R = v / omega (length);
lengths are in the same unit, and time = length / speed.

The batched functions broadcast their arguments (NumPy rules over the leading axes) and run
the compiled kernels of :mod:`reach.dubins.kernels`; the ``path_*`` functions return one
:class:`DubinsPath` that can be sampled exactly.

Scale: the kernels work in turning radii, and their tolerances (``ANGLE_SNAP``,
``CLIP_TOL``: 1e-10) are in radii and radians. A target within ~1e-10 R of a turning
circle is treated as on it, so for a target ~1e-10 R from the start (R ~ 1e10 times the
distance) the answer is decided by that tolerance, not by the geometry. At the other end,
squares overflow for targets ~1e154 R away: the batched forms raise there, the single-path
forms beyond ``MAX_RADII`` (1e150).

Why this module is long: the batched and the single-path entry points share their input
checks here, and each public function carries its numpydoc Parameters and Returns.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import batches as B
from reach.dubins import kernels as K
from reach.dubins.kernels import ANGLE_SNAP, CLIP_TOL, POINT_WORDS, POSE_WORDS
from reach.dubins.vecmath import reduced
from reach.params import check_positive_finite

__all__ = [
    "ANGLE_SNAP", "CLIP_TOL", "POINT_WORDS", "POSE_WORDS", "TURN_CODES", "DubinsPath",
    "length_to_point", "length_to_pose", "path_to_point", "path_to_pose", "solve_to_point",
    "solve_to_pose", "time_to_point", "time_to_pose",
]


def _radius_array(radius: ArrayLike) -> NDArray[np.float64]:
    r = np.asarray(radius, dtype=float)
    if not np.all(np.isfinite(r)):
        raise ValueError(f"radius must be finite, got {radius!r}")
    if not np.all(r > 0):
        raise ValueError(f"radius must be > 0, got {radius!r}")
    return r


def _configs(name: str, a: ArrayLike, width: int) -> NDArray[np.float64]:
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError(f"{name} must have shape (..., {width}), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def _inputs(start, target, radius, width):
    """start (n, 3), target (n, width) and radius (n,), broadcast, C-ordered and read-only
    (the kernels' one signature), and the broadcast shape."""
    start = _configs("start", start, 3)
    target = _configs("goal" if width == 3 else "point", target, width)
    r = _radius_array(radius)
    try:
        shape = np.broadcast_shapes(start.shape[:-1], target.shape[:-1], r.shape)
    except ValueError:
        raise ValueError(
            f"start {start.shape}, {'goal' if width == 3 else 'point'} {target.shape} and "
            f"radius {r.shape} do not broadcast over their leading axes"
        ) from None
    n = math.prod(shape)
    s = np.ascontiguousarray(np.broadcast_to(start, shape + (3,)).reshape(n, 3))
    g = np.ascontiguousarray(np.broadcast_to(target, shape + (width,)).reshape(n, width))
    rr = np.ascontiguousarray(np.broadcast_to(r, shape).reshape(n))
    return B.read_only(s), B.read_only(g), B.read_only(rr), shape


def _solve(start, target, radius, width, rows=5):
    """(the first ``rows`` (of 5) rows of ``batches.solve``'s output, the broadcast
    shape). ValueError where a length is not finite: with finite inputs and radii that means
    a square overflowed in the kernels, the target being ~1e154 turning radii away or more
    (the single-path functions refuse beyond ``MAX_RADII`` (1e150)). One pass over the
    lengths when all is well."""
    s, g, r, shape = _inputs(start, target, radius, width)
    out = np.empty((rows, len(r)))
    B.solve(s, g, r, out)
    if np.isfinite(np.sum(out[0])):
        return out, shape
    bad = np.flatnonzero(~np.isfinite(out[0]))
    if len(bad) == 0:  # the sum overflowed, not a length
        return out, shape
    i, name = int(bad[0]), "goal" if width == 3 else "point"
    with np.errstate(over="ignore"):
        ratio = float(np.hypot(*(g[i, :2] - s[i, :2]))) / float(r[i])
    raise ValueError(
        f"{name} {i} (flattened) is {ratio:.3g} turning radii from its start (radius "
        f"{float(r[i]):.3g}); the closed forms overflow beyond ~1e154: rescale the problem"
    )


def length_to_pose(start: ArrayLike, goal: ArrayLike, radius: ArrayLike) -> NDArray[np.float64]:
    """Shortest Dubins length from ``start`` to the pose ``goal``.

    Parameters
    ----------
    start, goal : array_like, shape (..., 3)
        Configurations (x, y, heading), global frame; broadcast against each other.
    radius : array_like
        Minimum turning radius (length), > 0; broadcasts with the leading axes.

    Returns
    -------
    ndarray, shape (...)
        Length of the shortest of the six words LSL, LSR, RSL, RSR, RLR, LRL. ValueError
        for bad shapes or values, and for a goal ~1e154 turning radii away or more.

    See Also
    --------
    reach.dubins.path_to_pose : The path itself, one case.
    reach.dubins.time_to_pose : The time for a speed and a turn-rate bound.

    Examples
    --------
    >>> import math
    >>> from reach.dubins import length_to_pose
    >>> round(float(length_to_pose((0.0, 0.0, 0.0), (4.0, 4.0, math.pi / 2), 1.0)), 4)
    5.8134
    """
    out, shape = _solve(start, goal, radius, 3, rows=1)
    return out[0].reshape(shape)


@dataclass(frozen=True)
class PoseSolution:
    """Batched shortest paths to poses: lengths, word indices into ``POSE_WORDS``, segments."""

    length: NDArray[np.float64]
    word: NDArray[np.int64]
    segments: NDArray[np.float64]

    @property
    def words(self) -> NDArray[np.str_]:
        return np.asarray(POSE_WORDS)[self.word]


@dataclass(frozen=True)
class PointSolution:
    """Batched shortest paths to points: length, arrival heading, word index, two segments."""

    length: NDArray[np.float64]
    heading: NDArray[np.float64]
    word: NDArray[np.int64]
    segments: NDArray[np.float64]

    @property
    def words(self) -> NDArray[np.str_]:
        return np.asarray(POINT_WORDS)[self.word]


def solve_to_pose(start: ArrayLike, goal: ArrayLike, radius: ArrayLike) -> PoseSolution:
    """Like :func:`length_to_pose`, also returning the word and segment lengths (length).

    Parameters
    ----------
    start, goal, radius
        As :func:`length_to_pose`.

    Returns
    -------
    PoseSolution
        ``length`` (...), ``word`` (...) indexing :data:`POSE_WORDS` and ``segments``
        (..., 3), lengths in the unit of ``radius``.

    See Also
    --------
    reach.dubins.length_to_pose : The length only.
    reach.dubins.solve_to_point : The final heading free.

    Examples
    --------
    >>> import math
    >>> from reach.dubins import POSE_WORDS, solve_to_pose
    >>> s = solve_to_pose((0.0, 0.0, 0.0), (4.0, 4.0, math.pi / 2), 1.0)
    >>> POSE_WORDS[int(s.word)], round(float(s.length), 4)
    ('LSL', 5.8134)
    """
    out, shape = _solve(start, goal, radius, 3)
    return PoseSolution(out[0].reshape(shape), out[1].astype(np.int64).reshape(shape),
                        out[2:].T.reshape(shape + (3,)))


def solve_to_point(start: ArrayLike, point: ArrayLike, radius: ArrayLike) -> PointSolution:
    """Shortest paths to points with free final heading, with word and segments.

    Parameters
    ----------
    start, point, radius
        As :func:`length_to_point`.

    Returns
    -------
    PointSolution
        ``length`` (...), arrival ``heading`` in [-pi, pi) (global frame), ``word`` (...)
        indexing :data:`POINT_WORDS` and ``segments`` (..., 2), lengths in the unit of
        ``radius``.

    See Also
    --------
    reach.dubins.length_to_point : The length and heading only.
    reach.dubins.solve_to_pose : The final heading fixed.

    Examples
    --------
    >>> from reach.dubins import POINT_WORDS, solve_to_point
    >>> s = solve_to_point((0.0, 0.0, 0.0), (3.0, 4.0), 1.0)
    >>> POINT_WORDS[int(s.word)], s.segments.round(4).tolist()
    ('LS', [1.0233, 4.1231])
    """
    out, shape = _solve(start, point, radius, 2)
    return PointSolution(out[0].reshape(shape), out[1].reshape(shape),
                         out[2].astype(np.int64).reshape(shape), out[3:].T.reshape(shape + (2,)))


def length_to_point(
    start: ArrayLike, point: ArrayLike, radius: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Shortest Dubins length to a point with the final heading free.

    Parameters
    ----------
    start : array_like, shape (..., 3)
        Start configurations (x, y, heading), global frame.
    point : array_like, shape (..., 2)
        Target points, global frame.
    radius : array_like
        Minimum turning radius (length), > 0.

    Returns
    -------
    length : ndarray, shape (...)
        Length of the shortest CS or CC path (CC, second arc > pi, for points inside a
        turning circle; Bui, Soueres, Boissonnat & Laumond 1994).
    final_heading : ndarray, shape (...)
        Heading on arrival, in [-pi, pi), global frame.

    See Also
    --------
    reach.dubins.path_to_point : The path itself, one case.
    reach.dubins.time_to_point : The time for a speed and a turn-rate bound.
    reach.dubins.solve_to_point : With the word and the segment lengths.

    Examples
    --------
    >>> from reach.dubins import length_to_point
    >>> length, heading = length_to_point((0.0, 0.0, 0.0), [(3.0, 4.0), (5.0, 0.0)], 1.0)
    >>> length.round(4).tolist(), heading.round(4).tolist()
    ([5.1464, 5.0], [1.0233, 0.0])
    """
    out, shape = _solve(start, point, radius, 2, rows=2)
    return out[0].reshape(shape), out[1].reshape(shape)


def _speed_rate(speed: float, turn_rate: float) -> tuple[float, float]:
    return check_positive_finite("speed", speed), check_positive_finite("turn_rate", turn_rate)


def time_to_pose(
    start: ArrayLike, goal: ArrayLike, speed: float, turn_rate: float
) -> NDArray[np.float64]:
    """Minimum time to a pose for speed ``speed`` and turn-rate bound ``turn_rate``.

    Parameters
    ----------
    start, goal : array_like, shape (..., 3)
        Configurations (x, y, heading), global frame; broadcast against each other.
    speed : float
        Forward speed (length / time), > 0.
    turn_rate : float
        Turn-rate bound omega (rad / time), > 0; the turning radius is speed / turn_rate.

    Returns
    -------
    ndarray, shape (...)
        Minimum time (time units): :func:`length_to_pose` / speed.

    See Also
    --------
    reach.dubins.time_to_point : The final heading free.

    Examples
    --------
    >>> from reach.dubins import time_to_pose
    >>> round(float(time_to_pose((0.0, 0.0, 0.0), (3.0, 4.0, 0.0), 1.0, 0.5)), 4)
    17.5664
    """
    v, w = _speed_rate(speed, turn_rate)
    return length_to_pose(start, goal, v / w) / v


def time_to_point(
    start: ArrayLike, point: ArrayLike, speed: float, turn_rate: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Minimum time to a point (free heading) and the arrival heading.

    Parameters
    ----------
    start : array_like, shape (..., 3)
        Start configurations (x, y, heading), global frame.
    point : array_like, shape (..., 2)
        Target points, global frame.
    speed, turn_rate : float
        As :func:`time_to_pose`.

    Returns
    -------
    time : ndarray, shape (...)
        Minimum time (time units): :func:`length_to_point` / speed.
    final_heading : ndarray, shape (...)
        Heading on arrival, in [-pi, pi), global frame.

    See Also
    --------
    reach.dubins.time_to_pose : The final heading fixed.
    reach.dubins.DubinsTimeField : The same times as a time field of one vehicle.

    Examples
    --------
    >>> from reach.dubins import time_to_point
    >>> t, heading = time_to_point((0.0, 0.0, 0.0), (3.0, 4.0), 0.8, 1.5)
    >>> round(float(t), 4), round(float(heading), 4)
    (6.3411, 0.974)
    """
    v, w = _speed_rate(speed, turn_rate)
    L, h = length_to_point(start, point, v / w)
    return L / v, h


# --------------------------------------------------------------------------- path objects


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


MAX_RADII = 1e150  # farthest goal, in turning radii, the closed forms represent


def _one(name: str, a: ArrayLike, width: int) -> tuple[float, ...]:
    """One configuration of shape (width,) as floats, or ValueError (the path functions
    take one). Tuples and lists of numbers skip numpy (the simulator's per-game calls)."""
    if isinstance(a, tuple | list) and len(a) == width:
        try:
            vals = tuple(float(v) for v in a)
        except (TypeError, ValueError):
            vals = None
        if vals is not None and all(math.isfinite(v) for v in vals):
            return vals
    arr = np.asarray(a, dtype=float)
    if arr.shape != (width,):
        raise ValueError(f"{name} must be one configuration of shape ({width},), got shape "
                         f"{arr.shape}; use the batched functions for many")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got {arr.tolist()}")
    return tuple(float(v) for v in arr)


def _one_radius(radius) -> float:
    if isinstance(radius, float | int) and not isinstance(radius, bool):
        if math.isfinite(radius) and radius > 0:
            return float(radius)
    r = np.asarray(radius, dtype=float)
    if r.shape != ():
        raise ValueError(f"radius must be a scalar for a single path, got shape {r.shape}")
    return float(_radius_array(r))


def _check_scale(start: tuple, target: tuple, radius: float) -> None:
    """Refuse a target too many turning radii away (squares of it overflow in the kernels)."""
    ratio = math.hypot(target[0] - start[0], target[1] - start[1]) / radius
    if not ratio < MAX_RADII:  # also inf
        raise ValueError(
            f"the goal is {ratio:.3g} turning radii from the start (radius {radius:.3g}); "
            f"the closed forms represent at most {MAX_RADII:.0e}: rescale the problem"
        )


def one_case(start: ArrayLike, target: ArrayLike, radius: float, width: int
             ) -> tuple[tuple[float, ...], tuple[float, ...], float]:
    """One path's ``start`` (3,), ``target`` (``width``: 3 a goal pose, 2 a point) and
    ``radius`` as floats, or ``ValueError`` naming the bad one (also a target more than
    ``MAX_RADII`` turning radii away)."""
    start = _one("start", start, 3)
    target = _one("goal" if width == 3 else "point", target, width)
    radius = _one_radius(radius)
    _check_scale(start, target, radius)
    return start, target, radius


def path_to_pose(start: ArrayLike, goal: ArrayLike, radius: float) -> DubinsPath:
    """The shortest path from ``start`` to the pose ``goal`` (one case, global frame).

    Parameters
    ----------
    start, goal : array_like, shape (3,)
        One configuration each (x, y, heading), global frame.
    radius : float
        Minimum turning radius (length), > 0.

    Returns
    -------
    DubinsPath
        The shortest of the six words, sampleable exactly. ``ValueError`` when the goal is
        more than ``MAX_RADII`` (1e150) turning radii away.

    See Also
    --------
    reach.dubins.path_to_point : The final heading free.
    reach.dubins.length_to_pose : The length only, batched.
    reach.dubins.path_of_length : A path to the pose of a given length.

    Examples
    --------
    >>> import math
    >>> from reach.dubins import path_to_pose
    >>> path = path_to_pose((0.0, 0.0, 0.0), (4.0, 4.0, math.pi / 2), 1.0)
    >>> path.word, [round(s, 4) for s in path.segments]
    ('LSL', [0.7854, 4.2426, 0.7854])
    """
    start, goal, radius = one_case(start, goal, radius, 3)
    _, w, t, p, q = K.pose_solve(*start, radius, *goal)
    return DubinsPath(start, radius, POSE_WORDS[w], (t, p, q))


def path_to_point(start: ArrayLike, point: ArrayLike, radius: float) -> DubinsPath:
    """The shortest path from ``start`` to ``point`` with the final heading free.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    point : array_like, shape (2,)
        Target point, global frame.
    radius : float
        Minimum turning radius (length), > 0.

    Returns
    -------
    DubinsPath
        The shortest CS or CC path (word "LS", "RS", "LR" or "RL"). ``ValueError`` when
        the point is more than ``MAX_RADII`` (1e150) turning radii away.

    See Also
    --------
    reach.dubins.path_to_pose : The final heading fixed.
    reach.dubins.length_to_point : The length only, batched over many points.
    reach.dubins.time_to_point : The time for a speed and a turn-rate bound.

    Examples
    --------
    >>> import math
    >>> from reach.dubins import path_to_point
    >>> path = path_to_point((0.0, 0.0, math.pi / 2), (3.4, 2.6), 1.0)
    >>> path.word, round(path.length, 4)
    ('RS', 4.4261)
    >>> [round(float(v), 4) for v in path.end[:2]]
    [3.4, 2.6]
    """
    start, point, radius = one_case(start, point, radius, 2)
    _, w, t, u, _ = K.point_solve(*start, radius, *point)
    return DubinsPath(start, radius, POINT_WORDS[w], (t, u))
