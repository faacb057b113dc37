"""A sweep's points kept on disk and its table: which kept record may be reused for a point
(:func:`point_problem`), the points' store (:func:`points_store`), and the table with its
columns in a fixed order (:func:`columns`, :func:`write_table`); the stored form of a
reading and of the checks at a point (:func:`reading_fields`, :func:`check_fields`) and of
the grid in the manifest
(:func:`spec_record`). These are the storage format, defined here and not by
:mod:`experiments.present`, so that a change of what the commands print never changes what a
resumed sweep reads back.

The runner is :mod:`experiments.studies.sweep`; the record's reading fields are its
``READING_FIELDS``, passed in.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Sequence
from pathlib import Path

from experiments.io.checkpoint import MISSING, Checkpoint
from experiments.io.files import atomic_write
from experiments.io.provenance import param_json_value
from experiments.studies.sweep_grid import PARAM_NAMES, SWEEP_SEARCH, SweepSpec
from reach.game import AssumptionReport, ReadingResult

__all__ = ["STATUSES", "check_fields", "columns", "kept_point", "point_problem", "points_store",
           "reading_fields", "spec_record", "write_table"]

STATUSES = ("ok", "invalid", "error")
"""A point's ``status``: computed, parameters refused (``reason`` says why), or failed."""


def point_problem(rec: object, values: dict[str, float], readings: Sequence[str],
                  checks: bool, fields: Sequence[str]) -> str | None:
    """Why a kept record cannot be reused for the point ``values`` (None: it can).

    Parameters
    ----------
    rec : object
        The record read back.
    values : dict of str to float
        The point's parameters.
    readings : sequence of str
        The readings the sweep evaluates.
    checks : bool
        Whether the sweep runs the checks.
    fields : sequence of str
        The fields kept per reading (``<reading>.<field>``).

    Returns
    -------
    str or None
        The first fault: not a record, another point's parameters, an unknown status, a
        non-finite or non-numeric value, a missing field.
    """
    if not isinstance(rec, dict):
        return f"holds a {type(rec).__name__}, not a point record"
    for k in PARAM_NAMES:
        if rec.get(k) != float(values[k]):
            return f"{k} is {rec.get(k)!r}, not {float(values[k])!r}"
    if rec.get("status") not in STATUSES or not isinstance(rec.get("reason"), str):
        return "no valid status and reason"
    for k, v in rec.items():
        if k in PARAM_NAMES:  # equal to the point's own (an infinite turn rate: holonomic)
            continue
        if isinstance(v, float) and not math.isfinite(v):
            return f"{k} is not finite"
        if not (v is None or isinstance(v, bool | int | float | str)):
            return f"{k} is a {type(v).__name__}"
    if rec["status"] == "ok":
        missing = [f"{r}.{f}" for r in readings for f in fields
                   if f"{r}.{f}" not in rec]
        if missing:
            return f"no {missing[0]}"
        if checks and not any(k.startswith("check.") for k in rec):
            return "no checks"
    return None


def points_store(out: Path, warn: Callable[[str], object] | None = None) -> Checkpoint:
    """The checkpoint of a sweep's points: ``out/points``, one unit per point key.

    Parameters
    ----------
    out : Path
        The sweep's output folder.
    warn : callable, optional
        Called with one line per point file not reused.

    Returns
    -------
    Checkpoint
    """
    return Checkpoint(out / "points", "sweep", {"unit": "grid point"}, warn)


def kept_point(store: Checkpoint, key: str, values: dict, spec: SweepSpec,
               fields: Sequence[str]) -> dict | None:
    """The kept record of point ``values`` if it verifies (:func:`point_problem`), else None.

    Parameters
    ----------
    store : Checkpoint
        :func:`points_store`.
    key : str
        The point's key (:func:`experiments.studies.sweep_grid.point_key`).
    values : dict
        Its parameters.
    spec : SweepSpec
        The grid (readings, checks).
    fields : sequence of str
        The fields kept per reading.

    Returns
    -------
    dict or None
    """
    rec = store.load(key, lambda r: point_problem(r, values, spec.readings, spec.checks,
                                                  fields))
    return None if rec is MISSING else rec


