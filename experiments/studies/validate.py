"""Validation of the closed-form Dubins times (reach.dubins) against the OCP ground truth (ocp).

Random cases of seven kinds, each with the paper's vehicles (defender speed 1, omega_D 0.5;
intruder nu 0.8, omega_A 1.5) or random ones, alternately:

- ``pose``: pose targets within 6 R;
- ``point_far`` (4-15 R), ``point_near`` (outside both turning circles, within 4 R),
  ``point_inside`` (inside one turning circle), ``point_behind`` (local x < 0);
- ``reach_boundary``: a point with closed-form time T, found by bisection along a random
  ray from the start (the boundary of R(xi0, T)); the OCP time must equal T;
- ``dominance_boundary``: a point where intruder and defender closed-form times are equal,
  found by bisection on the segment from the intruder to the defender (the boundary of the
  dominance region); both OCP times must agree.

Frames: global; time units as in :mod:`reach.params`. Entry point :func:`run_validation`;
writers :func:`write_csv`, :func:`write_figure`, :func:`report_to_json`,
:func:`format_report`, :func:`write_all` (CSV and figure into a directory).
"""

from __future__ import annotations

import csv
import math
import sys
import time as _time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ocp import DEFAULT_MESH, Mesh, get_transcription
from ocp import solve_to_point as ocp_point
from ocp import solve_to_pose as ocp_pose
from reach.dubins import solve_to_point as cf_point
from reach.dubins import solve_to_pose as cf_pose
from reach.params import GameParams

__all__ = [
    "BEATEN_TOL",
    "KINDS",
    "Case",
    "KindStats",
    "Solve",
    "ValidationReport",
    "format_report",
    "report_to_json",
    "run_validation",
    "write_all",
    "write_csv",
    "write_figure",
]

KINDS = ("pose", "point_far", "point_near", "point_inside", "point_behind",
         "reach_boundary", "dominance_boundary")
BEATEN_TOL = 1e-6
"""The OCP beats the closed form when shorter by more than this, relative."""
_CONTINUITY_TOL = 1e-9  # bisection end accepted as a boundary point (relative time gap)


@dataclass(frozen=True)
class Solve:
    """One target solved both ways.

    ``rel_err`` = |t_ocp - t_closed| / t_closed (NaN if the OCP failed); ``wall_time`` is
    the whole multi-start (s), ``seed_wall_times`` one entry per seed.
    """

    role: str
    speed: float
    turn_rate: float
    start: tuple[float, float, float]
    target: tuple[float, ...]
    t_closed: float
    word_closed: str
    t_ocp: float
    seed: str
    success: bool
    status: str
    rel_err: float
    wall_time: float
    seed_wall_times: tuple[float, ...]


@dataclass(frozen=True)
class Case:
    """One validation case.

    Attributes
    ----------
    index : int
    kind : str
        One of :data:`KINDS`.
    params : {"paper", "random"}
    solves : tuple of Solve
        One (two for ``dominance_boundary``: intruder, defender).
    expected : float
        The time the construction asks for: T (reach boundary), the common closed-form time
        (dominance boundary), else the closed-form time.
    boundary_err : float
        Reach boundary: |t_ocp - T| / T; dominance boundary: |t_ocp,A - t_ocp,D| / t; else
        NaN.
    rel_err : float
        Max over solves of ``rel_err`` and ``boundary_err``; NaN if a solve failed.
    beaten : bool
        The OCP was shorter than the closed form by more than :data:`BEATEN_TOL` (relative).
    failed : bool
        Some OCP solve failed.
    """

    index: int
    kind: str
    params: str
    solves: tuple[Solve, ...]
    expected: float
    boundary_err: float
    rel_err: float
    beaten: bool
    failed: bool


@dataclass(frozen=True)
class KindStats:
    """Summary of the cases of one kind (errors over converged cases only)."""

    n: int
    n_failures: int
    n_beaten: int
    max_rel_err: float
    median_rel_err: float
    median_solve_time: float
    median_seed_time: float


@dataclass(frozen=True)
class ValidationReport:
    """Result of :func:`run_validation`.

    ``median_solve_time``: seconds per target (the whole multi-start) after the build;
    ``median_seed_time``: seconds per seed; ``build_time``: the one-time NLP build (s).
    """

    n: int
    seed: int
    mesh: Mesh
    cases: tuple[Case, ...]
    max_rel_err: float
    median_rel_err: float
    closed_form_beaten: tuple[Case, ...]
    ocp_failures: tuple[Case, ...]
    per_kind: dict[str, KindStats]
    median_solve_time: float
    median_seed_time: float
    build_time: float
    wall_time: float


