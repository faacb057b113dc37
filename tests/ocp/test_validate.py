"""The validation experiment on a few cases of every kind (quick)."""

from __future__ import annotations

import json

from experiments.studies.validate import KINDS, run_validation
from experiments.studies.validate_report import format_report, report_to_json, write_csv


def test_small_validation_run(tmp_path):
    rep = run_validation(len(KINDS), seed=5, progress=False)
    assert set(rep.per_kind) == set(KINDS)
    assert not rep.ocp_failures and not rep.closed_form_beaten
    assert rep.max_rel_err <= 1e-5
    d = report_to_json(rep)
    assert {"cases", "max_rel_err", "median_rel_err", "closed_form_beaten", "ocp_failures",
            "per_kind"} <= set(d)
    json.dumps(d, allow_nan=False)
    assert "dominance_boundary" in format_report(rep)
    path = write_csv(rep, tmp_path / "cases.csv")
    assert len(path.read_text().splitlines()) == len(KINDS) + 1
    dom = next(c for c in rep.cases if c.kind == "dominance_boundary")
    assert len(dom.solves) == 2 and dom.boundary_err <= 1e-5
