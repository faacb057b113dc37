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
which |theta_G| takes its minimum (``CapturePoint.minimizers``) as dots, and the summary in the
panel's title. The numbers of each row are in the panel titles, so no text box covers the
drawing. The paths to x_cap (:class:`CapturePaths`) are computed in
:mod:`experiments.studies.figures`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_agent, draw_arena, draw_path, draw_region, guarding_wedges
from reach.dubins import DubinsPath
from reach.game import Analysis, ReadingResult
from reach.params import GameParams

__all__ = ["NAME", "CapturePaths", "draw", "draw_arc", "draw_capture"]

NAME = "fig06_capture_and_arc"
VIEW = (26.0, 15.0)  # width, height (length) of the left panel's view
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


def _view(ax, res: ReadingResult, aspect: float) -> None:
    """Limits of a left panel: C centred, height VIEW[1], width ``aspect`` * height."""
    v = res.boundary.vertices()
    xc = 0.5 * (v[:, 0].min() + v[:, 0].max())
    H = VIEW[1]
    ax.set_xlim(xc - aspect * H / 2, xc + aspect * H / 2)
    ax.set_ylim(-H / 2, H / 2)


def draw_capture(ax, res: ReadingResult, params: GameParams,
                 paths: CapturePaths | None, *, aspect: float | None = None) -> None:
    """Left panel: C at t_A*, x_cap, its mirror and psi_cap (local frame).

    ``paths`` are drawn when the capture point is unique (else they are None). ``aspect``:
    width / height of the view (default that of VIEW); a non-unique capture point marks the
    minimizing candidates instead and says so in the title.
    """
    if res.boundary is None or res.capture is None:  # nothing to draw: say why, no axes
        ax.set_axis_off()
        ax.text(0.5, 0.5, f"{S.READING_LABEL.get(res.reading, res.reading)}: undefined:\n"
                + "\n".join(res.notes), transform=ax.transAxes, ha="center", va="center",
                fontsize=6)
        return
    draw_arena(ax, params, labels=False)
    ax.set_aspect("equal")
    _view(ax, res, VIEW[0] / VIEW[1] if aspect is None else aspect)
    draw_region(ax, [lp.vertices for lp in res.boundary.loops], lw=0.8)
    r = res.r_D
    xi_A = (r + params.rho_A, 0.0, math.pi)
    cap = res.capture
    head = f"$\\mathcal{{C}}$ at $t_A^*$, $r_D^*={r:.2f}$"
    if cap.point is None:
        if cap.minimizers:
            m = np.asarray(cap.minimizers, float)
            ax.plot(m[:, 0], m[:, 1], "o", ms=1.6, color=MINIMIZER, mew=0, zorder=6)
        lines = [f"{head}: no unique $\\mathbf{{x}}_{{\\rm cap}}$; "
                 f"$|\\theta_G|={cap.guarding_measure:.3g}$ rad (so $p_2^*={res.p2:.3g}$) "
                 f"on the {len(cap.minimizers)} marked candidates"]
        rng = cap.ranges
        if rng:
            r_lo, r_hi = rng["capture_circle_radius"]
            lines.append(
                f"over them $|\\mathbf{{x}}_{{\\rm cap}}|\\in[{r_lo:.2f}, "
                f"{r_hi:.2f}]$, $t_{{\\rm cap}}-t_A^*\\in"
                f"[{rng['capture_time'][0]:.2f}, {rng['capture_time'][1]:.2f}]$: no single "
                "defender state, so no guarding arc to draw")
        ax.set_title("\n".join(lines), fontsize=7)
    else:
        draw_path(ax, paths.defender, color=S.DEFENDER, lw=1.0, ls=(0, (3, 1.5)), zorder=5)
        draw_path(ax, paths.intruder, color=S.INTRUDER, lw=1.0, ls=(0, (3, 1.5)), zorder=5)
        ax.add_patch(Circle((0, 0), cap.capture_circle_radius, fill=False, ec=S.DEFENDER, lw=0.6,
                            ls=(0, (5, 3)), zorder=2))
        ax.plot(*cap.point, "*", ms=8, color=S.DEFENDER, mec="k", mew=0.4, zorder=9)
        ax.plot(*cap.mirror, "*", ms=8, mfc="white", mec=S.DEFENDER, mew=0.7, zorder=9)
        draw_agent(ax, cap.point, cap.heading, S.DEFENDER, arrow=2.6, size=0, zorder=9)
        ax.annotate("$\\mathbf{x}_{\\rm cap}$, $\\psi_{\\rm cap}$", xy=cap.point,
                    xytext=(0, 12), textcoords="offset points", ha="center", fontsize=6.5,
                    color=S.DEFENDER, zorder=10,
                    bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none", alpha=0.8))
        ax.set_title(f"{head}: $|\\mathbf{{x}}_{{\\rm cap}}|={cap.capture_circle_radius:.2f}$, "
                     f"$\\psi_{{\\rm cap}}={cap.heading:.2f}$\n"
                     f"$t_{{\\rm cap}}-t_A^*={cap.capture_time:.2f}$, "
                     f"$|\\theta_G(\\mathbf{{x}}_{{\\rm cap}},\\psi_{{\\rm cap}})|="
                     f"{cap.guarding_measure:.3f}$ rad", fontsize=7)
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
                 f"arrival angles, on the TSR boundary\n{summary}", fontsize=7)


