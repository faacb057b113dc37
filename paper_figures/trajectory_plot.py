"""Trajectories of a played sequence of games: Fig. 8 and ``simulate --plot``.

:func:`draw_simulation` draws a :class:`reach.game.Simulation` (global
frame, target at the origin) into an axes; :func:`simulation_figure` makes the one-panel
figure of ``simulate --plot``, which the CLI saves. Nothing is recomputed: the paths are the
simulation's, the circles and arcs the analysis's (:class:`reach.game.ReadingResult`), a
guarding arc only turned into the frame of the defender state it belongs to.

One colour per game from :data:`paper_figures.style.GAME_COLOURS` (colour-blind safe); games
beyond the palette are drawn in light grey, so that no colour stands for two games. The
defender's path is solid, the intruder's dashed. Time labels (t_0 when an intruder appears,
t_A* at the engagement, t_cap at the capture, t_b at the breach) are queued for
:func:`paper_figures.label_placement.settle`, which places them clear of each other, of
the markers and of the drawn curves once the figure is complete.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from matplotlib.figure import Figure
from matplotlib.legend_handler import HandlerTuple
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from paper_figures import style as S
from paper_figures.canvas import fit_height, new_figure
from paper_figures.label_placement import queue_labels, settle
from paper_figures.plots import draw_agent, draw_arena, guarding_wedges
from reach.dubins import wrap_angles

__all__ = ["HEAD", "OTHER_GAMES", "draw_simulation", "game_colour", "games_legend",
           "simulation_figure", "simulation_key"]

OTHER_GAMES = "0.72"  #: grey of the games beyond the palette
LIMIT = 1.3  # view half-width in TSR radii: room for the labels outside the TSR circle
ARC_WIDTH = 1.2  # radial width (length) of a guarding arc's ring outside the TSR circle
SAME_STATE = 1e-6  # a defender state and an arc's state agree to this (length, rad)
RD_STYLE = dict(fill=False, ls=(0, (1, 1.5)), lw=0.7, color="0.35")
CAPTURE_STYLE = dict(fill=False, ls=(0, (5, 3)), lw=0.6, color="0.35")


def game_colour(index: int) -> str:
    """The colour of game ``index`` (from 0): the palette's, grey beyond it."""
    return S.GAME_COLOURS[index] if index < len(S.GAME_COLOURS) else OTHER_GAMES


def _pieces_xy(pieces, step):
    pts = [p.path.sample(step)[:, :2] if p.path.length > 0 else np.array([p.path.start[:2]])
           for p in pieces]
    return np.concatenate(pts) if pts else np.empty((0, 2))


def _arc_in_frame(arc, state) -> list[tuple[float, float]] | None:
    """The intervals of ``arc`` (a GuardingArc of the state ``arc.xi_D``) for the defender
    state ``state`` (x, y, heading), which must be that state turned about the target centre,
    possibly mirrored in the x axis; None when it is neither."""
    xa, ya, ha = arc.xi_D
    x, y, h = state
    if abs(math.hypot(x, y) - math.hypot(xa, ya)) > SAME_STATE * max(1.0, math.hypot(x, y)):
        return None
    for sign in (1.0, -1.0):  # turned, or mirrored then turned
        turn = math.atan2(y, x) - math.atan2(sign * ya, xa)
        if abs(float(wrap_angles(h - sign * ha - turn))) <= SAME_STATE:
            ivs = [(lo, hi) if sign > 0 else (-hi, -lo) for lo, hi in arc.intervals]
            return [(a + turn, b + turn) for a, b in ivs]
    return None


