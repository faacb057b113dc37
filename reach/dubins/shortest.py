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

The input checks live in :mod:`reach.dubins.inputs`, the path object
(:class:`~reach.dubins.path.DubinsPath`) in :mod:`reach.dubins.path`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import batches as B
from reach.dubins import kernels as K
from reach.dubins.inputs import broadcast_inputs, one_case
from reach.dubins.kernels import ANGLE_SNAP, CLIP_TOL, POINT_WORDS, POSE_WORDS
from reach.dubins.path import DubinsPath
from reach.params import check_positive_finite

__all__ = [
    "ANGLE_SNAP", "CLIP_TOL", "POINT_WORDS", "POSE_WORDS", "length_to_point", "length_to_pose",
    "path_to_point", "path_to_pose", "solve_to_point", "solve_to_pose", "time_to_point",
    "time_to_pose",
]


def _solve(start, target, radius, width, rows=5):
    """(the first ``rows`` (of 5) rows of ``batches.solve``'s output, the broadcast
    shape). ValueError where a length is not finite: with finite inputs and radii that means
    a square overflowed in the kernels, the target being ~1e154 turning radii away or more
    (the single-path functions refuse beyond ``MAX_RADII`` (1e150)). One pass over the
    lengths when all is well."""
    s, g, r, shape = broadcast_inputs(start, target, radius, width)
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