def columns(spec: SweepSpec, rows: Sequence[dict], fields: Sequence[str]) -> list[str]:
    """The table's columns in a fixed order, the same for a fresh run and a resumed one:
    the parameters, status and reason, each reading's fields and note, then the rest
    (the checks) sorted by name.

    Parameters
    ----------
    spec : SweepSpec
        The grid.
    rows : sequence of dict
        Its records.
    fields : sequence of str
        The fields kept per reading.

    Returns
    -------
    list of str
    """
    head = [*PARAM_NAMES, "status", "reason"]
    for r in spec.readings:
        head += [f"{r}.{f}" for f in fields] + [f"{r}.note"]
    seen = set(head)
    rest = sorted({k for row in rows for k in row} - seen)
    return head + rest


def write_table(out: Path, rows: Sequence[dict], cols: list[str]) -> Path:
    """One tidy table, a row per point (Parquet if pyarrow is importable, else CSV).

    Parameters
    ----------
    out : Path
        The sweep's output folder.
    rows : sequence of dict
        The points' records, in grid order.
    cols : list of str
        The columns (:func:`columns`).

    Returns
    -------
    Path
        ``out/results.parquet`` or ``out/results.csv``.
    """
    try:
        import pyarrow as pa  # optional dependency (the parquet extra)
        import pyarrow.parquet as pq  # optional, as above
    except ImportError:

        def w(tmp: Path) -> None:
            with open(tmp, "w", newline="") as fh:
                wr = csv.DictWriter(fh, fieldnames=cols)
                wr.writeheader()
                for r in rows:
                    wr.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in cols})

        return atomic_write(out / "results.csv", w)

    def wp(tmp: Path) -> None:
        pq.write_table(pa.table({k: [r.get(k) for r in rows] for k in cols}), tmp)

    return atomic_write(out / "results.parquet", wp)


def _finite(x) -> float | None:
    """``float(x)`` when finite, else None (a blank cell of the table, ``null`` in a record)."""
    return None if x is None or not math.isfinite(float(x)) else float(x)


def reading_fields(r: ReadingResult) -> dict[str, float | str | None]:
    """One reading's values as a point's record keeps them: r_D_star, t_A_star, p1, p2,
    percentage_inf, capture_circle_radius, theta_cap, capture_time (None where undefined),
    and ``note``, the reading's notes joined by "; " (why a value is undefined).

    Parameters
    ----------
    r : ReadingResult
        One reading's result at the point.

    Returns
    -------
    dict
        Lengths and times in the paper's units, theta_cap in radians (local frame).
    """
    cap = r.capture
    notes = [r.radius.note, *r.notes]
    if cap is not None and cap.note:
        notes.append(f"capture point: {cap.note}")
    return {
        "r_D_star": _finite(r.r_D), "t_A_star": _finite(r.t_A),
        "p1": _finite(r.p1), "p2": _finite(r.p2),
        "percentage_inf": _finite(r.percentage_inf),
        "capture_circle_radius": _finite(cap.capture_circle_radius) if cap else None,
        "theta_cap": _finite(cap.theta_cap) if cap else None,
        "capture_time": _finite(cap.capture_time) if cap else None,
        "note": "; ".join(n for n in notes if n),
    }


def check_fields(report: AssumptionReport) -> dict[str, bool | float | None]:
    """The assumption checks at a point as its record keeps them: ``check.<name>.holds`` and
    ``check.<name>.margin`` (None where not finite) for each check.

    Parameters
    ----------
    report : AssumptionReport
        The checks at the point.

    Returns
    -------
    dict
        The margins in each check's own units.
    """
    out: dict[str, bool | float | None] = {}
    for c in report.checks:
        out[f"check.{c.name}.holds"] = bool(c.holds)
        out[f"check.{c.name}.margin"] = _finite(c.margin)
    return out


def spec_record(spec: SweepSpec) -> dict:
    """The grid as the manifest stores it (and a rerun compares): the axes, the fixed
    parameters, the readings, the checks and, when checked, the as-worded search options.

    Parameters
    ----------
    spec : SweepSpec
        The sweep's grid and options.

    Returns
    -------
    dict
        JSON-ready.
    """
    return {
        "axes": {n: [param_json_value(x) for x in v] for n, v in spec.axes},
        "fixed": {n: param_json_value(x) for n, x in spec.fixed},
        "readings": list(spec.readings),
        "checks": spec.checks,
        "as_worded_search": SWEEP_SEARCH if spec.checks else None,
    }
