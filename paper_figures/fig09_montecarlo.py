"""Fig. 9: Monte Carlo, capture percentage vs number of arrivals, one panel per reading.

The paper's experiment: 100 trials of 200 uniformly random arrivals each, every game played by
the trajectory simulator (mode ``trajectory``, seed 0; run in
:mod:`experiments.studies.figure_inputs`). Grey: each trial's cumulative capture percentage;
magenta: their empirical mean with its band of 2 standard errors; cyan: the chain's expected
percentage(n) (start-of-game indexing, :mod:`reach.game.markov`); dashed: percentage(inf)
(:mod:`paper_figures.montecarlo_plot`). One legend below the panels.

Under the pointwise reading the paper's parameters give p1* = 0: the defender at the centre
can reach no engagement pose in time, so no intruder is ever captured and every curve is 0.
Its panel is narrower and says so, with the number of trials run: all of those trials are
alike, so :mod:`experiments.studies.figure_inputs` runs at most 10 of them, and the figure's title
gives both sizes. A reduced run (``figures --quick``) is titled "quick preview" with the
paper's sizes beside. Games in which the simulator recorded a violation of its own checks
are counted in the panel.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.montecarlo_plot import draw_montecarlo
from reach.game import Analysis

__all__ = ["NAME", "SIZE", "caption", "draw"]

NAME = "fig09_montecarlo"
SIZE = "page"  #: natural size (:data:`paper_figures.style.SIZES`)
NARROW = 0.55  # width of a panel in which nothing is captured, against a full one


def _degenerate(mc) -> bool:
    return mc is not None and mc.p1 == 0


def _title(results: Mapping[str, Any], planned, paper) -> tuple[str, str]:
    """The figure's title and its colour."""
    seed = next((mc.seed for mc in results.values() if mc is not None), None)
    size = f"{planned[0]} trials of {planned[1]} arrivals"
    run = "" if seed is None else f", seed {seed}"
    fewer = [f"{name}: {mc.trials} trials, all alike" for name, mc in results.items()
             if mc is not None and mc.trials < planned[0]]
    extra = f" ({'; '.join(fewer)})" if fewer else ""
    if paper is not None and tuple(planned) != tuple(paper):
        return (f"quick preview: {size}{run}{extra}\nthe paper's figure: {paper[0]} trials of "
                f"{paper[1]} arrivals (run without --quick)", S.PREVIEW)
    return f"{size}{run}{extra}", "k"


@S.styled(SIZE)
def draw(results: Mapping[str, Any], analysis: Analysis, *,
         planned: tuple[int, int] | None = None,
         paper: tuple[int, int] | None = None, size: S.FigureSize) -> Figure:
    """Fig. 9 from one Monte Carlo result per reading.

    Parameters
    ----------
    results : Mapping of str to MonteCarloResult or None
        By reading, in panel order (:class:`experiments.simulation.montecarlo.
        MonteCarloResult`); None where the reading's chain is undefined.
    analysis : Analysis
        Its notes explain an undefined chain.
    planned : (int, int), optional
        (trials, arrivals) the run asked for per reading; a panel that ran fewer trials
        (p1* = 0: every trial alike) says why. Given with ``paper``, the figure's title says
        which sizes were run.
    paper : (int, int), optional
        (trials, arrivals) of the paper's figure; when ``planned`` differs, the title marks
        the figure as a reduced preview.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    n = len(results)
    ratios = [NARROW if _degenerate(mc) else 1.0 for mc in results.values()]
    if size.narrow:
        fig = new_figure(figsize=size.figsize(2.3 * n + 1.0))
        axes = fig.subplots(n, 1, squeeze=False, height_ratios=ratios)[:, 0]
    else:
        fig = new_figure(figsize=size.figsize(3.0))
        axes = fig.subplots(1, n, squeeze=False, width_ratios=ratios, sharey=True)[0]
    handles = None
    for ax, (name, mc) in zip(axes, results.items(), strict=True):
        if mc is None:
            ax.text(0.5, 0.5, f"{name}: chain undefined\n" + "\n".join(analysis[name].notes),
                    transform=ax.transAxes, ha="center", va="center", fontsize=S.fs("small"))
            continue
        drawn = draw_montecarlo(ax, mc, legend=False)
        if not _degenerate(mc) or handles is None:
            handles = drawn
        if _degenerate(mc):
            ax.set_title(f"{S.READING_LABEL.get(mc.reading, mc.reading)}\n"
                         "$p_1^*=0$: nothing is captured")
            lines = ["the defender never engages from the centre,",
                     f"so none of the {mc.captures.size} intruders",
                     f"({mc.trials} trials $\\times$ {mc.arrivals}) is captured:",
                     "every curve is 0"]
            if planned is not None and mc.trials < planned[0]:
                lines.append(f"(the trials are all alike: {mc.trials} run, not {planned[0]})")
            ax.text(0.5, 0.5, "\n".join(lines), transform=ax.transAxes, ha="center",
                    va="center", fontsize=S.fs("small"), linespacing=1.3,
                    bbox=dict(boxstyle="square,pad=0.3", fc="white", ec="0.6", lw=0.4))
    if not size.narrow:
        for ax in axes[1:]:
            ax.set_ylabel("")
    if handles is not None:
        fig.legend(handles=handles, loc="outside lower center",
                   ncol=size.columns(3 if size.narrow else 5))
    if planned is not None:
        title, colour = _title(results, planned, paper)
        fig.suptitle(title, color=colour)
    return fig


def caption(results: Mapping[str, Any], analysis: Analysis, *,
            planned: tuple[int, int] | None = None,
            paper: tuple[int, int] | None = None) -> str:
    """The caption of :func:`draw` for ``results`` (plain text)."""
    parts = []
    for name, mc in results.items():
        if mc is None:
            parts.append(f"{name}: the chain is undefined")
            continue
        parts.append(
            f"{name} reading: {mc.trials} trials of {mc.arrivals} arrivals (seed {mc.seed}, "
            f"{mc.mode} mode), p1* = {mc.p1:.3f}, p2* = {mc.p2:.3f}, mean capture percentage "
            f"after {mc.arrivals} arrivals {mc.empirical_mean[-1]:.2f} % against the chain's "
            f"{mc.theory[-1]:.2f} % and percentage(inf) = {mc.percentage_inf:.2f} %"
            + (f", {mc.violations} game(s) flagged by the simulator" if mc.violations else ""))
    reduced = ""
    if planned is not None and paper is not None and tuple(planned) != tuple(paper):
        reduced = (f" This is a reduced preview: {planned[0]} trials of {planned[1]} "
                   f"arrivals, not the paper's {paper[0]} of {paper[1]}.")
    return (
        "Capture percentage against the number of arrivals n, one panel per reading of "
        "r_D* (the paper's parameters, uniformly random arrival angles, every game played "
        "by the trajectory simulator). Grey: each trial's cumulative capture percentage; "
        "magenta: their empirical mean with the band of 2 standard errors; cyan: the "
        "chain's expected percentage(n); dashed: percentage(inf). " + "; ".join(parts) + "."
        + reduced + "\n"
        "Differs from the paper's Fig. 9: the paper shows one panel (the head-on reading's "
        "numbers) without the standard-error band or percentage(inf); under the pointwise "
        "reading nothing is ever captured."
    )
