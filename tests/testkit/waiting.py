"""A hang guard: wait for a condition, fail the test if it never comes.

The one place in the tests that reads a clock. The timeout is a guard against a hang, set
generously for a loaded machine; no test compares a measured duration with a bound.
"""

from __future__ import annotations

import time
from collections.abc import Callable

import pytest

__all__ = ["HANG_GUARD", "wait_until"]

HANG_GUARD = 300.0
"""The default hang guard (s): generous, for a machine shared with other jobs."""


def wait_until(condition: Callable[[], object], what: str, timeout: float = HANG_GUARD,
               poll: float = 0.05, while_alive: Callable[[], bool] | None = None):
    """``condition()`` once it is truthy; the test fails when it is not after ``timeout``
    seconds (a hang), or as soon as ``while_alive()`` turns false (the process it waits
    on ended first).

    Parameters
    ----------
    condition : callable
        Polled every ``poll`` seconds.
    what : str
        What is waited for, for the failure's message.
    timeout : float
        The hang guard (s).
    poll : float
        Seconds between two polls (s).
    while_alive : callable, optional
        Keep waiting only while this is true.

    Returns
    -------
    object
        The condition's truthy value.
    """
    end = time.monotonic() + timeout
    while True:
        value = condition()
        if value:
            return value
        if while_alive is not None and not while_alive():
            pytest.fail(f"ended before {what}")
        if time.monotonic() > end:
            pytest.fail(f"no {what} within the hang guard ({timeout:g} s)")
        time.sleep(poll)
