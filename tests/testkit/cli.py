"""The command line in a subprocess, as a user runs it, and what the process imported.

:func:`run_cli` runs ``python -m experiments.cli ARGS`` through :data:`PROBE`, which
records the modules the process had imported when it ended; :data:`HEAVY` are those that
a refusal "before any work" must not have loaded (the compiled kernels, CasADi,
matplotlib, scipy).
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

__all__ = ["HEAVY", "PROBE", "ROOT", "Run", "run_cli", "sigint_default"]

ROOT = Path(__file__).resolve().parents[2]
PROBE = Path(__file__).with_name("probe_cli.py")
HEAVY = ("numba", "casadi", "matplotlib", "scipy", "reach.dubins.kernels", "ocp")
"""Modules a command must not import before it refuses its input."""


@dataclass
class Run:
    """A finished command: exit status, output, and the modules it had imported."""

    returncode: int
    stdout: str
    stderr: str
    modules: frozenset[str]

    def heavy(self) -> list[str]:
        """The :data:`HEAVY` modules it imported."""
        return [m for m in HEAVY if m in self.modules]

    def lines(self) -> list[str]:
        """stderr's lines, without the first-use compile notice."""
        return [x for x in self.stderr.splitlines() if "compiling kernels" not in x]


def run_cli(*args: str, cwd: str | Path | None = None, timeout: float = 600,
            env: dict | None = None) -> Run:
    """Run the command line with ``args`` (a hang guard of ``timeout`` seconds).

    Parameters
    ----------
    *args : str
        The arguments after ``dubins-defense``.
    cwd : path, optional
        The working folder (default: the project root).
    timeout : float
        Hang guard (s).
    env : dict, optional
        Extra environment variables.

    Returns
    -------
    Run
    """
    with tempfile.TemporaryDirectory() as tmp:
        mods = Path(tmp) / "modules.json"
        full_env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore",
                    **(env or {})}
        proc = subprocess.run([sys.executable, str(PROBE), str(mods), *args],
                              capture_output=True, text=True, timeout=timeout, env=full_env,
                              cwd=cwd or ROOT)
        modules = frozenset(json.loads(mods.read_text())) if mods.exists() else frozenset()
    return Run(proc.returncode, proc.stdout, proc.stderr, modules)


def sigint_default() -> None:
    """A ``preexec_fn``: SIGINT back to its default in the child. A job started in the
    background by a non-interactive shell inherits SIGINT ignored, and so would every
    command it starts (Python then installs no KeyboardInterrupt handler): a test that
    sends Ctrl-C must start its command with this."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)
