"""Fig. 2: Dubins shortest paths.

Left: the final heading free (:func:`reach.dubins.path_to_point`): a CS path to a point
outside the turning circles, and a CC path to a point inside the left turning circle (where
CS does not exist). Right: the final heading fixed (:func:`reach.dubins.path_to_pose`): a CSC
path. Turning circles (radius R) dashed; arrows are the initial and final headings. The words
drawn are the ones the toolkit returns (named in the legends). The three paths share their
start and turning radius; the figure draws the paths it is given (the paper's choice of
start and ends, with a unit radius, is in :mod:`experiments.studies.figures`).
"""

from __future__ import annotations

from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import arc_circle, draw_agent, draw_path, turning_circles
from reach.dubins import DubinsPath

__all__ = ["NAME", "draw"]

NAME = "fig02_dubins_paths"
CC_COLOR = "#7b3294"  # purple: the second free-heading path


def _arc_circles(ax, path, color):
    """The turning circle of every arc of ``path`` (dashed, in the path's colour)."""
    s = 0.0
    for kind, seg in zip(path.word, path.segments, strict=True):
        if kind in "LR" and seg > 1e-9:
            arc_circle(ax, path.at(s), path.radius, kind, color=color, alpha=0.6)
        s += seg


def draw(free_cs: DubinsPath, free_cc: DubinsPath, fixed: DubinsPath) -> Figure:
    """Fig. 2 from three shortest paths with one start and radius.

    Parameters
    ----------
    free_cs, free_cc : DubinsPath
        Free final heading: to a point outside the turning circles (a CS word) and to one
        inside the left turning circle (a CC word).
    fixed : DubinsPath
        Fixed final heading (a CSC word).
    """
    R = free_cs.radius
    start = tuple(free_cs.start)
    x_cs, x_cc, pose = free_cs.end, free_cc.end, fixed.end
    fig = new_figure(figsize=(S.SINGLE, 1.8))
    axes = fig.subplots(1, 2, sharey=True)
    ax = axes[0]
    turning_circles(ax, start, R)
    for path, color in ((free_cs, S.DEFENDER), (free_cc, CC_COLOR)):
        _arc_circles(ax, path, color)
        draw_path(ax, path, color=color, lw=1.2, label=f"{path.word}, free $\\psi_f$",
                  zorder=4)
        end = path.end
        draw_agent(ax, end[:2], end[2], color, arrow=0.7, size=3.0, marker="s")
    draw_agent(ax, start[:2], start[2], "k", arrow=0.8, size=3.5)
    ax.text(0.15, -0.35, "$\\mathbf{x}_0,\\psi_0$", fontsize=7, ha="left", va="top")
    ax.text(x_cs[0], x_cs[1] + 0.35, "$\\mathbf{x}_f$", fontsize=7, ha="center",
            va="bottom", color=S.DEFENDER)
    ax.text(x_cc[0] - 0.2, x_cc[1] - 0.1, "$\\mathbf{x}_f'$", fontsize=7, ha="right",
            va="top", color=CC_COLOR)
    ax.set_title("final heading free", fontsize=7.5)
    ax = axes[1]
    turning_circles(ax, start, R)
    turning_circles(ax, pose, R, color="0.7")
    _arc_circles(ax, fixed, S.DEFENDER)
    draw_path(ax, fixed, color=S.DEFENDER, lw=1.2, label=f"{fixed.word}, fixed $\\psi_f$",
              zorder=4)
    draw_agent(ax, start[:2], start[2], "k", arrow=0.8, size=3.5)
    draw_agent(ax, pose[:2], pose[2], S.DEFENDER, arrow=0.8, size=3.0, marker="s")
    ax.text(0.15, -0.35, "$\\mathbf{x}_0,\\psi_0$", fontsize=7, ha="left", va="top")
    ax.text(pose[0] + 0.3, pose[1] + 0.3, "$\\mathbf{x}_f,\\psi_f$", fontsize=7, ha="left",
            va="bottom", color=S.DEFENDER)
    ax.set_title("final heading fixed", fontsize=7.5)
    for ax in axes:
        ax.set_xlim(-2.4, 5.0)
        ax.set_ylim(-1.6, 4.0)
        ax.set_aspect("equal")
        ax.tick_params(labelsize=6)
        ax.legend(loc="upper left", fontsize=5.8, handlelength=1.2, borderpad=0.25)
        ax.set_xlabel("$x/R$", fontsize=7)
    axes[0].set_ylabel("$y/R$", fontsize=7)
    return fig
