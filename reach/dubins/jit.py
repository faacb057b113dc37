"""Compiler plumbing: numba's on-disk cache, kept fresh across files, and a first-run notice.

numba checks a cached function against its own source file only, so a kernel that calls
a helper from another file (the lattice, breach and guarding kernels use
:mod:`reach.dubins.kernels`) would be loaded stale after an edit to that file. The cache
therefore lives in a directory named after a digest of every file that defines cached
kernels (:data:`KERNEL_SOURCES`), given to numba as ``NUMBA_CACHE_DIR`` when this module
is imported, before numba is (every module with cached kernels imports this one first; a
``NUMBA_CACHE_DIR`` set by the user becomes its parent). An edit to any of those files
starts a new directory, where each kernel compiles once, on its first call.

The first compilation of a kernel of the package into a cache prints :data:`NOTICE` on
stderr, once per cache (numba's ``numba:compile`` event fires on compilations only, not
cache loads; a marker file in the cache, :data:`NOTICE_MARK`, records that the notice was
given, so that the other commands that compile their own kernels into the same cache later
do not repeat it, and neither do worker processes).
"""

from __future__ import annotations

import hashlib
import os
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
KERNEL_SOURCES = (
    "reach/dubins/kernels.py", "reach/dubins/separation.py", "reach/dubins/given_length.py",
    "reach/dubins/disk_kernel.py", "reach/dubins/vecmath.py", "reach/dubins/batches.py",
    "reach/dubins/words.py",
    "reach/certify/defender_kernels.py", "reach/certify/piece_events.py",
    "reach/certify/lattice.py", "reach/certify/legs.py", "reach/certify/gates.py",
    "reach/certify/fields.py", "reach/certify/breach.py", "reach/game/guarding.py",
)
"""Files (relative to the project root) that define cached kernels (a test checks it)."""


def sources_digest(root: Path = ROOT) -> str:
    """SHA-1 of the names and contents of :data:`KERNEL_SOURCES` under ``root``."""
    h = hashlib.sha1()
    for name in KERNEL_SOURCES:
        h.update(name.encode() + (root / name).read_bytes())
    return h.hexdigest()


def cache_dir(digest: str) -> Path:
    """``numba-<digest>`` under the user's ``NUMBA_CACHE_DIR``, else under
    ``$XDG_CACHE_HOME`` (default ~/.cache) / dubins-defense; kept if it is already that."""
    name, user = f"numba-{digest[:16]}", os.environ.get("NUMBA_CACHE_DIR")
    if user and Path(user).name == name:
        return Path(user)
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "dubins-defense"
    return (Path(user) if user else base) / name


CACHE_DIR = cache_dir(sources_digest())
os.environ["NUMBA_CACHE_DIR"] = str(CACHE_DIR)

import numba as nb  # noqa: E402  (numba reads NUMBA_CACHE_DIR when imported)
from numba.core import event  # noqa: E402

if nb.config.CACHE_DIR != str(CACHE_DIR):  # numba was imported before this module
    nb.config.CACHE_DIR = str(CACHE_DIR)

NOTICE = ("dubins-defense: compiling kernels, once per cache ({module} first, into {cache}): "
          "a command's first run takes {span} longer")
"""The first-compile line; ``{module}`` is the module of the kernel being compiled."""
NOTICE_START = NOTICE.split(",")[0]
"""The line's beginning, the same for every module and cache."""
COMPILE_SPAN = "5 s (idle machine) to 6 min (a busy one)"
"""How much longer a command's first run takes while it compiles its kernels, from
``analyze`` to ``guaranteed`` (an empty cache against a full one; README's "The first run
compiles" has the measurement)."""
NOTICE_MARK = "notice-given"
"""The file in the cache that says the notice was printed for it."""
QUIET_ENV = "DUBINS_DEFENSE_QUIET"
"""Environment variable that, when set to a non-empty value, silences :data:`NOTICE` (the
command line sets it for ``--quiet``; worker processes inherit it)."""


def _first_notice(cache: Path) -> bool:
    """True once per cache: the marker file is created here (atomically: O_EXCL), so that
    of several processes compiling at once only one gives the notice."""
    try:
        cache.mkdir(parents=True, exist_ok=True)
        os.close(os.open(cache / NOTICE_MARK, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644))
    except FileExistsError:
        return False
    except OSError:
        return True  # no writable cache: numba compiles every run, so say it every run
    return True


class FirstCompileNotice(event.Listener):
    """Prints :data:`NOTICE` on stderr when the first kernel of the package compiles."""

    printed = False

    def on_start(self, ev: event.Event) -> None:
        func = getattr(ev.data["dispatcher"], "py_func", None)
        if self.printed or func is None or not Path(
                func.__code__.co_filename).resolve().is_relative_to(ROOT):
            return
        FirstCompileNotice.printed = True
        if os.environ.get(QUIET_ENV) or not _first_notice(CACHE_DIR):
            return
        print(NOTICE.format(module=func.__module__, cache=CACHE_DIR, span=COMPILE_SPAN),
              file=sys.stderr, flush=True)

    def on_end(self, ev: event.Event) -> None:
        pass


event.register("numba:compile", FirstCompileNotice())

compiled = nb.njit(cache=True, fastmath=False, nogil=True)
"""The decorator of every cached kernel: nopython, on-disk cache, no GIL."""

inlined = nb.njit(cache=True, nogil=True, forceinline=True, error_model="numpy")
"""The decorator of the functions that vectorized loops call: inlined by LLVM (numba's
``forceinline``; numba-IR inlining, ``inline="always"``, compiles each batch far slower),
with numpy's error model, so that a division cannot raise (a raise keeps a branch in a loop)."""

vectorized = nb.njit(cache=True, nogil=True, error_model="numpy")
"""The decorator of a loop that LLVM should vectorize (numpy's error model: no raise)."""

PARALLEL_MIN = 20000
"""Rows from which :func:`in_threads` splits a batch (a hand-off to the threads costs tens
of microseconds, and milliseconds when the other core is busy)."""

_POOLS: dict[int, ThreadPoolExecutor] = {}
"""The threads, by process id: a forked child inherits the pool but not its threads."""


def in_threads(kernel, n: int, *args, parallel_min: int = PARALLEL_MIN) -> None:
    """``kernel(*args, lo, hi)`` over rows 0 to ``n``, split between ``numba.get_num_threads()``
    threads from ``parallel_min`` rows. ``kernel`` releases the GIL (``nogil``), so one
    compilation serves one thread and many (numba's ``parallel=True`` would compile a second
    variant of each kernel, slower to compile)."""
    k = nb.get_num_threads() if n >= parallel_min else 1
    if k == 1:
        kernel(*args, 0, n)
        return
    pool = _POOLS.get(os.getpid())
    if pool is None:
        pool = _POOLS[os.getpid()] = ThreadPoolExecutor(max_workers=os.cpu_count() or 1)
    edges = [n * j // k for j in range(k + 1)]
    jobs = [pool.submit(kernel, *args, edges[j], edges[j + 1]) for j in range(k)]
    for job in jobs:
        job.result()
