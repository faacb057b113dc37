"""The validation's knock-out study: the word-seeded OCP without the optimal word's seed.

:func:`knockout_solves` runs the word-seeded OCP again, with the seed of the optimal word
withheld (every seed with the closed form's word, and the winning seed). A case is
recovered when the best of that OCP and the word-free search is within
:data:`RECOVERY_RTOL` of the closed form: the validation would still have found the optimum
had the word been missing from the closed form and from :mod:`ocp.words`.

Summary over cases: :func:`summarize_knockout`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from experiments.studies.validate_checks import IndependentSolve, closed_gap
from ocp.mesh import Mesh
from ocp.solve import solve_to_point as ocp_point
from ocp.solve import solve_to_pose as ocp_pose
from ocp.words import point_seeds, pose_seeds

__all__ = ["RECOVERY_RTOL", "KnockoutSolve", "KnockoutSummary", "knockout_solves",
           "summarize_knockout"]

RECOVERY_RTOL = 1e-3
"""A knock-out case is recovered when the validation's best is within this (relative)."""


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
        Their word-free solves (:func:`~experiments.studies.validate_checks.independent_solves`).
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