def draw_simulation(ax, sim, *, label_games: int = 3, step: float = 0.05,
                    title: bool = True, circles: bool = True, arcs: bool = False,
                    paper: Mapping[tuple[int, str], float] | None = None) -> dict:
    """Trajectories of a :class:`reach.game.Simulation` (global frame).

    Parameters
    ----------
    ax : Axes
        Where to draw.
    sim : Simulation
        The games.
    label_games : int
        Time labels for the first this many games.
    step : float
        Sampling step of the paths (length).
    title : bool
        Title the axes with the reading.
    circles : bool
        Draw the circle of radius r_D* and the capture circle of the analysis.
    arcs : bool
        Draw, outside the TSR circle, the guarding arc of the defender's state on the
        capture circle after each capture of the labelled games that has a next game (the
        arrival angles from which the next intruder can still be met), in the colour of the
        capture's game, one ring per game.
    paper : Mapping of (int, str) to float, optional
        Times printed in the paper's figure, by (game index, event), event one of
        ``t_appear``, ``t_engage``, ``t_end``: a label whose time differs from it by more
        than its printed precision gets a dagger.

    Returns
    -------
    dict
        What was drawn, for the legend: ``games`` (one (defender line, intruder line,
        label) per coloured game), ``others`` (the number of grey games), ``flagged``
        (the labels marked with a dagger, with the paper's value), ``circles``, ``arcs``.
    """
    p = sim.params
    res = sim.analysis
    paper = {} if paper is None else paper
    draw_arena(ax, p, labels=False)
    lim = p.r_spawn * LIMIT
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    labels, marks, curves = [], [], []
    out = {"games": [], "others": 0, "flagged": [], "circles": False, "arcs": False}
    for rad in (p.r_T, p.r_spawn):  # sampled as densely as the paths
        ring = np.linspace(0, 2 * math.pi, int(2 * math.pi * rad / step) + 1)
        curves.append(np.column_stack([rad * np.cos(ring), rad * np.sin(ring)]))
    if circles and res is not None and res.r_D is not None:
        ax.add_patch(Circle((0, 0), res.r_D, zorder=2, **RD_STYLE))
        out["circles"] = True
        rc = None if res.capture is None else res.capture.capture_circle_radius
        if rc is not None:
            ax.add_patch(Circle((0, 0), rc, zorder=2, **CAPTURE_STYLE))

    def label(g, event, xy, text, c, direction):
        want = paper.get((g.index, event))
        t = getattr(g, event)
        if want is not None and abs(t - want) > 0.005 + 1e-9:
            text = text[:-1] + "^{\\dagger}$"
            out["flagged"].append((text, want))
        labels.append((xy, text, c, direction))

    for g in sim.games:
        i = g.index
        c = game_colour(i)
        d_xy = _pieces_xy(g.defender, step)
        a_xy = _pieces_xy(g.intruder, step)
        curves += [d_xy, a_xy]
        z = 4 if i < len(S.GAME_COLOURS) else 3
        hd = ax.plot(d_xy[:, 0], d_xy[:, 1], color=c, lw=1.2, zorder=z)[0]
        ha = ax.plot(a_xy[:, 0], a_xy[:, 1], color=c, lw=1.0, ls=S.INTRUDER_DASH, zorder=z)[0]
        if i < len(S.GAME_COLOURS):
            out["games"].append((hd, ha, f"game {i + 1}: {g.outcome}"))
        else:
            out["others"] += 1
        spawn = g.intruder[0].path.start[:2]
        ax.plot(*spawn, "v", color=c, ms=3.5, zorder=5)
        marks.append(spawn)
        outward = math.atan2(spawn[1], spawn[0])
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
            if (arcs and i < label_games and i + 1 < len(sim.games) and res is not None
                    and res.arc_capture is not None):
                state = g.defender[-1].at(g.t_end)
                ivs = _arc_in_frame(res.arc_capture, tuple(float(v) for v in state))
                if ivs:  # one ring per game, outwards: arcs of successive games overlap
                    ring = p.r_spawn + (1.5 * i + 1.0) * ARC_WIDTH
                    guarding_wedges(ax, ivs, ring, ARC_WIDTH, facecolor=c, edgecolor="none",
                                    alpha=0.7, zorder=3)
                    out["arcs"] = True
        else:
            xb = g.intruder[-1].at(g.intruder[-1].t1)[:2]
            ax.plot(*xb, "X", color=c, ms=4.5, zorder=6, mec="k", mew=0.3)
            marks.append(xb)
        if i >= label_games:
            continue
        if i == 0:
            label(g, "t_appear", d0[:2], f"$t_0={g.t_appear:.2f}$", c, -math.pi / 2)
        label(g, "t_appear", spawn, f"$t_0={g.t_appear:.2f}$", c, outward)
        if g.outcome == "capture":
            label(g, "t_engage", xe[:2], f"$t_A^*={g.t_engage:.2f}$", c, outward + math.pi / 2)
            label(g, "t_end", xc, f"$t_{{\\rm cap}}={g.t_end:.2f}$", c, outward - math.pi / 2)
        else:
            label(g, "t_end", xb, f"$t_b={g.t_end:.2f}$", c, outward + math.pi)
    queue_labels(ax, labels, avoid=marks, curves=curves)
    ax.set_xlabel("$x$ (length units)")
    ax.set_ylabel("$y$ (length units)")
    if title:
        ax.set_title(f"{S.READING_LABEL.get(sim.reading, sim.reading)}")
    return out


