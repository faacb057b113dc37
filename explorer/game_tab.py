"""The explorer's game tab: the sequential game replayed as an animation.

The games are played by :func:`reach.game.simulate` (exact Dubins trajectories,
the paper's Algorithm 1) under the reading drawn in the engagement view, for the paper's
three arrivals, typed arrival angles, or ``n`` angles drawn from a seed as
``dubins-defense simulate --n N --seed S`` draws them. Frame: global, target at the origin;
times with the defender's speed 1; angles in radians.
"""

from __future__ import annotations

import html
import logging

import numpy as np
import panel as pn

from explorer import figures, text
from explorer.callbacks import later
from explorer.scene import kernel_guard
from reach.game import simulate
from reach.params import GameParams

__all__ = ["FRAMES", "PAPER_ARRIVALS", "GameTab", "arrival_angles", "motion"]

LOG = logging.getLogger("explorer")

PAPER_ARRIVALS = "1.1 0.2 -2"  #: the paper's three-intruder example (rad), as ``simulate``
FRAMES = 300  #: animation frames over the whole sequence (shown every 100 ms)


def arrival_angles(typed: str, n: int, seed: int) -> np.ndarray:
    """The arrival angles (rad): ``n`` uniform on [-pi, pi) from ``seed`` when n >= 1 (as
    ``simulate --n N --seed S``), else the typed numbers.

    Parameters
    ----------
    typed : str
        Angles (rad) separated by spaces or commas.
    n : int
        Number of random angles; 0 to use ``typed``.
    seed : int
        Seed of the random angles.

    Returns
    -------
    ndarray
        The angles (rad, global frame).

    Raises
    ------
    ValueError
        One line naming ``--arrivals`` or ``--n``.
    """
    if n < 0:
        raise ValueError(f"--n must be >= 1, got {n}")
    if n >= 1:
        return np.random.default_rng(seed).uniform(-np.pi, np.pi, n)
    words = typed.replace(",", " ").split()
    if not words:
        raise ValueError("--arrivals: give at least one angle (rad), or --n >= 1")
    try:
        phis = np.array([float(w) for w in words])
    except ValueError:
        raise ValueError(f"--arrivals must be numbers, got {typed!r}") from None
    if not np.all(np.isfinite(phis)):
        raise ValueError(f"--arrivals must be finite, got {typed!r}")
    return phis


def motion(pieces, times: np.ndarray) -> np.ndarray:
    """Configurations along consecutive pieces of motion.

    Parameters
    ----------
    pieces : sequence of reach.dubins.Piece
        In time order; each piece holds from its start time until the next one's.
    times : ndarray
        Absolute times (time units).

    Returns
    -------
    ndarray, shape (len(times), 3)
        (x, y, heading), global frame; before the first piece its first pose, after the last
        its last.
    """
    out = np.empty((len(times), 3))
    starts = np.array([p.t0 for p in pieces])
    k = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, len(pieces) - 1)
    for i in np.unique(k):
        sel = k == i
        out[sel] = pieces[i].at(times[sel])
    return out


