"""Fig. 4: the four outcomes of a head-on engagement under each reading of r_D*.

Each panel shows, in the head-on local frame (target centre at the origin, the engagement on
the +x axis), the defender (blue) at radius r heading out, the intruder (red) at r + rho_A
heading in, the intruder's dominance region C (black line, grey fill), the target (green) and
the TSR boundary circle r_T + rho_T (brown). The cross marks the straight head-on meeting
point, where the two agents meet running straight at each other.

The configurations are chosen by computation, not by hand: :func:`reach.game.outcomes.
outcome_examples` classifies every radius of a fine grid over [0, r_max] (breach possible,
escape possible, under each reading) and takes the midpoint of the longest run of each
outcome, reducing the TSR width rho_T when no radius produces one; the panel then says which
rho_T it uses and why (such parameters need not satisfy the paper's assumptions). Under each
panel: the engagement radius r, the run of radii with the same outcome it is the midpoint of,
and the closest and farthest distance of C from the target centre (marked in green and
brown). Nothing is written over the drawing.

Layout: one row per outcome, one column per reading (headed with its r_D*). Where both
readings give the same example (an escape does not depend on r_D*: the escape-only radii lie
beyond both readings' r_D*), the row holds one panel, between the columns, and its title
says so. At column width the panels go one under another.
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
from paper_figures.canvas import fit_height, new_figure
from paper_figures.plots import draw_agent, draw_arena, draw_region
from reach.game import OUTCOMES, Analysis, OutcomeExample, OutcomeExamples

__all__ = ["NAME", "SIZE", "caption", "draw", "shared_outcomes"]

NAME = "fig04_outcomes"
SIZE = "page"  #: natural size (:data:`paper_figures.style.SIZES`)
VIEW = (27.0, 12.0)  # panel window (width, height), length units


def _fmt(v: float) -> str:
    """A length as the panels print it (two decimals)."""
    return f"{v:.2f}"


def _numbers(row: OutcomeExamples, ex: OutcomeExample) -> str:
    """The panel's numbers in words: the engagement radius, its run, C's reach (length)."""
    lo, hi = ex.interval
    lines = [f"defender at $r$ = {_fmt(ex.r)}; {ex.outcome} for $r$ in "
             f"[{_fmt(lo)}, {_fmt(hi)}]",
             f"$\\mathcal{{C}}$ spans $|\\mathbf{{x}}|$ = {_fmt(ex.clearance)} "
             f"to {_fmt(ex.farthest.distance)}"]
    if ex.params.rho_T != row.params.rho_T:
        lines.append(f"$\\rho_T$ = {ex.params.rho_T:g}, not {row.params.rho_T:g}: at "
                     f"$\\rho_T$ = {row.params.rho_T:g} no $r$ gives this outcome")
    return "\n".join(lines)


def _same(a: OutcomeExample, b: OutcomeExample) -> bool:
    return (a.r == b.r and a.interval == b.interval and a.params == b.params)


def shared_outcomes(rows: Sequence[OutcomeExamples]) -> set[str]:
    """The outcomes whose example is the same under every reading of ``rows`` (drawn once).

    Parameters
    ----------
    rows : sequence of OutcomeExamples
        One per reading.

    Returns
    -------
    set of str
        Outcomes of :data:`reach.game.OUTCOMES`.
    """
    out = set()
    for outcome in OUTCOMES:
        exs = [r.examples.get(outcome) for r in rows]
        if len(exs) > 1 and all(e is not None for e in exs) and all(
                _same(exs[0], e) for e in exs[1:]):
            out.add(outcome)
    return out


def _panel(ax, row: OutcomeExamples, ex: OutcomeExample, title: str) -> None:
    p, r, b0 = ex.params, ex.r, row.base
    draw_arena(ax, p, labels=False, lw=1.1)
    v = b0.vertices()
    xc = r + 0.5 * (v[:, 0].min() + v[:, 0].max())
    W, H = VIEW
    ax.set_xlim(xc - W / 2, xc + W / 2)
    ax.set_ylim(-H / 2, H / 2)
    ax.set_aspect("equal")
    draw_region(ax, [lp.vertices + (r, 0.0) for lp in b0.loops], label=None, lw=0.7)
    draw_agent(ax, (r, 0), 0.0, S.DEFENDER, arrow=1.1, size=3.4, zorder=7, head=8, lw=1.1)
    draw_agent(ax, (r + p.rho_A, 0), math.pi, S.INTRUDER, arrow=1.1, size=3.4, zorder=7,
               head=8, lw=1.1)
    if row.meeting_offset is not None:
        ax.plot(r + row.meeting_offset, 0, "x", color="k", ms=3.5, mew=0.8, zorder=8)
    ax.plot(*ex.closest.point, "o", ms=2.8, color=S.TARGET_EDGE, mec="k", mew=0.3, zorder=8)
    ax.plot(*ex.farthest.point, "o", ms=2.8, color=S.TSR_EDGE, mec="k", mew=0.3, zorder=8)
    ax.set_title(title)
    ax.set_xlabel("$x$", labelpad=1)
    ax.set_ylabel("$y$", labelpad=1)
    # the numbers go under the x label (never over C or the target), in words
    ax.annotate(_numbers(row, ex), xy=(0.5, 0.0), xycoords=ax.xaxis.label, xytext=(0, -2),
                textcoords="offset points", ha="center", va="top", fontsize=S.fs("note"),
                linespacing=1.2, annotation_clip=False)
    ax.xaxis.set_major_locator(MultipleLocator(5))
    ax.yaxis.set_major_locator(MultipleLocator(5))
    ax.tick_params(labelsize=S.fs("small"), pad=1.5)


def _missing(ax, outcome: str) -> None:
    ax.text(0.5, 0.5, f"{outcome}:\nno configuration found", ha="center", va="center",
            transform=ax.transAxes)
    ax.set_xticks([])
    ax.set_yticks([])


def _header(row: OutcomeExamples, analysis: Analysis) -> str:
    rd = analysis[row.reading].r_D
    return (f"{S.READING_LABEL[row.reading]}: $r_D^*$ = "
            + ("undefined" if rd is None else _fmt(rd)))


@S.styled(SIZE)
def draw(rows: Sequence[OutcomeExamples], analysis: Analysis, *,
         size: S.FigureSize) -> Figure:
    """Fig. 4: one column per reading (``rows``), headed with ``analysis``'s r_D*.

    Parameters
    ----------
    rows : sequence of OutcomeExamples
        One per reading, in column order.
    analysis : Analysis
        Gives each reading's r_D* for the column headers.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    shared = shared_outcomes(rows)
    n = len(rows)
    stacked = size.narrow or n == 1
    cells = []  # (outcome, row or None when shared, reading index)
    for outcome in OUTCOMES:
        if outcome in shared:
            cells.append((outcome, None))
        else:
            cells += [(outcome, i) for i in range(n)]
    if stacked:
        fig = new_figure(figsize=size.figsize(2.1 * len(cells)))
        gs = fig.add_gridspec(len(cells), 1)
        places = [gs[k, 0] for k in range(len(cells))]
    else:
        fig = new_figure(figsize=size.figsize(2.05 * len(OUTCOMES) + 0.6))
        gs = fig.add_gridspec(len(OUTCOMES), 2 * n)
        places = []
        for outcome, i in cells:
            k = OUTCOMES.index(outcome)
            places.append(gs[k, n - 1:n + 1] if i is None else gs[k, 2 * i:2 * i + 2])
    names = " and ".join(S.READING_SHORT.get(r.reading, r.reading) for r in rows)
    for (outcome, i), place in zip(cells, places, strict=True):
        ax = fig.add_subplot(place)
        row = rows[0 if i is None else i]
        if outcome not in row.examples:
            _missing(ax, outcome)
            continue
        title = outcome
        if i is None:
            title += f": the same under the {names} readings"
        elif stacked:
            title += f" ({S.READING_SHORT.get(row.reading, row.reading)} reading)"
        elif outcome == OUTCOMES[0]:  # the column's header over its first panel
            title = f"{_header(row, analysis)}\n\n{title}"
        _panel(ax, row, row.examples[outcome], title)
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
    foot = ("head-on local frame, lengths in the paper's units; $r$: the defender's "
            "distance from the target centre when the intruder detects it")
    if stacked:
        head = "; ".join(_header(r, analysis) for r in rows)
        fig.suptitle(head, fontsize=S.rc_size("axes.titlesize"))
    fig.legend(handles, labels, loc="outside lower center", ncol=size.columns(2 if stacked else 4),
               handler_map={tuple: HandlerTuple(ndivide=None, pad=0.4)},
               title=foot, title_fontsize=S.fs("note"))
    return fit_height(fig)


