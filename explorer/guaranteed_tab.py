"""On demand, off the interaction path: the best breach path and the guaranteed region G.

The breach search (:func:`explorer.scene.breach`, about a second once compiled) runs on the
session's worker thread. G (:func:`reach.game.head_on_guaranteed`, tens of seconds) runs
in a child process started fresh ("spawn"), so that it can be cancelled (the process is
terminated) and the page stays responsive; a progress indicator shows the elapsed time. A
parameter change cancels a running G and clears both, which belong to the old parameters.
With the live toggle on, both follow every change instead (:mod:`explorer.live`: coarse,
then full resolution, marked stale while computing) and the buttons are off.
Frame: the head-on local frame at the drawn engagement; margins in time units.
"""

from __future__ import annotations

import html
import logging
import multiprocessing
import time

import numpy as np
import panel as pn

from explorer import text
from explorer.callbacks import later
from explorer.live import FULL, STAGES, LiveWorker
from explorer.scene import breach, c_polygons, guaranteed_job, kernel_guard

__all__ = ["G_TOOLTIP", "OnDemand"]

LOG = logging.getLogger("explorer")

G_TOOLTIP = ("G is certified at the resolution drawn: every point shown is one the intruder "
             "reaches first against every defender strategy. A coarser lattice certifies "
             "fewer points, so a coarse G is smaller than the full one, never wrong.")
"""The tooltip of G's legend entry."""


