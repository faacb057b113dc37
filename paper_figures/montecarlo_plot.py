"""Capture percentage against the number of arrivals: Fig. 9 and ``montecarlo --plot``.

Reads a :class:`experiments.simulation.montecarlo.MonteCarloResult`; recomputes nothing.
Grey: each trial's cumulative capture percentage; magenta: their empirical mean, with the
band of 2 standard errors about it; cyan: the chain's expected percentage(n); dashed black:
percentage(inf). The n axis is linear, as in the paper's Fig. 9.
"""

from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure

__all__ = ["draw_montecarlo", "montecarlo_figure"]

THEORY_DASH = (0, (4, 1.5))


def draw_montecarlo(ax, mc, *, legend: bool = True, title: bool = True,
                    max_trials: int = 500, band: bool = True) -> list:
    """Capture percentage vs number of arrivals of a :class:`MonteCarloResult`.

    Parameters
    ----------
    ax : Axes
        Where to draw.
    mc : MonteCarloResult
        The run.
    legend : bool
        A legend in the axes (placed off the curves, which settle near percentage(inf)).
    title : bool
        Title the axes with the reading and p1*, p2*.
    max_trials : int
        At most this many trial curves are drawn.
    band : bool
        The mean +- 2 standard errors.

    Returns
    -------
    list
        The legend handles of what was drawn.
    """
    pct = np.asarray(mc.percentage)
    trials, n_arr = pct.shape
    n = np.arange(1, n_arr + 1)
    segs = [np.column_stack([n, row]) for row in pct[:max_trials]]
    shown = min(trials, max_trials)
    handles = [ax.add_collection(LineCollection(
        segs, colors=S.MC_TRIAL, lw=0.35, alpha=0.6, zorder=1,
        label=f"each trial ({shown} of {trials})" if shown < trials else "each trial"))]
    if band:
        se = np.asarray(mc.stderr)
        handles.append(ax.fill_between(n, mc.empirical_mean - 2 * se,
                                       mc.empirical_mean + 2 * se, color=S.MC_MEAN,
                                       alpha=0.25, lw=0, zorder=2,
                                       label="mean $\\pm$ 2 standard errors"))
    handles += ax.plot(n, mc.empirical_mean, color=S.MC_MEAN, lw=1.3, zorder=3,
                       label="empirical mean")
    handles += ax.plot(n, mc.theory, color=S.MC_THEORY, lw=1.1, ls=THEORY_DASH, zorder=4,
                       label="theory percentage($n$)")
    handles.append(ax.axhline(mc.percentage_inf, color="k", lw=0.8, ls="--", zorder=2,
                              label="percentage($\\infty$)"))
    ax.set_xlim(1, max(n_arr, 2))
    ax.set_ylim(-3, 103)
    ax.set_xlabel("number of arrivals $n$")
    ax.set_ylabel("capture percentage (%)")
    if legend:
        ax.legend(loc="lower right" if mc.percentage_inf > 50 else "upper right",
                  fontsize=S.fs("small"))
    if title:
        ax.set_title(f"{S.READING_LABEL.get(mc.reading, mc.reading)}\n"
                     f"$p_1^*={mc.p1:.3f}$, $p_2^*={mc.p2:.3f}$, percentage($\\infty$) = "
                     f"{mc.percentage_inf:.2f} %")
    if mc.violations:
        ax.text(0.02, 0.03, f"{mc.violations} game(s) flagged by the simulator's checks",
                transform=ax.transAxes, fontsize=S.fs("small"), color="0.25", va="bottom")
    return handles


@S.styled("column")
def montecarlo_figure(mc, *, size: S.FigureSize) -> Figure:
    """The figure of ``montecarlo --plot``: :func:`draw_montecarlo` with the band, and the
    run's inputs below.

    Parameters
    ----------
    mc : MonteCarloResult
        The run.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default ``column``).

    Returns
    -------
    Figure
        The figure.
    """
    fig = new_figure(figsize=size.figsize(0.86 * size.width))
    draw_montecarlo(fig.subplots(), mc)
    p = mc.params
    fig.supxlabel(f"{mc.trials} trials x {mc.arrivals} arrivals, seed {mc.seed}, {mc.mode} "
                  f"mode\n$r_T$={p.r_T:g}, $\\rho_T$={p.rho_T:g}, $\\rho_A$={p.rho_A:g}, "
                  f"$\\nu$={p.nu:g}, $\\omega_A$={p.omega_A:g}, $\\omega_D$={p.omega_D:g}",
                  fontsize=S.fs("tiny"))
    return fig
