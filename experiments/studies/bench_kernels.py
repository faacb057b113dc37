"""The benchmark's kernel jobs: each kept optimization of :mod:`reach.dubins.batches`
against the plain kernel, and :mod:`reach.dubins.vecmath`'s functions against the C
library's, as (plain, optimized) pairs of timed calls.

Frame: global; lengths in the unit of the turning radius. A job is (callable, items per
call), as :func:`experiments.studies.bench_timing.time_interleaved` takes it.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from experiments.studies.bench_inputs import CASES
from reach.dubins import batches as B
from reach.dubins import vecmath
from reach.dubins.jit import in_threads

__all__ = ["function_jobs", "optimization_jobs"]


@numba.njit(nogil=True)
def _atan2_c(y, x, out):
    for i in range(y.shape[0]):
        out[i] = math.atan2(y[i], x[i])


@numba.njit(nogil=True)
def _atan2_ours(y, x, out):
    for i in range(np.uint64(y.shape[0])):
        out[i] = vecmath.atan2(y[i], x[i])


@numba.njit(nogil=True)
def _acos_c(x, out):
    for i in range(x.shape[0]):
        out[i] = math.acos(x[i])


@numba.njit(nogil=True)
def _acos_ours(x, out):
    for i in range(np.uint64(x.shape[0])):
        out[i] = vecmath.acos(x[i])


@numba.njit(nogil=True)
def _sincos_c(x, out):
    for i in range(x.shape[0]):
        out[0, i], out[1, i] = math.sin(x[i]), math.cos(x[i])


@numba.njit(nogil=True)
def _sincos_ours(x, out):
    for i in range(np.uint64(x.shape[0])):
        out[0, i], out[1, i] = vecmath.sincos(x[i])


def function_jobs(poses):
    """(plain, optimized) per value for :mod:`reach.dubins.vecmath`'s functions, each in a
    numba loop over the near pairs' offsets and headings: the C library's, and ours.

    Parameters
    ----------
    poses : dict of str to (ndarray, ndarray)
        Case -> (start, goal), shape (n, 3) each, global frame (``"near"`` is used).

    Returns
    -------
    dict
        (name, optimized?) -> (callable, items per call), as
        :func:`~experiments.studies.bench_timing.time_interleaved` takes them.
    """
    s, g = poses["near"]
    y, x, h = g[:, 1] - s[:, 1], g[:, 0] - s[:, 0], np.ascontiguousarray(s[:, 2])
    c, n, out = np.cos(h), len(h), np.empty((2, len(h)))
    return {
        ("function atan2", False): (lambda: _atan2_c(y, x, out[0]), n),
        ("function atan2", True): (lambda: _atan2_ours(y, x, out[0]), n),
        ("function acos", False): (lambda: _acos_c(c, out[0]), n),
        ("function acos", True): (lambda: _acos_ours(c, out[0]), n),
        ("function sincos", False): (lambda: _sincos_c(h, out), n),
        ("function sincos", True): (lambda: _sincos_ours(h, out), n),
    }


def optimization_jobs(poses, points, radius: float):
    """(plain, optimized) kernel calls per kept optimization, kind and case, with the
    outputs of ``length_to_pose`` (length) and ``length_to_point`` (length, heading):

    - *vectorized loop*: the same words one row at a time (``batches.redo`` over every row)
      against the vectorized loop (``batches.paths``), both on one thread;
    - *threads*: the vectorized loop on one thread against it split by ``in_threads``.

    Parameters
    ----------
    poses, points : dict of str to (ndarray, ndarray)
        Case -> (start, goal) pose pairs and (start, point) targets, global frame.
    radius : float
        Turning radius (length).

    Returns
    -------
    dict
        (name, optimized?) -> (callable, items per call), as
        :func:`~experiments.studies.bench_timing.time_interleaved` takes them.
    """
    jobs = {}
    for case in CASES:
        for kind, (s, g) in (("pose", poses[case]), ("point", points[case])):
            n, width = len(s), 1 if kind == "pose" else 2
            args = tuple(B.read_only(np.ascontiguousarray(a)) for a in (s, g, np.full(n, radius)))
            out, every = np.empty((width, n)), np.arange(n)
            vectorized = (lambda a=args, out=out, n=n: B.paths(*a, out, 0, n), n)
            jobs[(f"vectorized loop, {kind} {case}", False)] = (
                lambda a=args, out=out, every=every: B.redo(*a, out, every), n)
            jobs[(f"vectorized loop, {kind} {case}", True)] = vectorized
            jobs[(f"threads, {kind} {case}", False)] = vectorized
            jobs[(f"threads, {kind} {case}", True)] = (
                lambda a=args, out=out, n=n: in_threads(B.paths, n, *a, out), n)
    return jobs
