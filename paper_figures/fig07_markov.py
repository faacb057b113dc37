"""Fig. 7: the two-state Markov chain of the defender's state between games.

S1: the defender at the target centre; S2: on the capture circle. The labels follow the
paper's text and the transition matrix of its Remark (and :class:`reach.game.markov.TwoStateChain`):
from S1 the intruder is captured with probability p1*, which moves the defender to S2
(S1 -> S2: p1*; S1 self-loop: 1 - p1*); from S2 a capture keeps it there (self-loop p2*) and a
breach resets it (S2 -> S1: 1 - p2*).

The paper's own figure swaps the two labels on S1 (self-loop p1*, S1 -> S2 1 - p1*), which
contradicts its text and matrix; this figure uses the text's labels and says so under the
diagram (and in its caption). Below the diagram, the values of p1*, p2* and percentage(inf)
(the share of intruders captured as the number of arrivals n grows) under each reading of
r_D* (:func:`reach.game.analysis.analyze`).
"""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from reach.game import Analysis

__all__ = ["NAME", "SIZE", "SWAP_NOTE", "caption", "draw", "draw_chain"]

NAME = "fig07_markov"
SIZE = "column"  #: natural size (:data:`paper_figures.style.SIZES`)
#: What the figure says about the paper's drawing (its labels at S1 are swapped).
SWAP_NOTE = ("Labels as in the paper's text and transition matrix; the paper's drawing\n"
             "swaps the two at $S_1$ (self-loop $p_1^*$, $S_1\\to S_2$ $1-p_1^*$).")
R_NODE = 0.42


def _arrow(ax, a, b, rad, label, label_xy, **kw):
    ax.add_patch(FancyArrowPatch(a, b, connectionstyle=f"arc3,rad={rad}", arrowstyle="-|>",
                                 mutation_scale=9, lw=0.9, color="k", shrinkA=0, shrinkB=0,
                                 **kw))
    ax.text(*label_xy, label, ha="center", va="center", fontsize=S.fs("text"))


def draw_chain(ax) -> None:
    """The chain's diagram, labelled as in the paper's text and matrix.

    Each transition's probability stands beside its arrow (outside the arc, clear of it);
    each state's meaning is under its node, clear of the arcs between the nodes.
    """
    x1, x2, y = 0.0, 3.4, 0.0
    for x, name in ((x1, "$S_1$"), (x2, "$S_2$")):
        ax.add_patch(Circle((x, y), R_NODE, fc="white", ec="k", lw=1.1, zorder=3))
        ax.text(x, y, name, ha="center", va="center", fontsize=S.fs("big"), zorder=4)
    ax.text(x1 - 0.55, y - R_NODE - 0.12, "defender at the\ntarget centre", ha="center",
            va="top", fontsize=S.fs("note"), color="0.3")
    ax.text(x2 + 0.55, y - R_NODE - 0.12, "defender on the\ncapture circle", ha="center",
            va="top", fontsize=S.fs("note"), color="0.3")
    d = 0.30  # vertical offset of the two arcs' ends on the nodes
    xm = (x1 + x2) / 2
    _arrow(ax, (x1 + 0.3, y + d), (x2 - 0.3, y + d), -0.3, "$p_1^*$", (xm, 0.98))
    _arrow(ax, (x2 - 0.3, y - d), (x1 + 0.3, y - d), -0.3, "$1-p_2^*$", (xm, -0.98))
    # self-loops on the outer sides, their labels beyond them
    _arrow(ax, (x1 - 0.3, y + d), (x1 - 0.3, y - d), 1.9, "$1-p_1^*$", (x1 - 1.45, y))
    _arrow(ax, (x2 + 0.3, y - d), (x2 + 0.3, y + d), 1.9, "$p_2^*$", (x2 + 1.25, y))
    ax.set_xlim(-2.1, 5.3)
    ax.set_ylim(-1.35, 1.25)
    ax.set_aspect("equal")
    ax.axis("off")


def _value(v: float | None) -> str:
    return "undefined" if v is None else f"{v:.3f}"


@S.styled(SIZE)
def draw(analysis: Analysis, *, size: S.FigureSize) -> Figure:
    """Fig. 7: the chain's diagram and the values of each reading of ``analysis``.

    Parameters
    ----------
    analysis : Analysis
        Gives p1*, p2* and percentage(inf) under each reading.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    fig = new_figure(figsize=size.figsize(0.7 * size.width))
    gs = fig.add_gridspec(3, 1, height_ratios=[3.2, 0.45, 1.0])
    draw_chain(fig.add_subplot(gs[0]))
    note = fig.add_subplot(gs[1])
    note.axis("off")
    note.text(0.5, 0.5, SWAP_NOTE, ha="center", va="center", fontsize=S.fs("small"),
              color="0.3", transform=note.transAxes)
    ax = fig.add_subplot(gs[2])
    ax.axis("off")
    rows = []
    for name, res in analysis.readings.items():
        pinf = res.percentage_inf
        rows.append([name, _value(res.p1), _value(res.p2),
                     "undefined" if pinf is None else f"{pinf:.2f} %"])
    tab = ax.table(cellText=rows, colLabels=["reading", "$p_1^*$", "$p_2^*$",
                                              "captured, $n\\to\\infty$"],
                   loc="center", cellLoc="center", edges="horizontal",
                   colWidths=[0.22, 0.17, 0.17, 0.44])
    tab.auto_set_font_size(False)
    tab.set_fontsize(S.fs("note"))
    for cell in tab.get_celld().values():
        cell.set_linewidth(0.5)
    return fit_height(fig)


def caption(analysis: Analysis) -> str:
    """The caption of :func:`draw` for ``analysis`` (plain text)."""
    vals = "; ".join(
        f"{name}: p1* = {_value(res.p1)}, p2* = {_value(res.p2)}, percentage(inf) = "
        + ("undefined" if res.percentage_inf is None else f"{res.percentage_inf:.2f} %")
        for name, res in analysis.readings.items())
    return (
        "The two-state Markov chain of the defender's state between games: S1, the "
        "defender at the target centre; S2, on the capture circle. From S1 an intruder is "
        "captured with probability p1* (the defender moves to S2), from S2 with p2* (it "
        "stays); a breach sends it back to S1. Below: each reading's values (the paper's "
        f"parameters): {vals}.\n"
        "Differs from the paper's Fig. 7: the paper's drawing labels the S1 self-loop p1* "
        "and S1 -> S2 1 - p1*, which contradicts its own text and transition matrix; this "
        "figure uses the labels of the text and the matrix."
    )
