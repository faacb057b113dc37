"""The ``sweep`` subcommand: the analysis and the checks over a parameter grid, on local
processes or a Dask cluster, resumable.

``add_sweep(sub)`` declares the arguments and sets ``run=run_sweep``; ``run_sweep(args)``
checks the axes, the parameters and ``--out`` first, then runs (or resumes) the grid with
:func:`experiments.studies.sweep.run_sweep`, draws the heatmaps of a two-axis grid and
prints the counts and a short table of the swept values. An ``--out`` that holds another
grid is refused unless ``--overwrite``; Ctrl-C keeps every finished point (one line says how
many and how to resume).
"""

from __future__ import annotations

import argparse
import difflib
import math
import os
import sys
from pathlib import Path

from experiments.commands import heavy
from experiments.commands.args import (
    PARAM_FLAGS,
    UsageError,
    add_param_args,
    emit,
    finite_float,
    params_from_args,
    positive_int,
    reading_arg,
    run_provenance,
)
from experiments.commands.limits import SizeError, check_size, check_workers
from experiments.commands.outputs import check_out_dir
from experiments.commands.resume import warn_line
from experiments.commands.runtime import (
    Interrupted,
    add_output_flags,
    note,
    output_begins,
    show_bar,
)
from experiments.io.files import FolderBusy, save_figure
from reach.game.readings import PAPER_READINGS, READING_GROUPS, resolve_readings
from reach.params import GameParams

__all__ = ["add_sweep", "run_sweep"]

SCHEDULER_TIMEOUT = 3.0
"""Seconds to wait for ``--scheduler`` to answer before giving up (s)."""


MAX_POINTS = 100_000
"""Most grid points a sweep takes (each a record in memory and a file; see also
:mod:`experiments.commands.limits` for the time they take)."""
MAX_FAILED_LINES = 10
"""Failed points named one line each on stderr; beyond, a count and the table's name."""


def _axis(text: str) -> tuple[str, int, str]:
    """NAME=START:STOP:COUNT, NAME=V1,V2,... or NAME=V: (name, count, spec), the name one of
    the parameters exactly, the count known before any value is made."""
    name, sep, spec = text.partition("=")
    if not sep or not name:
        raise UsageError(f"sweep axis {text!r}: expected NAME=START:STOP:COUNT or NAME=V1,V2")
    if name not in PARAM_FLAGS:
        close = difflib.get_close_matches(name, PARAM_FLAGS, n=1, cutoff=0.6)
        hint = f" (did you mean {close[0]}?)" if close else ""
        raise UsageError(f"sweep axis {name!r}: not a parameter{hint}; the axes are "
                         f"{', '.join(PARAM_FLAGS)}, spelled exactly")
    label = f"sweep axis {name}"
    try:
        if ":" in spec:
            parts = spec.split(":")
            if len(parts) != 3:
                raise UsageError(f"{label}: expected START:STOP:COUNT, got {spec!r}")
            n = positive_int(f"{label} COUNT")(parts[2])
        else:
            n = spec.count(",") + 1
    except argparse.ArgumentTypeError as exc:
        raise UsageError(str(exc)) from None
    return name, n, spec


def _axis_values(name: str, spec: str) -> tuple[float, ...]:
    """The values of an axis whose count is checked (:func:`_axis`)."""
    label = f"sweep axis {name}"
    try:
        if ":" in spec:
            a_text, b_text, n_text = spec.split(":")
            a, b = finite_float(label)(a_text), finite_float(label)(b_text)
            n = int(n_text)
            if n == 1 and a != b:
                raise UsageError(f"{label}: {spec} has one value but two ends ({a:g} and "
                                 f"{b:g}); give COUNT >= 2, or START = STOP")
            return (a,) if n == 1 else tuple(a + (b - a) * k / (n - 1) for k in range(n))
        return tuple(finite_float(label)(v) for v in spec.split(","))
    except argparse.ArgumentTypeError as exc:
        raise UsageError(str(exc)) from None


def _grid(texts: list[str]) -> list[tuple[str, tuple[float, ...]]]:
    """The axes, their names exact and unique, the grid's size checked before any value is
    made."""
    shapes = [_axis(a) for a in texts]
    names = [n for n, _, _ in shapes]
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise UsageError(f"sweep: axis {', '.join(twice)} given twice")
    size = math.prod(n for _, n, _ in shapes)
    if size > MAX_POINTS:
        dims = " x ".join(str(n) for _, n, _ in shapes)
        raise SizeError(f"sweep: {size:.4g} grid points ({dims}); at most {MAX_POINTS} are "
                        "run (each a record in memory and a file)")
    return [(name, _axis_values(name, spec)) for name, _, spec in shapes]


