"""Reusable drawing pieces for the paper figures and the CLI's ``--plot`` options.

Everything here draws result objects of the toolkit (Dubins paths, dominance boundaries);
nothing recomputes the mathematics. Frames are the ones of the objects drawn (global, target
at the origin, unless a caller transforms the vertices for display: a rotation or a
translation of a drawn polygon is a change of frame, not a new computation). The figures of
``simulate --plot`` and ``montecarlo --plot`` are in :mod:`paper_figures.trajectory_plot`
and :mod:`paper_figures.montecarlo_plot`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.patches import Circle, PathPatch, Wedge
from matplotlib.path import Path as MplPath

from paper_figures import style as S

__all__ = [
    "arc_circle",
    "draw_agent",
    "draw_arena",
    "draw_path",
    "draw_region",
    "guarding_wedges",
    "region_polylines",
    "rotate",
    "turning_circles",
]


# ------------------------------------------------------------------------------ geometry


def rotate(xy, angle: float) -> np.ndarray:
    """Rotate points (..., 2) about the origin by ``angle`` (rad, counter-clockwise)."""
    c, s = math.cos(angle), math.sin(angle)
    xy = np.asarray(xy, dtype=float)
    return np.stack([c * xy[..., 0] - s * xy[..., 1], s * xy[..., 0] + c * xy[..., 1]], -1)


def region_polylines(boundary, shift=(0.0, 0.0), angle: float = 0.0) -> list[np.ndarray]:
    """The loops of a :class:`reach.sets.dominance.DominanceBoundary` as vertex arrays.

    ``shift`` is added first, then the points are rotated by ``angle``: the change of frame
    from the head-on local frame (engagement on the +x axis) to the global one.
    """
    return [rotate(lp.vertices + np.asarray(shift, float), angle) for lp in boundary.loops]


# ------------------------------------------------------------------------------ drawing


def draw_arena(ax, params, *, tsr_fill: bool = False, labels: bool = True, lw: float = 1.0):
    """Target disk (green) and the TSR boundary circle r_T + rho_T (brown), global frame.

    Returns the legend handles (target, TSR boundary).
    """
    if tsr_fill:
        ax.add_patch(Circle((0, 0), params.r_spawn, facecolor=S.TSR_FILL, edgecolor="none",
                            zorder=0))
    tgt = ax.add_patch(Circle((0, 0), params.r_T, facecolor=S.TARGET_FILL,
                              edgecolor=S.TARGET_EDGE, lw=0.8 * lw, zorder=1,
                              label="target $r_T$" if labels else None))
    tsr = ax.add_patch(Circle((0, 0), params.r_spawn, facecolor="none", edgecolor=S.TSR_EDGE,
                              lw=lw, zorder=1,
                              label="TSR boundary $r_T+\\rho_T$" if labels else None))
    return tgt, tsr


def draw_region(ax, polylines: Sequence[np.ndarray], *, label: str | None = "$\\mathcal{C}$",
                fill: str = S.C_FILL, edge: str = S.C_EDGE, lw: float = 0.9,
                alpha: float | None = 0.85, zorder: float = 3):
    """Fill a region bounded by closed loops (outer counter-clockwise, holes clockwise).

    The loops form one compound path, so holes stay empty (non-zero winding); loops of
    fewer than three vertices are skipped. ``alpha`` None: opaque. Returns the patch, or
    None when no loop is left (nothing is drawn).
    """
    verts, codes = [], []
    for p in polylines:
        p = np.asarray(p, float)
        if len(p) < 3:
            continue
        verts.extend(p.tolist() + [p[0].tolist()])
        codes.extend([MplPath.MOVETO] + [MplPath.LINETO] * (len(p) - 1) + [MplPath.CLOSEPOLY])
    if not verts:
        return None
    patch = PathPatch(MplPath(verts, codes), facecolor=fill, edgecolor=edge, lw=lw,
                      alpha=alpha, zorder=zorder, label=label)
    ax.add_patch(patch)
    return patch


def draw_agent(ax, xy, heading: float | None, color: str, *, arrow: float = 1.5,
               marker: str = "o", size: float = 4.0, label: str | None = None,
               zorder: float = 6, hollow: bool = False, head: float = 7.0,
               lw: float = 0.9):
    """A dot at ``xy`` with a heading arrow of length ``arrow`` (data units); ``head``: the
    arrowhead's size (points), ``lw`` its shaft's width (points)."""
    x, y = float(xy[0]), float(xy[1])
    h = ax.plot([x], [y], marker, ms=size, color=color, zorder=zorder, label=label,
                mfc="white" if hollow else color, mew=0.9, ls="none")[0]
    if heading is not None and arrow > 0:
        tip = (x + arrow * math.cos(heading), y + arrow * math.sin(heading))
        ax.annotate("", xy=tip, xytext=(x, y), zorder=zorder,
                    arrowprops=dict(arrowstyle="-|>", color=color, lw=lw,
                                    mutation_scale=head, shrinkA=0, shrinkB=0))
    return h


def draw_path(ax, path, *, step: float = 0.02, **kw):
    """Plot a :class:`reach.dubins.DubinsPath` (sampled exactly every ``step``)."""
    pts = path.sample(step) if path.length > 0 else np.array([path.start])
    return ax.plot(pts[:, 0], pts[:, 1], **kw)[0]


def turning_circles(ax, config, radius: float, **kw):
    """Both turning circles of a configuration (x, y, heading), dashed by default."""
    x, y, h = (float(v) for v in config)
    kw = {"fill": False, "ls": (0, (3, 2)), "lw": 0.6, "color": "0.45", **kw}
    for side in (1.0, -1.0):
        c = (x - side * radius * math.sin(h), y + side * radius * math.cos(h))
        ax.add_patch(Circle(c, radius, **kw))


def arc_circle(ax, config, radius: float, kind: str, **kw):
    """The turning circle an arc of ``kind`` ('L' or 'R') starting at ``config`` runs on."""
    x, y, h = (float(v) for v in config)
    side = 1.0 if kind == "L" else -1.0
    c = (x - side * radius * math.sin(h), y + side * radius * math.cos(h))
    kw = {"fill": False, "ls": (0, (3, 2)), "lw": 0.6, "color": "0.45", **kw}
    ax.add_patch(Circle(c, radius, **kw))


def guarding_wedges(ax, intervals, radius: float, width: float, **kw):
    """Draw guarding-arc intervals (lo, hi) in radians as a ring segment at ``radius``."""
    out = []
    for lo, hi in intervals:
        out.append(ax.add_patch(Wedge((0, 0), radius + width / 2, math.degrees(lo),
                                      math.degrees(hi), width=width, **kw)))
    return out
