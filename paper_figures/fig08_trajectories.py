"""Fig. 8: trajectories of the paper's three-arrival example, one panel per reading of r_D*.

Arrivals phi = 1.1, 0.2, -2 rad (Section "Simulation Results"), the defender starting at the
target centre heading 0, the counter-clockwise capture point (the paper's choice), played by
the trajectory simulator (:func:`experiments.simulation.simulate.simulate`) on the analysis of each
reading. Defender per game in blue, teal, cyan; intruders in red, purple, orange; time
labels t_0 (intruder appears), t_A* (engagement), t_cap (capture) and t_b (breach).

Under the pointwise reading the paper's parameters give p1* = 0 (the defender cannot reach
any engagement pose from the centre in t_A*), so every intruder breaches and the defender
returns to (or stays at) the centre: the panel shows that, and says so. The figure checks
what it draws: a breach game whose defender does not end at the target centre, and any
violation the simulator recorded, are printed in the panel.
"""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

from experiments.simulation.simulate import simulate

from . import _common
from . import style as S
from .plots import draw_simulation, finalize
from .style import plt

NAME = "fig08_trajectories"
ARRIVALS = (1.1, 0.2, -2.0)
CENTRE_TOL = 1e-6  # a breach game's defender ends at the centre to this (length)


def simulations(cache: dict | None):
    """The example played under each reading (cached)."""
    an = _common.analysis(cache)
    key = "fig08-sims"
    if cache is not None and key in cache:
        return cache[key]
    sims = {name: simulate(ARRIVALS, an.params, name, capture_side="ccw", result=res)
            for name, res in an.readings.items()}
    if cache is not None:
        cache[key] = sims
    return sims


def problems(sim) -> list[str]:
    """What the drawn simulation gets wrong by its own rules (empty when nothing).

    Identical messages of several games are merged ("games 1, 2: ...").
    """
    found: dict[str, list[int]] = {}
    for g in sim.games:
        msgs = list(g.violations)
        if g.outcome == "breach":
            end = g.defender[-1].path.end
            d = math.hypot(end[0], end[1])
            if d > CENTRE_TOL:
                msgs.append(f"the defender ends at |x| = {d:.2f}, not at the centre "
                            f"({g.defender[-1].path.word})")
        for m in msgs:
            found.setdefault(m, []).append(g.index + 1)
    out = []
    for m, games in found.items():
        which = ("game " if len(games) == 1 else "games ") + ", ".join(map(str, games))
        out.append(f"{which}: {m}")
    return out


def make(out_dir: str | Path, quick: bool = False, cache: dict | None = None) -> list[Path]:
    """Draw Fig. 8 into ``out_dir``; returns the files written (pdf, png)."""
    sims = simulations(cache)
    fig, axes = plt.subplots(1, len(sims), figsize=(S.DOUBLE, 3.75), squeeze=False)
    for ax, sim in zip(axes[0], sims.values(), strict=True):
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
        bad = problems(sim)
        if bad:
            lines = ["simulator check failed:"]
            for b in bad:
                lines += textwrap.wrap(b, 48)
            ax.text(0.98, 0.02, "\n".join(lines), transform=ax.transAxes, fontsize=5.4,
                    va="bottom", ha="right", color="#b2182b", zorder=10,
                    bbox=dict(boxstyle="square,pad=0.2", fc="white", ec="#b2182b", lw=0.4,
                              alpha=0.9))
    finalize(fig)
    return S.save(fig, out_dir, NAME)
