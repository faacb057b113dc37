"""The ``capture-study`` subcommand: the paper's conclusions against a capture radius eps
(:mod:`experiments.studies.capture_study`), as a table, JSON and a figure."""

from __future__ import annotations

from experiments.commands import heavy
from experiments.commands.args import (
    UsageError,
    add_param_args,
    check_engagement_radius,
    emit,
    finite_float,
    params_from_args,
    result_json,
    run_provenance,
)
from experiments.commands.limits import SizeError
from experiments.commands.resume import interrupted_line, open_checkpoint, say_resumed
from experiments.commands.runtime import Interrupted, add_output_flags
from experiments.commands.study_files import (
    add_study_files,
    check_study_files,
    study_progress,
    write_study_files,
)

__all__ = ["STUDY_JSON", "add_capture_study", "run_capture_study"]

STUDY_JSON = "capture_study.json"
"""The file ``capture-study --out DIR`` writes in DIR."""


MAX_EPS = 200
"""Most eps values a study takes (each costs an analysis and a breach search or two)."""


def _grid(text: str) -> list[float]:
    """``lo:hi:n`` (n evenly spaced values, ends included; lo = hi only with n = 1) or a
    comma list; at most :data:`MAX_EPS` values, counted before any is made."""
    try:
        if ":" in text:
            lo, hi, n = text.split(":")
            n = int(n)
            if n < 1:
                raise ValueError
            lo, hi = float(lo), float(hi)
        else:
            vals = [float(v) for v in text.split(",")]
            n = len(vals)
    except ValueError:
        raise UsageError(f"--eps: expected lo:hi:n or a comma list of numbers, got {text!r}"
                         ) from None
    if n > MAX_EPS:
        raise SizeError(f"--eps: {n} values, each an analysis and a breach search or two "
                        f"(minutes each); at most {MAX_EPS} are run (split the range)")
    if ":" not in text:
        return vals
    if n == 1 and lo != hi:
        raise UsageError(f"--eps {text}: one value cannot span {lo:g} to {hi:g}; give n >= 2 "
                         f"or lo = hi")
    return [lo + (hi - lo) * i / (n - 1) for i in range(n)] if n > 1 else [lo]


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
    p.add_argument("--eps", default="0:0.5:11", help="capture radii: lo:hi:n or a,b,c, at "
                   f"most {MAX_EPS} values; the study sets the capture radius itself, so "
                   "--capture-radius is refused (default 0:0.5:11)")
    p.add_argument("--r", type=finite_float("--r"), default=None, dest="r_engage",
                   help="engagement radius of the margins, in (r_T - rho_A, r_T + rho_T - "
                   "rho_A] (default: r_T - rho_A / (1 + nu), the head-on r_D*)")
    p.add_argument("--r-other", type=finite_float("--r-other"), default=None,
                   help="a second radius of margins, e.g. the guaranteed r_D*, in the same "
                   "range (default: none)")
    add_study_files(p, STUDY_JSON, "the curves")
    add_output_flags(p)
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
        Exit status: 0 (2 invalid input, 3 too many eps values, 130 interrupted: the finished
        rows are kept and reused by the same command).
    """
    params = params_from_args(args)
    params.require_dubins("capture-study (its certificates are for Dubins agents)")
    if params.capture_radius != 0.0:
        raise UsageError("--capture-radius: capture-study sets the capture radius itself, to "
                         "each value of --eps; give the values there (and none in --params)")
    eps = _grid(args.eps)
    for e in eps:
        params.replace(capture_radius=e)  # validate every eps before any heavy work
    check_engagement_radius("--r", args.r_engage, params)
    check_engagement_radius("--r-other", args.r_other, params)
    out = check_study_files(args)
    store = open_checkpoint("capture-study", {"params": params.as_dict(), "eps": eps,
                                              "r": args.r_engage, "r_other": args.r_other})
    say_resumed(args, store, len(eps), "eps rows and bisection steps")
    try:
        study = heavy.capture_study.run_capture_study(
            eps, params, args.r_engage, args.r_other,
            progress=study_progress(args, "capture-study"), store=store)
    except KeyboardInterrupt:
        rows = sum(k.startswith("row-") for k in store.keys())
        raise Interrupted(interrupted_line(rows, len(eps), "eps rows", store)) from None
    data = result_json(study, run_provenance(args, params))
    write_study_files(out, STUDY_JSON, data, args.plot,
                      lambda d: heavy.capture_plot.capture_figure(d))
    emit(study, args.json, data["provenance"])
    store.discard()
    return 0
