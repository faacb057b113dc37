"""Breach certificates: intruder paths into the target with the largest certificate margin.

A breach path runs from the intruder's configuration into the open target disk; it counts
up to its first entry point (the intruder has breached there). Its certificate margin
(:mod:`reach.certify.certificate`) over that stretch, when positive, proves that no defender
strategy can capture the intruder before it breaches: the engagement is lost for the
defender whatever it does. Frame: that of the configurations and the target centre (the
callers use the head-on local frame, target at the origin).

The search (:func:`breach_search`) scores candidate families with the compiled event
checks of :mod:`reach.certify.piece_events` (exact outside the defender's turning circles, where the
margin decreases, and at every circle entry; sampled inside), refines the best of each
family by Nelder-Mead over its continuous parameters, and re-certifies every reported
path with :func:`reach.certify.certificate.path_margin` (exact along the path):

- ``point``: the intruder's shortest path to a point of the target circle (angle phi);
- ``pose``: its shortest path to a pose on the target circle (angle phi, heading psi);
- ``gate``: its shortest path to a pose on a defender turning circle (angle theta,
  heading psi), then its shortest path to a point of the target circle (angle phi);
- ``lattice``: the lattice paths of a :class:`reach.certify.guaranteed.GuaranteedRegion` that
  enter the target, the best by their running margin;
- ``field``: the anchor-field paths of that region (a path to an anchor, or the two-leg path
  through an optimized gate pose, then the shortest leg) to points of the target circle
  (angle phi, refined by bounded Brent on the field).
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize

from reach.certify.breach_candidates import (
    BreachCandidate,
    certified_candidate,
    concatenate_paths,
    field_candidate,
    lattice_candidate,
    polished_candidate,
)
from reach.certify.defender import DefenderModel
from reach.certify.defender_kernels import gate_point
from reach.certify.guaranteed import GuaranteedRegion
from reach.certify.kernel_records import IntruderRecord
from reach.certify.legs import POSE_KINDS, leg
from reach.certify.piece_events import NO_SEGMENT, circle_entries, piece_margin
from reach.dubins import TimeField, path_to_point, path_to_pose
from reach.dubins import kernels as K
from reach.dubins.jit import compiled, in_threads

__all__ = ["BreachSearch", "breach_search"]

INSIDE_SAMPLES = 8
"""Samples of a path per defender radius of length inside its turning circles."""

POLISH_EVALS = 120  #: Exact certificates in the final polish under a capture radius.


@dataclass(frozen=True, kw_only=True)
class BreachSearch:
    """Result of :func:`breach_search`.

    Attributes
    ----------
    xi_A, xi_D : tuple of float
    target_centre : tuple of float
    target_radius : float
    best : BreachCandidate or None
        The largest certified margin found (None when no candidate enters the target).
    by_family : dict of str to BreachCandidate
        The best of each family.
    n_candidates : int
        Candidate paths scored.
    n_positive : int
        Of those, with a positive screening margin.
    wall_time : float
        Seconds.
    """

    xi_A: tuple[float, float, float]
    xi_D: tuple[float, float, float]
    target_centre: tuple[float, float]
    target_radius: float
    best: BreachCandidate | None
    by_family: dict[str, BreachCandidate] = field(default_factory=dict)
    n_candidates: int = 0
    n_positive: int = 0
    wall_time: float = 0.0

    def __repr__(self) -> str:
        fams = ", ".join(f"{k} {v.value:+.4g}" for k, v in self.by_family.items())
        return (f"BreachSearch(breached={self.breached}, margin={self.margin:.6g}, "
                f"best={None if self.best is None else self.best.family!r}, by family: "
                f"{fams or 'none'}; {self.n_candidates} candidates)")

    @property
    def breached(self) -> bool:
        """True when a breach path with a positive certified margin was found."""
        return self.best is not None and self.best.value > 0.0

    @property
    def margin(self) -> float:
        return math.nan if self.best is None else self.best.value


# ----------------------------------------------------------------------- compiled scoring


@compiled
def _first_entry(pose, R, segs, tc):
    """Arc length of the first entry of the segments ``segs`` from ``pose`` into the target
    disk tc = (cx, cy, r), or -1."""
    x, y, psi = pose
    cx_, cy_, cp_ = x, y, psi
    off = 0.0
    best = -1.0
    if (x - tc[0]) ** 2 + (y - tc[1]) ** 2 < tc[2] ** 2:
        return 0.0
    for seg in range(3):
        k = segs[0] if seg == 0 else (segs[2] if seg == 1 else segs[4])
        ln = segs[1] if seg == 0 else (segs[3] if seg == 1 else segs[5])
        if ln <= 0.0:
            continue
        nh, e1, e2 = circle_entries(cx_, cy_, cp_, R, k, ln, tc[0], tc[1], tc[2])
        for q in range(nh):
            e = e1 if q == 0 else e2
            if best < 0.0 or off + e < best:
                best = off + e
        if best >= 0.0:
            return best
        cx_, cy_, cp_ = K.advance(cx_, cy_, cp_, k, ln, R)
        off += ln
    return best


@compiled
def _truncated(segs, s):
    k1, l1, k2, l2, k3, l3 = segs
    a1 = min(l1, s)
    a2 = min(l2, max(s - l1, 0.0))
    a3 = min(l3, max(s - l1 - l2, 0.0))
    return k1, a1, k2, a2, k3, a3


@compiled
def _pose_score(ia, dfd, tc, goal):
    """(margin up to the target entry or -inf if none, entered?, end state, time) of the
    intruder's shortest path to the pose ``goal`` = (gx, gy, gpsi)."""
    xA, yA, psiA, RA, nu = ia
    gx, gy, gpsi = goal
    lx, ly = K.to_local(xA, yA, psiA, gx, gy, RA)
    L, w, t, p, q = K.pose_word(lx, ly, gpsi - psiA)
    kk = POSE_KINDS[w]
    segs = (kk[0], t * RA, kk[1], p * RA, kk[2], q * RA)
    s = _first_entry((xA, yA, psiA), RA, segs, tc)
    n = max(2, int(math.ceil(L * RA / dfd.radius * INSIDE_SAMPLES)))
    if s >= 0.0:
        lo, _ = piece_margin((xA, yA, psiA), _truncated(segs, s), 0.0, ia, dfd, n, -1e300)
        return lo, True, s / nu
    lo, _ = piece_margin((xA, yA, psiA), segs, 0.0, ia, dfd, n, -1e300)
    return lo, False, L * RA / nu


