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
straight meeting point is on the target circle and C reaches into the target. The point of C
farthest from the target is marked too, with the circle of radius rho_hat = r_T + rho_T -
rho_A: Assumption 1 asks max |x| over C <= rho_hat, and the panel says whether the
toolkit's check (:func:`reach.game.check_assumptions`) holds. Where the engagement, the
intruder and the point that fixes r_D* crowd each other (the head-on reading), an inset
enlarges them. The inputs of each panel (:class:`CriticalConfiguration`) are computed in
:mod:`experiments.studies.figure_inputs`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from paper_figures.plots import (
    draw_agent,
    draw_arena,
    draw_path,
    draw_region,
    region_polylines,
    rotate,
)
from reach.dubins import DubinsPath
from reach.game import Check, ReadingResult
from reach.params import GameParams
from reach.sets import ExtremePoint

__all__ = ["NAME", "SIZE", "CriticalConfiguration", "caption", "draw", "draw_critical"]

NAME = "fig05_critical"
SIZE = "page"  #: natural size (:data:`paper_figures.style.SIZES`)
RD_STYLE = dict(fill=False, ls=(0, (4, 2)), lw=0.8, color=S.DEFENDER, alpha=0.8)
RHO_HAT_STYLE = dict(fill=False, ls=(0, (1, 1.5)), lw=0.8, color=S.TSR_EDGE)
FARTHEST = "#8c510a"  # brown dot: the farthest point of C
CROWDED = 2.0  # an inset when the point that fixes r_D* is this many rho_A from x_D*
INSET_HALF = 4.2  # half-width of the inset's window (length)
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
    farthest : ExtremePoint or None
        The point of C farthest from the target centre (local frame); None when undefined.
    disjoint, max_radius : Check or None
        Assumption 1's checks at this engagement: C misses the target, and max |x| over C
        <= rho_hat (``assumption1_head_on_<reading>_disjoint`` and ``..._max_radius`` of
        :func:`reach.game.check_assumptions`); None when not given.
    """

    result: ReadingResult
    phi: float
    start: tuple[float, float, float]
    path: DubinsPath | None
    closest: ExtremePoint | None
    farthest: ExtremePoint | None = None
    disjoint: Check | None = None
    max_radius: Check | None = None

    def __repr__(self) -> str:
        tau = "-" if self.path is None else f"{self.path.length:.4g}"
        return (f"CriticalConfiguration(reading={self.result.reading!r}, phi={self.phi:g}, "
                f"tau={tau})")


def _scene(ax, panel: CriticalConfiguration, params: GameParams, *, lw: float = 1.0) -> None:
    """The drawing of one panel (also the inset's): C, agents, paths, circles, marks."""
    res, phi, start, path = panel.result, panel.phi, panel.start, panel.path
    r = res.r_D
    ax.add_patch(Circle((0, 0), r, **RD_STYLE))
    if panel.max_radius is not None:
        ax.add_patch(Circle((0, 0), panel.max_radius.rhs, **RHO_HAT_STYLE))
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
    draw_agent(ax, start[:2], start[2], S.DEFENDER, arrow=2.5 * lw, size=3.0, hollow=True)
    draw_agent(ax, xd, phi, S.DEFENDER, arrow=3.0 * lw, size=4.0, zorder=8, head=7 + 2 * lw)
    draw_agent(ax, xa, phi + math.pi, S.INTRUDER, arrow=3.0 * lw, size=4.0, zorder=8,
               head=7 + 2 * lw)
    cp = res.radius.closest_point
    if cp is not None:
        ax.plot(*rotate(cp, phi), "P", color=S.TARGET_EDGE, ms=5, mec="k", mew=0.4, zorder=9)
    if panel.farthest is not None:
        ax.plot(*rotate(panel.farthest.point, phi), "o", color=FARTHEST, ms=3.2, mec="k",
                mew=0.4, zorder=9)


def _inset(ax, panel: CriticalConfiguration, params: GameParams) -> None:
    """An enlarged view of the engagement where the marks crowd each other."""
    res, phi = panel.result, panel.phi
    cp = res.radius.closest_point
    if cp is None or math.dist(cp, (res.r_D, 0.0)) > CROWDED * params.rho_A:
        return
    c = rotate(((res.r_D + 0.5 * params.rho_A + cp[0]) / 2, cp[1] / 2), phi)
    ins = ax.inset_axes([0.02, 0.56, 0.38, 0.38])  # the empty upper left of the arena
    draw_arena(ins, params, labels=False)
    _scene(ins, panel, params, lw=0.45)
    ins.set_xlim(c[0] - INSET_HALF, c[0] + INSET_HALF)
    ins.set_ylim(c[1] - INSET_HALF, c[1] + INSET_HALF)
    ins.set_aspect("equal")
    ins.set_xticks([])
    ins.set_yticks([])
    ins.set_title("enlarged", fontsize=S.fs("small"), pad=2)
    ax.indicate_inset_zoom(ins, edgecolor="0.3", lw=0.6)


def _verdicts(panel: CriticalConfiguration, params: GameParams) -> str:
    """The panel's numbers in words."""
    res, path = panel.result, panel.path
    ok = path.length <= res.t_A
    verdict = "reachable in time" if ok else "not reachable in time"
    rel = "$\\leq$" if ok else "$>$"
    lines = [f"$r_D^*={res.r_D:.2f}$, $t_A^*={res.t_A:.2f}$, $p_1^*={res.p1:.3f}$",
             f"shortest path $\\tau$ = {path.length:.2f} ({path.word}) {rel} $t_A^*$: "
             f"{verdict}"]
    near = panel.closest
    dmin = 0.0 if near.inside else near.distance
    if abs(dmin - params.r_T) <= 1e-6 * params.r_T:
        meets = "touches"
    else:
        meets = "meets" if dmin < params.r_T else "misses"
    line = (f"min$|\\mathbf{{x}}|$ over $\\mathcal{{C}}$ = {dmin:.2f}: "
            f"$\\mathcal{{C}}$ {meets} the target")
    if panel.disjoint is not None:
        line += " (Assumption 1: " + ("holds" if panel.disjoint.holds else "fails") + ")"
    lines.append(line)
    chk = panel.max_radius
    if chk is not None:
        rel = "$\\leq$" if chk.holds else "$>$"
        lines.append(f"max$|\\mathbf{{x}}|$ over $\\mathcal{{C}}$ = {chk.lhs:.2f} {rel} "
                     f"$\\hat\\rho$ = {chk.rhs:.2f} (Assumption 1: "
                     + ("holds" if chk.holds else "fails") + ")")
    return "\n".join(lines)


def draw_critical(ax, panel: CriticalConfiguration, params: GameParams, note_ax=None,
                  note_width: float | None = None) -> None:
    """Draw the critical configuration of one reading into ``ax``.

    Its numbers (r_D*, t_A*, the path length tau, C's distance from the target, Assumption
    1's check, p1*) go into ``note_ax`` (an axes of their own, under ``ax``: they cover
    nothing of the drawing), or, without one, under the x label of ``ax``.

    Parameters
    ----------
    ax : Axes
        The panel.
    panel : CriticalConfiguration
        What it draws.
    params : GameParams
        The game's radii.
    note_ax : Axes, optional
        Where the numbers go.
    note_width : float, optional
        Width (inches) the numbers must fit; their lines are broken to it.
    """
    res = panel.result
    draw_arena(ax, params, labels=False)
    ax.set_xlim(*XLIM)
    ax.set_ylim(*YLIM)
    ax.set_aspect("equal")
    ax.set_title(S.READING_LABEL[res.reading])
    if res.r_D is None:
        ax.text(0.5, 0.5, "r_D* undefined:\n" + "\n".join(res.notes), transform=ax.transAxes,
                ha="center", va="center", fontsize=S.fs("note"))
        return
    _scene(ax, panel, params)
    _inset(ax, panel, params)
    txt = _verdicts(panel, params)
    if note_width is not None:
        txt = S.wrap(txt, S.chars(note_width))
    ax.set_xlabel("$x$ (length units)")
    if note_ax is None:
        ax.annotate(txt, xy=(0.5, 0.0), xycoords=ax.xaxis.label, xytext=(0, -4),
                    textcoords="offset points", ha="center", va="top",
                    fontsize=S.fs("note"), linespacing=1.3)
    else:
        note_ax.text(0.5, 1.0, txt, transform=note_ax.transAxes, ha="center", va="top",
                     fontsize=S.fs("note"), linespacing=1.3,
                     bbox=dict(boxstyle="square,pad=0.3", fc="white", ec="0.6", lw=0.4))
    ax.set_xticks([-10, 0, 10, 20])
    ax.set_yticks([-10, 0, 10, 20, 30])


@S.styled(SIZE)
def draw(panels: Sequence[CriticalConfiguration], params: GameParams, *,
         size: S.FigureSize) -> Figure:
    """Fig. 5: one panel per reading (one under another at column width).

    Parameters
    ----------
    panels : sequence of CriticalConfiguration
        One per reading.
    params : GameParams
        The game's radii.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    n = len(panels)
    if size.narrow:
        fig = new_figure(figsize=size.figsize(4.6 * n + 1.6))
        axes = fig.subplots(2 * n, 1, height_ratios=[1.0, 0.22] * n)
        pairs = [(axes[2 * k], axes[2 * k + 1]) for k in range(n)]
    else:
        fig = new_figure(figsize=size.figsize(5.6))
        axes = fig.subplots(2, n, squeeze=False, height_ratios=[1.0, 0.18])
        pairs = list(zip(axes[0], axes[1], strict=True))
    for (ax, note), panel in zip(pairs, panels, strict=True):
        note.axis("off")
        draw_critical(ax, panel, params, note_ax=note,
                      note_width=0.95 * size.width / (1 if size.narrow else n))
        if size.narrow or ax is pairs[0][0]:
            ax.set_ylabel("$y$ (length units)")
    handles = [
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=4,
               label="defender at $\\xi_D^*$ (heading out)"),
        Line2D([], [], marker="o", color=S.DEFENDER, mfc="white", mew=0.9, ls="none", ms=3,
               label="defender's start (centre, heading 0)"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (1, 1.2)), lw=1.3,
               label="defender's shortest path to $\\xi_D^*$"),
        Line2D([], [], color=S.DEFENDER, ls=RD_STYLE["ls"], lw=RD_STYLE["lw"],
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
        Line2D([], [], color=S.TSR_EDGE, ls=RHO_HAT_STYLE["ls"], lw=RHO_HAT_STYLE["lw"],
               label="$\\hat\\rho=r_T+\\rho_T-\\rho_A$ (Assumption 1)"),
        Line2D([], [], marker="P", color=S.TARGET_EDGE, ls="none", ms=5, mec="k", mew=0.4,
               label="point that fixes $r_D^*$ (on the target circle)"),
        Line2D([], [], marker="o", color=FARTHEST, ls="none", ms=3.2, mec="k", mew=0.4,
               label="farthest point of $\\mathcal{C}$"),
    ]
    fig.legend(handles=handles, loc="outside lower center",
               ncol=size.columns(1 if size.narrow else 3))
    return fit_height(fig)


def caption(panels: Sequence[CriticalConfiguration], params: GameParams) -> str:
    """The caption of :func:`draw` for ``panels`` (plain text)."""
    parts = []
    for pn in panels:
        res = pn.result
        if res.r_D is None:
            parts.append(f"{res.reading}: r_D* undefined")
            continue
        txt = (f"{res.reading} reading: r_D* = {res.r_D:.2f}, t_A* = {res.t_A:.2f}, the "
               f"shortest path {pn.path.word} of length {pn.path.length:.2f} "
               + ("<=" if pn.path.length <= res.t_A else ">") + f" t_A*, p1* = {res.p1:.3f}")
        if pn.disjoint is not None:
            txt += (f"; min |x| over C = {pn.disjoint.lhs:.2f} against r_T = "
                    f"{pn.disjoint.rhs:.2f} (Assumption 1's C misses the target: "
                    + ("holds" if pn.disjoint.holds else "fails") + ")")
        if pn.max_radius is not None:
            txt += (f"; max |x| over C = {pn.max_radius.lhs:.2f} against rho_hat = "
                    f"{pn.max_radius.rhs:.2f} (Assumption 1's max |x| <= rho_hat: "
                    + ("holds" if pn.max_radius.holds else "fails") + ")")
        parts.append(txt)
    phi = panels[0].phi
    return (
        f"The critical configuration at t_A* for the paper's first arrival (phi = {phi:g} "
        "rad), the defender starting at the target centre heading 0 (global frame, lengths "
        "in the paper's units), one panel per reading of r_D*. Drawn: the defender at the "
        "engagement pose, the intruder at r_D* + rho_A with its sensing disk, its radial "
        "path from the arrival point, the intruder's dominance region C, the circle of "
        "radius r_D*, the defender's shortest Dubins path to the engagement pose (dotted), "
        "the point that fixes r_D* and the point of C farthest from the target, with the "
        "circle rho_hat = r_T + rho_T - rho_A of Assumption 1. " + "; ".join(parts) + ".\n"
        "Differs from the paper's Fig. 5: the paper draws one configuration without saying "
        "which reading; the pointwise reading's C reaches beyond rho_hat, which the paper's "
        "Assumption 1 excludes, and under it the engagement is not reachable in time."
    )
