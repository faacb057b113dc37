"""Parameter sweeps: the full analysis (and the assumption checks) over a grid.

Each grid point is one record: the parameters, a status (``ok``, ``invalid`` with the
reason, or ``error``), every quantity ``analyze`` reports for each reading, and every
``check`` result. Points run on local processes or on a Dask ``distributed`` cluster; the
driver writes each finished point atomically to ``points/<key>.json`` under the output
folder, so an interrupted sweep resumes where it stopped and its partial results are never
corrupt. At the end the points are gathered into one tidy table (Parquet when pyarrow is
installed, CSV otherwise) beside a JSON manifest of the inputs and the toolkit version.
The grid (:class:`SweepSpec`) and the outcome (:class:`SweepResult`) are defined in
:mod:`experiments.studies.sweep_grid`.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Iterable, Sequence
from pathlib import Path

from experiments.io.files import FolderLock, write_json
from experiments.io.progress import progress_bar
from experiments.io.workers import default_workers, run_jobs
from experiments.studies.sweep_grid import (
    PARAM_NAMES,
    SWEEP_SEARCH,
    SweepResult,
    SweepSpec,
    point_key,
)
from experiments.studies.sweep_store import (
    STATUSES,
    check_fields,
    columns,
    kept_point,
    point_problem,
    points_store,
    reading_fields,
    spec_record,
    write_table,
)
from reach.game import Analysis, SearchOptions, analyze_reading, check_assumptions
from reach.params import GameParams

__all__ = ["READING_FIELDS", "STATUSES", "GridMismatch", "SchedulerUnreachable", "SweepResult",
           "SweepSpec", "columns", "evaluate_point", "finished_points", "point_key",
           "point_problem", "run_sweep"]

#: The quantities of a reading's JSON record (experiments.present) kept per point; beside
#: them ``<reading>.note`` says why a reading's values are blank (r_D* undefined, ...).
READING_FIELDS = (
    "r_D_star", "t_A_star", "p1", "p2", "percentage_inf",
    "capture_circle_radius", "theta_cap", "capture_time",
)


class GridMismatch(ValueError):
    """The output folder holds the manifest of another grid (or other readings, checks)."""


class SchedulerUnreachable(ValueError):
    """The Dask scheduler did not answer (its address is wrong or nothing listens there)."""


def evaluate_point(
    values: dict[str, float], readings: Sequence[str], checks: bool = True
) -> dict:
    """One grid point: the record of parameters, status, analysis and checks.

    Never raises for bad parameters or a failed analysis; the record says what happened.

    Parameters
    ----------
    values : dict of str to float
        The point's parameters (keys :data:`PARAM_NAMES`).
    readings : sequence of str
        Readings of r_D* to evaluate.
    checks : bool
        Also run the assumption checks.

    Returns
    -------
    dict
        The parameters, ``status`` (``ok``, ``invalid`` or ``error``) and ``reason``, the
        ``<reading>.<field>`` values of :data:`READING_FIELDS` and the checks' ``holds`` and
        ``margin``.
    """
    row: dict = {k: float(values[k]) for k in PARAM_NAMES}
    try:
        params = GameParams(**{k: values[k] for k in PARAM_NAMES})
    except ValueError as exc:
        row.update(status="invalid", reason=str(exc))
        return row
    try:
        results = {}
        for reading in readings:
            res = analyze_reading(params, reading)
            results[reading] = res
            rec = reading_fields(res)
            for f in READING_FIELDS:
                row[f"{reading}.{f}"] = rec[f]
            blank = [f for f in READING_FIELDS if rec[f] is None]
            row[f"{reading}.note"] = (_blank_reason(rec, blank) if blank else "")
        if checks:
            report = check_assumptions(params, Analysis(params, results),
                                       SearchOptions(**SWEEP_SEARCH))
            row.update(check_fields(report))
    except Exception as exc:  # noqa: BLE001 - a sweep records every failure, never crashes
        row.update(status="error", reason=f"{type(exc).__name__}: {exc}")
        return row
    row.update(status="ok", reason="")
    return row


def _blank_reason(rec: dict, blank: list[str]) -> str:
    """Why a reading's fields are blank: its note (e.g. r_D* undefined), else their names."""
    text = " ".join(str(rec.get("note") or "").split())
    return text or f"undefined: {', '.join(blank)}"


def finished_points(spec: SweepSpec, out_dir: str | Path) -> int:
    """How many of the grid's points have a finished, verified record under ``out_dir/points``.

    Parameters
    ----------
    spec : SweepSpec
        The grid.
    out_dir : path
        The sweep's output folder.

    Returns
    -------
    int
        The number of points a resumed run would reuse.
    """
    store = points_store(Path(out_dir))
    readings = tuple(spec.readings)
    return sum(kept_point(store, point_key(p, readings, spec.checks), p, spec, READING_FIELDS)
               is not None for p in spec.points())


def _check_manifest(out: Path, spec: SweepSpec) -> None:
    """Refuse (:class:`GridMismatch`) when ``out`` holds the manifest of another grid."""
    try:
        old = json.loads((out / "manifest.json").read_text())["spec"]
    except (OSError, ValueError, KeyError, TypeError):
        return  # no (readable) manifest: nothing to replace by mistake
    new = json.loads(json.dumps(spec_record(spec)))
    if old != new:
        def axes(s):
            return " ".join(f"{k}={','.join(f'{v:g}' for v in vals)}"
                            for k, vals in s.get("axes", {}).items())
        raise GridMismatch(f"it holds another sweep ({axes(old)}; readings "
                           f"{','.join(old.get('readings', []))}; checks {old.get('checks')})")


