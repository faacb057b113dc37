"""The validation's disk rows: the eps-disk time against both OCP checks.

Every case of a point-target kind (all of :data:`~experiments.studies.validate_cases.KINDS`
but ``pose``) also checks the defender's minimum time to come within a capture radius eps
of its point (:func:`reach.dubins.solve_to_disk`, the closed form under test, a parameter
:data:`DiskClosedForm` of the run): the disk's centre is the case's point, the vehicle the
case's (the defender on a dominance boundary), and eps is drawn from the case's own
generator after the case itself (so the case's numbers do not change). Draws
(:func:`make_disk_spec`), each picked for a third of the rows (after the fallback below, at
``--n 1000 --seed 0``: 719 typical, 60 straight edges, 78 circle edges of 857 rows):

- ``typical``: eps uniform in (0, rho_A) of the paper's game for the paper's vehicles,
  in (0, 1.5 R) for random ones;
- ``straight_edge``: eps within 2 % of the straight part of the shortest path to the centre
  (where the "centre's time less eps" of the closed form stops applying);
- ``circle_edge``: eps within 5 % of the gap between the centre and the nearer turning
  circle (the disk just touching or just missing it).

An edge draw whose eps would exceed the typical range's top (or that has no such edge: no
straight, or a centre inside a circle) is a typical draw instead, and says so (eps
stays in a sensible range: with eps of 10 R the word-free search, a local one, missed the
optimum by a factor 3), and eps is kept below 0.95 times the start's distance to the centre
(the start outside the disk). Each row's kind is its regime: ``disk_far`` (the disk misses
both closed turning disks: the closed form's fact 3), ``disk_near`` (it meets one, the
centre outside both circles) or ``disk_inside`` (the centre inside a turning circle).

Checks: the word-seeded OCP with the terminal disk constraint (:func:`ocp.solve.solve_to_disk`,
seeded from the closed form's path and every word's path to the centre, cut at the disk)
must not beat the closed form by more than ``beaten_tol`` (relative) plus what its path's
endpoint miss could save (:func:`~experiments.studies.validate_checks.beats_closed_form`:
validate --n 1000 --seed 7, case 286, a row of 0.0029 time units that the OCP "beat" by
1.16e-8 with a path ending 1.14e-8 short of the disk). It is seeded from the
closed form's own path, so it can follow a wrong closed form; the word-free OCP
(:func:`ocp.wordfree.solve_disk_wordfree`, starts aimed at the disk's centre and rim, none
from the closed form) on the rows of the independent subset is the check that cannot: it
must not beat the closed form either (gap below
:data:`~experiments.studies.validate_checks.BEATEN_GAP`), and a row above its
discretisation bound after a restart from more generic starts is unresolved
(:func:`~experiments.studies.validate_checks.wordfree_check`). A failed solve is a
failure, never a number. Frames: global; time units as in :mod:`reach.params`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from experiments.studies.validate_cases import CaseSpec
from experiments.studies.validate_checks import (
    IndependentSolve,
    beats_closed_form,
    wordfree_check,
)
from ocp.mesh import Mesh
from ocp.solve import solve_to_disk as ocp_disk
from reach.dubins import solve_to_disk as cf_disk
from reach.dubins import solve_to_point as cf_point
from reach.params import GameParams

__all__ = ["DISK_DRAWS", "DISK_KINDS", "DiskClosedForm", "DiskRow", "DiskSpec",
           "disk_closed_form", "disk_row", "disk_rows_of", "make_disk_spec", "regime_of"]

DISK_KINDS = ("disk_far", "disk_near", "disk_inside")
"""The disk rows' kinds: their regimes (module docstring)."""
DISK_DRAWS = ("typical", "straight_edge", "circle_edge")
"""How a row's eps is drawn (module docstring)."""

DiskClosedForm = Callable[[tuple, tuple, float, float], float]
"""``disk_closed_form(start, centre, radius, eps) -> length``: the shortest length until
within eps of the centre; the closed form under test."""


