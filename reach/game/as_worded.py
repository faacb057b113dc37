"""Assumption 1 as worded: a seeded search for a configuration that meets it.

"There exist xi_A, xi_D with |x_A - x_D| = rho_A" such that C(xi_A, xi_D) misses the target
(min |x| over C >= r_T) and stays within rho_hat of the centre (max |x| <= rho_hat =
r_T + rho_T - rho_A). The search runs over relative placements: a relative configuration
("shape", the bearing a and heading d of the intruder seen from the defender, sampled by a
scrambled Halton sequence besides the head-on one, the best refined by Nelder-Mead) and,
for each, the position of the target centre o that maximizes the worst margin
w = min(min |x - o| - r_T, rho_hat - max |x - o|) on a surrogate of C (its boundary point
cloud on a two-stage grid). The best candidates are verified on the exact boundary of C
(:meth:`reach.sets.dominance.DominanceRegion.boundary`) until one holds; no witness found
is evidence, not proof, that none exists. Global frame of the witness: target at the
origin, the defender on the +x axis; lengths in the paper's units, angles in radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize
from scipy.spatial import ConvexHull, QhullError, cKDTree

from reach.dubins.kernels import wrap_pi
from reach.game.checks import DEPENDS, Check, Witness
from reach.game.setting import defender_field, intruder_field
from reach.params import GameParams
from reach.sets.dominance import DominanceRegion, ResolutionError, dominance_region

__all__ = ["SearchOptions", "as_worded_check"]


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

    See Also
    --------
    reach.game.as_worded_check : The search it sets the effort of.

    Examples
    --------
    >>> from reach.game import SearchOptions
    >>> SearchOptions(n_shapes=8).n_refine
    2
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



# ------------------------------------------------------------------------------ shapes
#
# A relative configuration ("shape"): the defender at the origin heading 0, the intruder at
# rho_A (cos a, sin a) heading d. The game's origin (the target centre) sits at o in that
# frame; radii about o are invariant under rotation, so (a, d, o) covers every placement.


def _shape_region(params: GameParams, a: float, d: float) -> DominanceRegion:
    xi_A = (params.rho_A * math.cos(a), params.rho_A * math.sin(a), d)
    return dominance_region(xi_A, (0.0, 0.0, 0.0), intruder_field(params), defender_field(params))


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


@dataclass(frozen=True, kw_only=True)
class _Shape:
    """One shape's dominance region C and its surrogates for the search."""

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
    rh = params.r_max
    # C contains x_A; a point of C farther than 2 rho_hat from x_A rules every placement out
    L = min(reg.bounding_radius(), 2.0 * rh + params.rho_A)
    capped = L < reg.bounding_radius()
    xs = np.linspace(xA[0] - L, xA[0] + L, n_coarse)
    ys = np.linspace(xA[1] - L, xA[1] + L, n_coarse)
    X, Y = np.meshgrid(xs, ys)
    ins = reg.margin(np.stack([X, Y], -1)) >= 0
    h = xs[1] - xs[0]
    if capped and (ins[0].any() or ins[-1].any() or ins[:, 0].any() or ins[:, -1].any()):
        return _Shape(region=reg, hull=xA[None], tree=None, centre=xA, too_big=True)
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
    return _Shape(region=reg, hull=hull, tree=cKDTree(pts), centre=pts.mean(axis=0),
                  too_big=False, grid=(xs, ys, M >= 0))


def _worst_margin(params: GameParams, shape: _Shape, origins: NDArray[np.float64]) -> NDArray:
    """w = min(dist(o, C) - r_T, rho_hat - max_x |x - o|) for ``origins`` (m, 2); surrogate."""
    origins = np.atleast_2d(origins)
    if shape.too_big:  # a point of C lies >= 2 rho_hat + rho_A from x_A (which is in C)
        return np.full(len(origins), -0.5 * params.rho_A)  # so max |x| >= rho_hat + rho_A / 2
    dmax = np.sqrt(((origins[:, None, :] - shape.hull[None]) ** 2).sum(-1)).max(axis=1)
    dmin, _ = shape.tree.query(origins)
    inside = shape.inside(origins)
    dmin = np.where(inside, -dmin, dmin)  # signed: negative inside C
    return np.minimum(dmin - params.r_T, params.r_max - dmax)


