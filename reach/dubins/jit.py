"""numba's on-disk cache, made to notice edits to the kernels a cached function calls.

numba keys the freshness of a cached function on its own source file only (modification
time and size). A kernel in one file that calls or inlines helpers from another (the lane
kernels use ``reach.dubins.kernels``'s atan2, sincos, mod2pi; the lattice and breach kernels use
the Dubins kernels) is loaded stale from the cache after an edit to that other file: the
edit shows up in one module and not in its callers, until the cache is deleted.

Importing this module (``reach.dubins.kernels`` does, before its first decorator, and every
other module with cached kernels imports that one or this one first) puts a locator in
front of numba's: for functions defined in :data:`KERNEL_SOURCES`, the freshness stamp is
numba's own together with a digest of the contents of all those files, so an edit to any
of them recompiles every cached kernel of the package once. Cache paths and file names
are numba's (the inner locator's). The hook uses numba's internal list
``CacheImpl._locator_classes`` (``_CacheImpl`` in older numba releases); where that is
missing nothing is installed and numba's behaviour is unchanged.
"""

from __future__ import annotations

import functools
import hashlib
import types
from pathlib import Path

import numba as nb
from numba.core import caching

_ROOT = Path(__file__).resolve().parents[2]
KERNEL_SOURCES = (
    "reach/dubins/kernels.py",
    "reach/dubins/lanes.py",
    "reach/dubins/separation.py",
    "reach/certify/lattice.py",
    "reach/certify/breach.py",
    "reach/game/guarding.py",
    "reach/dubins/given_length.py",
)
"""Files (relative to the project root) that define cached kernels; a test checks that
every cached dispatcher of the packages comes from one of them."""


@functools.cache
def sources_digest() -> str:
    """SHA-1 of the contents of :data:`KERNEL_SOURCES`, read once per process."""
    h = hashlib.sha1()
    for name in KERNEL_SOURCES:
        h.update(name.encode())
        h.update((_ROOT / name).read_bytes())
    return h.hexdigest()


class KernelSourcesLocator(caching._CacheLocator):
    """numba's locator for the function (the first of the others that accepts it), with
    :func:`sources_digest` added to its freshness stamp."""

    def __init__(self, inner: caching._CacheLocator) -> None:
        self._inner = inner

    def ensure_cache_path(self):
        return self._inner.ensure_cache_path()

    def get_cache_path(self):
        return self._inner.get_cache_path()

    def get_source_stamp(self):
        return self._inner.get_source_stamp(), sources_digest()

    def get_disambiguator(self):
        return self._inner.get_disambiguator()

    @classmethod
    def from_function(cls, py_func, py_file):
        try:
            rel = Path(py_file).resolve().relative_to(_ROOT).as_posix()
        except ValueError:
            return None
        if rel not in KERNEL_SOURCES:
            return None
        for other in _locator_classes() or ():
            if other is cls:
                continue
            inner = other.from_function(py_func, py_file)
            if inner is not None:
                return cls(inner)
        return None


def _locator_classes() -> list | None:
    impl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl", None)
    classes = getattr(impl, "_locator_classes", None)
    return classes if isinstance(classes, list) else None


def install() -> bool:
    """Put :class:`KernelSourcesLocator` first among numba's locators (idempotent).

    Returns whether it is installed.
    """
    classes = _locator_classes()
    if classes is None:
        return False
    if KernelSourcesLocator not in classes:
        classes.insert(0, KernelSourcesLocator)
    return True


INSTALLED = install()


compiled = nb.njit(cache=True, fastmath=False, nogil=True)
"""The decorator of every cached kernel: nopython, on-disk cache, no GIL."""

compiled_inline = nb.njit(cache=True, fastmath=False, nogil=True, inline="always")
"""As :data:`compiled`, inlined into each caller at numba-IR level."""


# Each batch loop is compiled twice: serial for small batches (a parallel launch costs
# milliseconds when the other core is busy) and parallel for large ones.
PARALLEL_MIN = 20000


def variant(body, suffix: str):
    """A copy of ``body`` under its own qualified name.

    numba's on-disk cache keys entries by qualified name, source line and signature, not
    by compile flags: a serial and a parallel compilation of the same function share one
    cache entry, and whichever was cached first is loaded for both. Distinct names keep
    the two variants apart.
    """
    f = types.FunctionType(body.__code__, body.__globals__, body.__name__ + suffix,
                           body.__defaults__, body.__closure__)
    f.__qualname__ = body.__qualname__ + suffix
    f.__doc__ = body.__doc__
    return f


def by_size(body, batch_arg: int = -1, parallel_min: int = PARALLEL_MIN):
    """``body`` compiled serial and parallel; a call runs the parallel one when its argument
    number ``batch_arg`` has at least ``parallel_min`` rows."""
    serial = nb.njit(cache=True, nogil=True)(variant(body, "_serial"))
    parallel = nb.njit(cache=True, nogil=True, parallel=True)(variant(body, "_parallel"))

    def run(*args):
        return (parallel if args[batch_arg].shape[0] >= parallel_min else serial)(*args)

    run.__doc__ = body.__doc__
    run.serial = serial
    run.parallel = parallel
    return run
