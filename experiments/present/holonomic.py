"""The holonomic study's result
(:class:`~experiments.studies.holonomic_study.HolonomicStudy`) as JSON-ready data and text
tables: the convergence of the Dubins results to the holonomic ones, and the four pairings.

Reads the result only; recomputes nothing. Non-finite numbers become JSON ``null`` except
the turn rates, an infinite one (a holonomic agent) spelled ``"inf"`` as a params file
spells it. Lengths in the paper's units, turn rates in rad per time unit.
"""

from __future__ import annotations

from experiments.io.provenance import param_json_value
from experiments.present.layout import json_number, params_json, table
from experiments.studies.holonomic_study import HolonomicStudy
from reach.game.readings import HEAD_ON, POINTWISE

__all__ = ["PRESENTS", "format_holonomic_study", "holonomic_study_to_json"]


def _numbers(row: dict) -> dict:
    return {k: json_number(v) if isinstance(v, float) else v for k, v in row.items()}


def holonomic_study_to_json(study: HolonomicStudy) -> dict:
    """The study as JSON-ready data.

    Parameters
    ----------
    study : HolonomicStudy
        The study.

    Returns
    -------
    dict
        ``params``, ``omegas``, ``predicted_slope``, ``capture_radius_coefficient``,
        ``limit``, ``convergence`` (rows), ``slopes`` and ``pairings`` (rows, the turn rates
        ``"inf"`` where holonomic).
    """
    return {
        "params": params_json(study.params),
        "omegas": list(study.omegas),
        "predicted_slope": study.predicted_slope,
        "capture_radius_coefficient": study.capture_radius_coefficient,
        "limit": _numbers(study.limit),
        "convergence": [_numbers(r) for r in study.convergence],
        "slopes": {k: json_number(v) for k, v in study.slopes.items()},
        "pairings": [{**_numbers(r), "omega_A": param_json_value(r["omega_A"]),
                      "omega_D": param_json_value(r["omega_D"])} for r in study.pairings],
    }


def _f(v: float | None, d: int = 4) -> str:
    return "-" if v is None else f"{v:.{d}f}"


def _e(v: float | None) -> str:
    return "-" if v is None else ("0 (exact)" if v == 0.0 else f"{v:+.3e}")


QUANTITIES = ((f"{POINTWISE}.r_D", "r_D* pointwise"), (f"{HEAD_ON}.r_D", "r_D* head-on"),
              (f"{HEAD_ON}.p1", "p1*"), (f"{HEAD_ON}.p2", "p2*"),
              (f"{HEAD_ON}.percentage_inf", "percentage(inf) %"),
              (f"{HEAD_ON}.capture_circle_radius", "capture circle radius"))
"""The convergence table's rows: key and label (p1*, p2*, percentage(inf) and the capture
circle of the head-on reading; the pointwise reading's coincide at these turn rates)."""


def convergence_lines(study: HolonomicStudy) -> list[str]:
    """The convergence table: a row per quantity, a column per omega (value and error),
    the holonomic limit and the fitted slope.

    Parameters
    ----------
    study : HolonomicStudy

    Returns
    -------
    list of str
        The aligned lines.
    """
    head = ["quantity", *(f"omega={w:g}" for w in study.omegas), "holonomic",
            *(f"error {w:g}" for w in study.omegas), "slope"]
    rows = [head]
    for key, label in QUANTITIES:
        vals = [_f(r[key]) for r in study.convergence]
        errs = [_e(r[f"error.{key}"]) for r in study.convergence]
        slope = study.slopes[key]
        rows.append([label, *vals, _f(study.limit[key]), *errs,
                     "-" if slope is None else f"{slope:.3f}"])
    return table(rows)


def pairing_lines(study: HolonomicStudy) -> list[str]:
    """The four pairings: r_D* of both readings, p2* and percentage(inf) of each.

    Parameters
    ----------
    study : HolonomicStudy

    Returns
    -------
    list of str
        The aligned lines.
    """
    rows = [["intruder-defender", "r_D* pw", "p2* pw", "%inf pw", "r_D* head-on",
             "p2* head-on", "%inf head-on"]]
    for r in study.pairings:
        rows.append([r["pairing"], *(
            _f(r[f"{n}.{k}"], 2 if k == "percentage_inf" else 4)
            for n in (POINTWISE, HEAD_ON) for k in ("r_D", "p2", "percentage_inf"))])
    return table(rows)


def format_holonomic_study(study: HolonomicStudy) -> str:
    """Both tables as text, with the predicted and fitted rates.

    Parameters
    ----------
    study : HolonomicStudy
        From :func:`~experiments.studies.holonomic_study.run_holonomic_study`.

    Returns
    -------
    str
        The two tables and their notes.
    """
    p = study.params
    lines = [f"convergence to the holonomic game: omega_A = omega_D = omega (rad / time), "
             f"nu={p.nu:g} r_T={p.r_T:g} rho_T={p.rho_T:g} rho_A={p.rho_A:g}",
             *convergence_lines(study),
             f"predicted: every error first order in R = v / omega (log-log slope "
             f"{study.predicted_slope:g}); the capture circle's gap pi nu / ((1 - nu) omega) "
             f"= {study.capture_radius_coefficient:.4f} / omega",
             "",
             f"four pairings at omega_A={p.omega_A:g}, omega_D={p.omega_D:g} (holonomic: inf)",
             *pairing_lines(study)]
    return "\n".join(lines)


PRESENTS = ((HolonomicStudy, holonomic_study_to_json, format_holonomic_study),)
"""The result types this module presents, with their JSON and text functions."""
