"""Monte Carlo of the sequential game against the Markov analysis.

Each trial gets its own child of ``SeedSequence(seed)`` (``spawn``), which draws that trial's
arrival uniforms u (arrival angle phi = -pi + 2 pi u), so the results do not depend on the
number of workers. Two modes:

- ``trajectory``: every game is played by the trajectory simulator
  (:func:`reach.game.simulate`);
- ``chain``: the two-state chain is sampled directly (capture iff u < p of the state).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from experiments.io.progress import progress_bar
from experiments.io.workers import default_workers, run_jobs
from reach.game import ChainSample, ReadingResult, analyze, simulate
from reach.game.chain_sampling import outcomes_from_uniforms
from reach.game.readings import HEAD_ON
from reach.params import GameParams

__all__ = ["MODES", "MonteCarloInterrupted", "MonteCarloResult", "run_montecarlo",
           "trial_uniforms"]

MODES = ("trajectory", "chain")  #: How a game is played (module docstring).


@dataclass(frozen=True, kw_only=True)
class MonteCarloResult:
    """Per-trial capture-percentage curves and their comparison with theory.

    Attributes
    ----------
    sample : ChainSample
        ``captures`` (bool, shape (trials, arrivals)) and ``percentage``, the cumulative
        capture percentage of each trial after n = 1..arrivals games; read-only.
    theory : ndarray, shape (arrivals,)
        percentage(n) of the chain (start-of-game indexing).
    percentage_inf : float
    violations : int
        Games (trajectory mode) whose simulation recorded a violation.
    p1, p2 : float
        The chain's capture probabilities from the centre and from the capture circle.
    """

    params: GameParams
    reading: str
    mode: str
    seed: int
    sample: ChainSample = field(repr=False)
    theory: NDArray[np.float64] = field(repr=False)
    percentage_inf: float
    violations: int
    p1: float
    p2: float

    @property
    def captures(self) -> NDArray[np.bool_]:
        return self.sample.captures

    @property
    def percentage(self) -> NDArray[np.float64]:
        return self.sample.percentage

    @property
    def trials(self) -> int:
        return int(self.captures.shape[0])

    @property
    def arrivals(self) -> int:
        return int(self.captures.shape[1])

    @property
    def empirical_mean(self) -> NDArray[np.float64]:
        return self.sample.mean()

    @property
    def stderr(self) -> NDArray[np.float64]:
        return self.sample.standard_error()

    def z_scores(self) -> NDArray[np.float64]:
        """(mean - theory) / stderr, NaN where the standard error is 0."""
        se = self.stderr
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(se > 0, (self.empirical_mean - self.theory) / se, np.nan)


def trial_uniforms(seed: int, trials: int, arrivals: int) -> list[NDArray[np.float64]]:
    """The arrival uniforms of each trial, one ``SeedSequence(seed)`` child per trial.

    Parameters
    ----------
    seed : int
        Seed of the root ``SeedSequence``.
    trials, arrivals : int
        Number of trials, and of arrivals (games) per trial.

    Returns
    -------
    list of ndarray, shape (arrivals,)
        One array of uniforms in [0, 1) per trial.
    """
    children = np.random.SeedSequence(seed).spawn(trials)
    return [np.random.default_rng(c).random(arrivals) for c in children]


def _trajectory_trials(job) -> tuple[NDArray[np.bool_], int]:
    """Worker: play the trials whose uniforms are given; returns captures and violations."""
    params, reading, result, us = job
    caps = np.zeros((len(us), len(us[0]) if us else 0), dtype=bool)
    viol = 0
    for i, u in enumerate(us):
        sim = simulate(-math.pi + 2 * math.pi * u, params, reading, result=result)
        caps[i] = [g.outcome == "capture" for g in sim.games]
        viol += sum(1 for g in sim.games if g.violations)
    return caps, viol


def run_montecarlo(
    params: GameParams | None = None,
    reading: str = HEAD_ON,
    trials: int = 100,
    arrivals: int = 200,
    seed: int = 0,
    mode: str = "trajectory",
    workers: int | None = None,
    progress: bool = False,
    result: ReadingResult | None = None,
) -> MonteCarloResult:
    """The paper's Monte Carlo experiment (100 trials x 200 arrivals by default).

    ``workers`` processes play the trajectory mode (default: every core); ``progress`` shows a
    progress bar on stderr.

    Parameters
    ----------
    params : GameParams, optional
        Default: the paper's simulation values.
    reading : str
        ``pointwise`` or ``head-on`` (:mod:`reach.game.readings`).
    trials : int
        Independent trials, >= 1.
    arrivals : int
        Games (arrivals) per trial, >= 1.
    seed : int
        Seed of the trials' ``SeedSequence``.
    mode : str
        One of :data:`MODES`.
    workers : int, optional
        Worker processes of the trajectory mode (default: every core).
    progress : bool
        Show a progress bar on stderr.
    result : ReadingResult, optional
        The reading's analysis, computed when not given.

    Returns
    -------
    MonteCarloResult
        The per-trial capture-percentage curves and theory's percentage(n).
    """
    params = GameParams.paper() if params is None else params
    for name, v in (("trials", trials), ("arrivals", arrivals)):
        if isinstance(v, bool) or not isinstance(v, int | np.integer) or v < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {v!r}")
    if mode not in MODES:
        raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    res = result if result is not None else analyze(params, reading)[reading]
    if res.chain is None:
        raise ValueError(f"reading {reading!r}: the chain is undefined ({'; '.join(res.notes)})")
    us = trial_uniforms(seed, trials, arrivals)
    violations = 0
    if mode == "chain":
        caps = outcomes_from_uniforms(np.array(us), res.chain.p1, res.chain.p2)
        return _result(params, reading, mode, seed, caps, res, violations)
    else:
        workers = default_workers(workers)
        # trials dealt round-robin into 4 chunks per worker, or more so that a chunk has at
        # most ~10 trials (an interrupt keeps whole chunks); the result does not depend on
        # the chunking: each trial has its own stream
        n_chunks = min(trials, max(workers * 4, -(-trials // 10)))
        order = [list(range(i, trials, n_chunks)) for i in range(n_chunks)]
        jobs = [(params, reading, res, [us[k] for k in idx]) for idx in order]
        caps = np.zeros((trials, arrivals), dtype=bool)
        done: list[int] = []
        bar = progress_bar(trials, "montecarlo", "trial", progress)
        try:
            for i, (c, v) in run_jobs(_trajectory_trials, jobs, workers):
                caps[order[i]] = c
                violations += v
                done += order[i]
                bar.update(len(order[i]))
        except KeyboardInterrupt:
            bar.close()
            if not done:
                raise
            part = _result(params, reading, mode, seed, caps[sorted(done)], res, violations)
            raise MonteCarloInterrupted(part, trials) from None
        bar.close()
    return _result(params, reading, mode, seed, caps, res, violations)


class MonteCarloInterrupted(KeyboardInterrupt):
    """Ctrl-C during :func:`run_montecarlo`, with the trials finished by then.

    Parameters
    ----------
    result : MonteCarloResult
        The Monte Carlo of the finished trials (whole chunks, dealt round-robin).
    total : int
        The trials asked for.

    Attributes
    ----------
    result : MonteCarloResult
    total : int
    """

    def __init__(self, result: MonteCarloResult, total: int) -> None:
        super().__init__(f"{result.trials} of {total} trials played")
        self.result = result
        self.total = total


def _result(params, reading, mode, seed, caps, res, violations) -> MonteCarloResult:
    """The result of the trials whose captures are the rows of ``caps``."""
    arrivals = caps.shape[1]
    n = np.arange(1, arrivals + 1)
    pct = 100.0 * np.cumsum(caps, axis=1) / n
    caps.flags.writeable = False
    pct.flags.writeable = False
    return MonteCarloResult(
        params=params, reading=reading, mode=mode, seed=int(seed),
        sample=ChainSample(captures=caps, percentage=pct),
        theory=np.asarray(res.chain.percentage(n), dtype=float),
        percentage_inf=float(res.chain.percentage_inf), violations=violations,
        p1=float(res.chain.p1), p2=float(res.chain.p2),
    )
