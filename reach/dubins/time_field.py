"""Time fields: a vehicle's minimum time from a start configuration to points and poses.

:class:`TimeField` is the contract the sets (:mod:`reach.sets`) are built on;
:class:`DubinsTimeField` satisfies it in closed form and :class:`ocp.OCPTimeField` by
minimum-time optimal control, so a reachable set or a dominance region built on the OCP
field is the ground truth for the one built on the closed form. Frame: global; a
configuration is (x, y, heading), heading in radians from +x, counter-clockwise positive.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins.kernels import point_length
from reach.dubins.shortest import length_to_point, length_to_pose
from reach.params import check_positive_finite

__all__ = ["DubinsTimeField", "PointCaptureField", "TimeField", "point_arrival_states"]


@runtime_checkable
class TimeField(Protocol):
    """What a time field provides (frame: global; lengths, times, radians): ``speed``
    (length / time), ``turn_rate`` (rad / time), ``radius`` = speed / turn_rate, and the
    ``capture_radius`` eps (length) its times are to: the time to come within eps of a point,
    0 for point capture (the time to the point itself). :meth:`arrival_states` gives where
    the vehicle is when its time runs out: at the point for point capture, on the eps-circle
    about it otherwise."""

    speed: float
    turn_rate: float

    @property
    def radius(self) -> float: ...

    @property
    def capture_radius(self) -> float: ...

    def arrival_states(self, start: ArrayLike, points: ArrayLike) -> NDArray[np.float64]:
        """The configurations (x, y, heading) on arrival at ``points`` (..., 2): (..., 3)."""
        ...

    def __call__(self, start: ArrayLike,
                 points: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Minimum times to ``points`` (..., 2), heading free, and the arrival headings."""
        ...

    def to_pose(self, start: ArrayLike, goals: ArrayLike) -> NDArray[np.float64]:
        """Minimum times to the poses ``goals`` (..., 3)."""
        ...

    def at_point(self, start: tuple[float, float, float], x: float,
                 y: float) -> tuple[float, float]:
        """(time, arrival heading) to the one point (x, y)."""
        ...


def point_arrival_states(field: TimeField, start: ArrayLike,
                         points: ArrayLike) -> NDArray[np.float64]:
    """The arrival configurations of a point-capture field: each point with the arrival
    heading of ``field(start, points)``; (..., 3), the frame of ``start`` and ``points``.

    Parameters
    ----------
    field : TimeField
        A field with ``capture_radius`` 0.
    start : array_like, shape (3,)
        The start configuration (x, y, heading).
    points : array_like, shape (..., 2)
        The points reached.

    Returns
    -------
    ndarray, shape (..., 3)
        (x, y, heading) on arrival: the point and the arrival heading (rad).

    Examples
    --------
    >>> from reach.dubins import DubinsTimeField, point_arrival_states
    >>> field = DubinsTimeField(speed=1.0, turn_rate=0.5)
    >>> point_arrival_states(field, (0.0, 0.0, 0.0), [(5.0, 0.0)]).round(4).tolist()
    [[5.0, 0.0, 0.0]]
    """
    pts = np.asarray(points, float)
    _, h = field(start, pts)
    return np.concatenate([pts, np.asarray(h)[..., None]], axis=-1)


class PointCaptureField:
    """What every point-capture field of a speed and a turn-rate bound shares: its turning
    radius, capture radius 0 and arrival states (:func:`point_arrival_states`).

    A subclass sets ``speed`` (length / time) and ``turn_rate`` (rad / time) and is called
    as a :class:`TimeField`; :class:`DubinsTimeField` and :class:`ocp.OCPTimeField` are two.
    """

    speed: float
    turn_rate: float

    @property
    def radius(self) -> float:
        """Minimum turning radius speed / turn_rate (length)."""
        return self.speed / self.turn_rate

    @property
    def capture_radius(self) -> float:
        """0: point capture (the free-heading time is to the point itself)."""
        return 0.0

    def arrival_states(self, start: ArrayLike, points: ArrayLike) -> NDArray[np.float64]:
        """(x, y, heading) on arrival at ``points`` (..., 2): each point and its arrival
        heading, (..., 3) (:func:`point_arrival_states`; NaN headings where the field's
        time is NaN)."""
        return point_arrival_states(self, start, points)


@dataclass(frozen=True)
class DubinsTimeField(PointCaptureField):
    """Closed-form time field of one vehicle: start + targets -> times, arrival headings.

    The OCP adapter in :mod:`ocp` has the same call shape, so reachable sets and dominance
    regions can run on either.

    Parameters
    ----------
    speed : float
        Constant forward speed (length / time), > 0.
    turn_rate : float
        Turn-rate bound (rad / time), > 0.

    See Also
    --------
    reach.dubins.TimeField : The contract it meets.
    reach.dubins.DiskTimeField : Capture within a radius.
    ocp.OCPTimeField : The same field by optimal control.

    Examples
    --------
    >>> from reach.dubins import DubinsTimeField
    >>> field = DubinsTimeField(speed=0.8, turn_rate=1.5)
    >>> round(field.radius, 4)
    0.5333
    >>> t, heading = field((0.0, 0.0, 0.0), [(3.0, 4.0), (5.0, 0.0)])
    >>> t.round(4).tolist()
    [6.3411, 6.25]
    >>> round(float(field.to_pose((0.0, 0.0, 0.0), (5.0, 0.0, 0.0))), 4)
    6.25
    """

    speed: float
    turn_rate: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed", check_positive_finite("speed", self.speed))
        object.__setattr__(self, "turn_rate", check_positive_finite("turn_rate", self.turn_rate))

    def __call__(
        self, start: ArrayLike, points: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Minimum times to ``points`` (..., 2) and arrival headings, global frame."""
        L, h = length_to_point(start, points, self.radius)
        return L / self.speed, h

    def to_pose(self, start: ArrayLike, goals: ArrayLike) -> NDArray[np.float64]:
        """Minimum times to poses ``goals`` (..., 3)."""
        return length_to_pose(start, goals, self.radius) / self.speed

    def at_point(
        self, start: tuple[float, float, float], x: float, y: float
    ) -> tuple[float, float]:
        """Scalar fast path of ``__call__``: (time, arrival heading) to the point (x, y)."""
        L, h = point_length(start[0], start[1], start[2], self.radius, x, y)
        return L / self.speed, h
