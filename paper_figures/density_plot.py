"""The arrival-density study's curve (issue 34): percentage(inf) against the von Mises
concentration KAPPA, with the paper's uniform value marked.

Reads the study's JSON data (:func:`experiments.present.density_study.density_study_to_json`);
recomputes nothing; the caller saves the figure.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure

__all__ = ["density_figure"]


def _col(rows, key):
    return np.array([np.nan if r.get(key) is None else float(r[key]) for r in rows])


@S.styled("column")
def density_figure(data: dict, *, size: S.FigureSize) -> Figure:
    """Two panels against KAPPA: percentage(inf) (with the uniform law's value), and the
    capture probabilities (first intruder; on the capture circle under the limit law).

    Parameters
    ----------
    data : dict
        The study as JSON data (``rows``, ``mean``, ``reading``, ``uniform_percentage_inf``).
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default ``column``).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    rows = data["rows"]
    kappa = _col(rows, "kappa")
    fig = new_figure(figsize=size.figsize(1.05 * size.width))
    a_pct, a_p = fig.subplots(2, 1, sharex=True)
    a_pct.plot(kappa, _col(rows, "percentage_inf"), "-o", ms=3, color=S.DEFENDER,
               label=f"von Mises, mean {data['mean']:g} rad")
    a_pct.axhline(data["uniform_percentage_inf"], color=S.PREVIEW, ls="--", lw=0.8,
                  label=f"uniform (paper): {data['uniform_percentage_inf']:.2f} %")
    a_pct.set_ylabel("percentage($\\infty$) (%)")
    a_pct.legend(loc="lower right", frameon=False)
    a_p.plot(kappa, _col(rows, "p_circle"), "-s", ms=3, color=S.INTRUDER, mfc="white",
             label="on the capture circle (limit law)")
    a_p.plot(kappa, _col(rows, "p_first"), "-^", ms=3, color="0.4",
             label="first intruder (defender at the centre)")
    a_p.set_ylim(0.0, 1.05)
    a_p.set_ylabel("capture probability")
    a_p.set_xlabel("von Mises concentration $\\kappa$")
    a_p.legend(loc="lower right", frameon=False)
    for ax in (a_pct, a_p):
        ax.grid(alpha=0.3)
    a_pct.set_title(f"{data['reading']} reading", fontsize="medium")
    return fig
