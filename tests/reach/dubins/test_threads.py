"""``jit.in_threads``: the rows split between threads exactly once, and a forked child works.

The batches and the certify fields run one compilation on several threads
(:func:`reach.dubins.jit.in_threads`) instead of numba's ``parallel=True`` variants.
"""

from __future__ import annotations

import multiprocessing as mp
import threading

import numba
import numpy as np
import pytest

from reach.dubins import jit, length_to_pose


def test_rows_are_split_into_disjoint_ranges_that_cover_them():
    calls = []

    def record(tag, lo, hi):
        calls.append((tag, lo, hi, threading.get_ident()))

    threads = numba.get_num_threads()
    for n in (0, 1, 99, 100, 12345):
        calls.clear()
        jit.in_threads(record, n, "x", parallel_min=100)
        ranges = sorted((lo, hi) for _, lo, hi, _ in calls)
        covered = [i for lo, hi in ranges for i in range(lo, hi)]
        assert covered == list(range(n))  # every row once, in order of the ranges
        assert len(calls) == (threads if n >= 100 else 1)


def _child_lengths(queue, start, goal):
    queue.put(length_to_pose(start, goal, 1.0))


@pytest.mark.skipif("fork" not in mp.get_all_start_methods(), reason="no fork here")
def test_a_forked_child_runs_threaded_batches():
    """The parent's pool is inherited without its threads: the child must make its own (a
    child that used the parent's would wait for ever)."""
    rng = np.random.default_rng(11)
    n = 2 * jit.PARALLEL_MIN
    start = np.c_[rng.uniform(-5, 5, (n, 2)), rng.uniform(-np.pi, np.pi, n)]
    goal = np.c_[rng.uniform(-5, 5, (n, 2)), rng.uniform(-np.pi, np.pi, n)]
    expected = length_to_pose(start, goal, 1.0)  # the parent's pool now exists
    ctx = mp.get_context("fork")
    queue = ctx.Queue()
    child = ctx.Process(target=_child_lengths, args=(queue, start, goal))
    child.start()
    got = queue.get(timeout=120)
    child.join(timeout=60)
    assert child.exitcode == 0
    assert np.array_equal(got, expected)
