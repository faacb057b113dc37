"""The explorer's page: inputs, the engagement view, paths, the chain, export.

One :class:`Explorer` per browser session. A parameter change validates the six values
(:class:`reach.params.GameParams`: an invalid one shows the CLI's line and keeps the last
picture), redraws C and the readings' r_D* on the interaction path
(:func:`explorer.scene.quick_scene`, timed and shown on the page), then computes the rest of
each reading (capture point, guarding arcs, the chain) on the session's worker thread once
the changes pause (:data:`DETAILS_DELAY`, so that a slider's drag does not share the cores
with them) and draws it when it arrives, unless a newer change has superseded it. Two threads run
kernels at once only where numba's threading layer allows it (:func:`explorer.scene.kernel_guard`).

Frame of the engagement view: the head-on local frame; lengths in the paper's units.
"""

from __future__ import annotations

import logging
import time
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache, partial
from io import StringIO

import numpy as np
import panel as pn
from bokeh.events import Tap

from explorer import connection, figures, text
from explorer.game_tab import GameTab
from explorer.guaranteed_tab import OnDemand
from explorer.scene import (
    agent_paths,
    engagement_r,
    kernel_guard,
    quick_scene,
    reading_details,
    time_field_grid,
)
from explorer.upload import ParamsUpload, decode_upload
from reach.game.readings import HEAD_ON, PAPER_READINGS
from reach.params import GameParams
from reach.params_toml import MAX_BYTES
from reach.sets.dominance import ResolutionError

__all__ = ["SLIDERS", "Explorer", "build_page"]

LOG = logging.getLogger("explorer")

SLIDERS = {  # name: (label, start, end, step): soft ranges, typed entry goes beyond
    "r_T": ("r_T (target radius)", 1.0, 30.0, 0.5),
    "rho_T": ("rho_T (TSR width)", 1.0, 50.0, 0.5),
    "rho_A": ("rho_A (intruder sensing radius)", 0.5, 20.0, 0.1),
    "nu": ("nu (intruder speed)", 0.05, 0.99, 0.01),
    "omega_A": ("omega_A (intruder turn rate)", 0.1, 5.0, 0.05),
    "omega_D": ("omega_D (defender turn rate)", 0.05, 3.0, 0.05),
}
"""The six parameters' sliders, in the CLI's order."""

HEAT_N = 500  #: points per side of the time-field heatmap

recent_scene = lru_cache(maxsize=64)(quick_scene)
""":func:`explorer.scene.quick_scene` remembered for the last 64 parameter sets (of every
session): sliding back to a value is redrawn at once (the results are never modified)."""
CHAIN_N = 60  #: games on the chain plot
DETAILS_DELAY = 150  #: ms without a change before the details are computed


