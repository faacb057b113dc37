"""The paper's parametric assumptions, and the exact conditions they stand in for.

Every check is a :class:`Check`: whether it holds, its two sides and the margin (positive
exactly when it holds), a note, and which later results rest on it. Frames: the head-on
local frame of :mod:`reach.game.engagement` (target at the origin, arrival angle 0) for the
per-reading checks; the global frame (target at the origin) for the witness of
Assumption 1 as worded. Lengths in the paper's units, times with the defender's speed 1.

Notation: rho_hat = r_T + rho_T - rho_A, the largest radius from which a defender cannot be
sensed by an intruder on the TSR boundary circle (radius r_T + rho_T).

The checks, for each reading of r_D* (:data:`reach.game.readings.PAPER_READINGS`; ``<reading>`` is
``pointwise`` or ``head_on``):

``assumption1_head_on_<reading>_disjoint``
    C at the head-on engagement with r = r_D* misses the target: lhs = min |x| over C (0 when
    C contains the centre), rhs = r_T. r_D* is an infimum, so at r_D* itself C may touch the
    target circle; touching (within ``TOUCH_TOL``) counts as holding.
``assumption1_head_on_<reading>_max_radius``
    lhs = max |x| over the same C, rhs = rho_hat.
``assumption1_as_worded``
    "There exist xi_A, xi_D with |x_A - x_D| = rho_A" meeting both conditions. A seeded
    search over relative placements (the defender's radius and heading, the bearing and
    heading of the intruder) maximizes the worst margin
    w = min(min |x| - r_T, rho_hat - max |x|); lhs = the best w found, rhs = 0. A witness
    is verified on the exact boundary of C (:meth:`DominanceRegion.boundary`); no witness
    found is evidence, not proof, that none exists.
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
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize
from scipy.spatial import ConvexHull, QhullError, cKDTree
from scipy.stats import qmc

from reach.dubins import time_to_point
from reach.game.analysis import Analysis, analyze_reading
from reach.game.capture import LEVEL_TOL
from reach.game.reading_result import ReadingResult
from reach.game.readings import PAPER_READINGS
from reach.params import GameParams
from reach.sets.dominance import DominanceRegion, ResolutionError, dominance_region

__all__ = [
    "TOUCH_TOL",
    "AssumptionReport",
    "Check",
    "SearchOptions",
    "Witness",
    "assumption2_sides",
    "check_assumptions",
    "reading_slug",
    "return_time",
    "rho_hat",
]

TOUCH_TOL = 1e-7  # relative (to r_T + rho_T) tolerance for "C touches the target circle"

# which later results rest on each kind of check
_DEPENDS = {
    "disjoint": ("r_D*", "theta_G", "p1*", "p2*", "percentage(n)", "percentage(inf)"),
    "max_radius": ("capture circle", "no escape from the TSR", "no deadlock", "p2*",
                   "percentage(inf)"),
    "as_worded": ("existence of a capturing head-on strategy (well-posedness)", "r_D*"),
    "assumption2": ("reset to the target centre", "two-state Markov chain", "p1*",
                    "percentage(n)", "percentage(inf)"),
    "reset": ("reset to the target centre", "two-state Markov chain", "p1*", "percentage(n)",
              "percentage(inf)"),
    "inside": ("capture circle", "p2*", "percentage(n)", "percentage(inf)"),
    "deadlock": ("game phases (partial / full information)", "r_D*", "theta_G", "p2*",
                 "percentage(inf)"),
}


@dataclass(frozen=True)
class Witness:
    """A configuration meeting (or, if none does, coming closest to) Assumption 1 as worded.

    Global frame, target at the origin, the defender on the +x axis.

    Attributes
    ----------
    xi_A, xi_D : tuple of float
        Intruder and defender configurations (x, y, heading); |x_A - x_D| = rho_A.
    r : float
        |x_D| (length).
    bearing : float
        angle(x_A - x_D), the intruder's bearing from the defender (rad, in [-pi, pi)).
    min_radius, max_radius : float
        min and max |x| over C(xi_A, xi_D), from its exact boundary.
    worst_margin : float
        min(min_radius - r_T, rho_hat - max_radius).
    """

    xi_A: tuple[float, float, float]
    xi_D: tuple[float, float, float]
    r: float
    bearing: float
    min_radius: float
    max_radius: float
    worst_margin: float


@dataclass(frozen=True)
class Check:
    """One assumption check.

    Attributes
    ----------
    name : str
    holds : bool or None
        None when the check cannot be evaluated (the note says why).
    lhs, rhs : float or None
        The two sides of the condition (see the module docstring for each check).
    margin : float or None
        Signed slack, positive exactly when the check holds.
    note : str
    depends_on : tuple of str
        Later results that rest on this condition.
    witness : Witness or None
        For ``assumption1_as_worded``: the best configuration found.
    """

    name: str
    holds: bool | None
    lhs: float | None
    rhs: float | None
    margin: float | None
    note: str
    depends_on: tuple[str, ...]
    witness: Witness | None = None


@dataclass(frozen=True)
class SearchOptions:
    """Effort of the search behind ``assumption1_as_worded``.

    Attributes
    ----------
    n_shapes : int
        Relative configurations (bearing of the intruder, relative heading) sampled by a
        scrambled Halton sequence, besides the head-on one.
    n_refine : int
        Best shapes refined by Nelder-Mead.
    max_evals : int
        Objective evaluations per refinement.
    n_verify : int
        Best candidates verified on the exact boundary until one holds.
    seed : int
    """

    n_shapes: int = 48
    n_refine: int = 2
    max_evals: int = 30
    n_verify: int = 3
    seed: int = 0

    def __post_init__(self) -> None:
        for name in ("n_shapes", "n_refine", "max_evals", "n_verify"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < 1:
                raise ValueError(f"{name} must be an integer >= 1, got {v!r}")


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


def reading_slug(reading: str) -> str:
    """The reading's name as used in check names (``head-on`` -> ``head_on``)."""
    return reading.replace("-", "_")


