"""Subcommands that run the studies: ``validate`` (closed forms against CasADi),
``guaranteed`` (the region G and the breach search), ``guaranteed-study`` (G's convergence
against the OCP), ``bench`` (throughput against OMPL) and ``figures`` (the
paper's figures; ``python -m paper_figures`` runs this one). ``sweep`` (a parameter grid)
is in :mod:`experiments.commands.sweep`.

``add_<name>(sub)`` declares the arguments and sets ``run=run_<name>``; ``run_<name>(args)``
computes, prints, writes its files atomically and returns the exit status. The studies load
numba kernels, CasADi, OMPL or matplotlib, so ``run_*`` import them once the input is known
to be valid.

Why this module is long: five subcommands, each a declaration and a runner with its numpydoc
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
    UsageError,
    add_param_args,
    emit,
    finite_float,
    params_from_args,
    positive_int,
    print_json,
    seed_arg,
)
from experiments.commands.outputs import check_out_dir, check_out_file, check_plot_file
from experiments.commands.runtime import Interrupted, Stages, add_quiet, note, show_bar

__all__ = [
    "add_bench",
    "add_figures",
    "add_guaranteed",
    "add_guaranteed_study",
        "add_validate",
    "run_bench",
    "run_figures",
    "run_guaranteed",
    "run_guaranteed_study",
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
    "time field. Every case with a point target also checks the time to come within a "
    "capture radius eps of its point (its own disk kinds) against both problems with a "
    "terminal disk constraint. Exit status 1 when a check beats the closed form or an OCP fails."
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
                   help="ground-truth sets: reachable-set and dominance-region boundaries "
                   "traced on the OCP time field against the closed form (default: off)")
    p.add_argument("--workers", type=positive_int("--workers"), default=None,
                   help="worker processes (default: every core)")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="also write validation_cases.csv and validation.png into DIR "
                   "(created if missing) (default: write nothing)")
    p.add_argument("--json", action="store_true", help="print JSON instead of the report")
    add_quiet(p)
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
    from experiments.studies.validate import (  # heavy, as above
        ValidationInterrupted,
        run_validation,
    )
    from experiments.studies.validate_report import (  # heavy, as above
        format_report,
        report_to_json,
        write_csv,
    )

    note(args, f"started: {args.n} cases")
    try:
        report = run_validation(args.n, args.seed, progress=show_bar(args),
                                independent=args.independent, knockout=args.knockout,
                                workers=args.workers, disk=args.disk)
    except ValidationInterrupted as stop:
        part = stop.report
        bad = (len(part.closed_form_beaten) + len(part.ocp_failures) + len(part.disk_beaten)
               + len(part.disk_failures))
        done = (f"{part.n} of {stop.total} cases finished (max rel. error "
                f"{part.max_rel_err:.2g}, {bad} beaten or failed)")
        if out is None:
            raise Interrupted(f"{done}; nothing written (--out DIR keeps finished cases)"
                              ) from None
        kept = atomic_write(out / "validation_cases.partial.csv",
                            lambda tmp: write_csv(part, tmp))
        raise Interrupted(f"{done}, kept in {kept}; run again to validate all") from None
    note(args, f"done: {report.n} cases in {report.wall_time:.1f} s")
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
    return 1 if report.bad else 0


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
                   help="engagement radius, in (r_T - rho_A, r_T + rho_T - rho_A] "
                   "(default: the head-on r_D*)")
    p.add_argument("--no-radius", action="store_true",
                   help="skip the guaranteed reading of r_D* (one more lattice) "
                   "(default: compute it)")
    p.add_argument("--plot", metavar="FILE",
                   help="also draw G, C and the best breach path to FILE, format from its "
                   "extension (its folder must exist) (default: no figure)")
    p.add_argument("--json", action="store_true", help="print JSON instead of the table")
    add_quiet(p)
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
    params.require_dubins("guaranteed (its certificates are for Dubins agents)")
    if args.r is not None:
        lo, hi = max(params.r_T - params.rho_A, 0.0), params.r_max
        if not lo < args.r <= hi:
            raise UsageError(
                f"--r must be in (r_T - rho_A, r_T + rho_T - rho_A] = ({lo:g}, {hi:g}] (the "
                f"intruder, at r + rho_A, between the target and the TSR's edge), got {args.r:g}")
    if args.plot:
        check_plot_file("--plot", args.plot)
    # heavy (numba kernels): imported once the input is known to be valid
    from experiments.io import save_figure
    from experiments.studies.guaranteed import STAGES, run_guaranteed  # heavy, as above

    note(args, "started: lattice of G, C, breach search"
         + ("" if args.no_radius else ", guaranteed r_D*"))
    bar = Stages(args, len(STAGES) - (1 if args.no_radius else 0), "guaranteed")
    try:
        rep = run_guaranteed(params, args.r, with_radius=not args.no_radius,
                             on_stage=bar.start)
    finally:
        bar.close()
    note(args, f"done in {rep.wall_time:.1f} s")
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
    add_quiet(p)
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

    note(args, "started" + (" (--quick)" if args.quick else ""))
    study = run_study(args.quick, progress=not args.quiet)
    note(args, "done")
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
                   help="10^5 sizes instead of 10^6 (default: 10^6); with --certify, point "
                   "capture only")
    p.add_argument("--certify", action="store_true",
                   help="time the certified answers (G, the breach search, the guaranteed "
                   "reading, guaranteed, analyze --reading all) and each kept optimization")
    p.add_argument("--baseline", metavar="DIR", type=existing_checkout,
                   help="with --certify: a checkout of another version (e.g. a git worktree "
                   "of the commit before a change), timed beside this one; prints the ratios")
    add_quiet(p)
    p.set_defaults(run=run_bench)


def existing_checkout(text: str) -> Path:
    """``--baseline``: a folder holding the toolkit's packages (``reach`` and
    ``experiments``)."""
    path = Path(text)
    if not (path / "reach").is_dir() or not (path / "experiments").is_dir():
        raise argparse.ArgumentTypeError(f"{text!r} is not a checkout of dubins-defense "
                                         "(no reach/ and experiments/ folders)")
    return path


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
    if args.baseline is not None and not args.certify:
        raise ValueError("--baseline needs --certify")
    if args.certify:
        from experiments.studies.bench_certify import format_certify_bench, run_certify_bench

        note(args, "started: certified answers" + (f", beside {args.baseline}"
                                                   if args.baseline else ""))
        text = format_certify_bench(run_certify_bench(args.baseline, quick=args.quick))
        note(args, "done")
        print(text)
        return 0
    # heavy (numba kernels, OMPL): imported when the subcommand runs
    from experiments.studies.bench import QUICK_SIZES, format_bench, run_benchmarks

    note(args, "started" + (" (--quick: 10^5 sizes)" if args.quick else " (10^6 sizes)"))
    text = format_bench(run_benchmarks(**(QUICK_SIZES if args.quick else {})))
    note(args, "done")
    print(text)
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
    add_quiet(p)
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
    from experiments.studies.figures import FIGURES, FORMATS, make_figures

    wanted = sorted(FIGURES if args.only is None else args.only)
    unknown = sorted(set(wanted) - set(FIGURES))
    if unknown:
        raise UsageError(f"--only: unknown figure(s) {', '.join(map(str, unknown))}; the "
                         f"figures are {', '.join(map(str, sorted(FIGURES)))}")
    say = (lambda line: None) if args.quiet else (
        lambda line: print(line, file=sys.stderr, flush=True))
    say(f"dubins-defense figures: making {len(wanted)} figure(s) into {out}"
        + (" (--quick: reduced sizes)" if args.quick else ""))
    t0 = time.perf_counter()
    files: list[Path] = []

    def written(path: Path) -> None:
        files.append(path)
        print(path, flush=True)

    try:
        make_figures(out, wanted, args.quick, log=say, on_file=written)
    except KeyboardInterrupt:
        done = [n for n in wanted if sum(f.stem == FIGURES[n] for f in files) == len(FORMATS)]
        rest = [n for n in wanted if n not in done]
        kept = (f"figure(s) {', '.join(map(str, done))} written to {out}" if done
                else "no figure written")
        raise Interrupted(f"{kept}; run again with --only {','.join(map(str, rest))} "
                          "to make the rest") from None
    say(f"dubins-defense figures: {len(files)} files in {out} "
        f"({time.perf_counter() - t0:.1f} s)")
    return 0
