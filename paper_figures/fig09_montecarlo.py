"""Fig. 9: Monte Carlo, capture percentage vs number of arrivals, one panel per reading.

The paper's experiment: 100 trials of 200 uniformly random arrivals each, every game played by
the trajectory simulator (mode ``trajectory``, seed 0; run in
:mod:`experiments.studies.figures`). Grey: each trial's cumulative capture percentage;
magenta: their empirical mean; cyan: the chain's expected percentage(n) (start-of-game
indexing, :mod:`reach.game.markov`); dashed: percentage(inf).

Under the pointwise reading the paper's parameters give p1* = 0: the defender at the centre
can reach no engagement pose in time, so no intruder is ever captured and every curve is 0
(the panel says so; the legend gives the number of trials run). Games in which the simulator
recorded a violation of its own checks are counted in the panel.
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


def draw(results: Mapping[str, Any], analysis: Analysis) -> Figure:
    """Fig. 9 from one Monte Carlo result per reading.

    Parameters
    ----------
    results : Mapping of str to MonteCarloResult or None
        By reading, in panel order (:class:`experiments.simulation.montecarlo.
        MonteCarloResult`); None where the reading's chain is undefined.
    analysis : Analysis
        Its notes explain an undefined chain.
    """
    fig = new_figure(figsize=(S.DOUBLE, 2.6))
    axes = fig.subplots(1, len(results), squeeze=False, sharey=True)
    for ax, (name, mc) in zip(axes[0], results.items(), strict=True):
        if mc is None:
            ax.text(0.5, 0.5, f"{name}: chain undefined\n" + "\n".join(analysis[name].notes),
                    transform=ax.transAxes, ha="center", va="center", fontsize=6)
            continue
        draw_montecarlo(ax, mc)
        if mc.p1 == 0:
            ax.text(0.5, 0.5, "$p_1^*=0$: the defender never engages from the centre,\n"
                    f"so none of the {mc.captures.size} intruders is captured",
                    transform=ax.transAxes, ha="center", va="center", fontsize=6.5,
                    bbox=dict(boxstyle="square,pad=0.2", fc="white", ec="0.6", lw=0.4))
    for ax in axes[0][1:]:
        ax.set_ylabel("")
    return fig
