"""Turn an assumption report into a human-readable table and a JSON-ready dict.

Reads :class:`reach.game.assumptions.AssumptionReport` only; recomputes nothing.
"""

from __future__ import annotations

import math
from dataclasses import asdict

from reach.game.assumptions import AssumptionReport, Check

__all__ = ["check_to_json", "format_check"]


def _num(x: float | None) -> float | None:
    """A JSON-safe number: None for None and for non-finite values."""
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def _check_json(c: Check) -> dict:
    out = {
        "holds": c.holds,
        "lhs": _num(c.lhs),
        "rhs": _num(c.rhs),
        "margin": _num(c.margin),
        "note": c.note,
        "depends_on": list(c.depends_on),
    }
    if c.witness is not None:
        w = asdict(c.witness)
        out["witness"] = {k: (list(v) if isinstance(v, tuple) else _num(v)) for k, v in w.items()}
    return out


def check_to_json(report: AssumptionReport) -> dict:
    """``{"params", "holds", "failed", "checks": {name: {holds, lhs, rhs, margin, note, ...}}}``.

    ``holds`` of a check is ``null`` when it cannot be evaluated (its note says why); the
    top-level ``holds`` is true only when every check holds.
    """
    return {
        "params": report.params.as_dict(),
        "holds": report.holds,
        "failed": list(report.failed),
        "checks": {c.name: _check_json(c) for c in report.checks},
    }


def _cell(x: float | None) -> str:
    return "-" if x is None else f"{x:.6g}"


def format_check(report: AssumptionReport) -> str:
    """One row per check: name, holds, lhs, rhs, margin, then the note."""
    p = report.params
    head = ("check", "holds", "lhs", "rhs", "margin")
    rows = [head]
    for c in report.checks:
        holds = {True: "yes", False: "NO", None: "undef"}[c.holds]
        rows.append((c.name, holds, _cell(c.lhs), _cell(c.rhs), _cell(c.margin)))
    widths = [max(len(r[i]) for r in rows) for i in range(len(head))]
    lines = ["  ".join(v.ljust(w) for v, w in zip(r, widths, strict=True)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    out = [
        f"parameters: r_T={p.r_T:g} rho_T={p.rho_T:g} rho_A={p.rho_A:g} nu={p.nu:g} "
        f"omega_A={p.omega_A:g} omega_D={p.omega_D:g}",
        "",
        *lines,
        "",
    ]
    for c in report.checks:
        out.append(f"[{c.name}] {c.note}")
        out.append(f"    depends on: {', '.join(c.depends_on)}")
    out.append("")
    if report.holds:
        out.append("every check holds")
    else:
        out.append(f"{len(report.failed)} of {len(report.checks)} checks do not hold: "
                   + ", ".join(report.failed))
    return "\n".join(out)
