"""reach.game.assumptions and `dubins-defense check`: the paper's parameters first, then the two
sides of Assumption 2 recomputed independently, a set where it holds and one where it fails,
and the reset check against reach.dubins.time_to_point."""

from __future__ import annotations

import contextlib
import functools
import io
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reach.game.assumptions as A
from experiments.cli import main
from experiments.present import check_to_json, format_check
from reach.dubins import time_to_point
from reach.game import defender_field, intruder_field
from reach.game.analysis import analyze
from reach.game.as_worded import SearchOptions
from reach.params import GameParams
from reach.sets.dominance import dominance_region

QUICK = SearchOptions(n_shapes=8, n_refine=1, max_evals=8, n_verify=2)
PAPER = GameParams.paper()
HOLDS = PAPER.replace(nu=0.5, omega_D=2.0)  # every check holds (a faster-turning defender)

PER_READING = ("assumption1_head_on_{}_disjoint", "assumption1_head_on_{}_max_radius",
               "reset_{}", "capture_inside_tsr_{}", "deadlock_{}")


@pytest.fixture(scope="module")
def paper_analysis():
    return analyze(PAPER)


@pytest.fixture(scope="module")
def paper_report(paper_analysis):
    """The default search, as `dubins-defense check` runs it."""
    return A.check_assumptions(PAPER, paper_analysis)


def _expected_names(slugs=("pointwise", "head_on")):
    names = [t.format(s) for t in PER_READING[:2] for s in slugs]
    names += ["assumption1_as_worded", "assumption2_as_stated"]
    names += [t.format(s) for t in PER_READING[2:] for s in slugs]
    return names


# ------------------------------------------------------------------------------ the paper


def test_paper_report_names_and_order(paper_report):
    assert sorted(paper_report.names) == sorted(_expected_names())
    assert len(set(paper_report.names)) == len(paper_report.names)
    for c in paper_report.checks:
        assert c.depends_on, c.name
        assert c.note
        assert c.holds in (True, False)  # everything is defined for the paper's values
        assert all(math.isfinite(v) for v in (c.lhs, c.rhs, c.margin))


def test_paper_what_holds(paper_report):
    r = paper_report
    core = {"assumption1_head_on_pointwise_max_radius", "assumption1_head_on_head_on_disjoint",
            "assumption2_as_stated"}
    assert core <= set(r.failed) and not r.holds
    # under the pointwise reading p1* = 0 (no capture ever happens), the capture point is a
    # plateau, and its worst case may fail the reset and the deadlock check: reported as moot
    for name in set(r.failed) - core:
        assert name in ("reset_pointwise", "deadlock_pointwise"), name
        assert "not unique" in r[name].note and "moot" in r[name].note
    # pointwise r_D*: C touches the target circle (r_D* is an infimum) ...
    c = r["assumption1_head_on_pointwise_disjoint"]
    assert c.holds and c.lhs == pytest.approx(10.0, abs=1e-8) and c.rhs == 10.0
    assert "touches" in c.note
    # ... but reaches past rho_hat = 27
    c = r["assumption1_head_on_pointwise_max_radius"]
    assert not c.holds and c.rhs == 27.0 and c.lhs == pytest.approx(29.9539, abs=1e-3)
    # head-on r_D* = 8.33: C contains the target centre (reported, not hidden)
    c = r["assumption1_head_on_head_on_disjoint"]
    assert not c.holds and c.lhs == 0.0 and c.margin == -10.0
    assert "contains the target centre" in c.note
    c = r["assumption1_head_on_head_on_max_radius"]
    assert c.holds and c.lhs == pytest.approx(15.7249, abs=1e-3)
    # the exact conditions behind Assumption 2 hold although it fails as printed
    assert r["reset_head_on"].holds
    assert r["reset_head_on"].lhs == pytest.approx(21.789, abs=1e-2)
    assert r["reset_head_on"].rhs == 25.0
    for s in ("pointwise", "head_on"):
        assert r[f"capture_inside_tsr_{s}"].holds
    assert r["deadlock_head_on"].holds
    assert r["deadlock_head_on"].lhs == pytest.approx(15.7248, abs=1e-3)  # r_cap binds
    assert r["deadlock_pointwise"].lhs >= 22.643  # r_D* = 22.643 or a larger r_cap


def test_paper_assumption1_as_worded_witness_is_genuine(paper_report):
    c = paper_report["assumption1_as_worded"]
    assert c.holds and c.margin > 3.0 and c.rhs == 0.0
    w = c.witness
    assert w is not None and "witness" in c.note
    # |x_A - x_D| = rho_A, defender on the +x axis
    assert math.dist(w.xi_A[:2], w.xi_D[:2]) == pytest.approx(PAPER.rho_A, rel=1e-12)
    assert w.xi_D[1] == 0.0 and w.xi_D[0] == pytest.approx(w.r)
    # recompute C at the witness independently of the search
    b = dominance_region(w.xi_A, w.xi_D, intruder_field(PAPER), defender_field(PAPER)).boundary()
    lo = b.closest_to((0.0, 0.0))
    hi = b.farthest_from((0.0, 0.0))
    assert not lo.inside and lo.distance > PAPER.r_T
    assert hi.distance <= PAPER.r_T + PAPER.rho_T - PAPER.rho_A
    assert min(lo.distance - PAPER.r_T, 27.0 - hi.distance) == pytest.approx(c.lhs, abs=1e-6)
    # the boundary vertices agree (no point of C in the target or beyond rho_hat)
    rad = np.hypot(*b.vertices().T)
    assert rad.min() > PAPER.r_T and rad.max() <= 27.0 + 1e-9


