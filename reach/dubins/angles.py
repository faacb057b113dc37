"""Angles of arrays wrapped to [-pi, pi): the numpy companion of the compiled scalar
:func:`reach.dubins.kernels.wrap_pi`, for the eps-disk times, the game's arrival angles and
headings, the OCP's reported headings (rad)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["wrap_angles"]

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
