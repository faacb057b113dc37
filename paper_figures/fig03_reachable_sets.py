"""Fig. 3: reachable sets R(xi_A, T) of the intruder, with the OCP ground truth.

Two panels of sets with one start and horizon T; in each panel one of nu_A, omega_A varies
(it labels the curves) and the other is fixed (it is in the title). The paper's caption: T = 5,
left nu_A = 0.9 and omega_A = 1, 1.5, 2; right omega_A = 1 and nu_A = 0.9, 0.6, 0.3 (the
inputs are computed in :mod:`experiments.studies.figure_inputs`). Curves: the exact closed-form
boundary (:func:`reach.sets.reachable.reachable_boundary`, CS/CC families, holes included),
global frame, each set filled with a tint of its colour (the larger sets under the smaller).
Near the start's heading the outer boundaries of one panel nearly coincide (every turn rate
reaches about nu_A T straight ahead); the curves are drawn widest first, so that each stays
visible as a band of its own colour, and the panel says so. A second row enlarges the
neighbourhood of the start (the grey box above), where the horns of the slow-turning sets
and the start meet.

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
from matplotlib.patches import Rectangle
from matplotlib.ticker import MultipleLocator
from numpy.typing import NDArray

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from paper_figures.plots import draw_region
from reach.sets import ReachableBoundary

__all__ = ["NAME", "SIZE", "OCPFrontCheck", "caption", "draw"]

NAME = "fig03_reachable_sets"
SIZE = "column"  #: natural size (:data:`paper_figures.style.SIZES`)
VIEW = ((-4.9, 4.9), (-3.6, 5.0))  # the whole sets (length)
ZOOM = ((-1.7, 1.7), (-1.15, 1.75))  # the start's neighbourhood, enlarged in the second row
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


Sets = Sequence[tuple[ReachableBoundary, OCPFrontCheck]]


def _curves(ax, sets: Sets, *, markers: bool) -> None:
    """The sets' fills and boundaries (and with ``markers`` the OCP check) into ``ax``."""
    by_rate = len({b.speed for b, _ in sets}) == 1  # the turn rate varies
    for b, _ in sorted(sets, key=lambda bc: -bc[0].area):  # larger fills under smaller
        k = next(i for i, (bb, _) in enumerate(sets) if bb is b)
        draw_region(ax, b.polylines, label=None, fill=S.tint(COLORS[k], 0.8), edge="none",
                    alpha=0.55, zorder=1 + 0.1 * k)
    for k, ((b, check), color) in enumerate(zip(sets, COLORS, strict=False)):
        lab = f"$\\omega_A={b.turn_rate:g}$" if by_rate else f"$\\nu_A={b.speed:g}$"
        for j, v in enumerate(b.polylines):
            c = np.vstack([v, v[:1]])
            ax.plot(c[:, 0], c[:, 1], color=color, lw=WIDTHS[k], label=lab if j == 0 else None,
                    zorder=3 + 0.1 * k, solid_capstyle="butt")
        if markers:
            ax.plot(check.points[:, 0], check.points[:, 1], "o", ms=2.6, mfc="white",
                    mec=color, mew=0.7, zorder=5)
    b = sets[0][0]
    ax.plot(*b.start[:2], "^", color="k", mec="white", mew=0.4, ms=4, zorder=6, ls="none",
            label="start (heading up)" if markers else None)
    ax.set_aspect("equal")


def _panel(ax, sets: Sets) -> str:
    """Draw one panel of whole sets; returns its title (the fixed parameter and T)."""
    by_rate = len({b.speed for b, _ in sets}) == 1
    _curves(ax, sets, markers=True)
    worst = max((float(c.abs_error.max()) for _, c in sets if len(c.abs_error)), default=0.0)
    failed = sum(c.n_failed for _, c in sets)
    lab = f"OCP $|\\Delta t|\\leq${worst:.0e}" + (f", {failed} failed" if failed else "")
    ax.plot([], [], "o", ms=2.6, mfc="white", mec="k", mew=0.7, label=lab)
    b = sets[0][0]
    if by_rate:  # one speed: every turn rate reaches about nu_A T straight ahead
        ax.annotate(f"nearly one curve: $|\\mathbf{{x}}|\\approx\\nu_A T={b.speed * b.T:g}$",
                    xy=(0.0, b.speed * b.T), xytext=(0, 7), textcoords="offset points",
                    ha="center", va="bottom", fontsize=S.fs("tiny"), color="0.25",
                    arrowprops=dict(arrowstyle="-", lw=0.4, color="0.25", shrinkA=0,
                                    shrinkB=1))
    (x0, x1), (y0, y1) = ZOOM
    ax.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="0.45", lw=0.5,
                           ls=(0, (2, 1)), zorder=7))
    ax.set_xlim(*VIEW[0])
    ax.set_ylim(VIEW[1][0], VIEW[1][1] + 1.2)
    ax.set_xlabel("$x$ (length units)")
    ax.xaxis.set_major_locator(MultipleLocator(2))
    ax.yaxis.set_major_locator(MultipleLocator(2))
    fixed = f"$\\nu_A={b.speed:g}$" if by_rate else f"$\\omega_A={b.turn_rate:g}$"
    return f"{fixed}, $T={b.T:g}$"


