"""The validation's second and third checks: the word-free search and the knock-out study.

- **Independent check** (:func:`independent_solves`): every target of a case is solved again
  by the word-free OCP of :mod:`ocp.wordfree` (uniform mesh of N intervals, exact arcs,
  generic starts only; no Dubins word anywhere). gap = (t_independent - t_closed) / t_closed.
  Every converged word-free path is exactly feasible, so gap < 0 beyond IPOPT's tolerance
  (:data:`BEATEN_GAP`) is a path shorter than the closed form: a defect of the closed form.
  gap >= 0 says the search found nothing shorter; the search is local and its own excess is
  bounded by ``discretisation_bound(N)`` = 8 / N^2, so it is no proof of optimality.
- **Knock-out** (:func:`knockout_solves`): the word-seeded OCP again, with the seed of the
  optimal word withheld (every seed with the closed form's word, and the winning seed). A
  case is recovered when the best of that OCP and the word-free search is within
  :data:`RECOVERY_RTOL` of the closed form: the validation would still have found the
  optimum had the word been missing from the closed form and from :mod:`ocp.words`.

Summaries over cases: :func:`summarize_independent`, :func:`summarize_knockout`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from ocp.mesh import Mesh
from ocp.solve import solve_to_point as ocp_point
from ocp.solve import solve_to_pose as ocp_pose
from ocp.wordfree import DEFAULT_N, discretisation_bound, solve_point_wordfree, solve_pose_wordfree
from ocp.words import point_seeds, pose_seeds

__all__ = [
    "BEATEN_GAP",
    "RECOVERY_RTOL",
    "IndependentSolve",
    "IndependentSummary",
    "KnockoutSolve",
    "KnockoutSummary",
    "closed_gap",
    "independent_solves",
    "knockout_solves",
    "summarize_disk_independent",
    "summarize_independent",
    "summarize_knockout",
]

BEATEN_GAP = -1e-7
"""An independent time below the closed form by more than this (relative) beats it."""
RECOVERY_RTOL = 1e-3
"""A knock-out case is recovered when the validation's best is within this (relative)."""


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
        Seconds of the solve.
    """

    t_independent: float
    gap: float
    success: bool
    status: str
    best_start: str
    wall_time: float


@dataclass(frozen=True, kw_only=True)
class KnockoutSolve:
    """One target re-solved without the optimal word's seed.

    Attributes
    ----------
    withheld : tuple of str
        The seed labels left out.
    t_word_seeded : float
        The remaining seeds' best time (time units; NaN if none converged).
    t_best : float
        Min of that and the word-free time (NaN if neither converged).
    gap : float
        (t_best - t_closed) / t_closed.
    alone : bool
        The word-seeded OCP alone came within :data:`RECOVERY_RTOL` of the closed form.
    wall_time : float
        Seconds of the word-seeded re-solve.
    """

    withheld: tuple[str, ...]
    t_word_seeded: float
    t_best: float
    gap: float
    alone: bool
    wall_time: float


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
        One per target, in order.
    """
    out = []
    for tg, tc in zip(targets, t_closed, strict=True):
        solve = solve_pose_wordfree if len(tg.target) == 3 else solve_point_wordfree
        res = solve(tg.start, tg.target, tg.speed / tg.turn_rate, tg.speed,
                    n_intervals=n_intervals, seed=seed)
        t = float(res.time) if res.success else math.nan
        out.append(IndependentSolve(t_independent=t, gap=closed_gap(t, tc),
                                    success=bool(res.success), status=res.status,
                                    best_start=res.best_start, wall_time=res.wall_time))
    return tuple(out)


def knockout_solves(targets, solves, independent: Sequence[IndependentSolve],
                    mesh: Mesh) -> tuple[KnockoutSolve, ...]:
    """The word-seeded OCP on each target without the seeds of the closed form's word
    (``solves[i].word_closed``) and without the winning seed (``solves[i].seed``).

    Parameters
    ----------
    targets : sequence of Target
        The case's targets, global frame.
    solves : sequence of Solve
        Their word-seeded solves (:class:`~experiments.studies.validate.Solve`).
    independent : sequence of IndependentSolve
        Their word-free solves (:func:`independent_solves`).
    mesh : Mesh
        The word-seeded OCP's collocation mesh.

    Returns
    -------
    tuple of KnockoutSolve
        One per target, in order.
    """
    out = []
    for tg, x, ind in zip(targets, solves, independent, strict=True):
        pose = len(tg.target) == 3
        R = tg.speed / tg.turn_rate
        seeds = (pose_seeds if pose else point_seeds)(np.asarray(tg.start), np.asarray(
            tg.target), R)
        keep = [sd.label for sd in seeds if sd.path.word != x.word_closed and sd.label != x.seed]
        withheld = tuple(sd.label for sd in seeds if sd.label not in keep)
        if x.seed != "generic":
            keep.append("generic")
        res = (ocp_pose if pose else ocp_point)(tg.start, tg.target, tg.speed, tg.turn_rate,
                                                mesh=mesh, seeds=keep)
        t_ws = float(res.time) if res.success else math.nan
        cands = [t for t in (t_ws, ind.t_independent) if math.isfinite(t)]
        t_best = min(cands) if cands else math.nan
        out.append(KnockoutSolve(withheld=withheld, t_word_seeded=t_ws, t_best=t_best,
                                 gap=closed_gap(t_best, x.t_closed),
                                 alone=bool(abs(closed_gap(t_ws, x.t_closed))
                                            <= RECOVERY_RTOL),
                                 wall_time=res.wall_time))
    return tuple(out)


