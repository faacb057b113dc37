"""The validation's second check: the word-free search, and its summaries.

- **Independent check** (:func:`independent_solves`, :func:`wordfree_check`): every target
  of a case is solved again by the word-free OCP of :mod:`ocp.wordfree` (uniform mesh of N
  intervals, exact arcs, generic starts only; no Dubins word anywhere). gap = (t_independent
  - t_closed) / t_closed. Every converged word-free path is exactly feasible, so gap < 0
  beyond IPOPT's tolerance (:data:`BEATEN_GAP`) is a path shorter than the closed form: a
  defect of the closed form. 0 <= gap <= ``discretisation_bound(N)`` (= 8 / N^2) says the
  search found nothing shorter and landed within its bound: the two **agree** (a local
  search, so no proof of optimality). A gap above the bound agrees with nothing: either the
  search missed the optimum or the closed form is too short. Such a row is searched again
  from more generic starts (:data:`RESTART`, a seed of its own); if the best of both
  searches is still above the bound the row is **unresolved**, listed by case, and the
  validation fails (a closed form that overstated a time by 1 % where the search misses by
  51 % would otherwise go unseen).

Summaries over cases: :func:`summarize_independent`, :func:`summarize_disk_independent`;
the knock-out study is :mod:`experiments.studies.validate_knockout`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ocp.wordfree import (
    DEFAULT_N,
    discretisation_bound,
    solve_disk_wordfree,
    solve_point_wordfree,
    solve_pose_wordfree,
)

__all__ = [
    "BEATEN_GAP",
    "RESTART",
    "RESTART_AIMS",
    "RESTART_SEED",
    "IndependentSolve",
    "IndependentSummary",
    "beats_closed_form",
    "closed_gap",
    "independent_solves",
    "summarize_disk_independent",
    "summarize_independent",
    "wordfree_check",
]

BEATEN_GAP = -1e-7
"""An independent time below the closed form by more than this (relative) beats it."""
RESTART = {"n_random": 12, "n_curves": 8, "n_extra": 8, "n_refine": 4}
"""The more generic starts of a restarted word-free search (:func:`wordfree_check`): three
times the random curvature profiles and four times the random curves of the first search,
more extra starts and refined minima; a disk's search also aims at twice the rim points
(:data:`RESTART_AIMS`)."""
RESTART_AIMS = 8
"""Rim points of a disk the restarted search aims at (the first search: 4)."""
RESTART_SEED = 1_000_003
"""Added to a row's seed for its restart, so that its random starts are new ones."""


@dataclass(frozen=True, kw_only=True)
class IndependentSolve:
    """One target solved by the word-free OCP: its time, gap to the closed form, status.

    Attributes
    ----------
    t_independent : float
        The word-free OCP's time (time units; NaN if it failed).
    gap : float
        (t_independent - t_closed) / t_closed (NaN if it failed).
    success, status : bool, str
        Whether the word-free OCP converged, and its status.
    best_start : str
        The start whose refinement won ("" on failure).
    wall_time : float
        Seconds of the solve (both searches when restarted).
    restarted : bool
        The first search ended above the discretisation bound (or failed) and was restarted
        from more generic starts (:data:`RESTART`); the time is the best of both.
    first_gap : float
        The first search's gap when restarted (NaN if it failed or was not restarted).
    unresolved : bool
        The gap is still above ``discretisation_bound(N)`` after the restart: the search and
        the closed form do not agree (:func:`wordfree_check`).
    """

    t_independent: float
    gap: float
    success: bool
    status: str
    best_start: str
    wall_time: float
    restarted: bool = False
    first_gap: float = math.nan
    unresolved: bool = False


def closed_gap(t: float, t_closed: float) -> float:
    """The relative gap of a time to the closed form's.

    Parameters
    ----------
    t : float
        A check's time (time units; NaN for a failed solve).
    t_closed : float
        The closed form's time (time units), > 0 (below 1e-12 it counts as 1e-12).

    Returns
    -------
    float
        (t - t_closed) / t_closed, NaN when ``t`` is not finite.
    """
    return (t - t_closed) / max(t_closed, 1e-12) if math.isfinite(t) else math.nan


