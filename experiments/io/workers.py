"""Worker processes: started fresh, one kernel thread each, and never outliving the driver.

- :func:`default_workers`: ``--workers`` checked, every core by default;
- :func:`process_pool`: worker processes started fresh ("spawn"), one kernel thread each,
  each asking the kernel to end it when its driver ends (``PR_SET_PDEATHSIG``), so that a
  ``kill -9`` of the driver leaves no worker (nor, their pipes closed, the resource
  tracker) behind;
- :func:`run_jobs`: one function over many jobs, inline or on the pool, results as they finish;
  on Ctrl-C (or any error) the pool is shut down without waiting and its workers ended;
- :func:`stop_workers`: end every worker process still running (the CLI's Ctrl-C path).

Seeding is the caller's: a study that needs independent random streams per job spawns them
from one ``numpy.random.SeedSequence`` and puts them in the jobs, so the results do not
depend on the number of workers.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import multiprocessing
import os
import signal
import threading
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import TypeVar

__all__ = ["default_workers", "end_with_parent", "process_pool", "run_jobs", "stop_workers"]

PR_SET_PDEATHSIG = 1  #: prctl(2) option: the signal a process gets when its parent ends

J = TypeVar("J")
R = TypeVar("R")


def default_workers(workers: int | None) -> int:
    """``workers``, or every core when None; ``ValueError`` below 1.

    Parameters
    ----------
    workers : int or None
        The requested number of worker processes.

    Returns
    -------
    int
        The number of workers, >= 1.
    """
    n = (os.cpu_count() or 1) if workers is None else workers
    if n < 1:
        raise ValueError(f"workers must be >= 1, got {n}")
    return n


def process_pool(workers: int) -> ProcessPoolExecutor:
    """A process pool whose workers are started fresh ("spawn"), not forked.

    The compiled kernels run on an OpenMP thread pool once a batch is large; GNU OpenMP
    does not survive fork(), so a forked worker that runs a large batch is killed
    ("fork() called from a process already using GNU OpenMP").

    Parameters
    ----------
    workers : int
        Number of worker processes.

    Returns
    -------
    ProcessPoolExecutor
        The pool, each worker with one numba thread.
    """
    return ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_one_kernel_thread, initargs=(os.getpid(),))


def end_with_parent(parent: int | None = None) -> bool:
    """Ask the kernel to send this process SIGKILL when its parent ends (Linux ``prctl``);
    if the parent ``parent`` is gone already, end now.

    Parameters
    ----------
    parent : int, optional
        The parent's process id as the caller knows it (default: the current parent).

    Returns
    -------
    bool
        Whether the kernel took the request (False off Linux: then only the driver's own
        clean-up ends its workers).
    """
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name, use_errno=True)
        ok = libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False
    if ok and parent is not None and os.getppid() != parent:
        os._exit(1)  # the driver ended before the request: nothing to work for
    return ok


def _one_kernel_thread(parent: int) -> None:
    """Worker initializer: end with the driver ``parent``; one numba thread per process (the
    processes are the parallelism; several OpenMP pools on the same cores spin against each
    other)."""
    end_with_parent(parent)
    import numba  # heavy (~0.4 s): only a worker process needs it, not every importer

    # Ctrl-C is the driver's: it ends the workers (no traceback from each of them)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    numba.set_num_threads(1)


def run_jobs(fn: Callable[[J], R], jobs: Sequence[J], workers: int) -> Iterator[tuple[int, R]]:
    """``(i, fn(jobs[i]))`` for every job, in the order they finish.

    ``workers == 1`` runs them inline, in order; more run them on a :func:`process_pool`
    (``fn`` and the jobs must pickle). An exception in a job propagates. The workers ignore
    SIGINT (they are started with it ignored, so not even their start-up prints a
    ``KeyboardInterrupt``); on Ctrl-C in the driver, or any exception, the pending jobs are
    cancelled, the pool is shut down without waiting and the workers are ended
    (:func:`stop_workers`), so nothing is left running.

    Parameters
    ----------
    fn : callable
        The function applied to each job.
    jobs : sequence
        The jobs.
    workers : int
        Worker processes, >= 1 (1: inline).

    Yields
    ------
    i : int
        The job's index in ``jobs``.
    result : object
        ``fn(jobs[i])``.
    """
    if workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    if workers == 1:
        for i, job in enumerate(jobs):
            yield i, fn(job)
        return
    before = {c.pid for c in multiprocessing.active_children()}
    pool = process_pool(workers)
    futures = {}
    try:
        with _sigint_ignored():  # the workers start during the submits and inherit it
            futures = {pool.submit(fn, job): i for i, job in enumerate(jobs)}
        for fut in as_completed(futures):
            yield futures[fut], fut.result()
    except BaseException:
        for fut in futures:
            fut.cancel()
        pool.shutdown(wait=False, cancel_futures=True)
        # this pool's workers only (started during the submits), not other children
        stop_workers([c for c in multiprocessing.active_children() if c.pid not in before])
        raise
    pool.shutdown(wait=True)


class _sigint_ignored:
    """SIGINT blocked inside the block: a process started in it inherits the blocked signal
    (it never sees Ctrl-C, not even while it starts), and a Ctrl-C that comes meanwhile is
    delivered here when the block ends (main thread only; elsewhere a no-op)."""

    def __enter__(self):
        self._main = threading.current_thread() is threading.main_thread()
        if self._main:
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        return self

    def __exit__(self, *exc) -> None:
        if self._main:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


def stop_workers(processes: Sequence | None = None, timeout: float = 2.0) -> int:
    """End worker processes: each is sent SIGTERM, given ``timeout`` seconds in all, then
    killed.

    Parameters
    ----------
    processes : sequence of multiprocessing.Process, optional
        The processes to end (default: every one this process started that still runs,
        ``multiprocessing.active_children()``).
    timeout : float
        Seconds to wait for them to end after SIGTERM (s).

    Returns
    -------
    int
        How many were running.
    """
    children = (multiprocessing.active_children() if processes is None
                else [c for c in processes if c.is_alive()])
    for c in children:
        c.terminate()
    for c in children:
        c.join(timeout / max(len(children), 1))
        if c.is_alive():
            c.kill()
            c.join(1.0)
    return len(children)