def rho_hat(params: GameParams) -> float:
    """r_T + rho_T - rho_A (length)."""
    return params.r_T + params.rho_T - params.rho_A


def assumption2_sides(params: GameParams) -> tuple[float | None, float, float | None]:
    """(lhs, rhs, m) of Assumption 2 exactly as printed; lhs, m None when rho_hat^2 = 1."""
    rh = rho_hat(params)
    denom = rh * rh - 1.0
    rhs = params.rho_T / params.nu
    if denom == 0.0:
        return None, rhs, None
    m = 2.0 * rh * params.omega_D / denom
    return rh + (math.pi + math.atan(m)) / params.omega_D, rhs, m


def return_time(params: GameParams, xi_D) -> NDArray[np.float64]:
    """Free-heading Dubins time from ``xi_D`` (..., 3) to the target centre (time)."""
    t, _ = time_to_point(np.asarray(xi_D, float), (0.0, 0.0), 1.0, params.omega_D)
    return t


def _undefined(name: str, kind: str, why: str) -> Check:
    return Check(name, None, None, None, None, f"undefined: {why}", _DEPENDS[kind])


def _f(x) -> float:
    return float(x)


# ------------------------------------------------------------------------------ checks


def _assumption1_head_on(params: GameParams, rr: ReadingResult | None, slug: str,
                         why: str) -> list[Check]:
    base = f"assumption1_head_on_{slug}"
    if rr is None or rr.boundary is None:
        why = why or (rr.notes[0] if rr is not None and rr.notes else "r_D* undefined")
        return [_undefined(base + "_disjoint", "disjoint", why),
                _undefined(base + "_max_radius", "max_radius", why)]
    b = rr.boundary
    rT, rh = params.r_T, rho_hat(params)
    near = b.closest_to((0.0, 0.0))
    far = b.farthest_from((0.0, 0.0))
    tol = TOUCH_TOL * params.r_spawn
    lo = _f(near.distance)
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
    hi = _f(far.distance)
    m2 = rh - hi
    n2 = (f"farthest point of C at r = r_D* = {rr.r_D:.6g}: ({far.point[0]:.6g}, "
          f"{far.point[1]:.6g}) (local frame); rhs = rho_hat = r_T + rho_T - rho_A")
    if m2 < -tol:
        n2 += "; C reaches within rho_A of the TSR boundary circle"
    return [
        Check(base + "_disjoint", bool(m1 >= -tol), lo, rT, m1, n1, _DEPENDS["disjoint"]),
        Check(base + "_max_radius", bool(m2 >= -tol), hi, rh, m2, n2, _DEPENDS["max_radius"]),
    ]


