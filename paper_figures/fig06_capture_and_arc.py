"""Fig. 6: the capture point (left) and a guarding arc (right), one row per reading of r_D*.

Left, head-on local frame (target centre at the origin, engagement on the +x axis): C at the
engagement at t_A* (the analysis's boundary), the capture point x_cap that solves the
intruder's problem (:func:`reach.game.capture.capture_point`, the counter-clockwise one, filled
star) and its mirror image (hollow star), the defender's heading psi_cap on arrival (arrow),
both agents' free-heading shortest paths from the engagement to x_cap
(:func:`reach.dubins.path_to_point`) and the capture circle of radius |x_cap| (dashed).

Right: the guarding arc theta_G(r_cap, theta_cap) of the defender state the analysis uses for
p2* (``ReadingResult.arc_capture``, :func:`reach.game.guarding.guarding_arc`): the defender
sits on the capture circle at (r_cap, 0) with heading -theta_cap (local frame), and theta_G
is the set of arrival angles phi it can still meet head-on in time. Arrival angles are where
intruders appear, on the TSR boundary circle r_T + rho_T (paper, Section "Defender
Strategy"), so the arc is drawn in magenta on that circle, the defender's state on the
(dashed) capture circle; its end angles L and U (``GuardingArc.end_angles``) in yellow and
dark green, labelled outside the circle.

When the capture point is not unique (the pointwise reading with the paper's parameters:
|theta_G| = 0 on a whole stretch of the boundary, p2* = 0) there is no single defender state
whose arc could be drawn: the row is one wide panel showing C in the arena, the candidates on
which |theta_G| takes its minimum (``CapturePoint.minimizers``) as dots, and beside it why
no arc is drawn. The view of a capture panel is fitted to C. Each row is headed with its
reading; the numbers of each panel are written under its x label, so no text box covers the
drawing, and the x_cap label is placed clear of the curves
(:mod:`paper_figures.label_placement`). The paths to x_cap (:class:`CapturePaths`) are
computed in :mod:`experiments.studies.figure_inputs`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from paper_figures.label_placement import queue_labels, settle
from paper_figures.plots import draw_agent, draw_arena, draw_path, draw_region, guarding_wedges
from reach.dubins import DubinsPath
from reach.game import Analysis, ReadingResult
from reach.params import GameParams

__all__ = ["NAME", "SIZE", "CapturePaths", "caption", "draw", "draw_arc", "draw_capture"]

NAME = "fig06_capture_and_arc"
SIZE = "page"  #: natural size (:data:`paper_figures.style.SIZES`)
VIEW = (26.0, 15.0)  # width, height (length) of the left panel's view
FIT_MARGIN = 1.5  # room (length) around C in a view fitted to it
VIEW_SHIFT = 2.5  # the view's centre right of C's (length): room for the x_cap label
ARC_WIDTH = 2.0  # radial width (length) of the guarding-arc ring on the TSR boundary
LABEL_GAP = 3.0  # points between the ring's outer edge and an L / U label
ARC_MARGIN = 9.0  # room (length) beyond the TSR boundary in the right panel, for L and U
MINIMIZER = "#e69f00"  # orange (Okabe-Ito): the tied candidates of a non-unique x_cap


@dataclass(frozen=True)
class CapturePaths:
    """Both agents' free-heading shortest paths from the engagement to x_cap (local frame).

    Attributes
    ----------
    defender : DubinsPath
        From (r_D*, 0, 0), turning radius R_D.
    intruder : DubinsPath
        From (r_D* + rho_A, 0, pi), turning radius R_A.
    """

    defender: DubinsPath
    intruder: DubinsPath


def _view(ax, res: ReadingResult, aspect: float | None) -> None:
    """Limits of a left panel: C centred, height VIEW[1], width ``aspect`` * height; with
    ``aspect`` None, fitted to C's extent plus FIT_MARGIN."""
    v = res.boundary.vertices()
    if aspect is None:
        m = FIT_MARGIN
        ax.set_xlim(v[:, 0].min() - m, v[:, 0].max() + m)
        h = max(abs(v[:, 1].min()), abs(v[:, 1].max())) + m
        ax.set_ylim(-h, h)
        return
    xc = 0.5 * (v[:, 0].min() + v[:, 0].max()) + VIEW_SHIFT
    H = VIEW[1]
    ax.set_xlim(xc - aspect * H / 2, xc + aspect * H / 2)
    ax.set_ylim(-H / 2, H / 2)


