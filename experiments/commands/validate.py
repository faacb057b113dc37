"""The ``validate`` subcommand: the closed forms against CasADi minimum-time problems on
random cases (:mod:`experiments.studies.validate`), resumable.

``add_validate(sub)`` declares the arguments and sets ``run=run_validate``; ``run_validate``
checks its sizes and ``--out``, then runs the cases (reusing those an interrupted run of the
same inputs kept), prints the report and writes its CSV and figure atomically.
"""

from __future__ import annotations

import argparse
import dataclasses
import os

from experiments.commands import heavy
from experiments.commands.args import (
    UsageError,
    emit,
    positive_int,
    result_json,
    run_provenance,
    seed_arg,
)
from experiments.commands.limits import check_size, check_workers
from experiments.commands.outputs import check_out_dir
from experiments.commands.resume import interrupted_line, open_checkpoint, say_resumed
from experiments.commands.runtime import (
    Interrupted,
    add_output_flags,
    note,
    output_begins,
    show_bar,
)
from experiments.io.files import FolderBusy, FolderLock, atomic_write, save_figure, write_json

__all__ = ["PARTIAL_CSV", "PARTIAL_DIR", "add_validate", "run_validate"]

PARTIAL_DIR = "validation_cases.partial"
"""The folder under ``--out`` where the finished cases are kept until the run is whole."""
PARTIAL_CSV = "validation_cases.partial.csv"
"""The table of the finished cases that Ctrl-C writes under ``--out``."""


_VALIDATE_DESCRIPTION = (
    "Random cases of every kind (points far, near, inside either turning circle, behind; "
    "poses near and far; reachable-set and dominance-boundary points; the paper's vehicles "
    "and random ones), checked two ways side by side. (1) Word-seeded: CasADi minimum-time "
    "problems seeded with every Dubins word. It proves that the closed form picks the "
    "shortest of its candidate words and integrates them right; it cannot see a word "
    "missing from both. (2) Independent: a word-free problem (N intervals, exact arcs, "
    "generic starts) on the first --independent cases. It proves that a search that knows "
    "no Dubins word found no shorter path, and landed within its discretisation bound "
    "8/N^2; it is a local search, so 'no shorter path found', not a proof of optimality. "
    "--knockout N withholds "
    "the optimal word's seed on N cases and reports how often the validation still finds "
    "the optimum; --sets traces reachable-set and dominance-region boundaries on the "
    "word-seeded OCP time field (a consistency check, not ground truth). Every case with a "
    "point target also checks the time to come within a capture radius eps of its point "
    "(its own disk kinds) against both problems with a terminal disk constraint. A word-free "
    "row above its bound is searched again from more generic starts; still above it, it is "
    "unresolved. Exit status 1 when a check beats the closed form, an OCP fails or a "
    "word-free row is unresolved."
)


def _subset_size(name: str):
    """An argparse type: an integer >= 0, or ``all``."""

    def parse(text: str) -> int | None:
        if text == "all":
            return None
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{name} must be an integer >= 0 or 'all', got {text!r}") from None
        if v < 0:
            raise argparse.ArgumentTypeError(f"{name} must be >= 0 or 'all', got {v}")
        return v

    return parse


