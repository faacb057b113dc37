"""The sets' consistency check: reachable-set and dominance-region boundaries traced on the
word-seeded OCP field against the closed form's.

The sets of :mod:`reach.sets` take any :class:`reach.dubins.TimeField`; here they are built
on :class:`ocp.OCPTimeField` (the word-seeded multi-start OCP) and compared with the closed
form's boundaries:

- the reachable set R(xi0, T) of the paper's defender (speed 1, omega_D) for T = 5 and
  T = 9 (boundary: :func:`reach.sets.reachable_boundary`, closed form);
- the dominance region C at the paper's head-on engagement, r = the head-on reading's r_D*
  (8.3333 for the paper's values; ``reach.game.head_on(params, r).region("local")``, its
  closed-form boundary), and the same region with both time fields replaced by OCP fields.

What it proves: the set code, run on a second time field, puts the boundaries where the
closed form's field puts them (to the distances reported), so the sets follow the times.
It is a **consistency check, not ground truth**: the word-seeded OCP starts from the
closed form's own words, so a missing word would move both fields alike. The word-free OCP
(:mod:`ocp.wordfree`), which would be ground truth, is not used: its times sit above the
minimum by up to its discretisation gap (8 / N^2 relative), which moves a traced boundary
by far more than the 1e-6 this check resolves unless N is several hundred, an NLP ten times
the size at every solve (``docs/guide/validate.md`` gives the measurements).

Tracing: at ``n_points`` closed-form boundary vertices p (evenly spread over the loops'
vertices), the OCP boundary is the root s* of g(s) = t_OCP(p + s n) - T (reachable set) or
of the OCP region's ``margin_at`` (dominance region) along the vertex normal n, bracketed
in [-h, h]: one secant step from s = 0 where g is smooth (two OCP solves), else Brent's
method on the bracket; where a time jumps across the boundary (the turning circles) the
root is the jump. The distance of the OCP boundary from the closed
form's is |s*|; points where g does not change sign on the bracket are counted as
``unbracketed`` and their distance is NaN. Frames: global (reachable sets) and head-on local
(dominance region); lengths in the paper's units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from ocp.timefield import OCPTimeField
from reach.game import head_on, head_on_radius
from reach.params import GameParams
from reach.sets import DominanceRegion, reachable_boundary
from reach.sets.contour import vertex_normals

__all__ = ["SETS_CHECK", "SetComparison", "SetsReport", "trace_sets_on_ocp"]

SETS_CHECK = (
    "sets (consistency check, not ground truth): reachable-set and dominance-region "
    "boundaries traced on the word-seeded OCP time field against the closed form's; "
    "the word-seeded OCP starts from the closed form's words, so a missing word would move "
    "both alike")
"""What ``validate --sets`` is, in the words the report and the CLI print."""

REACH_TIMES = (5.0, 9.0)


@dataclass(frozen=True, kw_only=True)
class SetComparison:
    """One set's boundary on the OCP field against the closed form's.

    Attributes
    ----------
    name : str
        The set, e.g. "reachable set T = 5 (defender)".
    points, bracketed : int
        Boundary points traced, and those whose root was bracketed.
    max_distance, median_distance : float
        Over the bracketed points (length; NaN if none).
    distances : tuple of float
        |s*| per traced point (length; NaN when unbracketed).
    """

    name: str
    points: int
    bracketed: int
    max_distance: float
    median_distance: float
    distances: tuple[float, ...]


@dataclass(frozen=True)
class SetsReport:
    """Every :class:`SetComparison` of :func:`trace_sets_on_ocp`.

    Attributes
    ----------
    sets : tuple of SetComparison
        The reachable sets (one per time of ``REACH_TIMES``), then the dominance region.
    """

    sets: tuple[SetComparison, ...]

    @property
    def max_distance(self) -> float:
        d = [s.max_distance for s in self.sets if math.isfinite(s.max_distance)]
        return max(d) if d else math.nan



def _picks(loops_vertices, n_points: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """(vertex, normal) at ``n_points`` vertices spread evenly over all loops."""
    V = np.concatenate(loops_vertices)
    N = np.concatenate([vertex_normals(v) for v in loops_vertices])
    idx = np.linspace(0, len(V), n_points, endpoint=False).astype(int)
    return [(V[i], N[i]) for i in idx]


def _root(g, h: float) -> float:
    """The root of g on [-h, h] nearest 0: one secant step from 0 when g is smooth there
    (the usual case: the closed-form point is within rounding of the OCP boundary), else
    Brent's method on the bracket; NaN without a sign change."""
    def along(s):
        v = g(s)
        return v if math.isfinite(v) else math.inf  # a failed solve: outside
    delta = 1e-5 * h  # a jump inside [0, delta] would be reported at most delta off
    g0, g1 = along(0.0), along(delta)
    slope = (g1 - g0) / delta
    if g0 == 0.0:
        return 0.0
    if math.isfinite(slope) and slope != 0.0 and abs(g0 / slope) < delta:
        return -g0 / slope
    a, b = along(-h), along(h)
    if not (a <= 0 < b or b <= 0 < a):
        return math.nan
    return brentq(along, -h, h, xtol=1e-12, rtol=1e-12)


