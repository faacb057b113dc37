"""How a long command keeps its finished work and says so: one rule for ``validate``,
``capture-study``, ``guaranteed`` and ``analyze --reading all`` (``sweep`` keeps its points
under ``--out`` by the same store).

- :func:`open_checkpoint`: the command's :class:`~experiments.io.checkpoint.Checkpoint`
  (in ``--out`` when the command has one, else under the user's state directory, named
  after the inputs), refused in one line when it holds another run's work;
- :func:`say_resumed`: the one line that says how much a rerun reuses;
- :func:`interrupted_line`: what Ctrl-C leaves (how much is kept, and where).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from experiments.commands import heavy
from experiments.commands.args import UsageError

__all__ = ["interrupted_line", "open_checkpoint", "say_resumed", "warn_line"]


def warn_line(command: str):
    """A function printing ``dubins-defense COMMAND: warning: LINE`` on stderr.

    Parameters
    ----------
    command : str
        The subcommand.

    Returns
    -------
    callable
        ``warn(line)``.
    """
    def warn(line: str) -> None:
        print(f"dubins-defense {command}: warning: {line}", file=sys.stderr, flush=True)

    return warn


def open_checkpoint(command: str, inputs: Mapping[str, Any], folder: Path | None = None,
                    option: str | None = None, given: str | None = None):
    """The command's store of finished units, checked against ``inputs``.

    Parameters
    ----------
    command : str
        The subcommand.
    inputs : mapping
        Everything its units depend on (JSON-ready).
    folder : Path, optional
        Where to keep them (default: :func:`experiments.io.checkpoint.partial_folder`).
    option, given : str, optional
        The option that named the folder and its value as given (for the refusal's line,
        e.g. ``"--out"``, ``"v"``).

    Returns
    -------
    Checkpoint
        The store; ``len(store.keys())`` units may be reused.

    Raises
    ------
    UsageError
        The folder holds the unfinished run of other inputs.
    """
    kept = heavy.checkpoint  # the records (numpy): only the commands that keep work need them
    where = kept.partial_folder(command, inputs) if folder is None else folder
    store = kept.Checkpoint(where, command, inputs, warn_line(command))
    try:
        store.check_inputs()
    except kept.CheckpointMismatch as exc:
        prefix = f"{option} {given}: " if option else ""
        raise UsageError(f"{prefix}{exc}; rerun that command to finish it, or remove "
                         f"{where}") from None
    return store


def say_resumed(args: argparse.Namespace, store, total: int, what: str) -> None:
    """Print how many of ``total`` units a rerun found kept (nothing when none, or quiet).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (``command``, ``quiet``).
    store : Checkpoint
        The command's store.
    total : int
        The units of the whole run.
    what : str
        Their name in the plural (e.g. ``"cases"``).
    """
    kept = len(store.keys())
    if kept and not getattr(args, "quiet", False):
        print(f"dubins-defense {args.command}: resuming: {min(kept, total)} of {total} {what} "
              f"kept by an interrupted run ({store.folder}) are reused once verified",
              file=sys.stderr, flush=True)


def interrupted_line(done: int, total: int, what: str, store) -> str:
    """The Ctrl-C line: how many units are finished and kept, and how to resume.

    Parameters
    ----------
    done : int
        Units finished (kept ones included).
    total : int
        Units of the whole run.
    what : str
        Their name in the plural.
    store : Checkpoint
        Where they are kept.

    Returns
    -------
    str
        E.g. ``2 of 4 stages finished, kept in DIR; run the same command again to resume``.
    """
    if not done:
        return f"0 of {total} {what} finished, nothing kept"
    lost = sorted(store.unstorable)
    note = f" (not kept: {', '.join(lost)})" if lost else ""
    return (f"{done} of {total} {what} finished, kept in {store.folder}{note}; run the same "
            "command again to resume")
