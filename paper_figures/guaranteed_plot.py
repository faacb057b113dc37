"""Figure of one engagement's guaranteed region G (``dubins-defense guaranteed --plot``).

Reads an :class:`experiments.studies.guaranteed.GuaranteedReport`; recomputes nothing; the
caller saves the Figure. Head-on local frame: the target disk at the origin, the defender at
(r, 0) heading +x, the intruder at (r + rho_A, 0) heading -x. Drawn: C's boundary (black)
and its fill, G (light blue fill, dark blue boundary), the target disk (green), the
defender's turning circles (dotted, in the legend), both agents, and the best breach path
with the point where its certificate margin is tightest.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from paper_figures.canvas import new_figure
from paper_figures.plots import draw_region
from paper_figures.style import (
    C_EDGE,
    C_FILL,
    DEFENDER,
    DOUBLE,
    INTRUDER,
    TARGET_EDGE,
    TARGET_FILL,
)

__all__ = ["guaranteed_figure"]

G_FILL = "#9ecae1"  # light blue: apart from the target's green (style.TARGET_FILL)
G_EDGE = "#08519c"
BREACH = "#e7298a"


def guaranteed_figure(report) -> Figure:
    """The figure of ``report`` (a :class:`experiments.studies.guaranteed.GuaranteedReport`)."""
    p = report.params
    r = report.r
    fig = new_figure(figsize=(DOUBLE, 0.42 * DOUBLE))
    ax = fig.subplots()
    ax.add_patch(Circle((0, 0), p.r_T, facecolor=TARGET_FILL, edgecolor=TARGET_EDGE, lw=0.8,
                        alpha=0.5, zorder=0, label="target"))
    draw_region(ax, [lp.vertices for lp in report.dominance.loops], fill=C_FILL, edge=C_EDGE,
                lw=0.7, alpha=None, zorder=1, label=r"$\mathcal{C}$ (pointwise dominance)")
    draw_region(ax, [lp.vertices for lp in report.region.loops], fill=G_FILL, edge=G_EDGE,
                lw=0.9, alpha=0.85, zorder=2, label=r"$G$ (guaranteed, lattice)")
    RD = p.R_D
    for cy in (RD, -RD):
        ax.add_patch(Circle((r, cy), RD, fill=False, ls=":", lw=0.7, color=DEFENDER, zorder=3,
                            label=(f"defender's turning circles ($R_D$ = {RD:.3g})"
                                   if cy > 0 else None)))
    ax.plot([r], [0], "o", color=DEFENDER, zorder=5, label="defender")
    ax.plot([r + p.rho_A], [0], "o", color=INTRUDER, zorder=5, label="intruder")
    ax.annotate("", xy=(r + 0.8, 0), xytext=(r, 0),
                arrowprops={"arrowstyle": "->", "color": DEFENDER, "lw": 0.8}, zorder=5)
    ax.annotate("", xy=(r + p.rho_A - 0.8, 0), xytext=(r + p.rho_A, 0),
                arrowprops={"arrowstyle": "->", "color": INTRUDER, "lw": 0.8}, zorder=5)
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
    ax.set_xlabel("x (local frame)")
    ax.set_ylabel("y")
    ax.set_title(f"Guaranteed region at the head-on engagement r = {r:.4g} "
                 f"({report.region.resolution.label()}); "
                 + ("G meets the target" if report.meets_target else "G misses the target"))
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return fig

