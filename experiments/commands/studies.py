"""Subcommands that run the studies: ``validate`` (closed forms against CasADi), ``sweep``
(a parameter grid), ``guaranteed`` (the region G and the breach search), ``guaranteed-study``
(G's convergence against the OCP), ``bench`` (throughput against OMPL) and ``figures`` (the
paper's figures; ``python -m paper_figures`` runs this one).

``add_<name>(sub)`` declares the arguments and sets ``run=run_<name>``; ``run_<name>(args)``
computes, prints, writes its files atomically and returns the exit status. The studies load
numba kernels, CasADi, OMPL or matplotlib, so ``run_*`` import them once the input is known
to be valid.

Why this module is long: six subcommands, each a declaration and a runner with its numpydoc
docstring (about a third of the lines); the argument types they share sit beside them. Split
it by subcommand if it grows further.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from pathlib import Path

from experiments.commands.args import (
    PARAM_FLAGS,
    UsageError,
    add_param_args,
    emit,
    finite_float,
    params_from_args,
    positive_int,
    print_json,
    reading_arg,
    seed_arg,
)
from experiments.commands.outputs import check_out_dir, check_out_file, check_plot_file
from reach.game.readings import PAPER_READINGS, READING_GROUPS, resolve_readings

__all__ = [
    "add_bench",
    "add_figures",
    "add_guaranteed",
    "add_guaranteed_study",
    "add_sweep",
    "add_validate",
    "run_bench",
    "run_figures",
    "run_guaranteed",
    "run_guaranteed_study",
    "run_sweep",
    "run_validate",
]

# ------------------------------------------------------------------------------ validate


_VALIDATE_DESCRIPTION = (
    "Random cases of every kind (points far, near, inside either turning circle, behind; "
    "poses near and far; reachable-set and dominance-boundary points; the paper's vehicles "
    "and random ones), checked two ways side by side. (1) Word-seeded: CasADi minimum-time "
    "problems seeded with every Dubins word. It proves that the closed form picks the "
    "shortest of its candidate words and integrates them right; it cannot see a word "
    "missing from both. (2) Independent: a word-free problem (N intervals, exact arcs, "
    "generic starts) on the first --independent cases. It proves that a search that knows "
    "no Dubins word found no shorter path, to its discretisation bound 8/N^2; it is a local "
    "search, so 'no shorter path found', not a proof of optimality. --knockout N withholds "
    "the optimal word's seed on N cases and reports how often the validation still finds "
    "the optimum; --sets traces reachable-set and dominance-region boundaries on the OCP "
    "time field. Exit status 1 when a check beats the closed form or an OCP fails."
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
    p.add_argument("--knockout", type=_subset_size("--knockout"), default=0, metavar="N|all",
                   help="the knock-out study on the first N cases (default 0: off)")
    p.add_argument("--sets", action="store_true",
                   help="ground-truth sets: reachable-set and dominance-region boundaries "
                   "traced on the OCP time field against the closed form (default: off)")
    p.add_argument("--workers", type=positive_int("--workers"), default=None,
                   help="worker processes (default: every core)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="also write validation_cases.csv and validation.png into DIR "
                   "(created if missing) (default: write nothing)")
    p.add_argument("--json", action="store_true", help="print JSON instead of the report")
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
        Exit status: 0, or 1 when a closed form is beaten or an OCP fails.
    """
    out = None if args.out is None else check_out_dir("--out", args.out)
    # heavy (CasADi, numba kernels): imported once the input is known to be valid
    from experiments.io import atomic_write, save_figure
    from experiments.studies.validate import run_validation  # heavy, as above
    from experiments.studies.validate_report import (  # heavy, as above
        format_report,
        report_to_json,
        write_csv,
    )

    report = run_validation(args.n, args.seed, progress=True, independent=args.independent,
                            knockout=args.knockout, workers=args.workers)
    if args.sets:
        from experiments.studies.validate_sets import ground_truth_sets  # heavy, as above

        report = dataclasses.replace(report, sets=ground_truth_sets())
    if out is not None:
        # heavy (matplotlib), and needed only with --out
        from paper_figures.validate_plot import VALIDATION_DPI, validation_figure

        atomic_write(out / "validation_cases.csv", lambda tmp: write_csv(report, tmp))
        save_figure(validation_figure(report), out / "validation.png", dpi=VALIDATION_DPI)
    if args.json:
        print_json(report_to_json(report))
    else:
        print(format_report(report))
    bad = report.closed_form_beaten or report.ocp_failures
    if report.independent is not None:
        bad = bad or report.independent.beaten or report.independent.failures
    return 1 if bad else 0


# ------------------------------------------------------------------------------ sweep


