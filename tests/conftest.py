"""Fixtures shared by the whole suite: the CLI's JSON for the paper's parameters, one run
per command line per test process (a guaranteed search or an analysis with the guaranteed
reading costs tens of seconds; the tests that read them share one)."""

from __future__ import annotations

import functools
import json
import subprocess
import sys

import pytest


@functools.cache
def _cli_json(*args: str) -> dict:
    proc = subprocess.run([sys.executable, "-m", "experiments.cli", *args, "--json"],
                          capture_output=True, text=True, timeout=1800)
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


@pytest.fixture(scope="session")
def cli_json():
    """``cli_json(*args)``: the JSON that ``dubins-defense *args --json`` prints (exit 0
    asserted), computed once per distinct ``args`` in this process. Callers must not
    modify it (copy first)."""
    return _cli_json


@pytest.fixture(scope="session")
def paper_guaranteed(cli_json) -> dict:
    """``dubins-defense guaranteed --json`` on the paper's parameters."""
    return cli_json("guaranteed")


@pytest.fixture(scope="session")
def paper_analysis(cli_json) -> dict:
    """``dubins-defense analyze --reading all --json`` on the paper's parameters."""
    return cli_json("analyze", "--reading", "all")