def _assumption2(params: GameParams) -> Check:
    lhs, rhs, m = assumption2_sides(params)
    rh = rho_hat(params)
    RD = params.R_D
    unit = ("evaluated as printed: rho_hat^2 - 1 adds a length squared to a pure number, so "
            "m (and the result) changes with the unit of length")
    if lhs is None:
        return Check("assumption2_as_stated", None, None, rhs, None,
                     f"undefined: rho_hat^2 - 1 = 0 (rho_hat = {rh:.6g}) makes m infinite; "
                     + unit, _DEPENDS["assumption2"])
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
    return Check("assumption2_as_stated", bool(lhs <= rhs), lhs, rhs, rhs - lhs, note,
                 _DEPENDS["assumption2"])


def _moot(rr: ReadingResult) -> str:
    if rr.p1 == 0.0:
        return ("; moot for this reading: p1* = 0, so no intruder is ever captured and the "
                "defender never reaches the capture circle")
    return ""


def _capture_radii(rr: ReadingResult):
    """(min, max) radius of the capture point(s) and a note; None when undefined."""
    cap = rr.capture
    if cap is None:
        return None
    if cap.unique:
        return cap.radius, cap.radius, ""
    if cap.ranges:
        lo, hi = cap.ranges["radius"]
        return lo, hi, (f"capture point not unique ({cap.note}); r_cap over the minimizers in "
                        f"[{lo:.6g}, {hi:.6g}], worst case used")
    return None


def _capture_states(params: GameParams, rr: ReadingResult):
    """(radii, theta_caps) of the capture configuration(s) and a note; None when undefined.

    For a non-unique capture point: every capture candidate (a simultaneous-arrival boundary
    point of C outside the target and inside the TSR, as in :mod:`reach.game.capture`), a superset
    of the minimizers; without the boundary, the box of the minimizers' ranges.
    """
    cap = rr.capture
    if cap is None:
        return None
    if cap.unique:
        return np.array([cap.radius]), np.array([cap.theta_cap]), ""
    if not cap.ranges:
        return None
    b = rr.boundary
    if b is not None:
        pts = []
        for lp in b.loops:
            rad = np.hypot(lp.vertices[:, 0], lp.vertices[:, 1])
            ok = (lp.residual <= LEVEL_TOL) & (rad > params.r_T) & (rad < params.r_spawn)
            pts.append(lp.vertices[ok])
        pts = np.concatenate(pts) if pts else np.empty((0, 2))
        if len(pts):
            psi = b.region.times(pts)[3]
            theta = np.mod(np.arctan2(pts[:, 1], pts[:, 0]) - psi + math.pi, 2 * math.pi) - math.pi
            return (np.hypot(pts[:, 0], pts[:, 1]), theta,
                    f"capture point not unique ({cap.note}); worst case over all {len(pts)} "
                    "capture candidates (simultaneous-arrival boundary points of C inside the "
                    "TSR), a superset of the minimizers: conservative")
    rlo, rhi = cap.ranges["radius"]
    tlo, thi = cap.ranges["theta_cap"]
    R, T = np.meshgrid(np.linspace(rlo, rhi, 61), np.linspace(tlo, thi, 61))
    return (R.ravel(), T.ravel(),
            f"capture point not unique ({cap.note}); worst case over the box of its radius range "
            f"[{rlo:.6g}, {rhi:.6g}] and theta_cap range [{tlo:.6g}, {thi:.6g}] (conservative)")


