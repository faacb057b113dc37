"""The simulator's results as JSON-ready dicts and text: a played sequence of games, and the
Monte Carlo against the chain.

Reads result objects only; recomputes nothing. Times are absolute (the first intruder appears
at 0), points in the global frame.
"""

from __future__ import annotations

import numpy as np

from experiments.present.arrivals import arrivals_json
from experiments.present.layout import json_number, params_json
from experiments.simulation.montecarlo import MonteCarloResult
from reach.game.simulation_records import GameRecord, Simulation

__all__ = [
    "format_montecarlo",
    "format_simulation",
    "game_to_json",
    "montecarlo_to_json",
    "simulation_to_json",
]

MONTECARLO_ROWS = (1, 2, 3, 5, 10, 50, 100)  # the n printed (and the last one), when played


def game_to_json(g: GameRecord) -> dict:
    """One game: outcome, times, engagement and end points, heading, violations.

    Parameters
    ----------
    g : GameRecord
        One game of a simulation.

    Returns
    -------
    dict
        The JSON-ready record (times with the defender's speed 1, global frame).
    """
    return {
        "index": g.index,
        "phi": g.phi,
        "outcome": g.outcome,
        "t_appear": g.t_appear,
        "t_engage": g.t_engage,
        "t_end": g.t_end,
        "x_engage": list(g.x_engage) if g.x_engage else None,
        "x_end": list(g.x_end),
        "defender_heading_end": g.defender_heading_end,
        "predicted_capture_time": g.predicted_capture_time,
        "violations": list(g.violations),
    }


def simulation_to_json(sim: Simulation) -> dict:
    """``{"params", "reading", "capture_side", "games": [game, ...]}``.

    Parameters
    ----------
    sim : Simulation
        A sequence of simulated games.

    Returns
    -------
    dict
        The JSON-ready record.
    """
    out = {
        "params": params_json(sim.params),
        "reading": sim.reading,
        "capture_side": sim.capture_side,
        "games": [game_to_json(g) for g in sim.games],
    }
    return _with_arrivals(out, sim.drawn_from)


def _with_arrivals(record: dict, model) -> dict:
    """``record`` with ``arrivals`` (the law drawn from) when it is not the uniform law (the
    uniform law's records are as before arrival models existed)."""
    if model is None or model.is_uniform:
        return record
    return {**record, "arrivals": arrivals_json(model)}


def _arrivals_line(model) -> list[str]:
    """The line saying which law the arrivals were drawn from (none for the uniform law)."""
    return [] if model is None or model.is_uniform else [f"arrivals drawn from "
                                                         f"{model.describe()}"]


def format_simulation(sim: Simulation) -> str:
    """The reading's r_D* and t_A*, then one row per game.

    Parameters
    ----------
    sim : Simulation
        A sequence of simulated games.

    Returns
    -------
    str
        The header line and the table of games.
    """
    out = [*_arrivals_line(sim.drawn_from),
           f"reading {sim.reading}: r_D* = {sim.analysis.r_D}, t_A* = {sim.analysis.t_A}",
           f"{'#':>3} {'phi':>8} {'outcome':8} {'appear':>10} {'engage':>10} {'end':>10} "
           f"{'end point':>22} {'heading':>8}  violations"]
    for g in sim.games:
        eng = "-" if g.t_engage is None else f"{g.t_engage:10.4f}"
        pt = f"({g.x_end[0]:.4f}, {g.x_end[1]:.4f})"
        out.append(f"{g.index + 1:>3} {g.phi:8.4f} {g.outcome:8} {g.t_appear:10.4f} {eng:>10} "
                   f"{g.t_end:10.4f} {pt:>22} {g.defender_heading_end:8.4f}  "
                   f"{'; '.join(g.violations) or 'none'}")
    return "\n".join(out)


def montecarlo_to_json(mc: MonteCarloResult) -> dict:
    """The inputs, p1*, p2*, percentage(inf), and per n = 1..arrivals: empirical mean,
    standard error, theory (percentages).

    Parameters
    ----------
    mc : MonteCarloResult
        The Monte Carlo of the capture percentage.

    Returns
    -------
    dict
        The JSON-ready record.
    """
    return _with_arrivals({
        "params": params_json(mc.params),
        "reading": mc.reading,
        "mode": mc.mode,
        "seed": mc.seed,
        "trials": mc.trials,
        "arrivals": mc.arrivals,
        "p1": mc.p1,
        "p2": mc.p2,
        "violations": mc.violations,
        "empirical_mean": mc.empirical_mean.tolist(),
        "stderr": mc.stderr.tolist(),
        "theory": mc.theory.tolist(),
        "percentage_inf": mc.percentage_inf,
    }, mc.density)


def format_montecarlo(mc: MonteCarloResult) -> str:
    """The inputs, then mean, standard error, theory and z at a few n, then percentage(inf).

    Parameters
    ----------
    mc : MonteCarloResult
        The Monte Carlo of the capture percentage.

    Returns
    -------
    str
        The summary, several lines.
    """
    z = mc.z_scores()
    finite = np.isfinite(z)
    max_z = json_number(np.max(np.abs(z[finite]))) if finite.any() else None
    out = [*_arrivals_line(mc.density),
           f"{mc.mode} mode, reading {mc.reading}: {mc.trials} trials x {mc.arrivals} "
           f"arrivals, seed {mc.seed}; p1* = {mc.p1:.6f}, p2* = {mc.p2:.6f}",
           f"{'n':>5} {'mean %':>9} {'stderr':>8} {'theory %':>9} {'z':>6}"]
    marks = set()
    for n in sorted({*MONTECARLO_ROWS, mc.arrivals} & set(range(1, mc.arrivals + 1))):
        if np.isfinite(z[n - 1]):
            zc = f"{z[n - 1]:6.2f}"
        else:  # zero spread: every trial gave the same percentage
            exact = mc.trials > 1 and abs(mc.empirical_mean[n - 1] - mc.theory[n - 1]) <= 1e-7
            zc = "exact" if exact else "-"
            marks.add(zc)
        out.append(f"{n:>5} {mc.empirical_mean[n - 1]:9.3f} {mc.stderr[n - 1]:8.3f} "
                   f"{mc.theory[n - 1]:9.3f} {zc:>6}")
    if "exact" in marks:
        out.append("z exact: every trial gave the same percentage, equal to theory (zero "
                   "variance, no z-score needed)")
    if "-" in marks:
        out.append("z -: every trial gave the same percentage (zero spread"
                   + (", one trial" if mc.trials == 1 else "") + "), so no z-score")
    out.append(f"percentage(inf) = {mc.percentage_inf:.4f} %; max |z| over n: "
               + ("-" if max_z is None else f"{max_z:.2f}")
               + f"; games with violations: {mc.violations}")
    return "\n".join(out)