def _connect(scheduler: str, timeout: float):
    """A Dask client of ``scheduler``, or :class:`SchedulerUnreachable` within ``timeout``."""
    # optional dependency (the dask extra), needed only with --scheduler
    from distributed import Client

    try:
        return Client(scheduler, timeout=timeout)
    except ImportError:
        raise
    except (OSError, ValueError, TypeError) as exc:
        raise SchedulerUnreachable(
            f"no Dask scheduler answered within {timeout:g} s "
            f"({' '.join(str(exc).split()) or type(exc).__name__})") from None


def run_sweep(
    spec: SweepSpec,
    out_dir: str | Path,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = False,
    overwrite: bool = False,
    scheduler_timeout: float = 10.0,
    on_start: Callable[[], object] | None = None,
    provenance: dict | None = None,
    warn: Callable[[str], object] | None = None,
) -> SweepResult:
    """Run (or resume) a sweep and write its table and manifest into ``out_dir``.

    Parameters
    ----------
    spec : SweepSpec
    out_dir : path
        Output folder; ``points/`` inside it holds one JSON file per finished point.
    workers : int, optional
        Local processes (default: all cores); ignored with ``scheduler``.
    scheduler : str, optional
        Address of a Dask distributed scheduler (e.g. ``tcp://127.0.0.1:8786``).
    progress : bool
        A progress bar on stderr.
    overwrite : bool
        Replace the table and manifest of another grid in ``out_dir``; without it such a
        folder raises :class:`GridMismatch` before any work.
    scheduler_timeout : float
        Seconds to wait for ``scheduler`` to answer; then :class:`SchedulerUnreachable`,
        with nothing written (s).
    on_start : callable, optional
        Called once the folder is checked and the scheduler connected, before the points
        run (e.g. to print a start note only when the run really starts).
    provenance : dict, optional
        The run's provenance (:func:`experiments.io.provenance.provenance`), written into
        the manifest.
    warn : callable, optional
        Called with one line per point file not reused and per failed Dask task.

    Raises
    ------
    GridMismatch
        ``out_dir`` holds another grid's manifest (and not ``overwrite``).
    experiments.io.files.FolderBusy
        Another run holds ``out_dir``.

    Returns
    -------
    SweepResult
        Where the table and manifest were written, the point counts and one row per point.
    """
    out = Path(out_dir)
    if not overwrite:
        _check_manifest(out, spec)
    client = None if scheduler is None else _connect(scheduler, scheduler_timeout)
    try:
        with FolderLock(out):  # made now: nothing is written into a refused folder
            if not overwrite:  # another run may have finished between the check and the lock
                _check_manifest(out, spec)
            if on_start is not None:
                on_start()
            return _run(spec, out, points_store(out, warn), workers, client, progress,
                        provenance, warn or (lambda line: None))
    finally:
        if client is not None:
            client.close()


def _run(spec, out, store, workers, client, progress, provenance, warn) -> SweepResult:
    """:func:`run_sweep` once the folder is checked and the client (or None) connected."""
    readings = tuple(spec.readings)
    points = spec.points()
    keys = [point_key(p, readings, spec.checks) for p in points]
    rows: dict[str, dict] = {}
    todo = []
    for key, p in zip(keys, points, strict=True):
        rec = kept_point(store, key, p, spec, READING_FIELDS)
        if rec is None:
            todo.append((key, p))
        else:
            rows[key] = rec
    n_reused = len(rows)
    bar = progress_bar(len(todo), "sweep", "point", progress)
    try:
        for key, rec, keep in _execute(todo, readings, spec.checks, workers, client, warn):
            if keep:
                store.save(key, rec)
            rows[key] = rec
            bar.update(1)
    finally:
        bar.close()
    ordered = tuple(rows[k] for k in keys)
    table = write_table(out, ordered, columns(spec, ordered, READING_FIELDS))
    manifest = out / "manifest.json"
    write_json(manifest, {
        "provenance": provenance,
        "spec": spec_record(spec),
        "n_points": len(points),
        "table": table.name,
        "keys": keys,
    })
    return SweepResult(spec=spec, out_dir=out, table=table, manifest=manifest,
                       n_points=len(points), n_computed=len(todo), n_reused=n_reused,
                       rows=ordered)


def _evaluate_job(job: tuple[dict, Sequence[str], bool]) -> dict:
    return evaluate_point(*job)


def _execute(todo, readings, checks, workers, client,
             warn) -> Iterable[tuple[str, dict, bool]]:
    """Yield (key, record, keep) as points finish, on Dask (``client``), local processes,
    or inline; a failed Dask task gives an error record that is not kept."""
    if not todo:
        return
    if client is not None:
        # optional dependency (the dask extra), needed only with --scheduler
        from distributed import as_completed

        futs = {client.submit(evaluate_point, p, readings, checks, pure=False): (key, p)
                for key, p in todo}
        try:
            for fut in as_completed(futs):
                key, p = futs[fut]
                try:
                    yield key, fut.result(), True
                except Exception as exc:  # noqa: BLE001 - the cluster's failure, one line
                    reason = " ".join(f"{type(exc).__name__}: {exc}".split())
                    warn(f"point {_point_label(p)}: the Dask task failed ({reason}); not "
                         "kept, a rerun computes it again")
                    yield key, _failed_record(p, f"dask task failed: {reason}"), False
        except BaseException:
            client.cancel(list(futs))
            raise
        return
    jobs = [(p, readings, checks) for _, p in todo]
    for i, rec in run_jobs(_evaluate_job, jobs, default_workers(workers)):
        yield todo[i][0], rec, True


def _point_label(values: dict) -> str:
    return " ".join(f"{k}={float(values[k]):g}" for k in PARAM_NAMES)


def _failed_record(values: dict, reason: str) -> dict:
    row: dict = {k: float(values[k]) for k in PARAM_NAMES}
    row.update(status="error", reason=reason)
    return row
