"""The explorer's text: the readings table, the paths table, the exported params file and
command line, and the one-line messages (the CLI's wording).

Units as in the toolkit: lengths in the paper's units, times with the defender's speed 1,
percentages in %.
"""

from __future__ import annotations

import html
import math
from collections.abc import Sequence

from reach.game.engagement import EngagementRadius
from reach.game.reading_result import ReadingResult
from reach.params import GameParams
from reach.params_toml import params_from_toml

__all__ = [
    "PARAM_ORDER",
    "code_html",
    "command_line",
    "error_line",
    "message_html",
    "one_line",
    "params_from_upload",
    "params_toml",
    "paths_table",
    "readings_table",
    "simulate_command",
]

PARAM_ORDER = tuple(GameParams.paper().as_dict())
"""The game parameters in the CLI's order (flags ``--r-T`` ... ``--capture-radius``): the
fields of :class:`GameParams`, so that a parameter added there is in the page's files and
command lines too (the CLI's flags are those fields; a test holds the two equal)."""


def one_line(exc: BaseException) -> str:
    """The exception's message on one line, as the CLI prints it.

    Parameters
    ----------
    exc : BaseException
        The error.

    Returns
    -------
    str
        Its message with every run of whitespace made one space.
    """
    return " ".join(str(exc).split())


MESSAGE_STYLES = {
    "error": "color:#b00020;font-weight:bold",
    "ok": "color:#2a6b2a",
    "status": "font-size:12px",
    "rejected": "color:#b00020;font-size:12px",
    "stale": "color:#8a5a00;font-weight:bold",
    "fallback": "color:#8a5a00",
}
"""The CSS of each kind of message line."""


def message_html(line: str, kind: str = "status") -> str:
    """One message line as HTML, the line escaped: whatever it quotes (an uploaded file's
    name, key or value, a typed angle) is shown as text, never run as markup.

    Parameters
    ----------
    line : str
        The message, plain text.
    kind : str
        A key of :data:`MESSAGE_STYLES` (also the element's class).

    Returns
    -------
    str
        ``<div class='KIND' style='...'>escaped line</div>``.
    """
    return f"<div class='{kind}' style='{MESSAGE_STYLES[kind]}'>{html.escape(line)}</div>"


def code_html(text: str, style: str = "font-size:11px;word-break:break-all") -> str:
    """A command line as HTML code, escaped (it may quote typed text).

    Parameters
    ----------
    text : str
        The command, plain text.
    style : str
        The element's CSS.

    Returns
    -------
    str
        ``<code style='...'>escaped text</code>``.
    """
    return f"<code style='{style}'>{html.escape(text)}</code>"


def error_line(exc: BaseException, cannot_compute: bool = False) -> str:
    """The CLI's line for an invalid input (exit 2) or an unresolvable one (exit 3).

    Parameters
    ----------
    exc : BaseException
        The error (a ``ValueError`` naming the parameter, or a ``ResolutionError``).
    cannot_compute : bool
        True for valid parameters the grid method cannot resolve.

    Returns
    -------
    str
        ``dubins-defense: error: ...`` or ``dubins-defense: cannot compute: ...``.
    """
    kind = "cannot compute" if cannot_compute else "error"
    return f"dubins-defense: {kind}: {one_line(exc)}"


def _num(v: float | None, digits: int = 4) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "&ndash;"
    return f"{v:.{digits}f}"


def readings_table(radii: dict[str, EngagementRadius],
                   details: dict[str, ReadingResult], colours: dict[str, str],
                   pending: Sequence[str] = ()) -> str:
    """HTML table per reading: r_D*, t_A*, the capture circle's radius, p1*, p2* and
    percentage(inf).

    Parameters
    ----------
    radii : dict of str to EngagementRadius
        r_D* (length) and t_A* (time) per reading, where known.
    details : dict of str to ReadingResult
        The rest per reading, where computed already (else the cells show "...").
    colours : dict of str to str
        A CSS colour per reading (that of its circle in the figure).
    pending : sequence of str
        Readings being computed in the background (their row says so, class ``stale``).

    Returns
    -------
    str
        An HTML fragment; each r_D* cell has the class ``rd`` and ``data-reading``.
    """
    rows, notes = [], []
    for name in [*radii, *(p for p in pending if p not in radii)]:
        style = f"color:{colours.get(name, '#000')};font-weight:bold"
        if name not in radii:
            rows.append(f"<tr class='stale'><td style='{style}'>{name}</td>"
                        f"<td class='rd' data-reading='{name}'>computing&hellip;</td>"
                        "<td colspan='5' style='text-align:left;font-size:85%'>in the "
                        "background (a lattice search: seconds)</td></tr>")
            continue
        rad = radii[name]
        d = details.get(name)
        cap = None if d is None or d.capture is None else d.capture.capture_circle_radius
        pending_cell = "&hellip;" if d is None else None

        def cell(v, digits=4, pending=pending_cell):
            return pending or _num(v, digits)

        pct = None if d is None else d.percentage_inf
        if rad.r_D is None:
            notes.append(f"<div style='font-size:11px'><b>{name}</b>: r_D* undefined: "
                         f"{html.escape(rad.note)}</div>")
        rows.append(
            f"<tr><td style='{style}'>{name}</td>"
            f"<td class='rd' data-reading='{name}'>{_num(rad.r_D)}</td>"
            f"<td>{_num(rad.t_A)}</td><td>{cell(cap)}</td>"
            f"<td>{cell(None if d is None else d.p1)}</td>"
            f"<td>{cell(None if d is None else d.p2)}</td><td>{cell(pct, 2)}</td></tr>")
    head = ("<tr><th>reading</th><th>r_D*</th><th>t_A*</th><th>|x_cap|</th><th>p1*</th>"
            "<th>p2*</th><th>%(&infin;)</th></tr>")
    return ("<style>table.readings td, table.readings th {padding: 2px 3px; text-align: right}"
            "</style><table class='readings' style='border-collapse:collapse;font-size:12px'>"
            f"{head}{''.join(rows)}</table>{''.join(notes)}")


