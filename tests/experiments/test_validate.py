"""validate: the word-seeded check on every kind, the independent check, the knock-out
study, a closed form that is wrong, bad input, the words of --help."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pytest
from testkit.cli import run_cli

pytest.importorskip("casadi")

from experiments.cli import build_parser  # noqa: E402
from experiments.present import to_json, to_text  # noqa: E402
from experiments.present.validation import format_report, report_to_json  # noqa: E402
from experiments.studies.validate import (  # noqa: E402
    DEFAULT_INDEPENDENT,
    KINDS,
    closed_form,
    run_validation,
)
from experiments.studies.validate_cases import case_kind, make_case_spec  # noqa: E402
from experiments.studies.validate_disk import (  # noqa: E402
    DISK_DRAWS,
    DISK_KINDS,
    disk_closed_form,
)
from experiments.studies.validate_report import write_csv  # noqa: E402
from experiments.studies.validate_sets import SETS_CHECK, trace_sets_on_ocp  # noqa: E402
from ocp.words import point_seeds, pose_seeds  # noqa: E402

REMOVED = {"LS", "RSR"}  # one point word and one pose word


def without_a_word(start, target, radius):
    """The closed form with one word removed from its candidates: where that word is
    optimal, the best of the other words (every word's path from ocp.words)."""
    length, word = closed_form(start, target, radius)
    if word not in REMOVED:
        return length, word
    seeds = (pose_seeds if len(target) == 3 else point_seeds)(
        np.asarray(start, float), np.asarray(target, float), radius)
    others = [(sd.path.length, sd.path.word) for sd in seeds if sd.path.word not in REMOVED]
    return min(others)


def test_small_validation_run(tmp_path):
    rep = run_validation(len(KINDS), seed=5, progress=False, independent=0)
    assert set(rep.per_kind) == set(KINDS)
    assert not rep.ocp_failures and not rep.closed_form_beaten
    assert rep.max_rel_err <= 1e-5 and rep.independent is None
    d = report_to_json(rep)
    assert {"cases", "max_rel_err", "median_rel_err", "closed_form_beaten", "ocp_failures",
            "per_kind"} <= set(d)
    json.dumps(d, allow_nan=False)
    assert "dominance_boundary" in format_report(rep)
    # the dispatch presents the report (its presenters are loaded on first use)
    assert to_json(rep) == d and to_text(rep) == format_report(rep)
    path = write_csv(rep, tmp_path / "cases.csv")
    assert len(path.read_text().splitlines()) == len(KINDS) + 1
    dom = next(c for c in rep.cases if c.kind == "dominance_boundary")
    assert len(dom.solves) == 2 and dom.boundary_err <= 1e-5


@pytest.mark.slow
def test_independent_check_and_knockout_report():
    rep = run_validation(len(KINDS), seed=3, progress=False, independent=None, knockout=3)
    s = rep.independent
    assert s.cases == len(KINDS) and not s.beaten and not s.failures
    # the word-free times are exactly feasible paths: never shorter than the closed form
    # beyond IPOPT's tolerance, and above it by at most the discretisation bound
    assert -1e-7 <= s.min_gap <= s.median_gap <= s.max_gap <= s.bound
    assert s.within_1e3 == 1.0
    d = report_to_json(rep)
    json.dumps(d, allow_nan=False)
    assert set(d["independent"]) >= {"cases", "max_gap", "median_gap", "min_gap", "beaten",
                                     "failures", "within_1e-3", "mesh"}
    gaps = [g["gap"] for c in d["cases"] for g in c["independent"]]
    assert min(gaps) == pytest.approx(d["independent"]["min_gap"])
    k = d["knockout"]
    assert k["cases"] == 3 and k["recovered"] == 3 and k["recovered_fraction"] == 1.0
    # the optimal word's seed really was withheld
    for c in d["cases"][:3]:
        for x, ko in zip(c["solves"], c["knockout"], strict=True):
            assert x["seed"] in ko["withheld"] or x["seed"] == "generic"


@pytest.mark.slow
def test_a_closed_form_missing_a_word_is_caught():
    rep = run_validation(len(KINDS), seed=3, progress=False, independent=None,
                         closed_form=without_a_word)
    hit = [c for c in rep.cases if any(x.word_closed not in REMOVED and
                                       closed_form(x.start, x.target, x.speed / x.turn_rate)[1]
                                       in REMOVED for x in c.solves)]
    assert hit, "no case of this seed has a removed word optimal: pick another seed"
    # both checks see the shorter path the broken closed form misses
    assert set(rep.independent.beaten) == {c.index for c in hit}
    assert {c.index for c in rep.closed_form_beaten} == {c.index for c in hit}


@pytest.mark.slow
def test_results_do_not_depend_on_the_workers():
    a = run_validation(4, seed=1, progress=False, independent=2, workers=1)
    b = run_validation(4, seed=1, progress=False, independent=2, workers=2)
    for ca, cb in zip(a.cases, b.cases, strict=True):
        assert [x.t_ocp for x in ca.solves] == [x.t_ocp for x in cb.solves]
    assert [s.t_independent for s in a.cases[1].independent] == \
        [s.t_independent for s in b.cases[1].independent]
    assert b.workers == 2 and b.cases[2].independent is None


@pytest.mark.parametrize("args, word", [
    (["--n", "0"], "--n"),
    (["--n", "5", "--independent", "-1"], "--independent"),
    (["--n", "5", "--knockout", "-3"], "--knockout"),
    (["--n", "5", "--out", "/proc/validate_out"], "--out"),
    (["--n", "5", "--out", "{file}/out"], "--out"),
])
def test_bad_input_is_one_line_and_exit_2_before_any_work(args, word, tmp_path):
    (tmp_path / "file").write_text("")
    args = [a.replace("{file}", str(tmp_path / "file")) for a in args]
    proc = run_cli("validate", *args)
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and word in lines[0], proc.stderr
    assert proc.stdout == ""
    assert proc.heavy() == [], proc.heavy()  # no case was solved: CasADi never loaded


def test_help_says_what_each_check_proves():
    proc = subprocess.run([sys.executable, "-m", "experiments.cli", "validate", "--help"],
                          capture_output=True, text=True, timeout=120)
    text = " ".join(proc.stdout.split())
    assert "missing from both" in text and "no shorter path found" in text
    assert "not a proof of optimality" in text and "8/N^2" in text


def test_cli_defaults_are_the_study_defaults():
    args = build_parser().parse_args(["validate"])
    assert args.independent == DEFAULT_INDEPENDENT >= 200 and args.knockout == 0
    assert args.disk is None  # disk rows on every case, as run_validation's default


def test_disk_rows_only_on_the_first_cases_asked_for():
    rep = run_validation(4, seed=2, progress=False, independent=0, disk=2)
    assert [c.disk is not None for c in rep.cases] == [False, True, False, False]  # 0: pose
    assert sum(s.n for s in rep.disk_per_kind.values()) == 1


@pytest.mark.slow
def test_sets_consistency_check_on_a_few_boundary_points():
    sets = trace_sets_on_ocp(n_points=3)
    assert [s.points for s in sets.sets] == [3, 3, 3]
    assert all(s.bracketed == s.points for s in sets.sets)
    # the word-seeded OCP field's boundaries lie on the closed form's
    assert sets.max_distance <= 1e-6
    rep = dataclasses.replace(run_validation(1, seed=0, progress=False, independent=0),
                              sets=sets)
    d = report_to_json(rep)["sets"]
    assert d["max_distance"] == pytest.approx(sets.max_distance)
    assert [s["name"] for s in d["sets"]][-1].startswith("dominance region")
    assert SETS_CHECK in format_report(rep) and "not ground truth" in SETS_CHECK
    assert report_to_json(rep)["sets"]["check"] == SETS_CHECK
    assert to_json(sets) == d and to_text(sets) in format_report(rep)  # the dispatch too


def cs_only_disk(start, centre, radius, eps):
    """A wrong eps-disk closed form: the centre's CS path shortened by eps wherever its
    straight is at least eps, else the centre's whole time; it misses the single arc into
    the disk and the arc-ending CC paths near the turning circles (every value is a real
    path's length, so it is never below the truth, and above it where those win)."""
    seeds = point_seeds(np.asarray(start, float), np.asarray(centre, float), radius)
    cut = [sd.path.length - eps for sd in seeds
           if len(sd.path.word) == 2 and sd.path.word[1] == "S" and sd.path.segments[1] >= eps]
    return min(cut) if cut else min(sd.path.length for sd in seeds)


@pytest.mark.slow
def test_a_wrong_disk_closed_form_is_caught_by_both_checks():
    n = 2 * len(KINDS)
    rep = run_validation(n, seed=0, progress=False, independent=None,
                         disk_closed_form=cs_only_disk)
    rows = [c for c in rep.cases if c.disk is not None]
    assert len(rows) == n - 2  # every case but the two poses
    wrong = {c.index for c in rows
             if c.disk.t_closed - disk_closed_form(c.disk.spec.start, c.disk.spec.centre,
                                                   c.disk.spec.speed / c.disk.spec.turn_rate,
                                                   c.disk.spec.eps) / c.disk.spec.speed
             > 1e-5 * c.disk.t_closed}
    assert wrong, "no disk row of this seed is won by an arc or a CC path: pick another seed"
    assert {c.index for c in rep.disk_beaten} == wrong
    assert set(rep.disk_independent.beaten) == wrong
    assert rep.bad and not rep.closed_form_beaten  # the point and pose rows are right
    text = format_report(rep)
    assert all(f"BEATEN disk case {i} " in text for i in wrong)
    assert report_to_json(rep)["disk"]["beaten"] == sorted(wrong)


@pytest.mark.slow
def test_disk_rows_have_their_own_kinds_and_leave_the_cases_unchanged():
    n = 2 * len(KINDS)
    rep = run_validation(n, seed=4, progress=False, independent=n)
    assert not rep.bad and set(rep.disk_per_kind) <= set(DISK_KINDS)
    assert rep.disk_max_rel_err <= 1e-6 and len(rep.disk_per_kind) >= 2
    assert rep.disk_independent.cases == n - 2
    assert -1e-7 <= rep.disk_independent.min_gap and rep.disk_independent.max_gap <= (
        rep.disk_independent.bound)
    for c in rep.cases:
        r = c.disk
        assert (r is None) == (c.kind == "pose")
        if r is not None:
            R = r.spec.speed / r.spec.turn_rate
            d = np.hypot(*(np.subtract(r.spec.centre, r.spec.start[:2])))
            assert 0 < r.spec.eps < 0.95 * d and r.spec.draw in DISK_DRAWS
            assert r.spec.centre == c.solves[-1].target and r.spec.start == c.solves[-1].start
            assert R > 0
    d = report_to_json(rep)
    json.dumps(d, allow_nan=False)
    assert set(d["disk"]["per_kind"]) == set(rep.disk_per_kind)
    assert "disk_near" in format_report(rep) or "disk_far" in format_report(rep)
    # the cases themselves are those of a run without disk rows: their draws come first
    spec = make_case_spec(3, *case_kind(3), np.random.default_rng(
        np.random.SeedSequence(4).spawn(n)[3]))
    assert rep.cases[3].solves[0].target == spec.targets[0].target
