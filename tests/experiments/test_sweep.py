"""Sweeps: grid, invalid points, resume after a kill, Dask LocalCluster gives the same table."""

from __future__ import annotations

import json
import math
import os
import shutil
import signal
import subprocess
import sys
import textwrap

import pytest
from testkit.waiting import wait_until

from experiments.studies.sweep import SweepSpec, evaluate_point, point_key, run_sweep

# a small grid, head-on reading only and no checks, so a point costs well under a second
SPEC = SweepSpec((("nu", (0.7, 0.8)), ("omega_D", (0.45, 0.5))), (("rho_A", 3.0),),
                 ("head-on",), checks=False)


def _table(res):
    return res.table.read_bytes()


def test_points_are_the_product_with_fixed_and_paper_values():
    pts = SPEC.points()
    assert len(pts) == 4
    assert {(p["nu"], p["omega_D"]) for p in pts} == {(0.7, 0.45), (0.7, 0.5), (0.8, 0.45),
                                                      (0.8, 0.5)}
    assert all(p["r_T"] == 10.0 and p["rho_A"] == 3.0 for p in pts)


def test_spec_rejects_unknown_and_duplicate_names():
    with pytest.raises(ValueError, match="unknown parameter 'speed'"):
        SweepSpec((("speed", (1.0,)),))
    with pytest.raises(ValueError, match="twice"):
        SweepSpec((("nu", (0.5,)),), (("nu", 0.6),))


def test_invalid_point_is_recorded_not_raised():
    rec = evaluate_point({**SPEC.points()[0], "nu": 1.2}, ("head-on",), checks=False)
    assert rec["status"] == "invalid"
    assert "nu must be < 1" in rec["reason"]


def test_point_record_matches_analyze():
    from reach.game.analysis import analyze
    from reach.params import GameParams

    p = SPEC.points()[3]
    rec = evaluate_point(p, ("head-on",), checks=False)
    res = analyze(GameParams(**p), "head-on")["head-on"]
    assert rec["status"] == "ok"
    assert rec["head-on.r_D_star"] == res.r_D
    assert rec["head-on.p2"] == res.p2


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep_local")
    return run_sweep(SPEC, out, workers=1)


def test_local_run_writes_table_manifest_and_points(local_run):
    assert local_run.n_points == 4 and local_run.n_computed == 4
    man = json.loads(local_run.manifest.read_text())
    assert man["spec"]["axes"] == {"nu": [0.7, 0.8], "omega_D": [0.45, 0.5]}
    assert len(list((local_run.out_dir / "points").glob("*.json"))) == 4
    assert local_run.table.stat().st_size > 0


def test_rerun_reuses_every_point(local_run):
    again = run_sweep(SPEC, local_run.out_dir, workers=1)
    assert again.n_computed == 0 and again.n_reused == 4
    assert _table(again) == _table(local_run)


def test_points_written_under_the_old_field_name_are_computed_again(local_run, tmp_path):
    """A point file from before the rename (the capture circle's radius under
    ``<reading>.capture_radius``, the name of eps, in the plain records of that time) is not
    reused: the point is computed again under the new name, never kept as a second column
    that a heatmap would call the capture radius."""
    out = tmp_path / "old_sweep"
    shutil.copytree(local_run.out_dir, out)
    files = sorted((out / "points").glob("*.json"))
    for f, row in zip(files, local_run.rows, strict=True):
        rec = dict(row)
        rec["head-on.capture_radius"] = rec.pop("head-on.capture_circle_radius")
        f.write_text(json.dumps(rec))
    res = run_sweep(SPEC, out, workers=1)
    assert res.n_reused == 0 and res.n_computed == 4
    assert _table(res) == _table(local_run)  # the same fields and values
    columns = {k for r in res.rows for k in r}  # the table's columns
    assert "head-on.capture_circle_radius" in columns and "head-on.capture_radius" not in columns


def test_interrupted_sweep_resumes_to_the_same_table(local_run, tmp_path):
    """Kill a sweep after its first point lands; the rerun finishes with the same table."""
    out = tmp_path / "sweep_killed"
    script = textwrap.dedent(f"""
        from experiments.studies.sweep import SweepSpec, run_sweep
        spec = SweepSpec({SPEC.axes!r}, {SPEC.fixed!r}, {SPEC.readings!r}, checks=False)
        run_sweep(spec, {str(out)!r}, workers=1)
    """)
    proc = subprocess.Popen([sys.executable, "-c", script], start_new_session=True)
    pts = out / "points"

    def finished():  # not atomic_write's temporary ".<key>.XXXX.json", which * also matches
        return [p for p in pts.glob("*.json") if not p.name.startswith(".")] if pts.exists() else []

    wait_until(finished, "the first finished point", while_alive=lambda: proc.poll() is None)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done = finished()
    assert 1 <= len(done) < 4, "the kill should land mid-sweep"
    for f in done:  # every finished point is complete JSON (atomic writes)
        json.loads(f.read_text())
    res = run_sweep(SPEC, out, workers=1)
    assert res.n_reused == len(done) and res.n_computed == 4 - len(done)
    assert _table(res) == _table(local_run)


@pytest.mark.slow
def test_dask_local_cluster_gives_identical_numbers(local_run, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        res = run_sweep(SPEC, tmp_path / "sweep_dask", scheduler=cluster.scheduler_address)
    assert res.n_computed == 4
    assert res.rows == local_run.rows


def test_point_keys_are_stable_and_distinct():
    pts = SPEC.points()
    keys = {point_key(p, ("head-on",), False) for p in pts}
    assert len(keys) == 4
    assert point_key(pts[0], ("head-on",), False) != point_key(pts[0], ("head-on",), True)


def test_process_workers_survive_a_parent_that_used_the_parallel_kernels(tmp_path):
    """GNU OpenMP does not survive fork(): workers must be spawned, not forked."""
    import numpy as np

    from reach.dubins import length_to_point

    length_to_point((0.0, 0.0, 0.0), np.random.default_rng(0).uniform(-5, 5, (50_000, 2)), 1.0)
    spec = SweepSpec((("nu", (0.7, 0.8)),), (), ("head-on",), checks=False)
    res = run_sweep(spec, tmp_path / "sweep_spawn", workers=2)
    assert res.n_computed == 2 and all(r["status"] == "ok" for r in res.rows)


def test_a_holonomic_sweep_stores_its_infinite_turn_rates_and_resumes(tmp_path):
    """omega = inf (a holonomic agent) is a fixed value JSON cannot hold as a number: the
    manifest spells it "inf" (as a params file does), and a rerun reuses every point."""
    from reach.game.analysis import analyze
    from reach.params import GameParams

    spec = SweepSpec((("nu", (0.7, 0.8)),), (("omega_A", math.inf), ("omega_D", math.inf)),
                     ("head-on",), checks=False)
    first = run_sweep(spec, tmp_path, workers=1)
    manifest = json.loads(first.manifest.read_text())
    assert manifest["spec"]["fixed"] == {"omega_A": "inf", "omega_D": "inf"}
    again = run_sweep(spec, tmp_path, workers=1)
    assert (again.n_computed, again.n_reused) == (0, 2) and _table(again) == _table(first)
    p = spec.points()[1]
    assert first.rows[1]["head-on.r_D_star"] == analyze(GameParams(**p), "head-on")[
        "head-on"].r_D
