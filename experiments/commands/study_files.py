"""A study command's files and progress: ``--out DIR`` (its JSON) and ``--plot FILE`` (its
figure), declared together, checked before any work and written once it is all computed;
a line on stderr per stage of the study (the studies have no bar).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from experiments.commands.outputs import add_plot_option, check_out_dir, check_plot_file
from experiments.commands.runtime import output_begins
from experiments.io.files import save_figure, write_json

__all__ = ["FIGURE_DPI", "add_study_files", "check_study_files", "study_progress",
           "write_study_files"]

FIGURE_DPI = 150
"""Resolution of a study's ``--plot`` figure in a raster format (dots per inch)."""


def add_study_files(p, json_name: str, drawn: str) -> None:
    """Declare a study's ``--out DIR`` (its JSON as ``DIR/json_name``) and ``--plot FILE``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The study's parser.
    json_name : str
        The file ``--out DIR`` writes in DIR.
    drawn : str
        What ``--plot`` draws, for the help (e.g. ``"the curves"``).
    """
    p.add_argument("--out", metavar="DIR", default=None,
                   help=f"also write the study as JSON to DIR/{json_name} (DIR created if "
                   "missing) (default: none)")
    add_plot_option(p, drawn)


def check_study_files(args: argparse.Namespace) -> Path | None:
    """Check ``--out`` and ``--plot`` before any work (:mod:`experiments.commands.outputs`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of a command declared with :func:`add_study_files`.

    Returns
    -------
    Path or None
        The ``--out`` folder (None without ``--out``).
    """
    out = None if args.out is None else check_out_dir("--out", args.out)
    if args.plot is not None:
        check_plot_file("--plot", args.plot)
    return out


def study_progress(args: argparse.Namespace, command: str) -> Callable[[str], None] | None:
    """The study's progress callback: one line ``dubins-defense COMMAND: MSG`` on stderr per
    call, on a terminal too; None under ``--quiet``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (``quiet``).
    command : str
        The subcommand's name.

    Returns
    -------
    callable or None
    """
    if args.quiet:
        return None

    def say(msg: str) -> None:
        print(f"dubins-defense {command}: {msg}", file=sys.stderr, flush=True)

    return say


def write_study_files(out: Path | None, json_name: str, data: dict[str, Any], plot: str | None,
                      draw: Callable[[dict[str, Any]], Any]) -> None:
    """Write a computed study: its JSON ``data`` as ``out / json_name`` and the figure
    ``draw(data)`` to ``plot``, each only when asked; from here Ctrl-C waits
    (:func:`~experiments.commands.runtime.output_begins`).

    Parameters
    ----------
    out : Path or None
        The checked ``--out`` folder (:func:`check_study_files`).
    json_name : str
        The JSON file's name in ``out``.
    data : dict
        The study as JSON (with its provenance).
    plot : str or None
        The ``--plot`` file.
    draw : callable
        ``draw(data) -> Figure``: the study's figure, drawn from the JSON alone; called only
        with ``plot`` (a lambda keeps the drawing module unimported without ``--plot``).
    """
    output_begins()
    if out is not None:
        write_json(out / json_name, data)
    if plot is not None:
        save_figure(draw(data), plot, dpi=FIGURE_DPI)
