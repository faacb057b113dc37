"""Throughput of the closed-form Dubins core against OMPL, all figures from one run.

Run as ``python -m experiments.studies.bench [--quick]`` (``--quick``: 10^5 pairs and points).
Every figure is measured in the same process, one after the other, so the ratios compare
runs under the same machine load; the load average (:func:`os.getloadavg`) is recorded
before and after so a reader can judge the noise.

What is measured (times per pair / point / call, in ns unless stated):

- **Fixed heading** (:func:`reach.dubins.length_to_pose`): seeded random pose pairs in two
  distributions, *near* and *far* (see :func:`pose_pairs`), through the public batched API
  (argument checks and broadcasting included) after a warm-up call that compiles the
  kernels. The peer is OMPL's ``DubinsStateSpace(R, False)`` (forward, non-symmetric)
  called once per pair from Python on a subsample of the same pairs: (a) ``sp.distance(a, b)``
  on states prepared beforehand (the peer's best case), and (b) ``setXY`` / ``setYaw`` on two
  states followed by ``sp.distance`` (what a user with arrays of poses pays per pair). Both
  include the Python loop, which is the only way OMPL's Python binding can be called.
  Also ours on the near pairs with each goal heading set to its start's (structured
  inputs with b = 0: the CCC gate's degenerate turn, which these must not pay for).
- **Free heading** (:func:`reach.dubins.length_to_point`): random points, near and far.
- **Lane kernels vs the scalar kernels** (baseline): the kernels behind the two figures
  above (:mod:`reach.dubins.lanes`, every word branch-free, vectorized) against the pruned
  scalar kernels they replaced (:func:`reach.dubins.kernels.pose_length_batch`,
  :func:`reach.dubins.kernels.point_batch`), called directly on the same flat arrays (no input
  checks), interleaved; both give the same numbers bit for bit (tested).
- **Reachable-set boundary** (``reach.sets.reachable.reachable_boundary``), if that module and
  function exist with the expected signature; otherwise reported as not available.
- **Threads**: ``numba.get_num_threads()``, and the near pose and point figures again with
  ``numba.set_num_threads(1)``.

Timings are the minimum and median over ``repeats`` timed calls, after one untimed warm-up
call each (garbage collection off, as in :mod:`timeit`). Ours and the peer's calls on the
same pairs are interleaved round by round, so a change in load hits both sides of a ratio.
"""

from __future__ import annotations

import gc
import hashlib
import inspect
import math
import os
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

