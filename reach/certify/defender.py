"""The defender as the certificate kernels see it: configuration, turning circles, speed.

Frame: that of the region (e.g. the head-on local frame); lengths, times, radians. The
kernels of :mod:`reach.certify.lattice` and :mod:`reach.certify.breach` take the defender
as one packed float array; :meth:`DefenderModel.packed` is the only plain-Python code that
knows its layout, and everything outside the kernels reads the named fields instead.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.certify.lattice import GATE_OFFSET
from reach.dubins import DubinsTimeField

__all__ = ["DefenderModel"]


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
    def from_field(cls, xi_D: ArrayLike, field_D: DubinsTimeField) -> DefenderModel:
        """The defender at ``xi_D`` (x, y, heading) with the radius, speed and capture radius
        (0 when it has none: point capture) of ``field_D``."""
        x, y, p = (float(v) for v in xi_D)
        return cls(x=x, y=y, heading=p, radius=float(field_D.radius), speed=float(field_D.speed),
                   capture_radius=float(getattr(field_D, "capture_radius", 0.0)))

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
        :data:`reach.certify.lattice.GATE_OFFSET` R_D, as the kernels place a gate pose."""
        cx, cy = self.centre(circle)
        return (cx + self.radius * (1 + GATE_OFFSET) * math.cos(theta),
                cy + self.radius * (1 + GATE_OFFSET) * math.sin(theta))

    def packed(self) -> NDArray[np.float64]:
        """The kernels' array ``dfd`` = [x, y, heading, R_D, v_D, c_Lx, c_Ly, c_Rx, c_Ry,
        cos heading, sin heading, eps]."""
        s, c = math.sin(self.heading), math.cos(self.heading)
        return np.array([self.x, self.y, self.heading, self.radius, self.speed,
                         *self.left_centre, *self.right_centre, c, s, self.capture_radius])
