"""The defender as the certificate kernels see it: configuration, turning circles, speed.

Frame: that of the region (e.g. the head-on local frame); lengths, times, radians. The
kernels of :mod:`reach.certify` (lattice, legs, gates, fields, breach) take the defender
as a :class:`DefenderRecord` (a named tuple of floats, passed by value: no reference
counting on each call), built by :meth:`DefenderModel.record`; everything reads it by name.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.certify.defender_kernels import GATE_OFFSET
from reach.dubins import TimeField
from reach.dubins.kernels import sin_cos

__all__ = ["DefenderModel", "DefenderRecord"]


class DefenderRecord(NamedTuple):
    """The defender as the compiled kernels read it (passed by value, read by name).

    Attributes
    ----------
    x, y : float
        Position, frame of the region, length units.
    heading : float
        Heading, radians from the frame's x axis.
    radius : float
        Minimum turning radius R_D, length units.
    speed : float
        Speed v_D, length per time unit.
    lx, ly, rx, ry : float
        Centres of the left and right turning circles, frame of the region.
    eps : float
        Capture radius, length units (0: point capture).
    sin, cos : float
        Sine and cosine of the heading, as ``reach.dubins.kernels.sin_cos`` gives
        them (the kernels' own values).
    """

    x: float
    y: float
    heading: float
    radius: float
    speed: float
    lx: float
    ly: float
    rx: float
    ry: float
    eps: float
    sin: float
    cos: float


@dataclass(frozen=True, kw_only=True)
class DefenderModel:
    """A defender at time 0: configuration, minimum turning radius, speed.

    Attributes
    ----------
    x, y : float
        Position (length).
    heading : float
        Heading (rad, from +x, counter-clockwise).
    radius : float
        Minimum turning radius R_D (length).
    speed : float
        Speed v_D (length / time).
    capture_radius : float
        Capture radius eps (length); 0 for point capture.

    See Also
    --------
    reach.certify.path_margin : The certificate of an intruder path.

    Examples
    --------
    >>> from reach.certify import DefenderModel
    >>> d = DefenderModel(x=8.0, y=0.0, heading=0.0, radius=2.0, speed=1.0)
    >>> d.radius, d.speed
    (2.0, 1.0)
    """

    x: float
    y: float
    heading: float
    radius: float
    speed: float
    capture_radius: float = 0.0

    @classmethod
    def from_field(cls, xi_D: ArrayLike, field_D: TimeField) -> DefenderModel:
        """The defender at ``xi_D`` (x, y, heading) with the radius, speed and capture radius
        (0 for point capture) of ``field_D``."""
        x, y, p = (float(v) for v in xi_D)
        return cls(x=x, y=y, heading=p, radius=float(field_D.radius), speed=float(field_D.speed),
                   capture_radius=float(field_D.capture_radius))

    @property
    def xi(self) -> tuple[float, float, float]:
        """(x, y, heading)."""
        return (self.x, self.y, self.heading)

    @property
    def left_centre(self) -> tuple[float, float]:
        """Centre of the left turning circle (length)."""
        return (self.x - self.radius * math.sin(self.heading),
                self.y + self.radius * math.cos(self.heading))

    @property
    def right_centre(self) -> tuple[float, float]:
        """Centre of the right turning circle (length)."""
        return (self.x + self.radius * math.sin(self.heading),
                self.y - self.radius * math.cos(self.heading))

    def centre(self, circle: int) -> tuple[float, float]:
        """Centre of turning circle ``circle``: 0 left, 1 right (the kernels' numbering)."""
        if circle == 0:
            return self.left_centre
        if circle == 1:
            return self.right_centre
        raise ValueError(f"circle must be 0 (left) or 1 (right), got {circle!r}")

    def circle_of(self, x: ArrayLike, y: ArrayLike) -> NDArray[np.int64]:
        """Which turning circle each point lies strictly inside: 0 left, 1 right, -1 neither
        (left first where the circles overlap)."""
        x = np.asarray(x, float)
        y = np.asarray(y, float)
        R2 = self.radius**2
        (lx, ly), (rx, ry) = self.left_centre, self.right_centre
        return np.where((x - lx) ** 2 + (y - ly) ** 2 < R2, 0,
                        np.where((x - rx) ** 2 + (y - ry) ** 2 < R2, 1, -1)).astype(np.int64)

    def gate_point(self, circle: int, theta: float) -> tuple[float, float]:
        """The point at angle ``theta`` (rad) on turning circle ``circle``, pushed out by
        :data:`reach.certify.defender_kernels.GATE_OFFSET` R_D, as the kernels place a gate pose."""
        cx, cy = self.centre(circle)
        return (cx + self.radius * (1 + GATE_OFFSET) * math.cos(theta),
                cy + self.radius * (1 + GATE_OFFSET) * math.sin(theta))

    def record(self) -> DefenderRecord:
        """The kernels' :class:`DefenderRecord`."""
        s, c = sin_cos(self.heading)
        return DefenderRecord(self.x, self.y, self.heading, self.radius, self.speed,
                              *self.left_centre, *self.right_centre, self.capture_radius,
                              float(s), float(c))
