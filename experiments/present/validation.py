"""The validation report as JSON-ready data and as text
(:class:`~experiments.studies.validate_records.ValidationReport`, with its consistency check
of the sets, :class:`~experiments.studies.validate_sets.SetsReport`).

Reads the report only; recomputes nothing. Non-finite numbers are written as JSON ``null``
(:func:`~experiments.present.layout.json_number`). The text ends with
:data:`~experiments.studies.validate_report.CHECKS_PROVE`, what each check proves; its CSV
table is written by :func:`~experiments.studies.validate_report.write_csv`.
"""

from __future__ import annotations

from experiments.present.layout import json_number
from experiments.studies.validate_records import ValidationReport
from experiments.studies.validate_report import CHECKS_PROVE
from experiments.studies.validate_sets import SETS_CHECK, SetsReport

__all__ = ["PRESENTS", "format_report", "format_sets", "report_to_json", "sets_to_json"]

_num = json_number


def _case_json(c) -> dict:
    d = {
        "index": c.index, "kind": c.kind, "params": c.params, "expected": _num(c.expected),
        "boundary_err": _num(c.boundary_err), "rel_err": _num(c.rel_err),
        "beaten": c.beaten, "failed": c.failed,
        "solves": [{
            "role": x.role, "speed": x.speed, "turn_rate": x.turn_rate,
            "start": list(x.start), "target": list(x.target), "t_closed": _num(x.t_closed),
            "word_closed": x.word_closed, "t_ocp": _num(x.t_ocp), "seed": x.seed,
            "success": x.success, "status": x.status, "rel_err": _num(x.rel_err),
            "wall_time": x.wall_time, "endpoint_error": _num(x.endpoint_error),
        } for x in c.solves],
    }
    if c.independent is not None:
        d["independent"] = [_solve_json(s) for s in c.independent]
    if c.disk is not None:
        r = c.disk
        d["disk"] = {
            "kind": r.spec.kind, "draw": r.spec.draw, "role": r.spec.role,
            "speed": r.spec.speed, "turn_rate": r.spec.turn_rate, "start": list(r.spec.start),
            "centre": list(r.spec.centre), "eps": r.spec.eps, "t_closed": _num(r.t_closed),
            "t_ocp": _num(r.t_ocp), "seed": r.seed, "success": r.success, "status": r.status,
            "rel_err": _num(r.rel_err), "beaten": r.beaten, "wall_time": r.wall_time,
            "endpoint_error": _num(r.endpoint_error)}
        if r.independent is not None:
            d["disk"]["independent"] = _solve_json(r.independent)
    if c.knockout is not None:
        d["knockout"] = [{"withheld": list(k.withheld), "t_word_seeded": _num(k.t_word_seeded),
                          "t_best": _num(k.t_best), "gap": _num(k.gap), "alone": k.alone}
                         for k in c.knockout]
    return d


def _solve_json(s) -> dict:
    """One word-free row (an IndependentSolve)."""
    return {"t_independent": _num(s.t_independent), "gap": _num(s.gap), "success": s.success,
            "status": s.status, "best_start": s.best_start, "wall_time": s.wall_time,
            "restarted": s.restarted, "first_gap": _num(s.first_gap),
            "unresolved": s.unresolved}


def _stats_json(s) -> dict:
    return {k: (_num(v) if isinstance(v, float) else v) for k, v in vars(s).items()}


def _independent_json(s, proves=CHECKS_PROVE[1]) -> dict:
    return {"cases": s.cases, "max_gap": _num(s.max_gap), "median_gap": _num(s.median_gap),
            "min_gap": _num(s.min_gap), "beaten": list(s.beaten), "failures": list(s.failures),
            "within_1e-3": _num(s.within_1e3),
            "mesh": {"intervals": s.n_intervals, "discretisation_bound": s.bound},
            "median_solve_time": _num(s.median_solve_time),
            "unresolved": list(s.unresolved), "restarted": list(s.restarted),
            "proves": proves}


def _knockout_json(s) -> dict:
    return {"cases": s.cases, "recovered": s.recovered,
            "recovered_fraction": _num(s.recovered_fraction),
            "word_seeded_alone": s.word_seeded_alone, "not_recovered": list(s.not_recovered),
            "max_gap": _num(s.max_gap)}


def sets_to_json(sets: SetsReport) -> dict:
    """``validate --sets``: each set's boundary on the OCP field against the closed form's.

    Parameters
    ----------
    sets : SetsReport
        From :func:`~experiments.studies.validate_sets.trace_sets_on_ocp`.

    Returns
    -------
    dict
        ``check`` (what it is), ``max_distance`` and per set its name, points, bracketed
        points and distances (length; null where no point was bracketed).
    """
    return {"check": SETS_CHECK, "max_distance": _num(sets.max_distance),
            "sets": [{"name": s.name, "points": s.points, "bracketed": s.bracketed,
                      "max_distance": _num(s.max_distance),
                      "median_distance": _num(s.median_distance)} for s in sets.sets]}


