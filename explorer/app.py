"""The explorer's page: inputs, the engagement view, paths, the chain, export.

One :class:`Explorer` per browser session. A parameter change is coalesced with the changes
queued behind it (:data:`COALESCE_MS`: a slider's drag computes only its latest value), then
validated (:class:`reach.params.GameParams`: an invalid value shows the CLI's line, is put
back to the value drawn and the picture stays), C and the paper's readings' r_D* are redrawn
on the interaction path (:func:`explorer.scene.quick_scene`, timed and shown on the page),
the rest of each reading (capture point, guarding arcs, the chain) follows on the session's
worker thread once the changes pause (:data:`DETAILS_DELAY`), and the ``guaranteed`` reading
(a lattice search: seconds) on its own thread (:mod:`explorer.background`), marked as
computing meanwhile. A result arriving for superseded parameters is dropped. Two threads run
kernels at once only where numba's threading layer allows it
(:func:`explorer.scene.kernel_guard`).

Frame of the engagement view: the head-on local frame; lengths in the paper's units.
"""

from __future__ import annotations

import logging
import time
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from io import StringIO

import panel as pn
from bokeh.events import Tap

from explorer import connection, figures, share, text
from explorer.background import GuaranteedReading, remembered
from explorer.callbacks import after, later
from explorer.controls import SLIDERS, Controls
from explorer.game_tab import GameTab
from explorer.guaranteed_tab import OnDemand
from explorer.layout import page_layout
from explorer.scene import engagement_r, kernel_guard, quick_scene, reading_details
from explorer.upload import ParamsUpload, decode_upload
from explorer.views import EngagementView
from reach.game.readings import GUARANTEED, HEAD_ON, PAPER_READINGS
from reach.params import GameParams
from reach.params_toml import MAX_BYTES
from reach.sets.dominance import ResolutionError

__all__ = ["COALESCE_MS", "DETAILS_DELAY", "SLIDERS", "Explorer", "build_page"]

LOG = logging.getLogger("explorer")

recent_scene = lru_cache(maxsize=64)(quick_scene)
""":func:`explorer.scene.quick_scene` remembered for the last 64 parameter sets (of every
session): sliding back to a value is redrawn at once (the results are never modified)."""
DETAILS_DELAY = 150  #: ms without a change before the details are computed
COALESCE_MS = 30
"""ms between a change's arrival and its redraw: the changes queued behind it (a drag's
moves) arrive meanwhile and only the latest values are computed."""


