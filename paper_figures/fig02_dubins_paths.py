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
from matplotlib.lines import Line2D

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import arc_circle, draw_agent, draw_path, turning_circles
from reach.dubins import DubinsPath

__all__ = ["NAME", "draw"]

NAME = "fig02_dubins_paths"
CC_COLOR = "#7b3294"  # purple: the second free-heading path


def _arc_circles(ax, path, color, phase=None):
    """The turning circle of every arc of ``path``: dashed in the path's colour, opaque and
    on top, so that it hides the grey circle it coincides with instead of mixing with it.
    ``phase`` 0 or 1: dashes 2 on, 4 off, shifted by half a period for the second of two paths
    that run on one circle, whose dashes then alternate and both stay visible."""
    ls = (0, (3, 2)) if phase is None else (3 * phase, (2, 4))
    s = 0.0
    for kind, seg in zip(path.word, path.segments, strict=True):
        if kind in "LR" and seg > 1e-9:
            arc_circle(ax, path.at(s), path.radius, kind, color=color, zorder=2, ls=ls)
        s += seg


def _label(ax, xy, text, at, color="k"):
    """``text`` at ``at`` (data), with a thin leader to the point ``xy`` it names."""
    ax.annotate(text, xy=xy, xytext=at, ha="center", va="center", color=color,
                fontsize=S.NOTE_SIZE + 0.5,
                arrowprops=dict(arrowstyle="-", lw=0.4, color=color, shrinkA=1.5, shrinkB=2.5))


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
    fig = new_figure(figsize=(S.SINGLE, 2.75))
    axes = fig.subplots(1, 2, sharey=True)
    handles = []
    ax = axes[0]
    turning_circles(ax, start, R, zorder=1)
    for k, (path, color) in enumerate(((free_cs, S.DEFENDER), (free_cc, CC_COLOR))):
        _arc_circles(ax, path, color, phase=k)
        handles.append(draw_path(ax, path, color=color, lw=1.2,
                                 label=f"{path.word}, free $\\psi_f$", zorder=4))
        end = path.end
        draw_agent(ax, end[:2], end[2], color, arrow=0.7, size=3.0, marker="s")
    draw_agent(ax, start[:2], start[2], "k", arrow=0.8, size=3.5)
    _label(ax, start[:2], "$\\mathbf{x}_0,\\psi_0$", (0.0, -1.45 * R))
    _label(ax, x_cs[:2], "$\\mathbf{x}_f$", (x_cs[0] - 0.3 * R, x_cs[1] + 0.8 * R), S.DEFENDER)
    _label(ax, x_cc[:2], "$\\mathbf{x}_f'$", (x_cc[0] - 0.5 * R, x_cc[1] + 2.7 * R), CC_COLOR)
    ax.set_title("final heading free")
    ax = axes[1]
    turning_circles(ax, start, R, zorder=1)
    turning_circles(ax, pose, R, color="0.7", zorder=1)
    _arc_circles(ax, fixed, S.DEFENDER)
    handles.append(draw_path(ax, fixed, color=S.DEFENDER, lw=1.2,
                             label=f"{fixed.word}, fixed $\\psi_f$", zorder=4))
    draw_agent(ax, start[:2], start[2], "k", arrow=0.8, size=3.5)
    draw_agent(ax, pose[:2], pose[2], S.DEFENDER, arrow=0.8, size=3.0, marker="s")
    _label(ax, start[:2], "$\\mathbf{x}_0,\\psi_0$", (0.0, -1.45 * R))
    _label(ax, pose[:2], "$\\mathbf{x}_f,\\psi_f$", (pose[0] + 0.6 * R, pose[1] - 1.9 * R),
           S.DEFENDER)
    ax.set_title("final heading fixed")
    for ax in axes:
        ax.set_xlim(-2.4 * R, 5.0 * R)
        ax.set_ylim(-1.9 * R, 4.0 * R)
        ax.set_aspect("equal")
        ax.set_xlabel("$x/R$")
    axes[0].set_ylabel("$y/R$")
    handles += [
        Line2D([], [], color="0.45", lw=0.6, ls=(0, (3, 2)),
               label="turning circles, radius $R$"),
        Line2D([], [], color=S.DEFENDER, lw=0.6, ls=(0, (3, 2)),
               label="in a path's colour: its arcs' circles"),
        Line2D([], [], color="k", marker="o", ms=3.5, ls="none", label="start (arrow: heading)"),
        Line2D([], [], color="0.3", marker="s", ms=3.0, ls="none", label="end (arrow: heading)"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=2, handlelength=1.6,
               columnspacing=0.8)
    return fig
