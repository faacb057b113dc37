"""The time field of a holonomic vehicle: speed only, no turn constraint.

A holonomic vehicle moves in any direction at speed up to ``speed`` and changes direction at
once, so its minimum time to a point is the distance over the speed, and to a pose (x, y,
heading) the same: the heading is free to change on arrival. It arrives heading the way it
travelled (the start's heading when it is already there). With a capture radius eps its time
is that of coming within eps, (distance - eps)^+ / speed, and it arrives on the eps-circle
on the segment towards the point. :class:`HolonomicTimeField` meets the
:class:`~reach.dubins.TimeField` contract with ``turn_rate`` = inf and ``radius`` = 0, so the
sets and the game run on it unchanged; :func:`straight_path` is the motion the simulator
plays (one straight segment). Frame: global; lengths, times, radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins.path import DubinsPath
from reach.params import check_nonnegative_finite, check_positive_finite

__all__ = ["HolonomicTimeField", "straight_path"]


def straight_path(start: ArrayLike, point: ArrayLike) -> DubinsPath:
    """A holonomic vehicle's shortest path from ``start`` (x, y, heading) to ``point``
    (x, y): one straight segment, the heading turned at once onto it (kept when the vehicle
    is there already). Global frame; lengths, radians.

    Parameters
    ----------
    start : array_like, shape (3,)
        The start configuration.
    point : array_like, shape (2,)
        The goal point.

    Returns
    -------
    DubinsPath
        Word ``S`` of length |point - start|, radius inf (no turn: the motion's acceleration
        bound speed^2 / radius is 0), starting at the start's point with the heading of
        travel.

    Examples
    --------
    >>> from reach.dubins import straight_path
    >>> p = straight_path((0.0, 0.0, 2.0), (3.0, 4.0))
    >>> p.word, p.length, [round(v, 6) for v in p.end]
    ('S', 5.0, [3.0, 4.0, 0.927295])
    """
    x0, y0, h0 = (float(v) for v in np.asarray(start, float))
    x1, y1 = (float(v) for v in np.asarray(point, float)[:2])
    d = math.hypot(x1 - x0, y1 - y0)
    h = math.atan2(y1 - y0, x1 - x0) if d > 0.0 else h0
    return DubinsPath((x0, y0, h), math.inf, "S", (d,))


@dataclass(frozen=True)
class HolonomicTimeField:
    """Time field of a holonomic vehicle: time = (distance - capture radius)^+ / speed.

    Parameters
    ----------
    speed : float
        Largest speed (length / time), > 0.
    capture_radius : float, optional
        eps (length), >= 0: the times are to come within eps of a point (0: to the point).
    """

    speed: float
    capture_radius: float = 0.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed", check_positive_finite("speed", self.speed))
        object.__setattr__(self, "capture_radius",
                           check_nonnegative_finite("capture_radius", self.capture_radius))

    @property
    def turn_rate(self) -> float:
        """inf: no turn constraint (rad / time)."""
        return math.inf

    @property
    def radius(self) -> float:
        """0: the turning radius speed / turn_rate of an unconstrained vehicle (length)."""
        return 0.0

    def _offsets(self, start: ArrayLike, points: ArrayLike):
        s = np.asarray(start, float)
        p = np.asarray(points, float)
        dx, dy = p[..., 0] - s[..., 0], p[..., 1] - s[..., 1]
        return s, dx, dy, np.hypot(dx, dy)

    def __call__(self, start: ArrayLike,
                 points: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Minimum times to ``points`` (..., 2) and the arrival headings (the direction of
        travel; the start's heading where no travel is needed), global frame."""
        s, dx, dy, d = self._offsets(start, points)
        t = np.maximum(d - self.capture_radius, 0.0) / self.speed
        moved = d > self.capture_radius
        h = np.where(moved, np.arctan2(dy, dx), np.broadcast_to(s[..., 2], d.shape))
        return t, h

    def to_pose(self, start: ArrayLike, goals: ArrayLike) -> NDArray[np.float64]:
        """Minimum times to the poses ``goals`` (..., 3): the heading is free to change at
        once, so the time to the pose's point."""
        return self(start, np.asarray(goals, float)[..., :2])[0]

    def at_point(self, start: tuple[float, float, float], x: float,
                 y: float) -> tuple[float, float]:
        """(time, arrival heading) to the one point (x, y)."""
        dx, dy = x - start[0], y - start[1]
        d = math.hypot(dx, dy)
        if d <= self.capture_radius:
            return 0.0, float(start[2])
        return (d - self.capture_radius) / self.speed, math.atan2(dy, dx)

    def arrival_states(self, start: ArrayLike, points: ArrayLike) -> NDArray[np.float64]:
        """(x, y, heading) when the time to ``points`` (..., 2) runs out: at the point for
        point capture, else eps short of it on the segment from the start (the start itself
        when it is within eps); (..., 3)."""
        s, dx, dy, d = self._offsets(start, points)
        t, h = self(start, points)
        with np.errstate(invalid="ignore", divide="ignore"):
            k = np.where(d > 0.0, self.speed * t / np.where(d > 0.0, d, 1.0), 0.0)
        x = s[..., 0] + k * dx
        y = s[..., 1] + k * dy
        return np.stack(np.broadcast_arrays(x, y, h), axis=-1)