class Explorer:
    """The page of one session: widgets, figures and the callbacks between them."""

    def __init__(self) -> None:
        self.doc = pn.state.curdoc
        self.worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="explorer")
        self.generation = 0
        self.closed = False  # the session ended: nothing more is handed to its document
        self.scheduled = False  # a redraw is due (coalescing the changes until it runs)
        self.scene = None
        self.drawn: GameParams | None = None
        self.details: dict = {}
        self.point: tuple[float, float] | None = None
        self.timings: dict[str, float] = {}
        self.controls = Controls()
        self.sliders, self.reading, self.heat = (self.controls.sliders, self.controls.reading,
                                                 self.controls.heat)
        self.upload = ParamsUpload(css_classes=["upload"], width=260)
        self.exports = share.export_buttons(self)
        self.clicked = share.ClickedPoint()
        self.agents: list = []
        self.message = pn.pane.HTML("", css_classes=["explorer-message"], width=350)
        self.readings = pn.pane.HTML("", css_classes=["readings-pane"], width=350)
        self.paths = pn.pane.HTML("<i>Click a point in the figure to see both agents' "
                                  "shortest paths to it.</i>", css_classes=["paths-pane"],
                                  width=350)
        self.command = pn.pane.HTML("", css_classes=["command"], width=260)
        self.view = EngagementView()
        self.fig, self.src, self.renderers = self.view.fig, self.view.src, self.view.renderers
        self.watchers: list = []  # (widget, watcher): undone when the session ends
        self.fig.on_event(Tap, self.on_tap)
        self.guaranteed = GuaranteedReading(self)
        self.game = GameTab(self)
        self.on_demand = OnDemand(self)
        for w in self.sliders.values():
            self.watch(w, self.on_change, "value")
        self.watch(self.reading, self.on_reading, "value")
        self.watch(self.heat, lambda _e: self.draw_heat(), "value")
        self.watch(self.upload, self.on_upload, "upload")
        self.watch(self.clicked, self.on_point, "px", "py")
        pn.state.on_session_destroyed(self.close)
        connection.watch_connection(self.doc)
        connection.register_page(self.doc, self)
        share.sync_url(pn.state.location if self.doc is not None else None, self,
                       self.clicked)
        self.on_point()  # a shared URL's point (the sync sets it without an event)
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
        worker threads, and undo its watchers. Panel keeps some widgets of every session
        (its registry of JavaScript callbacks holds them); without their watchers they no
        longer hold this page, its figures and their data, which are freed."""
        self.closed = True
        self.on_demand.cancel("session closed")
        self.on_demand.live_worker.close()
        self.generation += 1  # queued work sees it is stale
        self.worker.shutdown(wait=False, cancel_futures=True)
        self.guaranteed.close()
        for widget, watcher in self.watchers:
            widget.param.unwatch(watcher)
        self.watchers.clear()

    # ------------------------------------------------------------------ inputs

    def values(self) -> dict[str, float]:
        """The parameters as shown (not yet validated)."""
        return self.controls.values()

    def params_file(self) -> StringIO:
        """The parameters drawn as a ``--params`` TOML file (the download)."""
        return StringIO(text.params_toml(self.drawn or GameParams(**self.values())))

    def command_text(self) -> str:
        """The ``analyze`` command line of the view drawn."""
        return text.command_line(self.drawn, self.reading.value)

    def on_change(self, _event=None) -> None:
        """A parameter changed: redraw soon, once, with the latest values."""
        if self.controls.batch:
            return
        if self.doc is None:  # outside a server (tests): at once
            self.redraw()
        elif not self.scheduled:
            self.scheduled = True
            after(self, COALESCE_MS, self.scheduled_redraw)

    def scheduled_redraw(self) -> None:
        self.scheduled = False
        self.redraw()

    def on_reading(self, _event=None) -> None:
        """The reading drawn changed: redraw (its r_D* may still be computing)."""
        self.on_change()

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
        self.controls.set_values(params.as_dict())  # one redraw for every value
        self.redraw()

    def show_error(self, line: str, rejected: list[str] | None = None) -> None:
        """Show one line in the message bar, as text (escaped); the picture stays as it
        was. ``rejected``: the typed values put back (said under the line)."""
        html = text.message_html(line, "error")
        if rejected:
            html += text.message_html(
                f"rejected: {', '.join(rejected)}; the inputs show the values drawn again",
                "rejected")
        self.message.object = html

    # ------------------------------------------------------------------ redraw

    def redraw(self) -> None:
        """Validate, redraw C and the readings (timed), then queue the details."""
        try:
            params = GameParams(**self.values())
        except ValueError as exc:  # the picture, and details on their way to it, stay
            self.show_error(text.error_line(exc), self.controls.restore(self.drawn))
            return
        self.generation += 1
        gen = self.generation
        t0 = time.perf_counter()
        try:
            with kernel_guard():
                scene = recent_scene(params)
        except ResolutionError as exc:
            self.show_error(text.error_line(exc, cannot_compute=True),
                            self.controls.restore(self.drawn))
            return
        except Exception as exc:  # never a traceback on the page: one line, logged in full
            LOG.exception("quick redraw failed")
            self.show_error(f"dubins-defense: internal error: {text.one_line(exc)}")
            return
        self.timings["compute C and r_D*"] = time.perf_counter() - t0
        self.scene, self.drawn = scene, params
        self.details = {}
        known = remembered(params)
        if known is not None:
            self.details[GUARANTEED] = known
        with pn.io.hold(self.doc):
            self.draw_quick()
            self.draw_heat()
            self.draw_paths()
            self.on_demand.clear()
        self.timings["redraw total"] = time.perf_counter() - t0
        self.show_status()
        self.command.object = text.code_html(self.command_text())
        if self.doc is not None:  # after a pause in the changes: a drag is not slowed by it
            after(self, DETAILS_DELAY, self.start_details, scene, gen)

    def start_details(self, scene, gen: int) -> None:
        if gen != self.generation:
            return
        self.worker.submit(self.compute_details, scene, gen)
        self.on_demand.start_pending()  # live G: queued behind the details
        if GUARANTEED not in self.details:
            self.guaranteed.request(scene, gen)

    def compute_details(self, scene, gen: int) -> None:
        """On the worker: each paper reading's pipeline, the selected reading first."""
        order = sorted(PAPER_READINGS, key=lambda r: r != self.reading.value)
        for name in order:
            if gen != self.generation:
                return  # superseded by a newer change
            try:
                with kernel_guard():
                    res = reading_details(scene, name)
            except Exception as exc:  # reported on the page as one line, logged in full
                LOG.exception("details failed")
                later(self, self.show_error,
                      f"dubins-defense: internal error: {text.one_line(exc)}")
                return
            later(self, self.apply_detail, gen, name, res)

    def deliver_guaranteed(self, gen: int, res, line: str | None) -> None:
        """From the guaranteed reading's thread: hand its result to the page's loop."""
        if line is not None:
            later(self, self.show_error,
                  f"dubins-defense: cannot compute the guaranteed reading: {line}")
        else:
            later(self, self.apply_detail, gen, GUARANTEED, res)

    def apply_detail(self, gen: int, name: str, res) -> None:
        if gen != self.generation:
            return
        self.details[name] = res
        with pn.io.hold(self.doc):
            if name == GUARANTEED:  # its r_D* circle; the engagement moves if drawn
                self.draw_quick()
                if self.reading.value == GUARANTEED:
                    self.draw_heat()
                    self.draw_paths()
                    self.show_status()
                    self.on_demand.follow_r()
            else:
                self.draw_readings()
                if name == self.reading.value:
                    self.view.draw_capture(res, self.scene.params.r_spawn)
            self.view.draw_chain(self.details)
            self.view.update_legend()

    # ------------------------------------------------------------------ drawing

    def radii(self) -> dict:
        """r_D* and t_A* per reading, where known (the guaranteed one once computed)."""
        out = dict(self.scene.radii)
        if GUARANTEED in self.details:
            out[GUARANTEED] = self.details[GUARANTEED].radius
        return out

    def stale(self) -> bool:
        """Whether the drawn reading's r_D* is still computing (the picture is at the
        head-on r_D* meanwhile)."""
        return self.reading.value == GUARANTEED and GUARANTEED not in self.details

    def r(self) -> float:
        """The radius of the drawn engagement (length): the selected reading's r_D*, or
        r_max when undefined (:func:`explorer.scene.engagement_r`), or the head-on r_D*
        while the guaranteed one computes."""
        name = self.reading.value
        if name == GUARANTEED:
            if GUARANTEED not in self.details:
                return engagement_r(self.scene, HEAD_ON)
            rad = self.details[GUARANTEED].radius
            return float(rad.r_D) if rad.r_D is not None else self.scene.params.r_max
        return engagement_r(self.scene, name)

    def show_status(self) -> None:
        """The message bar: the redraw's server time, and which radius is drawn."""
        self.message.object = text.message_html(
            f"C and r_D* redrawn in {1000 * self.timings['redraw total']:.0f} ms server time "
            f"(compute {1000 * self.timings['compute C and r_D*']:.0f} ms); capture point, "
            "guarding arcs and chain follow.", "ok") + self.fallback_note()

    def fallback_text(self) -> str:
        """Which engagement radius is drawn when it is not the selected reading's r_D*
        (undefined, or still computing), and why; empty otherwise."""
        name = self.reading.value
        if self.stale():
            return (f"stale: the guaranteed r_D* is computing; the engagement is drawn at "
                    f"the head-on r_D* = {self.r():.4f} meanwhile")
        rad = self.radii().get(name)
        if rad is not None and rad.r_D is None:
            return (f"{name} r_D* is undefined ({rad.note}); the engagement is drawn at the "
                    f"intruder's first sensing, r_max = r_T + rho_T - rho_A = {self.r():.4f}")
        return ""

    def fallback_note(self) -> str:
        """:meth:`fallback_text` as a message line (class ``stale`` or ``fallback``)."""
        line = self.fallback_text()
        return text.message_html(line, "stale" if self.stale() else "fallback") if line else ""

    def draw_quick(self) -> None:
        r = self.r()
        self.view.draw_quick(self.scene, self.radii(), r)
        self.fig.title.text = (f"Engagement at r = {r:.4f} (head-on local frame)"
                               + (" — stale: guaranteed r_D* computing" if self.stale()
                                  else ""))
        self.draw_readings()
        res = self.details.get(self.reading.value)
        if res is not None:
            self.view.draw_capture(res, self.scene.params.r_spawn)
        self.view.draw_chain(self.details)
        self.view.update_legend()

    def draw_readings(self) -> None:
        self.readings.object = text.readings_table(
            self.radii(), self.details, figures.READING_COLOURS,
            pending=() if GUARANTEED in self.details else (GUARANTEED,))

    def draw_heat(self) -> None:
        if self.scene is not None:
            self.view.draw_heat(self.scene, self.r(), self.heat.value)
            self.timings.update(self.view.timings)

    def on_tap(self, event) -> None:
        """A click: the point goes to the URL too (rounded as the page shows it)."""
        self.clicked.param.update(px=round(float(event.x), 3), py=round(float(event.y), 3))

    def on_point(self, *_events) -> None:
        c = self.clicked
        self.point = None if c.px is None or c.py is None else (float(c.px), float(c.py))
        self.draw_paths()

    def draw_paths(self) -> None:
        if self.point is None or self.scene is None:
            return
        try:
            agents = self.view.draw_paths(self.scene, self.r(), self.point)
        except ValueError as exc:
            self.show_error(text.error_line(exc))
            return
        self.agents = agents
        self.paths.object = text.paths_table(self.point, agents)
        self.view.update_legend()

    def layout(self) -> pn.viewable.Viewable:
        """The page (:func:`explorer.layout.page_layout`)."""
        return page_layout(self)


def build_page() -> pn.viewable.Viewable:
    """A new session's page (the function :func:`explorer.server.serve` serves).

    Returns
    -------
    panel.viewable.Viewable
        The page of a new :class:`Explorer`.
    """
    pn.config.exception_handler = connection.report_exception
    return Explorer().layout()