def _reset(params: GameParams, rr: ReadingResult | None, slug: str, why: str) -> Check:
    name = f"reset_{slug}"
    if rr is None or rr.capture is None:
        return _undefined(name, "reset", why or "no capture point (r_D* undefined)")
    cc = _capture_states(params, rr)
    if cc is None:
        return _undefined(name, "reset", f"no capture point: {rr.capture.note}")
    radii, thetas, extra = cc
    # local frame with x_cap on the +x axis: (r_cap, 0, -theta_cap); the time to the centre
    # depends only on |x_cap| and angle(x_cap) - psi_cap
    xi = np.stack([radii, np.zeros_like(radii), -thetas], axis=-1)
    times = return_time(params, xi)
    k = int(np.argmax(times))
    lhs = _f(times[k])
    rhs = params.rho_T / params.nu
    note = ("free-heading Dubins time from the capture configuration "
            f"(r_cap = {radii[k]:.6g}, theta_cap = {thetas[k]:.6g}) to the target centre, "
            "against rho_T / nu, the intruder's time from the TSR boundary circle to the target "
            "circle (radius r_T)")
    if extra:
        note += f"; {extra}; return times in [{times.min():.6g}, {lhs:.6g}]"
    note += _moot(rr)
    return Check(name, bool(lhs <= rhs), lhs, rhs, rhs - lhs, note, _DEPENDS["reset"])


def _capture_inside(params: GameParams, rr: ReadingResult | None, slug: str, why: str) -> Check:
    name = f"capture_inside_tsr_{slug}"
    if rr is None or rr.capture is None:
        return _undefined(name, "inside", why or "no capture point (r_D* undefined)")
    cr = _capture_radii(rr)
    if cr is None:
        return _undefined(name, "inside", f"no capture point: {rr.capture.note}")
    lo, hi, extra = cr
    rhs = params.r_spawn
    margin = min(rhs - hi, lo - params.r_T)
    note = f"r_T = {params.r_T:.6g} < r_cap < r_T + rho_T"
    if extra:
        note += "; " + extra
    lhs = hi if lo - params.r_T > rhs - hi else lo  # the end nearer its bound
    return Check(name, bool(margin > 0), lhs, rhs, margin, note + _moot(rr), _DEPENDS["inside"])


def _deadlock(params: GameParams, rr: ReadingResult | None, slug: str, why: str) -> Check:
    name = f"deadlock_{slug}"
    if rr is None or rr.r_D is None:
        return _undefined(name, "deadlock", why or "r_D* undefined")
    rh = rho_hat(params)
    r_D = float(rr.r_D)
    cr = _capture_radii(rr) if rr.capture is not None else None
    if cr is None:
        return _undefined(name, "deadlock", "no capture point, so the defender's radius when "
                          "the next intruder appears is not defined")
    _, r_cap, extra = cr
    lhs = max(r_D, r_cap)
    holds = r_D <= rh and r_cap < rh
    note = (f"defender radius when an intruder is on the TSR boundary circle: r_D* = {r_D:.6g} "
            f"(engaging an intruder at r_D* + rho_A = {r_D + params.rho_A:.6g} <= r_T + rho_T = "
            f"{params.r_spawn:.6g}) and r_cap = {r_cap:.6g} (at the next appearance; sensed "
            "iff r_cap >= rho_hat); rhs = rho_hat")
    if extra:
        note += "; " + extra
    if r_cap >= rh:
        note += _moot(rr)
    return Check(name, bool(holds), lhs, rh, rh - lhs, note, _DEPENDS["deadlock"])


# ------------------------------------------------------------------------------ as worded
#
# A relative configuration ("shape"): the defender at the origin heading 0, the intruder at
# rho_A (cos a, sin a) heading d. The game's origin (the target centre) sits at o in that
# frame; radii about o are invariant under rotation, so (a, d, o) covers every placement.


