"""Monte Carlo of the sequential game against the Markov analysis.

Each trial gets its own child of ``SeedSequence(seed)`` (``spawn``), which draws that trial's
arrival angles from the arrival model (:func:`trial_angles`; uniform: phi = -pi + 2 pi u),
so the results do not depend on the number of workers. Two modes:

- ``trajectory``: every game is played by the trajectory simulator
  (:func:`reach.game.simulate`);
- ``chain``: the chain is sampled directly: under the uniform law the two-state chain
  (capture iff u < p of the state), under another the process on the defender's
  configuration (:func:`reach.game.defender_chain_sampling.configuration_outcomes`).

Theory is the two-state chain under the uniform law, else the chain on the defender's
configuration (:mod:`reach.game.defender_chain`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from experiments.io.progress import progress_bar
from experiments.io.workers import default_workers, run_jobs
from reach.game import ChainSample, ReadingResult, analyze, simulate
from reach.game.chain_sampling import outcomes_from_uniforms
from reach.game.defender_chain import DEFAULT_GRID, configuration_chain
from reach.game.defender_chain_sampling import configuration_outcomes
from reach.game.readings import HEAD_ON
from reach.params import GameParams
from reach.params.arrivals import UNIFORM, ArrivalModel

__all__ = ["MODES", "MonteCarloInterrupted", "MonteCarloResult", "run_montecarlo",
           "trial_angles", "trial_uniforms"]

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
        The chain's capture probabilities from the centre and from the capture circle
        (under another law than the uniform: of the first intruder, and on the capture
        circle averaged under the chain's limit law).
    density : ArrivalModel
        The law of the arrival angles.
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
    density: ArrivalModel = UNIFORM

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


def trial_angles(seed: int, trials: int, arrivals: int,
                 density: ArrivalModel = UNIFORM) -> list[NDArray[np.float64]]:
    """The arrival angles of each trial, drawn from ``density`` with one
    ``SeedSequence(seed)`` child per trial (:meth:`ArrivalModel.sample`, the one draw of
    the simulator and the Monte Carlo).

    Parameters
    ----------
    seed : int
        Seed of the root ``SeedSequence``.
    trials, arrivals : int
        Number of trials, and of arrivals (games) per trial.
    density : ArrivalModel
        The law of the arrival angle (global frame).

    Returns
    -------
    list of ndarray, shape (arrivals,)
        One array of angles (rad, in [-pi, pi]) per trial; under the uniform law
        ``-pi + 2 pi u`` with ``u`` the trial's :func:`trial_uniforms`.
    """
    children = np.random.SeedSequence(seed).spawn(trials)
    return [density.sample(arrivals, np.random.default_rng(c)) for c in children]


def _trajectory_trials(job) -> tuple[NDArray[np.bool_], int]:
    """Worker: play the trials whose arrival angles are given; returns captures and
    violations."""
    params, reading, result, angles = job
    caps = np.zeros((len(angles), len(angles[0]) if angles else 0), dtype=bool)
    viol = 0
    for i, phi in enumerate(angles):
        sim = simulate(phi, params, reading, result=result)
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
    density: ArrivalModel = UNIFORM,
    n_grid: int = DEFAULT_GRID,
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
    density : ArrivalModel
        The law of the arrival angles (default: the paper's uniform law).
    n_grid : int
        Cells of the chain on the defender's configuration (a non-uniform ``density``).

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
    theory = _theory(res, density, n_grid, arrivals)
    angles = trial_angles(seed, trials, arrivals, density)
    violations = 0
    if mode == "chain":
        if density.is_uniform:
            caps = outcomes_from_uniforms(np.array(trial_uniforms(seed, trials, arrivals)),
                                          res.chain.p1, res.chain.p2)
        else:
            caps = configuration_outcomes(theory[4], np.array(angles))
        return _result(params, reading, mode, seed, caps, theory, violations)
    else:
        workers = default_workers(workers)
        # trials dealt round-robin into 4 chunks per worker, or more so that a chunk has at
        # most ~10 trials (an interrupt keeps whole chunks); the result does not depend on
        # the chunking: each trial has its own stream
        n_chunks = min(trials, max(workers * 4, -(-trials // 10)))
        order = [list(range(i, trials, n_chunks)) for i in range(n_chunks)]
        jobs = [(params, reading, res, [angles[k] for k in idx]) for idx in order]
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
            part = _result(params, reading, mode, seed, caps[sorted(done)], theory, violations)
            raise MonteCarloInterrupted(part, trials) from None
        bar.close()
    return _result(params, reading, mode, seed, caps, theory, violations)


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


def _theory(res: ReadingResult, density: ArrivalModel, n_grid: int, arrivals: int):
    """(percentage(n) for n = 1..arrivals, percentage(inf), p1, p2, the chain on the
    defender's configuration or None) under ``density``."""
    if density.is_uniform:
        n = np.arange(1, arrivals + 1)
        return (np.asarray(res.chain.percentage(n), dtype=float),
                float(res.chain.percentage_inf), float(res.chain.p1), float(res.chain.p2), None)
    chain = configuration_chain(res, density, n_grid)
    return (chain.percentage(arrivals), chain.percentage_inf, chain.p_start,
            chain.mean_circle_capture, chain)


def _result(params, reading, mode, seed, caps, theory, violations) -> MonteCarloResult:
    """The result of the trials whose captures are the rows of ``caps``."""
    arrivals = caps.shape[1]
    n = np.arange(1, arrivals + 1)
    pct = 100.0 * np.cumsum(caps, axis=1) / n
    caps.flags.writeable = False
    pct.flags.writeable = False
    curve, inf, p1, p2, chain = theory
    return MonteCarloResult(
        params=params, reading=reading, mode=mode, seed=int(seed),
        sample=ChainSample(captures=caps, percentage=pct),
        theory=curve[:arrivals], percentage_inf=inf, violations=violations, p1=p1, p2=p2,
        density=UNIFORM if chain is None else chain.arrivals,
    )
