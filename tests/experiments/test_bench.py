"""The benchmark runs at tiny sizes and reports positive finite figures (no timing limits)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from experiments.present import bench_to_json, format_bench, to_json, to_text
from experiments.studies.bench import (
    FAR_SIDE,
    NEAR_SIDE,
    BenchReport,
    Timing,
    point_targets,
    pose_pairs,
    run_benchmarks,
)


@pytest.fixture(scope="module")
def report() -> BenchReport:
    return run_benchmarks(n_pose=2000, n_point=2000, n_vertices=50, repeats=1, seed=3)


def _positive_finite(name: str, v: float) -> None:
    assert isinstance(v, (int, float)), name
    assert math.isfinite(v) and v > 0, f"{name} = {v!r}"


def test_timings_positive_finite(report):
    n = report.threads
    keys = {f"{k}_{c}_{t}" for k in ("pose", "point") for c in ("near", "far") for t in (n, 1)}
    assert keys | {"pose_near_equal_heading"} <= set(report.ours)
    timings = list(report.ours.items()) + list(report.ompl.items()) + [
        (f"{k} {i}", t) for k, pair in report.optimizations.items() for i, t in enumerate(pair)]
    if report.boundary is not None:
        timings.append(("boundary", report.boundary))
    for name, t in timings:
        assert isinstance(t, Timing)
        _positive_finite(f"{name}.min_ns", t.min_ns)
        _positive_finite(f"{name}.median_ns", t.median_ns)
        assert t.min_ns <= t.median_ns
        assert t.repeats == 1


def test_sizes_threads_load(report):
    assert (report.n_pose, report.n_point, report.n_ompl, report.repeats) == (2000, 2000, 2000, 1)
    assert report.ours[f"pose_near_{report.threads}"].n == 2000
    assert report.ours["point_far_1"].n == 2000
    assert report.threads >= 1 and report.cpu_count >= 1
    for v in report.load_before + report.load_after:
        assert math.isfinite(v) and v >= 0


def test_ompl_figures_when_installed(report):
    pytest.importorskip("ompl")
    for case in ("near", "far"):
        for peer in ("distance", "set_distance"):
            for threads in (None, 1):
                _positive_finite(f"{peer}_{case}", report.speedup(peer, case, threads))
            _positive_finite(f"{peer}_{case} min", report.speedup(peer, case, stat="min"))
    # both sides computed the same lengths
    assert report.ompl_max_abs_diff is not None and report.ompl_max_abs_diff < 1e-6


def test_each_kept_optimization_has_a_gain(report):
    assert {f"{o}, {k} {c}" for o in ("vectorized loop", "threads") for k in ("pose", "point")
            for c in ("near", "far")} <= set(report.optimizations)
    for key, (plain, optimized) in report.optimizations.items():
        assert plain.n == optimized.n == 2000
        _positive_finite(key, report.gain(key))
        _positive_finite(key + " min", report.gain(key, "min"))


def test_boundary_reported_either_way(report):
    if report.boundary is None:
        assert report.boundary_status.startswith("not available")
    else:
        assert report.boundary_status == "ok"
        assert report.boundary.n == 1


def test_json_round_trips(report):
    data = json.loads(json.dumps(bench_to_json(report)))
    assert data["n_pose"] == 2000
    key = next(iter(report.optimizations))
    assert data["optimizations"][key]["gain"] == pytest.approx(report.gain(key))
    assert data["ours"]["pose_near_1"]["median_ns"] == report.ours["pose_near_1"].median_ns


def test_format_mentions_every_section(report):
    text = format_bench(report)
    assert to_text(report) == text and to_json(report) == bench_to_json(report)
    for needle in ("length_to_pose", "length_to_point", "boundary", "load average",
                   "numba threads", "1 thread", "kept optimizations", "vectorized loop, pose near",
                   "threads, point far"):
        assert needle in text


def test_distributions_seeded_and_bounded():
    s1, g1 = pose_pairs(500, NEAR_SIDE, 2.0, seed=7)
    s2, g2 = pose_pairs(500, NEAR_SIDE, 2.0, seed=7)
    np.testing.assert_array_equal(g1, g2)
    np.testing.assert_array_equal(s1, s2)
    assert np.all(np.abs(g1[:, :2] - s1[:, :2]) <= 0.5 * NEAR_SIDE * 2.0)
    assert np.all((g1[:, 2] >= -math.pi) & (g1[:, 2] < math.pi))
    s, p = point_targets(500, FAR_SIDE, 1.0, seed=1)
    assert p.shape == (500, 2) and s.shape == (500, 3)
    assert np.all(np.abs(p - s[:, :2]) <= 0.5 * FAR_SIDE)
    assert np.abs(p - s[:, :2]).max() > 0.25 * FAR_SIDE  # the far box is actually used


def test_invalid_sizes_rejected():
    with pytest.raises(ValueError, match="n_pose"):
        run_benchmarks(n_pose=0)


def test_kernel_version_recorded(report):
    assert len(report.kernels_sha1) == 12
    int(report.kernels_sha1, 16)
