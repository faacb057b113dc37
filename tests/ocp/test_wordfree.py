"""Word-free ground truth (ocp.wordfree): independence, exact feasibility, accuracy, failures."""

from __future__ import annotations

import ast
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ocp import wordfree as wf
from ocp.wordfree import DEFAULT_N, solve_point_wordfree, solve_pose_wordfree
from reach.dubins import length_to_point, length_to_pose

PACKAGE = Path(wf.__file__).parent  # ocp/wordfree/
SOURCES = sorted(PACKAGE.glob("*.py"))
BELOW = 1e-7  # the word-free time may undercut the closed form by this much (relative), no more
# and may exceed it by at most this much at DEFAULT_N: stricter than DISCRETISATION_BOUND
# (1.25e-3); the largest gap of the 40 cases below is 7.6e-4 (pose_near5)
WITHIN = 1e-3


# ----------------------------------------------------------------------------- independence


def _imported_modules(tree: ast.AST) -> set[str]:
    """Every module an ``import`` statement anywhere in ``tree`` names, with the names a
    ``from X import a`` brings in as ``X.a`` too (they may be submodules); relative imports
    resolved inside the ``ocp.wordfree`` package (a module of ``ocp.wordfree``)."""
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                assert node.level == 1, "no imports from outside the ocp.wordfree package"
                mod = "ocp.wordfree" + (f".{node.module}" if node.module else "")
            else:
                mod = node.module or ""
            out.add(mod)
            out.update(f"{mod}.{a.name}" for a in node.names)
    return out


def _forbidden(mod: str) -> bool:
    if mod == "reach" or mod.startswith("reach."):
        return not (mod == "reach.params" or mod.startswith("reach.params."))
    if mod == "ocp.wordfree" or mod.startswith("ocp.wordfree."):
        return False  # the package's own modules (each is parsed too)
    return mod == "ocp" or mod.startswith("ocp.")


def test_imports_nothing_that_knows_dubins_words():
    assert len(SOURCES) >= 5, SOURCES  # every module of the package is parsed
    mods: set[str] = set()
    for path in SOURCES:
        tree = ast.parse(path.read_text())
        these = _imported_modules(tree)
        bad = sorted(m for m in these if _forbidden(m))
        assert not bad, f"ocp/wordfree/{path.name} imports {bad}"
        names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
        assert not {"__import__", "importlib"} & (names | these), "no dynamic imports"
        mods |= these
    assert {"casadi", "numpy"} <= mods


def test_the_import_check_can_fail():
    probe = ast.parse("from .nlp import replay\nimport reach.dubins.kernels\n"
                      "from reach import dubins\nfrom reach.params import GameParams\n"
                      "import ocp.words\ndef f():\n    from ocp import solve\n")
    bad = sorted(m for m in _imported_modules(probe) if _forbidden(m))
    assert bad == ["ocp", "ocp.solve", "ocp.words", "reach", "reach.dubins",
                   "reach.dubins.kernels"]


