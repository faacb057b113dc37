"""Ctrl-C (issue 18, item 1): SIGINT to the process group of a real command (as a terminal
sends it) stops it with exit status 130 and one line on stderr that says what was kept; no
worker process is left, no traceback is printed and no half-written file remains.

Each test starts the command in its own session (its process group is the session), waits
until it is at work by what it did (its start note on stderr, a finished unit on disk), not
by the clock (issue 30), sends SIGINT to the group, and then looks for the group's processes
in /proc. The waits are hang guards only (``testkit.waiting``).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from testkit.cli import sigint_default
from testkit.processes import group_members, interrupt_group
from testkit.waiting import wait_until

ROOT = Path(__file__).resolve().parents[2]


class Running:
    """A command in its own session; stderr is collected line by line."""

    def __init__(self, *argv, cwd):
        env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
        self.proc = subprocess.Popen([sys.executable, "-m", "experiments.cli", *argv],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     text=True, env=env, cwd=cwd, start_new_session=True,
                                     preexec_fn=sigint_default)
        self.lines: list[str] = []
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.proc.stderr:
            self.lines.append(line.rstrip("\n"))

    def wait_for(self, pattern: str, timeout: float = 600) -> None:
        wait_until(lambda: any(re.search(pattern, x) for x in self.lines), repr(pattern),
                   timeout, while_alive=lambda: self.proc.poll() is None)

    def interrupt(self) -> tuple[int, list[str]]:
        """SIGINT to the group; (exit status, stderr lines after it)."""
        assert self.proc.poll() is None, "the command ended before the interrupt"
        assert len(group_members(self.proc.pid)) >= 1
        seen = len(self.lines)
        rc = interrupt_group(self.proc)
        self.reader.join(5)
        return rc, self.lines[seen:]

    def no_processes_left(self) -> None:
        wait_until(lambda: not group_members(self.proc.pid), "the group's end")


def assert_one_line(rc, after, *words):
    assert rc == 130, after
    assert len(after) == 1, after
    assert after[0].startswith("dubins-defense: interrupted: "), after
    for w in words:
        assert w in after[0], (w, after[0])


def no_partial_files(folder: Path) -> None:
    hidden = [p for p in folder.rglob(".*")]  # atomic_write's temporary names
    assert hidden == [], hidden


def test_interrupted_line_is_one_line_with_its_parts():
    """The fast lane's check of this module: the line an interrupted command prints."""
    from experiments.commands.resume import interrupted_line

    class Store:
        folder, unstorable = Path("/tmp/x"), {"G"}

    line = interrupted_line(2, 4, "stages", Store())
    assert line == ("2 of 4 stages finished, kept in /tmp/x (not kept: G); run the same "
                    "command again to resume")
    assert interrupted_line(0, 4, "stages", Store()) == "0 of 4 stages finished, nothing kept"


@pytest.mark.slow
def test_montecarlo_worker_pool_stops(tmp_path):
    run = Running("montecarlo", "--trials", "2000", "--arrivals", "200", "--workers", "2",
                  cwd=tmp_path)
    run.wait_for("montecarlo: started")
    # the pool is up: the driver and two workers at least
    wait_until(lambda: len(group_members(run.proc.pid)) >= 3, "the two workers")
    time.sleep(5)  # let it play a while (nothing below depends on how much it played)
    rc, after = run.interrupt()
    run.no_processes_left()
    assert list(tmp_path.iterdir()) == []
    m = re.search(r"(\d+) of 2000 trials played", after[0])
    if m is None:  # interrupted before the first chunk of 10 trials finished
        assert_one_line(rc, after, "nothing was written")
        return
    assert_one_line(rc, after, "of 2000 trials played", "nothing written")
    played = int(m.group(1))
    assert 0 < played < 2000
    # the finished trials are reported as a Monte Carlo of their own
    assert f": {played} trials x 200 arrivals" in run.proc.stdout.read()


@pytest.mark.slow
def test_validate_keeps_the_finished_cases(tmp_path):
    run = Running("validate", "--n", "400", "--workers", "2", "--out", "v", cwd=tmp_path)
    run.wait_for("validate: started")
    kept = tmp_path / "v" / "validation_cases.partial"
    wait_until(lambda: len(list(kept.glob("case-*.json"))) >= 2, "two finished cases",
               while_alive=lambda: run.proc.poll() is None)
    rc, after = run.interrupt()
    assert_one_line(rc, after, "of 400 cases finished", "kept in", "run the same command")
    run.no_processes_left()
    n_done = int(re.search(r"(\d+) of 400 cases finished", after[0]).group(1))
    partial = tmp_path / "v" / "validation_cases.partial.csv"
    assert str(Path("v") / "validation_cases.partial.csv") in after[0]
    assert len(partial.read_text().splitlines()) == 1 + n_done  # header + a row per case
    assert len(list(kept.glob("case-*.json"))) == n_done
    no_partial_files(tmp_path)


@pytest.mark.slow
def test_sweep_keeps_points_and_resumes(tmp_path):
    run = Running("sweep", "nu=0.5:0.95:40", "--no-checks", "--workers", "2", "--out", "s",
                  cwd=tmp_path)
    run.wait_for("sweep: started")
    pts = tmp_path / "s" / "points"
    wait_until(lambda: pts.is_dir() and len(list(pts.glob("[!.]*.json"))) >= 2,
               "two finished points", while_alive=lambda: run.proc.poll() is None)
    rc, after = run.interrupt()
    assert_one_line(rc, after, "of 40 points finished", "resume")
    run.no_processes_left()
    n_done = int(re.search(r"(\d+) of 40 points finished", after[0]).group(1))
    assert len(list(pts.glob("[!.]*.json"))) == n_done
    no_partial_files(tmp_path)
    assert not (tmp_path / "s" / "manifest.json").exists()  # the table is written only whole