def _sets_lines(sets: SetsReport) -> list[str]:
    out = [f"{SETS_CHECK}: max distance from the closed form's {sets.max_distance:.2e}"]
    return out + [f"  {s.name}: {s.bracketed}/{s.points} points traced, max distance "
                  f"{s.max_distance:.2e}, median {s.median_distance:.2e}" for s in sets.sets]


def format_sets(sets: SetsReport) -> str:
    """``validate --sets`` as text: the largest distance, then a line per set.

    Parameters
    ----------
    sets : SetsReport
        The traced boundaries (the report's ``sets``).

    Returns
    -------
    str
        Distances in length units; the last lines of the validation's text.
    """
    return "\n".join(_sets_lines(sets))


def report_to_json(report) -> dict:
    """JSON-safe dict with keys cases, max_rel_err, median_rel_err, closed_form_beaten,
    ocp_failures, per_kind, n, seed, timings and the mesh (the word-seeded check), plus
    ``independent``, ``knockout`` and ``sets`` when they ran.

    Parameters
    ----------
    report : ValidationReport
        A finished run (:func:`~experiments.studies.validate.run_validation`).

    Returns
    -------
    dict
        Times in time units, wall and CPU times in seconds, non-finite numbers as None;
        ``proves`` holds :data:`CHECKS_PROVE`.
    """
    d = {
        "cases": [_case_json(c) for c in report.cases],
        "max_rel_err": _num(report.max_rel_err),
        "median_rel_err": _num(report.median_rel_err),
        "closed_form_beaten": [_case_json(c) for c in report.closed_form_beaten],
        "ocp_failures": [_case_json(c) for c in report.ocp_failures],
        "per_kind": {k: _stats_json(s) for k, s in report.per_kind.items()},
        "n": report.n,
        "seed": report.seed,
        "median_solve_time": _num(report.median_solve_time),
        "median_seed_time": _num(report.median_seed_time),
        "build_time": report.build_time,
        "wall_time": report.wall_time,
        "cpu_time": _num(report.cpu_time),
        "workers": report.workers,
        "mesh": {"intervals": report.mesh.intervals, "degree": report.mesh.degree,
                 "scheme": report.mesh.scheme},
        "proves": {"word_seeded": CHECKS_PROVE[0], "independent": CHECKS_PROVE[1],
                   "knockout": CHECKS_PROVE[2], "disk": CHECKS_PROVE[3]},
        "disk": {
            "per_kind": {k: _stats_json(s) for k, s in report.disk_per_kind.items()},
            "rows": sum(s.n for s in report.disk_per_kind.values()),
            "max_rel_err": _num(report.disk_max_rel_err),
            "median_rel_err": _num(report.disk_median_rel_err),
            "beaten": [c.index for c in report.disk_beaten],
            "failures": [c.index for c in report.disk_failures],
            "independent": (None if report.disk_independent is None
                            else _independent_json(report.disk_independent, CHECKS_PROVE[3])),
            "proves": CHECKS_PROVE[3]},
    }
    if report.independent is not None:
        d["independent"] = _independent_json(report.independent)
    if report.knockout is not None:
        d["knockout"] = _knockout_json(report.knockout)
    if report.sets is not None:
        d["sets"] = sets_to_json(report.sets)
    return d


def _stats_row(label: str, n: int, fails: int, beaten: int, max_err: float, median_err: float,
               solve: float | None = None, seed: float | None = None) -> str:
    """One line of the word-seeded or disk table (times per target and per seed in ms)."""
    row = f"{label:<20}{n:>6}{fails:>6}{beaten:>8}{max_err:>14.3e}{median_err:>12.3e}"
    return row if solve is None else row + f"{1e3 * solve:>11.2f}{1e3 * seed:>9.2f}"


def _kind_row(kind: str, s) -> str:
    """The line of one kind's KindStats."""
    return _stats_row(kind, s.n, s.n_failures, s.n_beaten, s.max_rel_err, s.median_rel_err,
                      s.median_solve_time, s.median_seed_time)


def _word_seeded_table(report) -> list[str]:
    head = (f"{'kind':<20}{'n':>6}{'fail':>6}{'beaten':>8}{'max rel err':>14}"
            f"{'median':>12}{'ms/target':>11}{'ms/seed':>9}")
    rows = [f"word-seeded check: {report.n} cases, seed {report.seed}, mesh "
            f"{report.mesh.intervals}x{report.mesh.degree} {report.mesh.scheme}",
            head, "-" * len(head)]
    rows += [_kind_row(k, s) for k, s in report.per_kind.items()]
    rows.append("-" * len(head))
    rows.append(_stats_row("all", report.n, len(report.ocp_failures),
                           len(report.closed_form_beaten), report.max_rel_err,
                           report.median_rel_err, report.median_solve_time,
                           report.median_seed_time))
    for c in report.closed_form_beaten:
        rows.append(f"BEATEN case {c.index} ({c.kind}): " + "; ".join(
            f"{x.role} closed {x.t_closed:.10g} ({x.word_closed}) ocp {x.t_ocp:.10g} "
            f"({x.seed}) start {x.start} target {x.target}" for x in c.solves))
    for c in report.ocp_failures:
        rows.append(f"FAILED case {c.index} ({c.kind}): " + "; ".join(
            f"{x.role} {x.status}" for x in c.solves if not x.success))
    if report.disk_per_kind:
        n = sum(s.n for s in report.disk_per_kind.values())
        rows += ["", f"disk rows (within eps of each point-target case's point; word-seeded "
                 f"OCP with the terminal disk constraint): {n} rows", head, "-" * len(head)]
        rows += [_kind_row(k, s) for k, s in report.disk_per_kind.items()]
        rows.append("-" * len(head))
        rows.append(_stats_row("all disk", n, len(report.disk_failures),
                               len(report.disk_beaten), report.disk_max_rel_err,
                               report.disk_median_rel_err))
        for c in report.disk_beaten:
            r = c.disk
            rows.append(f"BEATEN disk case {c.index} ({r.spec.kind}, {r.spec.draw}): closed "
                        f"{r.t_closed:.10g} ocp {r.t_ocp:.10g} ({r.seed}) start {r.spec.start} "
                        f"centre {r.spec.centre} eps {r.spec.eps!r}")
        for c in report.disk_failures:
            rows.append(f"FAILED disk case {c.index} ({c.disk.spec.kind}): {c.disk.status}")
    return rows