@compiled
def _point_leg_score(pose, t0, ia, dfd, tc, point):
    """Margin of the intruder's shortest leg from ``pose`` at time t0 towards ``point``, up
    to its first entry into the target disk (-1e300 when it does not enter)."""
    ax, ay, apsi = pose
    RA = ia.radius
    k1, l1, k2, l2, L = leg(ax, ay, apsi, RA, point[0], point[1])
    segs = (k1, l1, k2, l2, NO_SEGMENT, 0.0)
    s = _first_entry(pose, RA, segs, tc)
    if s < 0.0:
        return -1e300
    n = max(2, int(math.ceil(s / dfd.radius * INSIDE_SAMPLES)))
    lo, _ = piece_margin(pose, _truncated(segs, s), t0, ia, dfd, n, -1e300)
    return lo


@compiled
def _gate_score(ia, dfd, tc, c, theta, psi, phi):
    gx, gy = gate_point(dfd, c, theta)
    a, entered, T = _pose_score(ia, dfd, tc, (gx, gy, psi))
    if entered:
        return a
    b = _point_leg_score((gx, gy, psi), T, ia, dfd, tc, (tc[0] + tc[2] * math.cos(phi),
                                                       tc[1] + tc[2] * math.sin(phi)))
    return min(a, b)


def _into_new(body):
    """``body`` over the rows of its last argument, into a new array (in threads)."""
    def run(*args):
        out = np.empty(args[-1].shape[0])
        in_threads(body, len(out), *args, out)
        return out
    return run