def _under(ax, text: str) -> None:
    """``text`` under the x label of ``ax`` (numbers that must cover nothing)."""
    ax.annotate(text, xy=(0.5, 0.0), xycoords=ax.xaxis.label, xytext=(0, -2),
                textcoords="offset points", ha="center", va="top", fontsize=S.fs("note"),
                linespacing=1.25, annotation_clip=False)


def draw_capture(ax, res: ReadingResult, params: GameParams,
                 paths: CapturePaths | None, *, aspect: float | None = None) -> None:
    """Left panel: C at t_A*, x_cap, its mirror and psi_cap (local frame).

    ``paths`` are drawn when the capture point is unique (else they are None). ``aspect``:
    width / height of the view (default that of VIEW; None when the capture point is not
    unique: the view is fitted to C); a non-unique capture point marks the minimizing
    candidates instead and says so under the panel. The x_cap label is queued for
    :func:`paper_figures.label_placement.settle`.

    Parameters
    ----------
    ax : Axes
        The panel.
    res : ReadingResult
        The reading's analysis (C, r_D*, the capture point).
    params : GameParams
        The game's radii.
    paths : CapturePaths or None
        Both agents' paths to x_cap.
    aspect : float, optional
        Width / height of the view.
    """
    if res.boundary is None or res.capture is None:  # nothing to draw: say why, no axes
        ax.set_axis_off()
        ax.text(0.5, 0.5, f"{S.READING_LABEL.get(res.reading, res.reading)}: undefined:\n"
                + "\n".join(res.notes), transform=ax.transAxes, ha="center", va="center",
                fontsize=S.fs("small"))
        return
    draw_arena(ax, params, labels=False)
    ax.set_aspect("equal")
    cap = res.capture
    if cap.point is None:
        aspect = None
    elif aspect is None:
        aspect = VIEW[0] / VIEW[1]
    _view(ax, res, aspect)
    draw_region(ax, [lp.vertices for lp in res.boundary.loops], lw=0.8)
    r = res.r_D
    xi_A = (r + params.rho_A, 0.0, math.pi)
    ax.set_xlabel("$x$ (length units)", labelpad=1)
    ax.set_ylabel("$y$", labelpad=1)
    if cap.point is None:
        if cap.minimizers:
            m = np.asarray(cap.minimizers, float)
            ax.plot(m[:, 0], m[:, 1], "o", ms=1.6, color=MINIMIZER, mew=0, zorder=6)
        ax.set_title(f"$\\mathcal{{C}}$ at $t_A^*$ ($r_D^*={r:.2f}$): no unique "
                     "$\\mathbf{x}_{\\rm cap}$")
        lines = [f"$|\\theta_G|={cap.guarding_measure:.3g}$ rad (so $p_2^*={res.p2:.3g}$) on "
                 f"the {len(cap.minimizers)} marked candidates"]
        rng = cap.ranges
        if rng:
            r_lo, r_hi = rng["capture_circle_radius"]
            lines.append(
                f"over them $|\\mathbf{{x}}_{{\\rm cap}}|\\in[{r_lo:.2f}, "
                f"{r_hi:.2f}]$, $t_{{\\rm cap}}-t_A^*\\in"
                f"[{rng['capture_time'][0]:.2f}, {rng['capture_time'][1]:.2f}]$")
        _under(ax, "\n".join(lines))
    else:
        d = draw_path(ax, paths.defender, color=S.DEFENDER, lw=1.0, ls=(0, (3, 1.5)), zorder=5)
        i = draw_path(ax, paths.intruder, color=S.INTRUDER, lw=1.0, ls=(0, (3, 1.5)), zorder=5)
        ring = np.linspace(0, 2 * math.pi, 721)
        rc = cap.capture_circle_radius
        circle = np.column_stack([rc * np.cos(ring), rc * np.sin(ring)])
        ax.add_patch(Circle((0, 0), rc, fill=False, ec=S.DEFENDER, lw=0.6,
                            ls=(0, (5, 3)), zorder=2))
        ax.plot(*cap.point, "*", ms=8, color=S.DEFENDER, mec="k", mew=0.4, zorder=9)
        ax.plot(*cap.mirror, "*", ms=8, mfc="white", mec=S.DEFENDER, mew=0.7, zorder=9)
        draw_agent(ax, cap.point, cap.heading, S.DEFENDER, arrow=2.6, size=0, zorder=9)
        tip = (cap.point[0] + 2.6 * math.cos(cap.heading),
               cap.point[1] + 2.6 * math.sin(cap.heading))
        curves = [circle, d.get_xydata(), i.get_xydata(),
                  np.linspace(cap.point, tip, 30)]
        curves += [lp.vertices for lp in res.boundary.loops]
        queue_labels(ax, [(cap.point, "$\\mathbf{x}_{\\rm cap}$, $\\psi_{\\rm cap}$",
                           S.DEFENDER, math.pi / 2)],
                     avoid=[cap.point, cap.mirror, (r, 0.0), xi_A[:2]], curves=curves)
        ax.set_title("$\\mathcal{C}$ at $t_A^*$, the capture point $\\mathbf{x}_{\\rm cap}$")
        _under(ax, f"$r_D^*={r:.2f}$, $|\\mathbf{{x}}_{{\\rm cap}}|={rc:.2f}$, "
                   f"$\\psi_{{\\rm cap}}={cap.heading:.2f}$ rad, "
                   f"$t_{{\\rm cap}}-t_A^*={cap.capture_time:.2f}$\n"
                   f"$|\\theta_G(\\mathbf{{x}}_{{\\rm cap}},\\psi_{{\\rm cap}})|="
                   f"{cap.guarding_measure:.3f}$ rad")
    draw_agent(ax, (r, 0.0), 0.0, S.DEFENDER, arrow=1.8, size=3.5, zorder=8)
    draw_agent(ax, xi_A[:2], math.pi, S.INTRUDER, arrow=0.0, size=3.5, zorder=8)


