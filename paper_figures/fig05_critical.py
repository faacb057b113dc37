"""Fig. 5: the critical configuration at t_A*, one panel per reading of r_D*.

Global frame, the paper's first arrival (phi = 1.1 rad) with the defender starting at the
target centre heading 0. Drawn from the analysis (:func:`reach.game.analysis.analyze`): the
defender (blue) at the engagement pose (r_D* e_phi, heading phi), the intruder (red) at
(r_D* + rho_A) e_phi heading in, with its sensing disk; the intruder's radial path from its
arrival point; the intruder's dominance region C at that configuration (the analysis's
boundary, local frame, rotated by phi for display); the circle of radius r_D*; and the
defender's shortest Dubins path to the engagement pose (:func:`reach.dubins.path_to_pose`,
dotted, as in the paper), with its length tau against t_A*. (A Dubins defender cannot wait:
when tau < t_A* it flies a path of exactly t_A* (:mod:`reach.dubins.given_length`); the figure
shows the shortest one, as the paper does.) The point where C comes closest to the target is marked:
under the pointwise reading C touches the target there; under the head-on reading only the
straight meeting point is on the target circle and C reaches into the target. The inputs of
each panel (:class:`CriticalConfiguration`) are computed in :mod:`experiments.studies.figures`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import (
    draw_agent,
    draw_arena,
    draw_path,
    draw_region,
    region_polylines,
    rotate,
)
from reach.dubins import DubinsPath
from reach.game import ReadingResult
from reach.params import GameParams
from reach.sets import ExtremePoint

__all__ = ["NAME", "CriticalConfiguration", "draw", "draw_critical"]

NAME = "fig05_critical"
XLIM = (-13.0, 23.0)  # display window (length units): the target, C and the arrival point
YLIM = (-12.0, 31.5)


@dataclass(frozen=True, kw_only=True)
class CriticalConfiguration:
    """What one panel of Fig. 5 draws: the engagement of one reading on one arrival.

    Attributes
    ----------
    result : ReadingResult
        The analysis under the reading (r_D*, t_A*, C at the engagement, p1*).
    phi : float
        The arrival angle (rad, global frame).
    start : tuple of float
        The defender's start (x, y, heading), global frame.
    path : DubinsPath or None
        The defender's shortest path from ``start`` to the engagement pose (global frame);
        None when r_D* is undefined.
    closest : ExtremePoint or None
        The point of C at the engagement closest to the target centre (local frame),
        refined on the boundary; None when r_D* is undefined.
    """

    result: ReadingResult
    phi: float
    start: tuple[float, float, float]
    path: DubinsPath | None
    closest: ExtremePoint | None

    def __repr__(self) -> str:
        tau = "-" if self.path is None else f"{self.path.length:.4g}"
        return (f"CriticalConfiguration(reading={self.result.reading!r}, phi={self.phi:g}, "
                f"tau={tau})")


def draw_critical(ax, panel: CriticalConfiguration, params: GameParams, note_ax=None) -> None:
    """Draw the critical configuration of one reading into ``ax``.

    Its numbers (r_D*, t_A*, the path length tau, C's distance from the target, p1*) go
    into ``note_ax`` (an axes of their own, under ``ax``: they cover nothing of the
    drawing), or, without one, under the x label of ``ax``.
    """
    res, phi, start, path = panel.result, panel.phi, panel.start, panel.path
    draw_arena(ax, params, labels=False)
    ax.set_xlim(*XLIM)
    ax.set_ylim(*YLIM)
    ax.set_aspect("equal")
    ax.set_title(S.READING_LABEL[res.reading])
    if res.r_D is None:
        ax.text(0.5, 0.5, "r_D* undefined:\n" + "\n".join(res.notes), transform=ax.transAxes,
                ha="center", va="center", fontsize=S.NOTE_SIZE)
        return
    r, tA = res.r_D, res.t_A
    ax.add_patch(Circle((0, 0), r, fill=False, ls=(0, (1, 1.5)), lw=0.6, color="0.35"))
    draw_region(ax, region_polylines(res.boundary, angle=phi), lw=0.8)
    u = (math.cos(phi), math.sin(phi))
    xd = (r * u[0], r * u[1])
    xa = ((r + params.rho_A) * u[0], (r + params.rho_A) * u[1])
    spawn = (params.r_spawn * u[0], params.r_spawn * u[1])
    ax.add_patch(Circle(xa, params.rho_A, fill=False, ec=S.INTRUDER, lw=0.6, ls=(0, (3, 2)),
                        zorder=5))
    ax.plot([spawn[0], xa[0]], [spawn[1], xa[1]], color=S.INTRUDER, lw=0.9, ls=(0, (4, 2)),
            zorder=4)
    ax.plot(*spawn, "v", color=S.INTRUDER, ms=3.5, zorder=5)
    draw_path(ax, path, step=0.05, color=S.DEFENDER, lw=1.3, ls=(0, (1, 1.2)), zorder=6)
    draw_agent(ax, start[:2], start[2], S.DEFENDER, arrow=2.5, size=3.0, hollow=True)
    draw_agent(ax, xd, phi, S.DEFENDER, arrow=3.0, size=4.0, zorder=8)
    draw_agent(ax, xa, phi + math.pi, S.INTRUDER, arrow=3.0, size=4.0, zorder=8)
    cp = res.radius.closest_point
    if cp is not None:
        g = rotate(cp, phi)
        ax.plot(*g, "P", color=S.TARGET_EDGE, ms=5, mec="k", mew=0.4, zorder=9)
    near = panel.closest
    dmin = 0.0 if near.inside else near.distance
    if abs(dmin - params.r_T) <= 1e-6 * params.r_T:
        meets = "touches"
    else:
        meets = "meets" if dmin < params.r_T else "misses"
    ok = path.length <= tA
    verdict = "reachable in time" if ok else "not reachable in time"
    rel = "$\\leq$" if ok else "$>$"
    txt = (f"$r_D^*={r:.2f}$, $t_A^*={tA:.2f}$\n"
           f"shortest path $\\tau$ = {path.length:.2f} ({path.word}) {rel} $t_A^*$: {verdict}\n"
           f"min$|\\mathbf{{x}}|$ over $\\mathcal{{C}}$ = {dmin:.2f}: "
           f"$\\mathcal{{C}}$ {meets} the target\n"
           f"$p_1^*={res.p1:.3f}$")
    ax.set_xlabel("$x$ (length units)")
    if note_ax is None:
        ax.annotate(txt, xy=(0.5, 0.0), xycoords=ax.xaxis.label, xytext=(0, -4),
                    textcoords="offset points", ha="center", va="top",
                    fontsize=S.NOTE_SIZE, linespacing=1.3)
    else:
        note_ax.text(0.5, 1.0, txt, transform=note_ax.transAxes, ha="center", va="top",
                     fontsize=S.NOTE_SIZE, linespacing=1.3,
                     bbox=dict(boxstyle="square,pad=0.3", fc="white", ec="0.6", lw=0.4))
    ax.set_xticks([-10, 0, 10, 20])
    ax.set_yticks([-10, 0, 10, 20, 30])


def draw(panels: Sequence[CriticalConfiguration], params: GameParams) -> Figure:
    """Fig. 5: one panel per reading."""
    fig = new_figure(figsize=(S.DOUBLE, 5.3))
    axes = fig.subplots(2, len(panels), squeeze=False, height_ratios=[1.0, 0.16])
    for ax, note, panel in zip(axes[0], axes[1], panels, strict=True):
        note.axis("off")
        draw_critical(ax, panel, params, note_ax=note)
    axes[0][0].set_ylabel("$y$ (length units)")
    handles = [
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=4,
               label="defender at $\\xi_D^*$ (heading out)"),
        Line2D([], [], marker="o", color=S.DEFENDER, mfc="white", mew=0.9, ls="none", ms=3,
               label="defender's start (centre, heading 0)"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (1, 1.2)), lw=1.3,
               label="defender's shortest path to $\\xi_D^*$"),
        Line2D([], [], color="0.35", ls=(0, (1, 1.5)), lw=0.6,
               label="circle of radius $r_D^*$"),
        Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=4,
               label="intruder at $t_A^*$ (heading in)"),
        Line2D([], [], marker="v", color=S.INTRUDER, ls="none", ms=3.5,
               label="intruder's arrival point"),
        Line2D([], [], color=S.INTRUDER, ls=(0, (4, 2)), label="intruder's radial path"),
        Line2D([], [], color=S.INTRUDER, ls=(0, (3, 2)), lw=0.6, marker="o", ms=7,
               mfc="none", mew=0.6, label="intruder's sensing disk, radius $\\rho_A$"),
        Patch(facecolor=S.C_FILL, edgecolor=S.C_EDGE, label="$\\mathcal{C}(\\xi_A,\\xi_D)$"),
        Patch(facecolor=S.TARGET_FILL, edgecolor=S.TARGET_EDGE, label="target, radius $r_T$"),
        Line2D([], [], color=S.TSR_EDGE, label="TSR boundary, radius $r_T+\\rho_T$"),
        Line2D([], [], marker="P", color=S.TARGET_EDGE, ls="none", ms=5, mec="k", mew=0.4,
               label="point that fixes $r_D^*$ (on the target circle)"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=3)
    return fig
