"""Output files written atomically (temporary name, then rename), and a fork-safe process pool.

A run that fails part-way leaves no partial file behind.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path

__all__ = ["atomic_write"]


def atomic_write(path: str | Path, write: Callable[[Path], object]) -> Path:
    """Call ``write(tmp_path)`` and move the result to ``path`` (same suffix kept).

    The folder is created if needed; on any error the temporary file is removed.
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


def process_pool(workers: int):
    """A process pool whose workers are started fresh ("spawn"), not forked.

    The compiled kernels run on an OpenMP thread pool once a batch is large; GNU OpenMP
    does not survive fork(), so a forked worker that runs a large batch is killed
    ("fork() called from a process already using GNU OpenMP").
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    return ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=_one_kernel_thread)


def _one_kernel_thread() -> None:
    """Worker initializer: one numba thread per process (the processes are the parallelism;
    several OpenMP pools on the same cores spin against each other)."""
    import numba

    numba.set_num_threads(1)