def _outside(ang: float) -> tuple[str, str]:
    """Text alignment that puts a label at angle ``ang`` (rad) outside a circle."""
    c, s = math.cos(ang), math.sin(ang)
    ha = "left" if c > 0.38 else ("right" if c < -0.38 else "center")
    va = "bottom" if s > 0.38 else ("top" if s < -0.38 else "center")
    return ha, va


def draw_arc(ax, res: ReadingResult, params: GameParams) -> None:
    """Right panel: the guarding arc of the capture-circle defender state (local frame).

    The arc (a set of arrival angles) is drawn on the TSR boundary circle, where intruders
    appear; the defender state sits on the capture circle. Needs a unique capture point.
    """
    draw_arena(ax, params, labels=False)
    R = params.r_spawn
    lim = R + ARC_MARGIN
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    cap, arc = res.capture, res.arc_capture
    ax.add_patch(Circle((0, 0), cap.capture_circle_radius, fill=False, ec=S.DEFENDER, lw=0.6,
                        ls=(0, (5, 3))))
    x, y, h = arc.xi_D
    draw_agent(ax, (x, y), h, S.DEFENDER, arrow=4.5, size=4, zorder=8)
    ax.annotate("$\\xi_D$", xy=(x, y), xytext=(4, -3),
                textcoords="offset points", ha="left", va="top", fontsize=6.5,
                color=S.DEFENDER)
    if arc.intervals:
        guarding_wedges(ax, arc.intervals, R, ARC_WIDTH, facecolor=S.ARC, edgecolor="none",
                        alpha=0.9, zorder=4)
        for lo, hi in (() if arc.is_full else arc.end_angles()):
            for ang, col, name in ((lo, S.ARC_L, "L"), (hi, S.ARC_U, "U")):
                edge = (R + ARC_WIDTH / 2) * math.cos(ang), (R + ARC_WIDTH / 2) * math.sin(ang)
                ax.plot([0, edge[0]], [0, edge[1]], color=col, lw=1.1, zorder=5)
                ha, va = _outside(ang)
                ax.annotate(f"${name}={ang:.2f}$", xy=edge, xytext=(
                    LABEL_GAP * math.cos(ang), LABEL_GAP * math.sin(ang)),
                    textcoords="offset points", color=col, fontsize=6.5, ha=ha, va=va,
                    zorder=6, gid=f"end-angle-{name}")
        summary = f"$|\\theta_G|={arc.measure:.3f}$ rad, $p_2^*={arc.fraction:.3f}$"
    else:
        summary = "$\\theta_G=\\emptyset$: no arrival angle can be met, $p_2^*=0$"
    ax.set_title("guarding arc $\\theta_G(r_{\\rm cap},\\theta_{\\rm cap})$:\n"
                 "arrival angles, on the TSR boundary")
    ax.set_xlabel("$x$ (length units)", labelpad=1)
    _under(ax, summary)


