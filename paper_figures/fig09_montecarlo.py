"""Fig. 9: Monte Carlo, capture percentage vs number of arrivals, one panel per reading.

The paper's experiment: 100 trials of 200 uniformly random arrivals each, every game played by
the trajectory simulator (mode ``trajectory``, seed 0; run in
:mod:`experiments.studies.figures`). Grey: each trial's cumulative capture percentage;
magenta: their empirical mean; cyan: the chain's expected percentage(n) (start-of-game
indexing, :mod:`reach.game.markov`); dashed: percentage(inf).

Under the pointwise reading the paper's parameters give p1* = 0: the defender at the centre
can reach no engagement pose in time, so no intruder is ever captured and every curve is 0
(the panel says so; the legend gives the number of trials run). All of those trials are alike,
so :mod:`experiments.studies.figures` runs at most 10 of them (the other panel's legend gives
the planned number, 12 in the quick preview, 100 in full) and the panel says why. The
figure's title gives the sizes run; a reduced run (``figures --quick``) is titled "quick
preview" with the paper's sizes beside. Games in which the simulator recorded a violation of
its own checks are counted in the panel.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_montecarlo
from reach.game import Analysis

__all__ = ["NAME", "draw"]

NAME = "fig09_montecarlo"


def draw(results: Mapping[str, Any], analysis: Analysis, *,
         planned: tuple[int, int] | None = None,
         paper: tuple[int, int] | None = None) -> Figure:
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
    """
    fig = new_figure(figsize=(S.DOUBLE, 2.75))
    axes = fig.subplots(1, len(results), squeeze=False, sharey=True)
    for ax, (name, mc) in zip(axes[0], results.items(), strict=True):
        if mc is None:
            ax.text(0.5, 0.5, f"{name}: chain undefined\n" + "\n".join(analysis[name].notes),
                    transform=ax.transAxes, ha="center", va="center", fontsize=6)
            continue
        draw_montecarlo(ax, mc)
        if mc.p1 == 0:
            lines = ["$p_1^*=0$: the defender never engages from the centre,",
                     f"so none of the {mc.captures.size} intruders "
                     f"({mc.trials} trials $\\times$ {mc.arrivals}) is captured"]
            if planned is not None and mc.trials < planned[0]:
                lines.append(f"(every trial is the same, so {mc.trials} trials are run, "
                             f"not {planned[0]})")
            ax.text(0.5, 0.5, "\n".join(lines), transform=ax.transAxes, ha="center",
                    va="center", fontsize=6.5,
                    bbox=dict(boxstyle="square,pad=0.2", fc="white", ec="0.6", lw=0.4))
    for ax in axes[0][1:]:
        ax.set_ylabel("")
    if planned is not None:
        seed = next((mc.seed for mc in results.values() if mc is not None), None)
        size = f"{planned[0]} trials of {planned[1]} arrivals"
        run = "" if seed is None else f", seed {seed}"
        if paper is not None and tuple(planned) != tuple(paper):
            fig.suptitle(f"quick preview: {size}{run} (the paper's figure: {paper[0]} "
                         f"trials of {paper[1]}; run without --quick)", fontsize=7,
                         color=S.PREVIEW)
        else:
            fig.suptitle(f"{size}{run}", fontsize=7)
    return fig
