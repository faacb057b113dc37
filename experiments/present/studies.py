"""The studies' results as JSON-ready dicts and text: a parameter sweep, and the guaranteed
region G with its breach search.

Reads result objects only; recomputes nothing. G's results are in the head-on local frame
(target at the origin, defender (r, 0, 0), intruder (r + rho_A, 0, pi)).
"""

from __future__ import annotations

from experiments.present.game import path_to_json
from experiments.present.layout import json_number, params_line
from experiments.studies.guaranteed import TIE_TOL, GuaranteedReport
from experiments.studies.sweep_grid import SweepResult, SweepSpec
from experiments.studies.sweep_store import spec_record
from reach.params import CERTIFICATE_STATEMENT, certified_claim

__all__ = [
    "format_guaranteed",
    "format_sweep",
    "guaranteed_to_json",
    "sweep_spec_to_json",
    "sweep_to_json",
]

# ------------------------------------------------------------------------------ sweep


def sweep_spec_to_json(spec: SweepSpec) -> dict:
    """The grid as the manifest records it: the storage format
    (:func:`experiments.studies.sweep_store.spec_record`) shown as it is.

    Parameters
    ----------
    spec : SweepSpec
        A sweep's grid, readings and checks.

    Returns
    -------
    dict
        JSON-ready: axes, fixed, readings, checks, as_worded_search.
    """
    return spec_record(spec)


def sweep_to_json(res: SweepResult) -> dict:
    """Where the table and manifest are, and how many points were computed, reused, invalid
    or failed.

    Parameters
    ----------
    res : SweepResult
        A finished sweep.

    Returns
    -------
    dict
        Paths of the table and manifest, and the point counts.
    """
    return {
        "table": str(res.table), "manifest": str(res.manifest), "n_points": res.n_points,
        "computed": res.n_computed, "reused": res.n_reused,
        "invalid": res.n_invalid, "errors": res.n_errors,
    }


SWEEP_TABLE_ROWS = 12
"""Grid points the text summary of a sweep shows (the first ones; the table has them all)."""


def _cell(v) -> str:
    if v is None or v == "":
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def format_sweep(res: SweepResult) -> str:
    """:func:`sweep_to_json`, one ``key value`` line each, then a short table of the swept
    values: per point the swept parameters, its status, and r_D* and percentage(inf) per
    reading (``-`` where undefined; the table file gives the reason in ``<reading>.note``).

    Parameters
    ----------
    res : SweepResult
        A finished sweep.

    Returns
    -------
    str
        The counts, then the table (at most ``SWEEP_TABLE_ROWS`` points).
    """
    lines = [f"{k:10} {v}" for k, v in sweep_to_json(res).items()]
    names = [n for n, _ in res.spec.axes]
    cols = [*names, "status"]
    for r in res.spec.readings:
        cols += [f"{r} r_D*", f"{r} pct(inf)"]
    body = []
    for row in res.rows[:SWEEP_TABLE_ROWS]:
        cells = [_cell(row.get(n)) for n in names] + [str(row.get("status", ""))]
        for r in res.spec.readings:
            cells += [_cell(row.get(f"{r}.r_D_star")), _cell(row.get(f"{r}.percentage_inf"))]
        body.append(cells)
    widths = [max(len(c), *(len(b[i]) for b in body)) for i, c in enumerate(cols)]
    lines.append("")
    lines.append("  ".join(c.rjust(w) for c, w in zip(cols, widths, strict=True)))
    lines += ["  ".join(c.rjust(w) for c, w in zip(b, widths, strict=True)) for b in body]
    if len(res.rows) > SWEEP_TABLE_ROWS:
        lines.append(f"... {len(res.rows) - SWEEP_TABLE_ROWS} more points in {res.table}")
    return "\n".join(lines)


# ------------------------------------------------------------------------------ guaranteed