# ------------------------------------------------------------------------- case makers


def _vehicle(rng, params: str) -> tuple[float, float]:
    if params == "paper":
        g = GameParams.paper()
        return (1.0, g.omega_D) if rng.random() < 0.5 else (g.nu, g.omega_A)
    return float(rng.uniform(0.3, 2.0)), float(rng.uniform(0.2, 3.0))


def _start(rng) -> np.ndarray:
    return np.r_[rng.uniform(-30.0, 30.0, 2), rng.uniform(-math.pi, math.pi)]


def _to_global(start, xl, yl, R) -> np.ndarray:
    c, s = math.cos(start[2]), math.sin(start[2])
    return np.array([start[0] + R * (c * xl - s * yl), start[1] + R * (s * xl + c * yl)])


def _outside_circles(xl, yl) -> bool:
    return math.hypot(xl, yl - 1.0) > 1.0 and math.hypot(xl, yl + 1.0) > 1.0


def _local_point(rng, kind: str) -> tuple[float, float]:
    """A point in the start's local frame at unit radius, of the given kind."""
    while True:
        if kind == "point_inside":
            r, a = math.sqrt(rng.random()) * 0.999, rng.uniform(-math.pi, math.pi)
            side = 1.0 if rng.random() < 0.5 else -1.0
            return r * math.cos(a), side + r * math.sin(a)
        if kind == "point_far":
            d, a = rng.uniform(4.0, 15.0), rng.uniform(-math.pi, math.pi)
        elif kind == "point_near":
            d, a = rng.uniform(0.2, 4.0), rng.uniform(-math.pi, math.pi)
        else:  # behind
            d, a = rng.uniform(0.5, 6.0), rng.uniform(0.5 * math.pi, 1.5 * math.pi)
        xl, yl = d * math.cos(a), d * math.sin(a)
        if _outside_circles(xl, yl) and not (kind == "point_behind" and xl >= 0):
            return xl, yl


def _bisect_crossing(f: Callable[[np.ndarray], np.ndarray], rng, n_grid=256):
    """A root of f on [0, 1] by grid bracketing then bisection; None if only jumps.

    ``f`` maps parameters (k,) to values (k,); a bracket is accepted when the bisection
    ends where |f| is small (a continuous crossing, not a jump of the time field).
    """
    s = np.linspace(0.0, 1.0, n_grid)
    v = f(s)
    idx = np.flatnonzero((v[:-1] < 0) & (v[1:] >= 0) | (v[:-1] >= 0) & (v[1:] < 0))
    for i in rng.permutation(idx):
        lo, hi, flo = s[i], s[i + 1], v[i]
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            fm = f(np.array([mid]))[0]
            if (fm < 0) == (flo < 0):
                lo, flo = mid, fm
            else:
                hi = mid
        yield 0.5 * (lo + hi)


def _solve(role, speed, turn_rate, start, target, mesh) -> Solve:
    R = speed / turn_rate
    if len(target) == 3:
        cf = cf_pose(start, target, R)
        res = ocp_pose(start, target, speed, turn_rate, mesh=mesh)
    else:
        cf = cf_point(start, target, R)
        res = ocp_point(start, target, speed, turn_rate, mesh=mesh)
    t_cf = float(cf.length) / speed
    rel = abs(res.time - t_cf) / max(t_cf, 1e-12) if res.success else math.nan
    return Solve(role, float(speed), float(turn_rate), tuple(map(float, start)),
                 tuple(map(float, target)), t_cf, str(cf.words), float(res.time), res.seed,
                 res.success, res.status, rel, res.wall_time, res.seed_wall_times)


