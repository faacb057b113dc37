"""Fig. 2: Dubins shortest paths.

Left: the final heading free (:func:`reach.dubins.path_to_point`): a CS path to a point
outside the turning circles, and a CC path to a point inside the left turning circle (where
CS does not exist). Right: the final heading fixed (:func:`reach.dubins.path_to_pose`): a CSC
path. Each path has its own colour and its word in the legend; arrows are the initial and
final headings. The turning circles (radius R) of the start and of the fixed final pose are
grey and dashed; a circle that only one arc of a path runs on is dashed in a light tint of
that path's colour, so that no circle reads as a piece of a path. The three paths share
their start and turning radius; the figure draws the paths it is given (the paper's choice
of start and ends, with a unit radius, is in :mod:`experiments.studies.figure_inputs`).
"""

from __future__ import annotations

import math

from matplotlib.figure import Figure
from matplotlib.lines import Line2D

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from paper_figures.plots import arc_circle, draw_agent, draw_path, turning_circles
from reach.dubins import DubinsPath

__all__ = ["NAME", "SIZE", "caption", "draw"]

NAME = "fig02_dubins_paths"
SIZE = "column"  #: natural size (:data:`paper_figures.style.SIZES`)
CS_COLOR = S.DEFENDER  # blue: the CS path
CC_COLOR = "#7b3294"  # purple: the CC path
FIXED_COLOR = "#009e73"  # bluish green: the CSC path
CIRCLE = "0.55"  # grey of the start's and the pose's turning circles
DASH = (0, (3, 2))
SAME = 1e-6  # two circle centres this close (length) are one circle


def _centres(config, radius):
    x, y, h = (float(v) for v in config)
    return [(x - s * radius * math.sin(h), y + s * radius * math.cos(h)) for s in (1.0, -1.0)]


def _own_circles(ax, path: DubinsPath, color, drawn):
    """The circle of each arc of ``path`` that is not in ``drawn`` (centres already drawn),
    dashed in a tint of ``color``."""
    s = 0.0
    for kind, seg in zip(path.word, path.segments, strict=True):
        if kind in "LR" and seg > 1e-9:
            conf = path.at(s)
            side = 1.0 if kind == "L" else -1.0
            c = (conf[0] - side * path.radius * math.sin(conf[2]),
                 conf[1] + side * path.radius * math.cos(conf[2]))
            if all(math.dist(c, d) > SAME * max(1.0, path.radius) for d in drawn):
                arc_circle(ax, conf, path.radius, kind, color=S.tint(color, 0.45), lw=0.7,
                           ls=DASH, zorder=1)
                drawn.append(c)
        s += seg


def _label(ax, xy, text, offset, color="k"):
    """``text`` ``offset`` points from the point ``xy`` it names, with a thin leader."""
    ax.annotate(text, xy=xy, xytext=offset, textcoords="offset points", ha="center",
                va="center", color=color, fontsize=S.fs("note"),
                arrowprops=dict(arrowstyle="-", lw=0.4, color=color, shrinkA=1.5, shrinkB=2.5))


