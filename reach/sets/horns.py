"""The thin horns of C and of its complement at the two vehicles, cut into the grid loops.

Near its own position x a vehicle is first only in a cusp: straight ahead its time is the
distance, while just beside its heading line the points lie inside its turning circles,
where its time is about 2 pi R (a CC path). So where the other vehicle gets there sooner,
the vehicle's side of C near x is a horn between its two circles, of half-width about
s^2 / (2 R) at distance s ahead:

- at the defender, a horn of the complement of C, when C surrounds x_D;
- at the intruder, a horn of C, when the defender reaches the points beside x_A first
  (as in the paper's head-on engagement).

A grid of spacing h misses a horn where it is thinner than h, that is up to s ~ sqrt(2 R h):
the loops then run around x_D as if its horn were part of C, and leave the part of C ahead
of x_A out, x_A itself included.

:func:`cut_horns` detects that case (the vehicle's position classified wrongly by the
polygons) and cuts the horn into the loop its heading ray crosses first: a sliver from that
loop edge to the vehicle's position along the horn's two edges, each edge point found by
bisection on the normal to the ray (the edges are the turning circles, where a time jumps,
or the level curve t_A = t_D). Loops smaller than the grid that the ray crosses before that
edge (grid points that happened to fall inside the horn) are part of the horn and are
dropped. Where the grid resolved the position but not a thinner neck of the horn further
along the ray, the ray crosses onto the wrong side of the polygons at one edge and back at
the next: ``_cut_necks`` joins the two edges by a channel (or, for C's horn, a bridge)
along the horn's edges, which joins their two loops or splits their loop in two.
Frame and units: those of the region.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from reach.sets.contour import Loop, bisect_segments

__all__ = ["cut_horns"]

_N_GEOMETRIC = 24  # stations from 1e-8 s* to s* / 8, geometrically spaced
_N_LINEAR = 48  # then to s* (1 - 1e-3), evenly


def _inside_polygons(p: NDArray[np.float64], loops) -> bool:
    """Even-odd membership of the point p in the loops' polygons (all loops together)."""
    crossings = 0
    for lp in loops:
        a = lp.vertices
        b = np.roll(a, -1, axis=0)
        straddle = (a[:, 1] > p[1]) != (b[:, 1] > p[1])
        with np.errstate(divide="ignore", invalid="ignore"):
            x = a[:, 0] + (p[1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / (b[:, 1] - a[:, 1])
        crossings += int(np.count_nonzero(straddle & (p[0] < x)))
    return crossings % 2 == 1


def _crossings(origin, e, loops) -> list[tuple[float, int, int, float]]:
    """Every loop edge the ray origin + s e (s > 0) crosses, nearest first: (s, loop,
    edge, cross(e, edge)); the cross product is > 0 where the edge runs from the ray's
    right to its left, i.e. where C (on the edge's left) is on the ray's near side."""
    out = []
    for k, lp in enumerate(loops):
        a = lp.vertices
        d = np.roll(a, -1, axis=0) - a
        denom = e[0] * d[:, 1] - e[1] * d[:, 0]  # cross(e, d)
        w = a - origin
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (w[:, 0] * d[:, 1] - w[:, 1] * d[:, 0]) / denom
            t = (w[:, 0] * e[1] - w[:, 1] * e[0]) / denom
        hit = (denom != 0) & (s > 0) & (t >= 0) & (t < 1)
        out += [(float(s[i]), k, int(i), float(denom[i])) for i in np.flatnonzero(hit)]
    return sorted(out)


def _banks(margin, rays, offset, ray_in_C: bool):
    """Per station, the horn's two edges: bisection between the ray point and the nearest of
    ray +- offset, +- offset / 2, ... down to 1/64 of it whose membership of C differs from
    the ray's (``ray_in_C``); stations with none are left out. Both sides in one pass (one
    margin call per step). Returns (right, right residuals, left, left residuals), the
    points on the C side, ``offset`` pointing left."""
    n = len(rays)
    base = np.concatenate([rays, rays])
    probe = base + np.concatenate([np.broadcast_to(-offset, rays.shape),
                                   np.broadcast_to(offset, rays.shape)])
    found = np.zeros(2 * n, dtype=bool)
    for _ in range(7):
        found |= (margin(probe) >= 0) != ray_in_C
        if found.all():
            break
        probe = np.where(found[:, None], probe, base + 0.5 * (probe - base))
    ends = (base[found], probe[found]) if ray_in_C else (probe[found], base[found])
    pts, res = bisect_segments(margin, *ends)
    left = np.arange(2 * n)[found] >= n
    return pts[~left], res[~left], pts[left], res[left]


def _within_corridor(lp: Loop, tip, e, s_max: float, half_width: float) -> bool:
    """Whether every vertex of the loop lies ahead of the tip, within s_max along the ray
    tip + s e and within half_width of it: a grid artefact of a horn along the ray."""
    w = lp.vertices - tip
    along = w @ e
    across = w[:, 0] * e[1] - w[:, 1] * e[0]
    return bool(np.all((along > 0) & (along <= s_max) & (np.abs(across) <= half_width)))


def cut_horns(region, loops: list[Loop], spacing: float) -> list[Loop]:
    """The loops with the horns at the defender and at the intruder cut in, where the grid
    missed them (see the module docstring).

    Parameters
    ----------
    region : DominanceRegion
        Gives ``margin`` (t_D - t_A) and the configurations ``xi_D``, ``xi_A``.
    loops : list of Loop
        From :func:`reach.sets.contour.grid_loops` on ``region.margin``: C on the left.
    spacing : float
        Their grid spacing (length): the width from which the edges are bracketed.

    Returns
    -------
    list of Loop
        The boundary loops with the horns cut in (frame of ``region``), C on the left.
    """
    for xi in (region.xi_D, region.xi_A):
        tip = np.asarray(xi[:2], dtype=float)
        e = np.array([math.cos(xi[2]), math.sin(xi[2])])
        in_C = bool(region.margin(tip) >= 0)
        loops = _cut_tip(region, loops, spacing, tip, e, in_C)
        loops = _cut_necks(region, loops, spacing, tip, e, in_C)
    return loops


def _stations(s0: float, s1: float, from_tip: bool) -> NDArray[np.float64]:
    """Distances along the ray at which the horn's edges are found, inside (s0, s1):
    geometric towards a tip, where the horn closes, then even."""
    if from_tip:
        return np.concatenate([s1 * np.geomspace(1e-8, 1 / 8, _N_GEOMETRIC, endpoint=False),
                               s1 * np.linspace(1 / 8, 1 - 1e-3, _N_LINEAR)])
    return np.linspace(s0, s1, _N_LINEAR + 2)[1:-1]


def _sliver(region, tip, e, s, spacing, in_C, v_side):
    """The horn's two edges at the stations s along the ray tip + s e, or None where the
    ray's membership of C is not ``in_C`` at a station (a pocket, not handled).

    Returns (first, first residuals, second, second residuals): ``first`` the edge on the
    side of the point ``v_side``, ordered away from the tip, and ``second`` the other.
    """
    rays = tip + s[:, None] * e
    if np.any((region.margin(rays) >= 0) != in_C):
        return None
    nrm = np.array([-e[1], e[0]])  # left of the heading
    width = min(spacing, float(s[-1]))
    right, res_r, left, res_l = _banks(region.margin, rays, width * nrm, in_C)
    if nrm @ (v_side - tip) < 0:
        return right, res_r, left, res_l
    return left, res_l, right, res_r


def _cut_tip(region, loops: list[Loop], spacing: float, tip, e, in_C: bool) -> list[Loop]:
    """The loops with the horn that starts at the vehicle's position ``tip`` (heading e)
    cut in: a sliver from the first loop edge on the ray to the tip, or the loops unchanged.

    Unchanged when the polygons classify the tip as C does (the grid resolved it), when
    the heading ray crosses no edge but those of loops within the horn, or when the ray's
    membership of C changes before the edge it crosses (a pocket rather than a horn: not
    handled).
    """
    if not loops or _inside_polygons(tip, loops) == in_C:
        return loops
    original, loops = loops, list(loops)
    while True:  # (the dropped loops lie ahead of the tip: its classification stays)
        cr = _crossings(tip, e, loops)
        if not cr:
            return original
        s_exit, k, i, cross = cr[0]
        if not _within_corridor(loops[k], tip, e, s_exit + 2 * spacing, 1.5 * spacing):
            break
        del loops[k]  # a grid point inside the horn: the cut below covers it
    # the polygons must be wrong on the ray's near side of that edge: C there for the
    # complement's horn, not C for C's horn
    if (cross > 0) == in_C:
        return original
    v, res = loops[k].vertices, loops[k].residual
    banks = _sliver(region, tip, e, _stations(0.0, s_exit, True), spacing, in_C, v[i])
    if banks is None:
        return original
    first, res_f, second, res_s = banks
    # v[i], its side's edge inward to the tip, the other edge outward, v[i + 1]
    tip_res = float(abs(region.margin(tip)))
    cut = Loop(np.concatenate([v[: i + 1], first[::-1], tip[None], second, v[i + 1:]]),
               np.concatenate([res[: i + 1], res_f[::-1], [tip_res], res_s, res[i + 1:]]))
    return [cut if j == k else lp for j, lp in enumerate(loops)]


def _cyclic(first: int, last: int, n: int) -> NDArray[np.intp]:
    """Indices first, first + 1, ..., last of a loop of n vertices, wrapping (all n when
    last = first - 1)."""
    return np.arange(first, first + (last - first) % n + 1) % n


def _cut_necks(region, loops: list[Loop], spacing: float, tip, e, in_C: bool,
               max_cuts: int = 8) -> list[Loop]:
    """The loops with the stretches of the horn ahead of a correctly classified tip that
    the grid missed cut in, nearest first: where the ray enters the wrong side of the
    polygons at one edge and leaves it at the next, its membership of C unchanged between,
    a channel (or, for C's horn, a bridge) along the horn's two edges joins the two edges'
    loops, or splits their loop in two."""
    for _ in range(max_cuts):
        # (the tip's own classification is not tested: after _cut_tip it is a vertex; the
        # orientation of the first edge says whether the ray turns wrong there)
        cr = _crossings(tip, e, loops)
        if len(cr) < 2:
            return loops
        (s_a, ka, ia, cross_a), (s_b, kb, ib, cross_b) = cr[:2]
        # wrong between the two: C on the near side of the first edge for C's horn (the ray
        # leaves C's polygons), not C for the complement's (it enters them)
        if (cross_a > 0) != in_C or (cross_b > 0) == in_C or (ka == kb and ia == ib):
            return loops
        va, ra = loops[ka].vertices, loops[ka].residual
        banks = _sliver(region, tip, e, _stations(s_a, s_b, False), spacing, in_C, va[ia])
        if banks is None:
            return loops
        first, res_f, second, res_s = banks
        # va[ia], its side's edge from a to b, vb[ib + 1] ... vb[ib], the other edge back,
        # va[ia + 1] ... va[ia]
        vb, rb = loops[kb].vertices, loops[kb].residual
        if ka == kb:  # one loop, split in two
            one = _cyclic(ib + 1, ia, len(va))
            two = _cyclic(ia + 1, ib, len(va))
            new = [Loop(np.concatenate([va[one], first]), np.concatenate([ra[one], res_f])),
                   Loop(np.concatenate([va[two], second[::-1]]),
                        np.concatenate([ra[two], res_s[::-1]]))]
        else:  # two loops, joined
            a = _cyclic(ia + 1, ia, len(va))
            b = _cyclic(ib + 1, ib, len(vb))
            new = [Loop(np.concatenate([va[a], first, vb[b], second[::-1]]),
                        np.concatenate([ra[a], res_f, rb[b], res_s[::-1]]))]
        loops = [lp for j, lp in enumerate(loops) if j not in (ka, kb)] + new
    return loops
