"""Validation of the closed-form Dubins times (reach.dubins) against CasADi minimum-time problems.

Random cases of seven kinds (:mod:`experiments.studies.validate_cases`: points far, near,
inside either turning circle, behind; poses; reachable-set and dominance-boundary points;
the paper's vehicles and random ones), each checked in up to three ways:

- **word-seeded check** (every case): the multi-start OCP of :mod:`ocp.solve`, seeded with
  every Dubins word (:mod:`ocp.words`, the closed form's own formulas) and a straight line.
  What it proves: the closed form picks the shortest of its candidate words and integrates
  them right (to the collocation tolerance, :data:`BEATEN_TOL`). What it does not: a word
  missing from both the closed form and :mod:`ocp.words` would go unseen.
- **independent check** (the first ``independent`` cases; they cover every kind and both
  vehicle sets): the word-free OCP of :mod:`ocp.wordfree`
  (:mod:`experiments.studies.validate_checks`). What it proves: a search that knows no
  Dubins word found no shorter path, and landed within its discretisation bound 8 / N^2
  above the closed form. A row above the bound is restarted from more generic starts and,
  still above it, is unresolved (the validation fails). What it does not: it is a local
  search, so "no shorter path found", not a proof of optimality.
- **knock-out study** (the first ``knockout`` cases, off by default,
  :mod:`experiments.studies.validate_knockout`): the word-seeded OCP without the optimal
  word's seed, plus the word-free search, must still find the optimum: evidence that the
  check above would catch a missing word.
- **disk rows** (every case with a point target, :mod:`experiments.studies.validate_disk`):
  the minimum time to come within a capture radius eps of the case's point, by the closed
  form of :mod:`reach.dubins.disk`, against the word-seeded OCP with the terminal disk
  constraint (seeded from the closed form's path: it must not beat the closed form) and,
  on the independent subset, the word-free one (the same, and within its bound). Their own
  kinds (``disk_far``, ``disk_near``, ``disk_inside``) and summaries; the point and pose
  summaries do not include them.

The closed forms under test are parameters (``closed_form``, default :func:`closed_form`;
``disk_closed_form``, default :func:`~experiments.studies.validate_disk.disk_closed_form`),
so a deliberately broken one can show that the checks fail. Cases run in worker processes
(:func:`experiments.io.run_jobs`); every case draws from its own ``SeedSequence`` child, so
the numbers do not depend on the number of workers. Frames: global; time units as in
:mod:`reach.params`. Entry point :func:`run_validation`; its records are in
:mod:`experiments.studies.validate_records`, its writers in
:mod:`experiments.studies.validate_report`. Given a
:class:`~experiments.io.checkpoint.Checkpoint`, a run keeps every finished case and reuses
the cases an interrupted run of the same inputs kept (the cases are seeded per index, so a
reused case is the one the run would compute).
"""

from __future__ import annotations

import math
import resource
import time as _time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from experiments.io.checkpoint import MISSING, Checkpoint
from experiments.io.progress import progress_bar
from experiments.io.workers import default_workers, run_jobs
from experiments.studies.validate_cases import KINDS, CaseSpec, Target, case_kind, make_case_spec
from experiments.studies.validate_checks import (
    beats_closed_form,
    independent_solves,
    summarize_disk_independent,
    summarize_independent,
)
from experiments.studies.validate_disk import (
    DISK_KINDS,
    DiskClosedForm,
    disk_closed_form,
    disk_row,
    disk_rows_of,
    make_disk_spec,
)
from experiments.studies.validate_knockout import knockout_solves, summarize_knockout
from experiments.studies.validate_records import Case, KindStats, Solve, ValidationReport
from ocp.mesh import Mesh
from ocp.solve import DEFAULT_MESH
from ocp.solve import solve_to_point as ocp_point
from ocp.solve import solve_to_pose as ocp_pose
from ocp.transcription import get_transcription
from ocp.wordfree import DEFAULT_N
from reach.dubins import solve_to_point as cf_point
from reach.dubins import solve_to_pose as cf_pose

__all__ = ["BEATEN_TOL", "DEFAULT_INDEPENDENT", "KINDS", "Case", "ClosedForm", "KindStats",
           "Solve", "ValidationInterrupted", "ValidationReport", "closed_form",
           "run_validation"]  # the records are re-exported from validate_records

