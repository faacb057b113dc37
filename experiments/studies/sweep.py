"""Parameter sweeps: the full analysis (and the assumption checks) over a grid.

Each grid point is one record: the parameters, a status (``ok``, ``invalid`` with the
reason, or ``error``), every quantity ``analyze`` reports for each reading, and every
``check`` result. Points run on local processes or on a Dask ``distributed`` cluster; the
driver writes each finished point atomically to ``points/<key>.json`` under the output
folder, so an interrupted sweep resumes where it stopped and its partial results are never
corrupt. At the end the points are gathered into one tidy table (Parquet when pyarrow is
installed, CSV otherwise) beside a JSON manifest of the inputs and the toolkit version.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from experiments.io import atomic_write, process_pool

__all__ = ["SweepResult", "SweepSpec", "evaluate_point", "run_sweep"]

PARAM_NAMES = ("r_T", "rho_T", "rho_A", "nu", "omega_A", "omega_D")
# A lighter search behind assumption1_as_worded than check's default (12 shapes, not 48):
# it costs most of a point otherwise. A point where it finds no witness says so in its note.
SWEEP_SEARCH = {"n_shapes": 12, "n_refine": 1, "max_evals": 15, "n_verify": 2, "seed": 0}

READING_FIELDS = (
    "r_D_star", "t_A_star", "p1", "p2", "percentage_inf",
    "capture_radius", "theta_cap", "capture_time",
)


@dataclass(frozen=True)
class SweepSpec:
    """The grid: swept axes (name -> values) over fixed values of the other parameters.

    Parameters not named in ``axes`` or ``fixed`` take the paper's values.
    """

    axes: tuple[tuple[str, tuple[float, ...]], ...]
    fixed: tuple[tuple[str, float], ...] = ()
    readings: tuple[str, ...] = ("pointwise", "head-on")
    checks: bool = True  # run reach.game.assumptions per point (the costly part of a point)

    def __post_init__(self) -> None:
        names = [n for n, _ in self.axes] + [n for n, _ in self.fixed]
        for n in names:
            if n not in PARAM_NAMES:
                raise ValueError(f"unknown parameter {n!r}; sweepable: {', '.join(PARAM_NAMES)}")
        if len(set(names)) != len(names):
            raise ValueError("a parameter is given twice (swept and fixed, or swept twice)")
        for n, vals in self.axes:
            if len(vals) < 1:
                raise ValueError(f"axis {n} has no values")
            if not all(isinstance(v, int | float) and math.isfinite(v) for v in vals):
                raise ValueError(f"axis {n}: values must be finite numbers")

    def points(self) -> list[dict[str, float]]:
        """Every grid point as a full parameter mapping (paper values filled in)."""
        from reach.params import GameParams

        base = GameParams.paper().as_dict()
        base.update(dict(self.fixed))
        names = [n for n, _ in self.axes]
        out = []
        for combo in itertools.product(*(vals for _, vals in self.axes)):
            p = dict(base)
            p.update(dict(zip(names, (float(v) for v in combo), strict=True)))
            out.append(p)
        return out

    def to_json(self) -> dict:
        return {
            "axes": {n: list(v) for n, v in self.axes},
            "fixed": dict(self.fixed),
            "readings": list(self.readings),
            "checks": self.checks,
            "as_worded_search": SWEEP_SEARCH if self.checks else None,
        }


def point_key(values: dict[str, float], readings: Sequence[str], checks: bool = True) -> str:
    """A stable file key for one grid point (its parameters, readings and checks flag)."""
    text = json.dumps({"p": {k: float(values[k]) for k in PARAM_NAMES}, "r": list(readings),
                       "c": bool(checks)}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


def evaluate_point(
    values: dict[str, float], readings: Sequence[str], checks: bool = True
) -> dict:
    """One grid point: the record of parameters, status, analysis and checks.

    Never raises for bad parameters or a failed analysis; the record says what happened.
    """
    from experiments.report import reading_to_json
    from reach.game.analysis import analyze_reading
    from reach.params import GameParams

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
            rec = reading_to_json(res)
            for f in READING_FIELDS:
                row[f"{reading}.{f}"] = rec[f]
        if checks:
            from reach.game.analysis import Analysis
            from reach.game.assumptions import SearchOptions, check_assumptions

            report = check_assumptions(params, Analysis(params, results),
                                       SearchOptions(**SWEEP_SEARCH))
            for c in report.checks:
                row[f"check.{c.name}.holds"] = bool(c.holds)
                row[f"check.{c.name}.margin"] = _num(c.margin)
    except Exception as exc:  # noqa: BLE001 - a sweep records every failure, never crashes
        row.update(status="error", reason=f"{type(exc).__name__}: {exc}")
        return row
    row.update(status="ok", reason="")
    return row


def _num(x):
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


@dataclass(frozen=True)
class SweepResult:
    """Where a sweep wrote its outputs, and what it did."""

    spec: SweepSpec
    out_dir: Path
    table: Path
    manifest: Path
    n_points: int
    n_computed: int
    n_reused: int
    rows: tuple[dict, ...]


def _version() -> str:
    try:
        return metadata.version("dubins-defense")
    except metadata.PackageNotFoundError:
        return "unknown"


def _write_json(path: Path, obj) -> None:
    def w(tmp: Path) -> None:
        tmp.write_text(json.dumps(obj, indent=1, sort_keys=True, allow_nan=False))

    atomic_write(path, w)


def _load_point(path: Path, values, readings) -> dict | None:
    try:
        rec = json.loads(path.read_text())
    except (OSError, ValueError):
        return None  # unreadable: recompute (atomic writes make this rare)
    if any(rec.get(k) != float(values[k]) for k in PARAM_NAMES):
        return None
    return rec


def run_sweep(
    spec: SweepSpec,
    out_dir: str | Path,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool = False,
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
    """
    out = Path(out_dir)
    pts_dir = out / "points"
    pts_dir.mkdir(parents=True, exist_ok=True)
    readings = tuple(spec.readings)
    points = spec.points()
    keys = [point_key(p, readings, spec.checks) for p in points]
    rows: dict[str, dict] = {}
    todo = []
    for key, p in zip(keys, points, strict=True):
        rec = _load_point(pts_dir / f"{key}.json", p, readings)
        if rec is None:
            todo.append((key, p))
        else:
            rows[key] = rec
    n_reused = len(rows)
    bar = _bar(len(todo), progress)
    for key, rec in _execute(todo, readings, spec.checks, workers, scheduler):
        _write_json(pts_dir / f"{key}.json", rec)
        rows[key] = rec
        bar.update(1)
    bar.close()
    ordered = tuple(rows[k] for k in keys)
    table = _write_table(out, ordered)
    manifest = out / "manifest.json"
    _write_json(manifest, {
        "spec": spec.to_json(),
        "version": _version(),
        "n_points": len(points),
        "table": table.name,
        "keys": keys,
    })
    return SweepResult(spec, out, table, manifest, len(points), len(todo), n_reused, ordered)


def _execute(todo, readings, checks, workers, scheduler) -> Iterable[tuple[str, dict]]:
    """Yield (key, record) as points finish, on Dask, local processes, or inline."""
    if not todo:
        return
    if scheduler is not None:
        from distributed import Client, as_completed

        with Client(scheduler) as client:
            futs = {client.submit(evaluate_point, p, readings, checks, pure=False): key
                    for key, p in todo}
            for fut in as_completed(futs):
                yield futs[fut], fut.result()
        return
    workers = (os.cpu_count() or 1) if workers is None else workers
    if workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    if workers == 1:
        for key, p in todo:
            yield key, evaluate_point(p, readings, checks)
        return
    with process_pool(workers) as ex:
        futs = {ex.submit(evaluate_point, p, readings, checks): key for key, p in todo}
        from concurrent.futures import as_completed

        for fut in as_completed(futs):
            yield futs[fut], fut.result()


def _write_table(out: Path, rows: Sequence[dict]) -> Path:
    """One tidy table, a row per point (Parquet if pyarrow is importable, else CSV)."""
    cols: list[str] = []
    for r in rows:
        for k in r:
            if k not in cols:
                cols.append(k)
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        import csv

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


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _bar(total, enabled):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, desc="sweep", unit="point", leave=False)
