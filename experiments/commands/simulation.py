"""Subcommands that play the game: ``simulate`` (a sequence of games with exact trajectories,
the paper's Algorithm 1) and ``montecarlo`` (capture percentage against the chain).

``add_<name>(sub)`` declares the arguments and sets ``run=run_<name>``; ``run_<name>(args)``
computes, prints, optionally draws (``--plot FILE``, written atomically) and returns the exit
status. The computing and drawing modules are imported once the input is known to be valid
(:mod:`experiments.commands.heavy`).
"""

from __future__ import annotations

import os

import numpy as np

from experiments.commands import heavy
from experiments.commands.args import (
    UsageError,
    add_param_args,
    emit,
    finite_float,
    params_from_args,
    positive_int,
    reading_arg,
    run_provenance,
    seed_arg,
)
from experiments.commands.arrivals_args import DENSITY_FLAG, add_arrivals_arg, arrivals_from_args
from experiments.commands.limits import COSTS, SizeError, check_need, check_size, check_workers
from experiments.commands.outputs import add_plot_option, check_plot_file, check_table_file
from experiments.commands.runtime import Interrupted, add_output_flags, note, show_bar
from experiments.io.files import save_figure
from reach.game.readings import HEAD_ON, PAPER_READINGS
from reach.game.simulation_records import CAPTURE_SIDES  # light: the records only

__all__ = ["add_montecarlo", "add_simulate", "run_montecarlo", "run_simulate"]

PAPER_ARRIVALS = (1.1, 0.2, -2.0)  # the paper's three-intruder example (rad)
MONTECARLO_MODES = ("trajectory", "chain")  # as experiments.simulation.montecarlo.MODES
MAX_TABLE_ROWS = 10_000_000
"""Most rows a ``--table`` table takes (a few hundred MB of CSV)."""
TABLE_STEP = 0.1
"""Default sampling step of ``simulate --table`` (time)."""


def add_simulate(sub) -> None:
    """Declare the ``simulate`` subcommand: games with exact trajectories (Algorithm 1).

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_simulate`.
    """
    p = sub.add_parser(
        "simulate",
        help="play a sequence of games with exact trajectories (paper's Algorithm 1)",
        description="Play the sequential game with exact Dubins trajectories. Give the "
        "arrival angles (rad) with --arrivals, or draw --n of them from --seed.",
    )
    add_param_args(p)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--arrivals", nargs="+", type=finite_float("--arrivals"), metavar="PHI",
                   help="arrival angles in radians (default: the paper's 1.1 0.2 -2)")
    g.add_argument("--n", type=positive_int("--n"),
                   help=f"number of arrivals drawn from --seed, by {DENSITY_FLAG} (default: "
                   "off, the paper's arrivals)")
    p.add_argument("--seed", type=seed_arg("--seed"), default=0,
                   help="seed (>= 0) for --n and for --side random (default: 0)")
    p.add_argument("--reading", type=reading_arg(PAPER_READINGS), choices=PAPER_READINGS,
                   default=HEAD_ON, help="the reading of r_D* the defender plays "
                   f"(default: {HEAD_ON}, the paper's numbers)")
    p.add_argument("--side", choices=CAPTURE_SIDES, default="ccw",
                   help="which mirror capture point the intruder takes (default: ccw, "
                   "the paper's)")
    add_plot_option(p, "the trajectories")
    p.add_argument("--table", metavar="FILE", default=None,
                   help="also write both agents' trajectories to FILE, a table (.csv, or "
                   ".parquet with pyarrow) of game, agent, piece, t, x, y, heading, global "
                   "frame (default: none)")
    p.add_argument("--table-step", type=finite_float("--table-step"), default=TABLE_STEP,
                   metavar="DT", help="sampling step of --table in time units, each piece's "
                   f"ends included (default: {TABLE_STEP:g})")
    add_arrivals_arg(p)
    add_output_flags(p)
    p.set_defaults(run=run_simulate)


def run_simulate(args) -> int:
    """Run ``simulate``: play the games, print them and optionally draw them (``--plot``).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``simulate``.

    Returns
    -------
    int
        Exit status: 0.
    """
    params = params_from_args(args)
    density = arrivals_from_args(args)
    if args.n is None and not density.is_uniform:
        raise UsageError(f"{DENSITY_FLAG} is the law --n draws from; with --arrivals (or the "
                         "paper's) the angles are given")
    if args.n is not None:
        check_size("--n", args.n, "simulated game")
    if args.plot is not None:
        check_plot_file("--plot", args.plot)
    if args.table is not None:
        check_table_file("--table", args.table)
        if not args.table_step > 0:
            raise UsageError(f"--table-step must be > 0, got {args.table_step:g}")
    drawn_from = None
    if args.n is not None:
        drawn_from = density
        arrivals = density.sample(args.n, np.random.default_rng(args.seed))
    else:
        arrivals = args.arrivals if args.arrivals is not None else list(PAPER_ARRIVALS)
    sim = heavy.game.simulate(arrivals, params, args.reading, capture_side=args.side,
                              seed=args.seed, drawn_from=drawn_from)
    if args.plot is not None:
        save_figure(heavy.trajectory_plot.simulation_figure(sim), args.plot)
    if args.table is not None:
        _write_trajectories(sim, args.table, args.table_step)
    emit(sim, args.json, provenance=run_provenance(args, params, seed=args.seed))
    return 0