def test_the_package_runs_standalone_without_reach():
    """Loaded by path outside ``ocp``, the package solves a case and has loaded nothing of
    ``reach`` or of the other ocp modules."""
    code = (
        "import importlib.util, sys\n"
        f"spec = importlib.util.spec_from_file_location('wf_alone', "
        f"{str(PACKAGE / '__init__.py')!r}, submodule_search_locations=[{str(PACKAGE)!r}])\n"
        "m = sys.modules['wf_alone'] = importlib.util.module_from_spec(spec)\n"
        "spec.loader.exec_module(m)\n"
        "r = m.solve_point_wordfree((0.0, 0.0, 0.0), (3.0, 0.0), 1.0, n_random=0, n_curves=0)\n"
        "assert r.success and abs(r.time - 3.0) < 1e-9, r\n"
        "print(' '.join(k for k in sys.modules if k.split('.')[0] in ('reach', 'ocp')))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, cwd="/")
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == []


# ----------------------------------------------------------------------------- helpers


def _arc_replay(start, length, controls, radius):
    """End configuration of a piecewise-constant curvature path, integrated with the
    circle-centre form (independent of the module's chord / sinc form)."""
    x, y, psi = (float(v) for v in start)
    h = length / len(controls)
    for k in controls:
        if abs(k) < 1e-12:
            x, y = x + h * math.cos(psi), y + h * math.sin(psi)
        else:
            rho = radius / k  # signed radius of the arc
            dpsi = h / rho
            x += rho * (math.sin(psi + dpsi) - math.sin(psi))
            y += rho * (math.cos(psi) - math.cos(psi + dpsi))
            psi += dpsi
    return np.array([x, y, psi])


def _to_global(start, xl, yl, R):
    c, s = math.cos(start[2]), math.sin(start[2])
    return np.array([start[0] + R * (c * xl - s * yl), start[1] + R * (s * xl + c * yl)])


def _cases(kind: str, n: int, seed: int):
    """Seeded (start, target, R, v) with the target placed in the start frame, units of R."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        R, v = rng.uniform(0.3, 3.0), rng.uniform(0.3, 2.0)
        start = np.r_[rng.uniform(-20, 20, 2), rng.uniform(-math.pi, math.pi)]
        if kind in ("far", "near", "pose_near", "pose_far"):
            lo, hi = {"far": (5, 20), "near": (0.5, 3), "pose_near": (0.3, 4),
                      "pose_far": (4, 20)}[kind]
            r, th = rng.uniform(lo, hi), rng.uniform(-math.pi, math.pi)
            xl, yl = r * math.cos(th), r * math.sin(th)
        elif kind in ("inside_left", "inside_right"):  # inside that turning circle
            r, th = rng.uniform(0.05, 0.95), rng.uniform(-math.pi, math.pi)
            xl, yl = r * math.cos(th), (1.0 if kind == "inside_left" else -1.0) + r * math.sin(th)
        else:  # behind
            xl, yl = -rng.uniform(0.5, 6.0), rng.uniform(-1.0, 1.0)
        p = _to_global(start, xl, yl, R)
        target = np.r_[p, rng.uniform(-7, 7)] if kind.startswith("pose") else p
        out.append((start, target, R, v))
    return out


POINT_KINDS = ("far", "near", "inside_left", "inside_right", "behind")
POINT_CASES = [pytest.param(*c, id=f"{k}{j}") for i, k in enumerate(POINT_KINDS)
               for j, c in enumerate(_cases(k, 4, 10 + i))]
POSE_CASES = [pytest.param(*c, id=f"{k}{j}") for i, k in enumerate(("pose_near", "pose_far"))
              for j, c in enumerate(_cases(k, 10, 20 + i))]


# ----------------------------------------------------------------------------- feasibility


@pytest.mark.parametrize("kind", ["point", "pose"])
def test_returned_controls_reach_the_target_exactly(kind):
    start = np.array([1.5, -2.0, 0.4])
    R, v = 1.7, 0.6
    p = _to_global(start, 0.6, 1.9, R)
    if kind == "point":
        res = solve_point_wordfree(start, p, R, v, seed=3)
    else:
        res = solve_pose_wordfree(start, np.r_[p, -2.5], R, v, seed=3)
    assert res.success, res
    assert res.controls.shape == (DEFAULT_N,) and res.states.shape == (DEFAULT_N + 1, 3)
    assert np.all(np.abs(res.controls) <= 1.0)
    assert math.isclose(res.time, res.length / v, rel_tol=1e-12)
    end = _arc_replay(start, res.length, res.controls, R)
    assert math.hypot(*(end[:2] - p)) < 1e-7 * R
    assert np.allclose(res.states[-1], end, atol=1e-9 * R)
    assert res.terminal_error < 1e-7 * R
    if kind == "pose":
        assert abs(2.0 * math.sin(0.5 * (end[2] - (-2.5)))) < 1e-7
        assert abs(math.remainder(res.heading_final - (-2.5), 2 * math.pi)) < 1e-7
    pts = res.path_points(50)
    assert pts.shape == (50, 3)
    assert np.allclose(pts[0], start) and np.allclose(pts[-1], end, atol=1e-9 * R)
    step = np.hypot(*np.diff(pts[:, :2], axis=0).T)
    assert np.all(step <= res.length / 49 * (1 + 1e-9))  # chords of equal arcs


# ----------------------------------------------------------------------------- closed form


def _gap(res, t_closed):
    assert res.success, res
    return (res.time - t_closed) / t_closed


@pytest.mark.parametrize("start, point, R, v", POINT_CASES)
def test_point_never_below_and_close_to_the_closed_form(start, point, R, v):
    res = solve_point_wordfree(start, point, R, v)
    t_cf = float(length_to_point(start, point, R)[0]) / v
    gap = _gap(res, t_cf)
    assert -BELOW <= gap <= WITHIN, (gap, res)


@pytest.mark.slow
@pytest.mark.parametrize("start, goal, R, v", POSE_CASES)
def test_pose_never_below_and_close_to_the_closed_form(start, goal, R, v):
    res = solve_pose_wordfree(start, goal, R, v)
    t_cf = float(length_to_pose(start, goal, R)) / v
    gap = _gap(res, t_cf)
    assert -BELOW <= gap <= WITHIN, (gap, res)


# ----------------------------------------------------------------------------- exact answers


START = np.array([3.0, -1.0, 2.2])


def test_straight_ahead():
    R, v, d = 1.3, 0.7, 4.2
    res = solve_point_wordfree(START, _to_global(START, d / R, 0.0, R), R, v)
    assert math.isclose(res.time, d / v, rel_tol=1e-9)
    assert np.allclose(res.controls, 0.0, atol=1e-3)  # the length is flat in them: O(k^2)


def test_quarter_left_circle_to_a_point():
    R, v = 2.0, 1.5
    res = solve_point_wordfree(START, _to_global(START, 1.0, 1.0, R), R, v)
    assert -BELOW <= (res.time - 0.5 * math.pi * R / v) / (0.5 * math.pi * R / v) <= 1e-9
    assert abs(math.remainder(res.heading_final - START[2] - 0.5 * math.pi, 2 * math.pi)) < 1e-6


def test_half_circle_to_a_pose():
    R, v = 0.8, 1.2
    goal = np.r_[_to_global(START, 0.0, -2.0, R), START[2] - math.pi]  # right half circle
    res = solve_pose_wordfree(START, goal, R, v)
    assert -BELOW <= (res.time - math.pi * R / v) / (math.pi * R / v) <= 1e-9
    assert np.allclose(res.controls, -1.0, atol=1e-3)


@pytest.mark.parametrize("d", [0.5, 3.0])
def test_point_directly_behind(d):
    """Behind at distance d (outside both turning circles): turn 2 pi - 2 atan(d / R), then
    the tangent straight of length d; left and right tie."""
    R, v = 1.1, 0.9
    res = solve_point_wordfree(START, _to_global(START, -d / R, 0.0, R), R, v)
    t = (R * (2 * math.pi - 2 * math.atan(d / R)) + d) / v
    assert -BELOW <= _gap(res, t) <= WITHIN


# ----------------------------------------------------------------------------- failures


def _assert_failed(res, status):
    assert not res.success and res.status == status
    assert math.isnan(res.time) and math.isnan(res.length) and math.isnan(res.heading_final)
    assert res.controls.shape == (0,) and res.states.shape == (0, 3)
    assert res.path_points(10).shape == (0, 3)
    assert all(not a.success for a in res.attempts)
    assert "FAILED" in repr(res) and len(repr(res).splitlines()) <= 3


def test_time_bound_below_the_distance():
    _assert_failed(solve_point_wordfree((0, 0, 0), (3.0, 0.0), 1.0, t_max=2.0),
                   "time_bound_below_distance")


def test_impossible_time_bound():
    # inside the left turning circle: the distance is 0.54 R but every path is > 5 R
    res = solve_point_wordfree((0, 0, 0), (0.2, 0.5), 1.0, t_max=1.0, n_random=1, n_curves=1,
                               n_extra=0)
    _assert_failed(res, "no_start_converged")
    assert res.starts_tried > 0 and "no start converged" in res.message


def test_no_iterations_allowed():
    res = solve_pose_wordfree((0, 0, 0), (3.0, 1.0, 0.5), 1.0, max_iter=1, n_extra=0)
    _assert_failed(res, "no_start_converged")
    assert {a.status for a in res.attempts} == {"Maximum_Iterations_Exceeded"}


# ----------------------------------------------------------------------------- interface


def test_seeded_and_repeatable():
    args = ((0.5, 0.5, 1.0), (1.0, 2.0, -2.0), 0.9, 1.1)
    a = solve_pose_wordfree(*args, seed=11, n_random=2, n_curves=1)
    b = solve_pose_wordfree(*args, seed=11, n_random=2, n_curves=1)
    assert a.time == b.time and np.array_equal(a.controls, b.controls)
    assert [x.label for x in a.attempts] == [x.label for x in b.attempts]
    assert a.starts_tried == len(a.attempts) >= 4
    assert a.starts_converged == sum(x.success for x in a.attempts)
    text = repr(a)
    assert len(text.splitlines()) == 3 and "time=" in text


def test_bad_input():
    with pytest.raises(ValueError, match="start"):
        solve_point_wordfree((0, 0), (1, 1), 1.0)
    with pytest.raises(ValueError, match="target"):
        solve_pose_wordfree((0, 0, 0), (1, 1), 1.0)
    with pytest.raises(ValueError, match="radius"):
        solve_point_wordfree((0, 0, 0), (1, 1), 0.0)
    with pytest.raises(ValueError, match="speed"):
        solve_point_wordfree((0, 0, 0), (1, 1), 1.0, -1.0)
    with pytest.raises(ValueError, match="n_intervals"):
        solve_point_wordfree((0, 0, 0), (1, 1), 1.0, n_intervals=0)
    with pytest.raises(ValueError, match="heading_form"):
        solve_pose_wordfree((0, 0, 0), (1, 1, 0), 1.0, heading_form="wrap")


def test_discretisation_bound_is_stated():
    assert wf.DISCRETISATION_BOUND == pytest.approx(8.0 / DEFAULT_N**2)
    assert wf.discretisation_bound(DEFAULT_N) == pytest.approx(wf.DISCRETISATION_BOUND)
    assert wf.discretisation_bound(2 * DEFAULT_N) < wf.DISCRETISATION_BOUND


def test_importing_it_through_the_package_loads_no_word_code():
    """``ocp/__init__`` re-exports lazily: ``import ocp.wordfree`` loads neither the
    word-seeded modules nor the closed forms."""
    code = ("import sys, ocp.wordfree\n"
            "print(' '.join(k for k in sys.modules if k.split('.')[0] in ('reach', 'ocp')))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120, cwd=str(PACKAGE.parents[1]))
    assert out.returncode == 0, out.stderr
    loaded = set(out.stdout.split())
    assert "ocp.wordfree" in loaded
    assert not loaded & {"ocp.words", "ocp.solve", "ocp.certified", "ocp.timefield",
                         "reach.dubins"}, loaded