BEATEN_TOL = 1e-6
"""The word-seeded OCP beats the closed form when shorter by more than this, relative, plus
the time its path's endpoint miss could save
(:func:`~experiments.studies.validate_checks.beats_closed_form`)."""
DEFAULT_INDEPENDENT = 200
"""Cases of the independent check by default (the CLI's ``--independent``): the first 200,
which cover every kind with both vehicle sets (the kinds in turn, the sets alternating
every 7 cases: 14 or 15 cases of each kind and set)."""

ClosedForm = Callable[[tuple, tuple, float], tuple[float, str]]
"""``closed_form(start, target, radius) -> (length, word)``: the shortest path's length and
word to a point (x, y) or a pose (x, y, heading); the closed form under test."""


def closed_form(start: tuple, target: tuple, radius: float) -> tuple[float, str]:
    """The closed forms of :mod:`reach.dubins` (:data:`ClosedForm`).

    Parameters
    ----------
    start : tuple of float
        Start configuration (x, y, heading), global frame.
    target : tuple of float
        A point (x, y) or a pose (x, y, heading), global frame.
    radius : float
        Turning radius (length), > 0.

    Returns
    -------
    length : float
        Shortest length (length units).
    word : str
        Its word (e.g. "LSR" or "RL").
    """
    cf = (cf_pose if len(target) == 3 else cf_point)(start, target, radius)
    return float(cf.length), str(cf.words)


# ------------------------------------------------------------------------------ one case


def _solve(tg: Target, mesh: Mesh, cf: ClosedForm) -> Solve:
    length, word = cf(tg.start, tg.target, tg.speed / tg.turn_rate)
    solve = ocp_pose if len(tg.target) == 3 else ocp_point
    res = solve(tg.start, tg.target, tg.speed, tg.turn_rate, mesh=mesh)
    t_cf = float(length) / tg.speed
    rel = abs(res.time - t_cf) / max(t_cf, 1e-12) if res.success else math.nan
    return Solve(role=tg.role, speed=tg.speed, turn_rate=tg.turn_rate, start=tg.start,
                 target=tg.target, t_closed=t_cf, word_closed=word, t_ocp=float(res.time),
                 seed=res.seed, success=res.success, status=res.status, rel_err=rel,
                 wall_time=res.wall_time, seed_wall_times=res.seed_wall_times,
                 endpoint_error=float(res.endpoint_error))


@dataclass(frozen=True, kw_only=True)
class CaseJob:
    """Everything a worker needs for case ``index`` (picklable)."""

    index: int
    seed: np.random.SeedSequence
    mesh: Mesh
    closed_form: ClosedForm
    disk_closed_form: DiskClosedForm
    independent: bool
    knockout: bool
    n_intervals: int
    disk: bool = True


def run_case(job: CaseJob) -> Case:
    """Build case ``job.index`` and run the checks the job asks for."""
    get_transcription("point", job.mesh)  # built once per process, outside the solve timings
    get_transcription("pose", job.mesh)
    get_transcription("disk", job.mesh)
    kind, params = case_kind(job.index)
    rng = np.random.default_rng(job.seed)
    spec: CaseSpec = make_case_spec(job.index, kind, params, rng)
    # after the case's own draws: those are unchanged
    ds = make_disk_spec(spec, rng) if job.disk else None
    solves = tuple(_solve(tg, job.mesh, job.closed_form) for tg in spec.targets)
    expected, boundary = spec.expected, math.nan
    if kind == "dominance_boundary" and all(x.success for x in solves):
        boundary = abs(solves[0].t_ocp - solves[1].t_ocp) / max(expected, 1e-12)
    elif kind == "reach_boundary" and solves[0].success:
        boundary = abs(solves[0].t_ocp - expected) / expected
    if math.isnan(expected):
        expected = solves[0].t_closed
    failed = not all(x.success for x in solves)
    beaten = any(x.success and beats_closed_form(x.t_closed, x.t_ocp,
                                                 x.endpoint_error / x.speed, BEATEN_TOL)
                 for x in solves)
    rel = math.nan if failed else max([x.rel_err for x in solves]
                                      + ([] if math.isnan(boundary) else [boundary]))
    ind = ko = None
    if job.independent or job.knockout:
        ind = independent_solves(spec.targets, [x.t_closed for x in solves], job.n_intervals,
                                 seed=job.index)
    if job.knockout:
        ko = knockout_solves(spec.targets, solves, ind, job.mesh)
    disk = None if ds is None else disk_row(
        ds, job.mesh, job.disk_closed_form, BEATEN_TOL, independent=job.independent,
        n_intervals=job.n_intervals, seed=job.index)
    return Case(index=job.index, kind=kind, params=params, solves=solves,
                expected=float(expected), boundary_err=float(boundary), rel_err=float(rel),
                beaten=bool(beaten), failed=bool(failed),
                independent=ind if job.independent else None, knockout=ko, disk=disk)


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


