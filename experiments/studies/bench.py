"""Throughput of the closed-form Dubins core against OMPL, all figures from one run.

Run as ``dubins-defense bench [--quick]`` (``--quick``: 10^5 pairs and points). Every figure
is measured in the same process, one after the other, so the ratios compare runs under the
same machine load; the load average (:func:`os.getloadavg`) is recorded before and after so
a reader can judge the noise.

What is measured (times per pair / point / call, in ns unless stated):

- **Fixed heading** (:func:`reach.dubins.length_to_pose`): seeded random pose pairs in two
  distributions, *near* and *far* (see :func:`pose_pairs`), through the public batched API
  (argument checks and broadcasting included) after a warm-up call that compiles the
  kernels, with all numba threads and with one. The peer is OMPL's
  ``DubinsStateSpace(R, False)`` (forward, non-symmetric) called once per pair from Python
  on a subsample of the same pairs: (a) ``sp.distance(a, b)`` on states prepared beforehand
  (the peer's best case), and (b) ``setXY`` / ``setYaw`` on two states followed by
  ``sp.distance`` (what a user with arrays of poses pays per pair). Both include the Python
  loop, which is the only way OMPL's Python binding can be called. Also ours on the near
  pairs with each goal heading set to its start's (structured inputs, b = 0).
- **Free heading** (:func:`reach.dubins.length_to_point`): random points, near and far.
- **Kept optimizations**: each optimization of :mod:`reach.dubins.batches` (its docstring
  lists them) measured against the plain kernel on the same arrays (kernel calls, no input
  checks), interleaved: the gain is plain time / optimized time. Also, per value, the
  functions of :mod:`reach.dubins.vecmath` against the C library's in the same numba loop.
- **Reachable-set boundary** (``reach.sets.reachable.reachable_boundary``), if that module and
  function exist with the expected signature; otherwise reported as not available.

Timings are the minimum and median over ``repeats`` timed calls, after one untimed warm-up
call each (garbage collection off, as in :mod:`timeit`). Ours and the peer's calls on the
same pairs are interleaved round by round, so a change in load hits both sides of a ratio.

The parts: the inputs (:mod:`~experiments.studies.bench_inputs`), the timing harness
(:mod:`~experiments.studies.bench_timing`), the peers (:mod:`~experiments.studies.bench_peers`)
and the kernel jobs (:mod:`~experiments.studies.bench_kernels`); here the run and its table.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numba
import numpy as np

from experiments.studies.bench_inputs import (
    CASES,
    FAR_SIDE,
    NEAR_SIDE,
    RADIUS,
    point_targets,
    pose_pairs,
)
from experiments.studies.bench_kernels import function_jobs, optimization_jobs
from experiments.studies.bench_peers import boundary_timing, ompl_jobs
from experiments.studies.bench_timing import Timing, time_interleaved
from reach.dubins import batches as B
from reach.dubins import length_to_point, length_to_pose
from reach.dubins.jit import sources_digest

__all__ = [
    "FAR_SIDE",
    "NEAR_SIDE",
    "QUICK_SIZES",
    "BenchReport",
    "Timing",
    "point_targets",
    "pose_pairs",
    "run_benchmarks",
]

OMPL_SUBSAMPLE = 200_000
"""Number of pairs on which OMPL is timed (at most ``n_pose``)."""
QUICK_SIZES = {"n_pose": 10**5, "n_point": 10**5}
"""Keyword arguments of :func:`run_benchmarks` for ``--quick``."""


@dataclass(frozen=True, kw_only=True)
class BenchReport:
    """All figures of one benchmark run (see the module docstring for what each one is).

    Attributes
    ----------
    n_pose, n_point, n_ompl, n_vertices, repeats, seed : int
        Sizes and seed the run used; ``n_ompl`` is the OMPL subsample.
    radius : float
        Turning radius (length).
    threads, cpu_count : int
        ``numba.get_num_threads()`` for the multi-threaded figures; ``os.cpu_count()``.
    load_before, load_after : tuple of float
        ``os.getloadavg()`` (1-, 5- and 15-minute) before and after the measurements.
    ours : dict of str to Timing
        Keys ``"{pose|point}_{near|far}_{threads}"`` (``threads`` = the run's thread count
        or 1): ``length_to_pose`` per pair, ``length_to_point`` per point; and
        ``"pose_near_equal_heading"``.
    ompl : dict of str to Timing
        Keys ``"{distance|set_distance}_{near|far}"``: OMPL (a) and (b) per pair (empty if
        OMPL is not installed).
    ompl_max_abs_diff : float or None
        Largest |ours - OMPL| over both subsamples (length): shows both computed the same.
    optimizations : dict of str to tuple of Timing
        ``"{name} {pose|point} {near|far}"`` -> (plain, optimized) kernel times.
    boundary : Timing or None
        ``reachable_boundary`` per call (``n`` = 1), None if not available.
    boundary_status : str
        "ok", or why the boundary was not timed.
    kernels_sha1 : str
        First 12 hex digits of the SHA-1 of the kernel sources as measured
        (:func:`reach.dubins.jit.sources_digest`).
    """

    n_pose: int
    n_point: int
    n_ompl: int
    n_vertices: int
    repeats: int
    seed: int
    radius: float
    threads: int
    cpu_count: int
    load_before: tuple[float, float, float]
    load_after: tuple[float, float, float]
    ours: dict[str, Timing]
    ompl: dict[str, Timing]
    ompl_max_abs_diff: float | None
    optimizations: dict[str, tuple[Timing, Timing]]
    boundary: Timing | None
    boundary_status: str
    kernels_sha1: str

    def __repr__(self) -> str:
        return (f"BenchReport(n_pose={self.n_pose}, threads={self.threads}, "
                f"pose_near={self.ours['pose_near_' + str(self.threads)].median_ns:.1f} ns)")

    def speedup(self, peer: str, case: str = "near", threads: int | None = None,
                stat: str = "median") -> float | None:
        """OMPL time / our time per pair (None without OMPL).

        ``peer`` "distance" or "set_distance" (OMPL's (a) or (b)); ``case`` "near" or
        "far"; ``threads`` ours with that many threads (default: the run's); ``stat``
        "median" or "min".
        """
        theirs = self.ompl.get(f"{peer}_{case}")
        if theirs is None:
            return None
        ours = self.ours[f"pose_{case}_{threads or self.threads}"]
        return getattr(theirs, f"{stat}_ns") / getattr(ours, f"{stat}_ns")

    def gain(self, key: str, stat: str = "median") -> float:
        """Plain time / optimized time of the optimization entry ``key``."""
        plain, optimized = self.optimizations[key]
        return getattr(plain, f"{stat}_ns") / getattr(optimized, f"{stat}_ns")


# ------------------------------------------------------------------------------ run


def run_benchmarks(
    n_pose: int = 10**6,
    n_point: int = 10**6,
    n_vertices: int = 1000,
    repeats: int = 5,
    seed: int = 0,
) -> BenchReport:
    """Measure every figure of the benchmark in one run.

    Parameters
    ----------
    n_pose : int
        Pose pairs per distribution for :func:`reach.dubins.length_to_pose`; OMPL is timed
        on the first ``min(n_pose, OMPL_SUBSAMPLE)`` of them.
    n_point : int
        Points per distribution for :func:`reach.dubins.length_to_point`.
    n_vertices : int
        Vertices requested from ``reach.sets.reachable.reachable_boundary``.
    repeats : int
        Timed calls per figure (after one untimed warm-up call).
    seed : int
        Seed of the random pairs and points (streams spawned from it).

    Returns
    -------
    BenchReport
        The measured figures.
    """
    for name, v in (("n_pose", n_pose), ("n_point", n_point), ("n_vertices", n_vertices),
                    ("repeats", repeats)):
        if int(v) != v or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
    radius = RADIUS
    load_before = os.getloadavg()
    B.warmup()  # compile (or load from the cache) before anything is timed
    ss = np.random.SeedSequence(seed).spawn(4)
    poses = {c: pose_pairs(n_pose, side, radius, np.random.default_rng(ss[i]))
             for i, (c, side) in enumerate(zip(CASES, (NEAR_SIDE, FAR_SIDE), strict=True))}
    points = {c: point_targets(n_point, side, radius, np.random.default_rng(ss[2 + i]))
              for i, (c, side) in enumerate(zip(CASES, (NEAR_SIDE, FAR_SIDE), strict=True))}
    s_near, g_near = poses["near"]
    g_equal = np.column_stack([g_near[:, :2], s_near[:, 2]])
    try:
        import ompl.base  # noqa: F401  (optional peer)
    except ImportError:
        ompl_ok = False
    else:
        ompl_ok = True
    n_ompl = min(n_pose, OMPL_SUBSAMPLE)
    threads = numba.get_num_threads()
    ours: dict[str, Timing] = {}
    ompl: dict[str, Timing] = {}
    max_diff: float | None = None
    for case in CASES:  # ours and the peer interleaved, round by round
        s, g = poses[case]
        jobs = {f"pose_{case}_{threads}": (lambda s=s, g=g: length_to_pose(s, g, radius), n_pose)}
        if case == "near":
            jobs["pose_near_equal_heading"] = (
                lambda: length_to_pose(s_near, g_equal, radius), n_pose)
        if ompl_ok:
            so, go = s[:n_ompl], g[:n_ompl]
            prepared, set_and_distance, theirs = ompl_jobs(so, go, radius)
            jobs[f"distance_{case}"] = (prepared, n_ompl)
            jobs[f"set_distance_{case}"] = (set_and_distance, n_ompl)
        t = time_interleaved(jobs, repeats)
        ompl.update({k: v for k, v in t.items() if "distance" in k})
        ours.update({k: v for k, v in t.items() if "distance" not in k})
        if ompl_ok:
            diff = float(np.max(np.abs(length_to_pose(so, go, radius) - np.asarray(theirs[0]))))
            max_diff = diff if max_diff is None else max(max_diff, diff)
            del jobs, prepared, set_and_distance, theirs
    ours.update(time_interleaved(
        {f"point_{c}_{threads}": (lambda c=c: length_to_point(*points[c], radius), n_point)
         for c in CASES}, repeats))
    jobs = {**optimization_jobs(poses, points, radius), **function_jobs(poses)}
    one_thread = {k: v for k, v in jobs.items() if not k[0].startswith("threads")}
    timed = time_interleaved({k: v for k, v in jobs.items() if k not in one_thread}, repeats)
    try:
        numba.set_num_threads(1)
        timed.update(time_interleaved(one_thread, repeats))
    finally:
        numba.set_num_threads(threads)
    optimizations = {key: (timed[(key, False)], timed[(key, True)])
                     for key, optimized in timed if optimized}
    try:
        numba.set_num_threads(1)
        ours.update(time_interleaved(
            {**{f"pose_{c}_1": (lambda c=c: length_to_pose(*poses[c], radius), n_pose)
                for c in CASES},
             **{f"point_{c}_1": (lambda c=c: length_to_point(*points[c], radius), n_point)
                for c in CASES}}, repeats))
    finally:
        numba.set_num_threads(threads)
    boundary, status = boundary_timing(n_vertices, repeats)
    return BenchReport(
        n_pose=int(n_pose), n_point=int(n_point), n_ompl=int(n_ompl),
        n_vertices=int(n_vertices), repeats=int(repeats), seed=int(seed), radius=radius,
        threads=int(threads), cpu_count=int(os.cpu_count() or 0),
        load_before=tuple(float(v) for v in load_before),
        load_after=tuple(float(v) for v in os.getloadavg()),
        ours=ours, ompl=ompl, ompl_max_abs_diff=max_diff, optimizations=optimizations,
        boundary=boundary, boundary_status=status,
        kernels_sha1=sources_digest()[:12],
    )