def test_paper_assumption2_recomputed_independently(paper_report):
    c = paper_report["assumption2_as_stated"]
    rho_hat = 10.0 + 20.0 - 3.0
    m = 2 * rho_hat * 0.5 / (rho_hat**2 - 1)
    lhs = rho_hat + (math.pi + math.atan(m)) / 0.5
    assert lhs == pytest.approx(33.35732714945421, rel=1e-14)
    assert c.lhs == pytest.approx(lhs, rel=1e-14)
    assert c.rhs == pytest.approx(20.0 / 0.8, rel=1e-14)
    assert c.margin == pytest.approx(25.0 - lhs, rel=1e-14)
    assert not c.holds
    assert "length squared" in c.note and "as printed" in c.note


# ------------------------------------------------------------------------------ Assumption 2

pos = st.floats(min_value=0.05, max_value=50.0)


@settings(derandomize=True, max_examples=200, deadline=None, database=None)
@given(r_T=pos, rho_T=pos, frac=st.floats(0.01, 0.99), nu=st.floats(0.01, 0.99),
       omega_A=pos, omega_D=pos)
def test_assumption2_sides_against_the_formula(r_T, rho_T, frac, nu, omega_A, omega_D):
    p = GameParams(r_T=r_T, rho_T=rho_T, rho_A=frac * rho_T, nu=nu, omega_A=omega_A,
                   omega_D=omega_D)
    lhs, rhs, m = A.assumption2_sides(p)
    rh = r_T + rho_T - frac * rho_T
    assert rhs == pytest.approx(rho_T / nu, rel=1e-13)
    if rh * rh == 1.0:
        assert lhs is None and m is None
        return
    m_ref = 2 * rh * omega_D / (rh * rh - 1)
    assert m == pytest.approx(m_ref, rel=1e-12)
    assert lhs == pytest.approx(rh + (math.pi + math.atan(m_ref)) / omega_D, rel=1e-12)


@pytest.mark.parametrize("rho_hat, R", [(27.0, 2.0), (5.0, 0.5), (3.0, 1.0), (10.0, 4.0)])
def test_consistent_form_is_the_return_time_from_rho_hat_heading_out(rho_hat, R):
    # from (rho_hat, 0) heading radially out: turn pi + 2 atan(R / rho_hat), then a tangent
    # of length sqrt(rho_hat^2 + R^2 - R^2) = rho_hat; atan m with m = 2 rho_hat R /
    # (rho_hat^2 - R^2) is that extra angle when rho_hat > R
    p = GameParams(r_T=rho_hat / 2, rho_T=rho_hat, rho_A=rho_hat / 2, nu=0.5, omega_A=1.0,
                   omega_D=1.0 / R)
    t = float(A.return_time(p, (rho_hat, 0.0, 0.0)))
    m = 2 * rho_hat * R / (rho_hat**2 - R**2)
    assert t == pytest.approx(rho_hat + (math.pi + math.atan(m)) * R, rel=1e-9)
    assert t == pytest.approx(rho_hat + (math.pi + 2 * math.atan(R / rho_hat)) * R, rel=1e-9)


def test_assumption2_clearly_holds_and_clearly_fails():
    ok = A.assumption2_check(PAPER.replace(nu=0.3))  # rho_T / nu = 66.7 against 33.36
    assert ok.holds and ok.margin == pytest.approx(20 / 0.3 - 33.35732714945421, rel=1e-12)
    bad = A.assumption2_check(PAPER.replace(nu=0.95))  # 21.05 against 33.36
    assert not bad.holds and bad.margin < -10


def test_assumption2_undefined_when_rho_hat_is_one():
    p = GameParams(r_T=0.5, rho_T=1.0, rho_A=0.5, nu=0.5, omega_A=1.0, omega_D=1.0)
    c = A.assumption2_check(p)
    assert c.holds is None and c.lhs is None and "undefined" in c.note


# ------------------------------------------------------------------------------ reset


