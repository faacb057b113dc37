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

Why this module is long: the distributions, the timing harness, the peer's calls and the
table are one job (a run whose figures are comparable), and splitting them would scatter
the definitions a reader of the table needs.
"""

from __future__ import annotations

import gc
import inspect
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from reach.dubins import batches as B
from reach.dubins import length_to_point, length_to_pose, vecmath
from reach.dubins.jit import in_threads, sources_digest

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

RADIUS = 1.0
"""Turning radius of the benchmark vehicle (length); the distributions scale with it."""
NEAR_SIDE = 10.0
"""Side of the box (in turning radii) around the start in which near goals lie."""
FAR_SIDE = 100.0
"""Side of the box (in turning radii) around the start in which far goals lie."""
START_SIDE = 20.0
"""Side of the box (in turning radii), centred on the origin, in which starts lie."""
OMPL_SUBSAMPLE = 200_000
"""Number of pairs on which OMPL is timed (at most ``n_pose``)."""
QUICK_SIZES = {"n_pose": 10**5, "n_point": 10**5}
"""Keyword arguments of :func:`run_benchmarks` for ``--quick``."""
BOUNDARY_CASE = {"start": (0.0, 0.0, 0.0), "T": 5.0, "speed": 1.0, "turn_rate": 1.0}
"""The reachable set that is timed: unit speed and turn rate, horizon T = 5."""
CASES = ("near", "far")


@dataclass(frozen=True)
class Timing:
    """Time per item of one measured operation.

    Attributes
    ----------
    min_ns, median_ns : float
        Minimum and median over the timed repeats of (call time / ``n``), in ns.
    n : int
        Items (pairs, points, or 1 for a single call) per timed call.
    repeats : int
        Number of timed calls.
    """

    min_ns: float
    median_ns: float
    n: int
    repeats: int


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
        ``os.getloadavg()`` (1, 5, 15 min) before and after the measurements.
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


# ------------------------------------------------------------------------------ data


def _starts(rng: np.random.Generator, n: int, radius: float) -> NDArray[np.float64]:
    xy = rng.uniform(-0.5 * START_SIDE * radius, 0.5 * START_SIDE * radius, (n, 2))
    return np.column_stack([xy, rng.uniform(-math.pi, math.pi, n)])


def pose_pairs(
    n: int, side: float, radius: float = RADIUS, seed: int | np.random.Generator = 0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Random start and goal poses, global frame.

    Starts: position uniform in the square of side ``START_SIDE * radius`` centred on the
    origin, heading uniform in [-pi, pi). Goals: position = start position + an offset
    uniform in the square of side ``side * radius`` centred on it (axis-aligned), heading
    uniform in [-pi, pi), independent of the start.

    Parameters
    ----------
    n : int
        Number of pairs.
    side : float
        Side of the goal box, in turning radii (``NEAR_SIDE`` or ``FAR_SIDE``).
    radius : float
        Turning radius (length).
    seed : int or numpy.random.Generator
        Seed or generator.

    Returns
    -------
    start, goal : ndarray, shape (n, 3)
        (x, y, heading).
    """
    rng = np.random.default_rng(seed)
    start = _starts(rng, n, radius)
    off = rng.uniform(-0.5 * side * radius, 0.5 * side * radius, (n, 2))
    goal = np.column_stack([start[:, :2] + off, rng.uniform(-math.pi, math.pi, n)])
    return start, goal


