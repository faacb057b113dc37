"""Turn analysis results into JSON-ready dicts and a short human-readable table.

Reads result objects only; recomputes nothing.
"""

from __future__ import annotations

import math

from reach.game import Analysis, ReadingResult

__all__ = ["PAPER_VALUES", "analysis_to_json", "format_analysis", "reading_to_json"]

# Values printed in the paper (Section "Simulation Results"), for the paper's parameters only.
# r_D* and t_A* are not printed directly: |x_D*| of the first engagement is 8.33 and the
# figure labels t_A* = 23.33. The capture point is that of the first intruder (phi = 1.1),
# turned into the local frame here: |x_cap| = 15.43, theta_cap = angle(x_cap) - psi_cap.
PAPER_VALUES = {
    "r_D_star": 8.33,
    "t_A_star": 23.33,
    "capture_radius": math.hypot(5.06, 14.58),
    "theta_cap": math.atan2(14.58, 5.06) - 1.41,
    "capture_time": 30.45 - 23.33,
}


def _f(x):
    return None if x is None else float(x)


def reading_to_json(r: ReadingResult) -> dict:
    """The per-reading JSON record (``null`` + ``note`` where a quantity is undefined)."""
    cap = r.capture
    out = {
        "r_D_star": _f(r.r_D),
        "t_A_star": _f(r.t_A),
        "p1": _f(r.p1),
        "p2": _f(r.p2),
        "percentage_inf": _f(r.percentage_inf),
        "capture_radius": _f(cap.radius) if cap else None,
        "theta_cap": _f(cap.theta_cap) if cap else None,
        "capture_time": _f(cap.capture_time) if cap else None,
        "capture_point_local": list(cap.point) if cap and cap.point else None,
        "capture_point_mirror_local": list(cap.mirror) if cap and cap.mirror else None,
        "capture_heading_local": _f(cap.heading) if cap else None,
        "guarding_arc_centre": (
            [list(iv) for iv in r.arc_centre.intervals] if r.arc_centre else None
        ),
        "guarding_arc_capture": (
            [list(iv) for iv in r.arc_capture.intervals] if r.arc_capture else None
        ),
        "closest_point_local": list(r.radius.closest_point) if r.radius.closest_point else None,
        "feasible_radii": [list(iv) for iv in r.radius.feasible_set],
        "percentage": (
            {str(n): float(r.percentage(n)) for n in (1, 2, 3, 10, 100)} if r.chain else None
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
    return {
        "params": a.params.as_dict(),
        "readings": {name: reading_to_json(r) for name, r in a.readings.items()},
        "percentage_indexing": "start-of-game (the paper's Lemma sums one game ahead)",
    }


def _cell(x, fmt="{:.4f}"):
    if x is None:
        return "-"
    if isinstance(x, (list, tuple)):
        return "(" + ", ".join(fmt.format(v) for v in x) + ")"
    return fmt.format(x)


def format_analysis(a: Analysis) -> str:
    """A short table: one column per reading, the paper's printed value beside them."""
    from reach.params import GameParams

    is_paper = a.params == GameParams.paper()
    recs = {name: reading_to_json(r) for name, r in a.readings.items()}
    names = list(recs)
    rows = [
        ("r_D*", "r_D_star"),
        ("t_A*", "t_A_star"),
        ("capture radius", "capture_radius"),
        ("theta_cap (rad)", "theta_cap"),
        ("capture time", "capture_time"),
        ("x_cap (local)", "capture_point_local"),
        ("p1*", "p1"),
        ("p2*", "p2"),
        ("percentage(inf) %", "percentage_inf"),
    ]
    head = ["quantity", *names] + (["paper"] if is_paper else [])
    table = [head]
    for label, key in rows:
        line = [label] + [_cell(recs[n][key]) for n in names]
        if is_paper:
            line.append(_cell(PAPER_VALUES.get(key)) if key in PAPER_VALUES else "-")
        table.append(line)
    for n in (1, 2, 3, 10):
        line = [f"percentage({n}) %"] + [
            _cell(recs[m]["percentage"][str(n)]) if recs[m]["percentage"] else "-" for m in names
        ]
        if is_paper:
            line.append("-")
        table.append(line)
    widths = [max(len(row[i]) for row in table) for i in range(len(head))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)) for row in table]
    lines.insert(1, "  ".join("-" * w for w in widths))
    p = a.params
    out = [
        f"parameters: r_T={p.r_T:g} rho_T={p.rho_T:g} rho_A={p.rho_A:g} nu={p.nu:g} "
        f"omega_A={p.omega_A:g} omega_D={p.omega_D:g}  (R_A={p.R_A:.4g}, R_D={p.R_D:.4g})",
        "",
        *lines,
        "",
    ]
    for n in names:
        out.append(f"[{n}] {recs[n]['note']}")
    if is_paper:
        out.append(
            "[paper] capture point printed for the first intruder (phi = 1.1): [5.06, 14.58], "
            "heading 1.41, 7.12 after engagement; a unit-speed defender cannot cover "
            "|x_cap - x_D*| = 7.275 in 7.12."
        )
    out.append("percentage(n): expected captures in the first n games (defender at the "
               "centre before game 1); the paper's Lemma sums one game ahead.")
    return "\n".join(out)