def _shape_region(params: GameParams, a: float, d: float) -> DominanceRegion:
    xi_A = (params.rho_A * math.cos(a), params.rho_A * math.sin(a), d)
    return dominance_region(params, xi_A, (0.0, 0.0, 0.0))


def _crossings(M, xs, ys) -> NDArray[np.float64]:
    """Points where M >= 0 changes along grid edges, by linear interpolation of M."""
    out = []
    X, Y = np.meshgrid(xs, ys)
    ins = M >= 0
    for axis in (0, 1):
        if axis == 1:
            a, b = ins[:, :-1], ins[:, 1:]
            ma, mb = M[:, :-1], M[:, 1:]
            pa = np.stack([X[:, :-1], Y[:, :-1]], -1)
            pb = np.stack([X[:, 1:], Y[:, 1:]], -1)
        else:
            a, b = ins[:-1], ins[1:]
            ma, mb = M[:-1], M[1:]
            pa = np.stack([X[:-1], Y[:-1]], -1)
            pb = np.stack([X[1:], Y[1:]], -1)
        sel = a != b
        if not sel.any():
            continue
        fa, fb = ma[sel], mb[sel]
        s = np.clip(fa / (fa - fb), 0.0, 1.0)
        out.append(pa[sel] + s[:, None] * (pb[sel] - pa[sel]))
    return np.concatenate(out) if out else np.empty((0, 2))