def _make_case(index, kind, params, rng, mesh) -> Case:
    expected, boundary = math.nan, math.nan
    if kind == "dominance_boundary":
        while True:
            if params == "paper":
                g = GameParams.paper()
                va, wa, wd = g.nu, g.omega_A, g.omega_D
            else:
                va, wa, wd = rng.uniform(0.3, 0.95), rng.uniform(0.3, 3.0), rng.uniform(0.2, 2.0)
            sa = _start(rng)
            d, a = rng.uniform(2.0, 20.0), rng.uniform(-math.pi, math.pi)
            sd = np.r_[sa[:2] + d * np.array([math.cos(a), math.sin(a)]),
                       rng.uniform(-math.pi, math.pi)]

            def gap(s, sa=sa, sd=sd, va=va, wa=wa, wd=wd):
                pts = sa[:2] + s[:, None] * (sd[:2] - sa[:2])
                ta = cf_point(sa, pts, va / wa).length / va
                td = cf_point(sd, pts, 1.0 / wd).length
                return ta - td

            for s in _bisect_crossing(gap, rng):
                pt = sa[:2] + s * (sd[:2] - sa[:2])
                ta = float(cf_point(sa, pt, va / wa).length) / va
                if abs(gap(np.array([s]))[0]) <= _CONTINUITY_TOL * max(ta, 1.0):
                    break
            else:
                continue
            break
        solves = (_solve("intruder", va, wa, sa, pt, mesh),
                  _solve("defender", 1.0, wd, sd, pt, mesh))
        expected = ta
        if all(x.success for x in solves):
            boundary = abs(solves[0].t_ocp - solves[1].t_ocp) / max(expected, 1e-12)
    else:
        v, w = _vehicle(rng, params)
        R = v / w
        start = _start(rng)
        if kind == "pose":
            d, a = rng.uniform(0.0, 6.0), rng.uniform(-math.pi, math.pi)
            target = np.r_[_to_global(start, d * math.cos(a), d * math.sin(a), R),
                           rng.uniform(-math.pi, math.pi)]
        elif kind == "reach_boundary":
            while True:
                T = rng.uniform(0.3, 12.0) / w
                a = rng.uniform(-math.pi, math.pi)
                ray = v * T * np.array([math.cos(a), math.sin(a)])

                def excess(s, start=start, ray=ray, T=T):
                    return cf_point(start, start[:2] + s[:, None] * ray, R).length / v - T

                found = None
                for s in _bisect_crossing(excess, rng):
                    if abs(excess(np.array([s]))[0]) <= _CONTINUITY_TOL * T:
                        found = s
                        break
                if found is not None:
                    break
            target = start[:2] + found * ray
            expected = T
        else:
            target = _to_global(start, *_local_point(rng, kind), R)
        solves = (_solve("vehicle", v, w, start, target, mesh),)
        if kind == "reach_boundary" and solves[0].success:
            boundary = abs(solves[0].t_ocp - expected) / expected
        if math.isnan(expected):
            expected = solves[0].t_closed
    failed = not all(x.success for x in solves)
    beaten = any(x.success and (x.t_closed - x.t_ocp) > BEATEN_TOL * max(x.t_closed, 1e-12)
                 for x in solves)
    rel = math.nan if failed else max([x.rel_err for x in solves]
                                      + ([] if math.isnan(boundary) else [boundary]))
    return Case(index, kind, params, solves, float(expected), float(boundary), float(rel),
                bool(beaten), bool(failed))


# ------------------------------------------------------------------------------ runner


def _stats(cases) -> KindStats:
    errs = np.array([c.rel_err for c in cases if not c.failed])
    per_target = [x.wall_time for c in cases for x in c.solves]
    per_seed = [t for c in cases for x in c.solves for t in x.seed_wall_times]
    return KindStats(
        n=len(cases),
        n_failures=sum(c.failed for c in cases),
        n_beaten=sum(c.beaten for c in cases),
        max_rel_err=float(errs.max()) if len(errs) else math.nan,
        median_rel_err=float(np.median(errs)) if len(errs) else math.nan,
        median_solve_time=float(np.median(per_target)) if per_target else math.nan,
        median_seed_time=float(np.median(per_seed)) if per_seed else math.nan,
    )


