"""Two studies' results as JSON-ready data and text tables: the paper's conclusions
against a capture radius (:class:`~experiments.studies.capture_study.CaptureStudy`) and the
guaranteed region's lattice against certified OCPs
(:class:`~experiments.studies.guaranteed_study.GuaranteedStudy`).

Reads the results only; recomputes nothing. Non-finite numbers become JSON ``null``
(:func:`~experiments.present.layout.json_number`). Lengths in the paper's units, times with
the defender's speed 1, wall times in s; G's study in the head-on local frame.
"""

from __future__ import annotations

from experiments.present.layout import json_number
from experiments.studies.capture_study import CaptureStudy
from experiments.studies.guaranteed_study import GuaranteedStudy
from reach.game.readings import PAPER_READINGS
from reach.params import CERTIFICATE_STATEMENT

__all__ = ["PRESENTS", "capture_study_to_json", "format_capture_study", "format_study",
           "study_to_json"]

# ------------------------------------------------------------------------ capture radius


def capture_study_to_json(study: CaptureStudy) -> dict:
    """The study as JSON-ready data (infinite margins, no path at all, as None).

    Parameters
    ----------
    study : CaptureStudy
        The study.

    Returns
    -------
    dict
        ``params``, ``r_engage``, ``r_other``, ``rows``, ``threshold``,
        ``threshold_bracket``.
    """
    num = json_number
    return {
        "params": study.params.as_dict(), "r_engage": study.r_engage, "r_other": study.r_other,
        "rows": [{k: num(v) if isinstance(v, float) else v for k, v in r.items()}
                 for r in study.rows],
        "threshold": study.threshold,
        "threshold_bracket": None if study.threshold_bracket is None else list(
            study.threshold_bracket),
    }


def format_capture_study(study: CaptureStudy) -> str:
    """A text table of the study, one line per eps, then the threshold.

    Parameters
    ----------
    study : CaptureStudy
        From :func:`~experiments.studies.capture_study.run_capture_study`.

    Returns
    -------
    str
        The table.
    """
    def f(v, w=8, d=4):
        return f"{'-':>{w}}" if v is None else f"{v:{w}.{d}f}"

    head = (f"{'eps':>6} " + " ".join(f"{n[:8]:>8} {'p2*':>6} {'%inf':>6}" for n in PAPER_READINGS)
            + f" {'margin':>9} {'family':>6}" + (" margin@r2" if study.r_other else ""))
    lines = [f"capture radius study: breach margins at r = {study.r_engage:.4f}", head]
    for r in study.rows:
        s = f"{r['eps']:6.3f} "
        s += " ".join(f"{f(r[f'{n}.r_D'])} {f(r[f'{n}.p2'], 6, 3)} "
                      f"{f(r[f'{n}.percentage_inf'], 6, 2)}" for n in PAPER_READINGS)
        s += f" {r['margin']:+9.5f} {r['family']:>6}"
        if study.r_other:
            s += f" {r['margin_other']:+9.5f}"
        lines.append(s)
    if study.threshold is None:
        lines.append("threshold: the best margin does not change sign on the grid")
    else:
        a, b = study.threshold_bracket
        lines.append(f"threshold: certified breaches at the engagement up to eps = {a:.4f}, "
                     f"none found from {b:.4f} (threshold ~ {study.threshold:.4f})")
    lines.append(f"margins (time; > 0 proves a breach): {CERTIFICATE_STATEMENT}")
    return "\n".join(lines)


# ------------------------------------------------------------ the lattice against the OCP


def study_to_json(st: GuaranteedStudy) -> dict:
    """JSON-safe dict (non-finite numbers -> None): params, r, seed, OCP cost, rows, probes.

    Parameters
    ----------
    st : GuaranteedStudy

    Returns
    -------
    dict
        Each row with its ``agreement``; each probe with its fields as lists.
    """
    f = json_number
    return {
        "params": st.params.as_dict(),
        "r": st.r,
        "seed": st.seed,
        "ocp_solves": st.ocp_solves,
        "ocp_seconds": st.ocp_seconds,
        "rows": [{**{k: (f(v) if isinstance(v, float) else v) for k, v in vars(row).items()},
                  "agreement": f(row.agreement)} for row in st.rows],
        "probes": [{"base": list(p.base), "normal": list(p.normal), "kind": p.kind,
                    "offsets": list(p.offsets), "ocp_margin": [f(m) for m in p.ocp_margin],
                    "ocp_offset": f(p.ocp_offset),
                    "lattice_in": {k: list(v) for k, v in p.lattice_in.items()},
                    "distance": p.distance} for p in st.probes],
    }


def format_study(st: GuaranteedStudy) -> str:
    """The study as a text table, one line per row, and a note on the probes and OCP cost.

    Parameters
    ----------
    st : GuaranteedStudy

    Returns
    -------
    str
        Seconds (s), area (length^2), tip x and distances (length), local frame.
    """
    head = ("resolution", "states", "search s", "boundary s", "total s", "area G", "tip x",
            "agree", "dist med", "dist p90", "dist max")
    lines = [head]
    for r in st.rows:
        lines.append((r.label, str(r.n_states), f"{r.search_seconds:.2f}",
                      f"{r.boundary_seconds:.2f}", f"{r.total_seconds:.2f}", f"{r.area:.4f}",
                      f"{r.tip_x:.4f}", f"{r.n_agree}/{r.n_points}", f"{r.distance_median:.4f}",
                      f"{r.distance_p90:.4f}", f"{r.distance_max:.4f}"))
    w = [max(len(x[i]) for x in lines) for i in range(len(head))]
    out = ["  ".join(c.ljust(k) for c, k in zip(row, w, strict=True)) for row in lines]
    out.insert(1, "  ".join("-" * k for k in w))
    n_root = sum(p.ocp_offset is not None for p in st.probes)
    out.append("")
    out.append(f"engagement r = {st.r:.6g}; {len(st.probes)} boundary probes ({n_root} with an "
               f"OCP boundary point), {st.ocp_solves} OCP solves in {st.ocp_seconds:.0f} s")
    out.append("agree: lattice and OCP classifications equal at the probe offsets; dist: "
               "distance from the OCP boundary point to the lattice boundary polygon")
    return "\n".join(out)


PRESENTS = ((CaptureStudy, capture_study_to_json, format_capture_study),
            (GuaranteedStudy, study_to_json, format_study))
"""The result types this module presents, with their JSON and text functions."""
