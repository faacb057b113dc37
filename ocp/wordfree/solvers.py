"""The word-free solvers: minimum time to a point, a pose or a capture disk, and the bound.

Each public solver validates its input and runs the multi-start of
:mod:`ocp.wordfree.search` on the NLP of :mod:`ocp.wordfree.nlp`, from the generic starts of
:mod:`ocp.wordfree.starts`. Frames and units: global frame, the caller's units (lengths;
time = length / speed; rad, headings from +x counter-clockwise).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from .result import WordFreeResult
from .search import AGREE_RTOL, multi_start

__all__ = [
    "DEFAULT_N",
    "DISCRETISATION_BOUND",
    "discretisation_bound",
    "solve_disk_wordfree",
    "solve_point_wordfree",
    "solve_pose_wordfree",
]

DEFAULT_N = 80
"""Mesh intervals of the result. It is the smallest N of the convergence study (30, 50, 80,
100, 120, 200) with no gap below -1e-7, no failure, at least 99 % of the gaps within 1e-3
and a median gap <= 1e-4 on every case set. The time per case hardly depends on N, because
the coarse search dominates it."""

DISCRETISATION_BOUND = 8.0 / DEFAULT_N**2
"""Relative gap (t_wordfree - t_min) / t_min relied on at :data:`DEFAULT_N`, 1.25e-3
(:func:`discretisation_bound`). The largest gap observed at N = 80 in 620 seeded cases was
9.0e-4, and the smallest was +1.8e-10."""


_GAP_C = 8.0
"""The constant of :func:`discretisation_bound`: the largest gap * N^2 observed in the
convergence study was 6.2 (N = 50), so this keeps a margin of 1.3."""


def discretisation_bound(n_intervals: int) -> float:
    """Relative gap (t_wordfree - t_min) / t_min relied on for a mesh of ``n_intervals``.

    The bound is ``8 / N^2``. It is empirical. The convergence study ran 108 (N = 100) to
    620 (N = 80) seeded cases per N: points far, near, inside a turning circle and behind,
    and poses near and far. The largest gap times N^2 was 4.4 (N = 30), 6.2 (50), 5.7 (80),
    4.0 (100), 6.1 (120) and 4.6 (200), and no gap was negative.

    It rests on this: a piecewise-constant curvature on a uniform mesh represents every
    optimal path except at its switches. A switch that falls inside an interval of length
    h = L / N costs O(h^2) relative, and the optimal paths have at most two switches. The
    gap is largest for the switches that reverse the curvature (CC to a point inside or
    near a turning circle, CCC to a near pose). It is much smaller for C to S; far points
    decay about as N^-3.

    Parameters
    ----------
    n_intervals : int
        Mesh intervals N (>= 1).

    Returns
    -------
    float
        The bound (dimensionless). The word-free time can also undercut the true minimum,
        by IPOPT's tolerance only (observed below 1e-9 relative; tested against 1e-7).
    """
    return _GAP_C / float(n_intervals) ** 2


def solve_point_wordfree(
    start: ArrayLike,
    point: ArrayLike,
    radius: float,
    speed: float = 1.0,
    *,
    n_intervals: int = DEFAULT_N,
    seed: int = 0,
    n_random: int = 4,
    n_curves: int = 2,
    n_extra: int = 4,
    coarse_intervals: int | None = None,
    n_refine: int = 2,
    agree_rtol: float = AGREE_RTOL,
    t_max: float | None = None,
    max_iter: int = 200,
) -> WordFreeResult:
    """Minimum time from ``start`` to ``point`` with the final heading free, without
    Dubins words.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame; heading in rad from +x,
        counter-clockwise.
    point : array_like, shape (2,)
        Target point (x, y), global frame.
    radius : float
        Minimum turning radius R (length), > 0.
    speed : float, optional
        Forward speed v (length / time), > 0; default 1 (times are lengths).
    n_intervals : int, optional
        Mesh intervals N of the path (default :data:`DEFAULT_N`); the gap to the true
        minimum is bounded by :func:`discretisation_bound` ``(N)``.
    seed : int, optional
        Seed of the random starts (``numpy.random.default_rng``).
    n_random, n_curves : int, optional
        Random curvature profiles and random Hermite curves among the starts (besides the
        straight line, the straight line with a feasibility phase, and the left and right
        loops).
    n_extra : int, optional
        Extra random starts when the best two coarse times differ by more than
        ``agree_rtol`` (relative).
    coarse_intervals : int, optional
        Intervals of the search mesh (default: a divisor of N near 20; N itself disables
        the coarse stage).
    n_refine : int, optional
        Distinct coarse minima (within 3 % of the best) refined on the N-interval mesh.
    agree_rtol : float, optional
        Agreement tolerance of the extra-start rule.
    t_max : float, optional
        Upper bound on the time (time units); default: a bound above every shortest path.
        A bound below the minimum yields ``success`` False.
    max_iter : int, optional
        IPOPT iteration limit per solve.

    Returns
    -------
    WordFreeResult
        The shortest converged path: an exactly feasible path of N arcs and straights.
        Its time is at least the true minimum (to IPOPT's tolerance) and at most
        ``1 + discretisation_bound(N)`` times it. ``success`` False (time NaN) if no start
        converged.

    Raises
    ------
    ValueError
        For bad shapes, non-finite inputs, or a non-positive radius, speed or N.
    """
    return multi_start("point", start, point, radius, speed, n_intervals=n_intervals, seed=seed,
                       n_random=n_random, n_curves=n_curves, n_extra=n_extra,
                       coarse_intervals=coarse_intervals, n_refine=n_refine,
                       agree_rtol=agree_rtol, t_max=t_max, max_iter=max_iter)


def solve_pose_wordfree(
    start: ArrayLike,
    goal: ArrayLike,
    radius: float,
    speed: float = 1.0,
    *,
    n_intervals: int = DEFAULT_N,
    seed: int = 0,
    n_random: int = 4,
    n_curves: int = 2,
    n_extra: int = 4,
    coarse_intervals: int | None = None,
    n_refine: int = 2,
    agree_rtol: float = AGREE_RTOL,
    t_max: float | None = None,
    max_iter: int = 200,
    heading_form: str = "half",
) -> WordFreeResult:
    """Minimum time from ``start`` to the pose ``goal`` (final heading met modulo 2 pi),
    without Dubins words.

    Parameters
    ----------
    goal : array_like, shape (3,)
        Target pose (x, y, heading), global frame.
    start, radius, speed, n_intervals, seed, n_random, n_curves, n_extra
        As :func:`solve_point_wordfree`.
    coarse_intervals, n_refine, agree_rtol, t_max, max_iter
        As :func:`solve_point_wordfree`.
    heading_form : {"half", "sincos"}, optional
        Terminal heading constraint (:data:`~ocp.wordfree.HEADING_FORMS`).

    Returns
    -------
    WordFreeResult
        As :func:`solve_point_wordfree`.

    Raises
    ------
    ValueError
        As :func:`solve_point_wordfree`, and for an unknown ``heading_form``.
    """
    return multi_start("pose", start, goal, radius, speed, n_intervals=n_intervals, seed=seed,
                       n_random=n_random, n_curves=n_curves, n_extra=n_extra,
                       coarse_intervals=coarse_intervals, n_refine=n_refine,
                       agree_rtol=agree_rtol, t_max=t_max, max_iter=max_iter,
                       heading_form=heading_form)


def solve_disk_wordfree(
    start: ArrayLike,
    point: ArrayLike,
    eps: float,
    radius: float,
    speed: float = 1.0,
    *,
    n_intervals: int = DEFAULT_N,
    seed: int = 0,
    n_random: int = 4,
    n_curves: int = 2,
    n_extra: int = 4,
    n_aims: int = 4,
    n_refine: int = 2,
    max_iter: int = 200,
) -> WordFreeResult:
    """Minimum time from ``start`` until the vehicle is within ``eps`` of ``point`` (final
    heading free), without Dubins words: the terminal constraint |x(T) - P|^2 <= eps^2.

    The target is every point of the disk, so the generic starts aim at it all: the
    straight line and the two loops at the centre and at ``n_aims`` points of the rim, and
    the random curves and profiles at random points of the rim
    (:mod:`ocp.wordfree.starts` says why the centre alone is not enough).

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    point : array_like, shape (2,)
        Disk centre P (x, y), global frame.
    eps : float
        Capture radius (length), > 0 (use :func:`solve_point_wordfree` for 0).
    radius, speed, n_intervals, seed, n_random, n_curves, n_extra, n_refine, max_iter
        As :func:`solve_point_wordfree`.
    n_aims : int, optional
        Points of the rim (evenly spaced from the one nearest the start) at which a straight
        line and a left and a right loop also aim, >= 0.

    Returns
    -------
    WordFreeResult
        ``kind`` "disk", ``target`` (x, y, eps); the time is at least the true minimum (to
        IPOPT's tolerance) and, in the validation runs, within the discretisation bound
        above it.

    Raises
    ------
    ValueError
        As :func:`solve_point_wordfree`, for eps not > 0 and finite, and for ``n_aims``
        not an integer >= 0.
    """
    eps = float(eps)
    if not (math.isfinite(eps) and eps > 0):
        raise ValueError(f"eps must be > 0 and finite, got {eps}")
    if not (isinstance(n_aims, int | np.integer) and n_aims >= 0):
        raise ValueError(f"n_aims must be an integer >= 0, got {n_aims!r}")
    p = np.asarray(point, float)
    if p.shape != (2,):
        raise ValueError(f"point must have shape (2,), got {p.shape}")
    return multi_start("disk", start, np.r_[p, eps], radius, speed, n_intervals=n_intervals,
                       seed=seed, n_random=n_random, n_curves=n_curves, n_extra=n_extra,
                       coarse_intervals=None, n_refine=n_refine, agree_rtol=AGREE_RTOL,
                       t_max=None, max_iter=max_iter, n_aims=int(n_aims))
