"""The benchmarks' reports as text tables and JSON-ready data:
:class:`~experiments.studies.bench.BenchReport` (``dubins-defense bench``) and
:class:`~experiments.studies.bench_certify.CertifyBench` (``bench --certify``).

Reads the reports only; recomputes nothing but the ratios the reports define (speed-ups,
gains, medians of the timed repeats). Times per item in ns, wall times in s.
"""

from __future__ import annotations

import dataclasses
import statistics

from experiments.studies.bench import BenchReport
from experiments.studies.bench_certify import KEEP_GAIN, CertifyBench
from experiments.studies.bench_inputs import CASES, FAR_SIDE, NEAR_SIDE, START_SIDE
from experiments.studies.bench_peers import BOUNDARY_CASE
from experiments.studies.bench_timing import Timing

__all__ = ["PRESENTS", "bench_to_json", "certify_bench_to_json", "format_bench",
           "format_certify_bench"]


def _ns(t: Timing | None) -> str:
    return f"{'n/a':>8}" if t is None else f"{t.median_ns:8.1f}"


def _x(v: float | None) -> str:
    return f"{'n/a':>8}" if v is None else f"{v:7.1f}x"


def format_bench(report: BenchReport) -> str:
    """The report as a plain-text table (median times per item over the repeats, ns).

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
    n = r.threads
    load = ", ".join(f"{v:.2f}" for v in r.load_before)
    load2 = ", ".join(f"{v:.2f}" for v in r.load_after)
    lines = [
        f"dubins-defense benchmark (one run; median ns per item over {r.repeats} repeats)",
        f"machine: {r.cpu_count} CPUs, numba threads {n}; load average (1/5/15 min) "
        f"before {load}, after {load2}; kernels sha1 {r.kernels_sha1}",
        f"R = {r.radius:g}; starts uniform in a {START_SIDE:g}R square, headings uniform; "
        f"goals/points uniform in a square of side {NEAR_SIDE:g}R (near) or "
        f"{FAR_SIDE:g}R (far) around the start",
        "",
        f"fixed heading: length_to_pose, {r.n_pose} pairs; OMPL per pair on {r.n_ompl}",
        f"  {'':28}{f'{n} threads':>10}{'1 thread':>10}",
    ]
    for case in CASES:
        lines += [
            f"  {case + ' ours':28}  {_ns(r.ours[f'pose_{case}_{n}'])}  "
            f"{_ns(r.ours[f'pose_{case}_1'])}",
            f"  {case + ' OMPL (a) distance':28}  {_ns(r.ompl.get(f'distance_{case}'))}",
            f"  {case + ' OMPL (b) set + distance':28}  "
            f"{_ns(r.ompl.get(f'set_distance_{case}'))}",
            f"  {case + ' ours vs (a)':28}  {_x(r.speedup('distance', case))}  "
            f"{_x(r.speedup('distance', case, 1))}",
            f"  {case + ' ours vs (b)':28}  {_x(r.speedup('set_distance', case))}  "
            f"{_x(r.speedup('set_distance', case, 1))}",
        ]
    if r.ompl_max_abs_diff is not None:
        lines.append(f"  max |ours - OMPL| on the subsamples: {r.ompl_max_abs_diff:.3g}")
    lines += [
        f"  {'near, goal heading = start':28}  {_ns(r.ours['pose_near_equal_heading'])}",
        "",
        f"free heading: length_to_point, {r.n_point} points",
        f"  {'':28}{f'{n} threads':>10}{'1 thread':>10}",
    ]
    for case in CASES:
        lines.append(f"  {case:28}  {_ns(r.ours[f'point_{case}_{n}'])}  "
                     f"{_ns(r.ours[f'point_{case}_1'])}")
    lines += ["", "kept optimizations (kernel calls; vectorized loop: 1 thread; threads: 1 "
              f"against {n}; function: the C library's against reach.dubins.vecmath's, per "
              "value, 1 thread): plain, optimized, gain"]
    for key in r.optimizations:
        plain, optimized = r.optimizations[key]
        lines.append(f"  {key:28}  {_ns(plain)}  {_ns(optimized)}  {_x(r.gain(key))}"
                     + _under_keep_gain(r.gain(key)))
    lines += [
        "",
        f"reachable-set boundary, {r.n_vertices} vertices requested: "
        f"start {BOUNDARY_CASE['start']}, T {BOUNDARY_CASE['T']:g}, "
        f"speed {BOUNDARY_CASE['speed']:g}, turn rate {BOUNDARY_CASE['turn_rate']:g}",
        f"  {r.boundary_status}" if r.boundary is None else
        f"  per call: median {r.boundary.median_ns * 1e-6:.3f} ms",
    ]
    return "\n".join(lines)


def bench_to_json(report: BenchReport) -> dict:
    """The report as JSON-ready nested dicts (timings as {min_ns, median_ns, n, repeats}).

    Parameters
    ----------
    report : BenchReport
        A finished run (:func:`run_benchmarks`).

    Returns
    -------
    dict
        Every field of the report, and per kept optimization its plain and optimized
        timings, the gain (plain time / optimized time) and ``under_keep_gain`` (the gain is
        below :data:`~experiments.studies.bench_certify.KEEP_GAIN`).
    """
    out = dataclasses.asdict(report)
    out["optimizations"] = {k: {"plain": dataclasses.asdict(p), "optimized": dataclasses.asdict(o),
                                "gain": report.gain(k),
                                "under_keep_gain": report.gain(k) < KEEP_GAIN}
                            for k, (p, o) in report.optimizations.items()}
    return out


def format_certify_bench(bench: CertifyBench) -> str:
    """The timings as a table: median seconds, the baseline's and the ratio.

    Parameters
    ----------
    bench : CertifyBench

    Returns
    -------
    str
    """
    def med(v):
        return statistics.median(v)

    lo = ", ".join(f"{v:.2f}" for v in bench.load_before)
    hi = ", ".join(f"{v:.2f}" for v in bench.load_after)
    lines = [f"certified answers: median wall seconds per call; load average before {lo}, "
             f"after {hi}"]
    if bench.baseline is not None:
        lines.append(f"baseline: {bench.baseline_dir} (same workloads, interleaved)")
    lines.append(f"  {'workload':52}{'ours':>9}" + (f"{'baseline':>10}{'ratio':>8}"
                                                    if bench.baseline is not None else ""))
    for name, ts in bench.ours.items():
        if name.startswith("["):
            continue
        row = f"  {name:52}{med(ts):9.3f}"
        if bench.baseline is not None and name in bench.baseline:
            b = med(bench.baseline[name])
            row += f"{b:10.3f}{b / med(ts):7.2f}x"
        lines.append(row)
    lines.append("kept optimizations, each against itself switched off (same run):")
    for name, a, b in bench.kept_pairs():
        lines.append(f"  {name:26} {a:8.3f} s -> {b:8.3f} s  {a / b:5.2f}x"
                     + _under_keep_gain(a / b))
    return "\n".join(lines)


def _under_keep_gain(gain: float) -> str:
    """The mark of a kept optimization measured below :data:`KEEP_GAIN` (house rule)."""
    return f"  UNDER {KEEP_GAIN:g}x: does not earn its keep in this run" if gain < KEEP_GAIN else ""


def certify_bench_to_json(bench: CertifyBench) -> dict:
    """The timings as JSON-ready data: every field, and the medians per workload.

    Parameters
    ----------
    bench : CertifyBench
        From :func:`~experiments.studies.bench_certify.run_certify_bench`.

    Returns
    -------
    dict
        ``ours`` and ``baseline`` (seconds per repeat, by workload), ``baseline_dir``, the
        load averages, ``median`` / ``baseline_median`` (seconds, by workload), ``gains``
        (:meth:`~experiments.studies.bench_certify.CertifyBench.gains`) and
        ``under_keep_gain``, the kept optimizations measured below
        :data:`~experiments.studies.bench_certify.KEEP_GAIN`.
    """
    out = dataclasses.asdict(bench)
    out["median"] = {k: statistics.median(v) for k, v in bench.ours.items()}
    out["gains"] = bench.gains()
    out["under_keep_gain"] = sorted(k for k, g in out["gains"].items() if g < KEEP_GAIN)
    out["baseline_median"] = (None if bench.baseline is None else
                              {k: statistics.median(v) for k, v in bench.baseline.items()})
    return out


PRESENTS = ((BenchReport, bench_to_json, format_bench),
            (CertifyBench, certify_bench_to_json, format_certify_bench))
"""The result types this module presents, with their JSON and text functions."""