def simulation_key(outcomes=("capture", "breach"), *, circles: bool = False,
                   arcs: bool = False) -> tuple[list, list[str]]:
    """Legend handles and labels of the marks :func:`draw_simulation` draws (neutral grey):
    the target, the TSR boundary, each marker kind with the time it labels, and (when drawn)
    the r_D* and capture circles and the guarding arcs.

    Parameters
    ----------
    outcomes : iterable of str
        The game outcomes drawn; the engagement and capture marks are listed only with a
        ``"capture"``, the breach mark only with a ``"breach"``.
    circles, arcs : bool
        Whether the circles and the guarding arcs were drawn.

    Returns
    -------
    handles : list
        Legend handles.
    labels : list of str
        Their labels.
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
    if circles:
        rows.append((Line2D([], [], color=RD_STYLE["color"], ls=RD_STYLE["ls"],
                            lw=RD_STYLE["lw"]), "circle of radius $r_D^*$", None))
        rows.append((Line2D([], [], color=CAPTURE_STYLE["color"], ls=CAPTURE_STYLE["ls"],
                            lw=CAPTURE_STYLE["lw"]), "capture circle", "capture"))
    if arcs:
        rows.append((Patch(fc=k, alpha=0.55, ec="none"),
                     "guarding arc after a capture", "capture"))
    kept = [(h, lab) for h, lab, need in rows if need is None or need in set(outcomes)]
    return [h for h, _ in kept], [lab for _, lab in kept]


def games_legend(target, drawn: dict, *, key: tuple[list, list[str]] | None = None,
                 loc: str = "outside lower center", ncol: int = 2, title: str | None = None,
                 **kw):
    """The legend of the games of one or more :func:`draw_simulation` calls.

    Parameters
    ----------
    target : Figure or Axes
        Where the legend goes.
    drawn : dict
        What :func:`draw_simulation` returned (the games of its first panel name the
        colours).
    key : (handles, labels), optional
        The marker key (:func:`simulation_key`) appended after the games.
    loc, ncol, title, **kw
        Passed to ``legend``.

    Returns
    -------
    Legend
        The legend.
    """
    hs: list = [(hd, ha) for hd, ha, _ in drawn["games"]]
    ls = [t for _, _, t in drawn["games"]]
    if drawn["others"]:
        hs.append(Line2D([], [], color=OTHER_GAMES, lw=1.2))
        n0 = len(S.GAME_COLOURS)
        ls.append(f"games {n0 + 1}-{n0 + drawn['others']} (grey)")
    if key is not None:
        hs, ls = hs + key[0], ls + key[1]
    leg = target.legend(hs, ls, handler_map={tuple: HandlerTuple(ndivide=None, pad=0.3)},
                        loc=loc, ncol=ncol, handlelength=2.6, columnspacing=1.0,
                        title=title, title_fontsize=S.fs("small"), **kw)
    leg.get_title().set_multialignment("center")
    return leg


HEAD = "per game: defender solid, intruder dashed; times in the paper's time units"


@S.styled("column")
def simulation_figure(sim, *, size: S.FigureSize) -> Figure:
    """One figure of the trajectories of ``sim`` (a Simulation), as ``simulate --plot``
    saves it: the games, the r_D* and capture circles, the guarding arcs after captures.

    Parameters
    ----------
    sim : Simulation
        The games.
    size : str or FigureSize, optional
        A size of :data:`paper_figures.style.SIZES` (default ``column``).

    Returns
    -------
    Figure
        The figure.
    """
    fig = new_figure(figsize=size.figsize(size.width + 1.6))
    ax = fig.subplots()
    drawn = draw_simulation(ax, sim, arcs=True)
    n = len(sim.games)
    notes = [f"time labels for games 1-3 of {n}" if n > 3 else "",
             "rings outside the TSR: the arrivals the next intruder can be met from"
             if drawn["arcs"] else ""]
    head = "\n".join([HEAD.replace("; times", ";\ntimes")] + [x for x in notes if x])
    games_legend(fig, drawn, key=simulation_key(sim.outcomes, circles=drawn["circles"],
                                                arcs=drawn["arcs"]), title=head,
                 ncol=size.columns(2), fontsize=S.fs("small"))
    fit_height(fig)
    settle(fig)
    return fig
