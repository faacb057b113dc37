"""Long runs say what they are doing (issue 18, item 3): a progress bar on stderr when it is
a terminal, a one-line start and end note when it is not, and neither with ``--quiet``;
``figures`` prints each file as it is written. The commands run for real (subprocesses),
with stderr a pipe or a pseudo-terminal.
"""

from __future__ import annotations

import fcntl
import json
import os
import pty
import struct
import subprocess
import sys
import termios
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
MC = ["montecarlo", "--trials", "6", "--arrivals", "20", "--workers", "1", "--json"]


def cli(*args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "experiments.cli", *args],
                          capture_output=True, text=True, timeout=300, env=ENV, cwd=cwd)


def results(stdout: str) -> dict:
    """A command's JSON output without its provenance (which records the command line)."""
    data = json.loads(stdout)
    data.pop("provenance")
    return data


def notes(stderr: str) -> list[str]:
    return [x for x in stderr.splitlines() if "compiling kernels" not in x]


@pytest.mark.parametrize("argv, command", [
    pytest.param(MC, "montecarlo", marks=pytest.mark.slow),
    pytest.param(["analyze", "--reading", "guaranteed", "--json"], "analyze",
                 marks=pytest.mark.slow),
], ids=["montecarlo", "analyze-guaranteed"])
def test_start_and_end_note_without_a_terminal(argv, command):
    r = cli(*argv)
    assert r.returncode == 0, r.stderr
    lines = notes(r.stderr)
    assert len(lines) == 2, r.stderr
    assert lines[0].startswith(f"dubins-defense {command}: started")
    assert lines[1].startswith(f"dubins-defense {command}: done")
    q = cli(*argv, "--quiet")
    assert q.returncode == 0 and notes(q.stderr) == [], q.stderr
    assert results(q.stdout) == results(r.stdout)  # the results do not depend on the notes


def test_bar_on_a_terminal():
    leader, follower = pty.openpty()
    # a terminal 100 columns wide (a fresh pseudo-terminal has none: tqdm would draw nothing)
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 30, 100, 0, 0))
    try:
        proc = subprocess.Popen([sys.executable, "-m", "experiments.cli", *MC],
                                stdout=subprocess.PIPE, stderr=follower, env=ENV, cwd=ROOT)
        os.close(follower)
        seen = b""
        while True:
            try:
                chunk = os.read(leader, 4096)
            except OSError:  # the terminal closed: the command ended
                break
            if not chunk:
                break
            seen += chunk
        proc.communicate(timeout=300)
    finally:
        os.close(leader)
    assert proc.returncode == 0
    text = seen.decode(errors="replace")
    # tqdm's bar, counting trials (6 of them), not the chunks they are played in
    assert "/6 [" in text and "trial/s" in text and "chunk" not in text, text
    assert "started" not in text  # no note where the bar is shown


@pytest.mark.slow
def test_figures_prints_files_as_written_and_notes(tmp_path):
    r = cli("figures", "--only", "1", "--quick", "--out", "f", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == [f"f/fig01_setting.{ext}" for ext in ("pdf", "svg", "png", "txt")]
    lines = notes(r.stderr)
    assert lines[0].startswith("dubins-defense figures: making 1 figure(s) into f")
    assert lines[-1].startswith("dubins-defense figures: 4 files in f")
    q = cli("figures", "--only", "1", "--quick", "--out", "f", "--quiet", cwd=tmp_path)
    assert q.returncode == 0 and q.stderr == "", q.stderr


@pytest.mark.slow
def test_quiet_silences_the_first_use_compile_notice(tmp_path):
    """With an empty kernel cache the first command compiles and says so; with --quiet it
    says nothing at all."""
    # `path` compiles a handful of kernels (an empty cache costs it about 6 s, analyze 12 s)
    argv = ["path", "0", "0", "0", "3", "4", "--radius", "1", "--json"]
    loud = subprocess.run([sys.executable, "-m", "experiments.cli", *argv], capture_output=True,
                          text=True, timeout=600, cwd=ROOT,
                          env={**ENV, "NUMBA_CACHE_DIR": str(tmp_path / "a")})
    assert loud.returncode == 0, loud.stderr
    assert "compiling kernels" in loud.stderr
    quiet = subprocess.run([sys.executable, "-m", "experiments.cli", *argv, "--quiet"],
                           capture_output=True, text=True, timeout=600, cwd=ROOT,
                           env={**ENV, "NUMBA_CACHE_DIR": str(tmp_path / "b")})
    assert quiet.returncode == 0, quiet.stderr
    assert quiet.stderr == ""
    assert results(quiet.stdout) == results(loud.stdout)