def beats_closed_form(t_closed: float, t_check: float, miss_time: float, rtol: float) -> bool:
    """Whether a check's time beats the closed form's: shorter by more than ``rtol``
    (relative) plus the time its path's endpoint miss could save (a path that ends
    ``miss`` short of the target is up to ``miss`` shorter than one that reaches it).

    Parameters
    ----------
    t_closed : float
        The closed form's time (time units).
    t_check : float
        The check's time (time units; NaN for a failed solve, which beats nothing).
    miss_time : float
        The check path's endpoint miss over the speed (time units; NaN counts as 0).
    rtol : float
        Relative tolerance of the check (its solver's accuracy).

    Returns
    -------
    bool
    """
    slack = miss_time if math.isfinite(miss_time) else 0.0
    return bool(math.isfinite(t_check)
                and t_closed - t_check > rtol * max(t_closed, 1e-12) + slack)


def wordfree_check(start: tuple, target: tuple, radius: float, speed: float, t_closed: float,
                   *, eps: float = 0.0, n_intervals: int = DEFAULT_N,
                   seed: int = 0) -> IndependentSolve:
    """The word-free OCP on one target against its closed-form time, restarted from more
    generic starts (:data:`RESTART`, seed ``seed + RESTART_SEED``) when its gap is above
    ``discretisation_bound(n_intervals)`` or it failed (module docstring).

    Parameters
    ----------
    start : tuple of float
        Start configuration (x, y, heading), global frame.
    target : tuple of float
        A point (x, y) or a pose (x, y, heading), global frame; with ``eps`` > 0 the centre
        (x, y) of a capture disk.
    radius, speed : float
        The vehicle's turning radius (length) and speed (length / time).
    t_closed : float
        The closed form's time (time units).
    eps : float
        Capture radius (length): 0 for a point or a pose, > 0 for a disk.
    n_intervals : int
        Mesh intervals N of the word-free OCP.
    seed : int
        Seed of its random starts.

    Returns
    -------
    IndependentSolve
        The best of the searches run; ``unresolved`` when still above the bound.
    """
    bound = discretisation_bound(n_intervals)

    def search(restart: bool):
        more = dict(RESTART, seed=seed + RESTART_SEED) if restart else {"seed": seed}
        if eps > 0.0:
            aims = {"n_aims": RESTART_AIMS} if restart else {}
            return solve_disk_wordfree(start, target, eps, radius, speed,
                                       n_intervals=n_intervals, **more, **aims)
        solve = solve_pose_wordfree if len(target) == 3 else solve_point_wordfree
        return solve(start, target, radius, speed, n_intervals=n_intervals, **more)

    runs = [search(False)]
    first = closed_gap(float(runs[0].time) if runs[0].success else math.nan, t_closed)
    restarted = not first <= bound  # above the bound, or failed (NaN)
    if restarted:
        runs.append(search(True))
    ok = [r for r in runs if r.success]
    best = min(ok, key=lambda r: r.time) if ok else runs[-1]
    t = float(best.time) if ok else math.nan
    gap = closed_gap(t, t_closed)
    return IndependentSolve(t_independent=t, gap=gap, success=bool(ok), status=best.status,
                            best_start=best.best_start,
                            wall_time=sum(r.wall_time for r in runs), restarted=restarted,
                            first_gap=first if restarted else math.nan,
                            unresolved=bool(gap > bound))


def independent_solves(targets, t_closed: Sequence[float], n_intervals: int = DEFAULT_N,
                       seed: int = 0) -> tuple[IndependentSolve, ...]:
    """The word-free OCP on each target (:class:`~experiments.studies.validate_cases.Target`)
    against its closed-form time ``t_closed``; ``seed`` seeds the random starts.

    Parameters
    ----------
    targets : sequence of Target
        The case's targets, global frame.
    t_closed : sequence of float
        Closed-form time of each target (time units).
    n_intervals : int
        Mesh intervals N of the word-free OCP.
    seed : int
        Seed of its random starts.

    Returns
    -------
    tuple of IndependentSolve
        One per target, in order (:func:`wordfree_check`).
    """
    return tuple(wordfree_check(tg.start, tg.target, tg.speed / tg.turn_rate, tg.speed, tc,
                                n_intervals=n_intervals, seed=seed)
                 for tg, tc in zip(targets, t_closed, strict=True))


