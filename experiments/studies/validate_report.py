"""The validation report: JSON, text and CSV of a
:class:`~experiments.studies.validate.ValidationReport`, and what each check proves.

:data:`CHECKS_PROVE` is the plain-words statement of what each check proves and what it
does not; the text report and ``dubins-defense validate --help`` print it. Non-finite numbers
are written as JSON ``null`` (:func:`experiments.present.json_number`).
"""

from __future__ import annotations

import csv
from pathlib import Path

from experiments.present import json_number

__all__ = ["CHECKS_PROVE", "format_report", "report_to_json", "write_csv"]

CHECKS_PROVE = (
    "word-seeded check: CasADi minimum-time problems seeded with every Dubins word (built "
    "from the closed form's own formulas). Proves: the closed form picks the shortest of its "
    "candidate words and integrates them right. Does not prove: that no word is missing - a "
    "word absent from both the closed form and the seeds would go unseen.",
    "independent check: a word-free minimum-time problem (uniform mesh of N intervals, each "
    "an exact arc, generic starts only). Proves: a search that knows no Dubins word found no "
    "shorter path, and landed within its discretisation bound 8/N^2 above the closed form "
    "(the two agree). A row above the bound is searched again from more generic starts; "
    "still above it, it is unresolved (listed by case; exit status 1): the search missed or "
    "the closed form is too short. Does not prove optimality: it is a local search, so "
    "'no shorter path found'.",
    "knock-out study: the word-seeded problem without the optimal word's seed, plus the "
    "word-free search, still finds the optimum within 1e-3: evidence that a missing word "
    "would be caught.",
    "disk rows: the minimum time to come within a capture radius eps of each case's point "
    "(the closed form of reach.dubins.disk) against both checks with the terminal "
    "constraint |x(T) - P| <= eps: the word-seeded problem (seeded with the closed form's "
    "path and every word's path to the centre, cut at the disk, so it can follow a wrong "
    "closed form) and the word-free one (starts aimed at the disk's centre and rim, none "
    "from the closed form). They prove the same as above for the disk time, and say "
    "nothing about the point and pose rows.",
)
"""What each check proves and what it does not, in plain words: the word-seeded check, the
independent check, the knock-out study, the disk rows (four strings, printed as they are)."""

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
        d["sets"] = report.sets.to_json()
    return d


def _word_seeded_table(report) -> list[str]:
    head = (f"{'kind':<20}{'n':>6}{'fail':>6}{'beaten':>8}{'max rel err':>14}"
            f"{'median':>12}{'ms/target':>11}{'ms/seed':>9}")
    rows = [f"word-seeded check: {report.n} cases, seed {report.seed}, mesh "
            f"{report.mesh.intervals}x{report.mesh.degree} {report.mesh.scheme}",
            head, "-" * len(head)]
    for k, s in report.per_kind.items():
        rows.append(f"{k:<20}{s.n:>6}{s.n_failures:>6}{s.n_beaten:>8}{s.max_rel_err:>14.3e}"
                    f"{s.median_rel_err:>12.3e}{1e3 * s.median_solve_time:>11.2f}"
                    f"{1e3 * s.median_seed_time:>9.2f}")
    rows.append("-" * len(head))
    rows.append(f"{'all':<20}{report.n:>6}{len(report.ocp_failures):>6}"
                f"{len(report.closed_form_beaten):>8}{report.max_rel_err:>14.3e}"
                f"{report.median_rel_err:>12.3e}{1e3 * report.median_solve_time:>11.2f}"
                f"{1e3 * report.median_seed_time:>9.2f}")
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
        for k, s in report.disk_per_kind.items():
            rows.append(f"{k:<20}{s.n:>6}{s.n_failures:>6}{s.n_beaten:>8}"
                        f"{s.max_rel_err:>14.3e}{s.median_rel_err:>12.3e}"
                        f"{1e3 * s.median_solve_time:>11.2f}{1e3 * s.median_seed_time:>9.2f}")
        rows.append("-" * len(head))
        rows.append(f"{'all disk':<20}{n:>6}{len(report.disk_failures):>6}"
                    f"{len(report.disk_beaten):>8}{report.disk_max_rel_err:>14.3e}"
                    f"{report.disk_median_rel_err:>12.3e}")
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
        rows += ["", *report.sets.format_lines()]
    rows += ["", f"{report.workers} worker process(es); NLP build {report.build_time:.3f} s "
             f"(once per process); total {report.wall_time:.1f} s wall, "
             f"{report.cpu_time:.1f} s CPU", "", "what each check proves:",
             *(f"- {t}" for t in CHECKS_PROVE)]
    return "\n".join(rows)


_CSV_SOLVE = ("role", "speed", "turn_rate", "x0", "y0", "psi0", "tx", "ty", "tpsi",
              "t_closed", "word_closed", "t_ocp", "seed", "success", "status", "rel_err",
              "wall_time")


_CSV_DISK = ("kind", "draw", "eps", "t_closed", "t_ocp", "seed", "success", "beaten",
             "rel_err", "gap")


def write_csv(report, path: str | Path) -> Path:
    """One row per case; solve columns suffixed _1 and _2 (the second empty but for the
    dominance boundary); ``gap_1``/``gap_2`` the independent gaps when checked; the disk
    row's columns prefixed ``disk_`` (empty for a pose case).

    Parameters
    ----------
    report : ValidationReport
        A finished run.
    path : str or Path
        The CSV file to write (overwritten).

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    cols = ["index", "kind", "params", "expected", "boundary_err", "rel_err", "beaten",
            "failed"] + [f"{c}_{j}" for j in (1, 2) for c in (*_CSV_SOLVE, "gap")] + [
                f"disk_{c}" for c in _CSV_DISK]
    with path.open("w", newline="") as fh:
        wr = csv.writer(fh)
        wr.writerow(cols)
        for c in report.cases:
            row = [c.index, c.kind, c.params, repr(c.expected), repr(c.boundary_err),
                   repr(c.rel_err), int(c.beaten), int(c.failed)]
            for j in range(2):
                if j < len(c.solves):
                    x = c.solves[j]
                    tgt = list(x.target) + [""] * (3 - len(x.target))
                    row += [x.role, repr(x.speed), repr(x.turn_rate), *map(repr, x.start),
                            *(repr(v) if v != "" else "" for v in tgt), repr(x.t_closed),
                            x.word_closed, repr(x.t_ocp), x.seed, int(x.success), x.status,
                            repr(x.rel_err), repr(x.wall_time),
                            "" if c.independent is None else repr(c.independent[j].gap)]
                else:
                    row += [""] * (len(_CSV_SOLVE) + 1)
            r = c.disk
            if r is None:
                row += [""] * len(_CSV_DISK)
            else:
                row += [r.spec.kind, r.spec.draw, repr(r.spec.eps), repr(r.t_closed),
                        repr(r.t_ocp), r.seed, int(r.success), int(r.beaten), repr(r.rel_err),
                        "" if r.independent is None else repr(r.independent.gap)]
            wr.writerow(row)
    return path
