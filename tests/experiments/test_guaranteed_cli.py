"""The guaranteed reading through the CLI: ``guaranteed --json``, ``analyze --reading
guaranteed --json`` and ``analyze --reading all --json`` (the paper's parameters; each run
is a lattice search of about a minute, done once per test process: the fixtures of
tests/conftest.py, which the doc-number tests share)."""

from __future__ import annotations

import math

import pytest

from experiments.present.studies import format_guaranteed, guaranteed_to_json
from experiments.studies.guaranteed import run_guaranteed
from reach.certify import LatticeResolution
from reach.game.readings import GUARANTEED, HEAD_ON, POINTWISE
from reach.params import GameParams

R_PAPER = 25 / 3  # the paper's engagement radius, 8.333 (the head-on r_D*)


def finite_numbers(obj, path="$"):
    """Every number in ``obj`` (nested), as (path, value); None (JSON null) skipped."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from finite_numbers(v, f"{path}.{k}")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from finite_numbers(v, f"{path}[{i}]")
    elif isinstance(obj, int | float) and not isinstance(obj, bool):
        yield path, obj


@pytest.mark.slow
def test_guaranteed_json(paper_guaranteed):
    d = paper_guaranteed
    assert {"params", "frame", "r", "resolution", "G", "C", "breach",
            "guaranteed_r_D_star"} <= set(d)
    assert all(math.isfinite(v) for _, v in finite_numbers(d))
    assert d["r"] == pytest.approx(R_PAPER, rel=1e-9)  # default: the head-on r_D*
    # point capture at the paper's engagement: the intruder has a certified breach
    b = d["breach"]
    assert b["breached"] is True and b["margin"] > 0
    assert b["margin"] == pytest.approx(max(v for v in b["by_family"].values()
                                            if v is not None))
    # G is inside C, and the breach path ends on the target circle
    assert 0 < d["G"]["area"] <= d["C"]["area"]
    x, y, _ = b["path"]["end"]
    assert math.hypot(x, y) == pytest.approx(GameParams.paper().r_T, abs=1e-6)
    g = d["guaranteed_r_D_star"]
    assert R_PAPER < g["r_D_star"]  # the paper's radius is breached, so r_D* lies above
    # the families' best paths that tie with the best: it first, every margin within 1e-9
    tied = b["tied"]
    assert tied[0]["margin"] == b["margin"] and tied[0]["entry_point"] == b["entry_point"]
    assert all(b["margin"] - t["margin"] <= b["tie_tol"] == 1e-9 for t in tied)
    untied = [v for k, v in b["by_family"].items() if k not in {t["family"] for t in tied}]
    assert all(b["margin"] - v > 1e-9 for v in untied)
    assert b["capture_condition"] == "point capture" and "position" in b["certifies"]


@pytest.mark.slow
@pytest.mark.parametrize("reading", [GUARANTEED, "all"])
def test_analyze_guaranteed_reading(reading, cli_json):
    d = cli_json("analyze", "--reading", reading)
    readings = d["readings"]
    assert GUARANTEED in readings
    if reading == "all":
        assert {POINTWISE, HEAD_ON, GUARANTEED} <= set(readings)
    g = readings[GUARANTEED]
    assert {"r_D_star", "t_A_star", "p1", "p2", "feasible_radii", "note"} <= set(g)
    assert all(math.isfinite(v) for _, v in finite_numbers(d))
    pointwise = cli_json("analyze", "--reading", "all")["readings"][POINTWISE]["r_D_star"]
    # certified breaches are a subset of all breaches: 0 < guaranteed r_D* <= pointwise
    assert 0 < g["r_D_star"] <= pointwise
    P = GameParams.paper()
    assert g["t_A_star"] == pytest.approx((P.r_T + P.rho_T - P.rho_A - g["r_D_star"]) / P.nu)
    # both runs of the guaranteed reading give the same radius
    other = cli_json("analyze", "--reading", "all" if reading == GUARANTEED else GUARANTEED)
    assert other["readings"][GUARANTEED]["r_D_star"] == pytest.approx(g["r_D_star"])


@pytest.mark.slow
def test_the_verdict_names_the_capture_radius_it_was_computed_with():
    # a coarse lattice: the verdict is the breach search's, at eps = 0.1 (it used to say
    # "for point capture" whatever eps was)
    params = GameParams.paper().replace(capture_radius=0.1)
    rep = run_guaranteed(params, R_PAPER, LatticeResolution(spacing=0.5, headings=8),
                         with_radius=False)
    text = format_guaranteed(rep)
    assert rep.breach.breached  # +0.0993 at r = 8.333
    assert ("certified breach for capture radius eps = 0.1: no defender strategy ever comes "
            "within eps = 0.1 of the intruder") in text
    assert "point capture:" not in text and "for point capture" not in text
    b = guaranteed_to_json(rep)["breach"]
    assert b["capture_condition"] == "capture radius eps = 0.1"
    assert len(b["tied"]) == len(rep.tied) >= 1
    if len(rep.tied) > 1:
        assert f"the best path is not unique: {len(rep.tied)} families' best paths tie" in text


def test_finite_numbers_walks_every_level():
    """The fast lane's check of this module: the walker the slow tests read results with."""
    data = {"a": [1, {"b": 2.5, "c": None, "d": True}], "e": "x"}
    assert list(finite_numbers(data)) == [("$.a[0]", 1), ("$.a[1].b", 2.5)]
    assert all(math.isfinite(v) for _, v in finite_numbers({"z": [0.0, -1e300]}))
