"""The game's results as JSON-ready dicts and text: the analysis (one column per reading of
r_D*), the assumption checks, a single Dubins path.

Reads result objects only; recomputes nothing. ``null`` (``None``) stands where a quantity
is undefined, and the record's ``note`` says why.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import asdict

from experiments.present.layout import (
    json_number,
    note_lines,
    params_json,
    params_line,
    table,
    text_width,
)
from reach.dubins import DubinsPath
from reach.game import Analysis, AssumptionReport, Check, ReadingResult
from reach.game.readings import PAPER_READINGS, reading_slug
from reach.params import GameParams

__all__ = [
    "CHECK_TESTS",
    "PAPER_VALUES",
    "check_test",
    "analysis_to_json",
    "check_to_json",
    "format_analysis",
    "format_check",
    "format_path",
    "path_to_json",
    "reading_to_json",
]

#: Values printed in the paper (Section "Simulation Results"), for the paper's parameters only.
#: r_D* and t_A* are not printed directly: |x_D*| of the first engagement is 8.33 and the
#: figure labels t_A* = 23.33. The capture point is that of the first intruder (phi = 1.1),
#: turned into the local frame here: |x_cap| = 15.43, theta_cap = angle(x_cap) - psi_cap.
PAPER_VALUES = {
    "r_D_star": 8.33,
    "t_A_star": 23.33,
    "capture_circle_radius": math.hypot(5.06, 14.58),
    "theta_cap": math.atan2(14.58, 5.06) - 1.41,
    "capture_time": 30.45 - 23.33,
}

PERCENTAGE_GAMES = (1, 2, 3, 10, 100)  # the n of percentage(n) in a reading's record


def _intervals(ivs) -> list[list[float]]:
    return [list(iv) for iv in ivs]


# ------------------------------------------------------------------------------ analysis


def reading_to_json(r: ReadingResult) -> dict:
    """The per-reading JSON record (``null`` + ``note`` where a quantity is undefined).

    Parameters
    ----------
    r : ReadingResult
        One reading's result.

    Returns
    -------
    dict
        r_D*, t_A* (lengths, times), the capture point (local frame), p1*, p2*,
        percentages; ``null`` where undefined.
    """
    cap = r.capture
    out = {
        "r_D_star": json_number(r.r_D),
        "t_A_star": json_number(r.t_A),
        "p1": json_number(r.p1),
        "p2": json_number(r.p2),
        "percentage_inf": json_number(r.percentage_inf),
        "capture_circle_radius": json_number(cap.capture_circle_radius) if cap else None,
        "theta_cap": json_number(cap.theta_cap) if cap else None,
        "capture_time": json_number(cap.capture_time) if cap else None,
        "capture_point_local": list(cap.point) if cap and cap.point else None,
        "capture_point_mirror_local": list(cap.mirror) if cap and cap.mirror else None,
        "capture_heading_local": json_number(cap.heading) if cap else None,
        # with a capture radius: the defender's (x, y, heading) at capture, x_cap turned onto +x
        "defender_at_capture": list(cap.defender) if cap and cap.defender else None,
        "guarding_arc_centre": _intervals(r.arc_centre.intervals) if r.arc_centre else None,
        "guarding_arc_capture": _intervals(r.arc_capture.intervals) if r.arc_capture else None,
        "closest_point_local": list(r.radius.closest_point) if r.radius.closest_point else None,
        "feasible_radii": _intervals(r.radius.feasible_set),
        "percentage": (
            {str(n): json_number(r.percentage(n)) for n in PERCENTAGE_GAMES} if r.chain else None
        ),
    }
    notes = [r.radius.note, *r.notes]
    if cap is not None:
        if cap.note:
            notes.append(f"capture point: {cap.note}")
        if not cap.unique and cap.ranges:
            out["capture_ranges"] = {k: list(v) for k, v in cap.ranges.items()}
    out["note"] = "; ".join(n for n in notes if n)
    return out


def analysis_to_json(a: Analysis) -> dict:
    """``{"params", "readings": {name: record}, "percentage_indexing"}``.

    Parameters
    ----------
    a : Analysis
        The analysis under one or more readings.

    Returns
    -------
    dict
        The JSON-ready record.
    """
    return {
        "params": params_json(a.params),
        "readings": {name: reading_to_json(r) for name, r in a.readings.items()},
        "percentage_indexing": "start-of-game (the paper's Lemma sums one game ahead)",
    }


def _cell(x, fmt="{:.4f}") -> str:
    if x is None:
        return "-"
    if isinstance(x, list | tuple):
        return "(" + ", ".join(fmt.format(v) for v in x) + ")"
    return fmt.format(x)


_ANALYSIS_ROWS = (
    ("r_D*", "r_D_star"),
    ("t_A*", "t_A_star"),
    ("capture circle radius", "capture_circle_radius"),
    ("theta_cap (rad)", "theta_cap"),
    ("capture time", "capture_time"),
    ("x_cap (local)", "capture_point_local"),
    ("p1*", "p1"),
    ("p2*", "p2"),
    ("percentage(inf) %", "percentage_inf"),
)


def format_analysis(a: Analysis) -> str:
    """A short table: one column per reading, the paper's printed value beside them.

    Parameters
    ----------
    a : Analysis
        The analysis under one or more readings.

    Returns
    -------
    str
        The table, one line per quantity (the paper's column only for its parameters).
    """
    is_paper = a.params == GameParams.paper()
    recs = {name: reading_to_json(r) for name, r in a.readings.items()}
    names = list(recs)
    rows = [["quantity", *names] + (["paper"] if is_paper else [])]
    for label, key in _ANALYSIS_ROWS:
        row = [label] + [_cell(recs[n][key]) for n in names]
        if is_paper:
            row.append(_cell(PAPER_VALUES.get(key)))
        rows.append(row)
    for n in PERCENTAGE_GAMES[:-1]:
        row = [f"percentage({n}) %"] + [
            _cell(recs[m]["percentage"][str(n)]) if recs[m]["percentage"] else "-" for m in names
        ]
        rows.append(row + (["-"] if is_paper else []))
    out = [params_line(a.params, radii=True), "", *table(rows), ""]
    why = [(n, w) for n in names if (w := _why_no_capture(recs[n]))]
    out += note_lines(why)
    notes = [(n, recs[n]["note"]) for n in names]
    if is_paper:
        notes.append((
            "paper", "capture point printed for the first intruder (phi = 1.1): [5.06, "
            "14.58], heading 1.41, 7.12 after engagement; a unit-speed defender cannot cover "
            "|x_cap - x_D*| = 7.275 in 7.12."))
    notes.append(("percentage(n)", "expected captures in the first n games (defender at "
                  "the centre before game 1); the paper's Lemma sums one game ahead."))
    out += note_lines(notes)
    return "\n".join(out)


def _why_no_capture(rec: dict) -> str:
    """One short line saying why a reading's p1* is 0 (its probabilities and percentages are
    then 0), or "" when it is not."""
    p1, r, t = rec.get("p1"), rec.get("r_D_star"), rec.get("t_A_star")
    if p1 != 0.0 or r is None or t is None:
        return ""
    if r > t:  # unit speed: the centre is at least r from the circle of radius r
        return (f"p1* = 0, so every capture probability and percentage is 0: from the "
                f"centre the defender (speed 1) needs at least r_D* = {r:.4g} to reach the "
                f"engagement circle, but the intruder engages after t_A* = {t:.4g}")
    return (f"p1* = 0, so every capture probability and percentage is 0: no point of the "
            f"engagement circle (r_D* = {r:.4g}) is reachable from the centre within "
            f"t_A* = {t:.4g}")


# ------------------------------------------------------------------------------ checks


def _check_json(c: Check) -> dict:
    out = {
        "holds": c.holds,
        "lhs": json_number(c.lhs),
        "rhs": json_number(c.rhs),
        "margin": json_number(c.margin),
        "note": c.note,
        "depends_on": list(c.depends_on),
    }
    if c.witness is not None:
        w = asdict(c.witness)
        out["witness"] = {k: (list(v) if isinstance(v, tuple) else json_number(v))
                          for k, v in w.items()}
    return out


def check_to_json(report: AssumptionReport) -> dict:
    """``{"params", "holds", "failed", "checks": {name: {holds, lhs, rhs, margin, note, ...}}}``.

    ``holds`` of a check is ``null`` when it cannot be evaluated (its note says why); the
    top-level ``holds`` is true only when every check holds.

    Parameters
    ----------
    report : AssumptionReport
        Every check for one parameter set.

    Returns
    -------
    dict
        The JSON-ready record.
    """
    return {
        "params": params_json(report.params),
        "holds": report.holds,
        "failed": list(report.failed),
        "checks": {c.name: _check_json(c) for c in report.checks},
    }


CHECK_TESTS = {
    "assumption1_head_on_<reading>_disjoint":
        "Assumption 1 at the head-on engagement r = r_D* ({reading}): C misses the target "
        "(lhs = min |x| over C >= rhs = r_T)",
    "assumption1_head_on_<reading>_max_radius":
        "Assumption 1 at the head-on engagement r = r_D* ({reading}): C stays inside "
        "rho_hat = r_T + rho_T - rho_A (lhs = max |x| over C < rhs = rho_hat)",
    "assumption1_as_worded":
        "Assumption 1 as worded: some engagement meets both (lhs = best margin a seeded "
        "search found > rhs = 0)",
    "assumption2_as_stated":
        "Assumption 2 as printed: the defender's return bound (lhs) <= the intruder's time "
        "rho_T / nu (rhs)",
    "reset_<reading>":
        "the defender gets back to the centre from the capture point ({reading}) before the "
        "next intruder can reach the target (lhs = return time <= rhs = rho_T / nu)",
    "capture_inside_tsr_<reading>":
        "the capture ({reading}) happens inside the TSR (r_T < lhs = r_cap < rhs = "
        "r_T + rho_T)",
    "deadlock_<reading>":
        "no deadlock ({reading}): the defender is never sensed by an intruder outside the "
        "TSR (lhs = max(r_D*, r_cap) < rhs = rho_hat)",
}
"""What each check tests, in one line (``<reading>`` stands for the reading's slug in the
name; ``{reading}`` is filled with the reading). :mod:`reach.game.assumptions` defines them."""


def check_test(name: str) -> str:
    """One line saying what the check ``name`` tests (:data:`CHECK_TESTS`), or "".

    Parameters
    ----------
    name : str
        A check's name, e.g. ``reset_head_on``.

    Returns
    -------
    str
        The description, or "" for a name it does not know.
    """
    if name in CHECK_TESTS:
        return CHECK_TESTS[name]
    for reading in PAPER_READINGS:
        slug = reading_slug(reading)
        head, found, tail = name.rpartition(slug)  # the last: "..._head_on_head_on_..."
        key = head + "<reading>" + tail
        if found and key in CHECK_TESTS:
            return CHECK_TESTS[key].format(reading=reading)
    return ""


def format_check(report: AssumptionReport) -> str:
    """One row per check: name, holds, lhs, rhs, margin; then per check one line saying what
    it tests, its note and what depends on it; then the verdict and what exit status 1
    means.

    Parameters
    ----------
    report : AssumptionReport
        Every check for one parameter set.

    Returns
    -------
    str
        The table and the notes.
    """

    def cell(x: float | None) -> str:
        return "-" if x is None else f"{x:.6g}"

    rows = [("check", "holds", "lhs", "rhs", "margin")]
    for c in report.checks:
        holds = {True: "yes", False: "NO", None: "undef"}[c.holds]
        rows.append((c.name, holds, cell(c.lhs), cell(c.rhs), cell(c.margin)))
    out = [params_line(report.params), "", *table(rows), ""]
    width = text_width()
    for c in report.checks:
        test = check_test(c.name)
        if test:
            out += textwrap.wrap(f"{c.name}: tests that {test}", width=width,
                                 subsequent_indent="    ", break_on_hyphens=False)
        out += note_lines([("note", c.note)], width, label="{}: ", indent="  ")
        out += textwrap.wrap(f"depends on: {', '.join(c.depends_on)}", width=width,
                             initial_indent="  ", subsequent_indent="    ")
    out.append("")
    if report.holds:
        out.append("every check holds (exit status 0)")
    else:
        out += textwrap.wrap(f"{len(report.failed)} of {len(report.checks)} checks do not "
                             "hold: " + ", ".join(report.failed), width=width,
                             subsequent_indent="    ")
        out += textwrap.wrap(
            "exit status 1: a paper assumption (or a condition behind one) fails for these "
            "parameters, so the results that depend on it may not hold; this is a finding "
            "about the parameters, not an error of the program", width=width)
    return "\n".join(out)


# ------------------------------------------------------------------------------ one path


def path_to_json(path: DubinsPath) -> dict:
    """Start and end configurations (global frame), radius, word, segment lengths, length;
    ``final_heading`` is ``end[2]`` (in [-pi, pi)).

    Parameters
    ----------
    path : DubinsPath
        The path (lengths, radians, global frame).

    Returns
    -------
    dict
        The JSON-ready record.
    """
    return {
        "start": list(path.start),
        "radius": path.radius,
        "word": path.word,
        "segments": [float(s) for s in path.segments],
        "end": list(path.end),
        "length": path.length,
        "final_heading": path.end[2],
    }


def format_path(path: DubinsPath) -> str:
    """Word, segment lengths, length and final heading, one per line.

    Parameters
    ----------
    path : DubinsPath
        The path (lengths, radians, global frame).

    Returns
    -------
    str
        One ``name value`` line each.
    """
    segs = ", ".join(f"{c}={s:.6g}" for c, s in zip(path.word, path.segments, strict=True))
    return "\n".join([
        f"word           {path.word}",
        f"segments       {segs}",
        f"length         {path.length:.10g}",
        f"final heading  {path.end[2]:.10g} rad",
    ])
