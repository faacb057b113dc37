"""Fig. 6: the capture point (left) and a guarding arc (right), one row per reading of r_D*.

Left, head-on local frame (target centre at the origin, engagement on the +x axis): C at the
engagement at t_A* (the analysis's boundary), the capture point x_cap that solves the
intruder's problem (:func:`reach.game.capture.capture_point`, the counter-clockwise one, filled
star) and its mirror image (hollow star), the defender's heading psi_cap on arrival (arrow),
both agents' free-heading shortest paths from the engagement to x_cap
(:func:`reach.dubins.path_to_point`) and the capture circle of radius |x_cap| (dashed).

Right: the guarding arc theta_G of the defender state the analysis uses for p2*: on the
capture circle, (r_cap, 0) with heading -theta_cap in the local frame
(``ReadingResult.arc_capture``, :func:`reach.game.guarding.guarding_arc`). The arc of arrival
angles is drawn in magenta on the TSR boundary circle, where intruders appear; its end
angles L and U (``GuardingArc.end_angles``) in yellow and dark green. When the arc is empty
(the pointwise reading with the paper's parameters: p2* = 0) the panel says so. The paths
to x_cap (:class:`CapturePaths`) are computed in :mod:`experiments.studies.figures`.
"""

from __future__ import annotations

import math
import textwrap
from collections.abc import Mapping
from dataclasses import dataclass

from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.plots import draw_agent, draw_arena, draw_path, draw_region, guarding_wedges
from reach.dubins import DubinsPath
from reach.game import Analysis, ReadingResult
from reach.params import GameParams

__all__ = ["NAME", "CapturePaths", "draw", "draw_arc", "draw_capture"]

NAME = "fig06_capture_and_arc"
VIEW = (26.0, 15.0)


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


def draw_capture(ax, res: ReadingResult, params: GameParams,
                 paths: CapturePaths | None) -> None:
    """Left panel: C at t_A*, x_cap, its mirror and psi_cap (local frame).

    ``paths`` are drawn when the capture point is unique (else they are None).
    """
    draw_arena(ax, params, labels=False)
    ax.set_aspect("equal")
    if res.boundary is None or res.capture is None:
        ax.text(0.5, 0.5, "undefined:\n" + "\n".join(res.notes), transform=ax.transAxes,
                ha="center", va="center", fontsize=6)
        return
    v = res.boundary.vertices()
    xc = 0.5 * (v[:, 0].min() + v[:, 0].max())
    W, H = VIEW
    ax.set_xlim(xc - W / 2, xc + W / 2)
    ax.set_ylim(-H / 2, H / 2)
    draw_region(ax, [lp.vertices for lp in res.boundary.loops], lw=0.8)
    r = res.r_D
    xi_D = (r, 0.0, 0.0)
    xi_A = (r + params.rho_A, 0.0, math.pi)
    cap = res.capture
    if cap.point is None:
        note = cap.note.replace("|theta_G|", "$|\\theta_G|$")
        lines = ["no unique capture point:"] + textwrap.wrap(note, 60)
        for name, (lo, hi) in cap.ranges.items():
            lines.append(f"{name.replace('_', ' ')} over the minimizers: [{lo:.2f}, {hi:.2f}]")
        ax.text(0.02, 0.03, "\n".join(lines), transform=ax.transAxes, fontsize=5.2,
                va="bottom", ha="left", zorder=10,
                bbox=dict(boxstyle="square,pad=0.15", fc="white", ec="0.6", lw=0.4, alpha=0.9))
    else:
        draw_path(ax, paths.defender, color=S.DEFENDER, lw=1.0, ls=(0, (3, 1.5)), zorder=5)
        draw_path(ax, paths.intruder, color=S.INTRUDER, lw=1.0, ls=(0, (3, 1.5)), zorder=5)
        ax.add_patch(Circle((0, 0), cap.radius, fill=False, ec=S.DEFENDER, lw=0.6,
                            ls=(0, (5, 3)), zorder=2))
        ax.plot(*cap.point, "*", ms=8, color=S.DEFENDER, mec="k", mew=0.4, zorder=9)
        ax.plot(*cap.mirror, "*", ms=8, mfc="white", mec=S.DEFENDER, mew=0.7, zorder=9)
        draw_agent(ax, cap.point, cap.heading, S.DEFENDER, arrow=2.6, size=0, zorder=9)
        ax.annotate("$\\mathbf{x}_{\\rm cap}$, $\\psi_{\\rm cap}$", xy=cap.point,
                    xytext=(0, 12), textcoords="offset points", ha="center", fontsize=6.5,
                    color=S.DEFENDER, zorder=10,
                    bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none", alpha=0.8))
        txt = (f"$|\\mathbf{{x}}_{{\\rm cap}}|={cap.radius:.2f}$, "
               f"$\\psi_{{\\rm cap}}={cap.heading:.2f}$\n"
               f"$t_{{\\rm cap}}-t_A^*={cap.capture_time:.2f}$, "
               f"$|\\theta_G|={cap.guarding_measure:.3f}$")
        ax.text(0.02, 0.03, txt, transform=ax.transAxes, fontsize=5.8, va="bottom",
                bbox=dict(boxstyle="square,pad=0.15", fc="white", ec="0.6", lw=0.4,
                          alpha=0.9), zorder=10)
    draw_agent(ax, xi_D[:2], 0.0, S.DEFENDER, arrow=1.8, size=3.5, zorder=8)
    draw_agent(ax, xi_A[:2], math.pi, S.INTRUDER, arrow=0.0, size=3.5, zorder=8)
    ax.set_title(f"$\\mathcal{{C}}$ at $t_A^*$, $r_D^*={r:.2f}$", fontsize=7)


def draw_arc(ax, res: ReadingResult, params: GameParams) -> None:
    """Right panel: the guarding arc of the capture-circle defender state (local frame)."""
    draw_arena(ax, params, labels=False)
    lim = params.r_spawn + 4.5
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    cap = res.capture
    if cap is None or not cap.unique:
        p2 = "undefined" if res.p2 is None else f"{res.p2:.3f}"
        ax.text(0.5, 0.5, "no unique capture point,\nso no single capture-circle state;\n"
                f"$p_2^*$ = {p2} from the\nminimum $|\\theta_G|$", transform=ax.transAxes,
                ha="center", va="center", fontsize=6,
                bbox=dict(boxstyle="square,pad=0.2", fc="white", ec="0.6", lw=0.4, alpha=0.9))
        ax.set_title("guarding arc $\\theta_G$ on the capture circle", fontsize=7)
        return
    arc = res.arc_capture
    ax.add_patch(Circle((0, 0), cap.radius, fill=False, ec=S.DEFENDER, lw=0.6,
                        ls=(0, (5, 3))))
    x, y, h = arc.xi_D
    draw_agent(ax, (x, y), h, S.DEFENDER, arrow=4.5, size=4, zorder=8)
    ax.annotate("$\\mathbf{x}_D,\\psi_D$", xy=(x, y), xytext=(3, 6),
                textcoords="offset points", ha="left", va="bottom", fontsize=6.5,
                color=S.DEFENDER)
    R = params.r_spawn
    if arc.intervals:
        guarding_wedges(ax, arc.intervals, R, 2.0, facecolor=S.ARC, edgecolor="none",
                        alpha=0.9, zorder=4)
        for lo, hi in arc.end_angles():
            if arc.is_full:
                break
            for ang, col, name in ((lo, S.ARC_L, "L"), (hi, S.ARC_U, "U")):
                ax.plot([0, R * math.cos(ang)], [0, R * math.sin(ang)], color=col, lw=1.1,
                        zorder=5)
                ax.text((R + 3.0) * math.cos(ang), (R + 3.0) * math.sin(ang),
                        f"${name}={ang:.2f}$", color=col, fontsize=6.5, ha="center",
                        va="center", zorder=6,
                        bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none",
                                  alpha=0.8))
        txt = f"$|\\theta_G|={arc.measure:.3f}$ rad\n$p_2^*={arc.fraction:.3f}$"
    else:
        txt = "$\\theta_G=\\emptyset$: no arrival\nangle can be met, $p_2^*=0$"
    ax.text(0.02, 0.02, txt, transform=ax.transAxes, fontsize=6, va="bottom",
            bbox=dict(boxstyle="square,pad=0.15", fc="white", ec="0.6", lw=0.4, alpha=0.9))
    ax.set_title("guarding arc $\\theta_G$ on the capture circle", fontsize=7)


