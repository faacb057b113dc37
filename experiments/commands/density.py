"""The ``density-study`` subcommand: percentage(inf) against the von Mises concentration of
the arrival angle (:mod:`experiments.studies.density_study`), as a table, JSON and a
figure."""

from __future__ import annotations

from experiments.commands import heavy
from experiments.commands.args import (
    UsageError,
    add_param_args,
    emit,
    finite_float,
    params_from_args,
    positive_int,
    reading_arg,
    result_json,
    run_provenance,
)
from experiments.commands.limits import SizeError
from experiments.commands.runtime import add_output_flags
from experiments.commands.study_files import (
    add_study_files,
    check_study_files,
    study_progress,
    write_study_files,
)
from reach.game.readings import HEAD_ON, PAPER_READINGS

__all__ = ["DENSITY_JSON", "MAX_KAPPAS", "add_density_study", "run_density_study"]

DENSITY_JSON = "density_study.json"
"""The file ``density-study --out DIR`` writes in DIR."""
MAX_KAPPAS = 1000
"""Most KAPPA values a study takes (each a chain of --grid cells, about a second)."""
MAX_GRID = 1 << 20
"""Most cells of the chain (memory and time grow linearly)."""


def kappa_values(text: str) -> list[float]:
    """``--kappa``: ``lo:hi:n`` (n evenly spaced values, ends included) or a comma list, at
    most :data:`MAX_KAPPAS` values, counted before any is made.

    Parameters
    ----------
    text : str
        The flag's text.

    Returns
    -------
    list of float
    """
    parts = text.split(":")
    try:
        if len(parts) == 3:
            lo, hi, count = float(parts[0]), float(parts[1]), int(parts[2])
            if count < 2 and lo != hi or count < 1:
                raise ValueError
        elif len(parts) == 1:
            values = [float(v) for v in text.split(",")]
            lo = hi = count = None
        else:
            raise ValueError
    except ValueError:
        raise UsageError(f"--kappa: expected lo:hi:n (n >= 2, or 1 with lo = hi) or a comma "
                         f"list of numbers, got {text!r}") from None
    n = len(values) if count is None else count
    if n > MAX_KAPPAS:
        raise SizeError(f"--kappa: {n} values; at most {MAX_KAPPAS} are run")
    if count is None:
        return values
    return [lo] if count == 1 else [lo + (hi - lo) * i / (count - 1) for i in range(count)]


def add_density_study(sub) -> None:
    """Declare ``density-study``.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_density_study`.
    """
    p = sub.add_parser(
        "density-study",
        help="percentage(inf) against the von Mises concentration of the arrival angle",
        description="The limit capture percentage of the chain on the defender's "
        "configuration when intruders arrive at von Mises(MEAN, KAPPA) angles, for each "
        "KAPPA (KAPPA = 0 is the paper's uniform law).",
    )
    add_param_args(p)
    p.add_argument("--kappa", default="0:20:21",
                   help=f"concentrations: lo:hi:n or a,b,c, each >= 0, at most {MAX_KAPPAS} "
                   "values (default 0:20:21)")
    p.add_argument("--mean", type=finite_float("--mean"), default=0.0,
                   help="the mean direction MEAN (rad, global frame) (default: 0)")
    p.add_argument("--reading", type=reading_arg(PAPER_READINGS), choices=PAPER_READINGS,
                   default=HEAD_ON, help=f"the reading of r_D* (default: {HEAD_ON})")
    p.add_argument("--grid", type=positive_int("--grid"), default=None,
                   help="cells of the chain on the capture circle, 8 to "
                   f"{MAX_GRID} (default: 16384)")
    add_study_files(p, DENSITY_JSON, "the curve")
    add_output_flags(p)
    p.set_defaults(run=run_density_study)


def run_density_study(args) -> int:
    """Run ``density-study``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``density-study``.

    Returns
    -------
    int
        Exit status: 0 (2 invalid input, 3 too many values).
    """
    params = params_from_args(args)
    kappas = kappa_values(args.kappa)
    bad = [k for k in kappas if not k >= 0 or k == float("inf")]
    if bad:
        raise UsageError(f"--kappa: KAPPA must be finite and >= 0, got {bad[0]:g}")
    grid = args.grid
    if grid is not None and not 8 <= grid <= MAX_GRID:
        raise UsageError(f"--grid must be in [8, {MAX_GRID}], got {grid}")
    out = check_study_files(args)
    study_mod = heavy.density_study
    extra = {} if grid is None else {"n_grid": grid}
    study = study_mod.run_density_study(kappas, params, args.mean, args.reading,
                                        progress=study_progress(args, "density-study"), **extra)
    data = result_json(study, run_provenance(args, params))
    write_study_files(out, DENSITY_JSON, data, args.plot,
                      lambda d: heavy.density_plot.density_figure(d))
    emit(study, args.json, data["provenance"])
    return 0