@S.styled(SIZE)
def draw(left: Sets, right: Sets, *, size: S.FigureSize) -> Figure:
    """Fig. 3 from two panels of (boundary, OCP check) pairs, at most three sets each.

    Parameters
    ----------
    left, right : sequence of (ReachableBoundary, OCPFrontCheck)
        The sets of each panel (one of nu_A, omega_A varying) and their OCP checks.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    fig = new_figure(figsize=size.figsize(1.3 * size.width))
    subs = fig.subfigures(1, 2, wspace=0.0)
    for sub, sets in zip(subs, (left, right), strict=True):
        ax, zoom = sub.subplots(2, 1, height_ratios=[VIEW[1][1] + 1.2 - VIEW[1][0],
                                                     1.6 * (ZOOM[1][1] - ZOOM[1][0])])
        ax.set_title(_panel(ax, sets))
        ax.set_ylabel("$y$ (length units)")  # on both panels, so that the two get one size
        _curves(zoom, sets, markers=False)
        zoom.set_xlim(*ZOOM[0])
        zoom.set_ylim(*ZOOM[1])
        zoom.set_title("near the start, enlarged")
        zoom.tick_params(labelsize=S.fs("small"))
        for spine in zoom.spines.values():
            spine.set(ls=(0, (2, 1)), color="0.45")
        # under the panels: inside, it would cover the lower fronts
        sub.legend(*ax.get_legend_handles_labels(), loc="outside lower center",
                   ncol=size.columns(2),
                   handlelength=1.6, borderpad=0.25, labelspacing=0.2, columnspacing=0.6,
                   handletextpad=0.4)
    return fit_height(fig)


def caption(left: Sets, right: Sets) -> str:
    """The caption of :func:`draw` for the sets given (plain text)."""
    def describe(sets):
        b = sets[0][0]
        by_rate = len({bb.speed for bb, _ in sets}) == 1
        vary = ", ".join(f"{(bb.turn_rate if by_rate else bb.speed):g}" for bb, _ in sets)
        fixed = f"nu_A = {b.speed:g}" if by_rate else f"omega_A = {b.turn_rate:g}"
        name = "omega_A" if by_rate else "nu_A"
        n = sum(len(c.points) for _, c in sets)
        worst = max((float(c.abs_error.max()) for _, c in sets if len(c.abs_error)),
                    default=float("nan"))
        failed = sum(c.n_failed for _, c in sets)
        return (f"{fixed}, {name} = {vary} (areas "
                + ", ".join(f"{bb.area:.2f}" for bb, _ in sets)
                + f"); {n} OCP solves agree to |t_OCP - T| <= {worst:.1e}"
                + (f", {failed} failed" if failed else ""))

    b = left[0][0]
    return (
        f"Reachable sets R(xi_A, T) of the intruder, T = {b.T:g}, from the start "
        f"({b.start[0]:g}, {b.start[1]:g}) heading {b.start[2]:.4g} rad (global frame, "
        f"lengths in the paper's units). Left: {describe(left)}. Right: {describe(right)}. "
        "Curves: the exact closed-form boundaries (CS and CC families); circles: where the "
        "optimal-control solution (direct collocation) puts the level set t = T at a few "
        "vertices of the straight-line fronts. Lower row: the neighbourhood of the start, "
        "enlarged (dashed box above).\n"
        "Differs from the paper's Fig. 3: the paper draws outlines only, without the "
        "optimal-control check or the enlargement; near the heading the boundaries of the "
        "left panel nearly coincide in both."
    )
