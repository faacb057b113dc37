"""The same flags mean the same everywhere (issue 29): every subcommand has ``--json`` (the
result as JSON on stdout, a switch: it never takes a file) and ``--quiet``, each with one help
text; ``dubins-defense --version`` prints the installed version. The parser is walked, so a
new subcommand without them fails here; the studies' former ``--json FILE`` is refused.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
from importlib import metadata

import pytest

from experiments.cli import build_parser, main
from experiments.commands.runtime import JSON_HELP, QUIET_HELP

FLAGS = {"--json": JSON_HELP, "--quiet": QUIET_HELP}


def subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    """Every subcommand's parser, by name (the choices of the subparsers action)."""
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(action.choices)


def flag_faults(parser: argparse.ArgumentParser) -> list[str]:
    """What is wrong with ``--json`` and ``--quiet`` across the subcommands (empty: nothing)."""
    faults = []
    for name, sub in subcommands(parser).items():
        by_flag = {o: a for a in sub._actions for o in a.option_strings}
        for flag, text in FLAGS.items():
            a = by_flag.get(flag)
            if a is None:
                faults.append(f"{name}: no {flag}")
            elif not (isinstance(a, argparse._StoreTrueAction) and a.help == text
                      and a.dest == flag[2:]):
                faults.append(f"{name}: {flag} is not the shared switch")
    return faults


def test_every_subcommand_has_json_and_quiet_with_one_meaning():
    names = subcommands(build_parser())
    assert len(names) >= 13 and {"bench", "path", "simulate", "explore", "capture-study",
                                 "guaranteed-study", "figures"} <= set(names)
    assert flag_faults(build_parser()) == []


def test_the_walk_sees_a_subcommand_without_them():
    """The check can fail: a planted subcommand with no ``--quiet``, and one whose
    ``--json`` takes a file, are both named."""
    parser = build_parser()
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    planted = action.add_parser("planted")
    planted.add_argument("--json", action="store_true", help=JSON_HELP)
    old = action.add_parser("old-study")
    old.add_argument("--json", metavar="FILE")
    old.add_argument("--quiet", action="store_true", help=QUIET_HELP)
    assert flag_faults(parser) == ["planted: no --quiet", "old-study: --json is not the "
                                   "shared switch"]


def _run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(argv)
        except SystemExit as exc:
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


def test_version_prints_the_installed_version():
    rc, out, _ = _run(["--version"])
    assert rc == 0 and out.strip() == f"dubins-defense {metadata.version('dubins-defense')}"


@pytest.mark.parametrize("argv", [["capture-study", "--json", "study.json"],
                                  ["guaranteed-study", "--json", "study.json"]])
def test_json_takes_no_file(argv, tmp_path, monkeypatch):
    """The studies' old ``--json FILE``: the file is refused (an unrecognized argument),
    nothing is written; a file goes through ``--out DIR``."""
    monkeypatch.chdir(tmp_path)
    rc, out, err = _run(argv)
    assert rc == 2 and out == "" and "study.json" in err
    assert list(tmp_path.iterdir()) == []


def test_path_json_and_quiet(capsys):
    """``path`` (a command that had no ``--quiet``): JSON on stdout, nothing on stderr."""
    rc, out, err = _run(["path", "0", "0", "0", "3", "4", "--radius", "1", "--json",
                         "--quiet"])
    assert rc == 0 and err == ""
    data = json.loads(out)
    assert data["provenance"]["argv"][-1] == "--quiet" and data["length"] > 5.0


def test_explore_json_and_quiet(monkeypatch):
    """``explore --json`` prints where it serves before serving; ``--quiet`` reaches the
    server (its start-up lines are left out)."""
    pytest.importorskip("panel")
    from explorer import server

    seen = {}

    def fake_serve(host, port, show, origins, quiet):
        seen.update(host=host, port=port, quiet=quiet)

    monkeypatch.setattr(server, "serve", fake_serve)
    rc, out, err = _run(["explore", "--no-browser", "--port", "5123", "--json", "--quiet"])
    assert rc == 130 and seen == {"host": "127.0.0.1", "port": 5123, "quiet": True}
    data = json.loads(out)
    assert data["url"] == "http://127.0.0.1:5123/" and "localhost:5123" in data["origins"]
