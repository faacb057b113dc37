"""Fig. 9: Monte Carlo, capture percentage vs number of arrivals, one panel per reading.

The paper's experiment: 100 trials of 200 uniformly random arrivals each, every game played by
the trajectory simulator (:func:`experiments.simulation.montecarlo.run_montecarlo`, mode
``trajectory``, seed 0). Grey: each trial's cumulative capture percentage; magenta: their
empirical mean; cyan: the chain's expected percentage(n) (start-of-game indexing,
:mod:`reach.game.markov`); dashed: percentage(inf). ``quick`` runs 12 trials of 40 arrivals.

Under the pointwise reading the paper's parameters give p1* = 0: the defender at the centre
can reach no engagement pose in time, so no intruder is ever captured and every curve is 0
(the panel says so). Such a reading runs only 10 trials in full mode (all trials are alike;
more would only cost time; the panel's legend gives the count). Games in which the simulator
recorded a violation of its own checks are counted in the panel.
"""

from __future__ import annotations

from pathlib import Path

from experiments.simulation.montecarlo import run_montecarlo

from . import _common
from . import style as S
from .plots import draw_montecarlo
from .style import plt

NAME = "fig09_montecarlo"
FULL = (100, 200)  # trials, arrivals (the paper's)
QUICK = (12, 40)
DEGENERATE_TRIALS = 10  # trials when p1* = 0 (full mode): no game can end in a capture
SEED = 0


def results(cache: dict | None, quick: bool):
    """The Monte Carlo result of each reading (cached)."""
    an = _common.analysis(cache)
    trials, arrivals = QUICK if quick else FULL
    key = ("fig09-mc", trials, arrivals)
    if cache is not None and key in cache:
        return cache[key]
    out = {}
    for name, res in an.readings.items():
        if res.chain is None:
            out[name] = None
            continue
        n = min(trials, DEGENERATE_TRIALS) if res.p1 == 0 else trials
        out[name] = run_montecarlo(an.params, name, n, arrivals, SEED, "trajectory",
                                   result=res)
    if cache is not None:
        cache[key] = out
    return out


def make(out_dir: str | Path, quick: bool = False, cache: dict | None = None) -> list[Path]:
    """Draw Fig. 9 into ``out_dir``; returns the files written (pdf, png)."""
    an = _common.analysis(cache)
    mcs = results(cache, quick)
    fig, axes = plt.subplots(1, len(mcs), figsize=(S.DOUBLE, 2.6), squeeze=False,
                             sharey=True)
    for ax, (name, mc) in zip(axes[0], mcs.items(), strict=True):
        if mc is None:
            ax.text(0.5, 0.5, f"{name}: chain undefined\n" + "\n".join(an[name].notes),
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
    return S.save(fig, out_dir, NAME)