@dataclass(frozen=True, kw_only=True)
class IndependentSummary:
    """The independent check over its cases (a case's gap: the min over its targets).

    Attributes
    ----------
    cases : int
        Cases checked.
    max_gap, median_gap, min_gap : float
        Over the cases whose every target converged (NaN if none).
    beaten, failures : tuple of int
        Indices of the cases with gap < :data:`BEATEN_GAP` / with a word-free solve that
        did not converge.
    within_1e3 : float
        Fraction of cases whose every target's gap is within [-1e-3, 1e-3].
    n_intervals, bound : int, float
        The mesh N and ``discretisation_bound(N)`` (relative).
    median_solve_time : float
        Seconds per word-free solve.
    above_bound : tuple of int
        Indices of the cases with a gap above ``bound``: the local search missed the closed
        form's minimum by more than its discretisation (no defect of the closed form).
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
    above_bound: tuple[int, ...] = ()


@dataclass(frozen=True, kw_only=True)
class KnockoutSummary:
    """The knock-out study: cases, how many the validation recovered (word-seeded without the
    optimal word plus word-free), and how many the word-seeded OCP alone recovered.

    Attributes
    ----------
    cases, recovered : int
        Cases in the study, and those whose every target came within
        :data:`RECOVERY_RTOL` of the closed form.
    recovered_fraction : float
        recovered / cases (NaN without cases).
    word_seeded_alone : int
        Cases the word-seeded OCP recovered without the word-free search.
    not_recovered : tuple of int
        Indices of the others.
    max_gap : float
        Largest relative gap over the targets (NaN if none finite).
    """

    cases: int
    recovered: int
    recovered_fraction: float
    word_seeded_alone: int
    not_recovered: tuple[int, ...]
    max_gap: float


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
    gaps = []
    for index, solves in done:
        g = [s.gap for s in solves]
        if all(math.isfinite(v) for v in g):
            gaps.append((index, min(g), max(abs(v) for v in g)))
    arr = np.array([g for _, g, _ in gaps], float)
    times = [s.wall_time for _, solves in done for s in solves]
    return IndependentSummary(
        cases=len(done),
        max_gap=float(arr.max()) if arr.size else math.nan,
        median_gap=float(np.median(arr)) if arr.size else math.nan,
        min_gap=float(arr.min()) if arr.size else math.nan,
        beaten=tuple(i for i, g, _ in gaps if g < BEATEN_GAP),
        failures=tuple(i for i, solves in done if not all(s.success for s in solves)),
        within_1e3=(sum(a <= 1e-3 for _, _, a in gaps) / len(done)) if done else math.nan,
        n_intervals=int(n_intervals), bound=discretisation_bound(n_intervals),
        median_solve_time=float(np.median(times)) if times else math.nan,
        above_bound=tuple(i for i, _, a in gaps if a > discretisation_bound(n_intervals)),
    )


def summarize_knockout(cases) -> KnockoutSummary:
    """Summary of the cases that have ``knockout``.

    Parameters
    ----------
    cases : sequence of Case
        The validation's cases (those without the study are skipped).

    Returns
    -------
    KnockoutSummary
    """
    done = [c for c in cases if c.knockout is not None]
    ok = [c.index for c in done
          if all(math.isfinite(k.gap) and abs(k.gap) <= RECOVERY_RTOL for k in c.knockout)]
    gaps = [k.gap for c in done for k in c.knockout if math.isfinite(k.gap)]
    return KnockoutSummary(
        cases=len(done), recovered=len(ok),
        recovered_fraction=len(ok) / len(done) if done else math.nan,
        word_seeded_alone=sum(all(k.alone for k in c.knockout) for c in done),
        not_recovered=tuple(c.index for c in done if c.index not in set(ok)),
        max_gap=max(gaps) if gaps else math.nan,
    )