def add_validate(sub) -> None:
    """Declare the ``validate`` subcommand: closed forms against CasADi minimum-time problems.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_validate`.
    """
    p = sub.add_parser(
        "validate",
        help="closed forms against CasADi minimum-time problems on random cases",
        description=_VALIDATE_DESCRIPTION,
    )
    p.add_argument("--n", type=positive_int("--n"), default=1000,
                   help="number of random cases (default: 1000)")
    p.add_argument("--seed", type=seed_arg("--seed"), default=0,
                   help="seed (>= 0) of the cases (default: 0)")
    # default: experiments.studies.validate.DEFAULT_INDEPENDENT (not imported here: heavy)
    p.add_argument("--independent", type=_subset_size("--independent"), default=200,
                   metavar="N|all", help="run the independent (word-free) check on the first "
                   "N cases, or all (default 200: every kind with both vehicle sets)")
    p.add_argument("--disk", type=_subset_size("--disk"), default=None, metavar="N|all",
                   help="disk rows (the time to within a capture radius eps of the case's "
                   "point, against both problems with a terminal disk constraint) on the "
                   "first N cases, or all (default all)")
    p.add_argument("--knockout", type=_subset_size("--knockout"), default=0, metavar="N|all",
                   help="the knock-out study on the first N cases (default 0: off)")
    p.add_argument("--sets", action="store_true",
                   help="a consistency check of the sets, not ground truth: reachable-set "
                   "and dominance-region boundaries traced on the word-seeded OCP time "
                   "field against the closed form's (default: off)")
    p.add_argument("--workers", type=positive_int("--workers"), default=None,
                   help="worker processes (default: every core)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="also write validation_cases.csv, validation.json and validation.png "
                   f"into DIR (created if missing); the finished cases are kept in "
                   f"DIR/{PARTIAL_DIR} until the run is whole, and a rerun of the same "
                   "command reuses them (default: kept under the user's state folder)")
    add_output_flags(p)
    p.set_defaults(run=run_validate)


def run_validate(args) -> int:
    """Run ``validate``: run it, print it, optionally write its CSV and figure (``--out``).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``validate``.

    Returns
    -------
    int
        Exit status: 0, or 1 when a closed form is beaten, an OCP fails or a word-free row
        is unresolved (2 invalid input,
        3 too many cases or workers, 130 interrupted: the finished cases are kept).
    """
    out = None if args.out is None else check_out_dir("--out", args.out)
    check_workers("--workers", args.workers)
    check_size("--n", args.n, "validate case", workers=args.workers or os.cpu_count() or 1)
    inputs = {"n": args.n, "seed": args.seed, "independent": args.independent,
              "knockout": args.knockout, "disk": args.disk}
    store = open_checkpoint("validate", inputs, None if out is None else out / PARTIAL_DIR,
                            "--out", args.out)
    try:
        lock = None if out is None else FolderLock(out).acquire()
    except FolderBusy as exc:
        raise UsageError(f"--out {args.out}: {exc}") from None
    try:
        return _run(args, out, store)
    finally:
        if lock is not None:
            lock.release()


def _run(args, out, store) -> int:
    """:func:`run_validate` once the inputs, ``--out`` and its lock are in hand."""
    study, write_csv = heavy.validate, heavy.validate_report.write_csv  # CasADi, numba kernels
    say_resumed(args, store, args.n, "cases")
    note(args, f"started: {args.n} cases")
    try:
        report = study.run_validation(args.n, args.seed, progress=show_bar(args),
                                      independent=args.independent, knockout=args.knockout,
                                      workers=args.workers, disk=args.disk, store=store)
    except study.ValidationInterrupted as stop:
        part = stop.report
        bad = (len(part.closed_form_beaten) + len(part.ocp_failures) + len(part.disk_beaten)
               + len(part.disk_failures))
        done = (f"max rel. error {part.max_rel_err:.2g}, {bad} beaten or failed")
        line = interrupted_line(part.n, stop.total, "cases", store)
        if out is not None:  # every kept case, so never fewer rows than an earlier partial
            atomic_write(out / PARTIAL_CSV, lambda tmp: write_csv(part, tmp))
            line += f" (table of the finished cases: {out / PARTIAL_CSV})"
        raise Interrupted(f"{line}; {done}") from None
    except KeyboardInterrupt:
        raise Interrupted(interrupted_line(0, args.n, "cases", store)) from None
    note(args, f"done: {report.n} cases in {report.wall_time:.1f} s")
    if args.sets:
        report = dataclasses.replace(report, sets=heavy.validate_sets.trace_sets_on_ocp())
    provenance = run_provenance(args, seed=args.seed)
    output_begins()
    if out is not None:
        plot = heavy.validate_plot  # matplotlib
        atomic_write(out / "validation_cases.csv", lambda tmp: write_csv(report, tmp))
        save_figure(plot.validation_figure(report), out / "validation.png",
                    dpi=plot.VALIDATION_DPI)
        write_json(out / "validation.json", result_json(report, provenance))
        (out / PARTIAL_CSV).unlink(missing_ok=True)
    emit(report, args.json, provenance)
    store.discard()
    return 1 if report.bad else 0