NO_ARC = ("No unique capture point: $|\\theta_G|$ takes its minimum on\n"
          "a whole stretch of the boundary of $\\mathcal{C}$ (the marked\n"
          "candidates), so there is no single defender state\n"
          "on a capture circle, and no guarding arc to draw.")


@S.styled(SIZE)
def draw(analysis: Analysis, paths: Mapping[str, CapturePaths | None], *,
         size: S.FigureSize) -> Figure:
    """Fig. 6: one row per reading of ``analysis``; ``paths`` by reading.

    A reading with a unique capture point gets the capture panel and the arc panel; one
    without gets the capture panel fitted to C, and beside it why no arc is drawn. At column
    width the arc panel goes under the capture panel.

    Parameters
    ----------
    analysis : Analysis
        The analysis under the readings drawn, one row each.
    paths : Mapping of str to CapturePaths or None
        By reading: both agents' paths to x_cap (None where it is not unique).
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default :data:`SIZE`).

    Returns
    -------
    Figure
        The figure.
    """
    p = analysis.params
    n = len(analysis.readings)
    per_row = 2.9 if size.narrow else 2.6
    fig = new_figure(figsize=size.figsize(per_row * n * (2 if size.narrow else 1) + 0.9))
    paired = [res.capture is not None and res.capture.unique
              for res in analysis.readings.values()]
    heights = [1.0 if not size.narrow or two else 0.62 for two in paired]
    rows = fig.subfigures(n, 1, squeeze=False, height_ratios=heights)[:, 0]
    ratios = [VIEW[0] / VIEW[1], 1.0]
    for sub, two, (name, res) in zip(rows, paired, analysis.readings.items(), strict=True):
        if name not in paths:  # the same contract for every reading
            raise KeyError(name)
        sub.suptitle(S.READING_LABEL.get(res.reading, res.reading),
                     fontsize=S.rc_size("axes.titlesize"), fontweight="bold")
        cells = (sub.subfigures(2, 1, height_ratios=[1.0, 0.9 if two else 0.3])
                 if size.narrow else sub.subfigures(1, 2, width_ratios=ratios))
        left = cells[0].subplots()
        draw_capture(left, res, p, paths[name])
        if two:
            draw_arc(cells[1].subplots(), res, p)
        elif res.capture is not None:
            cells[1].text(0.5, 0.5, NO_ARC, ha="center", va="center", fontsize=S.fs("note"),
                          color="0.25", linespacing=1.3)
    handles = [
        Patch(fc=S.TARGET_FILL, ec=S.TARGET_EDGE, lw=0.6, label="target"),
        Line2D([], [], color=S.TSR_EDGE, label="TSR boundary"),
        Patch(fc=S.C_FILL, ec=S.C_EDGE, lw=0.6, label="$\\mathcal{C}$ at $t_A^*$"),
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=3.5,
               label="defender at engagement"),
        Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=3.5,
               label="intruder at engagement"),
        Line2D([], [], marker="*", color=S.DEFENDER, mec="k", mew=0.4, ls="none", ms=7,
               label="$\\mathbf{x}_{\\rm cap}$ (arrow: $\\psi_{\\rm cap}$)"),
        Line2D([], [], marker="*", mfc="white", mec=S.DEFENDER, ls="none", ms=7,
               label="mirror solution"),
        Line2D([], [], marker="o", color=MINIMIZER, mew=0, ls="none", ms=2.5,
               label="tied minimizers of $|\\theta_G|$"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (3, 1.5)),
               label="defender to $\\mathbf{x}_{\\rm cap}$"),
        Line2D([], [], color=S.INTRUDER, ls=(0, (3, 1.5)),
               label="intruder to $\\mathbf{x}_{\\rm cap}$"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (5, 3)), lw=0.6, label="capture circle"),
        Line2D([], [], color=S.ARC, lw=3, label="guarding arc $\\theta_G$"),
        (Line2D([], [], color=S.ARC_L, lw=1.1), Line2D([], [], color=S.ARC_U, lw=1.1)),
    ]
    labels = [h.get_label() for h in handles[:-1]] + ["its end angles $L$, $U$"]
    fig.legend(handles, labels, loc="outside lower center",
               ncol=size.columns(2 if size.narrow else 4),
               handlelength=1.6, columnspacing=1.0,
               handler_map={tuple: HandlerTuple(ndivide=None, pad=0.3)})
    fit_height(fig)
    settle(fig)
    return fig