def draw(analysis: Analysis, paths: Mapping[str, CapturePaths | None]) -> Figure:
    """Fig. 6: one row per reading of ``analysis``; ``paths`` by reading."""
    p = analysis.params
    n = len(analysis.readings)
    fig = new_figure(figsize=(S.DOUBLE, 2.2 * n + 0.35))
    axes = fig.subplots(n, 2, squeeze=False,
                        gridspec_kw={"width_ratios": [VIEW[0] / VIEW[1], 1.0]})
    for row, (name, res) in zip(axes, analysis.readings.items(), strict=True):
        draw_capture(row[0], res, p, paths[name])
        draw_arc(row[1], res, p)
        row[0].set_ylabel(S.READING_LABEL[res.reading].replace(" (", "\n("), fontsize=7)
        for ax in row:
            ax.tick_params(labelsize=6)
    handles = [
        Line2D([], [], marker="*", color=S.DEFENDER, mec="k", mew=0.4, ls="none", ms=7,
               label="$\\mathbf{x}_{\\rm cap}$"),
        Line2D([], [], marker="*", mfc="white", mec=S.DEFENDER, ls="none", ms=7,
               label="mirror solution"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (3, 1.5)), label="defender to x$_{\\rm cap}$"),
        Line2D([], [], color=S.INTRUDER, ls=(0, (3, 1.5)), label="intruder to x$_{\\rm cap}$"),
        Line2D([], [], color=S.DEFENDER, ls=(0, (5, 3)), lw=0.6, label="capture circle"),
        Line2D([], [], color=S.ARC, lw=3, label="guarding arc $\\theta_G$"),
        Line2D([], [], color=S.ARC_L, lw=1.1, label="$L$"),
        Line2D([], [], color=S.ARC_U, lw=1.1, label="$U$"),
    ]
    fig.legend(handles=handles, loc="outside lower center", ncol=8, fontsize=6,
               handlelength=1.6, columnspacing=1.0)
    return fig