def draw(analysis: Analysis, paths: Mapping[str, CapturePaths | None]) -> Figure:
    """Fig. 6: one row per reading of ``analysis``; ``paths`` by reading.

    A reading with a unique capture point gets the capture panel and the arc panel; one
    without gets one wide capture panel (no single defender state has an arc to draw).
    """
    p = analysis.params
    n = len(analysis.readings)
    fig = new_figure(figsize=(S.DOUBLE, 2.45 * n + 0.45))
    ratios = [VIEW[0] / VIEW[1], 1.0]
    gs = fig.add_gridspec(n, 2, width_ratios=ratios)
    for i, (name, res) in enumerate(analysis.readings.items()):
        paired = res.capture is not None and res.capture.unique
        if paired:
            left = fig.add_subplot(gs[i, 0])
            draw_capture(left, res, p, paths[name])
            right = fig.add_subplot(gs[i, 1])
            draw_arc(right, res, p)
            row = (left, right)
        else:
            if name not in paths:  # the same contract for every reading
                raise KeyError(name)
            left = fig.add_subplot(gs[i, :])
            # both columns and the gap between them (about 2 % of the width)
            draw_capture(left, res, p, None, aspect=sum(ratios) * 1.02)
            row = (left,)
        left.set_ylabel(S.READING_LABEL[res.reading].replace(" (", "\n("), fontsize=7)
        for ax in row:
            ax.tick_params(labelsize=6)
    handles = [
        Patch(fc=S.TARGET_FILL, ec=S.TARGET_EDGE, lw=0.6, label="target"),
        Line2D([], [], color=S.TSR_EDGE, label="TSR boundary"),
        Patch(fc=S.C_FILL, ec=S.C_EDGE, lw=0.6, label="$\\mathcal{C}$ at $t_A^*$"),
        Line2D([], [], marker="o", color=S.DEFENDER, ls="none", ms=3.5,
               label="defender at engagement"),
        Line2D([], [], marker="o", color=S.INTRUDER, ls="none", ms=3.5,
               label="intruder at engagement"),
        Line2D([], [], marker="*", color=S.DEFENDER, mec="k", mew=0.4, ls="none", ms=7,
               label="$\\mathbf{x}_{\\rm cap}$"),
        Line2D([], [], marker="*", mfc="white", mec=S.DEFENDER, ls="none", ms=7,
               label="mirror solution"),
        Line2D([], [], marker="o", color=MINIMIZER, mew=0, ls="none", ms=2.5,
               label="tied minimizers of $|\\theta_G|$"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (3, 1.5)), label="defender to x$_{\\rm cap}$"),
        Line2D([], [], color=S.INTRUDER, ls=(0, (3, 1.5)), label="intruder to x$_{\\rm cap}$"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (5, 3)), lw=0.6, label="capture circle"),
        Line2D([], [], color=S.ARC, lw=3, label="guarding arc $\\theta_G$"),
        Line2D([], [], color=S.ARC_L, lw=1.1, label="$L$"),
        Line2D([], [], color=S.ARC_U, lw=1.1, label="$U$"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=5, fontsize=6,
               handlelength=1.6, columnspacing=1.0)
    return fig