def guaranteed_to_json(rep: GuaranteedReport) -> dict:
    """The report as a JSON-ready dict (local frame; ``null`` where undefined).

    Parameters
    ----------
    rep : GuaranteedReport
        The guaranteed region and breach search at one engagement.

    Returns
    -------
    dict
        The JSON-ready record (lengths, times; head-on local frame).
    """
    g = rep.region
    b = rep.breach
    best = b.best
    out = {
        "params": rep.params.as_dict(),
        "frame": "head-on local: target at the origin, defender (r, 0, 0), intruder "
                 "(r + rho_A, 0, pi)",
        "r": rep.r,
        "r_source": rep.r_source,
        "resolution": {"spacing": g.resolution.spacing, "headings": g.resolution.headings,
                       "primitive_length": g.primitive_length},
        "G": {
            "area": g.area,
            "n_loops": len(g.loops),
            "loops": [lp.vertices.tolist() for lp in g.loops],
            "closest_point": list(rep.closest_point),
            "closest_distance": json_number(rep.closest_distance),
            "meets_target": rep.meets_target,
            "n_states": g.n_states,
            "truncated": g.truncated,
            "timings": g.timings.as_dict(),
        },
        "C": {"area": rep.area_C, "n_loops": len(rep.dominance.loops)},
        "breach": {
            "breached": b.breached,
            "margin": json_number(b.margin),
            "family": best.family if best else None,
            "parameters": list(best.parameters) if best else None,
            "entry_point": list(best.entry) if best else None,
            "min_at": list(best.margin.point) if best else None,
            "min_at_jump": best.margin.at_jump if best else None,
            "path": path_to_json(best.path) if best else None,
            "by_family": {k: json_number(v.value) for k, v in b.by_family.items()},
            "n_candidates": b.n_candidates,
            # the families' best paths within TIE_TOL of the best margin (1: unique)
            "tied": [{"family": c.family, "margin": json_number(c.value),
                      "word": c.path.word, "entry_point": list(c.entry)} for c in rep.tied],
            "tie_tol": TIE_TOL,
            "capture_condition": rep.params.capture_condition,
            "certifies": certified_claim(rep.params.capture_radius) if b.breached else None,
        },
        "guaranteed_r_D_star": None,
        "wall_time": rep.wall_time,
    }
    if rep.radius is not None:
        rr = rep.radius
        out["guaranteed_r_D_star"] = {
            "r_D_star": json_number(rr.r_D), "t_A_star": json_number(rr.t_A),
            "closest_point_local": list(rr.closest_point) if rr.closest_point else None,
            "feasible_radii": [list(iv) for iv in rr.feasible_set],
            "note": rr.note,
        }
    return out


def format_guaranteed(rep: GuaranteedReport) -> str:
    """A short human-readable summary: the lattice, G against C, the best breach path.

    Parameters
    ----------
    rep : GuaranteedReport
        The guaranteed region and breach search at one engagement.

    Returns
    -------
    str
        The summary, several lines.
    """
    p = rep.params
    g = rep.region
    b = rep.breach
    lines = [
        params_line(p),
        f"engagement radius r = {rep.r:.6g} ({rep.r_source}); head-on local frame",
        f"lattice: {g.resolution.label()}, primitive {g.primitive_length:.4g}, "
        f"{g.n_states} states, {g.timings.total:.2f} s"
        + (" (TRUNCATED)" if g.truncated else ""),
        f"G: area {g.area:.4f} (C: {rep.area_C:.4f}), {len(g.loops)} boundary loop(s)",
        f"closest approach of G to the target centre: {rep.closest_distance:.6g} at "
        f"({rep.closest_point[0]:.6g}, {rep.closest_point[1]:.6g}); r_T = {p.r_T:g}: "
        + ("G MEETS the target" if rep.meets_target else "G misses the target"),
    ]
    if b.best is None:
        lines.append("breach search: no candidate path enters the target")
    else:
        best = b.best
        verdict = (f"certified breach for {p.capture_condition}: "
                   f"{certified_claim(p.capture_radius)}" if b.breached else
                   f"no certified breach found for {p.capture_condition} (not a proof of "
                   "capture)")
        lines += [
            f"breach search: best margin {best.value:+.6g} ({best.family}), {verdict}",
            f"  path {best.path.word} segments "
            + "(" + ", ".join(f"{s:.6g}" for s in best.path.segments) + ")"
            + f", enters the target at ({best.entry[0]:.6g}, {best.entry[1]:.6g})",
            f"  tightest at ({best.margin.point[0]:.6g}, {best.margin.point[1]:.6g}), "
            f"t = {best.margin.time:.6g}" + (" (turning-circle entry)"
                                             if best.margin.at_jump else ""),
            "  by family: " + ", ".join(f"{k} {v.value:+.4g}" for k, v in b.by_family.items()),
        ]
        tied = rep.tied
        if len(tied) > 1:
            tol = f"{TIE_TOL:g}".replace("e-0", "e-")  # 1e-9
            lines.append(
                f"  the best path is not unique: {len(tied)} families' best paths tie within "
                f"{tol} of its margin: " + "; ".join(
                    f"{c.family} {c.path.word} enters at ({c.entry[0]:.6g}, {c.entry[1]:.6g})"
                    for c in tied))
    lines.append(f"certificates: {CERTIFICATE_STATEMENT}")
    if rep.radius is not None:
        rr = rep.radius
        lines.append("guaranteed r_D*: " + ("undefined" if rr.r_D is None else
                                            f"{rr.r_D:.6g} (t_A* = {rr.t_A:.6g})")
                     + f"; {rr.note}")
    return "\n".join(lines)
