"""Fig. 8: trajectories of the paper's three-arrival example, one panel per reading of r_D*.

Arrivals phi = 1.1, 0.2, -2 rad (Section "Simulation Results"), the defender starting at the
target centre heading 0, the counter-clockwise capture point (the paper's choice), played by
the trajectory simulator on the analysis of each reading (computed in
:mod:`experiments.studies.figures`). One colour per game (colour-blind safe), the defender's
path solid and the intruder's dashed; time labels t_0 (intruder appears), t_A*
(engagement), t_cap (capture) and t_b (breach), placed clear of each other and of the
markers (:mod:`paper_figures.label_placement`); the games under each panel, the marker
kinds, target and TSR boundary in one key below both. Each panel's title gives r_D*, t_A*
and p1* of its reading.

Under the pointwise reading the paper's parameters give p1* = 0 (the defender cannot reach
any engagement pose from the centre in t_A*), so every intruder breaches and the defender
returns to (or stays at) the centre: the panel shows that, and its title says so. The problems the
checks of the drawn simulation found (its own violations, a breach game whose defender does
not end at the target centre) are printed in the panel.
"""

from __future__ import annotations

import textwrap
from collections.abc import Mapping, Sequence
from typing import Any

from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.label_placement import settle
from paper_figures.plots import draw_simulation, simulation_key

__all__ = ["NAME", "draw"]

NAME = "fig08_trajectories"


def draw(simulations: Mapping[str, Any],
         problems: Mapping[str, Sequence[str]] | None = None) -> Figure:
    """Fig. 8 from one simulation per reading.

    Parameters
    ----------
    simulations : Mapping of str to Simulation
        By reading, in panel order (:class:`reach.game.Simulation`).
    problems : Mapping of str to sequence of str, optional
        By reading: what the checks of each simulation found (printed in red in its panel).
    """
    problems = {} if problems is None else problems
    fig = new_figure(figsize=(S.DOUBLE, 4.3))
    axes = fig.subplots(1, len(simulations), squeeze=False)
    for ax, (name, sim) in zip(axes[0], simulations.items(), strict=True):
        draw_simulation(ax, sim, title=False, key=False)
        res = sim.analysis
        lines = [S.READING_LABEL.get(sim.reading, sim.reading),
                 f"$r_D^*={res.r_D:.2f}$, $t_A^*={res.t_A:.2f}$, $p_1^*={res.p1:.2f}$"]
        if res.p1 == 0:
            lines[-1] += ": every intruder breaches"
            lines.append("(no engagement pose is reachable in time from the centre)")
        ax.set_title("\n".join(lines), fontsize=7)
        bad = problems.get(name, ())
        if bad:
            out = ["simulator check failed:"]
            for b in bad:
                out += textwrap.wrap(b, 48)
            ax.text(0.98, 0.02, "\n".join(out), transform=ax.transAxes, fontsize=5.4,
                    va="bottom", ha="right", color="#b2182b", zorder=10,
                    bbox=dict(boxstyle="square,pad=0.2", fc="white", ec="#b2182b", lw=0.4,
                              alpha=0.9))
    handles, labels = simulation_key({o for sim in simulations.values() for o in sim.outcomes})
    fig.legend(handles, labels, handler_map={tuple: HandlerTuple(ndivide=None, pad=0.3)},
               loc="outside lower center", ncol=4, fontsize=6, columnspacing=1.2)
    settle(fig)
    return fig