class Explorer:
    """The page of one session: widgets, figures and the callbacks between them."""

    def __init__(self) -> None:
        self.doc = pn.state.curdoc
        self.worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="explorer")
        self.generation = 0
        self.batch = False
        self.scene = None
        self.details: dict = {}
        self.point: tuple[float, float] | None = None
        self.timings: dict[str, float] = {}
        paper = GameParams.paper().as_dict()
        self.sliders = {
            k: pn.widgets.EditableFloatSlider(name=label, start=lo, end=hi, step=step,
                                              value=paper[k], format="0[.]000",
                                              css_classes=[f"param-{k}"], width=280)
            for k, (label, lo, hi, step) in SLIDERS.items()}
        self.reading = pn.widgets.RadioButtonGroup(name="reading", options=list(PAPER_READINGS),
                                                   value=HEAD_ON, css_classes=["reading"])
        self.heat = pn.widgets.Select(name="time field (heatmap)", value="none",
                                      options=["none", "defender", "intruder", "margin"],
                                      css_classes=["heat"], width=280)
        self.upload = ParamsUpload(css_classes=["upload"], width=280)
        self.download = pn.widgets.FileDownload(callback=self.params_file,
                                                filename="params.toml",
                                                label="Download params.toml", width=280)
        self.message = pn.pane.HTML("", css_classes=["explorer-message"], width=760)
        self.readings = pn.pane.HTML("", css_classes=["readings-pane"], width=760)
        self.paths = pn.pane.HTML("<i>Click a point in the figure to see both agents' "
                                  "shortest paths to it.</i>", css_classes=["paths-pane"],
                                  width=760)
        self.command = pn.pane.HTML("", css_classes=["command"], width=280)
        self.fig, self.src, self.renderers = figures.engagement_figure()
        self.watchers: list = []  # (widget, watcher): undone when the session ends
        self.fig.on_event(Tap, self.on_tap)
        self.chain_fig, self.chain_src = figures.chain_figure()
        self.game = GameTab(self)
        self.on_demand = OnDemand(self)
        for w in self.sliders.values():
            self.watch(w, self.on_change, "value")
        self.watch(self.reading, self.on_change, "value")
        self.watch(self.heat, lambda _e: self.draw_heat(), "value")
        self.watch(self.upload, self.on_upload, "upload")
        pn.state.on_session_destroyed(self.close)
        connection.watch_connection(self.doc)
        connection.register_page(self.doc, self)
        self.redraw()

    def watch(self, widget, callback, *names, onlychanged: bool = True) -> None:
        """``widget.param.watch(callback, names, onlychanged)``, undone by :meth:`close`.

        Parameters
        ----------
        widget : panel widget
            What is watched.
        callback : callable
            Called with the change event.
        *names : str
            The watched parameters.
        onlychanged : bool
            False for a button's ``clicks`` (every click calls, as ``on_click`` does).
        """
        self.watchers.append((widget, widget.param.watch(callback, list(names),
                                                         onlychanged=onlychanged)))

    def close(self, session_context) -> None:
        """The session ended (``session_context``: Bokeh's): stop its G process and its
        worker thread, and undo its watchers. Panel keeps some widgets of every session
        (its registry of JavaScript callbacks holds them); without their watchers they no
        longer hold this page, its figures and their data, which are freed."""
        self.on_demand.cancel("session closed")
        self.generation += 1  # queued work sees it is stale
        self.worker.shutdown(wait=False, cancel_futures=True)
        for widget, watcher in self.watchers:
            widget.param.unwatch(watcher)
        self.watchers.clear()

    # ------------------------------------------------------------------ inputs

    def values(self) -> dict[str, float]:
        """The six values as typed (not yet validated)."""
        return {k: w.value for k, w in self.sliders.items()}

    def params_file(self) -> StringIO:
        """The current parameters as a ``--params`` TOML file (the download)."""
        return StringIO(text.params_toml(GameParams(**self.values())))

    def on_change(self, _event=None) -> None:
        if not self.batch:
            self.redraw()

    def on_upload(self, event) -> None:
        if not event.new:
            return
        try:
            name, size, data = decode_upload(event.new)
            if data is None:  # the browser measured it and did not send it
                raise ValueError(f"--params: {name} has {size} bytes, more than the "
                                 f"{MAX_BYTES} a parameters file may have")
            params = text.params_from_upload(data, name or "upload", GameParams.paper())
        except (ValueError, TypeError) as exc:  # TypeError: a scripted page's odd value
            self.show_error(text.error_line(exc))
            return
        self.batch = True  # one redraw for the six values, none for the mixes in between
        try:
            for k, w in self.sliders.items():
                w.value = getattr(params, k)
        finally:
            self.batch = False
        self.redraw()

    def show_error(self, line: str) -> None:
        """Show one line in the message bar, as text (escaped); the picture stays as it
        was."""
        self.message.object = text.message_html(line, "error")

    # ------------------------------------------------------------------ redraw

    def redraw(self) -> None:
        """Validate, redraw C and the readings (timed), then queue the details."""
        try:
            params = GameParams(**self.values())
        except ValueError as exc:  # the picture, and details on their way to it, stay
            self.show_error(text.error_line(exc))
            return
        self.generation += 1
        gen = self.generation
        t0 = time.perf_counter()
        try:
            with kernel_guard():
                scene = recent_scene(params)
        except ResolutionError as exc:
            self.show_error(text.error_line(exc, cannot_compute=True))
            return
        except Exception as exc:  # never a traceback on the page: one line, logged in full
            LOG.exception("quick redraw failed")
            self.show_error(f"dubins-defense: internal error: {text.one_line(exc)}")
            return
        self.timings["compute C and r_D*"] = time.perf_counter() - t0
        self.scene, self.details = scene, {}
        with pn.io.hold(self.doc):
            self.draw_quick()
            self.draw_heat()
            self.draw_paths()
            self.on_demand.clear()
        self.timings["redraw total"] = time.perf_counter() - t0
        self.message.object = text.message_html(
            f"C and r_D* redrawn in {1000 * self.timings['redraw total']:.0f} ms server time "
            f"(compute {1000 * self.timings['compute C and r_D*']:.0f} ms); capture point, "
            "guarding arcs and chain follow.", "ok")
        self.command.object = text.code_html(text.command_line(params))
        if self.doc is not None:  # after a pause in the changes: a drag is not slowed by it
            self.doc.add_timeout_callback(partial(self.start_details, scene, gen), DETAILS_DELAY)

    def start_details(self, scene, gen: int) -> None:
        if gen == self.generation:
            self.worker.submit(self.compute_details, scene, gen)

    def compute_details(self, scene, gen: int) -> None:
        """On the worker: each reading's pipeline, the selected reading first."""
        order = [self.reading.value] + [r for r in PAPER_READINGS if r != self.reading.value]
        for name in order:
            if gen != self.generation:
                return  # superseded by a newer change
            try:
                with kernel_guard():
                    res = reading_details(scene, name)
            except Exception as exc:  # reported on the page as one line, logged in full
                LOG.exception("details failed")
                self.doc.add_next_tick_callback(partial(
                    self.show_error, f"dubins-defense: internal error: {text.one_line(exc)}"))
                return
            self.doc.add_next_tick_callback(partial(self.apply_detail, gen, name, res))

    def apply_detail(self, gen: int, name: str, res) -> None:
        if gen != self.generation:
            return
        self.details[name] = res
        with pn.io.hold(self.doc):
            self.draw_readings()
            if name == self.reading.value:
                self.draw_capture(res)
            self.draw_chain()

    # ------------------------------------------------------------------ drawing

    def r(self) -> float:
        """The radius of the drawn engagement: the selected reading's r_D* (length)."""
        return engagement_r(self.scene, self.reading.value)

    def extent(self) -> float:
        p = self.scene.params
        return p.r_T + p.rho_T + 4.0

    def draw_quick(self) -> None:
        r = self.r()
        ext = self.extent()
        self.fig.x_range.update(start=-ext, end=ext)
        self.fig.y_range.update(start=-ext, end=ext)
        for key, data in figures.engagement_columns(self.scene, r).items():
            self.src[key].data = data
        for key in ("capture", "capture_circle", "arcs", "arcs2"):
            self.src[key].data = {c: [] for c in self.src[key].data}
        self.draw_readings()
        self.draw_chain()

    def draw_readings(self) -> None:
        self.readings.object = text.readings_table(self.scene.radii, self.details,
                                                   figures.READING_COLOURS)

    def draw_capture(self, res) -> None:
        p = self.scene.params
        cap = res.capture
        if cap is not None and cap.point is not None:
            (x, y), (mx, my) = cap.point, cap.mirror
            self.src["capture"].data = {"x": [x, mx], "y": [y, my],
                                        "label": ["x_cap", "mirror"]}
            cx, cy = figures.circle_xy(cap.capture_circle_radius)
            self.src["capture_circle"].data = {"x": cx, "y": cy}
        for key, arc, radius in (("arcs", res.arc_centre, p.r_spawn + 1.0),
                                 ("arcs2", res.arc_capture, p.r_spawn + 2.5)):
            xs, ys = [], []
            for lo, hi in (() if arc is None else arc.intervals):
                ax, ay = figures.arc_xy(radius, lo, hi)
                xs.append(ax)
                ys.append(ay)
            self.src[key].data = {"x": xs, "y": ys}

    def draw_heat(self) -> None:
        if self.scene is None:
            return
        agent = self.heat.value
        p = self.scene.params
        self.src["arena"].data = figures.arena_columns(p.r_T, p.r_spawn, faint=agent != "none")
        bar = self.renderers["colour_bar"]
        if agent == "none":
            self.src["heat"].data = {"image": [], "x": [], "y": [], "dw": [], "dh": []}
            bar.visible = False
            return
        ext = self.extent()
        t0 = time.perf_counter()
        with kernel_guard():
            grid = time_field_grid(self.scene.params, self.r(), agent, ext, HEAT_N)
        if agent == "margin":  # symmetric colours about C's edge
            grid = np.clip(grid, -20.0, 20.0)
        finite = grid[np.isfinite(grid)]
        lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
        self.renderers["mapper"].update(low=lo, high=hi)
        bar.update(visible=True, title={"defender": "t_D (time)", "intruder": "t_A (time)",
                                        "margin": "t_D - t_A (time)"}[agent])
        self.timings[f"heatmap {HEAT_N}x{HEAT_N}"] = time.perf_counter() - t0
        self.src["heat"].data = {"image": [grid], "x": [-ext], "y": [-ext],
                                 "dw": [2 * ext], "dh": [2 * ext]}

    def on_tap(self, event) -> None:
        self.point = (float(event.x), float(event.y))
        self.draw_paths()

    def draw_paths(self) -> None:
        if self.point is None or self.scene is None:
            return
        try:
            with kernel_guard():
                agents = agent_paths(self.scene.params, self.r(), self.point)
        except ValueError as exc:
            self.show_error(text.error_line(exc))
            return
        paths = {"x": [], "y": [], "colour": [], "label": []}
        cands = {"x": [], "y": [], "colour": [], "label": []}
        for a in agents:
            colour = figures.AGENT_COLOURS[a.agent]
            for c in a.candidates:
                if c.path is None or c.word == a.shortest.word:
                    continue
                xy = c.path.at(np.linspace(0.0, c.length, 200))
                cands["x"].append(xy[:, 0])
                cands["y"].append(xy[:, 1])
                cands["colour"].append(colour)
                cands["label"].append(c.word)
            xy = a.shortest.at(np.linspace(0.0, a.shortest.length, 300))
            paths["x"].append(xy[:, 0])
            paths["y"].append(xy[:, 1])
            paths["colour"].append(colour)
            paths["label"].append(a.shortest.word)
        self.src["paths"].data = paths
        self.src["candidates"].data = cands
        self.src["goal"].data = {"x": [self.point[0]], "y": [self.point[1]]}
        self.paths.object = text.paths_table(self.point, agents)

    def draw_chain(self) -> None:
        for name in PAPER_READINGS:
            res = self.details.get(name)
            curve, limit = (figures.chain_columns(res, CHAIN_N) if res is not None
                            else ({"n": [], "pct": []}, {"n": [], "pct": []}))
            self.chain_src[f"curve-{name}"].data = curve
            self.chain_src[f"limit-{name}"].data = limit

    # ------------------------------------------------------------------ layout

    def layout(self) -> pn.viewable.Viewable:
        """The page: inputs on the left, the views in tabs."""
        inputs = pn.Column(
            pn.pane.HTML("<h3 style='margin:4px 0'>dubins-defense explorer</h3>"),
            *self.sliders.values(),
            pn.pane.HTML("<b>reading drawn</b>"), self.reading,
            self.heat,
            pn.pane.HTML("<b>params file</b> (TOML, as <code>--params</code>)"), self.upload,
            self.download,
            pn.pane.HTML("<b>command line</b>"), self.command,
            self.on_demand.controls(),
            width=300)
        engagement = pn.Column(self.message, self.fig, self.readings, self.paths)
        tabs = pn.Tabs(("Engagement", engagement),
                       ("Chain", pn.Column(self.chain_fig, pn.pane.HTML(
                           "percentage(n): the expected capture percentage after n games "
                           "(start-of-game indexing); dashed: the limit n &rarr; &infin;."))),
                       ("Game", self.game.layout()), dynamic=False)
        return pn.Row(inputs, tabs)


def build_page() -> pn.viewable.Viewable:
    """A new session's page (the function :func:`explorer.server.serve` serves).

    Returns
    -------
    panel.viewable.Viewable
        The page of a new :class:`Explorer`.
    """
    pn.config.exception_handler = connection.report_exception
    return Explorer().layout()
