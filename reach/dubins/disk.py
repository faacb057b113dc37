"""The minimum time for a Dubins vehicle to come within a capture radius eps of a point.

Frame: global; a configuration is (x, y, heading), heading in radians from +x,
counter-clockwise positive; lengths in the paper's units, ``radius`` the turning radius R.

t_eps(P) = min { T : |x(T) - P| <= eps } over Dubins paths: 0 where the start is in the
closed disk, else the length of the shortest path to the disk's boundary. It is computed
exactly (to rounding and the named tolerances) by one compiled kernel,
:func:`reach.dubins.disk_kernel.disk_solve`, whose docstring proves the construction: the
shortest path is a CS path whose straight points at P, a single arc, or a CC path whose
switch lies on the line through its end and P, all in closed form. :func:`solve_to_disk`
is its batch over rows (in threads), :meth:`DiskTimeField.at_point` its one-row case.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins.disk_kernel import disk_length, disk_rows
from reach.dubins.jit import in_threads
from reach.params import check_nonnegative_finite, check_positive_finite

__all__ = ["DiskSolution", "DiskTimeField", "disk_length", "solve_to_disk"]


@dataclass(frozen=True)
class DiskSolution:
    """Shortest paths into eps-disks, batched: lengths, arrival headings, arrival points.

    Attributes
    ----------
    length : ndarray, shape (...)
        Minimum length until the distance to the centre is eps (length units).
    heading : ndarray, shape (...)
        Heading on arrival at the disk, global frame, [-pi, pi).
    hit : ndarray, shape (..., 2)
        Position on arrival, global frame: on the circle |q - P| = eps (or the start).
    """

    length: NDArray[np.float64]
    heading: NDArray[np.float64]
    hit: NDArray[np.float64]


def solve_to_disk(start: ArrayLike, point: ArrayLike, radius: float, eps: float) -> DiskSolution:
    """Shortest Dubins paths into the closed disks of radius ``eps`` about ``point``.

    Parameters
    ----------
    start : array_like, shape (..., 3)
        Start configurations (x, y, heading), global frame.
    point : array_like, shape (..., 2)
        Disk centres, global frame; broadcast against ``start``.
    radius : float
        Minimum turning radius R (length), > 0.
    eps : float
        Capture radius (length), >= 0.

    Returns
    -------
    DiskSolution
        Lengths (0 where the start is in the disk), arrival headings and arrival points.
    """
    R = check_positive_finite("radius", radius)
    e = check_nonnegative_finite("eps", eps)
    s = np.asarray(start, float)
    p = np.asarray(point, float)
    if s.ndim == 0 or s.shape[-1] != 3 or p.ndim == 0 or p.shape[-1] != 2 or not (
            np.all(np.isfinite(s)) and np.all(np.isfinite(p))):
        raise ValueError(f"start must be finite (..., 3), point (..., 2): {s.shape}, {p.shape}")
    shape = np.broadcast_shapes(s.shape[:-1], p.shape[:-1])
    s = np.array(np.broadcast_to(s, shape + (3,)).reshape(-1, 3), order="C")  # C, writable:
    p = np.array(np.broadcast_to(p, shape + (2,)).reshape(-1, 2), order="C")  # one signature
    out = np.empty((4, len(s)))
    in_threads(disk_rows, len(s), s, p, np.full(len(s), R), e, out)
    return DiskSolution(out[0].reshape(shape), out[1].reshape(shape),
                        out[2:].T.reshape(shape + (2,)))


@dataclass(frozen=True)
class DiskTimeField:
    """Time field of capture within ``capture_radius``: start + points -> the minimum times
    to come within eps of each point (heading free) and the arrival headings.

    It has the call shape of :class:`reach.dubins.DubinsTimeField` (``__call__``,
    ``at_point``); at eps = 0 it is the free-heading time (the game uses
    :class:`~reach.dubins.DubinsTimeField` itself there). A pose has no capture-disk time:
    :meth:`to_pose` raises.

    Parameters
    ----------
    speed : float
        Constant forward speed (length / time), > 0.
    turn_rate : float
        Turn-rate bound (rad / time), > 0.
    capture_radius : float
        eps (length), >= 0.
    """

    speed: float
    turn_rate: float
    capture_radius: float

    def __post_init__(self) -> None:
        object.__setattr__(self, "speed", check_positive_finite("speed", self.speed))
        object.__setattr__(self, "turn_rate", check_positive_finite("turn_rate", self.turn_rate))
        eps = check_nonnegative_finite("capture_radius", self.capture_radius)
        object.__setattr__(self, "capture_radius", eps)

    @property
    def radius(self) -> float:
        """Minimum turning radius speed / turn_rate (length)."""
        return self.speed / self.turn_rate

    def solve(self, start: ArrayLike, points: ArrayLike) -> DiskSolution:
        """The shortest paths into the disks (lengths, headings, arrival points)."""
        return solve_to_disk(start, points, self.radius, self.capture_radius)

    def __call__(
        self, start: ArrayLike, points: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Minimum times to within eps of ``points`` (..., 2) and arrival headings, global."""
        sol = self.solve(start, points)
        return sol.length / self.speed, sol.heading

    def at_point(
        self, start: tuple[float, float, float], x: float, y: float
    ) -> tuple[float, float]:
        """(time, arrival heading) to within eps of the one point (x, y) (compiled)."""
        L, h = disk_length(float(start[0]), float(start[1]), float(start[2]), self.radius,
                           self.capture_radius, float(x), float(y))
        return L / self.speed, h

    def arrival_states(self, start: ArrayLike, points: ArrayLike) -> NDArray[np.float64]:
        """(x, y, heading) where the shortest path from ``start`` enters the eps-disk about
        each of ``points`` (..., 2) (``DiskSolution.hit``, heading): (..., 3)."""
        sol = self.solve(start, np.asarray(points, float))
        return np.concatenate([sol.hit, sol.heading[..., None]], axis=-1)

    def to_pose(self, start: ArrayLike, goals: ArrayLike) -> NDArray[np.float64]:
        """Not defined for a capture disk: raises ``TypeError``."""
        raise TypeError("a capture-disk time field has no time to a pose")
