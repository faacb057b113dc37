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
dropped. Frame and units: those of the region.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from .contour import Loop, bisect_segments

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


def _first_exit(origin, e, loops):
    """The first loop edge the ray origin + s e (s > 0) crosses: (loop, edge, s) or None."""
    best = None
    for k, lp in enumerate(loops):
        a = lp.vertices
        d = np.roll(a, -1, axis=0) - a
        denom = e[0] * d[:, 1] - e[1] * d[:, 0]  # cross(e, d)
        w = a - origin
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (w[:, 0] * d[:, 1] - w[:, 1] * d[:, 0]) / denom
            t = (w[:, 0] * e[1] - w[:, 1] * e[0]) / denom
        hit = (denom != 0) & (s > 0) & (t >= 0) & (t < 1)
        if hit.any():
            i = int(np.flatnonzero(hit)[np.argmin(s[hit])])
            if best is None or s[i] < best[2]:
                best = (k, i, float(s[i]))
    return best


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
    missed them (see the module docstring)."""
    for xi in (region.xi_D, region.xi_A):
        loops = _cut_horn(region, loops, spacing, xi)
    return loops


def _cut_horn(region, loops: list[Loop], spacing: float, xi) -> list[Loop]:
    """The loops with the horn ahead of the configuration ``xi`` (a vehicle's) cut in, or
    the loops unchanged.

    Unchanged when the polygons classify the vehicle's position as C does (the grid
    resolved it), when the heading ray crosses no edge but those of loops within the horn,
    or when the ray's membership of C changes before the edge it crosses (a pocket rather
    than a horn: not handled).

    Parameters
    ----------
    region : DominanceRegion
        Gives ``margin`` (t_D - t_A).
    loops : list of Loop
        From :func:`reach.contour.grid_loops` on ``region.margin``: C on the left.
    spacing : float
        Their grid spacing (length): the width from which the edges are bracketed.
    xi : tuple of float
        The vehicle's configuration (x, y, heading).
    """
    tip = np.asarray(xi[:2], dtype=float)
    e = np.array([math.cos(xi[2]), math.sin(xi[2])])
    nrm = np.array([-e[1], e[0]])  # left of the heading
    in_C = bool(region.margin(tip) >= 0)
    if not loops or _inside_polygons(tip, loops) == in_C:
        return loops
    original, loops = loops, list(loops)
    while True:  # (the dropped loops lie ahead of the tip: its classification stays)
        exit_ = _first_exit(tip, e, loops)
        if exit_ is None:
            return original
        k, i, s_exit = exit_
        if not _within_corridor(loops[k], tip, e, s_exit + 2 * spacing, 1.5 * spacing):
            break
        del loops[k]  # a grid point inside the horn: the cut below covers it
    v = loops[k].vertices
    d = v[(i + 1) % len(v)] - v[i]
    # the polygons must be wrong on the ray's near side of that edge: C there (on the
    # edge's left) for the complement's horn, not C for C's horn
    if (e[0] * d[1] - e[1] * d[0] > 0) == in_C:
        return original
    s = np.concatenate([s_exit * np.geomspace(1e-8, 1 / 8, _N_GEOMETRIC, endpoint=False),
                        s_exit * np.linspace(1 / 8, 1 - 1e-3, _N_LINEAR)])
    rays = tip + s[:, None] * e
    if np.any((region.margin(rays) >= 0) != in_C):
        return original  # the ray's membership changes before the edge: a pocket
    width = np.minimum(spacing, s_exit)
    right, res_r, left, res_l = _banks(region.margin, rays, width * nrm, in_C)
    # from the bank on v[i]'s side inward to the tip, then the other bank outward
    tip_res = float(abs(region.margin(tip)))
    if nrm @ (v[i] - tip) < 0:  # v[i] right of the ray
        inlet = np.concatenate([right[::-1], tip[None], left])
        inlet_res = np.concatenate([res_r[::-1], [tip_res], res_l])
    else:
        inlet = np.concatenate([left[::-1], tip[None], right])
        inlet_res = np.concatenate([res_l[::-1], [tip_res], res_r])
    cut = Loop(np.concatenate([v[: i + 1], inlet, v[i + 1:]]),
               np.concatenate([loops[k].residual[: i + 1], inlet_res,
                               loops[k].residual[i + 1:]]))
    return [cut if j == k else lp for j, lp in enumerate(loops)]
