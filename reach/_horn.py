"""The horn of the defender's side of C ahead of the defender, cut into grid-located loops.

Near its own position x_D the defender is first only in a cusp: straight ahead t_D is the
distance, while just beside the heading line the points lie inside its turning circles,
where t_D is about 2 pi R_D (a CC path). When the intruder gets there sooner than that, C
surrounds x_D, and the complement of C near x_D is a horn between the two circles, of
half-width about s^2 / (2 R_D) at distance s ahead. A grid of spacing h misses it where it
is thinner than h, that is up to s ~ sqrt(2 R_D h): the loops then run around x_D as if
the horn were part of C.

:func:`cut_defender_horn` detects that case (x_D, never in C, inside the polygons) and
cuts the horn into the loop the heading ray leaves through: an inlet from that loop edge
to x_D along the horn's two edges, each edge point found by bisection on the normal to the
ray (the edges are the turning circles, where t_D jumps, or the level curve t_A = t_D).
Frame and units: those of the region.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from .contour import Loop, bisect_segments

__all__ = ["cut_defender_horn"]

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


def _edge_points(margin, rays, offsets):
    """Per station, the horn edge on the side ``offsets`` (vectors, length = the first try):
    bisection between the ray point (outside C) and the nearest of offsets, offsets / 2, ...
    down to 1/64 of it that is in C; stations with none are left out. Returns (points,
    residuals)."""
    n = len(rays)
    probe = np.array(rays + offsets)
    found = np.zeros(n, dtype=bool)
    for _ in range(7):
        ins = margin(probe) >= 0
        found |= ins
        if found.all():
            break
        probe = np.where(found[:, None], probe, rays + 0.5 * (probe - rays))
    return bisect_segments(margin, probe[found], rays[found])


def cut_defender_horn(region, loops: list[Loop], spacing: float) -> list[Loop]:
    """The loops with the defender's horn cut in, or the loops unchanged.

    Unchanged when x_D is outside the polygons (the grid resolved the complement of C
    around it), when the heading ray leaves them through no edge, or when the ray enters C
    before it leaves the polygons (a pocket rather than a horn: not handled).

    Parameters
    ----------
    region : DominanceRegion
        Gives ``margin`` (t_D - t_A) and the defender configuration ``xi_D``.
    loops : list of Loop
        From :func:`reach.contour.grid_loops` on ``region.margin``: C on the left.
    spacing : float
        Their grid spacing (length): the width from which the edges are bracketed.
    """
    xD = np.asarray(region.xi_D[:2], dtype=float)
    psi = float(region.xi_D[2])
    e = np.array([math.cos(psi), math.sin(psi)])
    nrm = np.array([-e[1], e[0]])  # left of the heading
    if not loops or region.margin(xD) >= 0 or not _inside_polygons(xD, loops):
        return loops
    exit_ = _first_exit(xD, e, loops)
    if exit_ is None:
        return loops
    k, i, s_exit = exit_
    v = loops[k].vertices
    d = v[(i + 1) % len(v)] - v[i]
    if e[0] * d[1] - e[1] * d[0] <= 0:  # C must be on the ray's near side of that edge
        return loops
    s = np.concatenate([s_exit * np.geomspace(1e-8, 1 / 8, _N_GEOMETRIC, endpoint=False),
                        s_exit * np.linspace(1 / 8, 1 - 1e-3, _N_LINEAR)])
    rays = xD + s[:, None] * e
    if np.any(region.margin(rays) >= 0):
        return loops  # the ray enters C before the exit: a pocket
    width = np.minimum(spacing, s_exit)
    right, res_r = _edge_points(region.margin, rays, -width * nrm)
    left, res_l = _edge_points(region.margin, rays, width * nrm)
    # v[i] lies right of the ray: right edge inward, the tip x_D, left edge outward
    tip_res = float(abs(region.margin(xD)))
    inlet = np.concatenate([right[::-1], xD[None], left])
    inlet_res = np.concatenate([res_r[::-1], [tip_res], res_l])
    cut = Loop(np.concatenate([v[: i + 1], inlet, v[i + 1:]]),
               np.concatenate([loops[k].residual[: i + 1], inlet_res,
                               loops[k].residual[i + 1:]]))
    return [cut if j == k else lp for j, lp in enumerate(loops)]