def _disk_stats(rows) -> KindStats:
    errs = np.array([r.rel_err for r in rows if r.success])
    per_seed = [t for r in rows for t in r.seed_wall_times]
    return KindStats(
        n=len(rows), n_failures=sum(not r.success for r in rows),
        n_beaten=sum(r.beaten for r in rows),
        max_rel_err=float(errs.max()) if len(errs) else math.nan,
        median_rel_err=float(np.median(errs)) if len(errs) else math.nan,
        median_solve_time=float(np.median([r.wall_time for r in rows])) if rows else math.nan,
        median_seed_time=float(np.median(per_seed)) if per_seed else math.nan,
    )


def _count(name: str, value: int | None, n: int) -> int:
    """A subset size: None means every case; else an integer >= 0, capped at ``n``."""
    if value is None:
        return n
    if not (isinstance(value, int | np.integer) and value >= 0):
        raise ValueError(f"{name} must be an integer >= 0 or None, got {value!r}")
    return min(int(value), n)


def run_validation(n: int, seed: int, progress: bool = True, mesh: Mesh | None = None, *,
                   independent: int | None = DEFAULT_INDEPENDENT, knockout: int | None = 0,
                   n_intervals: int = DEFAULT_N, workers: int | None = 1,
                   disk: int | None = None,
                   closed_form: ClosedForm = closed_form,
                   disk_closed_form: DiskClosedForm = disk_closed_form,
                   store: Checkpoint | None = None) -> ValidationReport:
    """Compare the closed forms with the OCPs on ``n`` random cases, the kinds in turn.

    Parameters
    ----------
    n : int
        Number of cases (>= 1); case ``i`` has kind ``KINDS[i % 7]``, and the parameter set
        alternates paper / random every 7 cases.
    seed : int
        Seed of the case generator (one ``SeedSequence`` child per case).
    progress : bool
        Show a progress bar on stderr.
    mesh : Mesh, optional
        Word-seeded OCP collocation mesh (default :data:`ocp.solve.DEFAULT_MESH`).
    independent : int or None
        The independent check on the first ``independent`` cases (None: all; 0: none).
    knockout : int or None
        The knock-out study on the first ``knockout`` cases (None: all; 0: none).
    n_intervals : int
        Mesh intervals N of the word-free OCP.
    workers : int or None
        Worker processes (None: every core; 1: inline).
    disk : int or None
        Disk rows on the first ``disk`` cases (None: all; 0: none; pose cases have none).
    closed_form : ClosedForm
        The closed form under test (default: :mod:`reach.dubins`).
    disk_closed_form : DiskClosedForm
        The eps-disk closed form under test (default: :mod:`reach.dubins.disk`).
    store : Checkpoint, optional
        Keeps each finished case (``case-<index>``) and reuses the cases it holds; its
        inputs (seed, subsets, mesh) are the caller's to check.

    Returns
    -------
    ValidationReport
        Every case and the summaries; the independent and knock-out summaries None when
        their subsets are empty.
    """
    if not (isinstance(n, int | np.integer) and n >= 1):
        raise ValueError(f"n must be an integer >= 1, got {n!r}")
    n_ind = _count("independent", independent, n)
    n_ko = _count("knockout", knockout, n)
    n_disk = _count("disk", disk, n)
    workers = default_workers(workers)
    mesh = DEFAULT_MESH if mesh is None else mesh
    wall0, cpu0 = _time.perf_counter(), _cpu_now()
    t0 = _time.perf_counter()
    get_transcription("point", mesh)
    get_transcription("pose", mesh)
    get_transcription("disk", mesh)
    build = _time.perf_counter() - t0
    children = np.random.SeedSequence(seed).spawn(n)
    # the expensive cases first, so that the pool ends evenly
    order = sorted(range(n), key=lambda i: (i >= max(n_ind, n_ko), i))
    jobs = [CaseJob(index=i, seed=children[i], mesh=mesh, closed_form=closed_form,
                    disk_closed_form=disk_closed_form, independent=i < n_ind,
                    knockout=i < n_ko, n_intervals=n_intervals, disk=i < n_disk)
            for i in order]
    found = {} if store is None else _kept_cases(store, n)
    jobs = [job for job in jobs if job.index not in found]
    bar = progress_bar(n, "validate", "case", enabled=progress)
    bar.update(len(found))
    try:
        for _, case in run_jobs(run_case, jobs, workers):
            found[case.index] = case
            if store is not None:
                store.save(f"case-{case.index}", case)
            bar.update(1)
    except KeyboardInterrupt:
        if not found:
            raise
        raise ValidationInterrupted(_report(seed, mesh, found, build, wall0, cpu0, workers,
                                            n_intervals, n_ind, n_ko), n) from None
    finally:
        bar.close()
    return _report(seed, mesh, found, build, wall0, cpu0, workers, n_intervals, n_ind, n_ko)


