"""The records of a validation (:mod:`experiments.studies.validate`): one target solved both
ways (:class:`Solve`), one case (:class:`Case`), the summary of a kind (:class:`KindStats`)
and the whole report (:class:`ValidationReport`).

Frames: global; times in the units of :mod:`reach.params`; wall times in seconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from experiments.studies.validate_checks import IndependentSolve, IndependentSummary
from experiments.studies.validate_disk import DiskRow
from experiments.studies.validate_knockout import KnockoutSolve, KnockoutSummary
from ocp.mesh import Mesh

__all__ = ["Case", "KindStats", "Solve", "ValidationReport"]


@dataclass(frozen=True, kw_only=True)
class Solve:
    """One target solved both ways (closed form, word-seeded OCP).

    Attributes
    ----------
    role : str
        "vehicle", or "intruder" / "defender" on a dominance boundary.
    speed, turn_rate : float
        The vehicle (length / time, rad / time).
    start, target : tuple of float
        Start configuration and target point or pose, global frame.
    t_closed, word_closed : float, str
        Closed-form time (time units) and word.
    t_ocp, seed : float, str
        The OCP's time (NaN if it failed) and its winning seed.
    success, status : bool, str
        Whether the OCP converged, and its status.
    rel_err : float
        |t_ocp - t_closed| / t_closed (NaN if the OCP failed).
    wall_time : float
        The whole multi-start (s).
    seed_wall_times : tuple of float
        One entry per seed (s).
    endpoint_error : float
        How far the OCP's replayed path ends from the target (length; NaN if it failed).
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
    endpoint_error: float = math.nan


@dataclass(frozen=True, kw_only=True)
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
    independent : tuple of IndependentSolve or None
        The word-free check of each solve, when this case is in its subset.
    knockout : tuple of KnockoutSolve or None
        The knock-out re-solve of each solve, when this case is in its subset.
    disk : DiskRow or None
        The disk row of a point-target case (None for a pose); its own checks, not part of
        ``rel_err``, ``beaten`` or ``failed``.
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
    independent: tuple[IndependentSolve, ...] | None = None
    knockout: tuple[KnockoutSolve, ...] | None = None
    disk: DiskRow | None = None

    def __repr__(self) -> str:
        return (f"Case({self.index}, {self.kind}, {self.params}, rel_err={self.rel_err:.3g}, "
                f"beaten={self.beaten}, failed={self.failed})")


@dataclass(frozen=True, kw_only=True)
class KindStats:
    """Summary of the cases of one kind (errors over converged cases only).

    Attributes
    ----------
    n, n_failures, n_beaten : int
        Cases, those with a failed OCP solve, those where the OCP beat the closed form.
    max_rel_err, median_rel_err : float
        Relative time error (``Case.rel_err``) over the converged cases (NaN if none).
    median_solve_time, median_seed_time : float
        Seconds per target (whole multi-start) and per seed (one IPOPT solve).
    """

    n: int
    n_failures: int
    n_beaten: int
    max_rel_err: float
    median_rel_err: float
    median_solve_time: float
    median_seed_time: float


@dataclass(frozen=True, kw_only=True)
class ValidationReport:
    """Result of :func:`run_validation`.

    Attributes
    ----------
    n, seed : int
        Cases run and the generator's seed.
    mesh : Mesh
        The word-seeded OCP's collocation mesh.
    cases : tuple of Case
        In index order.
    max_rel_err, median_rel_err : float
        Relative time error over the converged cases (NaN if none).
    closed_form_beaten, ocp_failures : tuple of Case
        Cases where the OCP beat the closed form; cases with a failed OCP solve.
    per_kind : dict of str to KindStats
        Per case kind present.
    median_solve_time : float
        Seconds per target (the whole multi-start) after the build.
    median_seed_time : float
        Seconds per seed (one IPOPT solve).
    build_time : float
        The one-time NLP build in this process (s).
    wall_time, cpu_time : float
        The whole run (s; CPU of this process and its finished workers).
    workers : int
        Worker processes used.
    independent, knockout : IndependentSummary, KnockoutSummary or None
        The other checks' summaries (None when not run).
    sets : object or None
        The sets' consistency check (None when not run;
        :mod:`experiments.studies.validate_sets`).
    disk_per_kind : dict of str to KindStats
        The disk rows' word-seeded check per disk kind present.
    disk_max_rel_err, disk_median_rel_err : float
        Over the converged disk rows (NaN if none).
    disk_beaten, disk_failures : tuple of Case
        Cases whose disk row's word-seeded OCP beat the closed form / failed.
    disk_independent : IndependentSummary or None
        The word-free check over the disk rows of the independent subset.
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
    cpu_time: float = math.nan
    workers: int = 1
    independent: IndependentSummary | None = None
    knockout: KnockoutSummary | None = None
    sets: object | None = None
    disk_per_kind: dict[str, KindStats] = field(default_factory=dict)
    disk_max_rel_err: float = math.nan
    disk_median_rel_err: float = math.nan
    disk_beaten: tuple[Case, ...] = ()
    disk_failures: tuple[Case, ...] = ()
    disk_independent: IndependentSummary | None = None

    def __repr__(self) -> str:
        return (f"ValidationReport(n={self.n}, seed={self.seed}, max_rel_err="
                f"{self.max_rel_err:.3g}, beaten={len(self.closed_form_beaten)}, "
                f"failures={len(self.ocp_failures)}, disk beaten={len(self.disk_beaten)}, "
                f"disk failures={len(self.disk_failures)})")

    @property
    def bad(self) -> bool:
        """Some check beat a closed form, some solve failed, or a word-free row stayed above
        its discretisation bound after its restart (unresolved): the CLI's exit status 1."""
        ind = [s for s in (self.independent, self.disk_independent) if s is not None]
        return bool(self.closed_form_beaten or self.ocp_failures or self.disk_beaten
                    or self.disk_failures
                    or any(s.beaten or s.failures or s.unresolved for s in ind))
