"""The ``holonomic-study`` subcommand: what the turning constraints cost
(:mod:`experiments.studies.holonomic_study`): the Dubins results converging to the holonomic
ones as omega grows, and the four pairings of vehicle models, as tables, JSON and a
figure."""

from __future__ import annotations

import math

from experiments.commands import heavy
from experiments.commands.args import (
    UsageError,
    add_param_args,
    emit,
    params_from_args,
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

__all__ = ["MAX_OMEGAS", "STUDY_JSON", "add_holonomic_study", "run_holonomic_study"]

STUDY_JSON = "holonomic_study.json"
"""The file ``holonomic-study --out DIR`` writes in DIR."""
MAX_OMEGAS = 12
"""Most turn rates the convergence table takes (each an analysis of both readings)."""


def _omegas(text: str) -> list[float]:
    """``--omegas``: a comma list of finite turn rates > 0, increasing, at most
    :data:`MAX_OMEGAS`, counted before any is parsed."""
    parts = text.split(",")
    if len(parts) > MAX_OMEGAS:
        raise SizeError(f"--omegas: {len(parts)} values, each an analysis; at most "
                        f"{MAX_OMEGAS} are run")
    try:
        vals = [float(v) for v in parts]
    except ValueError:
        raise UsageError(f"--omegas: expected a comma list of numbers, got {text!r}") from None
    if not all(math.isfinite(v) and v > 0 for v in vals):
        raise UsageError(f"--omegas must be finite turn rates > 0 (rad / time), got {text!r}")
    if any(b <= a for a, b in zip(vals, vals[1:], strict=False)):
        raise UsageError(f"--omegas must increase, got {text!r}")
    return vals


def add_holonomic_study(sub) -> None:
    """Declare ``holonomic-study``.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_holonomic_study`.
    """
    p = sub.add_parser(
        "holonomic-study",
        help="what the turning constraints cost: convergence to the holonomic game, and "
        "the four pairings of vehicle models",
        description="r_D* (pointwise and head-on), p1*, p2*, percentage(inf) and the "
        "capture circle at omega_A = omega_D = each of --omegas against both agents "
        "holonomic, with the errors' fitted log-log slopes (predicted: -1); and the same "
        "for the four pairings (Dubins or holonomic intruder and defender) at the "
        "parameters' turn rates.",
    )
    add_param_args(p)
    p.add_argument("--omegas", default="10,100,1000",
                   help="turn rates omega_A = omega_D of the convergence table (rad / time), "
                   f"a comma list, increasing, at most {MAX_OMEGAS} (default 10,100,1000)")
    add_study_files(p, STUDY_JSON, "the figure")
    add_output_flags(p)
    p.set_defaults(run=run_holonomic_study)


def run_holonomic_study(args) -> int:
    """Run ``holonomic-study``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``holonomic-study``.

    Returns
    -------
    int
        Exit status: 0 (2 invalid input, 3 too many turn rates).
    """
    params = params_from_args(args)
    if params.intruder_model != "dubins" or params.defender_model != "dubins":
        raise UsageError("--intruder/--defender holonomic: holonomic-study sets the vehicle "
                         "models itself (the four pairings); give finite --omega-a/--omega-d")
    omegas = _omegas(args.omegas)
    out = check_study_files(args)
    study = heavy.holonomic_study.run_holonomic_study(
        omegas, params, progress=study_progress(args, "holonomic-study"))
    data = result_json(study, run_provenance(args, params))
    write_study_files(out, STUDY_JSON, data, args.plot,
                      lambda d: heavy.holonomic_plot.holonomic_figure(d))
    emit(study, args.json, data["provenance"])
    return 0
