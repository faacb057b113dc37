"""Engagement radii at which a set, moved along the head-on axis, misses the target disk.

Frame: the head-on local frame at r = 0 (:mod:`reach.game.setting`). A set S(r) =
S_0 + (r, 0) (the dominance region C, or the guaranteed region G) meets the target disk of
radius r_T about the origin iff the disk about (-r, 0) meets S_0: iff it meets a boundary point
of S_0, or its centre lies in S_0. A boundary vertex y blocks r in [-y1 - w, -y1 + w] with w =
sqrt(r_T^2 - y2^2); the first radius left free is the set's engagement radius, refined on the
boundary by maximizing :func:`disk_reach` (:func:`first_free_radius`, the one routine of the
pointwise and the guaranteed readings of r_D*)."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from reach.sets.dominance import MAX_GRID_POINTS, ResolutionError, refine_along_boundary

__all__ = ["FirstFreeRadius", "disk_reach", "first_free_radius", "free_radii",
           "interval_complement", "touching_candidates", "true_runs"]


def true_runs(mask: NDArray[np.bool_]) -> list[NDArray[np.intp]]:
    """Index arrays of the maximal runs of True in ``mask`` (not cyclic).

    Parameters
    ----------
    mask : ndarray of bool, shape (n,)

    Returns
    -------
    list of ndarray of int
        One array of consecutive indices per run, in increasing order; empty when none.

    See Also
    --------
    reach.sets.interval_complement : The gaps between intervals.

    Examples
    --------
    >>> import numpy as np
    >>> from reach.sets import true_runs
    >>> [r.tolist() for r in true_runs(np.array([True, True, False, True]))]
    [[0, 1], [3]]
    """
    idx = np.flatnonzero(mask)
    if idx.size == 0:
        return []
    cuts = np.flatnonzero(np.diff(idx) > 1) + 1
    return np.split(idx, cuts)


def interval_complement(intervals, lo: float, hi: float) -> list[tuple[float, float]]:
    """[lo, hi] minus the union of closed ``intervals``, as sorted (a, b) pairs.

    Parameters
    ----------
    intervals : iterable of (float, float)
        Closed intervals (a, b), a <= b, in any order; may overlap or leave [lo, hi].
    lo, hi : float
        The range to complement.

    Returns
    -------
    list of (float, float)
        The sorted, disjoint pieces of the complement with b > a.

    See Also
    --------
    reach.sets.true_runs : Runs of True in a mask.

    Examples
    --------
    >>> from reach.sets import interval_complement
    >>> interval_complement([(1.0, 2.0), (3.0, 4.0)], 0.0, 5.0)
    [(0.0, 1.0), (2.0, 3.0), (4.0, 5.0)]
    """
    out = []
    cur = lo
    for a, b in sorted(intervals):
        if a > cur:
            out.append((cur, min(a, hi)))
        cur = max(cur, b)
        if cur >= hi:
            break
    if cur < hi:
        out.append((cur, hi))
    return [(a, b) for a, b in out if b > a]


def disk_reach(y: NDArray[np.float64], r_T: float) -> NDArray[np.float64]:
    """-y1 + sqrt(r_T^2 - y2^2): the largest r at which the target disk still touches the
    point y of S_0 (length; meaningful where |y2| <= r_T).

    Parameters
    ----------
    y : ndarray, shape (..., 2)
        Points of S_0 (head-on local frame at r = 0; lengths).
    r_T : float
        Target radius (length).

    Returns
    -------
    ndarray, shape (...)
        The largest touching radius r per point (length).
    """
    return -y[..., 0] + np.sqrt(np.maximum(r_T**2 - y[..., 1] ** 2, 0.0))


def free_radii(
    vertex_loops: Iterable[NDArray[np.float64]],
    r_T: float,
    spacing: float,
    contains: Callable[[NDArray[np.float64]], NDArray[np.bool_]],
    r_max: float,
) -> list[tuple[float, float]]:
    """The radii in [0, r_max] at which S(r) misses the target disk, as sorted intervals.

    Parameters
    ----------
    vertex_loops : iterable of (n, 2) arrays
        Boundary vertices of S_0 (local frame at r = 0), loop by loop.
    r_T : float
        Target radius (length).
    spacing : float
        Grid spacing of the boundary (length): the centre test is sampled at this step and
        each centre-in run is widened by it.
    contains : callable
        Membership of S_0 for (m, 2) points.
    r_max : float
        Largest engagement radius (length).

    Returns
    -------
    list of (float, float)
        Sorted, disjoint intervals of engagement radius (length) in [0, r_max].

    Raises
    ------
    ResolutionError
        When sampling [0, r_max] at ``spacing`` would take more than
        :data:`~reach.sets.dominance.MAX_GRID_POINTS` samples (a region tiny against the
        arena, e.g. nu -> 0, or an arena huge against the turning radii), before any
        allocation.
    """
    samples = r_max / spacing if spacing > 0 else math.inf
    if not samples <= MAX_GRID_POINTS:
        raise ResolutionError(
            f"engagement radii: sampling [0, {r_max:.3g}] at the boundary spacing "
            f"{spacing:.3g} of C needs {samples:.3g} samples, more than {MAX_GRID_POINTS}; "
            "these parameters are outside what the grid method resolves (C is tiny "
            "against the arena, or the arena huge against the turning radii)")
    blocked = []
    for y in vertex_loops:
        near = np.abs(y[:, 1]) <= r_T
        if not near.any():
            continue
        # consecutive runs of blocking vertices give one interval each (a continuous curve
        # piece blocks an interval of r)
        w = np.sqrt(np.maximum(r_T**2 - y[:, 1] ** 2, 0.0))
        lo, hi = -y[:, 0] - w, -y[:, 0] + w
        for run in true_runs(near):
            blocked.append((float(lo[run].min()), float(hi[run].max())))
    h = spacing
    rs = np.arange(0.0, r_max + h, h)
    centre_in = contains(np.stack([-rs, np.zeros_like(rs)], axis=-1))
    for run in true_runs(centre_in):
        blocked.append((float(rs[run].min()) - h, float(rs[run].max()) + h))
    return interval_complement(blocked, 0.0, r_max)


def touching_candidates(
    y: NDArray[np.float64], r_T: float, r0: float, spacing: float, count: int
) -> NDArray[np.intp]:
    """Indices of the (at most ``count``) vertices of one loop whose :func:`disk_reach` is
    within two grid spacings of the first free radius ``r0``, best first: the starts of the
    refinement of r_D* along the boundary.

    Parameters
    ----------
    y : ndarray, shape (n, 2)
        Boundary vertices of one loop of S_0 (head-on local frame at r = 0; lengths).
    r_T : float
        Target radius (length).
    r0 : float
        The first free radius (length), from :func:`free_radii`.
    spacing : float
        Grid spacing of the boundary (length).
    count : int
        The largest number of indices returned.

    Returns
    -------
    ndarray of int
        Vertex indices, largest :func:`disk_reach` first.
    """
    ok = np.abs(y[:, 1]) <= r_T
    if not ok.any():
        return np.empty(0, np.intp)
    u = np.where(ok, disk_reach(y, r_T), -np.inf)
    cand = np.flatnonzero(np.abs(u - r0) <= 2 * spacing + 1e-12)
    return cand[np.argsort(-u[cand])][:count]


@dataclass(frozen=True)
class FirstFreeRadius:
    """The radii at which S(r) misses the target disk, and the first one refined.

    Attributes
    ----------
    free : tuple of (float, float)
        :func:`free_radii`'s intervals (to the vertices' accuracy); empty when none.
    point : ndarray, shape (2,), or None
        The point of S_0 on the boundary where the disk last touches at the first free
        radius r0 > 0 (local frame at r = 0); None when nothing is free, r0 = 0, or no
        vertex near r0 lies within r_T of the axis (then the caller brackets otherwise).
    radius : float or None
        The refined first free radius, :func:`disk_reach` at ``point`` (length).
    """

    free: tuple[tuple[float, float], ...]
    point: NDArray[np.float64] | None = None
    radius: float | None = None


def first_free_radius(
    vertex_loops: Sequence[NDArray[np.float64]],
    r_T: float,
    spacing: float,
    contains: Callable[[NDArray[np.float64]], NDArray[np.bool_]],
    margin_at: Callable[[NDArray[np.float64]], float],
    r_max: float,
    starts: int,
    tol: float,
) -> FirstFreeRadius:
    """The free radii of S(r) (:func:`free_radii`) and the first one, r0, refined on the
    boundary of S_0: the largest :func:`disk_reach` along the boundary from the ``starts``
    best :func:`touching_candidates` of each loop (``refine_along_boundary`` of
    :mod:`reach.sets.dominance` on ``margin_at``).

    Parameters
    ----------
    vertex_loops : sequence of ndarray, shape (n, 2)
        Boundary vertices of S_0's loops (head-on local frame at r = 0; lengths).
    r_T : float
        Target radius (length).
    spacing : float
        Grid spacing of the boundary (length).
    contains : callable
        Membership of S_0, batched (points (..., 2) -> bool).
    margin_at : callable
        A scalar function of one point, >= 0 exactly on S_0 (its edge is the boundary).
    r_max : float
        Largest engagement radius (length).
    starts : int
        Refinement starts per loop.
    tol : float
        Tolerance of the refinement along the boundary (length).

    Returns
    -------
    FirstFreeRadius
        The intervals, and the refined first radius with its touching point.
    """
    free = tuple(free_radii(vertex_loops, r_T, spacing, contains, r_max))
    if not free or free[0][0] == 0.0:
        return FirstFreeRadius(free)
    r0 = free[0][0]

    def neg_upper(p):
        return -(-p[0] + math.sqrt(max(r_T**2 - p[1] ** 2, 0.0)))

    best = None
    for y in vertex_loops:
        for k in touching_candidates(y, r_T, r0, spacing, starts):
            p, v = refine_along_boundary(margin_at, y, int(k), neg_upper, spacing, tol)
            if best is None or v < best[1]:
                best = (p, v)
    if best is None:
        return FirstFreeRadius(free)
    return FirstFreeRadius(free, np.asarray(best[0], float), -best[1])

