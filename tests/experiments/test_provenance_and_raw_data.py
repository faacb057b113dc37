"""Provenance and raw data (issue 30): every JSON output says where it came from (version,
command line, parameters and their file, seed, UTC time); ``simulate --table`` writes the
trajectories and ``montecarlo --table`` every game's outcome, checked against the command's
own JSON.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import re

import numpy as np
import pytest

from experiments.cli import main
from experiments.io.provenance import toolkit_version


def run_json(capsys, *argv) -> dict:
    assert main([*argv, "--json"]) in (0, 1)
    return json.loads(capsys.readouterr().out)


@pytest.mark.parametrize("argv, seed", [
    (["path", "0", "0", "0", "3", "1", "--radius", "1"], None),
    (["analyze", "--reading", "head-on"], None),
    (["simulate", "--seed", "4", "--n", "2"], 4),
    (["montecarlo", "--mode", "chain", "--trials", "3", "--arrivals", "4", "--seed", "2"], 2),
], ids=lambda v: v[0] if isinstance(v, list) else None)
def test_every_json_output_carries_its_provenance(tmp_path, capsys, argv, seed):
    params = tmp_path / "p.toml"
    params.write_text("nu = 0.75\n")
    with_file = argv if argv[0] == "path" else [*argv, "--params", str(params)]
    data = run_json(capsys, *with_file)
    prov = data["provenance"]
    assert list(data)[0] == "provenance"
    assert prov["version"] == toolkit_version() and prov["toolkit"] == "dubins-defense"
    assert prov["argv"] == [*with_file, "--json"]
    assert prov["command_line"].startswith(f"dubins-defense {argv[0]} ")
    assert prov["seed"] == seed
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", prov["time_utc"])
    if argv[0] != "path":
        assert prov["params"]["nu"] == 0.75
        assert prov["params_file"] == {
            "path": str(params), "sha256": hashlib.sha256(params.read_bytes()).hexdigest()}


def test_simulate_table_writes_the_trajectories(tmp_path, capsys):
    out = tmp_path / "traj.csv"
    data = run_json(capsys, "simulate", "--table", str(out), "--table-step", "0.25")
    with open(out, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["game", "agent", "piece", "t", "x", "y", "heading"]
    for g in data["games"]:
        mine = [r for r in rows if int(r["game"]) == g["index"]]
        intruder = [r for r in mine if r["agent"] == "intruder"]
        last = intruder[-1]
        # the intruder's last sample is where the game ended, at its end time
        assert float(last["t"]) == pytest.approx(g["t_end"], abs=1e-9)
        assert [float(last["x"]), float(last["y"])] == pytest.approx(g["x_end"], abs=1e-6)
        times = [float(r["t"]) for r in intruder]
        assert times == sorted(times) and times[0] == pytest.approx(g["t_appear"], abs=1e-9)
    assert {r["agent"] for r in rows} == {"defender", "intruder"}


def test_montecarlo_table_writes_every_games_outcome(tmp_path, capsys):
    out = tmp_path / "mc.csv"
    data = run_json(capsys, "montecarlo", "--mode", "chain", "--trials", "7", "--arrivals",
                    "30", "--table", str(out))
    with open(out, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 7 * 30 and list(rows[0]) == ["trial", "game", "capture", "percentage"]
    pct = np.array([float(r["percentage"]) for r in rows]).reshape(7, 30)
    caps = np.array([int(r["capture"]) for r in rows]).reshape(7, 30)
    assert np.allclose(pct.mean(axis=0), data["empirical_mean"], rtol=0, atol=1e-9)
    assert np.allclose(pct, 100 * np.cumsum(caps, axis=1) / np.arange(1, 31), atol=1e-9)
    assert math.isfinite(data["percentage_inf"])  # once, not one per n


@pytest.mark.parametrize("cmd", ["simulate", "montecarlo"])
def test_out_means_a_folder_everywhere_so_the_tables_are_table(tmp_path, capsys, cmd):
    """``--out`` names a folder in every command; these two write one table file, by
    ``--table FILE``, and an ``--out`` is refused before any work (one line, exit 2)."""
    from experiments.cli import main

    assert main([cmd, "--out", str(tmp_path / "x.csv")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--out" in err[0]
    assert not (tmp_path / "x.csv").exists()
