"""Angles wrapped to one turn (rad), in the lowest layer that needs them.

- :func:`wrap_angles`: arrays to [-pi, pi) (the convention of :mod:`reach.dubins`), the
  numpy companion of the compiled scalar :func:`reach.dubins.kernels.wrap_pi`: the eps-disk
  times, the game's arrival angles and headings, the OCP's reported headings;
- :func:`wrap_to_pi`: one angle to [-pi, pi], exactly (IEEE remainder: no rounding, and pi
  stays pi): headings of configurations and differences of angles (a turn, a heading error).

(:mod:`ocp.wordfree` keeps its own, on purpose: the word-free solver, the closed forms'
independent check, loads nothing of :mod:`reach.dubins`.)
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["wrap_angles", "wrap_to_pi"]

TWO_PI = 2.0 * math.pi


def wrap_angles(a: ArrayLike) -> NDArray[np.float64]:
    """``a`` (rad, any shape) reduced to [-pi, pi) elementwise (a numpy scalar for a
    scalar).

    Parameters
    ----------
    a : array_like
        Angles (rad), any shape.

    Returns
    -------
    ndarray
        The angles wrapped to [-pi, pi) (rad), same shape as ``a``.

    Examples
    --------
    >>> import math
    >>> import numpy as np
    >>> from reach.dubins import wrap_angles
    >>> round(float(wrap_angles(4.0)), 4)
    -2.2832
    >>> wrap_angles(np.array([math.pi, -math.pi, 7.0])).round(4).tolist()
    [-3.1416, -3.1416, 0.7168]
    """
    return np.mod(a + math.pi, TWO_PI) - math.pi


def wrap_to_pi(angle: float) -> float:
    """An angle reduced to [-pi, pi], exactly (``math.remainder``; pi and -pi both stay).

    Parameters
    ----------
    angle : float
        The angle (rad).

    Returns
    -------
    float
        The same direction in [-pi, pi] (rad), the angle less the nearest multiple of
        2 pi.

    Examples
    --------
    >>> from reach.dubins import wrap_to_pi
    >>> round(wrap_to_pi(4.0), 4), wrap_to_pi(-3.0)
    (-2.2832, -3.0)
    """
    return math.remainder(angle, TWO_PI)
