"""Tests for `dubins-defense analyze` (experiments.cli.main): JSON, the table, bad input."""

from __future__ import annotations

import contextlib
import io
import json
import math

import pytest

from experiments.cli import build_parser, main, params_from_args
from reach.game.readings import GUARANTEED, HEAD_ON, PAPER_READINGS, READING_GROUPS, READINGS
from reach.params import GameParams

READING_KEYS = {
    "r_D_star", "t_A_star", "p1", "p2", "percentage_inf", "capture_circle_radius", "theta_cap",
    "capture_time", "capture_point_local", "guarding_arc_centre",
}


@pytest.fixture(scope="module")
def default_json():
    """`analyze --json` on the built-in paper parameters, run once."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(["analyze", "--json"])
    return rc, out.getvalue(), err.getvalue()


def test_analyze_json_is_valid_with_the_issue_keys(default_json):
    rc, out, err = default_json
    assert rc == 0 and err == ""
    data = json.loads(out)  # the whole of stdout is one JSON document
    assert set(data) >= {"params", "readings"}
    assert data["params"] == GameParams.paper().as_dict()
    assert set(data["readings"]) == {"pointwise", "head-on"}
    for name, rec in data["readings"].items():
        assert READING_KEYS <= set(rec), (name, READING_KEYS - set(rec))
        for k in READING_KEYS:
            v = rec[k]
            if v is None:
                assert rec.get("note"), f"{name}.{k} is null without a note"
            elif isinstance(v, float):
                assert math.isfinite(v)


def test_analyze_json_head_on_reading_is_the_straight_meeting_point(default_json):
    p = GameParams.paper()
    rec = json.loads(default_json[1])["readings"]["head-on"]
    assert rec["r_D_star"] == pytest.approx(p.r_T - p.rho_A / (1 + p.nu), abs=1e-12)
    assert rec["t_A_star"] == pytest.approx(
        (p.r_T + p.rho_T - p.rho_A - rec["r_D_star"]) / p.nu, abs=1e-12)
    assert 0.0 <= rec["p1"] <= 1.0 and 0.0 <= rec["p2"] <= 1.0


def test_analyze_table_one_reading(capsys):
    rc = main(["analyze", "--reading", "head-on", "--omega-A", "0.6"])
    out, err = capsys.readouterr()
    assert rc == 0 and err == ""
    header = next(line for line in out.splitlines() if line.startswith("quantity"))
    assert "head-on" in header and "pointwise" not in header
    assert "r_D*" in out


def _error(capsys, argv):
    rc = main(argv)
    out, err = capsys.readouterr()
    assert rc == 2
    assert out == ""  # no partial output
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


def test_nu_not_below_one_exits_2_naming_nu(capsys):
    line = _error(capsys, ["analyze", "--nu", "1.5"])
    assert "nu" in line


@pytest.mark.parametrize("argv,name", [
    (["analyze", "--rho-A", "25"], "rho_A"),
    (["analyze", "--omega-D", "-1"], "omega_D"),
    (["analyze", "--r-T", "nan"], "--r-T"),
    (["analyze", "--reading", "sideways"], "reading"),
])
def test_bad_parameters_exit_2_naming_them(capsys, argv, name):
    assert name in _error(capsys, argv)


def test_params_file_unknown_key_exits_2_naming_it(capsys, tmp_path):
    f = tmp_path / "p.toml"
    f.write_text("nu = 0.7\nomega_Q = 2.0\n")
    line = _error(capsys, ["analyze", "--params", str(f)])
    assert "omega_Q" in line


def test_params_file_malformed_toml_exits_2(capsys, tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("nu = = 0.7\n[unclosed\n")
    line = _error(capsys, ["analyze", "--params", str(f)])
    assert str(f) in line or "TOML" in line


def test_params_file_missing_exits_2(capsys, tmp_path):
    f = tmp_path / "does_not_exist.toml"
    line = _error(capsys, ["analyze", "--params", str(f)])
    assert "does_not_exist.toml" in line


def test_params_file_non_number_and_invalid_value_exit_2(capsys, tmp_path):
    f = tmp_path / "s.toml"
    f.write_text('nu = "fast"\n')
    assert "nu" in _error(capsys, ["analyze", "--params", str(f)])
    f.write_text("rho_A = 30.0\n")
    assert "rho_A" in _error(capsys, ["analyze", "--params", str(f)])


def test_params_file_then_flags_win(tmp_path):
    f = tmp_path / "p.toml"
    f.write_text("nu = 0.7\nomega_A = 2.0\n")
    args = build_parser().parse_args(["analyze", "--params", str(f), "--nu", "0.6"])
    p = params_from_args(args)
    assert p == GameParams.paper().replace(nu=0.6, omega_A=2.0)


# ------------------------------------------------------------------------------ readings


def test_reading_head_on_spelled_with_underscore_is_head_on(capsys):
    assert main(["analyze", "--reading", "head_on", "--json"]) == 0
    underscore = json.loads(capsys.readouterr().out)
    assert main(["analyze", "--reading", HEAD_ON, "--json"]) == 0
    dash = json.loads(capsys.readouterr().out)
    # the provenance records each command line as given; the results are the same
    assert underscore.pop("provenance")["argv"] != dash.pop("provenance")["argv"]
    assert underscore == dash
    assert set(underscore["readings"]) == {HEAD_ON}


@pytest.mark.parametrize("argv, valid", [
    (["analyze"], (*READINGS, *READING_GROUPS)),
    (["simulate"], PAPER_READINGS),
    (["montecarlo"], PAPER_READINGS),
    (["sweep", "nu=0.5"], (*PAPER_READINGS, "both")),
])
def test_wrong_reading_lists_the_valid_ones(capsys, argv, valid):
    line = _error(capsys, [*argv, "--reading", "sideways"])
    assert "--reading" in line and "sideways" in line
    assert line.split("must be one of ", 1)[1].split(";")[0] == ", ".join(valid)


def test_readings_outside_a_subcommand_are_refused(capsys):
    assert GUARANTEED in _error(capsys, ["simulate", "--reading", GUARANTEED])
    assert "all" in _error(capsys, ["sweep", "nu=0.5", "--reading", "all"])


def test_study_subcommands_parse():
    args = build_parser().parse_args(["guaranteed-study", "--quick", "--out", "s", "--json"])
    assert args.quick and args.out == "s" and args.json is True
    assert build_parser().parse_args(["figures", "--only", "3,5"]).only == {3, 5}
    assert build_parser().parse_args(["bench", "--quick"]).quick


def test_figures_only_must_be_numbers(capsys):
    assert "--only" in _error(capsys, ["figures", "--only", "three"])
