"""A command's process group: who is still alive in it, and Ctrl-C to all of it."""

from __future__ import annotations

import os
import signal
import subprocess
from pathlib import Path

import pytest

__all__ = ["group_members", "interrupt_group"]


def group_members(pgid: int) -> list[int]:
    """Live processes (not zombies) whose process group is ``pgid`` (from /proc)."""
    out = []
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            stat = Path(f"/proc/{d}/stat").read_text()
        except OSError:
            continue
        fields = stat[stat.rindex(")") + 2:].split()
        if fields[0] != "Z" and int(fields[2]) == pgid:
            out.append(int(d))
    return out


def interrupt_group(proc: subprocess.Popen, guard: float = 120) -> int:
    """SIGINT to the group of ``proc`` (started with ``start_new_session``), as a terminal
    sends Ctrl-C; its exit status, or the test fails when it hangs past ``guard`` seconds."""
    os.killpg(proc.pid, signal.SIGINT)
    try:
        return proc.wait(timeout=guard)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        pytest.fail("hung after SIGINT")
