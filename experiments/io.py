"""Where the studies touch the machine: atomic output files, worker processes, progress bars.

- :func:`atomic_write`: a file appears whole or not at all (temporary name, then rename), so a
  run that fails part-way leaves no partial file behind; :func:`save_figure` for a figure;
- :func:`process_pool`: worker processes started fresh ("spawn"), one kernel thread each;
- :func:`run_jobs`: one function over many jobs, inline or on the pool, results as they finish;
  on Ctrl-C (or any error) the pool is shut down without waiting and its workers ended;
- :func:`stop_workers`: end every worker process still running (the CLI's Ctrl-C path);
- :func:`progress_bar`: a progress bar on stderr, or a silent one.

Seeding is the caller's: a study that needs independent random streams per job spawns them
from one ``numpy.random.SeedSequence`` and puts them in the jobs, so the results do not
depend on the number of workers.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
import tempfile
import threading
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path
from typing import TypeVar

from tqdm import tqdm

__all__ = ["atomic_write", "default_workers", "process_pool", "progress_bar", "run_jobs",
           "save_figure", "stop_workers"]

J = TypeVar("J")
R = TypeVar("R")


def atomic_write(path: str | Path, write: Callable[[Path], object]) -> Path:
    """Call ``write(tmp_path)`` and move the result to ``path`` (same suffix kept).

    The folder is created if needed; on any error the temporary file is removed.

    Parameters
    ----------
    path : str or Path
        The file to write.
    write : callable
        ``write(tmp_path)`` writes the whole file at ``tmp_path`` (its return value is
        ignored).

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    try:
        write(tmp_path)
        # mkstemp creates the file 0600; give it the usual permissions (0666 less umask)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp_path, 0o666 & ~umask)
        os.replace(tmp_path, path)
    except BaseException:
        tmp_path.unlink(missing_ok=True)
        raise
    return path


def save_figure(fig, path: str | Path, **savefig_kw) -> Path:
    """Write a matplotlib figure atomically (format from the suffix of ``path``).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or Path
        The output file (.png, .pdf, ...).
    **savefig_kw
        Passed to ``fig.savefig`` (e.g. ``dpi``).

    Returns
    -------
    Path
        ``path``.
    """
    return atomic_write(path, lambda tmp: fig.savefig(tmp, **savefig_kw))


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
                               initializer=_one_kernel_thread)


def _one_kernel_thread() -> None:
    """Worker initializer: one numba thread per process (the processes are the parallelism;
    several OpenMP pools on the same cores spin against each other)."""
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


def progress_bar(total: int, desc: str, unit: str, enabled: bool = True) -> tqdm:
    """A progress bar of ``total`` steps on stderr (call ``update(1)``, then ``close()``);
    with ``enabled`` False it prints nothing.

    Parameters
    ----------
    total : int
        Number of steps.
    desc : str
        Label printed before the bar.
    unit : str
        Name of one step (e.g. ``"case"``).
    enabled : bool
        False for a silent bar.

    Returns
    -------
    tqdm
        The bar.
    """
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False,
                disable=not enabled)
