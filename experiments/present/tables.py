"""Results as the columns of a raw-data table (:mod:`experiments.io.tables` writes them):
the trajectories of a simulation and the per-trial outcomes of a Monte Carlo.

Reads results only; the trajectories are the simulation's own pieces, sampled with
:meth:`~reach.dubins.motion.Piece.at`. Times are absolute (the first intruder
appears at 0), points in the global frame, headings in radians.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["montecarlo_columns", "trajectory_columns", "trajectory_rows"]


def _times(t0: float, t1: float, step: float) -> np.ndarray:
    """t0, then every multiple of ``step`` after it, then t1 (each piece's ends kept)."""
    n = max(int(math.ceil((t1 - t0) / step)), 1)
    return np.minimum(t0 + step * np.arange(n + 1), t1)


def trajectory_rows(sim, step: float) -> int:
    """How many rows :func:`trajectory_columns` gives (to check the size before making them).

    Parameters
    ----------
    sim : Simulation
        The played games.
    step : float
        Sampling step (time).

    Returns
    -------
    int
    """
    return sum(max(int(math.ceil((p.t1 - p.t0) / step)), 1) + 1
               for g in sim.games for p in (*g.defender, *g.intruder))


def trajectory_columns(sim, step: float) -> dict[str, np.ndarray]:
    """Both agents' trajectories, every piece sampled at ``step`` (its ends included).

    Parameters
    ----------
    sim : Simulation
        The played games.
    step : float
        Sampling step (time), > 0.

    Returns
    -------
    dict of str to ndarray
        ``game`` (from 0), ``agent`` (``defender`` / ``intruder``), ``piece`` (from 0 per
        game and agent), ``t`` (time), ``x``, ``y`` (length, global frame), ``heading``
        (rad).
    """
    if not (step > 0 and math.isfinite(step)):
        raise ValueError(f"step must be finite and > 0, got {step}")
    cols: dict[str, list] = {k: [] for k in ("game", "agent", "piece", "t", "x", "y",
                                             "heading")}
    for g in sim.games:
        for agent, pieces in (("defender", g.defender), ("intruder", g.intruder)):
            for k, p in enumerate(pieces):
                t = _times(p.t0, p.t1, step)
                xyh = np.asarray(p.at(t)).reshape(-1, 3)
                cols["game"].append(np.full(len(t), g.index))
                cols["agent"].append(np.full(len(t), agent))
                cols["piece"].append(np.full(len(t), k))
                cols["t"].append(t)
                for i, name in enumerate(("x", "y", "heading")):
                    cols[name].append(xyh[:, i])
    return {k: (np.concatenate(v) if v else np.array([])) for k, v in cols.items()}


def montecarlo_columns(mc) -> dict[str, np.ndarray]:
    """Every game of every trial: its outcome and the trial's running capture percentage.

    Parameters
    ----------
    mc : MonteCarloResult
        The Monte Carlo.

    Returns
    -------
    dict of str to ndarray
        ``trial`` (from 0), ``game`` (n, from 1), ``capture`` (1 captured, 0 breached),
        ``percentage`` (the trial's capture percentage after n games, %).
    """
    trials, arrivals = mc.captures.shape
    return {
        "trial": np.repeat(np.arange(trials), arrivals),
        "game": np.tile(np.arange(1, arrivals + 1), trials),
        "capture": mc.captures.astype(np.int8).ravel(),
        "percentage": np.asarray(mc.percentage, float).ravel(),
    }
