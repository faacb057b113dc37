"""Figure of one engagement's guaranteed region G (``dubins-defense guaranteed --plot``).

Reads an :class:`experiments.studies.guaranteed.GuaranteedReport`; recomputes nothing; the
caller saves the Figure. Head-on local frame: the target disk at the origin, the defender at
(r, 0) heading +x, the intruder at (r + rho_A, 0) heading -x. Drawn: C's boundary (black)
and its fill, G (light blue fill, dark blue boundary), the target disk (green), the
defender's turning circles (dotted, in the legend), both agents with their headings, and
the best breach path with the point where its certificate margin is tightest. G is computed
on a lattice of states (spacing h), so its boundary is a staircase at that spacing where it
follows no smooth curve; the legend says so rather than smoothing it.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_agent, draw_region

__all__ = ["guaranteed_figure"]

G_FILL = "#9ecae1"  # light blue: apart from the target's green (style.TARGET_FILL)
G_EDGE = "#08519c"
BREACH = "#c51b7d"  # magenta


@S.styled("page")
def guaranteed_figure(report, *, size: S.FigureSize) -> Figure:
    """The figure of ``report`` (a :class:`experiments.studies.guaranteed.GuaranteedReport`).

    Parameters
    ----------
    report : GuaranteedReport
        G, C, the breach search and the parameters at one engagement.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default ``page``).

    Returns
    -------
    Figure
        The figure.
    """
    p = report.params
    r = report.r
    fig = new_figure(figsize=size.figsize(0.5 * size.width))
    ax = fig.subplots()
    ax.add_patch(Circle((0, 0), p.r_T, facecolor=S.TARGET_FILL, edgecolor=S.TARGET_EDGE,
                        lw=0.8, alpha=0.5, zorder=0, label="target"))
    draw_region(ax, [lp.vertices for lp in report.dominance.loops], fill=S.C_FILL,
                edge=S.C_EDGE, lw=0.7, alpha=None, zorder=1,
                label=r"$\mathcal{C}$ (pointwise dominance)")
    res = report.region.resolution
    draw_region(ax, [lp.vertices for lp in report.region.loops], fill=G_FILL, edge=G_EDGE,
                lw=0.5, alpha=0.85, zorder=2,
                label=f"$G$ (guaranteed; on a lattice, $h$ = {res.spacing:g})")
    RD = p.R_D
    for cy in (RD, -RD):
        ax.add_patch(Circle((r, cy), RD, fill=False, ls=":", lw=0.7, color=S.DEFENDER,
                            zorder=3, label=(f"defender's turning circles ($R_D$ = {RD:.3g})"
                                             if cy > 0 else None)))
    draw_agent(ax, (r, 0), 0.0, S.DEFENDER, arrow=1.0, size=4, zorder=5, head=8,
               label="defender (heading $+x$)")
    draw_agent(ax, (r + p.rho_A, 0), math.pi, S.INTRUDER, arrow=1.0, size=4, zorder=5,
               head=8, label="intruder (heading $-x$)")
    b = report.breach.best
    if b is not None:
        xy = b.path.sample(min(0.02, b.path.length / 50 + 1e-9))[:, :2]
        lab = (f"best breach path, margin {b.value:+.3g}" if b.value > 0
               else f"best breach attempt, margin {b.value:+.3g} (not certified)")
        ax.plot(xy[:, 0], xy[:, 1], "-", color=BREACH, lw=1.1, zorder=6, label=lab)
        ax.plot(*b.margin.point, "x", color=BREACH, ms=5, zorder=7,
                label="tightest point of its certificate")
    if report.closest_distance > 0:
        ax.plot(*report.closest_point, "s", color=G_EDGE, ms=3, zorder=7,
                label="G's closest approach to the target centre")
    verts = np.concatenate([lp.vertices for lp in report.dominance.loops]) \
        if report.dominance.loops else np.zeros((1, 2))
    lo = np.minimum(verts.min(axis=0), [-p.r_T * 0.2, -1.0]) - 1.0
    hi = verts.max(axis=0) + 1.0
    ax.set_xlim(min(lo[0], r - 3 * RD), hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.set_xlabel("$x$ (length units, head-on local frame)")
    ax.set_ylabel("$y$ (length units)")
    ax.set_title(f"Guaranteed region at the head-on engagement $r$ = {r:.4g} "
                 f"({res.label()}): "
                 + ("$G$ meets the target" if report.meets_target else "$G$ misses the target"))
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center",
               ncol=size.columns(3))
    return fig
