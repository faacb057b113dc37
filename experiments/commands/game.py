"""Subcommands on the game itself: ``path`` (one Dubins path), ``analyze`` (r_D*, capture
point, p1*, p2*, percentages under each reading) and ``check`` (the paper's assumptions).

Each subcommand is a pair: ``add_<name>(sub)`` declares its arguments and sets
``run=run_<name>``; ``run_<name>(args)`` computes, prints and returns the exit status. The
computing modules load numba kernels, so ``run_*`` import them once the input is known to be
valid (:mod:`experiments.commands.heavy`): ``--help`` and an input error stay fast.
"""

from __future__ import annotations

from experiments.commands import heavy
from experiments.commands.args import (
    UsageError,
    add_param_args,
    emit,
    finite_float,
    params_from_args,
    reading_arg,
    run_provenance,
)
from experiments.commands.arrivals_args import add_arrivals_arg, arrivals_from_args
from experiments.commands.resume import interrupted_line, open_checkpoint, say_resumed
from experiments.commands.runtime import Interrupted, Stages, add_output_flags, note
from reach.game.readings import GUARANTEED, READING_GROUPS, READINGS, resolve_readings

__all__ = ["add_analyze", "add_check", "add_path", "run_analyze", "run_check", "run_path"]


def add_path(sub) -> None:
    """Declare the ``path`` subcommand: the shortest Dubins path to a point or a pose.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_path`.
    """
    p = sub.add_parser(
        "path",
        help="shortest Dubins path to a point (5 numbers) or a pose (6 numbers)",
        description="Shortest Dubins path from (X0, Y0, PSI0) to (X1, Y1) with free final "
        "heading, or to the pose (X1, Y1, PSI1). Angles in radians, global frame.",
        usage="dubins-defense path [-h] --radius R [--json] [--quiet] X0 Y0 PSI0 X1 Y1 [PSI1]",
    )
    p.add_argument("coords", nargs="+", type=finite_float("coordinate"),
                   metavar="X0 Y0 PSI0 X1 Y1 [PSI1]",
                   help="start pose (x, y, heading) then the goal point (x, y) or pose "
                   "(x, y, heading): 5 or 6 numbers, lengths and radians")
    p.add_argument("--radius", type=finite_float("--radius"), required=True, metavar="R",
                   help="minimum turning radius (> 0; required)")
    add_output_flags(p)
    p.set_defaults(run=run_path)


def run_path(args) -> int:
    """Run ``path``: print the shortest Dubins path (lengths, radians, global frame).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``path``.

    Returns
    -------
    int
        Exit status: 0.
    """
    if len(args.coords) not in (5, 6):
        raise UsageError(f"path takes 5 (point) or 6 (pose) numbers, got {len(args.coords)}")
    if not args.radius > 0:
        raise UsageError(f"--radius must be > 0, got {args.radius}")
    start, target = args.coords[:3], args.coords[3:]
    dubins = heavy.dubins
    path = (dubins.path_to_pose if len(target) == 3 else dubins.path_to_point)(
        start, target, args.radius)
    emit(path, args.json, provenance=run_provenance(args))
    return 0


def add_analyze(sub) -> None:
    """Declare the ``analyze`` subcommand: the whole game analysis under the chosen readings.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_analyze`.
    """
    p = sub.add_parser(
        "analyze",
        help="the whole game analysis (r_D*, capture point, p1*, p2*, percentages)",
        description="Run the analysis under each reading of r_D*: 'pointwise' (as the paper "
        "defines it, over all of C) and 'head-on' (only the straight meeting point kept out "
        "of the target, which the paper's printed numbers follow).",
    )
    add_param_args(p)
    choices = (*READINGS, *READING_GROUPS)
    p.add_argument("--reading", type=reading_arg(choices), choices=choices, default="both",
                   help="which readings of r_D*: both = pointwise and head-on; all adds "
                   "'guaranteed' (certified breaches only; lattice searches, tens of seconds) "
                   "(default: both)")
    add_arrivals_arg(p)
    add_output_flags(p)
    p.set_defaults(run=run_analyze)


def run_analyze(args) -> int:
    """Run ``analyze``: print r_D*, the capture point, p1*, p2* and the percentages per reading.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``analyze``.

    Returns
    -------
    int
        Exit status: 0.
    """
    params = params_from_args(args)
    arrivals = arrivals_from_args(args)
    analyze = heavy.game.analyze
    names = resolve_readings(args.reading)
    long = GUARANTEED in names  # lattice searches, tens of seconds; the others take ~2 s
    if not long:
        _emit_analysis(args, params, arrivals, analyze(params, args.reading))
        return 0
    params.require_dubins("the guaranteed reading (its certificates are for Dubins agents)")
    # one unit per reading, kept as it finishes: a rerun after Ctrl-C reuses them
    store = open_checkpoint("analyze", {"params": params.as_dict(), "readings": list(names)})
    say_resumed(args, store, len(names), "readings")
    note(args, f"started: readings {', '.join(names)}")
    bar = Stages(args, len(names), "analyze")
    results: dict = {}
    try:
        for name in names:
            bar.start(name)
            results[name] = store.unit(name, lambda name=name: analyze(params, name)[name])
    except KeyboardInterrupt:
        bar.close()
        raise Interrupted(interrupted_line(len(results), len(names), "readings", store)
                          ) from None
    finally:
        bar.close()
    note(args, "done")
    _emit_analysis(args, params, arrivals, heavy.game.Analysis(params, results))
    store.discard()
    return 0


def _emit_analysis(args, params, arrivals, analysis) -> None:
    """Print the analysis; under a non-uniform arrival model, with each reading's chain on
    the defender's configuration (the uniform model prints the analysis alone, as before
    the models existed)."""
    result = analysis if arrivals.is_uniform else heavy.game.with_arrivals(analysis, arrivals)
    emit(result, args.json, provenance=run_provenance(args, params))


def add_check(sub) -> None:
    """Declare the ``check`` subcommand: the paper's assumptions and the conditions behind them.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_check`.
    """
    p = sub.add_parser(
        "check",
        help="the paper's parametric assumptions and the conditions behind them",
        description="Check Assumption 1 (at the head-on engagement of each reading of r_D*, "
        "and as worded, by a seeded search), Assumption 2 as printed, and the exact "
        "conditions behind them: the reset, the capture inside the TSR, no deadlock. "
        "Exit status 0 when every check holds, 1 when one does not (the report says "
        "which), 2 on invalid input.",
    )
    add_param_args(p)
    add_output_flags(p)
    p.set_defaults(run=run_check)


def run_check(args) -> int:
    """Run ``check``: print every assumption check.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``check``.

    Returns
    -------
    int
        Exit status: 0 when every check holds, 1 when one does not.
    """
    params = params_from_args(args)
    note(args, "started")
    report = heavy.game.check_assumptions(params)
    note(args, "done")
    emit(report, args.json, provenance=run_provenance(args, params))
    return 0 if report.holds else 1
