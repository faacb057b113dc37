"""Fig. 1: the setting (replaces the paper's AI-generated picture).

The target disk of radius r_T (green), the target sensing region (TSR) out to r_T + rho_T
(brown annulus; intruders appear on its outer circle), an intruder that has moved radially
in from its arrival point with its sensing disk of radius rho_A (red), and the defender.
Sizes are the paper's parameters (r_T = 10, rho_T = 20, rho_A = 3); the two agents' places
are illustrative, not the output of a computation. The arrival angle phi is measured at
the target centre from the x axis to the ray through the arrival point.

Every dimension's label stands beside its arrow, clear of it and of the disks it measures
(the layout tests check that no text covers an arrow).
"""

from __future__ import annotations

import math

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Arc, Circle, Patch

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from paper_figures.plots import draw_agent, draw_arena
from reach.params import GameParams

__all__ = ["NAME", "SIZE", "caption", "draw"]

NAME = "fig01_setting"
SIZE = "column"  #: natural size (:data:`paper_figures.style.SIZES`)
PHI = math.radians(55)  # the illustrative arrival angle
INTRUDER_IN = 8.0  # how far the intruder has come in from its arrival point (length)
DEFENDER_AT = (13.0, math.radians(20), math.radians(95))  # radius, bearing, heading
LABEL_GAP = 3.0  # points between a dimension line and its label
RAY = "0.35"  # the angle's rays and arc


