"""Help, defaults and exit statuses (issue 18, item 6).

Every subcommand has a description; every option and positional argument has help text;
every option that takes a value says its default; the usage lines are true; every ``--help``
and the README list the exit statuses 0, 1, 2, 3 and 130; negative numbers (also in
scientific notation) are read as values; ``python -m paper_figures`` writes into the working
folder and prints the files. The help is read as the user reads it: the text ``--help``
prints, from the real command (a subprocess) or from :func:`experiments.cli.build_parser`.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from experiments.cli import SUBCOMMANDS, build_parser, main

ROOT = Path(__file__).resolve().parents[2]
EXIT_STATUSES = ("0", "1", "2", "3", "130")


class _Recorder:
    """Stands in for the subparsers action: records the names the ``add_*`` functions give."""

    def __init__(self) -> None:
        self.names: list[str] = []
        self.kwargs: dict[str, dict] = {}

    def add_parser(self, name, **kwargs):
        import argparse

        self.names.append(name)
        self.kwargs[name] = kwargs
        return argparse.ArgumentParser(prog=name)


def subcommands() -> _Recorder:
    rec = _Recorder()
    for add in SUBCOMMANDS:
        add(rec)
    return rec


NAMES = subcommands().names


def help_text(*argv) -> str:
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit) as stop:
        build_parser().parse_args([*argv, "--help"])
    assert stop.value.code == 0
    return out.getvalue()


def entries(text: str) -> dict[str, str]:
    """Each argument line of a help text (options and positionals) -> its help text."""
    lines = text.splitlines()
    got: dict[str, str] = {}
    in_args = False
    for i, line in enumerate(lines):
        if line.endswith(":") and not line.startswith(" "):
            in_args = line.startswith(("options", "positional", "game parameters"))
            continue
        if not in_args or not re.match(r"^  \S", line):
            continue
        invocation, _, same_line = line.strip().partition("  ")
        body = [same_line.strip()] if same_line.strip() else []
        for nxt in lines[i + 1:]:
            if not re.match(r"^ {3,}\S", nxt):
                break
            body.append(nxt.strip())
        got[invocation] = " ".join(body)
    return got


def test_every_subcommand_is_found():
    assert {"analyze", "check", "simulate", "montecarlo", "validate", "bench", "sweep",
            "figures", "guaranteed", "guaranteed-study", "path"} <= set(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_subcommand_described(name):
    kw = subcommands().kwargs[name]
    assert kw.get("help"), name
    assert kw.get("description"), f"{name} has no description"


@pytest.mark.parametrize("name", NAMES)
def test_every_argument_has_help_and_values_show_their_default(name):
    got = entries(help_text(name))
    assert got, name
    for invocation, text in got.items():
        assert text, f"{name}: {invocation} has no help"
        takes_value = invocation.startswith("-") and re.search(r"\s[A-Z{]", invocation)
        if takes_value and "required" not in text:
            assert "default" in text, f"{name}: {invocation}: no default shown: {text}"


@pytest.mark.parametrize("name", [None, *NAMES])
def test_help_lists_exit_statuses(name):
    text = " ".join(help_text(*([] if name is None else [name])).split())
    m = re.search(r"exit status: (.*)", text)
    assert m, name
    for code in EXIT_STATUSES:
        assert re.search(rf"\b{code}\b", m.group(1)), (name, code)


def test_readme_lists_exit_statuses():
    text = (ROOT / "README.md").read_text()
    section = text[text.index("Exit status"):][:1200]
    for code in EXIT_STATUSES:
        assert re.search(rf"`{code}`", section), code


def test_path_usage_line_is_true():
    usage = help_text("path").splitlines()[0]
    assert usage.endswith("X0 Y0 PSI0 X1 Y1 [PSI1]"), usage  # no repeated point groups


def _run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = main(argv)
    return rc, out.getvalue(), err.getvalue()


def test_negative_numbers_are_values():
    args = build_parser().parse_args(["simulate", "--arrivals", "1.1", "-2", "-1e-1", "-.5"])
    assert args.arrivals == [1.1, -2.0, -0.1, -0.5]
    rc, out, _ = _run(["path", "0", "0", "0", "-1e1", "-2.5e-1", "--radius", "1", "--json"])
    assert rc == 0 and json.loads(out)["length"] > 10
    rc, _, err = _run(["simulate", "--arrivals", "1", "-inf"])
    assert rc == 2 and "--arrivals must be finite, got '-inf'" in err
    rc, _, err = _run(["validate", "--seed", "-1"])
    assert rc == 2 and "--seed" in err


@pytest.mark.slow
def test_python_m_paper_figures_writes_into_the_working_folder(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PYTHONWARNINGS": "ignore"}
    r = subprocess.run([sys.executable, "-m", "paper_figures", "--only", "1", "--quick"],
                       capture_output=True, text=True, timeout=300, env=env,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    printed = r.stdout.split()
    assert printed == [f"paper_figures/out/fig01_setting.{ext}"
                       for ext in ("pdf", "svg", "png", "txt")]  # images, then the caption
    for p in printed:
        assert (tmp_path / p).is_file()
