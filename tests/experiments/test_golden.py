"""Behaviour pinned across refactorings: today's CLI output equals the stored golden output.

The golden files (``tests/data/golden``, see its README) were written once by the code
before the restructuring of ``reach`` into layers; every number must agree to 1e-9
(relative, absolute below 1), every string and flag exactly; wall-clock timings are skipped.
This proves the refactoring changed no result; it proves nothing about correctness.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

GOLDEN = Path(__file__).resolve().parents[1] / "data" / "golden"
PARAMS = {
    "paper": [],
    "A": ["--nu", "0.6", "--omega-A", "1.0", "--omega-D", "0.8"],
    "B": ["--r-T", "5", "--rho-T", "15", "--rho-A", "2", "--nu", "0.9", "--omega-A", "2",
          "--omega-D", "0.3"],
}
TIMINGS = {"wall_time", "median_solve_time", "median_seed_time", "build_time", "timings"}
TOL = 1e-9
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def run(*args: str, ok=(0,)) -> dict:
    proc = subprocess.run([sys.executable, "-m", "experiments.cli", *args, "--json"],
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode in ok, proc.stderr
    return json.loads(proc.stdout)


def golden(name: str) -> dict:
    return json.loads((GOLDEN / f"{name}.json").read_text())


def assert_same(new, old, path="$"):
    """``new`` has every key of ``old`` with the same value (numbers to TOL); extra keys of
    ``new`` are allowed (results may grow)."""
    if isinstance(old, dict):
        assert isinstance(new, dict), path
        for k, v in old.items():
            if k in TIMINGS:
                continue
            assert k in new, f"{path}.{k} missing"
            assert_same(new[k], v, f"{path}.{k}")
    elif isinstance(old, list):
        assert isinstance(new, list) and len(new) == len(old), f"{path}: length"
        for i, (a, b) in enumerate(zip(new, old, strict=True)):
            assert_same(a, b, f"{path}[{i}]")
    elif isinstance(old, str):
        # notes print numbers; a number at rounding noise (a zero printed as 1e-10) may
        # differ in its digits, so numbers in text compare to TOL too
        assert isinstance(new, str), path
        assert NUMBER.split(new) == NUMBER.split(old), f"{path}: {new!r} != {old!r}"
        for a, b in zip(NUMBER.findall(new), NUMBER.findall(old), strict=True):
            assert math.isclose(float(a), float(b), rel_tol=TOL, abs_tol=TOL), (
                f"{path}: {new!r} != {old!r}")
    elif isinstance(old, bool) or old is None:
        assert new == old, f"{path}: {new!r} != {old!r}"
    elif isinstance(old, int | float):
        assert isinstance(new, int | float) and not isinstance(new, bool), path
        assert math.isclose(new, old, rel_tol=TOL, abs_tol=TOL), f"{path}: {new!r} != {old!r}"
    else:  # pragma: no cover
        raise TypeError(f"{path}: {type(old)}")


def test_assert_same_can_fail():
    with pytest.raises(AssertionError):
        assert_same({"a": [1.0, 2.0]}, {"a": [1.0, 2.0 + 1e-6]})
    with pytest.raises(AssertionError):
        assert_same({"a": "x"}, {"a": "y", "b": 1})
    with pytest.raises(AssertionError):
        assert_same({"a": "at (10, 2.5)"}, {"a": "at (10, 2.6)"})
    assert_same({"a": "at (10, 1.41531e-10)"}, {"a": "at (10, 1.41901e-10)"})


@pytest.mark.slow
@pytest.mark.parametrize("which", sorted(PARAMS))
def test_analyze_paper_readings_unchanged(which):
    new = run("analyze", *PARAMS[which])
    old = golden(f"analyze_{which}")
    old["readings"] = {k: v for k, v in old["readings"].items() if k != "guaranteed"}
    assert_same(new, old)


@pytest.mark.slow
def test_analyze_guaranteed_reading_unchanged():
    new = run("analyze", "--reading", "guaranteed")
    assert_same(new["readings"]["guaranteed"], golden("analyze_paper")["readings"]["guaranteed"])


@pytest.mark.slow
@pytest.mark.parametrize("which", sorted(PARAMS))
def test_check_unchanged(which):
    assert_same(run("check", *PARAMS[which], ok=(0, 1)), golden(f"check_{which}"))


def test_three_arrival_simulation_unchanged():
    assert_same(run("simulate"), golden("simulate_paper"))


@pytest.mark.slow
def test_validate_30_unchanged():
    assert_same(run("validate", "--n", "30", "--seed", "0"), golden("validate_30"))


# The best breach's margin is set by its closest point to the defender (``min_at``), which
# many entry points share: the maximizer lies on a plateau of equal margins (to 1e-13), and a
# rounding-level change in a word's length moves the argmax along it, or to another family
# whose best ties it (pose, gate and field agree to 1e-13 at the paper's parameters). So its
# family and location are not pinned, and ``min_at`` (a minimizer of a smooth margin:
# sensitive as the square root of rounding) only to 1e-6; its margin and every family's best
# margin (``by_family``) are pinned to 1e-9.
BREACH_ARGMAX = ("family", "parameters", "entry_point", "path", "min_at")


@pytest.mark.slow
def test_guaranteed_unchanged():
    assert_guaranteed_same(run("guaranteed"), golden("guaranteed_paper"))


def assert_guaranteed_same(new, old):
    """:func:`assert_same` for the guaranteed report, the breach's argmax as said above."""
    path = new["breach"]["path"]
    assert path["start"] == old["breach"]["path"]["start"]
    assert np.allclose(path["end"][:2], new["breach"]["entry_point"], atol=1e-9)
    if new["breach"]["family"] == "pose":  # (entry angle, heading)
        assert math.isclose(path["end"][2], new["breach"]["parameters"][1], abs_tol=1e-9)
    assert new["breach"]["margin"] == max(new["breach"]["by_family"].values())
    assert np.allclose(new["breach"]["min_at"], old["breach"]["min_at"], atol=1e-6)
    for k in BREACH_ARGMAX:
        del new["breach"][k], old["breach"][k]
    assert_same(new, old)


# ------------------------------------------------------------- an explicit eps = 0 (issue 21)
# Point capture given explicitly (--capture-radius 0) is the paper's model: every number is
# the golden one, by the same code path (reach.game.defender_field returns the
# free-heading field at eps = 0).


@pytest.mark.slow
def test_analyze_explicit_point_capture_unchanged():
    new = run("analyze", "--capture-radius", "0")
    old = golden("analyze_paper")
    old["readings"] = {k: v for k, v in old["readings"].items() if k != "guaranteed"}
    assert_same(new, old)
    assert new["params"]["capture_radius"] == 0.0


def test_three_arrival_simulation_explicit_point_capture_unchanged():
    assert_same(run("simulate", "--capture-radius", "0"), golden("simulate_paper"))


@pytest.mark.slow
def test_analyze_all_and_guaranteed_explicit_point_capture_unchanged():
    assert_same(run("analyze", "--reading", "all", "--capture-radius", "0"),
                golden("analyze_paper"))
    assert_guaranteed_same(run("guaranteed", "--capture-radius", "0"),
                           golden("guaranteed_paper"))