def _dimension(ax, p0, p1, text, color, *, side=1, style="<->", shrink=(0.0, 0.0)):
    """An arrow from ``p0`` to ``p1`` with ``text`` beside its middle, ``LABEL_GAP`` points
    off the line on the left (``side`` 1) or right (-1) of the direction p0 -> p1, or
    (``side`` 0) beyond its end ``p1``, on the line."""
    ax.annotate("", xy=p1, xytext=p0,
                arrowprops=dict(arrowstyle=style, lw=0.7, color=color, mutation_scale=8,
                                shrinkA=shrink[0], shrinkB=shrink[1]))
    ang = math.atan2(p1[1] - p0[1], p1[0] - p0[0]) + side * math.pi / 2
    c, s = math.cos(ang), math.sin(ang)
    mid = p1 if side == 0 else ((p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2)
    gap = LABEL_GAP * (1.5 if side == 0 else 1.0)
    ax.annotate(text, xy=mid, xytext=(gap * c, gap * s),
                textcoords="offset points", color=color, fontsize=S.fs("text"),
                ha="left" if c > 0.3 else ("right" if c < -0.3 else "center"),
                va="bottom" if s > 0.3 else ("top" if s < -0.3 else "center"))


def _polar(r, a):
    return (r * math.cos(a), r * math.sin(a))


@S.styled(SIZE)
def draw(p: GameParams, *, size: S.FigureSize) -> Figure:
    """Fig. 1 for the parameters ``p`` (the paper's: :meth:`GameParams.paper`).

    Parameters
    ----------
    p : GameParams
        The game's radii (r_T, rho_T, rho_A).
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    fig = new_figure(figsize=size.figsize(size.width * 1.25))
    ax = fig.subplots()
    draw_arena(ax, p, tsr_fill=True, labels=False)
    xa = _polar(p.r_spawn - INTRUDER_IN, PHI)
    spawn = _polar(p.r_spawn, PHI)
    # the angle phi: from the x axis to the ray through the arrival point
    ax.plot([0, p.r_T], [0, 0], color=RAY, lw=0.5, zorder=2)
    ax.plot([0, spawn[0]], [0, spawn[1]], color=RAY, lw=0.5, zorder=2)
    ax.add_patch(Arc((0, 0), 0.9 * p.r_T, 0.9 * p.r_T, theta1=0.0, theta2=math.degrees(PHI),
                     color=RAY, lw=0.6, zorder=2))
    ax.text(*_polar(0.58 * p.r_T, PHI / 2), "$\\varphi$", ha="center", va="center",
            fontsize=S.fs("text"), color="0.2")
    ax.plot(0, 0, "+", color="k", ms=4, mew=0.6)
    ax.add_patch(Circle(xa, p.rho_A, facecolor=S.SENSING_FILL, edgecolor=S.INTRUDER, lw=0.6,
                        ls=(0, (3, 2)), zorder=3))
    ax.plot([spawn[0], xa[0]], [spawn[1], xa[1]], color=S.INTRUDER, lw=0.9, ls=(0, (2, 1.5)),
            zorder=4)
    ax.plot(*spawn, "v", color=S.INTRUDER, ms=4, zorder=5)
    draw_agent(ax, xa, PHI + math.pi, S.INTRUDER, arrow=3.5, size=4.5)
    rd, bearing, psi_d = DEFENDER_AT
    xd = _polar(rd, bearing)
    draw_agent(ax, xd, psi_d, S.DEFENDER, arrow=3.5, size=4.5)
    note = S.fs("note")
    ax.annotate("$\\xi_A=(\\mathbf{x}_A,\\psi_A)$", xy=(xa[0] - p.rho_A, xa[1]),
                xytext=(-3, 0), textcoords="offset points", color=S.INTRUDER, fontsize=note,
                ha="right", va="center")
    ax.annotate("$\\xi_D=(\\mathbf{x}_D,\\psi_D)$", xy=xd, xytext=(5, -4),
                textcoords="offset points", color=S.DEFENDER, fontsize=note, ha="left",
                va="top")
    ax.annotate("arrival at angle $\\varphi$", xy=spawn, xytext=(4, 3),
                textcoords="offset points", color=S.INTRUDER, fontsize=note, ha="left",
                va="bottom")
    # dimensions: r_T and rho_T on free rays of the arena, rho_A at right angles to the
    # intruder's heading and path, from the edge of its dot outwards
    a = math.radians(200)
    _dimension(ax, (0, 0), _polar(p.r_T, a), "$r_T$", S.TARGET_EDGE, side=-1, style="->")
    b = math.radians(-40)
    _dimension(ax, _polar(p.r_T, b), _polar(p.r_spawn, b), "$\\rho_T$", S.TSR_EDGE, side=1)
    c = PHI - math.pi / 2
    edge = (xa[0] + p.rho_A * math.cos(c), xa[1] + p.rho_A * math.sin(c))
    _dimension(ax, xa, edge, "$\\rho_A$", S.INTRUDER, side=0, style="->", shrink=(3.5, 0.0))
    handles = [
        Patch(facecolor=S.TARGET_FILL, edgecolor=S.TARGET_EDGE, label="target (radius $r_T$)"),
        Patch(facecolor=S.TSR_FILL, edgecolor=S.TSR_EDGE,
              label="sensing region TSR ($\\rho_T$)"),
        Patch(facecolor=S.SENSING_FILL, edgecolor=S.INTRUDER,
              label="intruder's sensing disk ($\\rho_A$)"),
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=4, label="defender"),
        Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=4, label="intruder"),
        Line2D([], [], color=S.INTRUDER, lw=0.9, ls=(0, (2, 1.5)), marker="v", ms=4,
               markevery=[0], label="intruder's radial path"),
    ]
    ax.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.01),
              ncol=size.columns(2), columnspacing=0.8, handlelength=1.4)
    lim = p.r_spawn + 2
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.axis("off")
    return fit_height(fig)


def caption(p: GameParams) -> str:
    """The caption of :func:`draw` for ``p`` (plain text)."""
    return (
        f"The setting. The target (green disk, radius r_T = {p.r_T:g}) inside the target "
        f"sensing region (TSR, brown annulus of width rho_T = {p.rho_T:g}); intruders appear on "
        f"its outer circle (radius r_T + rho_T = {p.r_spawn:g}) at an arrival angle phi "
        "measured at the target centre, move radially in, and sense the defender within rho_A = "
        f"{p.rho_A:g} (red disk). The agents' places are illustrative; the radii are the "
        "paper's simulation values.\n"
        "Differs from the paper's Fig. 1: the paper's picture was generated by an image "
        "model and shows no agents, angle or dimensions; this one is drawn to scale."
    )