def add_sweep(sub) -> None:
    """Declare the ``sweep`` subcommand: the analysis and the checks over a parameter grid.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_sweep`.
    """
    p = sub.add_parser(
        "sweep",
        help="the analysis and the checks over a parameter grid (local processes or Dask)",
        description="Sweep any subset of " + " ".join(PARAM_FLAGS)
        + ": NAME=START:STOP:COUNT or NAME=V1,V2,... (one value: fixed). The rest: flags or the "
        "paper's values. Re-running with the same inputs reuses finished points.",
    )
    p.add_argument("axes", nargs="+", metavar="NAME=SPEC",
                   help="an axis: NAME=START:STOP:COUNT (COUNT values, ends included), "
                   "NAME=V1,V2,... or NAME=V (fixed); NAME one of " + ", ".join(PARAM_FLAGS))
    add_param_args(p)
    # not the guaranteed reading: its lattice searches take tens of seconds a point
    choices = (*PAPER_READINGS, "both")
    p.add_argument("--reading", type=reading_arg(choices), choices=choices, default="both",
                   help="which readings of r_D*: both = " + " and ".join(READING_GROUPS["both"])
                   + " (default: both)")
    p.add_argument("--out", metavar="DIR", default="out/sweep",
                   help="folder of the points, the table, the manifest and the heatmaps "
                   "(created if missing; a finished point there is reused) "
                   "(default: out/sweep)")
    p.add_argument("--overwrite", action="store_true",
                   help="replace the table and manifest of another grid in --out (default: "
                   "refuse)")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="Dask distributed scheduler address, which must answer within "
                   f"{SCHEDULER_TIMEOUT:g} s (default: local processes)")
    p.add_argument("--workers", type=positive_int("--workers"), default=None,
                   help="local worker processes (default: every core)")
    p.add_argument("--no-checks", action="store_true",
                   help="skip the assumption checks per point (they cost most of a point) "
                   "(default: run them)")
    add_output_flags(p)
    p.set_defaults(run=run_sweep)


def run_sweep(args) -> int:
    """Run ``sweep``: evaluate the grid (local processes or Dask) and print or write it.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``sweep``.

    Returns
    -------
    int
        Exit status: 0 when every point is computed, 1 when a point failed or is invalid
        (each named on stderr), 2 invalid input (an unknown axis, every point invalid),
        3 a grid too large, 130 interrupted (the finished points are kept).
    """
    axes = _grid(args.axes)
    given = params_from_args(args)  # flags / file, validated; paper values else
    base = given.as_dict()
    swept = tuple((n, v) for n, v in axes if len(v) > 1)
    base.update({n: v[0] for n, v in axes if len(v) == 1})
    if not swept:  # only single values: a one-point sweep
        swept = tuple((n, v) for n, v in axes)
    fixed = tuple((k, base[k]) for k in PARAM_FLAGS if k not in dict(swept))
    out = check_out_dir("--out", args.out)
    if args.scheduler is None:
        check_workers("--workers", args.workers)
    study = heavy.sweep
    spec = study.SweepSpec(swept, fixed, resolve_readings(args.reading), checks=not args.no_checks)
    points = spec.points()
    n = len(points)
    _refuse_all_invalid(points)
    if args.scheduler is None:
        cores = args.workers or os.cpu_count() or 1
        check_size("sweep", n, "sweep point" if spec.checks else "sweep point (no checks)",
                   workers=cores)
    try:
        res = study.run_sweep(spec, out, workers=args.workers, scheduler=args.scheduler,
                        progress=show_bar(args), overwrite=args.overwrite,
                        scheduler_timeout=SCHEDULER_TIMEOUT,
                        on_start=lambda: note(args, f"started: {n} points into {out}" + (
                            f" on {args.scheduler}" if args.scheduler else "")),
                        provenance=run_provenance(args, given), warn=warn_line("sweep"))
    except (study.GridMismatch, FolderBusy) as exc:
        hint = ("; give --overwrite to replace it, or another --out"
                if isinstance(exc, study.GridMismatch) else "")
        raise UsageError(f"--out {args.out}: {exc}{hint}") from None
    except study.SchedulerUnreachable as exc:
        raise UsageError(f"--scheduler {args.scheduler}: {exc}") from None
    except KeyboardInterrupt:
        done = study.finished_points(spec, out)
        where = f"kept in {out / 'points'}" if done else "nothing written"
        raise Interrupted(f"{done} of {n} points finished, {where}; run the same command "
                          "again to resume") from None
    output_begins()  # the table and manifest are written: the rest is drawing and printing
    if len(spec.axes) == 2:  # the heatmaps (matplotlib)
        plot = heavy.sweep_plot
        for name, fig in plot.heatmap_figures(res).items():
            save_figure(fig, Path(out) / "heatmaps" / name, dpi=plot.HEATMAP_DPI)
    note(args, f"done: {res.n_computed} computed, {res.n_reused} reused")
    emit(res, args.json, provenance=run_provenance(args, given))
    return _say_failed(res)


def _refuse_all_invalid(points: list[dict]) -> None:
    """Exit 2 (one line) when no point of the grid has valid parameters."""
    first = None
    for p in points:
        try:
            GameParams.from_mapping(p)
            return
        except ValueError as exc:
            first = first or " ".join(str(exc).split())
    raise UsageError(f"sweep: every one of the {len(points)} grid point(s) is invalid, e.g. "
                     f"{first}")


def _say_failed(res) -> int:
    """One stderr line per failed or invalid point (the first few, then a count and the
    table); exit status 1 when there is any, else 0."""
    bad = [r for r in res.rows if r["status"] != "ok"]
    for r in bad[:MAX_FAILED_LINES]:
        where = " ".join(f"{k}={r[k]:g}" for k, _ in res.spec.axes)
        print(f"dubins-defense sweep: point {where}: {r['status']}: "
              f"{' '.join(str(r['reason']).split())}", file=sys.stderr)
    if len(bad) > MAX_FAILED_LINES:
        print(f"dubins-defense sweep: ... and {len(bad) - MAX_FAILED_LINES} more failed or "
              f"invalid point(s): the status column of {res.table}", file=sys.stderr)
    return 1 if bad else 0