def _trace(g, picks, h: float, name: str) -> SetComparison:
    d = np.array([abs(_root(lambda s, p=p, n=n: g(p + s * n), h)) for p, n in picks])
    ok = d[np.isfinite(d)]
    return SetComparison(name=name, points=len(picks), bracketed=int(ok.size),
                         max_distance=float(ok.max()) if ok.size else math.nan,
                         median_distance=float(np.median(ok)) if ok.size else math.nan,
                         distances=tuple(float(x) for x in d))


def trace_sets_on_ocp(params: GameParams | None = None, n_points: int = 32,
                      bracket: float = 1e-3) -> SetsReport:
    """Trace the reachable sets (T in ``REACH_TIMES``) and the head-on dominance region
    on OCP fields at ``n_points`` boundary points each (module docstring).

    Parameters
    ----------
    params : GameParams, optional
        Game parameters; default the paper's.
    n_points : int
        Boundary points traced per set.
    bracket : float
        Half-width h of the search along each normal, in turning radii (the defender's for
        the reachable sets, the smaller of the two for the dominance region).

    Returns
    -------
    SetsReport
        Distances in length units; global frame (reachable sets), head-on local (region).
    """
    params = GameParams.paper() if params is None else params
    out = []
    fD = OCPTimeField(1.0, params.omega_D)
    start = (0.0, 0.0, 0.0)
    for T in REACH_TIMES:
        rb = reachable_boundary(start, T, 1.0, params.omega_D, n_vertices=400)
        outer = rb.loops[0].vertices
        picks = _picks([outer], n_points)
        out.append(_trace(lambda q, T=T: fD.at_point(start, q[0], q[1])[0] - T, picks,
                          bracket * fD.radius, f"reachable set T = {T:g} (defender)"))
    base = head_on(params, 0.0)
    r_head_on = head_on_radius(base).r_D
    if r_head_on is None:
        raise ValueError("the dominance region is traced at the head-on r_D*, which is "
                         "undefined for these parameters")
    closed = base.at(r_head_on).region("local")
    C = closed.boundary()
    ocp_region = DominanceRegion(closed.xi_A, closed.xi_D, OCPTimeField(params.nu,
                                                                         params.omega_A), fD)
    picks = _picks([lp.vertices for lp in C.loops], n_points)
    # t_D - t_A is >= 0 on C, so -margin crosses from <= 0 (inside) to > 0 (outside)
    out.append(_trace(lambda q: -ocp_region.margin_at(q), picks,
                      bracket * min(params.R_A, 1.0 / params.omega_D),
                      f"dominance region, head-on r = {r_head_on:g}"))
    return SetsReport(tuple(out))
