"""Fig. 1: the setting (replaces the paper's AI-generated picture).

The target disk of radius r_T (green), the target sensing region (TSR) out to r_T + rho_T
(brown annulus; intruders appear on its outer circle), an intruder that has moved radially
in from its arrival point with its sensing disk of radius rho_A (red), and the defender.
Sizes are the paper's parameters (r_T = 10, rho_T = 20, rho_A = 3); the two agents' places
are illustrative, not the output of a computation.
"""

from __future__ import annotations

import math

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Arc, Circle, Patch

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_agent, draw_arena
from reach.params import GameParams

__all__ = ["NAME", "draw"]

NAME = "fig01_setting"


def _dimension(ax, p0, p1, text, color, offset=(0.0, 0.0), style="<->", **kw):
    ax.annotate("", xy=p1, xytext=p0,
                arrowprops=dict(arrowstyle=style, lw=0.7, color=color, shrinkA=0, shrinkB=0))
    mid = ((p0[0] + p1[0]) / 2 + offset[0], (p0[1] + p1[1]) / 2 + offset[1])
    ax.text(*mid, text, color=color, ha="center", va="center", fontsize=8,
            bbox=dict(boxstyle="round,pad=0.1", fc="white", ec="none", alpha=0.8), **kw)


def draw(p: GameParams) -> Figure:
    """Fig. 1 for the parameters ``p`` (the paper's: :meth:`GameParams.paper`)."""
    fig = new_figure(figsize=(S.SINGLE, S.SINGLE))
    ax = fig.subplots()
    draw_arena(ax, p, tsr_fill=True, labels=False)
    phi = math.radians(55)
    u = (math.cos(phi), math.sin(phi))
    r_a = p.r_spawn - 8.0
    xa = (r_a * u[0], r_a * u[1])
    spawn = (p.r_spawn * u[0], p.r_spawn * u[1])
    ax.add_patch(Circle(xa, p.rho_A, facecolor=S.SENSING_FILL, edgecolor=S.INTRUDER, lw=0.6,
                        ls=(0, (3, 2)), zorder=3))
    ax.plot([spawn[0], xa[0]], [spawn[1], xa[1]], color=S.INTRUDER, lw=0.8, ls=(0, (2, 1.5)),
            zorder=4)
    ax.plot(*spawn, "v", color=S.INTRUDER, ms=4, zorder=5)
    draw_agent(ax, xa, phi + math.pi, S.INTRUDER, arrow=3.5, size=4.5)
    psi_d = math.radians(95)
    xd = (13.0 * math.cos(math.radians(20)), 13.0 * math.sin(math.radians(20)))
    draw_agent(ax, xd, psi_d, S.DEFENDER, arrow=3.5, size=4.5)
    ax.text(xa[0] - 3.8, xa[1] - 0.6, "$\\xi_A=(\\mathbf{x}_A,\\psi_A)$", color=S.INTRUDER,
            fontsize=S.NOTE_SIZE + 0.5, ha="right", va="center")
    ax.text(xd[0] + 1.2, xd[1] - 1.5, "$\\xi_D=(\\mathbf{x}_D,\\psi_D)$", color=S.DEFENDER,
            fontsize=S.NOTE_SIZE + 0.5, ha="left", va="top")
    ax.text(spawn[0] + 1.0, spawn[1] + 0.8, "arrival at angle $\\varphi$", color=S.INTRUDER,
            fontsize=S.NOTE_SIZE + 0.5, ha="left", va="bottom")
    # dimensions
    a = math.radians(200)
    _dimension(ax, (0, 0), (p.r_T * math.cos(a), p.r_T * math.sin(a)), "$r_T$",
               S.TARGET_EDGE, offset=(-0.6, 1.8), style="->")
    b = math.radians(-40)
    _dimension(ax, (p.r_T * math.cos(b), p.r_T * math.sin(b)),
               (p.r_spawn * math.cos(b), p.r_spawn * math.sin(b)), "$\\rho_T$", S.TSR_EDGE,
               offset=(1.6, 1.6))
    # rho_A: one-headed, from the disk's centre at right angles to both the heading (in) and
    # the radial path (out), starting outside the intruder's dot: no arrow crosses another
    c = phi + math.pi / 2
    end = (xa[0] + p.rho_A * math.cos(c), xa[1] + p.rho_A * math.sin(c))
    ax.annotate("", xy=end, xytext=xa,
                arrowprops=dict(arrowstyle="->", lw=0.5, color=S.INTRUDER, mutation_scale=5,
                                shrinkA=3.0, shrinkB=0))
    ax.text(end[0] - 0.3, end[1] + 0.3, "$\\rho_A$", color=S.INTRUDER, ha="right",
            va="bottom", fontsize=8)
    # the arrival angle phi, measured from the x axis at the target centre
    ref = 0.75 * p.r_T
    ax.plot([0, ref], [0, 0], color="0.35", lw=0.5, zorder=2)
    ax.plot([0, ref * u[0]], [0, ref * u[1]], color="0.35", lw=0.5, zorder=2)
    ax.add_patch(Arc((0, 0), 0.9 * p.r_T, 0.9 * p.r_T, theta1=0.0, theta2=math.degrees(phi),
                     color="0.35", lw=0.6, zorder=2))
    ax.text(0.58 * p.r_T * math.cos(phi / 2), 0.58 * p.r_T * math.sin(phi / 2), "$\\varphi$",
            ha="center", va="center", fontsize=8, color="0.2")
    ax.plot(0, 0, "+", color="k", ms=4, mew=0.6)
    handles = [
        Patch(facecolor=S.TARGET_FILL, edgecolor=S.TARGET_EDGE, label="target, radius $r_T$"),
        Patch(facecolor=S.TSR_FILL, edgecolor=S.TSR_EDGE,
              label="target sensing region (TSR), width $\\rho_T$"),
        Patch(facecolor=S.SENSING_FILL, edgecolor=S.INTRUDER,
              label="intruder's sensing disk, radius $\\rho_A$"),
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=4, label="defender"),
        Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=4, label="intruder"),
        Line2D([], [], color=S.INTRUDER, lw=0.8, ls=(0, (2, 1.5)), marker="v", ms=4,
               markevery=[0], label="intruder's radial path"),
    ]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.02), ncol=2,
              columnspacing=0.8, handlelength=1.4)
    lim = p.r_spawn + 2
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.axis("off")
    return fig
