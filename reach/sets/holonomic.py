"""Holonomic baselines: the reachable disk of a heading-free agent and the Apollonius disk.

The sets the paper's Dubins agents are compared with: an agent that can move in any
direction at speed v reaches the disk of radius v T in time T, and an intruder of speed nu
against a unit-speed defender is first at the points of its Apollonius disk. Global frame;
lengths in the units of ``speed * T``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["ApolloniusCircle", "Disk", "apollonius_circle", "holonomic_disk"]

TWO_PI = 2.0 * math.pi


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

    def __repr__(self) -> str:
        r = np.asarray(self.radius, float)
        name = type(self).__name__
        if r.ndim == 0:
            x, y = (float(v) for v in np.asarray(self.center, float))
            return f"{name}(center=({x:.6g}, {y:.6g}), radius={float(r):.6g})"
        return (f"{name}({r.size} disks, shape {r.shape}, radius in [{r.min():.6g}, "
                f"{r.max():.6g}])" if r.size else f"{name}(no disks, shape {r.shape})")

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


@dataclass(frozen=True, repr=False)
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

    See Also
    --------
    reach.sets.reachable_boundary : The Dubins reachable set.
    reach.sets.apollonius_circle : The holonomic dominance region.

    Examples
    --------
    >>> from reach.sets import holonomic_disk
    >>> holonomic_disk((0.0, 0.0), 5.0, 0.9)
    Disk(center=(0, 0), radius=4.5)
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

    See Also
    --------
    reach.sets.dominance_region : The Dubins dominance region C.
    reach.sets.holonomic_disk : The holonomic reachable set.

    Examples
    --------
    >>> from reach.sets import apollonius_circle
    >>> c = apollonius_circle((3.0, 0.0), (0.0, 0.0), 0.8)
    >>> [round(float(v), 4) for v in c.center], round(float(c.radius), 4)
    ([8.3333, 0.0], 6.6667)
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
