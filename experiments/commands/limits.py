"""Sizes checked against memory and time before any work: grid points, eps values, cases,
games, trials x arrivals and worker processes.

Each count is multiplied by its cost per unit (the bytes a unit keeps in memory, the CPU
seconds it takes; estimates, rounded up) and compared with :data:`MEMORY_BUDGET` and
:data:`TIME_BUDGET`; past either, :class:`SizeError` says what the run would need, on one
line, before anything is allocated, and the command line exits with status 3 (valid input
beyond what the machine can do).
"""

from __future__ import annotations

import os

__all__ = ["COSTS", "MEMORY_BUDGET", "TIME_BUDGET", "Cost", "SizeError", "check_need",
           "check_size", "check_workers"]

MEMORY_BUDGET = 2 * 2**30
"""Most memory (bytes) a command's results may take."""
TIME_BUDGET = 48 * 3600.0
"""Longest wall time (s) a local run may be estimated at, on all its workers."""


class SizeError(Exception):
    """A size or count beyond :data:`MEMORY_BUDGET` or :data:`TIME_BUDGET` (one line; the
    command line prints it and exits with status 3)."""


class Cost:
    """What one unit of a count costs.

    Parameters
    ----------
    what : str
        The unit's name in the plural (e.g. ``"grid points"``).
    bytes_each : float
        Memory one unit keeps (bytes).
    seconds_each : float
        CPU time of one unit (s).
    """

    def __init__(self, what: str, bytes_each: float, seconds_each: float) -> None:
        self.what, self.bytes_each, self.seconds_each = what, bytes_each, seconds_each


COSTS = {
    "sweep point": Cost("grid points", 8_000, 3.0),
    "sweep point (no checks)": Cost("grid points", 8_000, 1.0),
    "validate case": Cost("cases", 40_000, 1.0),
    "simulated game": Cost("games", 50_000, 0.005),
    "monte carlo trial": Cost("trials", 600, 0.0),
    "monte carlo game": Cost("games", 48, 0.0),
    "trajectory game": Cost("games", 48, 0.005),
}
"""The estimated cost of a unit of each count (bytes kept, CPU seconds), rounded up: a
limit refuses only what is far beyond the budgets."""


def _bytes(n: float) -> str:
    for unit, size in (("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20)):
        if n >= size:
            return f"{n / size:.3g} {unit}"
    return f"{n / 2**10:.3g} KiB"


def _duration(s: float) -> str:
    for unit, size in (("years", 365 * 86400.0), ("days", 86400.0), ("hours", 3600.0),
                       ("minutes", 60.0)):
        if s >= size:
            return f"{s / size:.3g} {unit}"
    return f"{s:.3g} s"


def check_need(option: str, what: str, need_bytes: float, need_seconds: float,
               workers: int = 1) -> None:
    """Refuse a run whose memory or time is past the budgets.

    Parameters
    ----------
    option : str
        The option(s) that set the size, for the message (e.g. ``"--n"``).
    what : str
        The size in words (e.g. ``"1e+08 cases"``).
    need_bytes : float
        The memory the run would keep (bytes).
    need_seconds : float
        Its CPU time (s).
    workers : int
        Processes sharing the time (the wall time is the CPU time over them).

    Raises
    ------
    SizeError
        One line: the size, what it would need, and the budget it passes.
    """
    wall = need_seconds / max(workers, 1)
    if need_bytes > MEMORY_BUDGET:
        raise SizeError(f"{option}: {what} would need about {_bytes(need_bytes)} of memory; "
                        f"the limit is {_bytes(MEMORY_BUDGET)}")
    if wall > TIME_BUDGET:
        raise SizeError(f"{option}: {what} would take about {_duration(wall)} on {workers} "
                        f"worker(s); the limit is {_duration(TIME_BUDGET)} (split the run)")


def check_size(option: str, count: int, cost: str, workers: int = 1) -> None:
    """Refuse ``count`` units of ``cost`` when their memory or time is past the budgets.

    Parameters
    ----------
    option : str
        The option that set the count, for the message (e.g. ``"--n"``).
    count : int
        How many units.
    cost : str
        A key of :data:`COSTS`.
    workers : int
        Processes sharing the time.

    Raises
    ------
    SizeError
        As :func:`check_need`.
    """
    unit = COSTS[cost]
    check_need(option, f"{count:.4g} {unit.what}", count * unit.bytes_each,
               count * unit.seconds_each, workers)


def check_workers(option: str, workers: int | None) -> None:
    """Refuse more worker processes than the machine has cores.

    Parameters
    ----------
    option : str
        The option, for the message (``"--workers"``).
    workers : int or None
        The workers asked for (None: every core).

    Raises
    ------
    SizeError
        More workers than cores: each is a process with its own copy of the kernels (a few
        hundred MB), and more than one per core only share the same cores.
    """
    cores = os.cpu_count() or 1
    if workers is not None and workers > cores:
        raise SizeError(f"{option} {workers}: this machine has {cores} core(s); each worker "
                        f"is a process of a few hundred MB, so more than {cores} only share "
                        "the same cores")
