"""validate's word-free check reports its misses: a row above its discretisation bound is
restarted from more generic starts and, still above it, is unresolved (listed by case, exit
status 1); a planted 1 % error of the disk closed form in one regime fails the run."""

from __future__ import annotations

import dataclasses
import json

import pytest

pytest.importorskip("casadi")

from experiments.present.validation import format_report, report_to_json  # noqa: E402
from experiments.studies.validate import BEATEN_TOL, run_validation  # noqa: E402
from experiments.studies.validate_checks import (  # noqa: E402
    BEATEN_GAP,
    IndependentSolve,
    beats_closed_form,
    wordfree_check,
)
from experiments.studies.validate_disk import (  # noqa: E402
    DiskSpec,
    disk_closed_form,
    disk_row,
    regime_of,
)
from ocp.solve import DEFAULT_MESH  # noqa: E402
from ocp.wordfree import DISCRETISATION_BOUND  # noqa: E402
from reach.dubins import solve_to_disk  # noqa: E402

# validate --n 100 --seed 7, disk row 16 (disk_near, a disk of 3 turning radii): the word-free
# search that aimed its starts at the centre only ended 51 % above the optimum, and passed
ROW_16 = dict(start=(6.4070400665793485, 17.951907360994547, -0.7741031907528995),
              centre=(5.801384697130209, 19.65999914735906), eps=1.589241102360075,
              speed=0.8, turn_rate=1.5)


def row_16(t_closed_factor: float) -> IndependentSolve:
    r = ROW_16
    R = r["speed"] / r["turn_rate"]
    t = float(solve_to_disk(r["start"], r["centre"], R, r["eps"]).length) / r["speed"]
    return wordfree_check(r["start"], r["centre"], R, r["speed"], t_closed_factor * t,
                          eps=r["eps"], seed=16)


def test_the_word_free_disk_search_finds_row_16():
    s = row_16(1.0)
    assert s.success and not s.restarted and not s.unresolved
    assert 0.0 <= s.gap <= DISCRETISATION_BOUND  # was +0.51


def test_a_closed_form_too_short_is_unresolved_after_a_restart():
    # 1 % below the truth: no path reaches the disk that fast, so the word-free search
    # lands 1 % above the claimed time, beyond its bound, before and after the restart;
    # the word-seeded check never flags a closed form that is too short (it is not beaten)
    s = row_16(0.99)
    assert s.restarted and s.unresolved
    assert s.first_gap == pytest.approx(1 / 0.99 - 1, rel=1e-6)
    assert s.gap == pytest.approx(1 / 0.99 - 1, rel=1e-6)


def test_a_closed_form_too_long_is_beaten_by_the_word_free_search():
    s = row_16(1.01)
    assert s.gap < BEATEN_GAP and not s.restarted and not s.unresolved


def test_beating_needs_more_than_the_endpoint_miss():
    assert beats_closed_form(1.0, 1.0 - 2e-6, 0.0, 1e-6)
    assert not beats_closed_form(1.0, 1.0 - 2e-6, 1.5e-6, 1e-6)  # it may end that short
    assert not beats_closed_form(1.0, float("nan"), 0.0, 1e-6)  # a failure beats nothing
    assert beats_closed_form(1.0, 0.5, float("nan"), 1e-6)


def test_a_disk_row_the_ocp_misses_by_its_endpoint_error_is_not_beaten():
    # validate --n 1000 --seed 7, case 286: a row of 0.0029 time units; the word-seeded OCP
    # came 1.16e-8 under the closed form with a path that ends 1.14e-8 short of the disk
    ds = DiskSpec(kind="disk_inside", draw="typical", role="defender", speed=1.0,
                  turn_rate=0.5, start=(-15.867200722826798, 11.72539690812204,
                                        2.120653160145766),
                  centre=(-15.874432197175967, 11.744398169535621), eps=0.017452087572571332)
    row = disk_row(ds, DEFAULT_MESH, disk_closed_form, BEATEN_TOL, independent=True,
                   n_intervals=80, seed=286)
    assert row.success and row.t_closed - row.t_ocp > BEATEN_TOL * row.t_closed
    assert not row.beaten and row.endpoint_error > 0
    assert not row.independent.unresolved and row.independent.gap >= BEATEN_GAP
    wrong = disk_row(ds, DEFAULT_MESH, lambda *a: 1.01 * disk_closed_form(*a), BEATEN_TOL,
                     independent=False, n_intervals=80, seed=286)
    assert wrong.beaten  # 1 % too long is still caught


def test_an_unresolved_row_alone_fails_the_run():
    rep = run_validation(1, seed=0, progress=False, independent=1, disk=0)  # one pose case
    assert not rep.bad and rep.independent.unresolved == ()
    missed = dataclasses.replace(rep.independent, unresolved=(0,))  # nothing else wrong
    assert dataclasses.replace(rep, independent=missed).bad
    assert dataclasses.replace(rep, disk_independent=missed).bad


def planted(factors: dict[str, float]):
    """The disk closed form, times ``factors[regime]`` in the regimes named (the regime as
    validate_disk names it: disk_far, disk_near, disk_inside)."""
    def closed(start, centre, radius, eps):
        return factors.get(regime_of(start, centre, radius, eps), 1.0) * disk_closed_form(
            start, centre, radius, eps)

    return closed


@pytest.mark.slow
def test_planted_disk_errors_fail_validate_through_the_word_free_check():
    # seed 0, cases 1-4: disk rows far, near, inside, near (case 0 is a pose)
    rep = run_validation(5, seed=0, progress=False, independent=None,
                         disk_closed_form=planted({"disk_near": 1.01, "disk_far": 0.99}))
    near = {c.index for c in rep.cases if c.disk and c.disk.spec.kind == "disk_near"}
    far = {c.index for c in rep.cases if c.disk and c.disk.spec.kind == "disk_far"}
    assert near and far, "this seed has no near or no far disk row: pick another"
    s = rep.disk_independent
    assert set(s.beaten) == near  # 1 % too long: the word-free search finds the shorter path
    assert set(s.unresolved) == far and set(s.restarted) >= far  # 1 % too short
    assert not far & {c.index for c in rep.disk_beaten}  # the word-seeded check cannot see it
    assert rep.bad  # validate's exit status 1
    assert not rep.closed_form_beaten and not rep.independent.unresolved
    text = format_report(rep)
    assert all(f"UNRESOLVED case {i} " in text for i in far)
    d = report_to_json(rep)
    json.dumps(d, allow_nan=False)
    assert d["disk"]["independent"]["unresolved"] == sorted(far)
    assert all(d["cases"][i]["disk"]["independent"]["unresolved"] for i in far)