@_into_new
@compiled
def _score_poses(ia, dfd, tc, phi, psi, out, lo, hi):
    for i in range(lo, hi):
        gx = tc[0] + tc[2] * math.cos(phi[i])
        gy = tc[1] + tc[2] * math.sin(phi[i])
        v, entered, _ = _pose_score(ia, dfd, tc, (gx, gy, psi[i]))
        out[i] = v if entered else -1e300


@_into_new
@compiled
def _score_points(ia, dfd, tc, phi, out, lo, hi):
    for i in range(lo, hi):
        out[i] = _point_leg_score((ia.x, ia.y, ia.heading), 0.0, ia, dfd, tc,
                                  (tc[0] + tc[2] * math.cos(phi[i]),
                                   tc[1] + tc[2] * math.sin(phi[i])))


@_into_new
@compiled
def _score_gates(ia, dfd, tc, circ, theta, psi, phi, out, lo, hi):
    for i in range(lo, hi):
        out[i] = _gate_score(ia, dfd, tc, circ[i], theta[i], psi[i], phi[i])


# ----------------------------------------------------------------------- search


def breach_search(
    xi_A: ArrayLike,
    xi_D: ArrayLike,
    field_A: TimeField,
    field_D: TimeField,
    target_centre: ArrayLike,
    target_radius: float,
    *,
    n_angles: int = 180,
    n_headings: int = 64,
    n_aims: int = 24,
    lattice: GuaranteedRegion | None = None,
    n_refine: int = 3,
) -> BreachSearch:
    """Search intruder paths into the target disk for the largest certificate margin.

    Parameters
    ----------
    xi_A, xi_D : array_like, shape (3,)
        Intruder and defender configurations at time 0 (one frame).
    field_A, field_D : TimeField
    target_centre : array_like, shape (2,)
    target_radius : float
    n_angles : int
        Target-circle angles phi (point, pose families) and defender-circle angles theta
        (gate family, every other one) on the grids.
    n_headings : int
        Headings psi on the grids (pose family; every other one for the gate family, whose
        gate angles are every other phi).
    n_aims : int
        Target-circle points the gate family's second leg aims at.
    lattice : GuaranteedRegion, optional
        Adds the ``lattice`` and ``field`` families (its paths into the target).
    n_refine : int
        Grid candidates per family refined by Nelder-Mead.

    Returns
    -------
    BreachSearch
        The best certified candidate of each family and overall (margin in time; > 0 proves
        a breach), with the search's counts and wall time.
    """
    t0 = time.perf_counter()
    xi_A = tuple(float(v) for v in np.asarray(xi_A, float))
    xi_D = tuple(float(v) for v in np.asarray(xi_D, float))
    # the target disk (cx, cy, r) as a tuple: the kernels take it by value
    tc = (*(float(v) for v in np.asarray(target_centre, float)), float(target_radius))
    defender = DefenderModel.from_field(xi_D, field_D)
    dfd = defender.record()
    RA, nu = field_A.radius, field_A.speed
    ia = IntruderRecord.of(xi_A, field_A)
    phi = -math.pi + 2 * math.pi * np.arange(n_angles) / n_angles
    psi = -math.pi + 2 * math.pi * np.arange(n_headings) / n_headings

    def centre_pt(f):
        return (tc[0] + tc[2] * math.cos(f), tc[1] + tc[2] * math.sin(f))

    def build(family, prm):
        if family == "point":
            return path_to_point(xi_A, centre_pt(prm[0]), RA)
        if family == "pose":
            return path_to_pose(xi_A, (*centre_pt(prm[0]), prm[1]), RA)
        c, th, ps, ai = int(prm[0]), prm[1], prm[2], prm[3]
        gx, gy = defender.gate_point(c, th)
        a = path_to_pose(xi_A, (gx, gy, ps), RA)
        return concatenate_paths(a, path_to_point((gx, gy, ps), centre_pt(ai), RA))

    by_family = {}
    n_cand = n_pos = 0
    # With a capture radius the scores are also taken for point capture and its refined
    # paths certified under eps: they are good seeds (a breach path that keeps off the
    # defender's turning circles loses about eps / v_D of margin), while the eps-aware
    # scores are sampled inside the circles (module lattice), where they overestimate.
    packings = [dfd]
    if defender.capture_radius > 0.0:
        packings.append(dataclasses.replace(defender, capture_radius=0.0).record())
    for dfd in packings:
        args = (ia, dfd, tc)
        families = {}
        # point
        s_pt = _score_points(*args, phi)
        families["point"] = (s_pt, [(f,) for f in phi])
        # pose
        PH, PS = np.meshgrid(phi, psi, indexing="ij")
        s_po = _score_poses(*args, PH.ravel().copy(), PS.ravel().copy())
        families["pose"] = (s_po, list(zip(PH.ravel(), PS.ravel(), strict=True)))
        # gate: every gate pose, aimed at n_aims points of the target circle
        aims = -math.pi + 2 * math.pi * np.arange(n_aims) / n_aims
        th_g = -math.pi + 2 * math.pi * np.arange(n_angles // 2) / (n_angles // 2)
        C, TH, GS, AI = np.meshgrid(np.array([0, 1]), th_g, psi[::2], aims, indexing="ij")
        s_ga = _score_gates(*args, C.ravel().astype(np.int64), TH.ravel().copy(), GS.ravel().copy(),
                            AI.ravel().copy())
        families["gate"] = (s_ga, list(zip(C.ravel(), TH.ravel(), GS.ravel(), AI.ravel(),
                                           strict=True)))
        if dfd is packings[0]:
            n_cand = len(s_pt) + len(s_po) + len(s_ga)
            n_pos = int((s_pt > 0).sum() + (s_po > 0).sum() + (s_ga > 0).sum())

        def score(family, prm, args=args, dfd=dfd):  # one candidate: the compiled scalar
            # scores, no parallel launch
            if family == "point":
                q = centre_pt(prm[0])
                return float(_point_leg_score(xi_A, 0.0, ia, dfd, tc, q))
            if family == "pose":
                q = centre_pt(prm[0])
                v, entered, _ = _pose_score(*args, (q[0], q[1], prm[1]))
                return float(v) if entered else -1e300
            return float(_gate_score(*args, int(prm[0]), prm[1], prm[2], prm[3]))

        for name, (sc, prms) in families.items():
            best = None
            for i in np.argsort(-sc, kind="stable")[:n_refine]:
                if sc[i] <= -1e299:
                    continue
                prm = tuple(float(v) for v in prms[i])
                if name == "gate":
                    c = prm[0]
                    res = minimize(lambda z, c=c: -score("gate", (c, *z)), prm[1:],
                                   method="Nelder-Mead", options={"xatol": 1e-10, "fatol": 1e-13})
                    prm = (c, *res.x)
                else:
                    res = minimize(lambda z, name=name: -score(name, tuple(z)), prm,
                                   method="Nelder-Mead", options={"xatol": 1e-10, "fatol": 1e-13})
                    prm = tuple(res.x)
                cand = certified_candidate(name, prm, build(name, prm), tc, nu, field_D, xi_D)
                if cand is not None and (best is None or cand.value > best.value):
                    best = cand
            if best is not None and (name not in by_family or best.value > by_family[name].value):
                by_family[name] = best
    if defender.capture_radius > 0.0 and by_family:
        # polish the best family's candidate on its exact certificate under eps
        name, cand = max(by_family.items(), key=lambda kv: kv[1].value)
        by_family[name] = polished_candidate(cand, build, tc, nu, field_D, xi_D, POLISH_EVALS)
    if lattice is not None:
        best = lattice_candidate(lattice, tc, nu, field_D, xi_D, n_refine)
        if best is not None:
            by_family["lattice"] = best
        best = field_candidate(lattice, tc, nu, field_D, xi_D, phi, n_refine)
        if best is not None:
            by_family["field"] = best
    overall = max(by_family.values(), key=lambda c: c.value, default=None)
    return BreachSearch(xi_A=xi_A, xi_D=xi_D, target_centre=(float(tc[0]), float(tc[1])),
                        target_radius=float(tc[2]), best=overall, by_family=by_family,
                        n_candidates=n_cand, n_positive=n_pos,
                        wall_time=time.perf_counter() - t0)
