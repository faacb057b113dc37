"""The arrival-density study (:class:`~experiments.studies.density_study.DensityStudy`) as
JSON-ready data and a text table: percentage(inf) against the von Mises concentration.

Reads the result only; recomputes nothing. Percentages in [0, 100], MEAN in radians.
"""

from __future__ import annotations

from experiments.present.layout import json_number, note_lines, params_json, params_line, table
from experiments.studies.density_study import DensityStudy

__all__ = ["PRESENTS", "density_study_to_json", "format_density_study"]

ROW_KEYS = ("kappa", "percentage_inf", "p_first", "p_circle")


def density_study_to_json(study: DensityStudy) -> dict:
    """``{"params", "reading", "mean", "n_grid", "uniform_percentage_inf", "rows"}``.

    Parameters
    ----------
    study : DensityStudy
        The study.

    Returns
    -------
    dict
    """
    return {
        "params": params_json(study.params),
        "reading": study.reading,
        "mean": study.mean,
        "n_grid": study.n_grid,
        "uniform_percentage_inf": json_number(study.uniform_percentage_inf),
        "rows": [{**{k: json_number(r[k]) for k in ROW_KEYS}, "converged": r["converged"]}
                 for r in study.rows],
    }


def format_density_study(study: DensityStudy) -> str:
    """One row per KAPPA: percentage(inf), the first capture's probability, the circle's
    stationary capture probability.

    Parameters
    ----------
    study : DensityStudy
        The study.

    Returns
    -------
    str
    """
    rows = [["KAPPA", "percentage(inf) %", "P(first captured)", "p(capture | circle)"]]
    for r in study.rows:
        rows.append([f"{r['kappa']:g}", f"{r['percentage_inf']:.4f}", f"{r['p_first']:.4f}",
                     f"{r['p_circle']:.4f}" + ("" if r["converged"] else " (not converged)")])
    notes = [("arrivals", f"von Mises, MEAN = {study.mean:g} rad; KAPPA = 0 is the paper's "
              f"uniform law (two-state chain: {study.uniform_percentage_inf:.4f} %)"),
             ("chain", f"on the defender's configuration, {study.n_grid} cells on the capture "
              f"circle; reading {study.reading}")]
    return "\n".join([params_line(study.params), "", *table(rows), "", *note_lines(notes)])


PRESENTS = ((DensityStudy, density_study_to_json, format_density_study),)
"""The result types this module presents, with their JSON and text functions."""
