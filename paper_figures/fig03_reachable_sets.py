"""Fig. 3: reachable sets R(xi_A, T) of the intruder, with the OCP ground truth.

Two panels of sets with one start and horizon T; in each panel one of nu_A, omega_A varies
(it labels the curves) and the other is fixed (it is in the title). The paper's caption: T = 5,
left nu_A = 0.9 and omega_A = 1, 1.5, 2; right omega_A = 1 and nu_A = 0.9, 0.6, 0.3 (the
inputs are computed in :mod:`experiments.studies.figures`). Curves: the exact closed-form
boundary (:func:`reach.sets.reachable.reachable_boundary`, CS/CC families, holes included),
global frame.

Markers: the optimal-control ground truth (:class:`OCPFrontCheck`). At a few vertices on the
CS fronts of each boundary (where the boundary is the level set t = T) the minimum time
t_OCP was solved by collocation, and the marker is where the OCP puts the level set t = T:
the vertex moved along the outward normal by (T - t_OCP) nu_A (on a CS front the time grows
at 1 / nu_A along the normal). A marker on the curve means the OCP agrees; the largest
|t_OCP - T| of each panel is in its legend, with the number of solves that failed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import MultipleLocator
from numpy.typing import NDArray

from paper_figures import style as S
from paper_figures.canvas import new_figure
from reach.sets import ReachableBoundary

__all__ = ["NAME", "OCPFrontCheck", "draw"]

NAME = "fig03_reachable_sets"
# by position in a panel: the set both of the paper's panels share comes first in each
COLORS = ("#3b0f70", "#de4968", "#fca636")
# ... and line widths, widest first and drawn first: where boundaries coincide (the arc of
# radius nu_A T that every turn rate reaches), each stays visible as a band of its own
WIDTHS = (2.2, 1.3, 0.6)


@dataclass(frozen=True, kw_only=True)
class OCPFrontCheck:
    """The OCP ground truth at a few CS-front vertices of one boundary (global frame).

    Attributes
    ----------
    points : ndarray, shape (k, 2)
        Where the OCP puts the level set t = T, one point per converged solve (length).
    abs_error : ndarray, shape (k,)
        |t_OCP - T| of those solves (time).
    n_failed : int
        Solves that did not converge (no marker).
    """

    points: NDArray[np.float64]
    abs_error: NDArray[np.float64]
    n_failed: int

    def __repr__(self) -> str:
        worst = f"{self.abs_error.max():.2e}" if len(self.abs_error) else "-"
        return (f"OCPFrontCheck({len(self.points)} points, max |dt| {worst}, "
                f"{self.n_failed} failed)")


def _panel(ax, sets: Sequence[tuple[ReachableBoundary, OCPFrontCheck]]) -> str:
    """Draw one panel; returns its title (the fixed parameter and T)."""
    by_rate = len({b.speed for b, _ in sets}) == 1  # the turn rate varies
    worst = 0.0
    failed = 0
    for k, ((b, check), color) in enumerate(zip(sets, COLORS, strict=False)):
        lab = f"$\\omega_A={b.turn_rate:g}$" if by_rate else f"$\\nu_A={b.speed:g}$"
        for j, v in enumerate(b.polylines):
            c = np.vstack([v, v[:1]])
            ax.plot(c[:, 0], c[:, 1], color=color, lw=WIDTHS[k], label=lab if j == 0 else None,
                    zorder=3 + 0.1 * k, solid_capstyle="butt")
        failed += check.n_failed
        if len(check.abs_error):
            worst = max(worst, float(check.abs_error.max()))
        ax.plot(check.points[:, 0], check.points[:, 1], "o", ms=2.6, mfc="white", mec=color,
                mew=0.7, zorder=5)
    lab = f"OCP $|\\Delta t|\\leq${worst:.0e}" + (f", {failed} failed" if failed else "")
    ax.plot([], [], "o", ms=2.6, mfc="white", mec="k", mew=0.7, label=lab)
    b = sets[0][0]
    ax.plot(*b.start[:2], "k^", ms=3.5, zorder=6, ls="none", label="start (heading up)")
    ax.set_aspect("equal")
    ax.set_xlabel("$x$")
    ax.xaxis.set_major_locator(MultipleLocator(2))
    ax.yaxis.set_major_locator(MultipleLocator(2))
    fixed = f"$\\nu_A={b.speed:g}$" if by_rate else f"$\\omega_A={b.turn_rate:g}$"
    return f"{fixed}, $T={b.T:g}$"


def draw(left: Sequence[tuple[ReachableBoundary, OCPFrontCheck]],
         right: Sequence[tuple[ReachableBoundary, OCPFrontCheck]]) -> Figure:
    """Fig. 3 from two panels of (boundary, OCP check) pairs, at most three sets each."""
    fig = new_figure(figsize=(S.SINGLE, 2.45))
    subs = fig.subfigures(1, 2, wspace=0.0)
    for sub, sets in zip(subs, (left, right), strict=True):
        ax = sub.subplots()
        ax.set_title(_panel(ax, sets))
        ax.set_xlim(-4.9, 4.9)
        ax.set_ylim(-3.6, 5.0)
        ax.set_ylabel("$y$")  # on both panels, so that the two get the same size
        # under the panel: inside, it would cover the lower fronts
        sub.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncol=2,
                   handlelength=1.6, borderpad=0.25, labelspacing=0.2, columnspacing=0.6,
                   handletextpad=0.4)
    return fig