def _kept_cases(store: Checkpoint, n: int) -> dict[int, Case]:
    """The cases 0..n-1 that ``store`` holds and that check out (a Case of that index)."""
    def check(i: int):
        return lambda c: None if isinstance(c, Case) and c.index == i else f"not case {i}"

    found = {}
    for i in range(n):
        case = store.load(f"case-{i}", check(i))
        if case is not MISSING:
            found[i] = case
    return found


class ValidationInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`run_validation`, with the cases finished by then.

    Attributes
    ----------
    report : ValidationReport
        The report of the finished cases (its ``n``, fewer than ``total``).
    total : int
        The cases asked for.
    """

    def __init__(self, report: ValidationReport, total: int) -> None:
        super().__init__(f"{report.n} of {total} cases finished")
        self.report, self.total = report, total


def _report(seed, mesh, found, build, wall0, cpu0, workers, n_intervals, with_independent,
            with_knockout) -> ValidationReport:
    """The report of the ``found`` cases by index (all, or those before an interrupt)."""
    cases = [found[i] for i in sorted(found)]
    n = len(cases)
    ok = np.array([c.rel_err for c in cases if not c.failed])
    seeds = [t for c in cases for x in c.solves for t in x.seed_wall_times]
    rows = disk_rows_of(cases)
    disk_ok = np.array([r.rel_err for _, r in rows if r.success])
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
        cpu_time=_cpu_now() - cpu0, workers=workers,
        independent=summarize_independent(cases, n_intervals) if with_independent else None,
        knockout=summarize_knockout(cases) if with_knockout else None,
        disk_per_kind={k: _disk_stats([r for _, r in rows if r.spec.kind == k])
                       for k in DISK_KINDS if any(r.spec.kind == k for _, r in rows)},
        disk_max_rel_err=float(disk_ok.max()) if len(disk_ok) else math.nan,
        disk_median_rel_err=float(np.median(disk_ok)) if len(disk_ok) else math.nan,
        disk_beaten=tuple(c for c in cases if c.disk is not None and c.disk.beaten),
        disk_failures=tuple(c for c in cases if c.disk is not None and not c.disk.success),
        disk_independent=(summarize_disk_independent(cases, n_intervals)
                          if with_independent and rows else None),
    )


def _cpu_now() -> float:
    """CPU seconds (user + system) of this process and of its finished children."""
    me = resource.getrusage(resource.RUSAGE_SELF)
    ch = resource.getrusage(resource.RUSAGE_CHILDREN)
    return me.ru_utime + me.ru_stime + ch.ru_utime + ch.ru_stime
