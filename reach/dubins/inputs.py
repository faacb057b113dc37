"""Checked inputs of the closed-form Dubins functions of :mod:`reach.dubins.shortest`.

Frame: global; a configuration is ``(x, y, heading)`` (heading in radians from +x), a point
``(x, y)``; ``radius`` is the minimum turning radius (length). The batched form broadcasts
and flattens its arguments into the kernels' one signature; the single form returns plain
floats. Each raises ``ValueError`` naming the argument and the violated condition.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.dubins import batches as B

__all__ = [
    "MAX_RADII", "broadcast_inputs", "check_scale", "config_array", "one_case", "one_config",
    "one_radius", "radius_array",
]


def radius_array(radius: ArrayLike) -> NDArray[np.float64]:
    """Turning radii as an array, each finite and > 0.

    Parameters
    ----------
    radius : array_like
        Minimum turning radii (length).

    Returns
    -------
    ndarray
        ``radius`` as floats; ``ValueError`` naming ``radius`` when one is not finite or
        not > 0.
    """
    r = np.asarray(radius, dtype=float)
    if not np.all(np.isfinite(r)):
        raise ValueError(f"radius must be finite, got {radius!r}")
    if not np.all(r > 0):
        raise ValueError(f"radius must be > 0, got {radius!r}")
    return r


def config_array(name: str, a: ArrayLike, width: int) -> NDArray[np.float64]:
    """Configurations (width 3) or points (width 2) as an array of shape (..., width).

    Parameters
    ----------
    name : str
        The argument's name, for the error message.
    a : array_like, shape (..., width)
        (x, y, heading) or (x, y), global frame.
    width : int
        3 or 2.

    Returns
    -------
    ndarray, shape (..., width)
        ``a`` as finite floats, or ``ValueError`` naming ``name``.
    """
    arr = np.asarray(a, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError(f"{name} must have shape (..., {width}), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite")
    return arr


def broadcast_inputs(
    start: ArrayLike, target: ArrayLike, radius: ArrayLike, width: int
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], tuple[int, ...]]:
    """The batched functions' arguments broadcast and flattened to the kernels' signature.

    Parameters
    ----------
    start : array_like, shape (..., 3)
        Start configurations (x, y, heading), global frame.
    target : array_like, shape (..., width)
        Goal poses (width 3) or points (width 2), global frame.
    radius : array_like
        Minimum turning radii (length), > 0.
    width : int
        3 (to a pose) or 2 (to a point).

    Returns
    -------
    start, target, radius : ndarray
        Shapes (n, 3), (n, width), (n,): broadcast, C-ordered and read-only.
    shape : tuple of int
        The broadcast shape of the leading axes (n its product).
    """
    start = config_array("start", start, 3)
    target = config_array("goal" if width == 3 else "point", target, width)
    r = radius_array(radius)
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


MAX_RADII = 1e150  #: Farthest goal, in turning radii, the closed forms represent.


def one_config(name: str, a: ArrayLike, width: int) -> tuple[float, ...]:
    """One configuration or point as floats (the path functions take one).

    Tuples and lists of numbers skip numpy (the simulator's per-game calls).

    Parameters
    ----------
    name : str
        The argument's name, for the error message.
    a : array_like, shape (width,)
        (x, y, heading) or (x, y), global frame.
    width : int
        3 or 2.

    Returns
    -------
    tuple of float
        ``a``; ``ValueError`` naming ``name`` for another shape or a value not finite.
    """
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


def one_radius(radius: float) -> float:
    """One turning radius as a float.

    Parameters
    ----------
    radius : float
        Minimum turning radius (length), finite and > 0; a scalar.

    Returns
    -------
    float
        ``radius``; ``ValueError`` naming ``radius`` otherwise.
    """
    if isinstance(radius, float | int) and not isinstance(radius, bool):
        if math.isfinite(radius) and radius > 0:
            return float(radius)
    r = np.asarray(radius, dtype=float)
    if r.shape != ():
        raise ValueError(f"radius must be a scalar for a single path, got shape {r.shape}")
    return float(radius_array(r))


def check_scale(start: tuple, target: tuple, radius: float) -> None:
    """Refuse a target too many turning radii away (squares of it overflow in the kernels).

    Parameters
    ----------
    start, target : tuple of float
        Their positions (x, y) come first, global frame.
    radius : float
        Turning radius (length).

    Raises
    ------
    ValueError
        When the target is :data:`MAX_RADII` turning radii or more from the start.
    """
    ratio = math.hypot(target[0] - start[0], target[1] - start[1]) / radius
    if not ratio < MAX_RADII:  # also inf
        raise ValueError(
            f"the goal is {ratio:.3g} turning radii from the start (radius {radius:.3g}); "
            f"the closed forms represent at most {MAX_RADII:.0e}: rescale the problem"
        )


def one_case(start: ArrayLike, target: ArrayLike, radius: float, width: int
             ) -> tuple[tuple[float, ...], tuple[float, ...], float]:
    """One path's inputs as floats, checked.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    target : array_like, shape (width,)
        A goal pose (x, y, heading) for ``width`` 3, a point (x, y) for 2.
    radius : float
        Turning radius (length), > 0.
    width : int
        3 or 2, as ``target``.

    Returns
    -------
    tuple
        ``(start, target, radius)`` as tuples of floats and a float.

    Raises
    ------
    ValueError
        Naming the bad input, also for a target :data:`MAX_RADII` turning radii or more
        away.
    """
    start = one_config("start", start, 3)
    target = one_config("goal" if width == 3 else "point", target, width)
    radius = one_radius(radius)
    check_scale(start, target, radius)
    return start, target, radius