class OnDemand:
    """The breach and G buttons of one session, their jobs and their drawing.

    Parameters
    ----------
    explorer : explorer.app.Explorer
        The session's page (its scene, figure sources, worker thread and document).
    """

    def __init__(self, explorer) -> None:
        self.explorer = explorer
        self.breach_button = pn.widgets.Button(name="Best breach path", width=135,
                                               css_classes=["breach-button"])
        self.g_button = pn.widgets.Button(name="Compute G", button_type="success", width=135,
                                          css_classes=["g-button"])
        self.cancel_button = pn.widgets.Button(name="Cancel G", button_type="danger",
                                               width=135, disabled=True)
        self.progress = pn.indicators.Progress(active=False, value=0, max=100, width=280,
                                               bar_color="success")  # always shown: a
        # layout that does not move under a click
        self.status = pn.pane.HTML("", width=280, css_classes=["on-demand-status"])
        self.process = None
        self.conn = None
        self.started = 0.0
        self.poller = None
        self.generation = -1
        self.live = pn.widgets.Checkbox(name="live G + breach", value=False, width=130,
                                        css_classes=["live-toggle"])
        self.live_worker = LiveWorker(self.deliver_live, explorer.worker)
        self.live_pending = None  # (params, r): requested once the change's details start
        self.live_r: float | None = None  # the radius of the live request in progress
        self.live_shown = None  # the LiveLayers drawn (explorer.live), if any
        explorer.watch(self.live, self.on_live, "value")
        explorer.watch(self.breach_button, self.start_breach, "clicks", onlychanged=False)
        explorer.watch(self.g_button, self.start_g, "clicks", onlychanged=False)
        explorer.watch(self.cancel_button, lambda _e: self.cancel("G cancelled."), "clicks",
                       onlychanged=False)

    def controls(self) -> pn.viewable.Viewable:
        return pn.Column(pn.pane.HTML("<b>beyond the paper</b> (certificates for the capture "
                                      "radius set above; 0: point capture)"),
                         pn.Row(self.breach_button, self.g_button),
                         pn.Row(self.cancel_button, self.live), self.progress, self.status)

    def clear(self) -> None:
        """Parameters changed: cancel G; clear the breach path and G, or, when live, mark
        them stale and compute them again."""
        if self.process is not None:
            self.cancel("G cancelled: the parameters changed.")
        if self.live.value:
            self.request_live(defer=True)
            return
        self.erase()

    def erase(self) -> None:
        """Remove the breach path and G from the figure."""
        self.live_shown = None
        self.explorer.view.notes.clear()
        src = self.explorer.src
        src["breach"].data = {"x": [], "y": [], "label": []}
        src["breach_end"].data = {"x": [], "y": []}
        src["G"].data = {"xs": [], "ys": []}
        self.explorer.view.update_legend()

    # ----------------------------------------------------------------- live

    def on_live(self, _event=None) -> None:
        """The live toggle: on, G and the breach path follow every change (the buttons are
        off meanwhile); off, they are removed."""
        on = self.live.value
        if on and self.process is not None:
            self.cancel("G cancelled: live G is on.")
        self.breach_button.disabled = self.g_button.disabled = on
        if on:
            self.request_live()
        else:
            self.live_worker.cancel()
            self.live_r = None
            self.progress.param.update(active=False, value=0)
            self.erase()
            self.say("")

    def follow_r(self) -> None:
        """The drawn radius may have moved (the guaranteed r_D* arrived): live layers
        follow it (the lattice is reused: only the breach search runs again)."""
        if self.live.value and self.explorer.scene is not None and self.live_r != self.explorer.r():
            self.request_live()

    def request_live(self, defer: bool = False) -> None:
        """Mark the live layers stale and compute them for the parameters drawn; ``defer``:
        once :meth:`start_pending` is called (after the change's details are queued, so
        that a drag computes none and the details come first)."""
        ex = self.explorer
        if ex.scene is None:
            return
        self.live_r = ex.r()
        if defer:
            self.live_worker.cancel()
            self.live_pending = (ex.scene.params, self.live_r)
        else:
            self.live_pending = None
            self.live_worker.request(ex.scene.params, self.live_r)
        ex.renderers["G"].glyph.line_dash = "dashed"
        for key in ("G", "breach"):
            suffix, tip = ex.view.notes.get(key, ("", ""))
            ex.view.notes[key] = (suffix.split(" — ")[0] + " — stale, computing", tip)
        ex.view.update_legend()
        self.progress.param.update(active=True, value=-1)
        self.live_say("stale", f"live: computing G and the best breach path (first "
                      f"{STAGES[0][1].label()}, then {FULL.label()})…")

    def start_pending(self) -> None:
        """Start the deferred live request, if any (:meth:`request_live`)."""
        if self.live_pending is not None and self.live.value:
            self.live_worker.request(*self.live_pending)
        self.live_pending = None

    def deliver_live(self, rid: int, layers, line: str | None) -> None:
        """From the live worker: hand a stage's result to the page's loop."""
        later(self.explorer, self.show_live, rid, layers, line)

    def show_live(self, rid: int, layers, line: str | None) -> None:
        ex = self.explorer
        if rid != self.live_worker.request_id or not self.live.value:
            return  # superseded
        if line is not None:
            self.progress.param.update(active=False, value=0)
            self.live_say("error", f"dubins-defense: cannot compute live G: {line}")
            return
        self.live_shown = layers
        final = layers.stage == STAGES[-1][0]
        label = layers.resolution.label() + ("" if final else ", coarse")
        polys = c_polygons(layers.region.loops)
        ex.src["G"].data = {"xs": [[[g[:, 0] for g in poly]] for poly in polys],
                            "ys": [[[g[:, 1] for g in poly]] for poly in polys]}
        ex.renderers["G"].glyph.line_dash = "solid" if final else "dashed"
        ex.view.notes["G"] = (f" ({label})", G_TOOLTIP)
        ex.view.notes["breach"] = (f" (with G's lattice, {label})", "")
        found = layers.search
        self.draw_breach(found)
        if final:
            self.progress.param.update(active=False, value=0)
        verdict = ("no candidate enters the target" if found.best is None else
                   f"{'certified breach' if found.breached else 'no certified breach'}: "
                   f"best margin {found.margin:+.4f} ({found.best.family} family)")
        more = "" if final else f"; {FULL.label()} computing…"
        self.live_say(layers.stage, f"live G at {label}: area {layers.region.area:.3f}; "
                      f"{verdict}; {layers.seconds:.1f} s{more}", layers)

    def live_say(self, stage: str, line: str, layers=None) -> None:
        """The live status line, with the stage and the parameters drawn as attributes
        (what the browser tests and the benchmark wait for)."""
        key = "" if layers is None else html.escape(repr(layers.params.as_dict()), quote=True)
        kind = "error" if stage == "error" else "status"
        self.status.object = (f"<div class='live' data-stage='{stage}' data-params='{key}'>"
                              f"{text.message_html(line, kind)}</div>")

    # ----------------------------------------------------------------- breach

    def start_breach(self, _event=None) -> None:
        ex = self.explorer
        if ex.scene is None:
            return
        self.say("searching breach paths\u2026 (first time: compiling)")
        ex.worker.submit(self.compute_breach, ex.scene, ex.r(), ex.generation)

    def compute_breach(self, scene, r: float, gen: int) -> None:
        try:
            with kernel_guard():
                found = breach(scene.params, r)
        except Exception as exc:  # one line on the page, the traceback in the log
            LOG.exception("breach search failed")
            line = f"dubins-defense: internal error: {text.one_line(exc)}"
            later(self.explorer, self.say, line)
            return
        later(self.explorer, self.show_breach, found, gen, scene.params.capture_condition)

    def show_breach(self, found, gen: int, capture: str = "point capture") -> None:
        if gen != self.explorer.generation:
            return
        if found.best is None:
            self.say("no candidate path enters the target")
            return
        self.draw_breach(found)
        path = found.best.path
        verdict = "certified breach" if found.breached else "no certified breach"
        self.say(f"{verdict} for {html.escape(capture)}: best margin {found.margin:+.4f} "
                 f"({found.best.family} family, {path.word}, {found.n_candidates} candidates, "
                 f"{found.wall_time:.2f} s)")

    def draw_breach(self, found) -> None:
        """The best breach path of ``found`` (none: removed), and the legend."""
        xy = (np.empty((0, 2)) if found.best is None else
              found.best.path.at(np.linspace(0.0, found.best.path.length, 300)))
        self.explorer.src["breach"].data = {"x": xy[:, 0], "y": xy[:, 1],
                                            "label": [""] * len(xy)}
        self.explorer.src["breach_end"].data = {"x": list(xy[-1:, 0]), "y": list(xy[-1:, 1])}
        self.explorer.view.update_legend()

    # ----------------------------------------------------------------- G

    def start_g(self, _event=None) -> None:
        ex = self.explorer
        if ex.scene is None or self.process is not None:
            return
        ctx = multiprocessing.get_context("spawn")
        self.conn, child = ctx.Pipe(duplex=False)
        self.process = ctx.Process(target=guaranteed_job,
                                   args=(ex.scene.params.as_dict(), ex.r(), child),
                                   daemon=True, name="explorer-G")
        self.process.start()
        child.close()
        self.generation = ex.generation
        self.started = time.perf_counter()
        self.progress.param.update(active=True, value=-1)
        self.cancel_button.disabled = False
        self.g_button.disabled = True
        self.say("computing G (tens of seconds)\u2026")
        self.poller = pn.state.add_periodic_callback(self.poll, period=500)

    def poll(self) -> None:
        if self.process is None:
            return
        elapsed = time.perf_counter() - self.started
        if self.conn.poll():
            try:
                reply = self.conn.recv()
            except EOFError:
                reply = ("error", "the G process ended without an answer")
            self.finish()
            if reply[0] == "ok" and self.generation == self.explorer.generation:
                _, loops, area, seconds = reply
                polys = c_polygons(loops)
                self.explorer.src["G"].data = {
                    "xs": [[[g[:, 0] for g in poly]] for poly in polys],
                    "ys": [[[g[:, 1] for g in poly]] for poly in polys]}
                self.explorer.view.notes["G"] = (f" ({FULL.label()})", G_TOOLTIP)
                self.explorer.view.update_legend()
                self.say(f"G at {FULL.label()}: {len(loops)} loop(s), area {area:.3f}, "
                         f"{seconds:.1f} s")
            elif reply[0] == "error":
                self.say(f"dubins-defense: cannot compute G: {reply[1]}")
        elif not self.process.is_alive():
            self.finish()
            self.say("the G process ended without an answer")
        else:
            self.say(f"computing G\u2026 {elapsed:.0f} s")

    def cancel(self, why: str) -> None:
        if self.process is not None and self.process.is_alive():
            self.process.terminate()
        self.finish()
        self.say(why)

    def finish(self) -> None:
        if self.poller is not None:
            self.poller.stop()
            self.poller = None
        if self.process is not None:
            self.process.join(timeout=2)
        if self.conn is not None:
            self.conn.close()
        self.process = self.conn = None
        self.progress.param.update(active=False, value=0)
        self.cancel_button.disabled = True
        self.g_button.disabled = False

    def say(self, line: str) -> None:
        """Show one status line, as text (escaped)."""
        self.status.object = text.message_html(line)
