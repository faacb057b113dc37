"""The benchmark's peers: OMPL's Dubins distance per pair, and the reachable-set boundary.

Frame: global; lengths in the unit of the turning radius. Both are optional: OMPL when it
is installed, the boundary when ``reach.sets.reachable.reachable_boundary`` exists with the
expected signature; otherwise the benchmark reports them as not available.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from experiments.studies.bench_timing import Timing, time_interleaved

__all__ = ["BOUNDARY_CASE", "boundary_timing", "ompl_jobs"]

BOUNDARY_CASE = {"start": (0.0, 0.0, 0.0), "T": 5.0, "speed": 1.0, "turn_rate": 1.0}
"""The reachable set that is timed: unit speed and turn rate, horizon T = 5."""


def ompl_jobs(
    start: NDArray[np.float64], goal: NDArray[np.float64], radius: float
) -> tuple[Callable[[], object], Callable[[], object], list[list[float]]]:
    """OMPL per pair: (a) distance on prepared states, (b) set coordinates + distance.

    Parameters
    ----------
    start, goal : ndarray, shape (n, 3)
        The pose pairs (x, y, heading), global frame.
    radius : float
        Turning radius (length).

    Returns
    -------
    prepared, set_and_distance : callable
        (a) and (b), each over every pair.
    result : list
        Holds (a)'s lengths after it has run.
    """
    from ompl import base as ob  # optional peer, imported only to be timed

    sp = ob.DubinsStateSpace(float(radius), False)
    dist = sp.distance
    rows = np.column_stack([start, goal]).tolist()  # Python floats, converted untimed
    pairs = []
    for x0, y0, h0, x1, y1, h1 in rows:
        a, b = sp.allocState(), sp.allocState()  # owned by the binding: never freed here
        a.setXY(x0, y0)
        a.setYaw(h0)
        b.setXY(x1, y1)
        b.setYaw(h1)
        pairs.append((a, b))
    a, b = sp.allocState(), sp.allocState()
    result: list[list[float]] = []

    def prepared() -> None:
        result[:] = [[dist(a_, b_) for a_, b_ in pairs]]

    def set_and_distance() -> None:
        out = []
        append = out.append
        set_a_xy, set_a_yaw, set_b_xy, set_b_yaw = a.setXY, a.setYaw, b.setXY, b.setYaw
        for x0, y0, h0, x1, y1, h1 in rows:
            set_a_xy(x0, y0)
            set_a_yaw(h0)
            set_b_xy(x1, y1)
            set_b_yaw(h1)
            append(dist(a, b))

    return prepared, set_and_distance, result


def boundary_timing(n_vertices: int, repeats: int) -> tuple[Timing | None, str]:
    """Time ``reach.sets.reachable.reachable_boundary`` if it exists with the expected
    signature.

    Parameters
    ----------
    n_vertices : int
        Vertices requested of the boundary.
    repeats : int
        Timed calls.

    Returns
    -------
    timing : Timing or None
        Per call (``n`` = 1); None when not available.
    status : str
        "ok", or why it was not timed.
    """
    try:
        from reach.sets import reachable  # the layer above the kernels, timed if present
    except ImportError as exc:
        return None, f"not available (reach.sets.reachable: {exc})"
    fn = getattr(reachable, "reachable_boundary", None)
    if fn is None:
        return None, "not available (no reach.sets.reachable.reachable_boundary)"
    case = BOUNDARY_CASE
    args = (np.asarray(case["start"]), case["T"], case["speed"], case["turn_rate"])
    try:
        inspect.signature(fn).bind(*args, n_vertices=n_vertices)
        t = time_interleaved({"b": (lambda: fn(*args, n_vertices=n_vertices), 1)}, repeats)["b"]
    except Exception as exc:  # noqa: BLE001 - a benchmark reports, it does not crash
        return None, f"not available ({type(exc).__name__}: {exc})"
    return t, "ok"