def disk_closed_form(start: tuple, centre: tuple, radius: float, eps: float) -> float:
    """The closed form of :mod:`reach.dubins.disk` (:data:`DiskClosedForm`).

    Parameters
    ----------
    start : tuple of float
        Start configuration (x, y, heading), global frame.
    centre : tuple of float
        Disk centre (x, y), global frame.
    radius : float
        Turning radius (length), > 0.
    eps : float
        Capture radius (length), >= 0.

    Returns
    -------
    float
        Shortest length until within eps (length units).
    """
    return float(cf_disk(start, centre, radius, eps).length)


@dataclass(frozen=True, kw_only=True)
class DiskSpec:
    """One disk row before any solve.

    Attributes
    ----------
    kind : str
        Its regime, one of :data:`DISK_KINDS`.
    draw : str
        How eps was drawn, one of :data:`DISK_DRAWS`.
    role : str
        The vehicle's role in its case ("vehicle" or "defender").
    speed, turn_rate : float
        The vehicle (length / time, rad / time).
    start : tuple of float
        Start configuration (x, y, heading), global frame.
    centre : tuple of float
        Disk centre (x, y), global frame: the case's point.
    eps : float
        Capture radius (length), in (0, 0.95 |centre - start|).
    """

    kind: str
    draw: str
    role: str
    speed: float
    turn_rate: float
    start: tuple[float, float, float]
    centre: tuple[float, float]
    eps: float


def _local(start, centre, R) -> tuple[float, float]:
    c, s = math.cos(start[2]), math.sin(start[2])
    dx, dy = centre[0] - start[0], centre[1] - start[1]
    return (c * dx + s * dy) / R, (-s * dx + c * dy) / R


def _regime(xl: float, yl: float, e: float) -> str:
    """The regime of a disk of radius e about (xl, yl), start frame in radii."""
    d = min(math.hypot(xl, yl - 1.0), math.hypot(xl, yl + 1.0))
    if d < 1.0:
        return "disk_inside"
    return "disk_far" if d > 1.0 + e else "disk_near"


def regime_of(start: tuple, centre: tuple, radius: float, eps: float) -> str:
    """The regime of a disk row (module docstring), one of :data:`DISK_KINDS`.

    Parameters
    ----------
    start, centre, radius, eps
        As :func:`disk_closed_form` (global frame, lengths).

    Returns
    -------
    str
        ``disk_far``, ``disk_near`` or ``disk_inside``.
    """
    return _regime(*_local(start, centre, radius), eps / radius)


def make_disk_spec(spec: CaseSpec, rng: np.random.Generator) -> DiskSpec | None:
    """The disk row of a case (module docstring), drawn from the case's ``rng`` after the
    case; None for a pose case.

    Parameters
    ----------
    spec : CaseSpec
        The case (its point and vehicle; the defender's on a dominance boundary).
    rng : numpy.random.Generator
        The case's own generator, after
        :func:`~experiments.studies.validate_cases.make_case_spec` drew from it.

    Returns
    -------
    DiskSpec or None
        The row, global frame.
    """
    if spec.kind == "pose":
        return None
    tg = spec.targets[-1]  # the vehicle, or the defender (the second of a boundary pair)
    R = tg.speed / tg.turn_rate
    xl, yl = _local(tg.start, tg.target, R)
    dist = math.hypot(xl, yl) * R
    draw = DISK_DRAWS[int(rng.integers(len(DISK_DRAWS)))]
    u = float(rng.uniform(-1.0, 1.0))
    top = GameParams.paper().rho_A if spec.params == "paper" else 1.5 * R
    eps = float(rng.uniform(0.0, 1.0)) * top
    gap = min(math.hypot(xl, yl - 1.0), math.hypot(xl, yl + 1.0)) - 1.0
    edge = math.nan
    if draw == "straight_edge":
        path = cf_point(np.asarray(tg.start), np.asarray(tg.target), R)
        straight = float(path.segments[..., 1]) if str(path.words).endswith("S") else 0.0
        edge = straight * (1.0 + 0.02 * u) if straight > 0.0 else math.nan
    elif draw == "circle_edge" and gap > 0.0:
        edge = gap * R * (1.0 + 0.05 * u)
    if edge < top:  # False for NaN: no edge of that kind here, a typical eps
        eps = edge
    else:
        draw = "typical"
    if not 0.0 < eps < 0.95 * dist:
        eps = float(rng.uniform(0.05, 0.95)) * dist
    return DiskSpec(kind=_regime(xl, yl, eps / R), draw=draw, role=tg.role,
                    speed=tg.speed, turn_rate=tg.turn_rate, start=tg.start,
                    centre=(float(tg.target[0]), float(tg.target[1])), eps=eps)


