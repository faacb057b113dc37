"""The capture-radius study's curves (issue 21): r_D*, p1*, p2*, percentage(inf) of the
paper's readings and the best certified breach margin against eps.

Reads the study's JSON data (:func:`experiments.studies.capture_study.capture_study_to_json`);
recomputes nothing; the caller saves the figure. One panel per quantity, so that the
readings' curves of one quantity never hide each other behind another quantity's (p1* and
p2* are both 0 under the pointwise reading); one legend for the readings below the panels,
where it covers no curve; the margin panel has its own, with the zero line named.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure
from reach.game.readings import PAPER_READINGS as READINGS

__all__ = ["capture_figure"]

MARKERS = ("o", "s")  # by reading, in the order of READINGS
EPS = "capture radius $\\varepsilon$ (length)"


def _col(rows, key):
    return np.array([np.nan if r.get(key) is None else float(r[key]) for r in rows])


@S.styled("page")
def capture_figure(data: dict, *, size: S.FigureSize) -> Figure:
    """Five panels against the capture radius eps: r_D*; p1*; p2*; percentage(inf); the
    best certified breach margin (with the threshold).

    Parameters
    ----------
    data : dict
        The study as JSON data (``rows``, ``r_engage``, ``r_other``, ``threshold``).
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default ``page``).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    rows = data["rows"]
    eps = _col(rows, "eps")
    fig = new_figure(figsize=size.figsize(0.62 * size.width))
    axes = fig.subplots(2, 3, sharex=True)
    a_rd, a_p1, a_p2 = axes[0]
    a_pct, a_margin, spare = axes[1]
    spare.axis("off")
    panels = ((a_rd, "r_D", "$r_D^*$ (length)"), (a_p1, "p1", "$p_1^*$"),
              (a_p2, "p2", "$p_2^*$"), (a_pct, "percentage_inf", "percentage($\\infty$) (%)"))
    handles = []
    for name, marker, colour in zip(READINGS, MARKERS, (S.DEFENDER, S.INTRUDER), strict=True):
        for ax, key, label in panels:
            h = ax.plot(eps, _col(rows, f"{name}.{key}"), "-" + marker, ms=3, color=colour,
                        mfc="white" if marker == "s" else colour, label=f"{name} reading")[0]
            ax.set_ylabel(label)
        handles.append(h)
    for ax in (a_p1, a_p2):
        ax.set_ylim(-0.05, 1.05)
    a_margin.plot(eps, _col(rows, "margin"), "-o", ms=3, color="k",
                  label=f"at $r$ = {data['r_engage']:.4g}")
    if data.get("r_other") is not None:
        a_margin.plot(eps, _col(rows, "margin_other"), "-^", ms=3, color="0.5",
                      label=f"at $r$ = {data['r_other']:.4g}")
    a_margin.axhline(0.0, color=S.PREVIEW, lw=0.8, label="zero margin")
    if data.get("threshold") is not None:
        a_margin.axvline(data["threshold"], color=S.PREVIEW, ls="--", lw=0.8,
                         label=f"threshold $\\varepsilon$ = {data['threshold']:.3f}")
    a_margin.set_ylabel("best certified breach\nmargin (time)")
    for ax in (*axes[0], a_pct, a_margin):
        ax.grid(alpha=0.3)
    for ax in (a_pct, a_margin):
        ax.set_xlabel(EPS)
    a_p2.xaxis.set_tick_params(labelbottom=True)
    a_p2.set_xlabel(EPS)
    # both legends in the spare panel, where they cover no curve
    first = spare.legend(handles=handles, loc="upper left", title="$r_D^*$, $p_1^*$, $p_2^*$, "
                         "percentage($\\infty$):", title_fontsize=S.fs("small"))
    spare.add_artist(first)
    spare.legend(*a_margin.get_legend_handles_labels(), loc="lower left",
                 title="breach margin:", title_fontsize=S.fs("small"))
    fig.suptitle("The paper's game under a capture radius $\\varepsilon$")
    return fig