@dataclass(frozen=True)
class _Shape:
    region: DominanceRegion
    hull: NDArray[np.float64]  # points whose farthest from o is the farthest point of C
    tree: cKDTree | None  # boundary points, for the distance from o to C
    centre: NDArray[np.float64]
    too_big: bool
    grid: tuple | None = None  # (xs, ys, inside) of the fine grid, for batched membership

    def inside(self, pts: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Membership of C: exact for one point, from the nearest fine-grid node for many."""
        if len(pts) == 1 or self.grid is None:
            return np.array([self.region.margin_at(o) >= 0 for o in pts], dtype=bool)
        xs, ys, ins = self.grid
        hx, hy = xs[1] - xs[0], ys[1] - ys[0]
        i = np.rint((pts[:, 1] - ys[0]) / hy).astype(np.int64)
        j = np.rint((pts[:, 0] - xs[0]) / hx).astype(np.int64)
        ok = (i >= 0) & (i < len(ys)) & (j >= 0) & (j < len(xs))
        out = np.zeros(len(pts), dtype=bool)
        out[ok] = ins[i[ok], j[ok]]
        return out


def _shape(params: GameParams, a: float, d: float, n_coarse: int = 80,
           n: int = 96) -> _Shape:
    """Boundary point cloud of C for one shape on a two-stage grid (surrogate for search)."""
    reg = _shape_region(params, a, d)
    xA = np.asarray(reg.xi_A[:2])
    rh = rho_hat(params)
    # C contains x_A; a point of C farther than 2 rho_hat from x_A rules every placement out
    L = min(reg.bounding_radius(), 2.0 * rh + params.rho_A)
    capped = L < reg.bounding_radius()
    xs = np.linspace(xA[0] - L, xA[0] + L, n_coarse)
    ys = np.linspace(xA[1] - L, xA[1] + L, n_coarse)
    X, Y = np.meshgrid(xs, ys)
    ins = reg.margin(np.stack([X, Y], -1)) >= 0
    h = xs[1] - xs[0]
    if capped and (ins[0].any() or ins[-1].any() or ins[:, 0].any() or ins[:, -1].any()):
        return _Shape(reg, xA[None], None, xA, True)
    if ins.any():
        lo = np.array([X[ins].min(), Y[ins].min()]) - 2 * h
        hi = np.array([X[ins].max(), Y[ins].max()]) + 2 * h
    else:  # C thinner than the coarse cells: look around x_A
        lo, hi = xA - 2 * h, xA + 2 * h
    xs = np.linspace(lo[0], hi[0], n)
    ys = np.linspace(lo[1], hi[1], n)
    X, Y = np.meshgrid(xs, ys)
    M = reg.margin(np.stack([X, Y], -1))
    pts = np.concatenate([_crossings(M, xs, ys), xA[None]])
    try:
        hull = pts[ConvexHull(pts).vertices] if len(pts) >= 3 else pts
    except QhullError:
        hull = pts
    return _Shape(reg, hull, cKDTree(pts), pts.mean(axis=0), False, (xs, ys, M >= 0))


def _worst_margin(params: GameParams, shape: _Shape, origins: NDArray[np.float64]) -> NDArray:
    """w = min(dist(o, C) - r_T, rho_hat - max_x |x - o|) for ``origins`` (m, 2); surrogate."""
    origins = np.atleast_2d(origins)
    if shape.too_big:  # a point of C lies >= 2 rho_hat + rho_A from x_A (which is in C)
        return np.full(len(origins), -0.5 * params.rho_A)  # so max |x| >= rho_hat + rho_A / 2
    dmax = np.sqrt(((origins[:, None, :] - shape.hull[None]) ** 2).sum(-1)).max(axis=1)
    dmin, _ = shape.tree.query(origins)
    inside = shape.inside(origins)
    dmin = np.where(inside, -dmin, dmin)  # signed: negative inside C
    return np.minimum(dmin - params.r_T, rho_hat(params) - dmax)


def _best_origin(params: GameParams, shape: _Shape, o0=None,
                 polish: bool = True) -> tuple[NDArray, float]:
    """The placement o maximizing the surrogate worst margin for one shape.

    A 41 x 41 grid of origins within rho_hat of C, then (``polish``) Nelder-Mead from the
    best grid point.
    """
    rh = rho_hat(params)
    g = np.linspace(-rh, rh, 41)
    G = np.stack(np.meshgrid(g, g), -1).reshape(-1, 2) + shape.centre
    if o0 is not None:
        G = np.concatenate([G, np.atleast_2d(o0)])
    w = _worst_margin(params, shape, G)
    if shape.too_big:
        return G[0], float(w[0])
    k = int(np.argmax(w))
    best = (G[k], float(w[k]))
    if polish:
        res = minimize(lambda o: -float(_worst_margin(params, shape, o)[0]), G[k],
                       method="Nelder-Mead",
                       options={"maxfev": 40, "xatol": 1e-4 * rh, "fatol": 1e-6 * rh})
        if -res.fun > best[1]:
            best = (np.asarray(res.x, float), float(-res.fun))
    return best


def _to_global(params: GameParams, a: float, d: float, o) -> tuple[tuple, tuple, float, float]:
    """Shape (a, d) with the origin at o -> (xi_A, xi_D, r, bearing), global frame."""
    o = np.asarray(o, float)
    r = float(np.hypot(*o))
    th = math.atan2(-o[1], -o[0]) if r > 0 else 0.0  # direction of x_D - o
    rot = -th  # turns x_D - o onto the +x axis

    def wrap(x):
        return math.remainder(x, 2 * math.pi)

    c, s = math.cos(rot), math.sin(rot)
    xA = np.array([params.rho_A * math.cos(a), params.rho_A * math.sin(a)]) - o
    xi_A = (c * xA[0] - s * xA[1], s * xA[0] + c * xA[1], wrap(d + rot))
    xi_D = (r, 0.0, wrap(rot))
    return xi_A, xi_D, r, wrap(a + rot)


def _verify(params: GameParams, a, d, o) -> Witness:
    xi_A, xi_D, r, bearing = _to_global(params, a, d, o)
    b = dominance_region(params, xi_A, xi_D).boundary()
    lo = float(b.closest_to((0.0, 0.0)).distance)
    hi = float(b.farthest_from((0.0, 0.0)).distance)
    w = min(lo - params.r_T, rho_hat(params) - hi)
    return Witness(tuple(map(float, xi_A)), tuple(map(float, xi_D)), r, bearing, lo, hi, w)


def _as_worded(params: GameParams, opts: SearchOptions) -> Check:
    name = "assumption1_as_worded"
    sob = qmc.Halton(2, scramble=True, seed=opts.seed)
    u = sob.random(opts.n_shapes)
    # mirror symmetry (y -> -y) halves the bearings; the head-on shape is always tried
    shapes = [(0.0, math.pi)] + [(math.pi * x, math.pi * (2 * y - 1)) for x, y in u]
    found = []
    n_big = 0
    for a, d in shapes:
        sh = _shape(params, a, d)
        n_big += sh.too_big
        o, w = _best_origin(params, sh, polish=False)
        found.append((w, a, d, o))
    found.sort(key=lambda t: -t[0])
    if n_big == len(shapes):
        return Check(
            name, False, -0.5 * params.rho_A, 0.0, -0.5 * params.rho_A,
            f"no configuration found: for each of the {len(shapes)} sampled relative "
            f"configurations (seeded, seed {opts.seed}) C has a point (exact margin "
            "evaluation) more than 2 rho_hat + rho_A from x_A, which is in C, so no placement "
            "keeps max |x| <= rho_hat; lhs is an upper bound on the worst margin (evidence, not "
            "proof, for the configurations not sampled)", _DEPENDS["as_worded"])
    refined = []
    for _, a0, d0, o0 in found[: opts.n_refine]:
        memo = {}

        def obj(x, o0=o0, memo=memo):
            o, w = _best_origin(params, _shape(params, x[0], x[1]), o0)
            memo[tuple(x)] = (w, x[0], x[1], o)
            return -w

        minimize(obj, [a0, d0], method="Nelder-Mead",
                 options={"maxfev": opts.max_evals, "xatol": 1e-4, "fatol": 1e-6})
        refined += list(memo.values())
    cands = sorted(found + refined, key=lambda t: -t[0])
    best: Witness | None = None
    tried = 0
    refusals = []
    for _, a, d, o in cands:
        if tried >= opts.n_verify:
            break
        tried += 1
        try:
            wit = _verify(params, a, d, o)
        except ResolutionError as exc:
            refusals.append(str(exc))
            continue
        if best is None or wit.worst_margin > best.worst_margin:
            best = wit
        if wit.worst_margin > 0:
            break
    search = (f"seeded search (seed {opts.seed}) over {len(shapes)} relative configurations, "
              f"{opts.n_refine} refined, best {tried} verified on the exact boundary of C")
    if refusals:
        search += f" ({len(refusals)} of them beyond the grid method: {refusals[0]})"
    if best is None:
        return Check(name, None, None, 0.0, None,
                     "undefined: " + (refusals[0] if refusals else "no candidate verified")
                     + f"; {search}", _DEPENDS["as_worded"])
    desc = (f"x_D = ({best.xi_D[0]:.6g}, 0) heading {best.xi_D[2]:.6g}, x_A = "
            f"({best.xi_A[0]:.6g}, {best.xi_A[1]:.6g}) heading {best.xi_A[2]:.6g} (global "
            f"frame): min |x| over C = {best.min_radius:.6g} (r_T = {params.r_T:.6g}), max |x| = "
            f"{best.max_radius:.6g} (rho_hat = {rho_hat(params):.6g})")
    if best.worst_margin > 0:
        note = f"witness: {desc}; lhs = min(min|x| - r_T, rho_hat - max|x|); {search}"
    else:
        note = (f"no configuration found; closest: {desc}; lhs = min(min|x| - r_T, rho_hat - "
                f"max|x|); {search} (evidence, not proof, that none exists)")
    return Check(name, bool(best.worst_margin > 0), best.worst_margin, 0.0, best.worst_margin,
                 note, _DEPENDS["as_worded"], best)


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
    checks.append(_as_worded(params, search))
    checks.append(_assumption2(params))
    for kind in (_reset, _capture_inside, _deadlock):
        for name, rr in readings.items():
            checks.append(kind(params, rr, reading_slug(name), why.get(name, "")))
    return AssumptionReport(params, tuple(checks), analysis)
