"""The subcommands of the guaranteed region: ``guaranteed`` (G and the breach search at one
engagement, resumable by stage) and ``guaranteed-study`` (G's convergence against the OCP).

``add_<name>(sub)`` declares the arguments and sets ``run=run_<name>``; ``run_<name>(args)``
computes, prints, writes its files atomically and returns the exit status. The studies load
numba kernels and CasADi, so ``run_*`` import them once the input is known to be valid
(:mod:`experiments.commands.heavy`).
"""

from __future__ import annotations

from experiments.commands import heavy
from experiments.commands.args import (
    add_param_args,
    check_engagement_radius,
    emit,
    finite_float,
    params_from_args,
    result_json,
    run_provenance,
)
from experiments.commands.outputs import add_plot_option, check_out_dir, check_plot_file
from experiments.commands.resume import interrupted_line, open_checkpoint, say_resumed
from experiments.commands.runtime import Interrupted, Stages, add_output_flags, note, output_begins
from experiments.io.files import save_figure, write_json

__all__ = ["STUDY_JSON", "add_guaranteed", "add_guaranteed_study", "run_guaranteed",
           "run_guaranteed_study"]

STUDY_JSON = "guaranteed_study.json"
"""The file ``guaranteed-study --out DIR`` writes in DIR."""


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
    add_plot_option(p, "G, C and the best breach path")
    add_output_flags(p)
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
    check_engagement_radius("--r", args.r, params)
    if args.plot is not None:
        check_plot_file("--plot", args.plot)
    study = heavy.guaranteed_region
    n_stages = len(study.STAGES) - (1 if args.no_radius else 0)
    store = open_checkpoint("guaranteed", {"params": params.as_dict(), "r": args.r,
                                           "with_radius": not args.no_radius})
    say_resumed(args, store, n_stages, "stages")
    note(args, "started: lattice of G, C, breach search"
         + ("" if args.no_radius else ", guaranteed r_D*"))
    bar = Stages(args, n_stages, "guaranteed")
    started: list[str] = []
    try:
        rep = study.run_guaranteed(params, args.r, with_radius=not args.no_radius,
                                   on_stage=lambda name: (started.append(name),
                                                          bar.start(name)),
                                   store=store)
    except KeyboardInterrupt:
        bar.close()
        done = max(len(started) - 1, 0)
        raise Interrupted(interrupted_line(done, n_stages, "stages", store)) from None
    finally:
        bar.close()
    note(args, f"done in {rep.wall_time:.1f} s")
    if args.plot is not None:
        save_figure(heavy.guaranteed_plot.guaranteed_figure(rep), args.plot)
    emit(rep, args.json, provenance=run_provenance(args, params))
    store.discard()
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
    p.add_argument("--out", metavar="DIR", default=None,
                   help=f"also write the study as JSON to DIR/{STUDY_JSON} (DIR created if "
                   "missing) (default: print only)")
    add_output_flags(p)
    p.set_defaults(run=run_guaranteed_study)


def run_guaranteed_study(args) -> int:
    """Run ``guaranteed-study``: run the convergence study, print it, optionally write its JSON
    (``--out``).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``guaranteed-study``.

    Returns
    -------
    int
        Exit status: 0.
    """
    out = None if args.out is None else check_out_dir("--out", args.out)
    note(args, "started" + (" (--quick)" if args.quick else ""))
    study = heavy.guaranteed_study.run_study(args.quick, progress=not args.quiet)
    note(args, "done")
    provenance = run_provenance(args)
    output_begins()
    if out is not None:
        write_json(out / STUDY_JSON, result_json(study, provenance))
    emit(study, args.json, provenance)
    return 0