@dataclass(frozen=True, kw_only=True)
class IndependentSummary:
    """The independent check over its cases (a case's gap: the min over its targets).

    Attributes
    ----------
    cases : int
        Cases checked.
    max_gap, median_gap, min_gap : float
        Over the cases whose every target converged (NaN if none): the largest gap of any
        of their targets, the median and the smallest of the cases' gaps.
    beaten, failures : tuple of int
        Indices of the cases with gap < :data:`BEATEN_GAP` / with a word-free solve that
        did not converge.
    within_1e3 : float
        Fraction of cases whose every target's gap is within [-1e-3, 1e-3].
    n_intervals, bound : int, float
        The mesh N and ``discretisation_bound(N)`` (relative).
    median_solve_time : float
        Seconds per word-free solve (both searches of a restarted one).
    unresolved : tuple of int
        Indices of the cases with a target still above ``bound`` after its restart: the
        search and the closed form do not agree (either may be wrong), and the validation
        fails.
    restarted : tuple of int
        Indices of the cases with a target whose first search ended above ``bound`` (or
        failed) and was restarted from more generic starts (resolved or not).
    """

    cases: int
    max_gap: float
    median_gap: float
    min_gap: float
    beaten: tuple[int, ...]
    failures: tuple[int, ...]
    within_1e3: float
    n_intervals: int
    bound: float
    median_solve_time: float
    unresolved: tuple[int, ...] = ()
    restarted: tuple[int, ...] = ()


def summarize_independent(cases, n_intervals: int) -> IndependentSummary:
    """Summary of the :class:`~experiments.studies.validate.Case` that have ``independent``.

    Parameters
    ----------
    cases : sequence of Case
        The validation's cases (those without the check are skipped).
    n_intervals : int
        Mesh intervals N the check used.

    Returns
    -------
    IndependentSummary
    """
    return _summarize([(c.index, c.independent) for c in cases if c.independent is not None],
                      n_intervals)


def summarize_disk_independent(cases, n_intervals: int) -> IndependentSummary:
    """:func:`summarize_independent` over the disk rows (``Case.disk``) that have it.

    Parameters
    ----------
    cases : sequence of Case
        The validation's cases (those without a checked disk row are skipped).
    n_intervals : int
        Mesh intervals N the check used.

    Returns
    -------
    IndependentSummary
        A case's gap is its disk row's.
    """
    return _summarize([(c.index, (c.disk.independent,)) for c in cases
                       if getattr(c, "disk", None) is not None
                       and c.disk.independent is not None], n_intervals)


def _summarize(done, n_intervals: int) -> IndependentSummary:
    """The summary of (case index, its IndependentSolves) pairs."""
    gaps = []  # (case, min gap, max gap, max |gap|) of the cases whose targets converged
    for index, solves in done:
        g = [s.gap for s in solves]
        if all(math.isfinite(v) for v in g):
            gaps.append((index, min(g), max(g), max(abs(v) for v in g)))
    arr = np.array([g[1] for g in gaps], float)
    times = [s.wall_time for _, solves in done for s in solves]
    return IndependentSummary(
        cases=len(done),
        max_gap=max(g[2] for g in gaps) if gaps else math.nan,
        median_gap=float(np.median(arr)) if arr.size else math.nan,
        min_gap=float(arr.min()) if arr.size else math.nan,
        beaten=tuple(g[0] for g in gaps if g[1] < BEATEN_GAP),
        failures=tuple(i for i, solves in done if not all(s.success for s in solves)),
        within_1e3=(sum(g[3] <= 1e-3 for g in gaps) / len(done)) if done else math.nan,
        n_intervals=int(n_intervals), bound=discretisation_bound(n_intervals),
        median_solve_time=float(np.median(times)) if times else math.nan,
        unresolved=tuple(i for i, solves in done if any(s.unresolved for s in solves)),
        restarted=tuple(i for i, solves in done if any(s.restarted for s in solves)),
    )
