"""The command line fuzzed (issue 31): seeded, bounded cases from a grammar of the
subcommands, their options and hostile values (NaN, infinities, huge and tiny numbers,
numbers in other scripts, empty and blank text, long text, special files, unknown names,
hostile parameter files).

- In-process, a few hundred cases through :func:`experiments.cli.main` with every heavy
  entry point replaced by a sentinel: each must be refused (exit 2 or 3, one line on
  stderr) or reach its work (the sentinel), never raise anything else.
- A few dozen of the refused ones (and ``--help``) as real subprocesses run by one driver
  process that reports its children's peak memory: each exits with a documented status
  (0, 2, 3), prints no traceback, refuses in one line, ends within 30 s (a hang guard:
  a refusal comes before any heavy import), and none passes 1 GiB.
"""

from __future__ import annotations

import json
import os
import random
import subprocess
import sys

import pytest
from testkit.cli import ROOT

from experiments.cli import main

SEED = 20240531
N_IN_PROCESS = 300
N_SUBPROCESS = 24

NUMBERS = ["0", "-1", "1", "0.5", "1e308", "-1e308", "1e-320", "nan", "-nan", "inf", "-inf",
           "1e999", "", " ", "0x10", "1_000", "\u0663", "\u00bd", "7" * 400, "--", "-0",
           "3.0000000000000004", "2", "30", "100000000000000000000", "abc"]
INTS = ["0", "-1", "1", "2", "40", "100000000", "1e3", "", "nan", "all", "999999999999999"]
PATHS = ["", " ", "/dev/zero", "/proc/x", "DIR", "FILE", "FIFO", "a" * 300 + ".png",
         "x.png", "x.txt", "x.parquet", "nested/missing/x.csv", "out", "../out"]
NAMES = ["nu", "omega_d", "omega_D", "r_T", "rho_T", "capture_radius", "NU", "", "x" * 80,
         "r_T ", "nu\n", "__class__"]
PARAMS_FILES = [b"nu = 0.7\n", b"a." * 5000 + b"b = 1\n", b"nu = " + b"[" * 300 + b"]" * 300,
                b"\xff\xfe", b"[g]\nnu = 1\n", b'"<img src=x onerror=alert(1)>" = 1\n',
                b"nu = 1e999\n", b"nu = nan\n", b"nu = 'x'\n", b"", b"k = 1\n" * 400]


def _param_flags(rng) -> list[str]:
    flags = ["--r-T", "--rho-T", "--rho-A", "--nu", "--omega-A", "--omega-D",
             "--capture-radius"]
    out = []
    for _ in range(rng.randint(0, 2)):
        out += [rng.choice(flags), rng.choice(NUMBERS)]
    if rng.random() < 0.2:
        out += ["--params", rng.choice(["PARAMS", "FIFO", "/dev/zero", "DIR", ""])]
    return out


def case(rng: random.Random) -> list[str]:
    """One hostile command line."""
    cmd = rng.choice(["analyze", "check", "path", "simulate", "montecarlo", "validate",
                      "sweep", "guaranteed", "capture-study", "figures", "bench",
                      "guaranteed-study", "explore", "nonsense"])
    args = [cmd]
    if cmd == "path":
        args += [rng.choice(NUMBERS) for _ in range(rng.choice([4, 5, 6, 7]))]
        args += ["--radius", rng.choice(NUMBERS)] if rng.random() < 0.8 else []
        return args
    if cmd in ("analyze", "check", "simulate", "montecarlo", "sweep", "guaranteed",
               "capture-study"):
        args += _param_flags(rng)
    pick = {
        "analyze": [["--reading", rng.choice(["all", "both", "head_on", "x", ""])]],
        "simulate": [["--n", rng.choice(INTS)], ["--arrivals", rng.choice(NUMBERS)],
                     ["--plot", rng.choice(PATHS)], ["--table", rng.choice(PATHS)],
                     ["--table-step", rng.choice(NUMBERS)], ["--seed", rng.choice(INTS)]],
        "montecarlo": [["--trials", rng.choice(INTS)], ["--arrivals", rng.choice(INTS)],
                       ["--mode", rng.choice(["chain", "trajectory", "x"])],
                       ["--workers", rng.choice(INTS)], ["--table", rng.choice(PATHS)],
                       ["--plot", rng.choice(PATHS)]],
        "validate": [["--n", rng.choice(INTS)], ["--independent", rng.choice(INTS)],
                     ["--out", rng.choice(PATHS)], ["--workers", rng.choice(INTS)],
                     ["--seed", rng.choice(INTS)], ["--disk", rng.choice(INTS)]],
        "sweep": [[f"{rng.choice(NAMES)}={rng.choice(NUMBERS)}:{rng.choice(NUMBERS)}:"
                   f"{rng.choice(INTS)}"], [f"{rng.choice(NAMES)}={rng.choice(NUMBERS)}"],
                  ["--out", rng.choice(PATHS)], ["--workers", rng.choice(INTS)],
                  ["--scheduler", rng.choice(["", "tcp://127.0.0.1:1", "x"])]],
        "guaranteed": [["--r", rng.choice(NUMBERS)], ["--plot", rng.choice(PATHS)]],
        "capture-study": [["--eps", rng.choice(["0:0.2:3", "0:1:100000000", "a:b:c", "",
                                                "0.1", "0:0.1:1", "-1,2"])],
                          ["--r", rng.choice(NUMBERS)], ["--out", rng.choice(PATHS)]],
        "figures": [["--only", rng.choice(["1", "99", "", "a", "1,,2"])],
                    ["--out", rng.choice(PATHS)]],
        "guaranteed-study": [["--out", rng.choice(PATHS)]],
        "explore": [["--port", rng.choice(INTS)], ["--allow-origin", "*"]],
    }.get(cmd, [["--nonsense"]])
    for extra in rng.sample(pick, k=min(len(pick), rng.randint(1, 3))):
        args += extra
    if cmd == "sweep" and not any("=" in a for a in args[1:]):
        args.insert(1, "nu=0.5")
    return args