@dataclass(frozen=True, kw_only=True)
class DiskRow:
    """One disk row solved: the closed form, the word-seeded OCP, the word-free OCP.

    Attributes
    ----------
    spec : DiskSpec
        The row.
    t_closed : float
        The closed form's time (time units).
    t_ocp, seed : float, str
        The word-seeded OCP's time (NaN if it failed) and its winning seed.
    success, status : bool, str
        Whether the word-seeded OCP converged, and its status.
    rel_err : float
        |t_ocp - t_closed| / t_closed (NaN if the OCP failed).
    beaten : bool
        The word-seeded OCP was shorter than the closed form by more than the tolerance
        and its endpoint miss.
    wall_time : float
        The word-seeded multi-start (s).
    seed_wall_times : tuple of float
        One entry per seed (s).
    independent : IndependentSolve or None
        The word-free check, when the case is in its subset.
    endpoint_error : float
        How far the word-seeded OCP's replayed path ends outside the disk (length; NaN if
        it failed).
    """

    spec: DiskSpec
    t_closed: float
    t_ocp: float
    seed: str
    success: bool
    status: str
    rel_err: float
    beaten: bool
    wall_time: float
    seed_wall_times: tuple[float, ...]
    independent: IndependentSolve | None = None
    endpoint_error: float = math.nan


def disk_row(ds: DiskSpec, mesh: Mesh, cf: DiskClosedForm, beaten_tol: float, *,
             independent: bool, n_intervals: int, seed: int) -> DiskRow:
    """Solve one disk row both ways (and word-free when ``independent``).

    Parameters
    ----------
    ds : DiskSpec
        The row.
    mesh : Mesh
        The word-seeded OCP's collocation mesh.
    cf : DiskClosedForm
        The closed form under test.
    beaten_tol : float
        Relative margin by which the OCP must be shorter to beat the closed form.
    independent : bool
        Also run the word-free OCP.
    n_intervals, seed : int
        Its mesh intervals N and the seed of its random starts.

    Returns
    -------
    DiskRow
        Times in time units.
    """
    R = ds.speed / ds.turn_rate
    t_cf = float(cf(ds.start, ds.centre, R, ds.eps)) / ds.speed
    res = ocp_disk(ds.start, ds.centre, ds.eps, ds.speed, ds.turn_rate, mesh=mesh)
    t = float(res.time) if res.success else math.nan
    ind = None if not independent else wordfree_check(
        ds.start, ds.centre, R, ds.speed, t_cf, eps=ds.eps, n_intervals=n_intervals, seed=seed)
    return DiskRow(spec=ds, t_closed=t_cf, t_ocp=t, seed=res.seed, success=res.success,
                   status=res.status, rel_err=abs(t - t_cf) / max(t_cf, 1e-12),
                   beaten=beats_closed_form(t_cf, t, res.endpoint_error / ds.speed, beaten_tol),
                   wall_time=res.wall_time, seed_wall_times=res.seed_wall_times,
                   independent=ind, endpoint_error=float(res.endpoint_error))


def disk_rows_of(cases: Sequence) -> list[tuple[int, DiskRow]]:
    """(case index, row) of every case that has a disk row, in case order.

    Parameters
    ----------
    cases : sequence of Case
        The validation's cases (:class:`~experiments.studies.validate.Case`).

    Returns
    -------
    list of (int, DiskRow)
    """
    return [(c.index, c.disk) for c in cases if getattr(c, "disk", None) is not None]
