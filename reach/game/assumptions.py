"""The paper's parametric assumptions, and the exact conditions they stand in for.

Every check is a :class:`Check`: whether it holds, its two sides and the margin (positive
exactly when it holds), a note, and which later results rest on it. Frames: the head-on
local frame of :mod:`reach.game.engagement` (target at the origin, arrival angle 0) for the
per-reading checks; the global frame (target at the origin) for the witness of
Assumption 1 as worded. Lengths in the paper's units, times with the defender's speed 1.

Notation: rho_hat = r_T + rho_T - rho_A, the largest radius from which a defender cannot be
sensed by an intruder on the TSR boundary circle (radius r_T + rho_T).

The checks, for each reading of r_D* (:data:`reach.game.readings.PAPER_READINGS`; ``<reading>`` is
``pointwise`` or ``head_on``, :func:`reach.game.readings.reading_slug`):

``assumption1_head_on_<reading>_disjoint``
    C at the head-on engagement with r = r_D* misses the target: lhs = min |x| over C (0 when
    C contains the centre), rhs = r_T. r_D* is an infimum, so at r_D* itself C may touch the
    target circle; touching (within ``TOUCH_TOL``) counts as holding.
``assumption1_head_on_<reading>_max_radius``
    lhs = max |x| over the same C, rhs = rho_hat.
``assumption1_as_worded``
    "There exist xi_A, xi_D with |x_A - x_D| = rho_A" meeting both conditions: lhs = the
    best worst margin w = min(min |x| - r_T, rho_hat - max |x|) a seeded search found, rhs =
    0 (:mod:`reach.game.as_worded`; no witness found is evidence, not proof, that none
    exists).
``assumption2_as_stated``
    rho_hat + (pi + atan m) / omega_D <= rho_T / nu, m = 2 rho_hat omega_D / (rho_hat^2 - 1),
    evaluated as printed.
``reset_<reading>``
    The condition behind Assumption 2: the free-heading Dubins time of the defender from its
    capture-circle configuration (x_cap, psi_cap) to the target centre, lhs, against
    rhs = rho_T / nu, the time an intruder needs from the TSR boundary circle to the target
    circle (radius r_T): the breach that ends a game the defender gives up, after which the
    next intruder appears with the defender required at the centre.
``capture_inside_tsr_<reading>``
    r_T < r_cap < r_T + rho_T: lhs = r_cap, rhs = r_T + rho_T, margin the smaller of the two
    gaps.
``deadlock_<reading>``
    The case the paper rules out: the defender sensed (distance <= rho_A) by an intruder not
    inside the TSR (|x_A| >= r_T + rho_T). Under the strategy an intruder is outside the
    open TSR only on the boundary circle: when it appears (the defender is then at the centre
    or on the capture circle) and, when r_D* = rho_hat, at the engagement itself. So the
    condition is r_cap < rho_hat (an intruder appearing anywhere on the boundary circle is
    more than rho_A from the defender) and r_D* <= rho_hat (the engaging intruder, at
    r_D* + rho_A, is not outside the circle): lhs = max(r_D*, r_cap), rhs = rho_hat.

When a capture point is not unique (:class:`reach.game.capture.CapturePoint` gives ranges), the
checks take the worst case: the capture-radius range of the minimizers for
``capture_inside_tsr`` and ``deadlock``, and for ``reset`` the longest return time over every
capture candidate (a superset of the minimizers, so conservative). When p1* = 0 no capture
ever happens and these checks are flagged moot in their notes. A check that cannot be
evaluated (r_D* undefined, no capture point, a region the grid cannot resolve) has
``holds = None`` and says why.

The checks that read the capture point (``reset``, ``capture_inside_tsr``, ``deadlock``) and
:func:`~reach.game.capture_checks.return_time` live in :mod:`reach.game.capture_checks`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from reach.game.analysis import Analysis, analyze_reading
from reach.game.as_worded import SearchOptions, as_worded_check
from reach.game.capture_checks import (
    capture_inside_check,
    deadlock_check,
    reset_check,
    return_time,
)
from reach.game.checks import DEPENDS, Check, undefined_check
from reach.game.reading_result import ReadingResult
from reach.game.readings import PAPER_READINGS, reading_slug
from reach.params import GameParams
from reach.sets.dominance import ResolutionError

__all__ = [
    "TOUCH_TOL",
    "AssumptionReport",
    "assumption2_check",
    "assumption2_sides",
    "check_assumptions",
]

TOUCH_TOL = 1e-7  #: relative (to r_T + rho_T) tolerance for "C touches the target circle"


@dataclass(frozen=True)
class AssumptionReport:
    """Every check for one parameter set.

    Attributes
    ----------
    params : GameParams
    checks : tuple of Check
    analysis : Analysis or None
        The analysis the per-reading checks were read from.
    """

    params: GameParams
    checks: tuple[Check, ...]
    analysis: Analysis | None = field(default=None, repr=False, compare=False)

    def __repr__(self) -> str:
        p = self.params
        failed = ", ".join(self.failed) or "none"
        return (f"AssumptionReport(r_T={p.r_T:g}, rho_T={p.rho_T:g}, rho_A={p.rho_A:g}, "
                f"nu={p.nu:g}, omega_A={p.omega_A:g}, omega_D={p.omega_D:g}: "
                f"{len(self.checks)} checks, holds={self.holds}, failed: {failed})")

    def __getitem__(self, name: str) -> Check:
        for c in self.checks:
            if c.name == name:
                return c
        raise KeyError(name)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(c.name for c in self.checks)

    @property
    def failed(self) -> tuple[str, ...]:
        """Names of the checks that fail or cannot be evaluated."""
        return tuple(c.name for c in self.checks if c.holds is not True)

    @property
    def holds(self) -> bool:
        """True when every check holds."""
        return not self.failed


# ------------------------------------------------------------------------------ helpers


def assumption2_sides(params: GameParams) -> tuple[float | None, float, float | None]:
    """(lhs, rhs, m) of Assumption 2 exactly as printed; lhs, m None when rho_hat^2 = 1.

    Parameters
    ----------
    params : GameParams
        The game's parameters.

    Returns
    -------
    lhs : float or None
        rho_hat + (pi + atan m) / omega_D (time, as printed); None when rho_hat^2 = 1.
    rhs : float
        rho_T / nu (time).
    m : float or None
        2 rho_hat omega_D / (rho_hat^2 - 1); None when rho_hat^2 = 1.

    See Also
    --------
    reach.game.assumption2_check : As a check.

    Examples
    --------
    >>> from reach.game import assumption2_sides
    >>> from reach.params import GameParams
    >>> [round(v, 4) for v in assumption2_sides(GameParams.paper())]
    [33.3573, 25.0, 0.0371]
    """
    rh = params.r_max
    denom = rh * rh - 1.0
    rhs = params.rho_T / params.nu
    if denom == 0.0:
        return None, rhs, None
    m = 2.0 * rh * params.omega_D / denom
    return rh + (math.pi + math.atan(m)) / params.omega_D, rhs, m


# ------------------------------------------------------------------------------ checks


def _assumption1_head_on(params: GameParams, rr: ReadingResult | None, slug: str,
                         why: str) -> list[Check]:
    base = f"assumption1_head_on_{slug}"
    if rr is None or rr.boundary is None:
        why = why or (rr.notes[0] if rr is not None and rr.notes else "r_D* undefined")
        return [undefined_check(base + "_disjoint", "disjoint", why),
                undefined_check(base + "_max_radius", "max_radius", why)]
    b = rr.boundary
    rT, rh = params.r_T, params.r_max
    near = b.closest_to((0.0, 0.0))
    far = b.farthest_from((0.0, 0.0))
    tol = TOUCH_TOL * params.r_spawn
    lo = float(near.distance)
    m1 = lo - rT
    if near.inside:
        n1 = (f"C at r = r_D* = {rr.r_D:.6g} contains the target centre: the engagement does "
              "not keep the intruder's dominance region off the target")
    elif m1 < -tol:
        n1 = (f"C at r = r_D* = {rr.r_D:.6g} enters the target (closest point "
              f"({near.point[0]:.6g}, {near.point[1]:.6g}), local frame)")
    elif m1 <= tol:
        n1 = (f"C at r = r_D* = {rr.r_D:.6g} touches the target circle at "
              f"({near.point[0]:.6g}, {near.point[1]:.6g}) (local frame): r_D* is the infimum "
              "of the radii whose C misses the target")
    else:
        n1 = f"C at r = r_D* = {rr.r_D:.6g} stays {m1:.6g} off the target circle"
    hi = float(far.distance)
    m2 = rh - hi
    n2 = (f"farthest point of C at r = r_D* = {rr.r_D:.6g}: ({far.point[0]:.6g}, "
          f"{far.point[1]:.6g}) (local frame); rhs = rho_hat = r_T + rho_T - rho_A")
    if m2 < -tol:
        n2 += "; C reaches within rho_A of the TSR boundary circle"
    return [
        Check(name=base + "_disjoint", holds=bool(m1 >= -tol), lhs=lo, rhs=rT, margin=m1,
              note=n1, depends_on=DEPENDS["disjoint"]),
        Check(name=base + "_max_radius", holds=bool(m2 >= -tol), lhs=hi, rhs=rh, margin=m2,
              note=n2, depends_on=DEPENDS["max_radius"]),
    ]


def assumption2_check(params: GameParams) -> Check:
    """The check ``assumption2_as_stated`` (module docstring).

    Parameters
    ----------
    params : GameParams
        The game's parameters.

    Returns
    -------
    Check
        lhs, rhs of Assumption 2 as printed (time), ``holds = lhs <= rhs``; ``holds`` is None
        when rho_hat^2 = 1 makes m infinite. The note gives the dimensionally consistent form.

    See Also
    --------
    reach.game.assumption2_sides : Its two sides and m.
    reach.game.check_assumptions : Every check.

    Examples
    --------
    >>> from reach.game import assumption2_check
    >>> from reach.params import GameParams
    >>> c = assumption2_check(GameParams.paper())
    >>> c.holds, round(c.lhs, 4), round(c.rhs, 4)
    (False, 33.3573, 25.0)
    """
    lhs, rhs, m = assumption2_sides(params)
    rh = params.r_max
    RD = params.R_D
    unit = ("evaluated as printed: rho_hat^2 - 1 adds a length squared to a pure number, so "
            "m (and the result) changes with the unit of length")
    if lhs is None:
        return Check(name="assumption2_as_stated", holds=None, lhs=None, rhs=rhs, margin=None,
                     note=f"undefined: rho_hat^2 - 1 = 0 (rho_hat = {rh:.6g}) makes m "
                     "infinite; " + unit, depends_on=DEPENDS["assumption2"])
    # the dimensionally consistent form: the time to turn from (rho_hat, 0) heading radially
    # out onto the tangent to the centre (2 atan(R_D / rho_hat) past pi), then go straight
    # rho_hat; equal to the printed one when omega_D = 1
    consistent = float(return_time(params, (rh, 0.0, 0.0)))
    note = (f"m = {m:.6g}; {unit}. The consistent form m = 2 rho_hat R_D / (rho_hat^2 - R_D^2), "
            f"R_D = 1/omega_D = {RD:.6g}, is the Dubins time from (rho_hat, 0) heading "
            f"radially out to the centre: {consistent:.6g} (equal to the printed form when "
            "omega_D = 1)")
    if m < 0:
        note += "; m < 0 (rho_hat < 1), so atan m < 0"
    return Check(name="assumption2_as_stated", holds=bool(lhs <= rhs), lhs=lhs, rhs=rhs,
                 margin=rhs - lhs, note=note, depends_on=DEPENDS["assumption2"])


# ------------------------------------------------------------------------------ entry


def check_assumptions(
    params: GameParams,
    analysis: Analysis | None = None,
    search: SearchOptions | None = None,
) -> AssumptionReport:
    """Check the paper's assumptions, and the conditions behind them, for ``params``.

    Parameters
    ----------
    params : GameParams
    analysis : Analysis, optional
        The result of :func:`reach.game.analysis.analyze` for ``params``; the per-reading checks
        cover the readings it has. When not given, both readings are run here.
    search : SearchOptions, optional
        Effort of the search behind ``assumption1_as_worded``.

    Returns
    -------
    AssumptionReport
        The checks in the order: Assumption 1 at the head-on engagement (per reading),
        Assumption 1 as worded, Assumption 2 as stated, then reset, capture inside the TSR
        and deadlock (per reading).

    See Also
    --------
    reach.game.assumption2_check : Assumption 2 alone.
    reach.game.as_worded_check : Assumption 1 as worded alone.

    Examples
    --------
    >>> from reach.game import SearchOptions, check_assumptions
    >>> from reach.params import GameParams
    >>> report = check_assumptions(GameParams.paper(), search=SearchOptions(n_shapes=4))
    >>> report['assumption2_as_stated'].holds, report['reset_head_on'].holds
    (False, True)
    """
    if not isinstance(params, GameParams):
        raise TypeError(f"params must be a GameParams, got {type(params).__name__}")
    if analysis is not None and analysis.params != params:
        raise ValueError("analysis was computed for other parameters than params")
    search = SearchOptions() if search is None else search
    readings: dict[str, ReadingResult | None] = {}
    why: dict[str, str] = {}
    for name in PAPER_READINGS if analysis is None else tuple(analysis.readings):
        if analysis is not None:
            readings[name] = analysis.readings[name]
            continue
        try:
            readings[name] = analyze_reading(params, name)
        except ResolutionError as exc:
            readings[name] = None
            why[name] = str(exc)
    if analysis is None and all(r is not None for r in readings.values()):
        analysis = Analysis(params, dict(readings))
    checks: list[Check] = []
    for name, rr in readings.items():
        checks += _assumption1_head_on(params, rr, reading_slug(name), why.get(name, ""))
    checks.append(as_worded_check(params, search))
    checks.append(assumption2_check(params))
    for kind in (reset_check, capture_inside_check, deadlock_check):
        for name, rr in readings.items():
            checks.append(kind(params, rr, reading_slug(name), why.get(name, "")))
    return AssumptionReport(params, tuple(checks), analysis)