def caption(rows: Sequence[OutcomeExamples], analysis: Analysis) -> str:
    """The caption of :func:`draw` for ``rows`` and ``analysis`` (plain text)."""
    p = rows[0].params
    shared = shared_outcomes(rows)
    parts = []
    for row in rows:
        rd = analysis[row.reading].r_D
        items = []
        for outcome in OUTCOMES:
            ex = row.examples.get(outcome)
            if ex is None:
                items.append(f"{outcome}: none found")
                continue
            txt = f"{outcome} at r = {_fmt(ex.r)} (run [{_fmt(ex.interval[0])}, " \
                  f"{_fmt(ex.interval[1])}])"
            if ex.params.rho_T != p.rho_T:
                txt += f" with rho_T reduced to {ex.params.rho_T:g}"
            items.append(txt)
        parts.append(f"{row.reading} reading (r_D* = "
                     + ("undefined" if rd is None else _fmt(rd)) + "): " + "; ".join(items))
    same = (" The " + ", ".join(sorted(shared)) + " example is the same under every reading "
            "(it does not depend on r_D*) and is drawn once." if shared else "")
    return (
        "The four outcomes of a head-on engagement (head-on local frame: target centre at "
        "the origin, engagement on the +x axis; lengths in the paper's units), the paper's "
        f"parameters (r_T = {p.r_T:g}, rho_T = {p.rho_T:g}, rho_A = {p.rho_A:g}, nu = "
        f"{p.nu:g}, omega_A = {p.omega_A:g}, omega_D = {p.omega_D:g}). Blue: the defender at "
        "radius r heading out; red: the intruder at r + rho_A heading in; grey: the "
        "intruder's dominance region C; cross: the straight head-on meeting point; green "
        "and brown dots: the points of C closest to and farthest from the target centre. "
        "Each r is the midpoint of the longest run of grid radii with the outcome; where no "
        "radius gives an outcome at the paper's rho_T, rho_T is reduced until one does (C "
        "does not depend on rho_T). " + " ".join(parts) + "." + same + "\n"
        "Differs from the paper's Fig. 4: the paper shows one hand-picked engagement per "
        "outcome without saying which reading or radius; here every configuration is "
        "computed, under both readings."
    )
