"""Fig. 8: trajectories of the paper's three-arrival example, one panel per reading of r_D*.

Arrivals phi = 1.1, 0.2, -2 rad (Section "Simulation Results"), the defender starting at the
target centre heading 0, the counter-clockwise capture point (the paper's choice), played by
the trajectory simulator on the analysis of each reading (computed in
:mod:`experiments.studies.figure_inputs`). One colour per game (colour-blind safe), the defender's
path solid and the intruder's dashed, the circles of radius r_D* and of the capture circle;
time labels t_0 (intruder appears), t_A* (engagement), t_cap (capture) and t_b (breach),
placed clear of each other, of the markers and of the paths
(:mod:`paper_figures.trajectory_plot`). One legend below both panels names the games'
colours and the marker kinds; each panel's title gives r_D*, t_A*, p1* and the games'
outcomes.

A Dubins defender cannot stop: where it must wait for the engagement time it flies a path of
exactly the time left (:func:`reach.dubins.path_of_length`), and the loops it draws near the
centre are that waiting; the figure says so under the panels.

The paper prints the times of its Fig. 8. Given them (``paper``), every label whose time
differs from the paper's is marked with a dagger and the note under the panels lists the
paper's values: the toolkit's capture point solves the paper's capture-point problem on the
exact boundary of C, the paper's printed capture point is not reachable in its printed time
(README, "The capture point"), so the capture times differ and every later time with them.

Under the pointwise reading the paper's parameters give p1* = 0 (the defender cannot reach
any engagement pose from the centre in t_A*), so every intruder breaches and the defender
returns to (or stays at) the centre: the panel shows that, and its title says so. The
problems the checks of the drawn simulation found (its own violations, a breach game whose
defender does not end at the target centre) are printed in the panel.
"""

from __future__ import annotations

import textwrap
from collections.abc import Mapping, Sequence
from typing import Any

from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from paper_figures.label_placement import settle
from paper_figures.trajectory_plot import HEAD, draw_simulation, games_legend, simulation_key

__all__ = ["LOOP_NOTE", "NAME", "SIZE", "caption", "draw"]

NAME = "fig08_trajectories"
SIZE = "page"  #: natural size (:data:`paper_figures.style.SIZES`)
#: What the defender's loops are.
LOOP_NOTE = ("Loops: a Dubins defender cannot stop, so it waits for an engagement by flying "
             "a path of exactly the time left.")


def _title(sim) -> str:
    res = sim.analysis
    lines = [S.READING_LABEL.get(sim.reading, sim.reading),
             f"$r_D^*={res.r_D:.2f}$, $t_A^*={res.t_A:.2f}$, $p_1^*={res.p1:.2f}$; games: "
             + ", ".join(g.outcome for g in sim.games)]
    if res.p1 == 0:
        lines.append("($p_1^*=0$: no engagement pose is reachable in time from the centre)")
    return "\n".join(lines)


def _paper_note(flagged) -> str:
    if not flagged:
        return ""
    seen = dict.fromkeys(f"{text.split('=')[0]}$ = {want:.2f}" for text, want in flagged)
    return (f"$\\dagger$: differs from the paper's Fig. 8, which prints {', '.join(seen)}:\n"
            "the paper's capture point is not reachable in its printed time, so its capture "
            "times are too early (README, \"The capture point\")")


