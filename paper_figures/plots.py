"""Reusable drawing functions for the paper figures and the CLI's ``--plot`` options.

Everything here draws result objects of the toolkit (Dubins paths, dominance boundaries,
simulations, Monte Carlo results); nothing recomputes the mathematics. Frames are the ones
of the objects drawn (global, target at the origin, unless a caller transforms the vertices
for display: a rotation or a translation of a drawn polygon is a change of frame, not a new
computation).

:func:`simulation_figure` and :func:`montecarlo_figure` make the figures of the CLI's
``simulate --plot`` and ``montecarlo --plot``; the CLI saves them.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch, PathPatch, Wedge
from matplotlib.path import Path as MplPath
from matplotlib.ticker import StrMethodFormatter

from paper_figures import style as S
from paper_figures.canvas import new_figure
from paper_figures.label_placement import queue_labels, settle

__all__ = [
    "draw_agent",
    "draw_arena",
    "draw_montecarlo",
    "draw_path",
    "draw_region",
    "draw_simulation",
    "montecarlo_figure",
    "region_polylines",
    "rotate",
    "simulation_figure",
    "simulation_key",
]


# ------------------------------------------------------------------------------ geometry


def rotate(xy, angle: float) -> np.ndarray:
    """Rotate points (..., 2) about the origin by ``angle`` (rad, counter-clockwise)."""
    c, s = math.cos(angle), math.sin(angle)
    xy = np.asarray(xy, dtype=float)
    return np.stack([c * xy[..., 0] - s * xy[..., 1], s * xy[..., 0] + c * xy[..., 1]], -1)


def region_polylines(boundary, shift=(0.0, 0.0), angle: float = 0.0) -> list[np.ndarray]:
    """The loops of a :class:`reach.sets.dominance.DominanceBoundary` as vertex arrays.

    ``shift`` is added first, then the points are rotated by ``angle``: the change of frame
    from the head-on local frame (engagement on the +x axis) to the global one.
    """
    return [rotate(lp.vertices + np.asarray(shift, float), angle) for lp in boundary.loops]


# ------------------------------------------------------------------------------ drawing


def draw_arena(ax, params, *, tsr_fill: bool = False, labels: bool = True, lw: float = 1.0):
    """Target disk (green) and the TSR boundary circle r_T + rho_T (brown), global frame.

    Returns the legend handles (target, TSR boundary).
    """
    if tsr_fill:
        ax.add_patch(Circle((0, 0), params.r_spawn, facecolor=S.TSR_FILL, edgecolor="none",
                            zorder=0))
    tgt = ax.add_patch(Circle((0, 0), params.r_T, facecolor=S.TARGET_FILL,
                              edgecolor=S.TARGET_EDGE, lw=0.8 * lw, zorder=1,
                              label="target $r_T$" if labels else None))
    tsr = ax.add_patch(Circle((0, 0), params.r_spawn, facecolor="none", edgecolor=S.TSR_EDGE,
                              lw=lw, zorder=1,
                              label="TSR boundary $r_T+\\rho_T$" if labels else None))
    return tgt, tsr


def draw_region(ax, polylines: Sequence[np.ndarray], *, label: str | None = "$\\mathcal{C}$",
                fill: str = S.C_FILL, edge: str = S.C_EDGE, lw: float = 0.9,
                alpha: float | None = 0.85, zorder: float = 3):
    """Fill a region bounded by closed loops (outer counter-clockwise, holes clockwise).

    The loops form one compound path, so holes stay empty (non-zero winding); loops of
    fewer than three vertices are skipped. ``alpha`` None: opaque. Returns the patch, or
    None when no loop is left (nothing is drawn).
    """
    verts, codes = [], []
    for p in polylines:
        p = np.asarray(p, float)
        if len(p) < 3:
            continue
        verts.extend(p.tolist() + [p[0].tolist()])
        codes.extend([MplPath.MOVETO] + [MplPath.LINETO] * (len(p) - 1) + [MplPath.CLOSEPOLY])
    if not verts:
        return None
    patch = PathPatch(MplPath(verts, codes), facecolor=fill, edgecolor=edge, lw=lw,
                      alpha=alpha, zorder=zorder, label=label)
    ax.add_patch(patch)
    return patch


def draw_agent(ax, xy, heading: float | None, color: str, *, arrow: float = 1.5,
               marker: str = "o", size: float = 4.0, label: str | None = None,
               zorder: float = 6, hollow: bool = False):
    """A dot at ``xy`` with a heading arrow of length ``arrow`` (data units)."""
    x, y = float(xy[0]), float(xy[1])
    h = ax.plot([x], [y], marker, ms=size, color=color, zorder=zorder, label=label,
                mfc="white" if hollow else color, mew=0.9, ls="none")[0]
    if heading is not None and arrow > 0:
        tip = (x + arrow * math.cos(heading), y + arrow * math.sin(heading))
        ax.annotate("", xy=tip, xytext=(x, y), zorder=zorder,
                    arrowprops=dict(arrowstyle="-|>", color=color, lw=0.9,
                                    mutation_scale=7, shrinkA=0, shrinkB=0))
    return h


def draw_path(ax, path, *, step: float = 0.02, **kw):
    """Plot a :class:`reach.dubins.DubinsPath` (sampled exactly every ``step``)."""
    pts = path.sample(step) if path.length > 0 else np.array([path.start])
    return ax.plot(pts[:, 0], pts[:, 1], **kw)[0]


def turning_circles(ax, config, radius: float, **kw):
    """Both turning circles of a configuration (x, y, heading), dashed by default."""
    x, y, h = (float(v) for v in config)
    kw = {"fill": False, "ls": (0, (3, 2)), "lw": 0.6, "color": "0.45", **kw}
    for side in (1.0, -1.0):
        c = (x - side * radius * math.sin(h), y + side * radius * math.cos(h))
        ax.add_patch(Circle(c, radius, **kw))


def arc_circle(ax, config, radius: float, kind: str, **kw):
    """The turning circle an arc of ``kind`` ('L' or 'R') starting at ``config`` runs on."""
    x, y, h = (float(v) for v in config)
    side = 1.0 if kind == "L" else -1.0
    c = (x - side * radius * math.sin(h), y + side * radius * math.cos(h))
    kw = {"fill": False, "ls": (0, (3, 2)), "lw": 0.6, "color": "0.45", **kw}
    ax.add_patch(Circle(c, radius, **kw))


def guarding_wedges(ax, intervals, radius: float, width: float, **kw):
    """Draw guarding-arc intervals (lo, hi) in radians as a ring segment at ``radius``."""
    out = []
    for lo, hi in intervals:
        out.append(ax.add_patch(Wedge((0, 0), radius + width / 2, math.degrees(lo),
                                      math.degrees(hi), width=width, **kw)))
    return out


# ------------------------------------------------------------------------------ simulation


def _pieces_xy(pieces, step):
    pts = [p.path.sample(step)[:, :2] if p.path.length > 0 else np.array([p.path.start[:2]])
           for p in pieces]
    return np.concatenate(pts) if pts else np.empty((0, 2))


def draw_simulation(ax, sim, *, label_games: int = 3, legend_games: int = 6,
                    step: float = 0.05, legend: bool = True, title: bool = True,
                    key: bool = True):
    """Trajectories of a :class:`reach.game.Simulation` (global frame).

    One colour per game (:data:`paper_figures.style.GAME_COLOURS`, colour-blind safe,
    cycled): the defender's path solid, the intruder's dashed; the target and the TSR
    boundary; markers for the defender's start, each intruder's appearance, the engagement
    (defender filled, intruder hollow), the capture and the breach, and time labels t_0
    (intruder appears), t_A* (engagement), t_cap (capture) or t_b (breach) for the first
    ``label_games`` games. ``legend``: the games below the axes; ``key``: the marker kinds,
    target and TSR in that legend too (:func:`simulation_key`; a caller drawing several
    panels may give one key for all). The labels are placed by
    :func:`paper_figures.label_placement.settle`, which the caller runs once the figure is
    complete, clear of each other, of the markers and of any other text in the axes.
    """
    p = sim.params
    draw_arena(ax, p, labels=False)
    lim = p.r_spawn * 1.2
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    labels, marks, curves = [], [], []
    handles = []
    for rad in (p.r_T, p.r_spawn):  # sampled as densely as the paths
        ring = np.linspace(0, 2 * math.pi, int(2 * math.pi * rad / step) + 1)
        curves.append(np.column_stack([rad * np.cos(ring), rad * np.sin(ring)]))
    for g in sim.games:
        i = g.index
        c = S.GAME_COLOURS[i % len(S.GAME_COLOURS)]
        d_xy = _pieces_xy(g.defender, step)
        a_xy = _pieces_xy(g.intruder, step)
        curves += [d_xy, a_xy]
        hd = ax.plot(d_xy[:, 0], d_xy[:, 1], color=c, lw=1.2, zorder=4)[0]
        ha = ax.plot(a_xy[:, 0], a_xy[:, 1], color=c, lw=1.0, ls=S.INTRUDER_DASH, zorder=4)[0]
        if i < legend_games:
            handles.append((hd, ha, f"game {i + 1}: {g.outcome}"))
        spawn = g.intruder[0].path.start[:2]
        ax.plot(*spawn, "v", color=c, ms=3.5, zorder=5)
        marks.append(spawn)
        out = math.atan2(spawn[1], spawn[0])
        if i == 0:
            d0 = g.defender[0].path.start
            draw_agent(ax, d0[:2], d0[2], c, arrow=2.5, size=3.5)
            marks.append(d0[:2])
        if g.outcome == "capture":
            xe = g.defender[0].at(g.t_engage)
            ax.plot(*xe[:2], "o", color=c, ms=3, zorder=5)
            xa = g.intruder[0].at(g.t_engage)
            ax.plot(*xa[:2], "o", color=c, ms=3, mfc="white", zorder=5)
            xc = g.x_end
            ax.plot(*xc, "*", color=c, ms=6, zorder=6, mec="k", mew=0.3)
            marks += [xe[:2], xa[:2], xc]
        else:
            xb = g.intruder[-1].at(g.intruder[-1].t1)[:2]
            ax.plot(*xb, "X", color=c, ms=4.5, zorder=6, mec="k", mew=0.3)
            marks.append(xb)
        if i >= label_games:
            continue
        if i == 0:
            labels.append((d0[:2], f"$t_0={g.t_appear:.2f}$", c, -math.pi / 2))
        labels.append((spawn, f"$t_0={g.t_appear:.2f}$", c, out))
        if g.outcome == "capture":
            labels.append((xe[:2], f"$t_A^*={g.t_engage:.2f}$", c, out + math.pi / 2))
            labels.append((xc, f"$t_{{\\rm cap}}={g.t_end:.2f}$", c, out - math.pi / 2))
        else:
            labels.append((xb, f"$t_b={g.t_end:.2f}$", c, out + math.pi))
    queue_labels(ax, labels, avoid=marks, curves=curves)
    if legend and handles:
        hs: list = [(hd, ha) for hd, ha, _ in handles]
        ls = [t for _, _, t in handles]
        n = len(sim.games)
        if n > legend_games:
            ls[-1] += f" (+{n - legend_games} more)"
        if key:
            kh, kl = simulation_key(sim.outcomes)
            hs, ls = hs + kh, ls + kl
        head = "per game: defender solid, intruder dashed"
        notes = [f"times of games 1-{label_games}" if n > label_games > 0 else "",
                 f"colours repeat after {len(S.GAME_COLOURS)}"
                 if n > len(S.GAME_COLOURS) else ""]
        if any(notes):
            head += "\n(" + "; ".join(x for x in notes if x) + ")"
        ax.legend(hs, ls, handler_map={tuple: HandlerTuple(ndivide=None, pad=0.3)},
                  loc="upper center", bbox_to_anchor=(0.5, -0.15),
                  ncol=2 if key or len(hs) > 3 else 3, fontsize=6, handlelength=2.6,
                  borderaxespad=0.0, columnspacing=1.0,
                  title=head, title_fontsize=6)
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    if title:
        ax.set_title(f"{S.READING_LABEL.get(sim.reading, sim.reading)}")


def simulation_key(outcomes=("capture", "breach")) -> tuple[list, list[str]]:
    """Legend handles and labels of the marks :func:`draw_simulation` draws (neutral grey):
    the target, the TSR boundary and each marker kind with the time it labels.

    ``outcomes``: the game outcomes drawn; the engagement and capture marks are listed only
    with a ``"capture"``, the breach mark only with a ``"breach"``.
    """
    k = S.KEY_GREY
    rows = [
        (Patch(fc=S.TARGET_FILL, ec=S.TARGET_EDGE, lw=0.6), "target $r_T$", None),
        (Line2D([], [], color=S.TSR_EDGE), "TSR boundary $r_T+\\rho_T$", None),
        (Line2D([], [], marker="o", color=k, ms=3.5, ls="none"), "defender start", None),
        (Line2D([], [], marker="v", color=k, ms=3.5, ls="none"), "intruder appears ($t_0$)",
         None),
        ((Line2D([], [], marker="o", color=k, ms=3, ls="none"),
          Line2D([], [], marker="o", color=k, mfc="white", ms=3, ls="none")),
         "engagement ($t_A^*$): defender, intruder", "capture"),
        (Line2D([], [], marker="*", color=k, mec="k", mew=0.3, ms=6, ls="none"),
         "capture ($t_{\\rm cap}$)", "capture"),
        (Line2D([], [], marker="X", color=k, mec="k", mew=0.3, ms=4.5, ls="none"),
         "breach ($t_b$)", "breach"),
    ]
    kept = [(h, lab) for h, lab, need in rows if need is None or need in set(outcomes)]
    return [h for h, _ in kept], [lab for _, lab in kept]


def simulation_figure(sim) -> Figure:
    """One column figure of the trajectories of ``sim`` (a Simulation)."""
    fig = new_figure(figsize=(S.SINGLE, S.SINGLE + 0.85))
    draw_simulation(fig.subplots(), sim)
    settle(fig)
    return fig


# ------------------------------------------------------------------------------ Monte Carlo


def draw_montecarlo(ax, mc, *, legend: bool = True, title: bool = True, max_trials: int = 500,
                    log_n: bool = False, band: bool = False):
    """Capture percentage vs number of arrivals of a :class:`MonteCarloResult`.

    Grey: each trial (up to ``max_trials``); magenta: empirical mean; cyan: theory
    percentage(n); dashed: percentage(inf). ``log_n``: a logarithmic n axis (the first
    games, where the curves move, get room); ``band``: the mean +- 2 standard errors.
    """
    pct = np.asarray(mc.percentage)
    trials, n_arr = pct.shape
    n = np.arange(1, n_arr + 1)
    segs = [np.column_stack([n, row]) for row in pct[:max_trials]]
    ax.add_collection(LineCollection(segs, colors=S.MC_TRIAL, lw=0.35, alpha=0.6, zorder=1,
                                     label=f"trials ({trials})"))
    if band:
        se = np.asarray(mc.stderr)
        ax.fill_between(n, mc.empirical_mean - 2 * se, mc.empirical_mean + 2 * se,
                        color=S.MC_MEAN, alpha=0.25, lw=0, zorder=2,
                        label="mean $\\pm$ 2 standard errors")
    ax.plot(n, mc.empirical_mean, color=S.MC_MEAN, lw=1.3, zorder=3, label="empirical mean")
    ax.plot(n, mc.theory, color=S.MC_THEORY, lw=1.1, ls=(0, (4, 1.5)), zorder=4,
            label="theory percentage($n$)")
    ax.axhline(mc.percentage_inf, color="k", lw=0.8, ls="--", zorder=2,
               label=f"percentage($\\infty$) = {mc.percentage_inf:.2f} %")
    if log_n and n_arr > 1:
        ax.set_xscale("log")
        ax.xaxis.set_major_formatter(StrMethodFormatter("{x:g}"))  # 1, 10, 100, not 10^k
    ax.set_xlim(1, max(n_arr, 2))
    ax.set_ylim(-3, 103)
    ax.set_xlabel("number of arrivals $n$")
    ax.set_ylabel("capture percentage (%)")
    if legend:
        # keep the legend off the curves: they settle near percentage(inf)
        ax.legend(loc="lower right" if mc.percentage_inf > 50 else "upper right", fontsize=6)
    if title:
        ax.set_title(f"{S.READING_LABEL.get(mc.reading, mc.reading)}\n"
                     f"$p_1^*={mc.p1:.3f}$, $p_2^*={mc.p2:.3f}$; {mc.mode} mode")
    if mc.violations:
        ax.text(0.02, 0.03, f"{mc.violations} game(s) flagged by the simulator's checks",
                transform=ax.transAxes, fontsize=6, color="0.25", va="bottom")


def montecarlo_figure(mc) -> Figure:
    """One column figure of a :class:`MonteCarloResult` (:func:`draw_montecarlo`): a
    logarithmic n axis, the mean's 2-standard-error band, and the run's inputs below."""
    fig = new_figure(figsize=(S.SINGLE, 3.0), layout="constrained")
    draw_montecarlo(fig.subplots(), mc, log_n=True, band=True)
    p = mc.params
    fig.supxlabel(f"{mc.trials} trials x {mc.arrivals} arrivals, seed {mc.seed}; $r_T$={p.r_T:g}, "
                  f"$\\rho_T$={p.rho_T:g}, $\\rho_A$={p.rho_A:g}, $\\nu$={p.nu:g}, "
                  f"$\\omega_A$={p.omega_A:g}, $\\omega_D$={p.omega_D:g}", fontsize=6)
    return fig

