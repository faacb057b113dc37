"""The benchmark's random inputs: pose pairs and point targets in two distributions.

Frame: global; lengths in turning radii of the benchmark vehicle times ``RADIUS``; headings
in radians, uniform in [-pi, pi). Seeded: the same seed gives the same arrays.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

__all__ = ["CASES", "FAR_SIDE", "NEAR_SIDE", "RADIUS", "START_SIDE", "point_targets",
           "pose_pairs"]

RADIUS = 1.0
"""Turning radius of the benchmark vehicle (length); the distributions scale with it."""
NEAR_SIDE = 10.0
"""Side of the box (in turning radii) around the start in which near goals lie."""
FAR_SIDE = 100.0
"""Side of the box (in turning radii) around the start in which far goals lie."""
START_SIDE = 20.0
"""Side of the box (in turning radii), centred on the origin, in which starts lie."""
CASES = ("near", "far")
"""The two distributions: goals near the start and far from it."""


def _starts(rng: np.random.Generator, n: int, radius: float) -> NDArray[np.float64]:
    xy = rng.uniform(-0.5 * START_SIDE * radius, 0.5 * START_SIDE * radius, (n, 2))
    return np.column_stack([xy, rng.uniform(-math.pi, math.pi, n)])


def pose_pairs(
    n: int, side: float, radius: float = RADIUS, seed: int | np.random.Generator = 0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Random start and goal poses, global frame.

    Starts: position uniform in the square of side ``START_SIDE * radius`` centred on the
    origin, heading uniform in [-pi, pi). Goals: position = start position + an offset
    uniform in the square of side ``side * radius`` centred on it (axis-aligned), heading
    uniform in [-pi, pi), independent of the start.

    Parameters
    ----------
    n : int
        Number of pairs.
    side : float
        Side of the goal box, in turning radii (``NEAR_SIDE`` or ``FAR_SIDE``).
    radius : float
        Turning radius (length).
    seed : int or numpy.random.Generator
        Seed or generator.

    Returns
    -------
    start, goal : ndarray, shape (n, 3)
        (x, y, heading).
    """
    rng = np.random.default_rng(seed)
    start = _starts(rng, n, radius)
    off = rng.uniform(-0.5 * side * radius, 0.5 * side * radius, (n, 2))
    goal = np.column_stack([start[:, :2] + off, rng.uniform(-math.pi, math.pi, n)])
    return start, goal


def point_targets(
    n: int, side: float, radius: float = RADIUS, seed: int | np.random.Generator = 0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Random starts (as in :func:`pose_pairs`) and points in a box of ``side`` radii around them.

    Parameters
    ----------
    n : int
        Number of start-point pairs.
    side : float
        Side of the point box (axis-aligned, centred on the start), in turning radii
        (``NEAR_SIDE`` or ``FAR_SIDE``).
    radius : float
        Turning radius (length).
    seed : int or numpy.random.Generator
        Seed or generator.

    Returns
    -------
    start : ndarray, shape (n, 3)
        (x, y, heading), global frame.
    point : ndarray, shape (n, 2)
        (x, y), global frame.
    """
    rng = np.random.default_rng(seed)
    start = _starts(rng, n, radius)
    point = start[:, :2] + rng.uniform(-0.5 * side * radius, 0.5 * side * radius, (n, 2))
    return start, point
