"""Faults (issue 31, items 14 to 17): a full disk is one line and exit 3 with nothing
half-written; workers end with their driver; a failed Dask task is one line naming its
point; Ctrl-C right after the output still ends with one line and status 130.

The full disk is injected in-process (no root-free tmpfs here): ``os.replace``, the last
step of every atomic write, fails with ENOSPC, as a write would on a full disk.
"""

from __future__ import annotations

import errno
import os
import signal
import subprocess
import sys

import pytest
from testkit.cli import ROOT, sigint_default
from testkit.processes import group_members
from testkit.waiting import wait_until

from experiments.cli import main

ENOSPC_LINE = "[ENOSPC] No space left on device"


@pytest.fixture
def full_disk(monkeypatch, tmp_path):
    real = os.replace
    disk = str(tmp_path.resolve())

    def replace(src, dst, *a, **kw):
        # only the test's own folder is full: the kernel cache (numba writes its index by
        # os.replace on a first compilation) and lock files are elsewhere
        if ".lock" in str(dst) or not os.path.abspath(dst).startswith(disk):
            return real(src, dst, *a, **kw)
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "replace", replace)


@pytest.mark.parametrize("argv, written", [
    (["sweep", "nu=0.6", "--no-checks", "--workers", "1", "--reading", "head-on", "--out",
      "s"], "s"),
    (["validate", "--n", "1", "--independent", "0", "--disk", "0", "--workers", "1", "--out",
      "v"], "v"),
    (["figures", "--only", "1", "--quick", "--out", "f"], "f"),
    (["simulate", "--plot", "sim.png"], "sim.png"),
    (["montecarlo", "--mode", "chain", "--trials", "5", "--arrivals", "5", "--plot",
      "mc.png"], "mc.png"),
    (["simulate", "--table", "traj.csv"], "traj.csv"),
], ids=["sweep", "validate", "figures", "simulate --plot", "montecarlo --plot",
        "simulate --table"])
def test_a_full_disk_is_one_line_and_exit_3(tmp_path, monkeypatch, capsys, full_disk, argv,
                                           written):
    """Item 14: an OSError [Errno 28] traceback and exit 1 (which README reserves for a
    failed check) in every writer."""
    monkeypatch.chdir(tmp_path)
    assert main([*argv, "--quiet"] if argv[0] not in ("simulate",) else argv) == 3
    lines = [x for x in capsys.readouterr().err.splitlines() if "compiling kernels" not in x]
    assert len(lines) == 1, lines
    assert lines[0].startswith("dubins-defense: cannot write ") and ENOSPC_LINE in lines[0]
    assert written in lines[0]
    hidden = [p for p in tmp_path.rglob(".*") if p.name != "run.lock"]
    assert hidden == [], hidden  # no temporary file left behind


@pytest.mark.slow
def test_workers_end_with_their_driver(tmp_path):
    """Item 15: kill -9 of a sweep's driver left its two workers and the resource tracker
    running (alive 120 s later)."""
    proc = subprocess.Popen([sys.executable, "-m", "experiments.cli", "sweep",
                             "nu=0.5:0.95:30", "--no-checks", "--workers", "2", "--out", "s"],
                            cwd=tmp_path, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, preexec_fn=sigint_default,
                            env={**os.environ, "PYTHONPATH": str(ROOT)})
    pgid = proc.pid
    try:
        pts = tmp_path / "s" / "points"
        wait_until(lambda: pts.is_dir() and any(pts.glob("[!.]*.json")), "a finished point",
                   while_alive=lambda: proc.poll() is None)
        assert len(group_members(pgid)) >= 3  # the driver, two workers (and the resource tracker)
        os.kill(proc.pid, signal.SIGKILL)  # the driver only, as kill -9 PID does
        proc.wait()
        wait_until(lambda: not group_members(pgid), "the workers' end", timeout=60)
    finally:
        try:
            os.killpg(pgid, signal.SIGKILL)
        except ProcessLookupError:
            pass


@pytest.mark.slow
def test_a_failed_dask_task_is_one_line_naming_its_point(tmp_path, monkeypatch, capsys):
    """Item 16: a task failure on a Dask cluster gave a traceback."""
    distributed = pytest.importorskip("distributed")
    from experiments.studies import sweep as sweep_study

    real = sweep_study.evaluate_point

    def evaluate(values, readings, checks=True):
        if values["nu"] == 0.7:
            raise RuntimeError("the worker lost its GPU")  # a fault of the cluster
        return real(values, readings, checks)

    monkeypatch.setattr(sweep_study, "evaluate_point", evaluate)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cluster:
        rc = main(["sweep", "nu=0.6,0.7", "--no-checks", "--reading", "head-on", "--quiet",
                   "--scheduler", cluster.scheduler_address, "--out", str(tmp_path / "s")])
    err = [x for x in capsys.readouterr().err.splitlines() if "compiling" not in x]
    assert rc == 1
    assert err[0].startswith("dubins-defense sweep: warning: point r_T=10 rho_T=20 rho_A=3 "
                             "nu=0.7 "), err
    assert "the Dask task failed (RuntimeError: the worker lost its GPU)" in err[0], err
    assert err[1].startswith("dubins-defense sweep: point nu=0.7: error: dask task failed")
    assert len(err) == 2 and "Traceback" not in "".join(err)
    assert len(list((tmp_path / "s" / "points").glob("[!.]*.json"))) == 1  # 0.7 not kept


LATE = """
import os, signal, sys


class Stdout:  # Ctrl-C as the result prints: right after its last line is written
    def __init__(self, inner):
        self.inner = inner

    def write(self, text):
        n = self.inner.write(text)
        if "length" in text:
            os.kill(os.getpid(), signal.SIGINT)
        return n

    def __getattr__(self, name):
        return getattr(self.inner, name)


sys.stdout = Stdout(sys.stdout)
sys.argv = ["dubins-defense", *sys.argv[1:]]
from experiments.cli import main
sys.exit(main())
"""


def test_ctrl_c_right_after_the_result_is_one_line_and_130():
    """Item 17: Ctrl-C right after a result printed ended the process with no line."""
    proc = subprocess.run([sys.executable, "-c", LATE, "path", "0", "0", "0", "3", "1",
                           "--radius", "1"], capture_output=True, text=True, timeout=120,
                          cwd=ROOT, preexec_fn=sigint_default,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert proc.returncode == 130, proc.stderr
    assert "length" in proc.stdout  # the output is whole
    assert proc.stderr.splitlines() == [
        "dubins-defense: interrupted: after the command had finished (its output is "
        "complete)"], proc.stderr