def caption(analysis: Analysis, paths: Mapping[str, CapturePaths | None]) -> str:
    """The caption of :func:`draw` for ``analysis`` (plain text)."""
    parts = []
    for name, res in analysis.readings.items():
        cap = res.capture
        if res.boundary is None or cap is None:
            parts.append(f"{name}: undefined")
        elif cap.point is None:
            parts.append(
                f"{name} reading (r_D* = {res.r_D:.2f}): no unique capture point, "
                f"|theta_G| = {cap.guarding_measure:.3g} rad on {len(cap.minimizers)} tied "
                f"candidates, so p2* = {res.p2:.3g} and no guarding arc is drawn")
        else:
            arc = res.arc_capture
            parts.append(
                f"{name} reading (r_D* = {res.r_D:.2f}): x_cap at radius "
                f"{cap.capture_circle_radius:.2f}, "
                f"psi_cap = {cap.heading:.2f} rad, {cap.capture_time:.2f} after the "
                f"engagement; guarding arc |theta_G| = {arc.measure:.3f} rad, p2* = "
                f"{arc.fraction:.3f}")
    return (
        "Left: the intruder's dominance region C at the engagement at t_A* (head-on local "
        "frame: target centre at the origin, engagement on the +x axis; lengths in the "
        "paper's units), the capture point x_cap that solves the intruder's problem (filled "
        "star, the counter-clockwise one), its mirror image (hollow star), the defender's "
        "heading psi_cap on arrival (arrow), both agents' shortest paths to x_cap (dashed) "
        "and the capture circle of radius |x_cap|. Right: the guarding arc theta_G of the "
        "defender on the capture circle: the arrival angles on the TSR boundary it can "
        "still meet head-on in time (pink), its end angles L and U. " + "; ".join(parts)
        + ".\n"
        "Differs from the paper's Fig. 6: the paper draws one configuration; here each "
        "reading has its row, and the pointwise reading, whose capture point is not unique, "
        "shows the tied candidates instead of one point."
    )
