"""The studies are presented by :mod:`experiments.present` like every result (issue 29): the
dispatch reaches the studies' presenters, the validation's only when a report is presented
(its records load CasADi), and a sweep point stores its readings through its own storage
function, which agrees with the printed record on every stored field (the oracle: the
presenter the points were stored through before)."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import pytest

from experiments.present import (
    certify_bench_to_json,
    format_certify_bench,
    format_study,
    reading_to_json,
    study_to_json,
    to_json,
    to_text,
)
from experiments.studies.bench_certify import PAIRS, CertifyBench
from experiments.studies.guaranteed_study import BoundaryProbe, GuaranteedStudy, ResolutionRow
from experiments.studies.sweep import READING_FIELDS
from experiments.studies.sweep_store import reading_fields, spec_record
from reach.game import analyze
from reach.params import GameParams

PAPER = GameParams.paper()


def _study() -> GuaranteedStudy:
    row = ResolutionRow(label="0.1x16 field", spacing=0.1, headings=16, n_states=123,
                        search_seconds=1.5, boundary_seconds=0.5, total_seconds=2.0,
                        area=3.25, tip_x=-1.5, n_points=0, n_agree=0,
                        distance_median=math.nan, distance_p90=math.nan,
                        distance_max=math.nan)
    probe = BoundaryProbe(base=(1.0, 2.0), normal=(0.0, 1.0), kind="tip", offsets=(-0.1, 0.1),
                          ocp_margin=(0.2, math.nan), ocp_offset=None,
                          lattice_in={"0.1x16 field": (True, False)},
                          distance={"0.1x16 field": 0.01})
    return GuaranteedStudy(params=PAPER, r=8.333, rows=(row,), probes=(probe,), ocp_solves=4,
                           ocp_seconds=3.0, seed=0)


def test_guaranteed_study_through_the_dispatch():
    st = _study()
    data = to_json(st)
    assert data == study_to_json(st)
    json.dumps(data, allow_nan=False)  # NaN (no OCP boundary point) is null
    assert data["rows"][0]["agreement"] is None and data["probes"][0]["ocp_margin"][1] is None
    text = to_text(st)
    assert text == format_study(st) and "0.1x16 field" in text and "4 OCP solves" in text


def test_certify_bench_through_the_dispatch():
    b = CertifyBench(ours={"G at r": [1.0, 3.0, 2.0]}, baseline={"G at r": [4.0]},
                     baseline_dir="/base", load_before=(1.0, 1.0, 1.0),
                     load_after=(2.0, 2.0, 2.0))
    data = to_json(b)
    assert data == certify_bench_to_json(b)
    assert data["median"] == {"G at r": 2.0} and data["baseline_median"] == {"G at r": 4.0}
    text = to_text(b)
    assert text == format_certify_bench(b) and "2.00x" in text  # 4 / 2, the ratio


def test_presenting_a_path_loads_no_casadi():
    """The validation's presenters (and CasADi) are loaded only for a validation report."""
    code = ("import sys; from experiments.present import to_json; from reach.dubins import "
            "path_to_point; to_json(path_to_point((0, 0, 0), (3, 4), 1.0)); "
            "print('casadi' in sys.modules, 'experiments.present.validation' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["False", "False"]


@pytest.mark.parametrize("params", [PAPER, PAPER.replace(nu=0.6, omega_A=1.0, omega_D=0.8),
                                    PAPER.replace(rho_A=2.5)])
def test_sweep_storage_agrees_with_the_record_it_replaced(params):
    """Every stored field equals the printed record's, so points kept before still match."""
    for name, r in analyze(params, "both").readings.items():
        stored, printed = reading_fields(r), reading_to_json(r)
        for f in (*READING_FIELDS, "note"):
            assert stored[f] == printed[f], (name, f)


def test_spec_record_is_the_printed_spec():
    from experiments.present import sweep_spec_to_json
    from experiments.studies.sweep_grid import SweepSpec

    spec = SweepSpec((("nu", (0.5, 0.6)),), (("r_T", 10.0),), ("head-on",), checks=True)
    assert spec_record(spec) == sweep_spec_to_json(spec)
    assert spec_record(spec)["as_worded_search"] is not None


def test_a_kept_optimization_under_the_keep_gain_is_marked():
    """The house rule (an optimization stays only for >= 1.3x in the same run) is checked by
    the bench's output, not by whoever reads it: a planted pair at 1.1x is marked, one at
    2x is not."""
    lattice, words = PAIRS
    b = CertifyBench(ours={lattice[0] + " (eps 0)": [2.2], lattice[1] + " (eps 0)": [2.0],
                           words[0]: [4.0], words[1]: [2.0]},
                     baseline=None, baseline_dir=None, load_before=(0.0,) * 3,
                     load_after=(0.0,) * 3)
    assert b.gains() == pytest.approx({"lattice (eps 0)": 1.1, "words": 2.0})
    lines = format_certify_bench(b).splitlines()
    marked = [ln for ln in lines if "UNDER 1.3x" in ln]
    assert len(marked) == 1 and marked[0].lstrip().startswith("lattice (eps 0)")
    assert certify_bench_to_json(b)["under_keep_gain"] == ["lattice (eps 0)"]