__all__ = [
    "FAR_SIDE",
    "NEAR_SIDE",
    "QUICK_SIZES",
    "BenchReport",
    "Timing",
    "format_bench",
    "main",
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

    @property
    def min_s(self) -> float:
        """Minimum time of one whole call, in seconds."""
        return self.min_ns * self.n * 1e-9

    @property
    def median_s(self) -> float:
        """Median time of one whole call, in seconds."""
        return self.median_ns * self.n * 1e-9


@dataclass(frozen=True)
class BenchReport:
    """All figures of one benchmark run (see the module docstring for what each one is).

    Attributes
    ----------
    n_pose, n_point, n_ompl, n_vertices, repeats, seed : int
        Sizes and seed the run used; ``n_ompl`` is the OMPL subsample.
    radius : float
        Turning radius (length).
    threads : int
        ``numba.get_num_threads()`` for the multi-threaded figures.
    cpu_count : int
        ``os.cpu_count()``.
    load_before, load_after : tuple of float
        ``os.getloadavg()`` (1, 5, 15 min) before and after the measurements.
    pose_near, pose_far : Timing
        ``length_to_pose`` per pair.
    point_near, point_far : Timing
        ``length_to_point`` per point.
    pose_near_1thread, point_near_1thread : Timing
        The same near figures with one numba thread.
    pose_near_equal_heading : Timing
        ``length_to_pose`` on the near pairs with each goal heading set to its start's
        (b = 0: structured inputs, near the degenerate configurations of the CCC gate).
    ompl_distance_near, ompl_distance_far : Timing or None
        OMPL ``sp.distance`` on prepared states, per pair (None if OMPL is not installed).
    ompl_set_distance_near, ompl_set_distance_far : Timing or None
        OMPL: set the six coordinates, then ``sp.distance``, per pair.
    ompl_max_abs_diff : float or None
        Largest |ours - OMPL| over both subsamples (length): shows both computed the same.
    kernel_pose_scalar_near, kernel_pose_lanes_near, kernel_pose_scalar_far,
    kernel_pose_lanes_far, kernel_point_scalar_near, kernel_point_lanes_near,
    kernel_point_scalar_far, kernel_point_lanes_far : Timing
        Kernel calls without input checks: the scalar (pruned) kernels and the lane
        kernels, per pair / point, with ``threads`` numba threads.
    boundary : Timing or None
        ``reachable_boundary`` per call (``n`` = 1), None if not available.
    boundary_status : str
        "ok", or why the boundary was not timed.
    boundary_vertices : int or None
        Number of vertices the boundary call returned.
    kernels_sha1 : str
        First 12 hex digits of the SHA-1 of ``reach/_kernels.py`` and
        ``reach/_lanes.py`` together, as measured (the kernels change; this says which
        version the figures belong to).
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
    pose_near: Timing
    pose_far: Timing
    point_near: Timing
    point_far: Timing
    pose_near_1thread: Timing
    point_near_1thread: Timing
    pose_near_equal_heading: Timing
    ompl_distance_near: Timing | None
    ompl_distance_far: Timing | None
    ompl_set_distance_near: Timing | None
    ompl_set_distance_far: Timing | None
    ompl_max_abs_diff: float | None
    kernel_pose_scalar_near: Timing
    kernel_pose_lanes_near: Timing
    kernel_pose_scalar_far: Timing
    kernel_pose_lanes_far: Timing
    kernel_point_scalar_near: Timing
    kernel_point_lanes_near: Timing
    kernel_point_scalar_far: Timing
    kernel_point_lanes_far: Timing
    boundary: Timing | None
    boundary_status: str
    boundary_vertices: int | None
    kernels_sha1: str

    def speedup(self, peer: str, case: str = "near", stat: str = "median") -> float | None:
        """Peer time / our time per pair.

        Parameters
        ----------
        peer : {"distance", "set_distance"}
            OMPL variant (a) or (b).
        case : {"near", "far"}
            Pose distribution.
        stat : {"median", "min"}
            Which statistic of both timings to compare.

        Returns
        -------
        float or None
            The ratio, None if OMPL was not measured.
        """
        theirs = getattr(self, f"ompl_{peer}_{case}")
        if theirs is None:
            return None
        ours = getattr(self, f"pose_{case}")
        return getattr(theirs, f"{stat}_ns") / getattr(ours, f"{stat}_ns")

    def lanes_speedup(self, kind: str, case: str = "near", stat: str = "median") -> float:
        """Scalar kernel time / lane kernel time per item, ``kind`` "pose" or "point"."""
        scalar = getattr(self, f"kernel_{kind}_scalar_{case}")
        lanes = getattr(self, f"kernel_{kind}_lanes_{case}")
        return getattr(scalar, f"{stat}_ns") / getattr(lanes, f"{stat}_ns")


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

    Returns
    -------
    start : ndarray, shape (n, 3)
    point : ndarray, shape (n, 2)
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
    from ompl import base as ob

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


def _boundary_timing(n_vertices: int, repeats: int) -> tuple[Timing | None, str, int | None]:
    """Time ``reach.sets.reachable.reachable_boundary`` if it exists with the expected signature."""
    try:
        from reach.sets import reachable
    except ImportError as exc:
        return None, f"not available (reach.sets.reachable: {exc})", None
    fn = getattr(reachable, "reachable_boundary", None)
    if fn is None:
        return None, "not available (no reach.sets.reachable.reachable_boundary)", None
    case = BOUNDARY_CASE
    args = (np.asarray(case["start"]), case["T"], case["speed"], case["turn_rate"])
    try:
        inspect.signature(fn).bind(*args, n_vertices=n_vertices)
    except (TypeError, ValueError) as exc:
        return None, f"not available (signature {inspect.signature(fn)}: {exc})", None
    try:
        out = fn(*args, n_vertices=n_vertices)
        t = _time_interleaved({"b": (lambda: fn(*args, n_vertices=n_vertices), 1)}, repeats)["b"]
    except Exception as exc:  # noqa: BLE001 - a benchmark reports, it does not crash
        return None, f"not available (call failed: {type(exc).__name__}: {exc})", None
    vertices = getattr(out, "vertices", out)
    try:
        n_out = int(np.shape(vertices)[0])
    except (IndexError, TypeError):
        n_out = None
    return t, "ok", n_out


# ------------------------------------------------------------------------------ run


def _kernel_jobs(
    case: str, poses, points, radius: float
) -> dict[str, tuple[Callable[[], object], int]]:
    """The scalar and lane kernels on one distribution's (``case``) flat arrays."""
    from reach.dubins import kernels as _kernels
    from reach.dubins import lanes as _lanes

    s, g = poses
    sp, p = points
    n, m = len(s), len(sp)
    r, rp = np.full(n, radius), np.full(m, radius)
    out = np.empty(n)
    outs = (np.empty(m), np.empty(m), np.empty(m, np.int64), np.empty((m, 2)))
    return {
        f"kernel_pose_scalar_{case}": (lambda: _kernels.pose_length_batch(s, g, r, out), n),
        f"kernel_pose_lanes_{case}": (lambda: _lanes.pose_length_lanes(s, g, r, out), n),
        f"kernel_point_scalar_{case}": (lambda: _kernels.point_batch(sp, p, rp, *outs), m),
        f"kernel_point_lanes_{case}": (lambda: _lanes.point_lanes(sp, p, rp, *outs), m),
    }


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
    import numba

    from reach.dubins import kernels as _kernels
    from reach.dubins import lanes as _lanes
    from reach.dubins import length_to_point, length_to_pose

    for name, v in (("n_pose", n_pose), ("n_point", n_point), ("n_vertices", n_vertices),
                    ("repeats", repeats)):
        if int(v) != v or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
    radius = RADIUS
    load_before = os.getloadavg()
    _kernels.warmup()  # compile (or load from the cache) before anything is timed
    ss = np.random.SeedSequence(seed).spawn(4)
    poses = {
        "near": pose_pairs(n_pose, NEAR_SIDE, radius, np.random.default_rng(ss[0])),
        "far": pose_pairs(n_pose, FAR_SIDE, radius, np.random.default_rng(ss[1])),
    }
    points = {
        "near": point_targets(n_point, NEAR_SIDE, radius, np.random.default_rng(ss[2])),
        "far": point_targets(n_point, FAR_SIDE, radius, np.random.default_rng(ss[3])),
    }

    def pose_fn(case: str) -> Callable[[], object]:
        s, g = poses[case]
        return lambda: length_to_pose(s, g, radius)

    s, g = poses["near"]
    g_equal = np.column_stack([g[:, :2], s[:, 2]])

    def point_fn(case: str) -> Callable[[], object]:
        s, p = points[case]
        return lambda: length_to_point(s, p, radius)

    try:
        import ompl.base  # noqa: F401
    except ImportError:
        ompl_ok = False
    else:
        ompl_ok = True
    n_ompl = min(n_pose, OMPL_SUBSAMPLE)
    t: dict[str, Timing | None] = {}
    max_diff: float | None = None
    for case in ("near", "far"):  # ours and the peer interleaved, round by round
        jobs = {f"pose_{case}": (pose_fn(case), n_pose)}
        if case == "near":
            jobs["pose_near_equal_heading"] = (
                lambda: length_to_pose(poses["near"][0], g_equal, radius), n_pose)
        if ompl_ok:
            s, g = (a[:n_ompl] for a in poses[case])
            prepared, set_and_distance, theirs = _ompl_jobs(s, g, radius)
            jobs[f"ompl_distance_{case}"] = (prepared, n_ompl)
            jobs[f"ompl_set_distance_{case}"] = (set_and_distance, n_ompl)
        else:
            t[f"ompl_distance_{case}"] = t[f"ompl_set_distance_{case}"] = None
        t.update(_time_interleaved(jobs, repeats))
        if ompl_ok:
            diff = float(np.max(np.abs(length_to_pose(s, g, radius) - np.asarray(theirs[0]))))
            max_diff = diff if max_diff is None else max(max_diff, diff)
            del jobs, prepared, set_and_distance, theirs
    t.update(_time_interleaved(
        {f"point_{case}": (point_fn(case), n_point) for case in ("near", "far")}, repeats
    ))
    for case in ("near", "far"):
        t.update(_time_interleaved(_kernel_jobs(case, poses[case], points[case], radius), repeats))
    threads = numba.get_num_threads()
    try:
        numba.set_num_threads(1)
        t.update(_time_interleaved(
            {"pose_near_1thread": (pose_fn("near"), n_pose),
             "point_near_1thread": (point_fn("near"), n_point)}, repeats
        ))
    finally:
        numba.set_num_threads(threads)

    boundary, status, n_out = _boundary_timing(n_vertices, repeats)
    load_after = os.getloadavg()
    return BenchReport(
        n_pose=int(n_pose),
        n_point=int(n_point),
        n_ompl=int(n_ompl),
        n_vertices=int(n_vertices),
        repeats=int(repeats),
        seed=int(seed),
        radius=radius,
        threads=int(threads),
        cpu_count=int(os.cpu_count() or 0),
        load_before=tuple(float(v) for v in load_before),
        load_after=tuple(float(v) for v in load_after),
        pose_near=t["pose_near"],
        pose_far=t["pose_far"],
        point_near=t["point_near"],
        point_far=t["point_far"],
        pose_near_1thread=t["pose_near_1thread"],
        point_near_1thread=t["point_near_1thread"],
        pose_near_equal_heading=t["pose_near_equal_heading"],
        ompl_distance_near=t["ompl_distance_near"],
        ompl_distance_far=t["ompl_distance_far"],
        ompl_set_distance_near=t["ompl_set_distance_near"],
        ompl_set_distance_far=t["ompl_set_distance_far"],
        ompl_max_abs_diff=max_diff,
        **{k: v for k, v in t.items() if k.startswith("kernel_")},
        boundary=boundary,
        boundary_status=status,
        boundary_vertices=n_out,
        kernels_sha1=hashlib.sha1(b"".join(
            Path(m.__file__).read_bytes() for m in (_kernels, _lanes))).hexdigest()[:12],
    )


# ------------------------------------------------------------------------------ output


def _ns(t: Timing | None) -> str:
    if t is None:
        return f"{'not available':>24}"
    return f"{t.min_ns:10.1f} {t.median_ns:10.1f} ns"


def _ratio(report: BenchReport, peer: str, case: str) -> str:
    lo = report.speedup(peer, case, "min")
    med = report.speedup(peer, case, "median")
    if lo is None or med is None:
        return "n/a"
    return f"{med:6.1f}x (median)  {lo:6.1f}x (min)"


def format_bench(report: BenchReport) -> str:
    """The report as a plain-text table (times per item: min, median over the repeats).

    Parameters
    ----------
    report : BenchReport
        From :func:`run_benchmarks`.

    Returns
    -------
    str
        Several lines, no trailing newline.
    """
    r = report
    load = ", ".join(f"{v:.2f}" for v in r.load_before)
    load2 = ", ".join(f"{v:.2f}" for v in r.load_after)
    lines = [
        "dubins-defense benchmark (one run; per-item times, min and median over "
        f"{r.repeats} repeats)",
        f"machine: {r.cpu_count} CPUs, numba threads {r.threads}; load average (1/5/15 min) "
        f"before {load}, after {load2}; kernels sha1 {r.kernels_sha1}",
        f"R = {r.radius:g}; starts uniform in a {START_SIDE:g}R square, headings uniform; "
        f"goals/points uniform in a square of side {NEAR_SIDE:g}R (near) or "
        f"{FAR_SIDE:g}R (far) around the start",
        "",
        f"fixed heading: length_to_pose, {r.n_pose} pairs;  OMPL per pair on {r.n_ompl}",
        f"{'':36}{'min':>10} {'median':>10}",
    ]
    for case in ("near", "far"):
        lines += [
            f"  {case + ' ours':34}{_ns(getattr(r, f'pose_{case}'))}",
            f"  {case + ' OMPL (a) distance only':34}"
            f"{_ns(getattr(r, f'ompl_distance_{case}'))}",
            f"  {case + ' OMPL (b) set 6 coords + dist':34}"
            f"{_ns(getattr(r, f'ompl_set_distance_{case}'))}",
            f"  {case + ' ratio ours vs (a)':34}{_ratio(r, 'distance', case)}",
            f"  {case + ' ratio ours vs (b)':34}{_ratio(r, 'set_distance', case)}",
        ]
    if r.ompl_max_abs_diff is not None:
        lines.append(f"  max |ours - OMPL| on the subsamples: {r.ompl_max_abs_diff:.3g}")
    lines += [
        f"  {'near ours, goal heading = start':34}{_ns(r.pose_near_equal_heading)}",
        f"  {'near ours, 1 thread':34}{_ns(r.pose_near_1thread)}",
        "",
        f"free heading: length_to_point, {r.n_point} points (target <= 100 ns)",
        f"  {'near':34}{_ns(r.point_near)}",
        f"  {'far':34}{_ns(r.point_far)}",
        f"  {'near, 1 thread':34}{_ns(r.point_near_1thread)}",
        "",
        f"lane kernels vs the scalar kernels they replaced (kernel calls, no input checks, "
        f"{r.threads} threads)",
    ]
    for kind in ("pose", "point"):
        for case in ("near", "far"):
            lines += [
                f"  {f'{kind} {case} scalar':34}{_ns(getattr(r, f'kernel_{kind}_scalar_{case}'))}",
                f"  {f'{kind} {case} lanes':34}{_ns(getattr(r, f'kernel_{kind}_lanes_{case}'))}",
                f"  {f'{kind} {case} ratio scalar / lanes':34}"
                f"{r.lanes_speedup(kind, case):6.1f}x (median)  "
                f"{r.lanes_speedup(kind, case, 'min'):6.1f}x (min)",
            ]
    lines += [
        "",
        f"reachable-set boundary, {r.n_vertices} vertices requested (target < 10 ms): "
        f"start {BOUNDARY_CASE['start']}, T {BOUNDARY_CASE['T']:g}, "
        f"speed {BOUNDARY_CASE['speed']:g}, turn rate {BOUNDARY_CASE['turn_rate']:g}",
    ]
    if r.boundary is None:
        lines.append(f"  {r.boundary_status}")
    else:
        got = "" if r.boundary_vertices is None else f" ({r.boundary_vertices} vertices)"
        lines.append(
            f"  per call{got}: min {r.boundary.min_ns * 1e-6:.3f} ms, "
            f"median {r.boundary.median_ns * 1e-6:.3f} ms"
        )
    return "\n".join(lines)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the benchmark and print it; ``argv`` is empty or ``["--quick"]`` (10^5 sizes).

    Returns
    -------
    int
        0, or 2 for an unknown argument (reported on one line on stderr).
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    unknown = [a for a in argv if a != "--quick"]
    if unknown:
        print(f"experiments.studies.bench: error: unknown argument {unknown[0]!r} "
              "(usage: python -m experiments.studies.bench [--quick])", file=sys.stderr)
        return 2
    sizes = QUICK_SIZES if "--quick" in argv else {}
    print(format_bench(run_benchmarks(**sizes)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
