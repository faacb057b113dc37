"""The ``capture-study`` subcommand: the paper's conclusions against a capture radius eps
(:mod:`experiments.studies.capture_study`), as a table, JSON and a figure."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from experiments.commands.args import UsageError, add_param_args, finite_float, params_from_args
from experiments.commands.outputs import check_out_file, check_plot_file
from experiments.commands.runtime import add_quiet

__all__ = ["add_capture_study", "run_capture_study"]


def _grid(text: str) -> list[float]:
    """``lo:hi:n`` (n evenly spaced values) or a comma list."""
    try:
        if ":" in text:
            lo, hi, n = text.split(":")
            n = int(n)
            if n < 1:
                raise ValueError
            lo, hi = float(lo), float(hi)
            return [lo + (hi - lo) * i / (n - 1) for i in range(n)] if n > 1 else [lo]
        return [float(v) for v in text.split(",")]
    except ValueError:
        raise UsageError(f"--eps: expected lo:hi:n or a comma list of numbers, got {text!r}"
                         ) from None


def add_capture_study(sub) -> None:
    """Declare ``capture-study``.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_capture_study`.
    """
    p = sub.add_parser(
        "capture-study",
        help="r_D*, p1*, p2*, percentage(inf) and the breach margin against a capture radius",
        description="The paper's readings and the best certified breach margin at the "
        "paper's engagement for each capture radius eps, and the eps where the engagement "
        "stops being certifiably breachable.",
    )
    add_param_args(p)
    p.add_argument("--eps", default="0:0.5:11", help="capture radii: lo:hi:n or a,b,c "
                   "(default 0:0.5:11)")
    p.add_argument("--r", type=finite_float("--r"), default=None, dest="r_engage",
                   help="engagement radius of the margins (default: r_T - rho_A / (1 + nu), "
                   "the head-on r_D*)")
    p.add_argument("--r-other", type=finite_float("--r-other"), default=None,
                   help="a second radius of margins, e.g. the guaranteed r_D* (default: none)")
    p.add_argument("--json", metavar="FILE", default=None,
                   help="also write the study as JSON to FILE (default: none)")
    p.add_argument("--plot", metavar="FILE", default=None,
                   help="also draw the curves to FILE, format from its extension (its folder "
                   "must exist) (default: no figure)")
    add_quiet(p)
    p.set_defaults(run=run_capture_study)


def run_capture_study(args) -> int:
    """Run ``capture-study``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``capture-study``.

    Returns
    -------
    int
        Exit status: 0.
    """
    params = params_from_args(args)
    params.require_dubins("capture-study (its certificates are for Dubins agents)")
    eps = _grid(args.eps)
    for e in eps:
        params.replace(capture_radius=e)  # validate every eps before any heavy work
    if args.json:
        check_out_file("--json", args.json)
    if args.plot:
        check_plot_file("--plot", args.plot)
    # heavy (numba kernels, scipy, matplotlib): imported once the input is known to be valid
    from experiments.io import atomic_write, save_figure
    from experiments.studies import capture_study as cs  # heavy, as above

    def say(msg: str) -> None:  # a line per stage, on a terminal too (the study has no bar)
        print(f"dubins-defense capture-study: {msg}", file=sys.stderr, flush=True)

    study = cs.run_capture_study(eps, params, args.r_engage, args.r_other,
                                 progress=None if args.quiet else say)
    data = cs.capture_study_to_json(study)
    print(cs.format_capture_study(study))
    if args.json:
        text = json.dumps(data, indent=1, allow_nan=False)
        atomic_write(Path(args.json), lambda tmp: tmp.write_text(text))
    if args.plot:
        from paper_figures.capture_plot import capture_figure  # heavy (matplotlib), as above

        save_figure(capture_figure(data), args.plot, dpi=150)
    return 0