def _summary_line(s) -> str:
    """The counts of one IndependentSummary, its case lists cut at 20."""
    def listed(name, idx):
        return f"{name}: {len(idx)} {list(idx)[:20]}"
    return "; ".join([listed("beaten (gap < -1e-7)", s.beaten), listed("failures", s.failures),
                      listed("unresolved (above the bound after a restart)", s.unresolved),
                      listed("restarted", s.restarted),
                      f"{1e3 * s.median_solve_time:.0f} ms/target median"])


def _unresolved_rows(report) -> list[str]:
    """One line per word-free row still above its bound, by case: what disagrees."""
    out = []
    for c in report.cases:
        rows = [(f"{x.role} {list(x.target)}", x.t_closed, s)
                for x, s in zip(c.solves, c.independent or (), strict=False)]
        if c.disk is not None and c.disk.independent is not None:
            r = c.disk
            rows.append((f"disk row ({r.spec.kind}, {r.spec.draw}) centre {list(r.spec.centre)} "
                         f"eps {r.spec.eps:.6g}", r.t_closed, r.independent))
        out += [f"UNRESOLVED case {c.index} ({c.kind}): {what}: closed {t:.10g}, word-free "
                f"{s.t_independent:.10g} (gap {s.gap:+.3e}; first search {s.first_gap:+.3e}, "
                f"then restarted from more generic starts)"
                for what, t, s in rows if s.unresolved]
    return out


def _independent_lines(report) -> list[str]:
    """The independent check's summaries (point and pose rows, disk rows) and its misses."""
    s, d = report.independent, report.disk_independent
    if s is None and d is None:
        return []
    first = s if s is not None else d
    rows = ["", f"independent check (word-free OCP, N = {first.n_intervals}, bound "
            f"{first.bound:.2e}; a gap within [0, bound] agrees)"]
    if s is not None:
        rows += [f"  first {s.cases} cases: gap = (t_independent - t_closed) / t_closed: max "
                 f"{s.max_gap:.3e}, median {s.median_gap:.3e}, min {s.min_gap:.3e}; within "
                 f"1e-3: {s.within_1e3:.4f}", f"  {_summary_line(s)}"]
    if d is not None:
        rows += [f"  disk rows: {d.cases}; gap max {d.max_gap:.3e}, median {d.median_gap:.3e}, "
                 f"min {d.min_gap:.3e}", f"  {_summary_line(d)}"]
    return rows + _unresolved_rows(report)


def format_report(report) -> str:
    """The word-seeded table per kind, the independent check, the knock-out study, the sets,
    the timings, and what each check proves.

    Parameters
    ----------
    report : ValidationReport
        A finished run.

    Returns
    -------
    str
        The text report (per-target and per-seed times in ms, totals in s).
    """
    rows = _word_seeded_table(report)
    rows += _independent_lines(report)
    k = report.knockout
    if k is not None:
        rows += ["", f"knock-out study (optimal word's seed withheld): first {k.cases} cases",
                 f"  recovered within 1e-3 by the remaining seeds plus the word-free search: "
                 f"{k.recovered}/{k.cases} ({k.recovered_fraction:.3f}); by the remaining "
                 f"seeds alone: {k.word_seeded_alone}/{k.cases}"]
        if k.not_recovered:
            rows.append(f"  not recovered: {list(k.not_recovered)[:20]}")
    if report.sets is not None:
        rows += ["", *_sets_lines(report.sets)]
    rows += ["", f"{report.workers} worker process(es); NLP build {report.build_time:.3f} s "
             f"(once per process); total {report.wall_time:.1f} s wall, "
             f"{report.cpu_time:.1f} s CPU", "", "what each check proves:",
             *(f"- {t}" for t in CHECKS_PROVE)]
    return "\n".join(rows)


PRESENTS = ((ValidationReport, report_to_json, format_report),
            (SetsReport, sets_to_json, format_sets))
"""The result types this module presents, with their JSON and text functions (registered by
:mod:`experiments.present` when a report is first presented)."""
