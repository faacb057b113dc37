"""The figure of a validation of the closed forms against the OCP (``dubins-defense validate``).

Reads a :class:`experiments.studies.validate.ValidationReport`, or the dict it serialises to
(``report_to_json``); recomputes nothing. Left: OCP time against closed-form time for every
converged solve, by kind of case, with the diagonal, and the disk rows (the time to within
eps of a case's point) by their own kinds as crosses; right: the histogram of log10 of the
relative error |t_ocp - t_closed| / t_closed of the point and pose solves and, stacked on
it, of the disk rows, with the 1e-5 target. Times in the report's units. Drawn in the style
of every figure of the toolkit (:mod:`paper_figures.style`, page width); save it at
:data:`VALIDATION_DPI`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from paper_figures import style as S
from paper_figures.canvas import new_figure

__all__ = ["VALIDATION_DPI", "validation_figure"]

VALIDATION_DPI = 120
"""Resolution the validation figure is saved at (dots per inch)."""
ERROR_TARGET = 1e-5  # relative error the OCP is expected to reach (drawn as a red line)
ERROR_FLOOR = 1e-16  # errors below are drawn at this (log scale)
FIGURE_HEIGHT = 0.42  # height / width


def _get(obj: Any, name: str) -> Any:
    """A field of a report object or of its JSON dict (None in the dict stands for NaN)."""
    if isinstance(obj, Mapping):
        v = obj[name]
        return math.nan if v is None else v
    return getattr(obj, name)


def _solves(report: Any) -> list[tuple[str, float, float, bool, float]]:
    """(kind, t_closed, t_ocp, success, rel_err) of every solve, in case order."""
    return [(_get(c, "kind"), _get(x, "t_closed"), _get(x, "t_ocp"), bool(_get(x, "success")),
             _get(x, "rel_err"))
            for c in _get(report, "cases") for x in _get(c, "solves")]


def _disk_rows(report: Any) -> list[tuple[str, float, float, bool, float]]:
    """(disk kind, t_closed, t_ocp, success, rel_err) of every disk row, in case order."""
    out = []
    for c in _get(report, "cases"):
        r = c.get("disk") if isinstance(c, Mapping) else getattr(c, "disk", None)
        if r is not None:
            kind = _get(r, "kind") if isinstance(r, Mapping) else r.spec.kind
            out.append((kind, _get(r, "t_closed"), _get(r, "t_ocp"), bool(_get(r, "success")),
                        _get(r, "rel_err")))
    return out


@S.styled("page")
def validation_figure(report: Any, *, size: S.FigureSize) -> Figure:
    """Closed-form vs OCP time scatter (by kind) and the histogram of log10 relative error.

    Parameters
    ----------
    report : ValidationReport or Mapping
        :class:`experiments.studies.validate.ValidationReport`, or the dict of its
        ``report_to_json``.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default ``page``).

    Returns
    -------
    Figure
        The figure.
    """
    solves = _solves(report)
    fig = new_figure(figsize=(size.width, FIGURE_HEIGHT * size.width), layout="none")
    ax1, ax2 = fig.subplots(1, 2)
    for k in _get(report, "per_kind"):
        xs = [(tc, to) for kind, tc, to, ok, _ in solves if kind == k and ok]
        if xs:
            a = np.array(xs)
            ax1.scatter(a[:, 0], a[:, 1], s=6, label=k)
    disks = _disk_rows(report)
    for k in sorted({kind for kind, *_ in disks}):
        xs = [(tc, to) for kind, tc, to, ok, _ in disks if kind == k and ok]
        if xs:
            a = np.array(xs)
            ax1.scatter(a[:, 0], a[:, 1], s=14, marker="x", linewidths=0.7, label=k)
    lim = max([tc for _, tc, _, _, _ in solves + disks] + [1.0])
    ax1.plot([0, lim], [0, lim], "k-", lw=0.6)
    ax1.set_xlabel("closed-form time")
    ax1.set_ylabel("OCP time")
    ax1.set_title("closed form vs OCP")
    ax1.legend(fontsize=S.fs("small"), markerscale=2)
    def log_errors(rows):
        e = np.array([e for _, _, _, ok, e in rows if ok], dtype=float)
        return np.log10(np.maximum(e[np.isfinite(e)], ERROR_FLOOR))

    errs, derrs = log_errors(solves), log_errors(disks)
    if len(derrs):
        ax2.hist([errs, derrs], bins=60, stacked=True, label=["points and poses", "disk rows"])
    else:
        ax2.hist(errs, bins=60)
    ax2.axvline(math.log10(ERROR_TARGET), color=S.PREVIEW, lw=0.8, label="$10^{-5}$ target")
    ax2.set_xlabel("$\\log_{10}$ relative error $|t_{\\rm OCP}-t_{\\rm closed}|/t_{\\rm closed}$")
    ax2.set_ylabel("solves")
    ax2.yaxis.set_major_locator(MaxNLocator(integer=True))  # counts: whole numbers
    cases = _get(report, "cases")
    twice = sum(len(_get(c, "solves")) == 2 for c in cases)
    why = (f"; {twice} of them solved twice, once per agent" if twice else "")
    ax2.set_title(f"error distribution: {len(errs)} converged solves of {len(solves)}\n"
                  f"({len(cases)} cases{why})"
                  + (f"\n+ {len(derrs)} converged disk rows of {len(disks)}" if disks else ""),
                  fontsize=S.fs("note"))
    ax2.legend(fontsize=S.fs("small"))
    fig.tight_layout()  # once, now: the axes stay where they are when the figure is saved
    return fig