def point_targets(
    n: int, side: float, radius: float = RADIUS, seed: int | np.random.Generator = 0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Random starts (as in :func:`pose_pairs`) and points in a box of ``side`` radii around them.

    Parameters
    ----------
    n : int
        Number of start-point pairs.
    side : float
        Side of the point box (axis-aligned, centred on the start), in turning radii
        (``NEAR_SIDE`` or ``FAR_SIDE``).
    radius : float
        Turning radius (length).
    seed : int or numpy.random.Generator
        Seed or generator.

    Returns
    -------
    start : ndarray, shape (n, 3)
        (x, y, heading), global frame.
    point : ndarray, shape (n, 2)
        (x, y), global frame.
    """
    rng = np.random.default_rng(seed)
    start = _starts(rng, n, radius)
    point = start[:, :2] + rng.uniform(-0.5 * side * radius, 0.5 * side * radius, (n, 2))
    return start, point


# ------------------------------------------------------------------------------ timing


def _time_interleaved(
    jobs: dict[str, tuple[Callable[[], object], int]], repeats: int
) -> dict[str, Timing]:
    """Time ``repeats`` rounds of the ``jobs`` (name -> (callable, items per call)).

    Each job is called once untimed (warm-up), then the jobs are timed in turn, round by
    round, so that a change in machine load affects all of them alike. Garbage collection is
    off while timing, as in :mod:`timeit`.
    """
    times: dict[str, list[float]] = {name: [] for name in jobs}
    for fn, _ in jobs.values():
        fn()
    enabled = gc.isenabled()
    gc.disable()
    try:
        for _ in range(repeats):
            for name, (fn, _) in jobs.items():
                t0 = time.perf_counter()
                fn()
                times[name].append(time.perf_counter() - t0)
    finally:
        if enabled:
            gc.enable()
    out = {}
    for name, (_, n) in jobs.items():
        per = np.asarray(times[name]) / n * 1e9
        out[name] = Timing(float(per.min()), float(np.median(per)), int(n), int(repeats))
    return out


def _ompl_jobs(
    start: NDArray[np.float64], goal: NDArray[np.float64], radius: float
) -> tuple[Callable[[], object], Callable[[], object], list[list[float]]]:
    """OMPL per pair: (a) distance on prepared states, (b) set coordinates + distance.

    Returns the two callables and a list that holds (a)'s lengths after it has run.
    """
    from ompl import base as ob  # optional peer, imported only to be timed

    sp = ob.DubinsStateSpace(float(radius), False)
    dist = sp.distance
    rows = np.column_stack([start, goal]).tolist()  # Python floats, converted untimed
    pairs = []
    for x0, y0, h0, x1, y1, h1 in rows:
        a, b = sp.allocState(), sp.allocState()  # owned by the binding: never freed here
        a.setXY(x0, y0)
        a.setYaw(h0)
        b.setXY(x1, y1)
        b.setYaw(h1)
        pairs.append((a, b))
    a, b = sp.allocState(), sp.allocState()
    result: list[list[float]] = []

    def prepared() -> None:
        result[:] = [[dist(a_, b_) for a_, b_ in pairs]]

    def set_and_distance() -> None:
        out = []
        append = out.append
        set_a_xy, set_a_yaw, set_b_xy, set_b_yaw = a.setXY, a.setYaw, b.setXY, b.setYaw
        for x0, y0, h0, x1, y1, h1 in rows:
            set_a_xy(x0, y0)
            set_a_yaw(h0)
            set_b_xy(x1, y1)
            set_b_yaw(h1)
            append(dist(a, b))

    return prepared, set_and_distance, result


def _boundary_timing(n_vertices: int, repeats: int) -> tuple[Timing | None, str]:
    """Time ``reach.sets.reachable.reachable_boundary`` if it exists with the expected signature."""
    try:
        from reach.sets import reachable  # the layer above the kernels, timed if present
    except ImportError as exc:
        return None, f"not available (reach.sets.reachable: {exc})"
    fn = getattr(reachable, "reachable_boundary", None)
    if fn is None:
        return None, "not available (no reach.sets.reachable.reachable_boundary)"
    case = BOUNDARY_CASE
    args = (np.asarray(case["start"]), case["T"], case["speed"], case["turn_rate"])
    try:
        inspect.signature(fn).bind(*args, n_vertices=n_vertices)
        t = _time_interleaved({"b": (lambda: fn(*args, n_vertices=n_vertices), 1)}, repeats)["b"]
    except Exception as exc:  # noqa: BLE001 - a benchmark reports, it does not crash
        return None, f"not available ({type(exc).__name__}: {exc})"
    return t, "ok"


# ------------------------------------------------------------------------------ run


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


def _function_jobs(poses):
    """(plain, optimized) per value for :mod:`reach.dubins.vecmath`'s functions, each in a
    numba loop over the near pairs' offsets and headings: the C library's, and ours."""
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


def _optimization_jobs(poses, points, radius: float):
    """(plain, optimized) kernel calls per kept optimization, kind and case, with the
    outputs of ``length_to_pose`` (length) and ``length_to_point`` (length, heading):

    - *vectorized loop*: the same words one row at a time (``batches.redo`` over every row)
      against the vectorized loop (``batches.paths``), both on one thread;
    - *threads*: the vectorized loop on one thread against it split by ``in_threads``.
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
            prepared, set_and_distance, theirs = _ompl_jobs(so, go, radius)
            jobs[f"distance_{case}"] = (prepared, n_ompl)
            jobs[f"set_distance_{case}"] = (set_and_distance, n_ompl)
        t = _time_interleaved(jobs, repeats)
        ompl.update({k: v for k, v in t.items() if "distance" in k})
        ours.update({k: v for k, v in t.items() if "distance" not in k})
        if ompl_ok:
            diff = float(np.max(np.abs(length_to_pose(so, go, radius) - np.asarray(theirs[0]))))
            max_diff = diff if max_diff is None else max(max_diff, diff)
            del jobs, prepared, set_and_distance, theirs
    ours.update(_time_interleaved(
        {f"point_{c}_{threads}": (lambda c=c: length_to_point(*points[c], radius), n_point)
         for c in CASES}, repeats))
    jobs = {**_optimization_jobs(poses, points, radius), **_function_jobs(poses)}
    one_thread = {k: v for k, v in jobs.items() if not k[0].startswith("threads")}
    timed = _time_interleaved({k: v for k, v in jobs.items() if k not in one_thread}, repeats)
    try:
        numba.set_num_threads(1)
        timed.update(_time_interleaved(one_thread, repeats))
    finally:
        numba.set_num_threads(threads)
    optimizations = {key: (timed[(key, False)], timed[(key, True)])
                     for key, optimized in timed if optimized}
    try:
        numba.set_num_threads(1)
        ours.update(_time_interleaved(
            {**{f"pose_{c}_1": (lambda c=c: length_to_pose(*poses[c], radius), n_pose)
                for c in CASES},
             **{f"point_{c}_1": (lambda c=c: length_to_point(*points[c], radius), n_point)
                for c in CASES}}, repeats))
    finally:
        numba.set_num_threads(threads)
    boundary, status = _boundary_timing(n_vertices, repeats)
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