def test_reset_matches_time_to_point(paper_analysis, paper_report):
    for reading, slug in (("pointwise", "pointwise"), ("head-on", "head_on")):
        cap = paper_analysis[reading].capture
        if not cap.unique:
            # worst case over the capture candidates: at least the time from the capture
            # radius range's ends with the best heading, at most the time around the circle
            c = paper_report[f"reset_{slug}"]
            lo, hi = cap.ranges["capture_circle_radius"]
            assert c.lhs >= hi - 1e-9 and "not unique" in c.note
            continue
        x, y = cap.point
        t_local = float(time_to_point((x, y, cap.heading), (0.0, 0.0), 1.0, PAPER.omega_D)[0])
        c = paper_report[f"reset_{slug}"]
        assert c.lhs == pytest.approx(t_local, rel=1e-12)
        assert c.rhs == pytest.approx(PAPER.rho_T / PAPER.nu)
        # the global frame (any arrival angle) and the mirror capture point give the same
        for phi in (0.3, -2.0, 3.0):
            cs, sn = math.cos(phi), math.sin(phi)
            xi = (cs * x - sn * y, sn * x + cs * y, cap.heading + phi)
            t = float(time_to_point(xi, (0.0, 0.0), 1.0, PAPER.omega_D)[0])
            assert t == pytest.approx(t_local, rel=1e-9)
        t_mirror = float(time_to_point((x, -y, -cap.heading), (0.0, 0.0), 1.0,
                                       PAPER.omega_D)[0])
        assert t_mirror == pytest.approx(t_local, rel=1e-9)


# ------------------------------------------------------------------------------ other sets


@pytest.fixture(scope="module")
def holds_report():
    return A.check_assumptions(HOLDS, search=QUICK)


def test_a_parameter_set_where_every_check_holds(holds_report):
    assert holds_report.holds, [(c.name, c.note) for c in holds_report.checks
                                if c.holds is not True]
    assert holds_report["assumption2_as_stated"].lhs < holds_report["assumption2_as_stated"].rhs


def test_given_analysis_of_one_reading_checks_only_that_reading():
    a = analyze(HOLDS, "head-on")
    rep = A.check_assumptions(HOLDS, a, search=QUICK)
    assert sorted(rep.names) == sorted(_expected_names(("head_on",)))


def test_analysis_for_other_params_is_refused(paper_analysis):
    with pytest.raises(ValueError, match="other parameters"):
        A.check_assumptions(HOLDS, paper_analysis)
    with pytest.raises(TypeError):
        A.check_assumptions(PAPER.as_dict())  # type: ignore[arg-type]


def test_search_options_validated():
    for bad in (0, -1, 1.5, True):
        with pytest.raises(ValueError, match="n_shapes"):
            SearchOptions(n_shapes=bad)


def test_unresolvable_parameters_give_undefined_checks_not_errors():
    rep = A.check_assumptions(PAPER.replace(nu=0.999), search=QUICK)
    assert not rep.holds
    for s in ("pointwise", "head_on"):
        for t in PER_READING:
            c = rep[t.format(s)]
            assert c.holds is None and c.note.startswith("undefined: ") and "grid" in c.note
    assert rep["assumption2_as_stated"].holds is False  # defined without any grid
    json.dumps(check_to_json(rep), allow_nan=False)


# ------------------------------------------------------------------------------ output, CLI


def test_json_shape(paper_report):
    d = check_to_json(paper_report)
    json.dumps(d, allow_nan=False)
    assert d["params"] == PAPER.as_dict()
    assert d["holds"] is False and set(d["failed"]) == set(paper_report.failed)
    assert list(d["checks"]) == list(paper_report.names)
    for name, rec in d["checks"].items():
        assert {"holds", "lhs", "rhs", "margin", "note"} <= set(rec), name
    w = d["checks"]["assumption1_as_worded"]["witness"]
    assert len(w["xi_A"]) == 3 and len(w["xi_D"]) == 3


def test_table_lists_every_check_and_the_failures(paper_report):
    text = format_check(paper_report)
    for c in paper_report.checks:
        assert c.name in text
    n = len(paper_report.failed)
    flat = " ".join(text.split())  # the verdict is wrapped to the terminal width
    assert f"{n} of 12 checks do not hold: " + ", ".join(paper_report.failed) in flat


def _main(argv, monkeypatch):
    # the CLI's default search, made quick for the test
    monkeypatch.setattr(A, "check_assumptions",
                        functools.partial(A.check_assumptions, search=QUICK))
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(argv)
    return rc, out.getvalue(), err.getvalue()


@pytest.mark.slow
def test_cli_exit_0_when_every_check_holds(monkeypatch):
    rc, out, err = _main(["check", "--nu", "0.5", "--omega-D", "2", "--json", "--quiet"],
                         monkeypatch)
    assert rc == 0 and err == ""
    d = json.loads(out)
    assert d["holds"] is True and all(c["holds"] for c in d["checks"].values())


@pytest.mark.slow
def test_cli_exit_1_names_the_failing_checks(monkeypatch):
    rc, out, err = _main(["check", "--quiet"], monkeypatch)
    assert rc == 1 and err == ""
    assert "do not hold: " in out
    tail = out.rsplit("do not hold: ", 1)[1]
    for name in ("assumption1_head_on_head_on_disjoint", "assumption2_as_stated"):
        assert name in tail


def test_cli_exit_2_on_invalid_input(monkeypatch):
    rc, out, err = _main(["check", "--nu", "1.2"], monkeypatch)
    assert rc == 2 and out == "" and "nu must be < 1" in err
