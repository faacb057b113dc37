"""Fig. 8: trajectories of the paper's three-arrival example, one panel per reading of r_D*.

Arrivals phi = 1.1, 0.2, -2 rad (Section "Simulation Results"), the defender starting at the
target centre heading 0, the counter-clockwise capture point (the paper's choice), played by
the trajectory simulator on the analysis of each reading (computed in
:mod:`experiments.studies.figures`). Defender per game in blue, teal, cyan; intruders in red,
purple, orange; time labels t_0 (intruder appears), t_A* (engagement), t_cap (capture) and
t_b (breach).

Under the pointwise reading the paper's parameters give p1* = 0 (the defender cannot reach
any engagement pose from the centre in t_A*), so every intruder breaches and the defender
returns to (or stays at) the centre: the panel shows that, and says so. The problems the
checks of the drawn simulation found (its own violations, a breach game whose defender does
not end at the target centre) are printed in the panel.
"""

from __future__ import annotations

import textwrap
from collections.abc import Mapping, Sequence
from typing import Any

from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_simulation, finalize

__all__ = ["NAME", "draw"]

NAME = "fig08_trajectories"


def draw(simulations: Mapping[str, Any],
         problems: Mapping[str, Sequence[str]] | None = None) -> Figure:
    """Fig. 8 from one simulation per reading.

    Parameters
    ----------
    simulations : Mapping of str to Simulation
        By reading, in panel order (:class:`experiments.simulation.simulate.Simulation`).
    problems : Mapping of str to sequence of str, optional
        By reading: what the checks of each simulation found (printed in red in its panel).
    """
    problems = {} if problems is None else problems
    fig = new_figure(figsize=(S.DOUBLE, 3.75))
    axes = fig.subplots(1, len(simulations), squeeze=False)
    for ax, (name, sim) in zip(axes[0], simulations.items(), strict=True):
        draw_simulation(ax, sim)
        res = sim.analysis
        head = f"$r_D^*={res.r_D:.2f}$, $t_A^*={res.t_A:.2f}$, $p_1^*={res.p1:.2f}$"
        notes = []
        if res.p1 == 0:
            notes.append("$p_1^*=0$: no engagement pose is reachable\nin time from the "
                         "centre: every intruder breaches")
        ax.text(0.02, 0.98, "\n".join([head] + notes), transform=ax.transAxes, fontsize=5.6,
                va="top", ha="left", zorder=10,
                bbox=dict(boxstyle="square,pad=0.2", fc="white", ec="0.6", lw=0.4, alpha=0.9))
        bad = problems.get(name, ())
        if bad:
            lines = ["simulator check failed:"]
            for b in bad:
                lines += textwrap.wrap(b, 48)
            ax.text(0.98, 0.02, "\n".join(lines), transform=ax.transAxes, fontsize=5.4,
                    va="bottom", ha="right", color="#b2182b", zorder=10,
                    bbox=dict(boxstyle="square,pad=0.2", fc="white", ec="#b2182b", lw=0.4,
                              alpha=0.9))
    finalize(fig)
    return fig
