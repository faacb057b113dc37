"""The holonomic study (issue 34): the Dubins results converge to the holonomic ones at the
rate the turning radius predicts, and the four pairings.

Oracles: the derivation of the study's module docstring (every error first order in
R = v / omega: a log-log slope of -1; the capture circle's gap pi nu / ((1 - nu) omega) at
leading order), the Apollonius disk's closed form for the limit, and a second computation
of each pairing by :func:`reach.analyze` (C at its default spacing).

The slope's tolerance: the error is c1 R + c2 R^2 + ..., so the ratio of the errors at
omega = 10 and 1000 is 100 (1 + O(R(10) / d)), d the distance to the capture point (> 8);
with R(10) = 0.1 the correction is of order 1 %, which moves a slope fitted over two
decades (ln 100 = 4.6) by a few 1e-3. 0.02 admits that with room and still fails any other
rate (a slope of -0.5 or -2, an error that does not decrease) by far.
"""

from __future__ import annotations

import json
import math

import pytest

from experiments.cli import main
from experiments.studies.holonomic_study import (
    PAIRINGS,
    fitted_slope,
    pairing_params,
    predicted_capture_radius_gap,
    run_holonomic_study,
)
from reach import GameParams, analyze

PAPER = GameParams.paper()
SLOPE_TOL = 0.02  # module docstring
RATED = ("p2", "percentage_inf", "capture_circle_radius")


@pytest.fixture(scope="module")
def study():
    return run_holonomic_study()


@pytest.mark.parametrize("reading", ["pointwise", "head-on"])
@pytest.mark.parametrize("field", RATED)
def test_errors_decrease_at_the_predicted_first_order_rate(study, reading, field):
    key = f"{reading}.{field}"
    errs = [abs(r[f"error.{key}"]) for r in study.convergence]
    assert errs[0] > errs[1] > errs[2] > 0.0
    assert study.slopes[key] == pytest.approx(study.predicted_slope, abs=SLOPE_TOL)
    assert study.slopes[key] == pytest.approx(fitted_slope(study.omegas, errs), abs=1e-12)


def test_the_capture_circle_gap_has_the_predicted_coefficient(study):
    # the Dubins capture point lies inside the holonomic one by pi R_A / (1 - nu) + O(R^2)
    for r in study.convergence:
        gap = -r["error.head-on.capture_circle_radius"]
        want = predicted_capture_radius_gap(PAPER, r["omega"])
        assert gap == pytest.approx(want, rel=0.02 if r["omega"] < 100 else 2e-3)
    assert study.capture_radius_coefficient == pytest.approx(math.pi * 0.8 / 0.2, rel=1e-15)


def test_r_D_and_p1_are_exact_at_every_omega(study):
    for r in study.convergence:
        for key in ("pointwise.r_D", "head-on.r_D", "head-on.p1", "pointwise.p1"):
            assert r[f"error.{key}"] == 0.0, (r["omega"], key)
            assert study.slopes[key] is None


def test_the_limit_is_the_apollonius_closed_form(study):
    nu, rho = PAPER.nu, PAPER.rho_A
    r_D = PAPER.r_T - rho / (1 + nu)
    d0 = r_D + rho / (1 - nu)  # the disk's far point
    t_A = (PAPER.r_max - r_D) / nu
    p2 = math.acos((d0**2 + r_D**2 - t_A**2) / (2 * d0 * r_D)) / math.pi
    for reading in ("pointwise", "head-on"):
        lim = {k.split(".", 1)[1]: v for k, v in study.limit.items() if k.startswith(reading)}
        assert lim["r_D"] == pytest.approx(r_D, abs=1e-12)
        assert lim["capture_circle_radius"] == pytest.approx(d0, abs=1e-9)
        assert lim["p1"] == 1.0 and lim["p2"] == pytest.approx(p2, abs=1e-9)
        # the two-state chain's limit 100 p1 / (1 + p1 - p2)
        assert lim["percentage_inf"] == pytest.approx(100 / (2 - p2), abs=1e-7)


@pytest.mark.parametrize("index, pairing", list(enumerate(PAIRINGS)))
def test_each_pairing_against_a_second_analysis(study, index, pairing):
    row = study.pairings[index]
    assert row["pairing"] == pairing
    a = analyze(pairing_params(PAPER, pairing))
    for reading, res in a.readings.items():
        for field in ("r_D", "p1", "p2", "percentage_inf"):
            assert row[f"{reading}.{field}"] == pytest.approx(getattr(res, field), abs=1e-9)
    if pairing == "holonomic-holonomic":
        assert {k: row[k] for k in study.limit} == pytest.approx(study.limit, abs=1e-12)


def test_bad_inputs_raise_naming_the_parameter():
    with pytest.raises(ValueError, match="omegas"):
        run_holonomic_study([100.0, 10.0])
    with pytest.raises(ValueError, match="omegas"):
        run_holonomic_study([10.0, math.inf])
    with pytest.raises(ValueError, match="pairing"):
        pairing_params(PAPER, "dubins-unicycle")


def _run(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


def test_the_command_prints_writes_and_draws(capsys, tmp_path):
    out_dir, png = tmp_path / "out", tmp_path / "fig.png"
    code, out, err = _run(capsys, ["holonomic-study", "--omegas", "10,100", "--json",
                                   "--quiet", "--out", str(out_dir), "--plot", str(png)])
    assert code == 0 and err == ""
    data = json.loads(out)
    assert json.loads((out_dir / "holonomic_study.json").read_text()) == data
    assert data["omegas"] == [10.0, 100.0] and png.stat().st_size > 0
    assert [r["pairing"] for r in data["pairings"]] == list(PAIRINGS)
    assert data["pairings"][3]["omega_A"] == "inf" and data["params"]["omega_A"] == 1.5
    code, out, _ = _run(capsys, ["holonomic-study", "--omegas", "10,100", "--quiet"])
    assert code == 0 and "convergence to the holonomic game" in out
    assert "holonomic-holonomic" in out and "slope" in out


@pytest.mark.parametrize("argv, code, word", [
    (["--omegas", "0,10"], 2, "--omegas"), (["--omegas", "100,10"], 2, "--omegas"),
    (["--omegas", "ten"], 2, "--omegas"), (["--omegas", "10,inf"], 2, "--omegas"),
    (["--omegas", ",".join(str(10 + k) for k in range(13))], 3, "--omegas"),
    (["--intruder", "holonomic"], 2, "--intruder"), (["--omega-d", "inf"], 2, "--omega-d"),
])
def test_the_command_refuses_bad_values_in_one_line(capsys, tmp_path, argv, code, word):
    got, out, err = _run(capsys, ["holonomic-study", *argv, "--out", str(tmp_path / "o")])
    assert got == code and out == ""
    assert len(err.strip().splitlines()) == 1 and word in err
    assert not (tmp_path / "o").exists()
