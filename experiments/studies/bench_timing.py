"""The benchmark's timing harness: interleaved rounds, time per item.

Times are wall-clock (``time.perf_counter``), reported in ns per item; garbage
collection is off while timing, as in :mod:`timeit`.
"""

from __future__ import annotations

import gc
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

__all__ = ["Timing", "time_interleaved"]


@dataclass(frozen=True)
class Timing:
    """Time per item of one measured operation.

    Attributes
    ----------
    min_ns, median_ns : float
        Minimum and median over the timed repeats of (call time / ``n``), in ns.
    n : int
        Items (pairs, points, or 1 for a single call) per timed call.
    repeats : int
        Number of timed calls.
    """

    min_ns: float
    median_ns: float
    n: int
    repeats: int


def time_interleaved(
    jobs: dict[str, tuple[Callable[[], object], int]], repeats: int
) -> dict[str, Timing]:
    """Time ``repeats`` rounds of the ``jobs`` (name -> (callable, items per call)).

    Each job is called once untimed (warm-up), then the jobs are timed in turn, round by
    round, so that a change in machine load affects all of them alike. Garbage collection is
    off while timing, as in :mod:`timeit`.

    Parameters
    ----------
    jobs : dict
        Name -> (callable, items per call).
    repeats : int
        Timed rounds.

    Returns
    -------
    dict of str to Timing
        Per job, the time per item.
    """
    times: dict[str, list[float]] = {name: [] for name in jobs}
    for fn, _ in jobs.values():
        fn()
    enabled = gc.isenabled()
    gc.disable()
    try:
        for _ in range(repeats):
            for name, (fn, _) in jobs.items():
                t0 = time.perf_counter()
                fn()
                times[name].append(time.perf_counter() - t0)
    finally:
        if enabled:
            gc.enable()
    out = {}
    for name, (_, n) in jobs.items():
        per = np.asarray(times[name]) / n * 1e9
        out[name] = Timing(float(per.min()), float(np.median(per)), int(n), int(repeats))
    return out