def _axis(text: str) -> tuple[str, tuple[float, ...]]:
    """NAME=START:STOP:COUNT, NAME=V1,V2,... or NAME=V."""
    name, sep, spec = text.partition("=")
    if not sep or not name:
        raise UsageError(f"sweep axis {text!r}: expected NAME=START:STOP:COUNT or NAME=V1,V2")
    label = f"sweep axis {name}"
    try:
        if ":" in spec:
            parts = spec.split(":")
            if len(parts) != 3:
                raise UsageError(f"{label}: expected START:STOP:COUNT, got {spec!r}")
            a, b = finite_float(label)(parts[0]), finite_float(label)(parts[1])
            n = positive_int(f"{label} COUNT")(parts[2])
            vals = (a,) if n == 1 else tuple(a + (b - a) * k / (n - 1) for k in range(n))
        else:
            vals = tuple(finite_float(label)(v) for v in spec.split(","))
    except argparse.ArgumentTypeError as exc:
        raise UsageError(str(exc)) from None
    return name, vals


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
        description="Sweep any subset of r_T rho_T rho_A nu omega_A omega_D: "
        "NAME=START:STOP:COUNT or NAME=V1,V2,... (one value: fixed). The rest: flags or the "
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
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="Dask distributed scheduler address (default: local processes)")
    p.add_argument("--workers", type=positive_int("--workers"), default=None,
                   help="local worker processes (default: every core)")
    p.add_argument("--no-checks", action="store_true",
                   help="skip the assumption checks per point (they cost most of a point) "
                   "(default: run them)")
    p.add_argument("--json", action="store_true", help="print a JSON summary instead of the "
                   "table")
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
        Exit status: 0.
    """
    axes = [_axis(a) for a in args.axes]
    names = [n for n, _ in axes]
    if len(set(names)) != len(names):
        raise UsageError("sweep: an axis is given twice")
    base = params_from_args(args).as_dict()  # flags / file, validated; paper values else
    swept = tuple((n, v) for n, v in axes if len(v) > 1)
    base.update({n: v[0] for n, v in axes if len(v) == 1})
    if not swept:  # only single values: a one-point sweep
        swept = tuple((n, v) for n, v in axes)
    fixed = tuple((k, base[k]) for k in PARAM_FLAGS if k not in dict(swept))
    check_out_dir("--out", args.out)
    # heavy (numba kernels, scipy): imported once the input is known to be valid
    from experiments.io import save_figure
    from experiments.studies.sweep import SweepSpec, run_sweep  # heavy, as above

    spec = SweepSpec(swept, fixed, resolve_readings(args.reading), checks=not args.no_checks)
    res = run_sweep(spec, args.out, workers=args.workers, scheduler=args.scheduler,
                    progress=True)
    if len(spec.axes) == 2:
        # heavy (matplotlib), and needed only for a two-axis sweep
        from paper_figures.sweep_plot import HEATMAP_DPI, heatmap_figures

        for name, fig in heatmap_figures(res).items():
            save_figure(fig, Path(args.out) / "heatmaps" / name, dpi=HEATMAP_DPI)
    emit(res, args.json)
    return 0


# ------------------------------------------------------------------------------ guaranteed


def add_guaranteed(sub) -> None:
    """Declare the ``guaranteed`` subcommand: the region G and a breach-certificate search.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_guaranteed`.
    """
    p = sub.add_parser(
        "guaranteed",
        help="the intruder's guaranteed region G and a breach-certificate search",
        description="G: points the intruder reaches on a trajectory the defender provably "
        "cannot meet (positive margin t_D(x_A(s)) - s all the way), at the head-on "
        "engagement with radius --r (default: the head-on r_D*, the paper's engagement).",
    )
    add_param_args(p)
    p.add_argument("--r", type=finite_float("--r"), default=None,
                   help="engagement radius (default: the head-on r_D*)")
    p.add_argument("--no-radius", action="store_true",
                   help="skip the guaranteed reading of r_D* (one more lattice) "
                   "(default: compute it)")
    p.add_argument("--plot", metavar="FILE",
                   help="also draw G, C and the best breach path to FILE, format from its "
                   "extension (its folder must exist) (default: no figure)")
    p.add_argument("--json", action="store_true", help="print JSON instead of the table")
    p.set_defaults(run=run_guaranteed)


def run_guaranteed(args) -> int:
    """Run ``guaranteed``: compute G and the breach search, print them, optionally draw them.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``guaranteed``.

    Returns
    -------
    int
        Exit status: 0.
    """
    params = params_from_args(args)
    if args.r is not None and args.r < 0:
        raise UsageError(f"--r must be >= 0, got {args.r}")
    if args.plot:
        check_plot_file("--plot", args.plot)
    # heavy (numba kernels): imported once the input is known to be valid
    from experiments.io import save_figure
    from experiments.studies.guaranteed import run_guaranteed  # heavy, as above

    rep = run_guaranteed(params, args.r, with_radius=not args.no_radius)
    if args.plot:
        # heavy (matplotlib), and needed only with --plot
        from paper_figures.guaranteed_plot import guaranteed_figure

        save_figure(guaranteed_figure(rep), args.plot)
    emit(rep, args.json)
    return 0


def add_guaranteed_study(sub) -> None:
    """Declare the ``guaranteed-study`` subcommand: the lattice of G's convergence against OCPs.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_guaranteed_study`.
    """
    p = sub.add_parser(
        "guaranteed-study",
        help="convergence of the guaranteed region's lattice against certified OCPs",
        description="The lattice of G at several resolutions against CasADi problems at "
        "boundary probes of the finest (the paper's parameters, head-on engagement).",
    )
    p.add_argument("--quick", action="store_true",
                   help="two coarse resolutions, 6 probes (default: the full study)")
    p.add_argument("--json", metavar="FILE", default=None,
                   help="also write the study as JSON to FILE (its folder must exist) "
                   "(default: print only)")
    p.set_defaults(run=run_guaranteed_study)


def run_guaranteed_study(args) -> int:
    """Run ``guaranteed-study``: run the convergence study, print it, optionally write its JSON.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``guaranteed-study``.

    Returns
    -------
    int
        Exit status: 0.
    """
    if args.json:
        check_out_file("--json", args.json)
    # heavy (CasADi, numba kernels): imported when the subcommand runs
    from experiments.io import atomic_write
    from experiments.studies.guaranteed_study import (  # heavy, as above
        format_study,
        run_study,
        study_to_json,
    )

    study = run_study(args.quick, progress=True)
    print(format_study(study))
    if args.json:
        text = json.dumps(study_to_json(study), indent=1)
        atomic_write(Path(args.json), lambda tmp: tmp.write_text(text))
    return 0


# ------------------------------------------------------------------------------ bench


def add_bench(sub) -> None:
    """Declare the ``bench`` subcommand: throughput of the closed forms against OMPL.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_bench`.
    """
    p = sub.add_parser(
        "bench", help="throughput of the closed forms against OMPL",
        description="Time the closed-form Dubins kernels (serial and parallel) on random "
        "batches and compare them with OMPL's Dubins state space (the bench extra), and "
        "print the throughput per size.")
    p.add_argument("--quick", action="store_true",
                   help="10^5 sizes instead of 10^6 (default: 10^6)")
    p.set_defaults(run=run_bench)


def run_bench(args) -> int:
    """Run ``bench``: run the benchmarks and print them.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``bench``.

    Returns
    -------
    int
        Exit status: 0.
    """
    # heavy (numba kernels, OMPL): imported when the subcommand runs
    from experiments.studies.bench import QUICK_SIZES, format_bench, run_benchmarks

    print(format_bench(run_benchmarks(**(QUICK_SIZES if args.quick else {}))))
    return 0


# ------------------------------------------------------------------------------ figures

FIGURES_OUT = "paper_figures/out"  # as experiments.studies.figures.DEFAULT_OUT (heavy import)


def _figure_numbers(text: str) -> set[int]:
    try:
        nums = {int(t) for t in text.replace(" ", "").split(",") if t}
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"must be comma-separated figure numbers like 3,5, got {text!r}") from None
    if not nums:
        raise argparse.ArgumentTypeError(f"no figure number in {text!r}")
    return nums


def add_figures(sub) -> None:
    """Declare the ``figures`` subcommand: regenerate the paper's figures.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_figures`.
    """
    p = sub.add_parser(
        "figures", help="regenerate the paper's figures (PDF and PNG)",
        description="Compute and draw the paper's Figs. 1-9 on its simulation parameters "
        "and write figNN_name.pdf and .png for each; each file's path is printed as it is "
        "written. 'python -m paper_figures' runs this command.")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="output folder, relative to the working folder, created if missing "
                   f"(default: {FIGURES_OUT})")
    p.add_argument("--only", type=_figure_numbers, default=None, metavar="3,5",
                   help="figure numbers to make, unknown ones refused (default: all)")
    p.add_argument("--quick", action="store_true",
                   help="reduced Monte Carlo and OCP sizes, for a preview (default: full)")
    p.set_defaults(run=run_figures)


def run_figures(args) -> int:
    """Run ``figures``: make the figures (PDF and PNG).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``figures``.

    Returns
    -------
    int
        Exit status: 0.
    """
    out = check_out_dir("--out", str(FIGURES_OUT if args.out is None else args.out))
    # heavy (matplotlib, CasADi, numba kernels): imported when the subcommand runs
    from experiments.studies.figures import make_figures
    t0 = time.perf_counter()
    files = make_figures(out, args.only, args.quick,
                         log=lambda line: print(line, file=sys.stderr))
    for path in files:
        print(path)
    print(f"{len(files)} files in {out} ({time.perf_counter() - t0:.1f} s)", file=sys.stderr)
    return 0