class GameTab:
    """Controls, figure and outcome table of the game, in one session's page.

    Parameters
    ----------
    explorer : explorer.app.Explorer
        The session's page (its parameters, reading, worker thread and document).
    """

    def __init__(self, explorer) -> None:
        self.explorer = explorer
        self.arrivals = pn.widgets.TextInput(name="arrival angles (rad)", value=PAPER_ARRIVALS,
                                             width=220, css_classes=["arrivals"])
        self.n = pn.widgets.IntInput(name="or n random (0: typed)", value=0, start=0,
                                     width=150)
        self.seed = pn.widgets.IntInput(name="seed", value=0, width=100)
        self.run = pn.widgets.Button(name="Play", button_type="primary", width=100)
        self.player = pn.widgets.Player(start=0, end=FRAMES - 1, value=0, interval=100,
                                        loop_policy="once", width=560, show_value=False,
                                        css_classes=["player"])
        self.status = pn.pane.HTML("", width=700)
        self.command = pn.pane.HTML("", width=700, css_classes=["game-command"])
        self.table = pn.pane.HTML("", width=700)
        self.fig, self.src = figures.game_figure()
        self.sim = None
        self.times = np.zeros(1)
        explorer.watch(self.run, self.play, "clicks", onlychanged=False)
        explorer.watch(self.player, self.on_frame, "value")

    def layout(self) -> pn.viewable.Viewable:
        return pn.Column(pn.Row(self.arrivals, self.n, self.seed, self.run), self.player,
                         self.status, self.command, self.fig, self.table)

    def play(self, _event=None) -> None:
        """Validate the inputs, then play the games on the session's worker."""
        ex = self.explorer
        try:
            params = GameParams(**ex.values())
            phis = arrival_angles(self.arrivals.value, int(self.n.value), int(self.seed.value))
        except ValueError as exc:
            self.status.object = text.message_html(text.error_line(exc), "error")
            return
        reading = ex.reading.value
        self.status.object = text.message_html(
            f"playing {len(phis)} game(s) under the {reading} reading\u2026")
        self.command.object = text.code_html(text.simulate_command(
            params, reading, self.arrivals.value, int(self.n.value), int(self.seed.value)),
            "font-size:11px")
        ex.worker.submit(self.compute, params, phis, reading, int(self.seed.value))

    def compute(self, params, phis, reading, seed) -> None:
        try:
            with kernel_guard():
                sim = simulate(phis, params, reading, seed=seed)
        except Exception as exc:  # one line on the page, the traceback in the log
            LOG.exception("simulate failed")
            line = text.error_line(exc) if isinstance(exc, ValueError) else (
                f"dubins-defense: internal error: {text.one_line(exc)}")
            later(self.explorer, self.say, text.message_html(line, "error"))
            return
        later(self.explorer, self.show, sim)

    def say(self, html_line: str) -> None:
        """Show ``html_line`` (HTML) as the tab's status."""
        self.status.object = html_line

    def show(self, sim) -> None:
        self.sim = sim
        p = sim.params
        t_end = sim.games[-1].t_end if sim.games else 0.0
        self.times = np.linspace(0.0, t_end, FRAMES)
        self.d_track = motion([q for g in sim.games for q in g.defender], self.times)
        self.a_tracks = [(g, motion(g.intruder, self.times)) for g in sim.games]
        ext = p.r_spawn + 4.0
        self.fig.x_range.update(start=-ext, end=ext)
        self.fig.y_range.update(start=-ext, end=ext)
        self.src["arena"].data = figures.arena_columns(p.r_T, p.r_spawn)
        res = sim.analysis
        cap_r = None if res.capture is None else res.capture.capture_circle_radius
        for key, radius in (("rd_ring", res.r_D), ("capture_ring", cap_r)):
            x, y = figures.circle_xy(radius) if radius is not None else ([], [])
            self.src[key].data = {"x": x, "y": y}
        n_cap = sim.outcomes.count("capture")
        self.status.object = text.message_html(
            f"{len(sim.games)} game(s) under the {sim.reading} reading: {n_cap} capture(s), "
            f"{len(sim.games) - n_cap} breach(es). Pause, step or replay with the player; "
            "dashed: the r_D* circle; dotted: the capture circle.")
        rows = "".join(
            f"<tr><td>{g.index + 1}</td><td>{g.phi:.4f}</td><td><b>{g.outcome}</b></td>"
            f"<td>{g.t_appear:.3f}</td><td>{'' if g.t_engage is None else f'{g.t_engage:.3f}'}"
            f"</td><td>{g.t_end:.3f}</td><td>{html.escape('; '.join(g.violations) or 'none')}"
            "</td></tr>"
            for g in sim.games)
        self.table.object = (
            "<table class='games' style='font-size:13px'><tr><th>game</th><th>phi</th>"
            "<th>outcome</th><th>appears</th><th>engages</th><th>ends</th><th>violations</th>"
            f"</tr>{rows}</table>")
        self.player.value = 0
        self.on_frame()
        self.player.direction = 1  # start playing

    def on_frame(self, _event=None) -> None:
        if self.sim is None:
            return
        k = int(self.player.value)
        t = self.times[k]
        tracks = {"x": [self.d_track[:k + 1, 0]], "y": [self.d_track[:k + 1, 1]],
                  "colour": [figures.AGENT_COLOURS["defender"]]}
        agents = {"x": [self.d_track[k, 0]], "y": [self.d_track[k, 1]],
                  "heading": [self.d_track[k, 2]],
                  "colour": [figures.AGENT_COLOURS["defender"]], "label": ["defender"]}
        caps = {"x": [], "y": []}
        for g, xy in self.a_tracks:
            live = (self.times >= g.t_appear) & (self.times <= min(t, g.t_end))
            if not live.any():
                continue
            tracks["x"].append(xy[live, 0])
            tracks["y"].append(xy[live, 1])
            tracks["colour"].append(figures.AGENT_COLOURS["intruder"])
            if t <= g.t_end:
                agents["x"].append(xy[k, 0])
                agents["y"].append(xy[k, 1])
                agents["heading"].append(xy[k, 2])
                agents["colour"].append(figures.AGENT_COLOURS["intruder"])
                agents["label"].append(f"intruder {g.index + 1}")
            elif g.outcome == "capture":
                caps["x"].append(g.x_end[0])
                caps["y"].append(g.x_end[1])
        self.src["tracks"].data = tracks
        self.src["agents"].data = agents
        self.src["capture"].data = caps
        self.fig.title.text = f"The game (global frame), t = {t:.2f}"
