"""Fig. 4: the four outcomes of a head-on engagement, one row per reading of r_D*.

Each panel shows, in the head-on local frame (target centre at the origin, the engagement on
the +x axis), the defender (blue) at radius r heading out, the intruder (red) at r + rho_A
heading in, the intruder's dominance region C (black line, grey fill), the target (green) and
the TSR boundary circle r_T + rho_T (brown). The cross marks the straight head-on meeting
point, where the two agents meet running straight at each other.

The configurations are chosen by computation, not by hand: :func:`reach.game.outcomes.
outcome_examples` classifies every radius of a fine grid over [0, r_max] (breach possible,
escape possible, under each reading) and takes the midpoint of the longest run of each
outcome, reducing the TSR width rho_T when no radius produces one; the panel then says which
rho_T it uses (such parameters need not satisfy the paper's assumptions). Each panel prints
the run, and the closest and farthest distance of C from the target centre (refined on the
boundary), marked in green and brown.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_agent, draw_arena, draw_region
from reach.game import OUTCOMES, Analysis, OutcomeExample, OutcomeExamples

__all__ = ["NAME", "draw"]

NAME = "fig04_outcomes"
VIEW = (27.0, 13.0)  # panel window (width, height), length units


def _panel(ax, row: OutcomeExamples, ex: OutcomeExample) -> None:
    p, r, b0 = ex.params, ex.r, row.base
    draw_arena(ax, p, labels=False, lw=1.1)
    v = b0.vertices()
    xc = r + 0.5 * (v[:, 0].min() + v[:, 0].max())
    W, H = VIEW
    ax.set_xlim(xc - W / 2, xc + W / 2)
    ax.set_ylim(-H / 2, H / 2)
    ax.set_aspect("equal")
    draw_region(ax, [lp.vertices + (r, 0.0) for lp in b0.loops], label=None, lw=0.7)
    draw_agent(ax, (r, 0), 0.0, S.DEFENDER, arrow=2.0, size=3.2, zorder=7)
    draw_agent(ax, (r + p.rho_A, 0), math.pi, S.INTRUDER, arrow=0.0, size=3.2, zorder=7)
    if row.meeting_offset is not None:
        ax.plot(r + row.meeting_offset, 0, "x", color="k", ms=4, mew=0.9, zorder=8)
    ax.plot(*ex.closest.point, "o", ms=2.2, color=S.TARGET_EDGE, zorder=8)
    ax.plot(*ex.farthest.point, "o", ms=2.2, color=S.TSR_EDGE, zorder=8)
    lo, hi = ex.interval
    txt = (f"$r={r:.2f}\\in[{lo:.2f}, {hi:.2f}]$\n"
           f"min$|\\mathbf{{x}}|$={ex.clearance:.2f}, "
           f"max$|\\mathbf{{x}}|$={ex.farthest.distance:.2f}")
    ax.text(0.015, 0.025, txt, transform=ax.transAxes, fontsize=5.0, va="bottom", ha="left",
            bbox=dict(boxstyle="square,pad=0.15", fc="white", ec="none", alpha=0.85), zorder=10)
    title = ex.outcome
    if p.rho_T != row.params.rho_T:
        title += f" ($\\rho_T={p.rho_T:g}$)"
    ax.set_title(title, fontsize=7, pad=2)
    ax.set_xticks([])
    ax.set_yticks([])


def draw(rows: Sequence[OutcomeExamples], analysis: Analysis) -> Figure:
    """Fig. 4: one row per reading (``rows``), labelled with ``analysis``'s r_D*."""
    fig = new_figure(figsize=(S.DOUBLE, 1.02 * len(rows) + 0.45))
    axes = fig.subplots(len(rows), len(OUTCOMES), squeeze=False)
    for axrow, row in zip(axes, rows, strict=True):
        for ax, outcome in zip(axrow, OUTCOMES, strict=True):
            if outcome not in row.examples:
                ax.text(0.5, 0.5, f"{outcome}:\nno configuration found", ha="center",
                        va="center", transform=ax.transAxes, fontsize=6)
                ax.set_xticks([])
                ax.set_yticks([])
                continue
            _panel(ax, row, row.examples[outcome])
        rd = analysis[row.reading].r_D
        axrow[0].set_ylabel(f"{row.reading}\n$r_D^*$ = "
                            + ("undefined" if rd is None else f"{rd:.2f}"), fontsize=7)
    handles = [
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=3.5, label="defender"),
        Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=3.5, label="intruder"),
        Patch(facecolor=S.C_FILL, edgecolor=S.C_EDGE, label="$\\mathcal{C}(\\xi_A,\\xi_D)$"),
        Patch(facecolor=S.TARGET_FILL, edgecolor=S.TARGET_EDGE, label="target"),
        Line2D([], [], color=S.TSR_EDGE, label="TSR boundary"),
        Line2D([], [], marker="x", color="k", ls="none", ms=4,
               label="straight meeting point"),
        (Line2D([], [], marker="o", color=S.TARGET_EDGE, ls="none", ms=2.5),
         Line2D([], [], marker="o", color=S.TSR_EDGE, ls="none", ms=2.5)),
    ]
    labels = [h.get_label() for h in handles[:-1]] + [
        "closest / farthest point of $\\mathcal{C}$ from the target centre"]
    fig.legend(handles, labels, loc="outside lower center", ncol=7, fontsize=5.8,
               handlelength=1.3, columnspacing=1.0,
               handler_map={tuple: HandlerTuple(ndivide=None, pad=0.4)})
    return fig
