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
rho_T it uses (such parameters need not satisfy the paper's assumptions). Under each panel,
in words: the engagement radius r, the run of radii with the same outcome it is the midpoint
of, and the closest and farthest distance of C from the target centre (refined on the
boundary, marked in green and brown); a note at the bottom defines them. Nothing is written
over the drawing. Layout: one column per reading (headed with its r_D*), one row per outcome;
axes in the paper's length units.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.ticker import MultipleLocator

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_agent, draw_arena, draw_region
from reach.game import OUTCOMES, Analysis, OutcomeExample, OutcomeExamples

__all__ = ["NAME", "draw"]

NAME = "fig04_outcomes"
VIEW = (27.0, 12.0)  # panel window (width, height), length units


def _numbers(ex: OutcomeExample) -> str:
    """The panel's numbers in words: the engagement radius, its run, C's reach (length)."""
    lo, hi = ex.interval
    return (f"defender at $r$ = {_fmt(ex.r)}; {ex.outcome} for $r$ in "
            f"[{_fmt(lo)}, {_fmt(hi)}]\n"
            f"$\\mathcal{{C}}$ spans $|\\mathbf{{x}}|$ = {_fmt(ex.clearance)} "
            f"to {_fmt(ex.farthest.distance)}")


def _fmt(v: float) -> str:
    """A length as the panels print it (two decimals)."""
    return f"{v:.2f}"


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
    ax.plot(*ex.closest.point, "o", ms=2.6, color=S.TARGET_EDGE, mec="k", mew=0.3, zorder=8)
    ax.plot(*ex.farthest.point, "o", ms=2.6, color=S.TSR_EDGE, mec="k", mew=0.3, zorder=8)
    # the numbers go under the axes (never over C or the target), in words
    ax.set_xlabel(_numbers(ex), fontsize=S.NOTE_SIZE, linespacing=1.25)
    title = ex.outcome
    if p.rho_T != row.params.rho_T:
        title += f" ($\\rho_T={p.rho_T:g}$)"
    ax.set_title(title)
    ax.xaxis.set_major_locator(MultipleLocator(5))
    ax.yaxis.set_major_locator(MultipleLocator(5))
    ax.set_ylabel("$y$")


NOTE = ("Every panel: the head-on local frame (target centre at the origin, the engagement "
        "on the $+x$ axis); $x$, $y$ in the paper's length units.\n"
        "$r$: the defender's distance from the target centre when the intruder detects it "
        "head-on (the intruder is then at $r+\\rho_A$).\n"
        "The interval: the longest run of radii with the panel's outcome on a grid over "
        "$[0,\\, r_T+\\rho_T-\\rho_A]$; $r$ is its midpoint.")


def draw(rows: Sequence[OutcomeExamples], analysis: Analysis) -> Figure:
    """Fig. 4: one column per reading (``rows``), headed with ``analysis``'s r_D*."""
    fig = new_figure(figsize=(S.DOUBLE, 1.72 * len(OUTCOMES) + 1.0))
    subs = fig.subfigures(1, len(rows), squeeze=False)[0]
    for sub, row in zip(subs, rows, strict=True):
        rd = analysis[row.reading].r_D
        sub.suptitle(f"{S.READING_LABEL[row.reading]}: $r_D^*$ = "
                     + ("undefined" if rd is None else _fmt(rd)),
                     fontsize=S.rc_size("axes.titlesize"))
        axes = sub.subplots(len(OUTCOMES), 1)
        for ax, outcome in zip(axes, OUTCOMES, strict=True):
            if outcome not in row.examples:
                ax.text(0.5, 0.5, f"{outcome}:\nno configuration found", ha="center",
                        va="center", transform=ax.transAxes)
                ax.set_xticks([])
                ax.set_yticks([])
                continue
            _panel(ax, row, row.examples[outcome])
    handles = [
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=3.5,
               label="defender (heading out)"),
        Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=3.5,
               label="intruder (heading in)"),
        Patch(facecolor=S.C_FILL, edgecolor=S.C_EDGE, label="$\\mathcal{C}(\\xi_A,\\xi_D)$"),
        Patch(facecolor=S.TARGET_FILL, edgecolor=S.TARGET_EDGE, label="target"),
        Line2D([], [], color=S.TSR_EDGE, label="TSR boundary"),
        Line2D([], [], marker="x", color="k", ls="none", ms=4,
               label="straight meeting point"),
        (Line2D([], [], marker="o", color=S.TARGET_EDGE, ls="none", ms=2.6, mec="k", mew=0.3),
         Line2D([], [], marker="o", color=S.TSR_EDGE, ls="none", ms=2.6, mec="k", mew=0.3)),
    ]
    labels = [h.get_label() for h in handles[:-1]] + [
        "closest / farthest point of $\\mathcal{C}$ from the target centre"]
    fig.legend(handles, labels, loc="outside upper center", ncol=4,
               handler_map={tuple: HandlerTuple(ndivide=None, pad=0.4)})
    fig.supxlabel(NOTE, fontsize=S.NOTE_SIZE, linespacing=1.3)
    return fig