def run_validation(n: int, seed: int, progress: bool = True,
                   mesh: Mesh | None = None) -> ValidationReport:
    """Compare closed forms with the OCP on ``n`` random cases, the kinds in turn.

    Parameters
    ----------
    n : int
        Number of cases (>= 1); case ``i`` has kind ``KINDS[i % 7]``, and the parameter set
        alternates paper / random within each kind.
    seed : int
        Seed of the case generator (one ``SeedSequence`` child per case).
    progress : bool
        Show a tqdm progress bar on stderr.
    mesh : Mesh, optional
        OCP collocation mesh (default :data:`ocp.DEFAULT_MESH`).
    """
    if not (isinstance(n, int | np.integer) and n >= 1):
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    mesh = DEFAULT_MESH if mesh is None else mesh
    wall0 = _time.perf_counter()
    t0 = _time.perf_counter()
    get_transcription("point", mesh)
    get_transcription("pose", mesh)
    build = _time.perf_counter() - t0
    children = np.random.SeedSequence(seed).spawn(n)
    it = range(n)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="validate", unit="case", file=sys.stderr)
    cases = []
    for i in it:
        kind = KINDS[i % len(KINDS)]
        params = "paper" if (i // len(KINDS)) % 2 == 0 else "random"
        cases.append(_make_case(i, kind, params, np.random.default_rng(children[i]), mesh))
    ok = np.array([c.rel_err for c in cases if not c.failed])
    seeds = [t for c in cases for x in c.solves for t in x.seed_wall_times]
    return ValidationReport(
        n=n, seed=int(seed), mesh=mesh, cases=tuple(cases),
        max_rel_err=float(ok.max()) if len(ok) else math.nan,
        median_rel_err=float(np.median(ok)) if len(ok) else math.nan,
        closed_form_beaten=tuple(c for c in cases if c.beaten),
        ocp_failures=tuple(c for c in cases if c.failed),
        per_kind={k: _stats([c for c in cases if c.kind == k])
                  for k in KINDS if any(c.kind == k for c in cases)},
        median_solve_time=float(np.median([x.wall_time for c in cases for x in c.solves])),
        median_seed_time=float(np.median(seeds)) if seeds else math.nan,
        build_time=build, wall_time=_time.perf_counter() - wall0,
    )


# ------------------------------------------------------------------------------ writers


def _num(v: float) -> float | None:
    return None if v is None or not math.isfinite(v) else float(v)


def _case_json(c: Case) -> dict:
    return {
        "index": c.index, "kind": c.kind, "params": c.params, "expected": _num(c.expected),
        "boundary_err": _num(c.boundary_err), "rel_err": _num(c.rel_err),
        "beaten": c.beaten, "failed": c.failed,
        "solves": [{
            "role": x.role, "speed": x.speed, "turn_rate": x.turn_rate,
            "start": list(x.start), "target": list(x.target), "t_closed": _num(x.t_closed),
            "word_closed": x.word_closed, "t_ocp": _num(x.t_ocp), "seed": x.seed,
            "success": x.success, "status": x.status, "rel_err": _num(x.rel_err),
            "wall_time": x.wall_time,
        } for x in c.solves],
    }


def _stats_json(s: KindStats) -> dict:
    return {k: (_num(v) if isinstance(v, float) else v) for k, v in s.__dict__.items()}


def report_to_json(report: ValidationReport) -> dict:
    """JSON-safe dict (NaN -> None) with keys cases, max_rel_err, median_rel_err,
    closed_form_beaten, ocp_failures, per_kind, plus n, seed, timings and the mesh."""
    return {
        "cases": [_case_json(c) for c in report.cases],
        "max_rel_err": _num(report.max_rel_err),
        "median_rel_err": _num(report.median_rel_err),
        "closed_form_beaten": [_case_json(c) for c in report.closed_form_beaten],
        "ocp_failures": [_case_json(c) for c in report.ocp_failures],
        "per_kind": {k: _stats_json(s) for k, s in report.per_kind.items()},
        "n": report.n,
        "seed": report.seed,
        "median_solve_time": _num(report.median_solve_time),
        "median_seed_time": _num(report.median_seed_time),
        "build_time": report.build_time,
        "wall_time": report.wall_time,
        "mesh": {"intervals": report.mesh.intervals, "degree": report.mesh.degree,
                 "scheme": report.mesh.scheme},
    }


def format_report(report: ValidationReport) -> str:
    """A table per kind (one row each) and the totals."""
    head = (f"{'kind':<20}{'n':>6}{'fail':>6}{'beaten':>8}{'max rel err':>14}"
            f"{'median':>12}{'ms/target':>11}{'ms/seed':>9}")
    rows = [f"validation of closed forms against the OCP: {report.n} cases, seed "
            f"{report.seed}, mesh {report.mesh.intervals}x{report.mesh.degree} "
            f"{report.mesh.scheme}", head, "-" * len(head)]
    for k, s in report.per_kind.items():
        rows.append(f"{k:<20}{s.n:>6}{s.n_failures:>6}{s.n_beaten:>8}{s.max_rel_err:>14.3e}"
                    f"{s.median_rel_err:>12.3e}{1e3 * s.median_solve_time:>11.2f}"
                    f"{1e3 * s.median_seed_time:>9.2f}")
    rows.append("-" * len(head))
    rows.append(f"{'all':<20}{report.n:>6}{len(report.ocp_failures):>6}"
                f"{len(report.closed_form_beaten):>8}{report.max_rel_err:>14.3e}"
                f"{report.median_rel_err:>12.3e}{1e3 * report.median_solve_time:>11.2f}"
                f"{1e3 * report.median_seed_time:>9.2f}")
    rows.append(f"NLP build {report.build_time:.3f} s (once); total {report.wall_time:.1f} s")
    for c in report.closed_form_beaten:
        rows.append(f"BEATEN case {c.index} ({c.kind}): " + "; ".join(
            f"{x.role} closed {x.t_closed:.10g} ({x.word_closed}) ocp {x.t_ocp:.10g} "
            f"({x.seed}) start {x.start} target {x.target}" for x in c.solves))
    for c in report.ocp_failures:
        rows.append(f"FAILED case {c.index} ({c.kind}): " + "; ".join(
            f"{x.role} {x.status}" for x in c.solves if not x.success))
    return "\n".join(rows)


_CSV_SOLVE = ("role", "speed", "turn_rate", "x0", "y0", "psi0", "tx", "ty", "tpsi",
              "t_closed", "word_closed", "t_ocp", "seed", "success", "status", "rel_err",
              "wall_time")


def write_csv(report: ValidationReport, path: str | Path) -> Path:
    """One row per case; solve columns suffixed _1 and _2 (the second empty but for the
    dominance boundary). Returns the path."""
    path = Path(path)
    cols = ["index", "kind", "params", "expected", "boundary_err", "rel_err", "beaten",
            "failed"] + [f"{c}_{j}" for j in (1, 2) for c in _CSV_SOLVE]
    with path.open("w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(cols)
        for c in report.cases:
            row = [c.index, c.kind, c.params, repr(c.expected), repr(c.boundary_err),
                   repr(c.rel_err), int(c.beaten), int(c.failed)]
            for j in range(2):
                if j < len(c.solves):
                    x = c.solves[j]
                    tgt = list(x.target) + [""] * (3 - len(x.target))
                    row += [x.role, repr(x.speed), repr(x.turn_rate), *map(repr, x.start),
                            *(repr(v) if v != "" else "" for v in tgt), repr(x.t_closed),
                            x.word_closed, repr(x.t_ocp), x.seed, int(x.success), x.status,
                            repr(x.rel_err), repr(x.wall_time)]
                else:
                    row += [""] * len(_CSV_SOLVE)
            wr.writerow(row)
    return path


def write_figure(report: ValidationReport, path: str | Path) -> Path:
    """Closed-form vs OCP time scatter (by kind) and the histogram of log10 relative error."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = Path(path)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    for k in report.per_kind:
        xs = [(x.t_closed, x.t_ocp) for c in report.cases if c.kind == k for x in c.solves
              if x.success]
        if xs:
            a = np.array(xs)
            ax1.scatter(a[:, 0], a[:, 1], s=6, label=k)
    lim = max([x.t_closed for c in report.cases for x in c.solves] + [1.0])
    ax1.plot([0, lim], [0, lim], "k-", lw=0.6)
    ax1.set_xlabel("closed-form time")
    ax1.set_ylabel("OCP time")
    ax1.set_title("closed form vs OCP")
    ax1.legend(fontsize=7, markerscale=2)
    errs = np.array([x.rel_err for c in report.cases for x in c.solves if x.success])
    errs = np.log10(np.maximum(errs, 1e-16))
    ax2.hist(errs, bins=60)
    ax2.axvline(-5, color="r", lw=0.8, label="1e-5 target")
    ax2.set_xlabel("log10 relative error |t_ocp - t_closed| / t_closed")
    ax2.set_ylabel("solves")
    ax2.set_title(f"error distribution ({len(errs)} solves)")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def write_all(report: ValidationReport, out_dir: str | Path) -> dict[str, Path]:
    """Write ``validation_cases.csv`` and ``validation.png`` into ``out_dir`` (created if
    missing); returns {"csv": path, "figure": path}."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    return {"csv": write_csv(report, out / "validation_cases.csv"),
            "figure": write_figure(report, out / "validation.png")}
