"""Monte Carlo of the sequential game against the Markov analysis.

Each trial gets its own child of ``SeedSequence(seed)`` (``spawn``), which draws that trial's
arrival uniforms u (arrival angle phi = -pi + 2 pi u), so the results do not depend on the
number of workers. Two modes:

- ``trajectory``: every game is played by the trajectory simulator
  (:mod:`experiments.simulation.simulate`);
- ``chain``: the two-state chain is sampled directly (capture iff u < p of the state).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from experiments.io import process_pool
from reach.game import ReadingResult, analyze
from reach.game.markov import outcomes_from_uniforms
from reach.params import GameParams

__all__ = ["MODES", "MonteCarloResult", "run_montecarlo"]

MODES = ("trajectory", "chain")


@dataclass(frozen=True)
class MonteCarloResult:
    """Per-trial capture-percentage curves and their comparison with theory.

    Attributes
    ----------
    captures : ndarray of bool, shape (trials, arrivals)
    percentage : ndarray, shape (trials, arrivals)
        Cumulative capture percentage of each trial after n = 1..arrivals games.
    theory : ndarray, shape (arrivals,)
        percentage(n) of the chain (start-of-game indexing).
    percentage_inf : float
    violations : int
        Games (trajectory mode) whose simulation recorded a violation.
    """

    params: GameParams
    reading: str
    mode: str
    seed: int
    captures: NDArray[np.bool_] = field(repr=False)
    percentage: NDArray[np.float64] = field(repr=False)
    theory: NDArray[np.float64] = field(repr=False)
    percentage_inf: float
    violations: int
    p1: float
    p2: float

    @property
    def empirical_mean(self) -> NDArray[np.float64]:
        return self.percentage.mean(axis=0)

    @property
    def stderr(self) -> NDArray[np.float64]:
        t = self.percentage.shape[0]
        if t < 2:
            return np.zeros(self.percentage.shape[1])
        return self.percentage.std(axis=0, ddof=1) / math.sqrt(t)

    def z_scores(self) -> NDArray[np.float64]:
        """(mean - theory) / stderr, NaN where the standard error is 0."""
        se = self.stderr
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(se > 0, (self.empirical_mean - self.theory) / se, np.nan)

    def to_json(self) -> dict:
        return {
            "params": self.params.as_dict(),
            "reading": self.reading,
            "mode": self.mode,
            "seed": self.seed,
            "trials": int(self.percentage.shape[0]),
            "arrivals": int(self.percentage.shape[1]),
            "p1": self.p1,
            "p2": self.p2,
            "violations": self.violations,
            "empirical_mean": self.empirical_mean.tolist(),
            "stderr": self.stderr.tolist(),
            "theory": self.theory.tolist(),
            "percentage_inf": [self.percentage_inf] * int(self.percentage.shape[1]),
        }


def _uniforms(seed: int, trials: int, arrivals: int) -> list[NDArray[np.float64]]:
    children = np.random.SeedSequence(seed).spawn(trials)
    return [np.random.default_rng(c).random(arrivals) for c in children]


def _trajectory_trials(args) -> tuple[NDArray[np.bool_], int]:
    """Worker: play the trials whose uniforms are given; returns captures and violations."""
    params, reading, result, us = args
    from experiments.simulation.simulate import simulate

    caps = np.zeros((len(us), len(us[0]) if us else 0), dtype=bool)
    viol = 0
    for i, u in enumerate(us):
        sim = simulate(-math.pi + 2 * math.pi * u, params, reading, result=result)
        caps[i] = [g.outcome == "capture" for g in sim.games]
        viol += sum(1 for g in sim.games if g.violations)
    return caps, viol


def run_montecarlo(
    params: GameParams | None = None,
    reading: str = "head-on",
    trials: int = 100,
    arrivals: int = 200,
    seed: int = 0,
    mode: str = "trajectory",
    workers: int | None = None,
    progress: bool = False,
    result: ReadingResult | None = None,
) -> MonteCarloResult:
    """The paper's Monte Carlo experiment (100 trials x 200 arrivals by default)."""
    params = GameParams.paper() if params is None else params
    for name, v in (("trials", trials), ("arrivals", arrivals)):
        if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
    if mode not in MODES:
        raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    res = result if result is not None else analyze(params, reading)[reading]
    if res.chain is None:
        raise ValueError(f"reading {reading!r}: the chain is undefined ({'; '.join(res.notes)})")
    us = _uniforms(seed, trials, arrivals)
    violations = 0
    if mode == "chain":
        caps = outcomes_from_uniforms(np.array(us), res.chain.p1, res.chain.p2)
    else:
        workers = os.cpu_count() or 1 if workers is None else workers
        if workers < 1:
            raise ValueError(f"workers must be >= 1, got {workers}")
        chunks = [us[i::workers * 4] for i in range(min(trials, workers * 4))]
        order = [list(range(i, trials, workers * 4)) for i in range(len(chunks))]
        caps = np.zeros((trials, arrivals), dtype=bool)
        jobs = [(params, reading, res, c) for c in chunks]
        bar = _progress(len(jobs), progress)
        if workers == 1:
            outs = map(_trajectory_trials, jobs)
            for idx, (c, v) in zip(order, outs, strict=True):
                caps[idx] = c
                violations += v
                bar.update(1)
        else:
            with process_pool(workers) as ex:
                for idx, (c, v) in zip(order, ex.map(_trajectory_trials, jobs), strict=True):
                    caps[idx] = c
                    violations += v
                    bar.update(1)
        bar.close()
    n = np.arange(1, arrivals + 1)
    pct = 100.0 * np.cumsum(caps, axis=1) / n
    return MonteCarloResult(
        params, reading, mode, int(seed), caps, pct,
        np.asarray(res.chain.percentage(n), dtype=float), float(res.chain.percentage_inf),
        violations, float(res.chain.p1), float(res.chain.p2),
    )


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _progress(total, enabled):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, desc="trials", unit="chunk", file=None, leave=False)
