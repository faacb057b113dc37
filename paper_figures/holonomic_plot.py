"""The holonomic study's figure (issue 34): the Dubins results converging to the holonomic
ones as omega grows, and what the turning constraints cost in the four pairings.

Reads the study's JSON data
(:func:`experiments.present.holonomic.holonomic_study_to_json`); recomputes nothing (the
slope -1 guide is the study's own predicted coefficient over omega); the caller saves the
figure. Left: |error| against omega on log-log axes, one line per quantity; right: p2* and
percentage(inf) of the head-on reading per pairing, as bars labelled with their values.
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from paper_figures import style as S
from paper_figures.canvas import new_figure

__all__ = ["holonomic_figure"]

READING = "head-on"
ERRORS = (("p2", "$p_2^*$", "o", S.DEFENDER),
          ("percentage_inf", "percentage($\\infty$) / 100", "s", S.INTRUDER),
          ("capture_circle_radius", "capture circle radius (length)", "^", S.ARC_U))
"""The convergence panel's lines: field, label, marker, colour."""
PAIRING_LABEL = {"dubins-dubins": "Dubins vs\nDubins", "holonomic-dubins": "holonomic vs\nDubins",
                 "dubins-holonomic": "Dubins vs\nholonomic",
                 "holonomic-holonomic": "holonomic vs\nholonomic"}
"""Tick labels: intruder vs defender."""


def _values(rows, key):
    return np.array([np.nan if r.get(key) is None else float(r[key]) for r in rows])


@S.styled("page")
def holonomic_figure(data: dict, *, size: S.FigureSize) -> Figure:
    """Two panels: the errors against omega (log-log, with the predicted slope -1), and
    the four pairings' p2* and percentage(inf).

    Parameters
    ----------
    data : dict
        The study as JSON data (``convergence``, ``omegas``, ``pairings``,
        ``capture_radius_coefficient``, ``params``).
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default ``page``).

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = new_figure(figsize=size.figsize(0.42 * size.width))
    a_conv, a_pair = fig.subplots(1, 2, gridspec_kw={"width_ratios": (1.0, 1.25)})
    rows, omegas = data["convergence"], np.asarray(data["omegas"], float)
    for field, label, marker, colour in ERRORS:
        scale = 0.01 if field == "percentage_inf" else 1.0
        err = np.abs(_values(rows, f"error.{READING}.{field}")) * scale
        slope = data["slopes"].get(f"{READING}.{field}")
        tail = "" if slope is None else f" (slope {slope:.3f})"
        a_conv.loglog(omegas, err, "-" + marker, ms=4, color=colour, label=label + tail)
    a_conv.loglog(omegas, data["capture_radius_coefficient"] / omegas, ":", color="k",
                  lw=1.0, label="predicted $\\pi\\nu / ((1-\\nu)\\,\\omega)$, slope $-1$")
    lo, hi = a_conv.get_ylim()
    a_conv.set_ylim(lo / 30.0, hi)  # room for the legend below the lines
    a_conv.set_xlabel("$\\omega_A = \\omega_D$ (rad / time)")
    a_conv.set_ylabel("|Dubins $-$ holonomic|")
    a_conv.set_title("convergence to the holonomic game", fontsize=S.fs("text"))
    a_conv.grid(alpha=0.3, which="both")
    a_conv.legend(loc="lower left", fontsize=S.fs("tiny"))

    pairs = data["pairings"]
    x = np.arange(len(pairs))
    w = 0.38
    bars = ((f"{READING}.p2", 100.0, "$100\\,p_2^*$ (capture after a capture)", S.DEFENDER),
            (f"{READING}.percentage_inf", 1.0, "percentage($\\infty$)", S.INTRUDER))
    for k, (key, scale, label, colour) in enumerate(bars):
        vals = _values(pairs, key) * scale
        b = a_pair.bar(x + (k - 0.5) * w, vals, w, color=colour, label=label)
        a_pair.bar_label(b, labels=[f"{v:.1f}" for v in vals], fontsize=S.fs("tiny"),
                         padding=1)
    a_pair.set_xticks(x, [PAIRING_LABEL.get(p["pairing"], p["pairing"]) for p in pairs],
                      fontsize=S.fs("small"))
    a_pair.set_ylim(0, 105)
    a_pair.set_ylabel("% (head-on reading)")
    p = data["params"]
    a_pair.set_title(f"intruder vs defender at $\\omega_A$ = {p['omega_A']:g}, "
                     f"$\\omega_D$ = {p['omega_D']:g}", fontsize=S.fs("text"))
    a_pair.legend(loc="upper left", fontsize=S.fs("tiny"))
    a_pair.grid(alpha=0.3, axis="y")
    fig.suptitle("What the turning constraints cost (holonomic: no turn constraint)")
    return fig
