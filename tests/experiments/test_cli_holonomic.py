"""The command line with holonomic agents (issue 34): ``simulate`` and ``montecarlo`` play
every pairing; an unknown model name is one line on stderr and exit 2, writing nothing."""

from __future__ import annotations

import json
import math
import re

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


def test_analyze_prints_the_apollonius_disks_numbers(capsys):
    """Both agents holonomic: every printed number against the closed form of the
    Apollonius disk at the head-on engagement (the paper's alpha, beta, gamma)."""
    code, out, _ = _run(capsys, ["analyze", "--intruder", "holonomic", "--defender",
                                 "holonomic"])
    assert code == 0
    nu, rho, r_T, r_max = 0.8, 3.0, 10.0, 27.0
    r_D = r_T - rho / (1 + nu)
    alpha = 1 / (1 - nu**2)
    centre = alpha * (r_D + rho) - nu**2 * alpha * r_D
    radius = nu * alpha * rho
    t_A = (r_max - r_D) / nu
    far = centre + radius
    p2 = math.acos((far**2 + r_D**2 - t_A**2) / (2 * far * r_D)) / math.pi
    rows = {line[:23].strip(): line[23:].split() for line in out.splitlines()[2:17]}
    want = {"r_D*": r_D, "t_A*": t_A, "capture circle radius": far, "capture time": far - r_D,
            "p1*": 1.0, "p2*": p2, "percentage(inf) %": 100 / (2 - p2)}
    for label, v in want.items():
        got = [float(x) for x in rows[label]]
        assert got == pytest.approx([v, v], abs=5e-5), label  # printed to 4 decimals
    text = " ".join(out.split())
    num = r"(-?\d+\.\d+)"
    m = re.search(rf"Apollonius disk, centre \({num}, {num}\), radius {num} \(local frame\); "
                  rf"its far point on the axis is at {num}", text)
    assert m is not None, text
    got = [float(g) for g in m.groups()]
    assert got == pytest.approx([centre, 0.0, radius, far], abs=1e-6)  # printed to 6
    # the JSON carries the same note for each reading
    code, out, _ = _run(capsys, ["analyze", "--intruder", "holonomic", "--defender",
                                 "holonomic", "--json"])
    data = json.loads(out)
    for res in data["readings"].values():
        assert "Apollonius disk" in res["note"]
