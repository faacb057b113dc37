"""Tests for the arrival-density study: the function, the ``density-study`` subcommand and
its figure."""

from __future__ import annotations

import contextlib
import io
import json

import pytest

from experiments.cli import main
from experiments.studies.density_study import run_density_study
from paper_figures.density_plot import density_figure


def _run(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(list(argv))
    return rc, out.getvalue(), err.getvalue()


def test_kappa_zero_is_the_two_state_chain_and_the_mean_does_not_matter():
    s = run_density_study([0.0, 2.0, 6.0], n_grid=1024)
    assert s.rows[0]["percentage_inf"] == pytest.approx(s.uniform_percentage_inf, abs=1e-12)
    assert s.uniform_percentage_inf == pytest.approx(66.6233, abs=1e-4)
    # p1* = 1 at the paper: the start's heading is irrelevant, so by the game's rotational
    # symmetry the limit cannot depend on MEAN
    turned = run_density_study([2.0, 6.0], mean=2.5, n_grid=1024)
    for a, b in zip(s.rows[1:], turned.rows, strict=True):
        assert b["percentage_inf"] == pytest.approx(a["percentage_inf"], abs=1e-9)
    assert all(r["converged"] for r in s.rows)


def test_bad_kappa_before_any_work():
    with pytest.raises(ValueError, match="KAPPA must be >= 0"):
        run_density_study([1.0, -0.5])
    rc, out, err = _run("density-study", "--kappa", "0,-1")
    assert rc == 2 and out == "" and "KAPPA must be finite and >= 0" in err
    rc, out, err = _run("density-study", "--kappa", "0:1")
    assert rc == 2 and out == "" and "--kappa: expected lo:hi:n" in err


def test_subcommand_json_out_and_figure(tmp_path):
    png = tmp_path / "d.png"
    rc, out, _ = _run("density-study", "--kappa", "0:4:3", "--grid", "512", "--quiet",
                      "--json", "--out", str(tmp_path / "o"), "--plot", str(png))
    assert rc == 0
    data = json.loads(out)
    assert [r["kappa"] for r in data["rows"]] == [0.0, 2.0, 4.0]
    assert data["n_grid"] == 512 and data["reading"] == "head-on"
    saved = json.loads((tmp_path / "o" / "density_study.json").read_text())
    assert saved["rows"] == data["rows"]
    assert png.stat().st_size > 0
    fig = density_figure(data)
    assert len(fig.axes) == 2
    rc, text, _ = _run("density-study", "--kappa", "0,2", "--grid", "512", "--quiet")
    assert rc == 0 and "percentage(inf) %" in text and "84.94" in text
