"""Subcommands of the tools beside the studies: ``bench`` (throughput against OMPL) and
``figures`` (the paper's figures; ``python -m paper_figures`` runs this one). ``validate``
is in :mod:`experiments.commands.validate`, ``guaranteed`` and ``guaranteed-study`` in
:mod:`experiments.commands.guaranteed`, ``sweep`` in :mod:`experiments.commands.sweep`.

``add_<name>(sub)`` declares the arguments and sets ``run=run_<name>``; ``run_<name>(args)``
computes, prints, writes its files atomically and returns the exit status. The studies load
numba kernels, OMPL or matplotlib, so ``run_*`` import them once the input is known to be
valid (:mod:`experiments.commands.heavy`).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from experiments.commands import heavy
from experiments.commands.args import UsageError, emit, print_json, run_provenance
from experiments.commands.outputs import check_out_dir
from experiments.commands.runtime import Interrupted, add_output_flags, note

__all__ = ["add_bench", "add_figures", "run_bench", "run_figures"]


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
                   "of the commit before a change), timed beside this one; prints the ratios "
                   "(default: none, this version alone)")
    add_output_flags(p)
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
    if args.certify:  # the workloads run in subprocesses; this process only times them
        note(args, "started: certified answers" + (f", beside {args.baseline}"
                                                   if args.baseline else ""))
        report = heavy.bench_certify.run_certify_bench(args.baseline, quick=args.quick)
    else:
        note(args, "started" + (" (--quick: 10^5 sizes)" if args.quick else " (10^6 sizes)"))
        bench = heavy.bench
        report = bench.run_benchmarks(**(bench.QUICK_SIZES if args.quick else {}))
    note(args, "done")
    emit(report, args.json, provenance=run_provenance(args))
    return 0


# ------------------------------------------------------------------------------ figures

FIGURES_OUT = "paper_figures/out"  # as experiments.studies.figures.DEFAULT_OUT (heavy import)
FIGURE_SIZES = ("column", "page", "slides")  # as paper_figures.style.SIZES (heavy import)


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
        "figures", help="regenerate the paper's figures (PDF, SVG, PNG and a caption)",
        description="Compute and draw the paper's Figs. 1-9 on its simulation parameters "
        "and write figNN_name.pdf, .svg (fonts embedded) and .png for each, and beside them "
        "figNN_name.txt, the caption: what the figure shows, under which reading and "
        "parameters, and how it differs from the paper's. Each file's path is printed as "
        "it is written. 'python -m paper_figures' runs this command.")
    p.add_argument("--out", metavar="DIR", default=None,
                   help="output folder, relative to the working folder, created if missing "
                   f"(default: {FIGURES_OUT})")
    p.add_argument("--only", type=_figure_numbers, default=None, metavar="3,5",
                   help="figure numbers to make, unknown ones refused (default: all)")
    p.add_argument("--quick", action="store_true",
                   help="reduced Monte Carlo and OCP sizes, for a preview (default: full)")
    p.add_argument("--size", choices=FIGURE_SIZES, default=None,
                   help="figure width: column (3.5 in), page (7.16 in) or slides (page "
                   "width, fonts 1.25 times larger) (default: each figure's own, column or "
                   "page as in a two-column paper)")
    add_output_flags(p)
    p.set_defaults(run=run_figures)


def run_figures(args) -> int:
    """Run ``figures``: make the figures (PDF, SVG, PNG) and their captions; print each
    file's path as it is written, or with ``--json`` the list of them at the end.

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
    figures = heavy.figures  # matplotlib, CasADi, numba kernels
    names, outputs = figures.FIGURES, figures.OUTPUTS  # figure number -> file stem; suffixes

    wanted = sorted(names if args.only is None else args.only)
    unknown = sorted(set(wanted) - set(names))
    if unknown:
        raise UsageError(f"--only: unknown figure(s) {', '.join(map(str, unknown))}; the "
                         f"figures are {', '.join(map(str, sorted(names)))}")
    say = (lambda line: None) if args.quiet else (
        lambda line: print(line, file=sys.stderr, flush=True))
    say(f"dubins-defense figures: making {len(wanted)} figure(s) into {out}"
        + (" (--quick: reduced sizes)" if args.quick else "")
        + (f" at --size {args.size}" if args.size else ""))
    t0 = time.perf_counter()
    files: list[Path] = []

    def written(path: Path) -> None:
        files.append(path)
        if not args.json:
            print(path, flush=True)

    try:
        figures.make_figures(out, wanted, args.quick, size=args.size, log=say, on_file=written)
    except KeyboardInterrupt:
        done = [n for n in wanted if sum(f.stem == names[n] for f in files) == len(outputs)]
        rest = [n for n in wanted if n not in done]
        kept = (f"figure(s) {', '.join(map(str, done))} written to {out}" if done
                else "no figure written")
        raise Interrupted(f"{kept}; run again with --only {','.join(map(str, rest))} "
                          "to make the rest") from None
    say(f"dubins-defense figures: {len(files)} files in {out} "
        f"({time.perf_counter() - t0:.1f} s)")
    if args.json:
        print_json({"provenance": run_provenance(args), "out": str(out), "figures": wanted,
                    "files": [str(f) for f in files]})
    return 0