def paths_table(point: tuple[float, float], agents: list) -> str:
    """HTML table of both agents' candidate words, lengths and minimum times to ``point``.

    One row per word, one column per agent (narrow: it fits beside its caption at 350 px
    and alone on a phone).

    Parameters
    ----------
    point : tuple of float
        The clicked point (x, y), local frame.
    agents : list of explorer.scene.AgentPaths
        The defender's and the intruder's paths.

    Returns
    -------
    str
        An HTML fragment: rows ``tr.word`` (every candidate's length, the shortest of each
        agent in bold, a dash where the word has no path), ``tr.shortest`` (its word) and
        ``tr.time`` (its time); cells carry ``data-agent``.
    """
    labels = [c.label for c in agents[0].candidates] if agents else []

    def row(cls: str, head: str, cells: list[str]) -> str:
        return (f"<tr class='{cls}'><th>{head}</th>"
                + "".join(f"<td data-agent='{a.agent}'>{c}</td>"
                          for a, c in zip(agents, cells, strict=True)) + "</tr>")

    rows = [row("word", label, [
        "&ndash;" if c.path is None else
        (f"<b>{c.length:.4f}</b>" if c.label == a.shortest_label else f"{c.length:.4f}")
        for a in agents for c in a.candidates if c.label == label]) for label in labels]
    rows.append(row("shortest", "shortest", [a.shortest.word for a in agents]))
    rows.append(row("time", "min time", [f"{a.time:.4f}" for a in agents]))
    times = {a.agent: a.time for a in agents}
    gap = ""
    if {"defender", "intruder"} <= times.keys():
        d = times["defender"] - times["intruder"]
        side = "in C: the intruder gets there first" if d >= 0 else (
            "outside C: the defender gets there first")
        gap = f"<div style='margin-top:4px'>t_D - t_A = {d:.4f} ({side})</div>"
    head = "".join(f"<th>{a.agent}</th>" for a in agents)
    return ("<style>table.paths td, table.paths th {padding: 0 4px; text-align: right}"
            "</style><div style='display:flex;flex-wrap:wrap;gap:4px 10px;"
            "align-items:flex-start'>"
            f"<table class='paths' style='font-size:11px'><tr><th>word</th>{head}</tr>"
            f"{''.join(rows)}</table><div style='flex:1 1 150px'><b>Shortest Dubins paths "
            f"to ({point[0]:.3f}, {point[1]:.3f})</b> (free final heading; the length of "
            "every candidate word, the shortest in bold, &ndash; where the word has no "
            f"path){gap}</div></div>")


def params_toml(params: GameParams) -> str:
    """The parameters as a ``--params`` file.

    Parameters
    ----------
    params : GameParams
        The parameters.

    Returns
    -------
    str
        TOML, one ``key = value`` line per parameter (the keys of the CLI's flags).
    """
    values = params.as_dict()
    return "".join(f"{k} = {values[k]!r}\n" for k in PARAM_ORDER)


def command_line(params: GameParams, reading: str = "both") -> str:
    """The equivalent ``dubins-defense analyze`` command line.

    Parameters
    ----------
    params : GameParams
        The parameters.
    reading : str
        The ``--reading`` value.

    Returns
    -------
    str
        E.g. ``dubins-defense analyze --r-T 10.0 ... --reading both``.
    """
    return f"dubins-defense analyze {_flags(params)} --reading {reading}"


def _flags(params: GameParams) -> str:
    values = params.as_dict()
    return " ".join(f"--{k.replace('_', '-')} {values[k]!r}" for k in PARAM_ORDER)


def simulate_command(params: GameParams, reading: str, arrivals: str, n: int,
                     seed: int) -> str:
    """The ``dubins-defense simulate`` command line that plays the same games.

    Parameters
    ----------
    params : GameParams
        The parameters.
    reading : str
        The ``--reading`` value.
    arrivals : str
        The typed arrival angles (rad), used when ``n`` is 0.
    n : int
        The number of seeded random arrivals (``--n``), or 0.
    seed : int
        ``--seed``.

    Returns
    -------
    str
        E.g. ``dubins-defense simulate ... --arrivals 1.1 0.2 -2 --reading head-on``.
    """
    which = f"--n {n}" if n >= 1 else "--arrivals " + " ".join(arrivals.replace(",", " ").split())
    return (f"dubins-defense simulate {_flags(params)} {which} --seed {seed} "
            f"--reading {reading}")


def params_from_upload(data: bytes, filename: str, current: GameParams) -> GameParams:
    """GameParams from an uploaded ``--params`` file over ``current`` (as the CLI reads it).

    Parameters
    ----------
    data : bytes
        The file's content (TOML with any of the six parameters).
    filename : str
        Its name, for the messages.
    current : GameParams
        The values the file's keys override.

    Returns
    -------
    GameParams
        Validated.

    Raises
    ------
    ValueError
        One line naming the fault, worded as ``--params`` in the CLI (the same reader:
        :func:`reach.params_toml.params_from_toml`, with its size, depth and key limits).
    """
    values = params_from_toml(data, filename, PARAM_ORDER)  # the CLI's reader and bounds
    return current.replace(**values)