@S.styled(SIZE)
def draw(free_cs: DubinsPath, free_cc: DubinsPath, fixed: DubinsPath, *,
         size: S.FigureSize) -> Figure:
    """Fig. 2 from three shortest paths with one start and radius.

    Parameters
    ----------
    free_cs, free_cc : DubinsPath
        Free final heading: to a point outside the turning circles (a CS word) and to one
        inside the left turning circle (a CC word).
    fixed : DubinsPath
        Fixed final heading (a CSC word).
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    R = free_cs.radius
    start = tuple(free_cs.start)
    fig = new_figure(figsize=size.figsize(size.width))
    axes = fig.subplots(1, 2, sharey=True)
    handles = []
    ax = axes[0]
    turning_circles(ax, start, R, color=CIRCLE, ls=DASH, zorder=1)
    drawn = _centres(start, R)
    for path, color in ((free_cs, CS_COLOR), (free_cc, CC_COLOR)):
        _own_circles(ax, path, color, drawn)
        handles.append(draw_path(ax, path, color=color, lw=1.3, zorder=4,
                                 label=f"{path.word}: $\\psi_f$ free"))
        end = path.end
        draw_agent(ax, end[:2], end[2], color, arrow=0.7 * R, size=3.0, marker="s")
    draw_agent(ax, start[:2], start[2], "k", arrow=0.8 * R, size=3.5)
    _label(ax, start[:2], "$\\mathbf{x}_0,\\psi_0$", (0, -14))
    _label(ax, free_cs.end[:2], "$\\mathbf{x}_f$", (-6, 9), CS_COLOR)
    _label(ax, free_cc.end[:2], "$\\mathbf{x}_f'$", (-5, 22), CC_COLOR)
    ax.set_title("final heading free")
    ax = axes[1]
    pose = fixed.end
    turning_circles(ax, start, R, color=CIRCLE, ls=DASH, zorder=1)
    turning_circles(ax, pose, R, color=CIRCLE, ls=DASH, zorder=1)
    _own_circles(ax, fixed, FIXED_COLOR, _centres(start, R) + _centres(pose, R))
    handles.append(draw_path(ax, fixed, color=FIXED_COLOR, lw=1.3, zorder=4,
                             label=f"{fixed.word}: $\\psi_f$ fixed"))
    draw_agent(ax, start[:2], start[2], "k", arrow=0.8 * R, size=3.5)
    draw_agent(ax, pose[:2], pose[2], FIXED_COLOR, arrow=0.8 * R, size=3.0, marker="s")
    _label(ax, start[:2], "$\\mathbf{x}_0,\\psi_0$", (0, -14))
    _label(ax, pose[:2], "$\\mathbf{x}_f,\\psi_f$", (8, -20), FIXED_COLOR)
    ax.set_title("final heading fixed")
    for ax in axes:
        ax.set_xlim(-2.4 * R, 5.0 * R)
        ax.set_ylim(-1.9 * R, 4.0 * R)
        ax.set_aspect("equal")
        ax.set_xlabel("$x/R$")
    axes[0].set_ylabel("$y/R$")
    handles += [
        Line2D([], [], color=CIRCLE, lw=0.6, ls=DASH, label="turning circles ($R$)"),
        Line2D([], [], color="k", marker="o", ms=3.5, ls="none", label="start"),
        Line2D([], [], color="0.3", marker="s", ms=3.0, ls="none", label="end"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=size.columns(3), handlelength=1.5,
               columnspacing=0.8, handletextpad=0.5)
    return fit_height(fig)


def caption(free_cs: DubinsPath, free_cc: DubinsPath, fixed: DubinsPath) -> str:
    """The caption of :func:`draw` for the paths given (plain text)."""
    def pt(p):
        return f"({p[0]:.2f}, {p[1]:.2f})"

    return (
        f"Dubins shortest paths from x_0 = {pt(free_cs.start)} heading "
        f"{free_cs.start[2]:.2f} rad, turning radius R = {free_cs.radius:g} (axes in units "
        f"of R). Left, final heading free: the {free_cs.word} path to x_f = "
        f"{pt(free_cs.end)} (length {free_cs.length:.3f}) and the {free_cc.word} path to "
        f"x_f' = {pt(free_cc.end)} inside the left turning circle, where no CS path exists "
        f"(length {free_cc.length:.3f}). Right, final heading fixed: the {fixed.word} path to "
        f"{pt(fixed.end)} heading {fixed.end[2]:.2f} rad (length {fixed.length:.3f}). Grey "
        "dashed: the turning circles of the start and of the final pose; tinted dashed: a "
        "circle only one arc of a path runs on. Arrows: initial and final headings.\n"
        "Differs from the paper's Fig. 2: the paper draws one free-heading path (CS) and "
        "does not name the words; this figure adds the CC case of a point inside a turning "
        "circle and names each word the toolkit returns."
    )
