"""A view that can be shared: its URL and its numbers.

- :func:`sync_url`: the page's address carries the parameters, the reading drawn, the
  heatmap, live G and the clicked point (``?nu=0.75&capture_radius=0.1&reading=guaranteed&
  heat=margin&live=true&px=12.5&py=-3``); loading such an address shows that view. A
  value the toolkit rejects is treated as typed (the CLI's line, the value drawn put back).
- :func:`view_numbers`: every number the page shows, as one JSON document (the export).

Units as in the toolkit: lengths in the paper's units, times with the defender's speed 1,
percentages in %; the clicked point in the head-on local frame.
"""

from __future__ import annotations

import json
import math
import weakref
from io import BytesIO, StringIO

import panel as pn
import param

from explorer import text
from explorer.picture import view_picture
from reach.game.readings import READINGS

__all__ = ["ClickedPoint", "export_buttons", "sync_url", "view_numbers"]


class ClickedPoint(param.Parameterized):
    """The clicked point of the page, as the URL carries it.

    Attributes
    ----------
    px, py : float or None
        The point (head-on local frame, length units); None before a click.
    """

    px = param.Number(default=None, allow_None=True)
    py = param.Number(default=None, allow_None=True)


def sync_url(location, explorer, point: ClickedPoint) -> None:
    """Keep ``location`` (the page's address) and the page's view in step, both ways.

    Parameters
    ----------
    location : panel.io.location.Location or None
        The session's location (None outside a server: nothing synced).
    explorer : explorer.app.Explorer
        The page (its controls).
    point : ClickedPoint
        The clicked point, synced as ``px`` and ``py``.
    """
    if location is None:
        return
    controls = explorer.controls
    controls.batch = True  # the URL's values arrive together: the caller redraws once
    try:
        for name, w in controls.sliders.items():
            location.sync(w, {"value": name})
        location.sync(controls.reading, {"value": "reading"})
        location.sync(controls.heat, {"value": "heat"})
        location.sync(explorer.on_demand.live, {"value": "live"})
        location.sync(point, {"px": "px", "py": "py"})
    finally:
        controls.batch = False


def _finite(v):
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def view_numbers(explorer) -> str:
    """Every number the page shows, as JSON.

    Parameters
    ----------
    explorer : explorer.app.Explorer
        The page.

    Returns
    -------
    str
        A JSON object: ``params``, ``reading`` (drawn), ``engagement_radius`` (drawn, with
        why when it is not the reading's r_D*), ``readings`` (per reading: r_D, t_A,
        capture_circle_radius, capture_point, p1, p2, percentage_inf, notes; null where
        not computed yet, ``computing`` true while in the background), ``clicked`` (the
        point and each agent's shortest word and time), ``live_G`` (null unless live G is
        on and drawn: its stage, resolution, whether stale, area, the best breach margin,
        whether certified and its family), ``command``; non-finite numbers are null.
    """
    ex = explorer
    radii = ex.radii()
    readings = {}
    for name in READINGS:
        rad, d = radii.get(name), ex.details.get(name)
        cap = None if d is None else d.capture
        readings[name] = {
            "computing": rad is None,
            "r_D": None if rad is None else _finite(rad.r_D),
            "t_A": None if rad is None else _finite(rad.t_A),
            "capture_circle_radius": None if cap is None else _finite(
                cap.capture_circle_radius),
            "capture_point": None if cap is None or cap.point is None else [
                _finite(c) for c in cap.point],
            "p1": None if d is None else _finite(d.p1),
            "p2": None if d is None else _finite(d.p2),
            "percentage_inf": None if d is None else _finite(d.percentage_inf),
            "notes": [] if rad is None else [rad.note, *(() if d is None else d.notes)],
        }
    clicked = None
    if ex.point is not None and ex.agents:
        clicked = {"point": list(ex.point),
                   "agents": {a.agent: {"word": a.shortest.word, "length": a.shortest.length,
                                        "time": a.time} for a in ex.agents}}
    shown, live = ex.on_demand.live_shown, None
    if ex.on_demand.live.value and shown is not None:
        found = shown.search
        live = {"stage": shown.stage, "resolution": shown.resolution.label(),
                "stale": shown.params != ex.drawn or shown.r != ex.r(),
                "G_area": _finite(shown.region.area), "breach_margin": _finite(found.margin),
                "breached": bool(found.breached),
                "breach_family": None if found.best is None else found.best.family}
    doc = {"params": ex.drawn.as_dict(), "reading": ex.reading.value,
           "engagement_radius": {"r": ex.r(), "why": ex.fallback_text() or "the reading's r_D*"},
           "heatmap": ex.heat.value, "readings": readings, "clicked": clicked,
           "live_G": live, "command": ex.command_text()}
    return json.dumps(doc, indent=2, allow_nan=False)


def export_buttons(explorer) -> list[pn.widgets.FileDownload]:
    """The downloads of the current view: PNG, SVG, the numbers (JSON), the params file.

    Parameters
    ----------
    explorer : explorer.app.Explorer
        The page.

    Returns
    -------
    list of panel.widgets.FileDownload
        Each with the CSS class ``export-FORMAT``.
    """
    page = weakref.ref(explorer)  # Panel keeps some widgets of closed sessions: their
    # callbacks must not keep the page

    def picture(fmt):
        return lambda: BytesIO(view_picture(page().view, fmt, page().fig.title.text))

    def params_file():
        return StringIO(text.params_toml(page().drawn))

    def numbers():
        return StringIO(view_numbers(page()))

    files = (("png", "view.png", picture("png")), ("svg", "view.svg", picture("svg")),
             ("json", "numbers.json", numbers),
             ("toml", "params.toml", params_file))
    return [pn.widgets.FileDownload(callback=cb, filename=name, label=label, width=56,
                                    margin=(5, 4),
                                    css_classes=[f"export-{fmt}"], button_type="light")
            for (fmt, name, cb), label in zip(files, ("PNG", "SVG", "JSON", "TOML"),
                                              strict=True)]
