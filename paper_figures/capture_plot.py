"""The capture-radius study's curves (issue 21): r_D*, p1*, p2*, percentage(inf) of the
paper's readings and the best certified breach margin against eps.

Reads the study's JSON data (:func:`experiments.studies.capture_study.capture_study_to_json`);
recomputes nothing; the caller saves the figure.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from paper_figures import style
from paper_figures.canvas import new_figure
from reach.game.readings import PAPER_READINGS as READINGS

__all__ = ["capture_figure"]


def _col(rows, key):
    return np.array([np.nan if r.get(key) is None else float(r[key]) for r in rows])


def capture_figure(data: dict) -> Figure:
    """Four panels against the capture radius eps: r_D*; p1* and p2*; percentage(inf); the
    best certified breach margin (with the threshold).

    Parameters
    ----------
    data : dict
        The study as JSON data (``rows``, ``r_engage``, ``r_other``, ``threshold``).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    style.apply()  # the shared fonts and sizes of every figure
    rows = data["rows"]
    eps = _col(rows, "eps")
    fig = new_figure(figsize=(9.0, 6.4), layout="constrained")
    (a1, a2), (a3, a4) = fig.subplots(2, 2, sharex=True)
    for name, fmt in zip(READINGS, ("-o", "-s"), strict=True):
        a1.plot(eps, _col(rows, f"{name}.r_D"), fmt, ms=3, label=name)
        # p1* drawn wide and under p2*, so that equal curves (both 0 under pointwise) show
        a2.plot(eps, _col(rows, f"{name}.p1"), fmt, ms=6, lw=3.0, alpha=0.5,
                label=f"p1* {name}")
        a2.plot(eps, _col(rows, f"{name}.p2"), fmt, ms=3, mfc="none", label=f"p2* {name}")
        a3.plot(eps, _col(rows, f"{name}.percentage_inf"), fmt, ms=3, label=name)
    a1.set_ylabel("r_D* (length)")
    a2.set_ylabel("probability")
    a3.set_ylabel("percentage(inf) (%)")
    a4.plot(eps, _col(rows, "margin"), "-o", ms=3, color="k",
            label=f"at r = {data['r_engage']:.4g}")
    if data.get("r_other") is not None:
        a4.plot(eps, _col(rows, "margin_other"), "-^", ms=3, color="0.5",
                label=f"at r = {data['r_other']:.4g}")
    a4.axhline(0.0, color="r", lw=0.8)
    if data.get("threshold") is not None:
        a4.axvline(data["threshold"], color="r", ls="--", lw=0.8,
                   label=f"threshold eps = {data['threshold']:.3f}")
    a4.set_ylabel("best certified breach margin (time)")
    for ax in (a1, a2, a3, a4):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    for ax in (a3, a4):
        ax.set_xlabel("capture radius eps (length)")
    fig.suptitle("The paper's game under a capture radius eps", fontsize=10)
    return fig