def _write_trajectories(sim, path: str, step: float) -> None:
    """``simulate --table``: the sampled trajectories as a table, its size checked first."""
    present = heavy.present_tables
    rows = present.trajectory_rows(sim, step)
    if rows > MAX_TABLE_ROWS:
        raise SizeError(f"--table-step {step:g}: {rows:.4g} rows of trajectories; at most "
                        f"{MAX_TABLE_ROWS:.4g} are written (a larger --table-step)")
    heavy.tables.write_columns(path, present.trajectory_columns(sim, step))


def add_montecarlo(sub) -> None:
    """Declare the ``montecarlo`` subcommand: the paper's Monte Carlo of the capture percentage.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_montecarlo`.
    """
    p = sub.add_parser(
        "montecarlo",
        help="the paper's Monte Carlo: capture percentage vs arrivals, against theory",
        description="Play --trials independent sequences of --arrivals games each (arrival "
        "angles drawn from --arrivals-density, uniform by default; one seed stream per "
        "trial) and compare the mean capture percentage after n games with the Markov "
        "chain's percentage(n). 'trajectory' plays every game with exact Dubins trajectories "
        "on --workers processes; 'chain' samples the chain directly (fast).",
    )
    add_param_args(p)
    p.add_argument("--trials", type=positive_int("--trials"), default=100,
                   help="independent trials (default: 100)")
    p.add_argument("--arrivals", type=positive_int("--arrivals"), default=200,
                   help="games (arriving intruders) per trial (default: 200)")
    p.add_argument("--seed", type=seed_arg("--seed"), default=0,
                   help="seed (>= 0) of the trials' streams (default: 0)")
    p.add_argument("--mode", choices=MONTECARLO_MODES, default="trajectory",
                   help="trajectory: play every game; chain: sample the Markov chain "
                   "(default: trajectory)")
    p.add_argument("--reading", type=reading_arg(PAPER_READINGS), choices=PAPER_READINGS,
                   default=HEAD_ON, help="the reading of r_D* the defender plays "
                   f"(default: {HEAD_ON})")
    p.add_argument("--workers", type=positive_int("--workers"), default=None,
                   help="processes of the trajectory mode (default: every core)")
    add_plot_option(p, "the curves")
    p.add_argument("--table", metavar="FILE", default=None,
                   help="also write every game's outcome to FILE, a table (.csv, or .parquet "
                   "with pyarrow) of trial, game, capture (1/0) and the trial's running "
                   "capture percentage (default: none)")
    add_arrivals_arg(p)
    add_output_flags(p)
    p.set_defaults(run=run_montecarlo)


def run_montecarlo(args) -> int:
    """Run ``montecarlo``: run the trials, print them against theory, optionally draw them.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``montecarlo``.

    Returns
    -------
    int
        Exit status: 0.
    """
    params = params_from_args(args)
    density = arrivals_from_args(args)
    games = args.trials * args.arrivals
    if args.mode == "trajectory":
        check_workers("--workers", args.workers)
    workers = 1 if args.mode == "chain" else (args.workers or os.cpu_count() or 1)
    game = "trajectory game" if args.mode == "trajectory" else "monte carlo game"
    # the per-trial streams and draws, every game's flag and percentage, and in trajectory
    # mode one trial's games at a time on each worker
    check_need("--trials x --arrivals", f"{args.trials} x {args.arrivals} = {games:.4g} games",
               args.trials * COSTS["monte carlo trial"].bytes_each
               + games * COSTS[game].bytes_each
               + (workers * args.arrivals * COSTS["simulated game"].bytes_each
                  if args.mode == "trajectory" else 0),
               games * COSTS[game].seconds_each, workers)
    if args.plot is not None:
        check_plot_file("--plot", args.plot)
    if args.table is not None:
        check_table_file("--table", args.table)
        if games > MAX_TABLE_ROWS:
            raise SizeError(f"--table: {games:.4g} rows (trials x arrivals); at most "
                            f"{MAX_TABLE_ROWS:.4g} are written")
    # the reading may be refused (exit 3): before the start note
    reading = heavy.game.analyze(params, args.reading)[args.reading]
    note(args, f"started: {args.trials} trials x {args.arrivals} arrivals, {args.mode} mode")
    study = heavy.montecarlo
    try:
        mc = study.run_montecarlo(params, args.reading, args.trials, args.arrivals, args.seed,
                                  args.mode, args.workers, progress=show_bar(args),
                                  result=reading, density=density)
    except study.MonteCarloInterrupted as stop:
        emit(stop.result, args.json)  # the finished trials are a Monte Carlo of their own
        raise Interrupted(f"{stop.result.trials} of {stop.total} trials played; the "
                          "output above is of those (nothing written)") from None
    note(args, f"done: {mc.trials} trials x {mc.arrivals} arrivals")
    if args.plot is not None:
        save_figure(heavy.montecarlo_plot.montecarlo_figure(mc), args.plot)
    if args.table is not None:
        heavy.tables.write_columns(args.table, heavy.present_tables.montecarlo_columns(mc))
    emit(mc, args.json, provenance=run_provenance(args, params, seed=args.seed))
    return 0
