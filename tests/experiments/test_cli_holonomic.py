"""The command line with holonomic agents (issue 34): ``simulate`` and ``montecarlo`` play
every pairing; an unknown model name is one line on stderr and exit 2, writing nothing."""

from __future__ import annotations

import json

import pytest

from experiments.cli import main

MODELS = [[], ["--intruder", "holonomic"], ["--defender", "holonomic"],
          ["--intruder", "holonomic", "--defender", "holonomic"]]


def _run(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("models", MODELS, ids=lambda m: "-".join(m[1::2]) or "dubins")
def test_simulate_and_montecarlo_play_every_pairing(capsys, models):
    code, out, _ = _run(capsys, ["simulate", "--n", "6", "--json", *models])
    assert code == 0
    sim = json.loads(out)
    assert sim["params"]["omega_A"] == ("inf" if "--intruder" in models else 1.5)
    assert sim["params"]["omega_D"] == ("inf" if "--defender" in models else 0.5)
    assert sim["games"][0]["outcome"] == "capture"  # p1* = 1 in every pairing
    code, out, _ = _run(capsys, ["montecarlo", "--trials", "4", "--arrivals", "8",
                                 "--workers", "1", "--json", "--quiet", *models])
    assert code == 0
    mc = json.loads(out)
    assert mc["params"] == sim["params"]


@pytest.mark.parametrize("cmd", ["analyze", "simulate", "montecarlo", "holonomic-study"])
@pytest.mark.parametrize("flag", ["--intruder", "--defender"])
def test_an_unknown_model_name_is_one_line_and_exit_2(capsys, tmp_path, cmd, flag):
    out_flag = [] if cmd == "analyze" else ["--out", str(tmp_path / "o")]
    code, out, err = _run(capsys, [cmd, flag, "unicycle", "--json", *out_flag])
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "unicycle" in err and flag in err
    assert list(tmp_path.iterdir()) == []