def _best_origin(params: GameParams, shape: _Shape, o0=None,
                 polish: bool = True) -> tuple[NDArray, float]:
    """The placement o maximizing the surrogate worst margin for one shape.

    A 41 x 41 grid of origins within rho_hat of C, then (``polish``) Nelder-Mead from the
    best grid point.
    """
    rh = params.r_max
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
    c, s = math.cos(rot), math.sin(rot)
    xA = np.array([params.rho_A * math.cos(a), params.rho_A * math.sin(a)]) - o
    xi_A = (c * xA[0] - s * xA[1], s * xA[0] + c * xA[1], wrap_pi(d + rot))
    xi_D = (r, 0.0, wrap_pi(rot))
    return xi_A, xi_D, r, wrap_pi(a + rot)


def _verify(params: GameParams, a, d, o) -> Witness:
    xi_A, xi_D, r, bearing = _to_global(params, a, d, o)
    b = dominance_region(xi_A, xi_D, intruder_field(params), defender_field(params)).boundary()
    lo = float(b.closest_to((0.0, 0.0)).distance)
    hi = float(b.farthest_from((0.0, 0.0)).distance)
    w = min(lo - params.r_T, params.r_max - hi)
    return Witness(xi_A=tuple(map(float, xi_A)), xi_D=tuple(map(float, xi_D)), r=r,
                   bearing=bearing, min_radius=lo, max_radius=hi, worst_margin=w)


def as_worded_check(params: GameParams, opts: SearchOptions) -> Check:
    """The check ``assumption1_as_worded`` (module docstring).

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    opts : SearchOptions
        Effort and seed of the seeded search over relative configurations.

    Returns
    -------
    Check
        lhs = the best worst margin found (length), rhs = 0; ``holds`` when a verified
        configuration meets both conditions (no witness is evidence, not proof, of none).

    See Also
    --------
    reach.game.check_assumptions : Every check.

    Examples
    --------
    >>> from reach.game import SearchOptions, as_worded_check
    >>> from reach.params import GameParams
    >>> as_worded_check(GameParams.paper(), SearchOptions(n_shapes=4)).holds
    True
    """
    name = "assumption1_as_worded"
    # here, not at the top: importing scipy.stats costs about 0.6 s (it builds its
    # distributions' docstrings), paid by every command that imports the game otherwise
    from scipy.stats import qmc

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
            name=name, holds=False, lhs=-0.5 * params.rho_A, rhs=0.0,
            margin=-0.5 * params.rho_A,
            note=f"no configuration found: for each of the {len(shapes)} sampled relative "
            f"configurations (seeded, seed {opts.seed}) C has a point (exact margin "
            "evaluation) more than 2 rho_hat + rho_A from x_A, which is in C, so no placement "
            "keeps max |x| <= rho_hat; lhs is an upper bound on the worst margin (evidence, not "
            "proof, for the configurations not sampled)", depends_on=DEPENDS["as_worded"])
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
        return Check(name=name, holds=None, lhs=None, rhs=0.0, margin=None,
                     note="undefined: " + (refusals[0] if refusals else "no candidate verified")
                     + f"; {search}", depends_on=DEPENDS["as_worded"])
    desc = (f"x_D = ({best.xi_D[0]:.6g}, 0) heading {best.xi_D[2]:.6g}, x_A = "
            f"({best.xi_A[0]:.6g}, {best.xi_A[1]:.6g}) heading {best.xi_A[2]:.6g} (global "
            f"frame): min |x| over C = {best.min_radius:.6g} (r_T = {params.r_T:.6g}), max |x| = "
            f"{best.max_radius:.6g} (rho_hat = {params.r_max:.6g})")
    if best.worst_margin > 0:
        note = f"witness: {desc}; lhs = min(min|x| - r_T, rho_hat - max|x|); {search}"
    else:
        note = (f"no configuration found; closest: {desc}; lhs = min(min|x| - r_T, rho_hat - "
                f"max|x|); {search} (evidence, not proof, that none exists)")
    return Check(name=name, holds=bool(best.worst_margin > 0), lhs=best.worst_margin, rhs=0.0,
                 margin=best.worst_margin, note=note, depends_on=DEPENDS["as_worded"],
                 witness=best)
