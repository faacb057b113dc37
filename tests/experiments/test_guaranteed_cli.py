"""The guaranteed reading through the CLI: ``guaranteed --json``, ``analyze --reading
guaranteed --json`` and ``analyze --reading all --json`` (the paper's parameters; each run
is a lattice search of about a minute, done once per module)."""

from __future__ import annotations

import functools
import json
import math
import subprocess
import sys

import pytest

from reach.game.readings import GUARANTEED, HEAD_ON, POINTWISE
from reach.params import GameParams

R_PAPER = 25 / 3  # the paper's engagement radius, 8.333 (the head-on r_D*)


@functools.cache
def cli(*args: str) -> dict:
    proc = subprocess.run([sys.executable, "-m", "experiments.cli", *args, "--json"],
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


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
def test_guaranteed_json():
    d = cli("guaranteed")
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


@pytest.mark.slow
@pytest.mark.parametrize("reading", [GUARANTEED, "all"])
def test_analyze_guaranteed_reading(reading):
    d = cli("analyze", "--reading", reading)
    readings = d["readings"]
    assert GUARANTEED in readings
    if reading == "all":
        assert {POINTWISE, HEAD_ON, GUARANTEED} <= set(readings)
    g = readings[GUARANTEED]
    assert {"r_D_star", "t_A_star", "p1", "p2", "feasible_radii", "note"} <= set(g)
    assert all(math.isfinite(v) for _, v in finite_numbers(d))
    pointwise = cli("analyze", "--reading", "all")["readings"][POINTWISE]["r_D_star"]
    # certified breaches are a subset of all breaches: 0 < guaranteed r_D* <= pointwise
    assert 0 < g["r_D_star"] <= pointwise
    P = GameParams.paper()
    assert g["t_A_star"] == pytest.approx((P.r_T + P.rho_T - P.rho_A - g["r_D_star"]) / P.nu)
    # both runs of the guaranteed reading give the same radius
    other = cli("analyze", "--reading", "all" if reading == GUARANTEED else GUARANTEED)
    assert other["readings"][GUARANTEED]["r_D_star"] == pytest.approx(g["r_D_star"])


def test_finite_numbers_walks_every_level():
    """The fast lane's check of this module: the walker the slow tests read results with."""
    data = {"a": [1, {"b": 2.5, "c": None, "d": True}], "e": "x"}
    assert list(finite_numbers(data)) == [("$.a[0]", 1), ("$.a[1].b", 2.5)]
    assert all(math.isfinite(v) for _, v in finite_numbers({"z": [0.0, -1e300]}))