class Reached(Exception):
    """The command passed its checks and would start its work."""


HEAVY = [
    ("reach.dubins", "path_to_point"), ("reach.dubins", "path_to_pose"),
    ("reach.game", "analyze"), ("reach.game", "check_assumptions"),
    ("reach.game", "simulate"),
    ("experiments.simulation.montecarlo", "run_montecarlo"),
    ("experiments.studies.validate", "run_validation"),
    ("experiments.studies.guaranteed", "run_guaranteed"),
    ("experiments.studies.guaranteed_study", "run_study"),
    ("experiments.studies.bench", "run_benchmarks"),
    ("experiments.studies.sweep", "run_sweep"),
    ("experiments.studies.figures", "make_figures"),
    ("experiments.studies.capture_study", "run_capture_study"),
]


def materialize(argv: list[str], tmp) -> list[str]:
    """The placeholders DIR, FILE, FIFO and PARAMS made real under ``tmp``."""
    out = []
    for a in argv:
        if a in ("DIR", "FILE", "FIFO", "PARAMS"):
            a = str(tmp / a)
        out.append(a)
    return out


@pytest.fixture
def playground(tmp_path, monkeypatch):
    (tmp_path / "DIR").mkdir()
    (tmp_path / "FILE").write_text("")
    os.mkfifo(tmp_path / "FIFO")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("DUBINS_DEFENSE_STATE", str(tmp_path / "state"))
    return tmp_path


@pytest.fixture
def front_door(playground, monkeypatch, capsys):
    """``run(argv)``: main in-process with the heavy entry points replaced by a sentinel;
    ``"reached"``, or the exit status and stderr of a refusal."""
    import importlib

    def reached(*a, **kw):
        raise Reached

    for module, name in HEAVY:
        monkeypatch.setattr(importlib.import_module(module), name, reached)
    pytest.importorskip("panel")
    monkeypatch.setattr(importlib.import_module("explorer.server"), "serve", reached)

    def run(argv):
        try:
            rc = main(argv)
        except Reached:
            capsys.readouterr()
            return "reached", ""
        except BaseException as exc:  # noqa: BLE001 - the finding is the exception itself
            pytest.fail(f"{argv!r}: {type(exc).__name__}: {exc}")
        return rc, capsys.readouterr().err

    return run


def test_hundreds_of_hostile_command_lines_in_process(playground, front_door):
    rng = random.Random(SEED)
    outcomes = {"refused": 0, "reached": 0}
    for i in range(N_IN_PROCESS):
        (playground / "PARAMS").write_bytes(PARAMS_FILES[i % len(PARAMS_FILES)])
        argv = materialize(case(rng), playground)
        rc, err = front_door(argv)
        if rc == "reached":
            outcomes["reached"] += 1
            continue
        assert rc in (2, 3), (argv, rc, err)
        assert len(err.strip().splitlines()) == 1 and "Traceback" not in err, (argv, err)
        outcomes["refused"] += 1
    assert outcomes["refused"] > 150 and outcomes["reached"] > 10, outcomes


DRIVER = r"""
import json, os, resource, subprocess, sys
cases, cwd = json.loads(sys.argv[1]), sys.argv[2]
report = []
for argv in cases:
    try:
        p = subprocess.run([sys.executable, "-m", "experiments.cli", *argv], cwd=cwd,
                           capture_output=True, text=True, timeout=30)
        report.append([argv, p.returncode, p.stderr[-3000:]])
    except subprocess.TimeoutExpired:
        report.append([argv, "hang", ""])
peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
print(json.dumps({"report": report, "peak_bytes": peak}))
"""


@pytest.mark.slow
def test_a_few_dozen_hostile_commands_for_real(playground, front_door):
    rng = random.Random(SEED + 1)
    (playground / "PARAMS").write_bytes(PARAMS_FILES[1])
    cases = []
    while len(cases) < N_SUBPROCESS - 2:  # refused ones: no real command runs for minutes
        argv = materialize(case(rng), playground)
        if front_door(argv)[0] != "reached":
            cases.append(argv)
    cases += [["--help"], ["sweep", "nu=0.5:0.9:100000000"]]
    proc = subprocess.run([sys.executable, "-c", DRIVER, json.dumps(cases), str(playground)],
                          capture_output=True, text=True, timeout=900, cwd=ROOT,
                          env={**os.environ, "PYTHONPATH": str(ROOT),
                               "DUBINS_DEFENSE_STATE": str(playground / "state")})
    assert proc.returncode == 0, proc.stderr[-3000:]
    result = json.loads(proc.stdout)
    for argv, rc, err in result["report"]:
        assert rc != "hang", f"{argv!r} ran past the 30 s hang guard"
        assert rc in (0, 2, 3), (argv, rc, err)
        assert "Traceback" not in err, (argv, err)
        if rc in (2, 3):
            lines = [x for x in err.strip().splitlines() if "compiling kernels" not in x]
            assert len(lines) == 1, (argv, err)
    assert result["peak_bytes"] < 2**30, result["peak_bytes"]