@S.styled(SIZE)
def draw(simulations: Mapping[str, Any],
         problems: Mapping[str, Sequence[str]] | None = None,
         paper: Mapping[str, Mapping[tuple[int, str], float]] | None = None, *,
         size: S.FigureSize) -> Figure:
    """Fig. 8 from one simulation per reading.

    Parameters
    ----------
    simulations : Mapping of str to Simulation
        By reading, in panel order (:class:`reach.game.Simulation`).
    problems : Mapping of str to sequence of str, optional
        By reading: what the checks of each simulation found (printed in red in its panel).
    paper : Mapping of str to Mapping of (int, str) to float, optional
        By reading: the times the paper's Fig. 8 prints, by (game index, event)
        (:func:`paper_figures.trajectory_plot.draw_simulation`).
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    problems = {} if problems is None else problems
    paper = {} if paper is None else paper
    n = len(simulations)
    if size.narrow:
        fig = new_figure(figsize=size.figsize((size.width + 0.6) * n + 1.8))
        axes = fig.subplots(n, 1, squeeze=False)[:, 0]
    else:
        fig = new_figure(figsize=size.figsize(4.9))
        axes = fig.subplots(1, n, squeeze=False)[0]
    drawn, flagged, outcomes = None, [], set()
    for ax, (name, sim) in zip(axes, simulations.items(), strict=True):
        got = draw_simulation(ax, sim, title=False, paper=paper.get(name))
        drawn = drawn or got
        flagged += got["flagged"]
        outcomes |= set(sim.outcomes)
        panel = size.width / (1 if size.narrow else n)
        ax.set_title(S.wrap(_title(sim), S.chars(0.95 * panel)), fontsize=S.fs("note"))
        bad = problems.get(name, ())
        if bad:
            out = ["simulator check failed:"]
            for b in bad:
                out += textwrap.wrap(b, 48)
            ax.text(0.98, 0.02, "\n".join(out), transform=ax.transAxes, fontsize=S.fs("tiny"),
                    va="bottom", ha="right", color=S.PREVIEW, zorder=10,
                    bbox=dict(boxstyle="square,pad=0.2", fc="white", ec=S.PREVIEW, lw=0.4,
                              alpha=0.9))
    drawn["games"] = [(hd, ha, t.split(":")[0]) for hd, ha, t in drawn["games"]]
    head = "\n".join(x for x in (HEAD, LOOP_NOTE, _paper_note(flagged)) if x)
    head = S.wrap(head, S.chars(0.95 * size.width, "small"))
    games_legend(fig, drawn, key=simulation_key(outcomes, circles=drawn["circles"]),
                 ncol=size.columns(2 if size.narrow else 5), title=head, fontsize=S.fs("small"))
    fit_height(fig)
    settle(fig)
    return fig


def caption(simulations: Mapping[str, Any],
            problems: Mapping[str, Sequence[str]] | None = None,
            paper: Mapping[str, Mapping[tuple[int, str], float]] | None = None) -> str:
    """The caption of :func:`draw` for ``simulations`` (plain text)."""
    sim0 = next(iter(simulations.values()))
    phis = ", ".join(f"{g.phi:.2f}" for g in sim0.games)
    parts = []
    for name, sim in simulations.items():
        games = "; ".join(
            f"game {g.index + 1} {g.outcome} at t = {g.t_end:.2f}"
            + (f" (engaged at {g.t_engage:.2f})" if g.t_engage is not None else "")
            for g in sim.games)
        parts.append(f"{name} reading (r_D* = {sim.analysis.r_D:.2f}): {games}")
    gaps = []
    for name, want in (paper or {}).items():
        sim = simulations.get(name)
        if sim is None:
            continue
        for (i, event), t in sorted(want.items()):
            got = getattr(sim.games[i], event)
            if abs(got - t) > 0.005 + 1e-9:
                gaps.append(f"game {i + 1} {event} {got:.2f} (paper {t:.2f})")
    differs = ("; under the head-on reading the toolkit's times differ from the paper's "
               "printed ones: " + ", ".join(gaps) + ". The paper's printed capture point is "
               "not reachable in its printed time (README, \"The capture point\"); the "
               "toolkit's solves the paper's capture-point problem on the exact boundary of "
               "C, where both agents arrive together") if gaps else ""
    return (
        f"Trajectories of the paper's three-arrival example (arrival angles {phis} rad), the "
        "defender starting at the target centre heading 0, played by the trajectory "
        "simulator under each reading of r_D* (global frame, lengths and times in the "
        "paper's units). One colour per game; defender solid, intruder dashed; dotted: the "
        "circle of radius r_D*, dashed: the capture circle. The defender's loops are its "
        "waiting: a Dubins vehicle cannot stop, so it flies a path of exactly the time left. "
        + "; ".join(parts) + ".\n"
        "Differs from the paper's Fig. 8: the paper shows one panel (the head-on reading's "
        "numbers)" + differs + "."
    )
