"""How a long command behaves while it runs: progress on stderr, ``--quiet``, Ctrl-C.

- :func:`add_output_flags`: ``--json`` and ``--quiet``, the two flags every subcommand has,
  with the same meaning in each (a test walks the parser for this);
- :func:`show_bar`: a progress bar is wanted (stderr is a terminal, no ``--quiet``);
- :func:`note`: a one-line start or end note on stderr when no bar is shown (stderr is not a
  terminal), unless ``--quiet``;
- :class:`Interrupted`: raised by a command that caught Ctrl-C, with the one line that says
  what was done and where the partial results are; :func:`experiments.cli.main` prints it
  and returns :data:`INTERRUPTED` (130);
- :func:`output_begins`: the command has computed everything and starts printing and
  writing it: a Ctrl-C from here is noted until the command returns, and the command line
  then says that the output is complete (exit status 130), instead of a line that would say
  nothing was written (or none at all).
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading

from experiments.commands import heavy

__all__ = ["INTERRUPTED", "JSON_HELP", "QUIET_HELP", "Interrupted", "Stages", "add_output_flags",
           "note", "output_begins", "output_held", "release_output", "show_bar"]

INTERRUPTED = 130
"""Exit status after Ctrl-C (128 + SIGINT, as the shells use)."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C, caught by a command: ``str(exc)`` says what was done and what was kept."""


class _Held:
    """The state of :func:`output_begins`: the SIGINT handler it replaced, and whether a
    Ctrl-C came while it held them."""

    old = None
    holding = False
    pending = False


def _hold(signum, frame) -> None:
    _Held.pending = True


def output_begins() -> None:
    """From here the command prints and writes what it computed: Ctrl-C is noted, not
    raised (main thread only), until :func:`release_output`, which the command line calls
    once the command has returned."""
    if threading.current_thread() is threading.main_thread() and not _Held.holding:
        _Held.old = signal.signal(signal.SIGINT, _hold)
        _Held.holding, _Held.pending = True, False


def output_held() -> bool:
    """Whether :func:`output_begins` holds Ctrl-C now.

    Returns
    -------
    bool
    """
    return _Held.holding


def release_output() -> bool:
    """Give SIGINT its handler back if :func:`output_begins` took it.

    Returns
    -------
    bool
        Whether a Ctrl-C came while it was held.
    """
    if not _Held.holding:
        return False
    signal.signal(signal.SIGINT, _Held.old)
    _Held.holding = False
    pending, _Held.pending = _Held.pending, False
    return pending


JSON_HELP = "print the result as JSON on stdout instead of the text (default: the text)"
"""The help of ``--json``, the same in every subcommand."""
QUIET_HELP = ("no progress bar (on a terminal), no start/end note (otherwise) and no "
              "first-use compile notice on stderr (default: show them)")
"""The help of ``--quiet``, the same in every subcommand."""


def add_output_flags(p: argparse.ArgumentParser) -> None:
    """Add ``--json`` (the result as JSON on stdout instead of the text; a file is written
    only through an option that names it, such as ``--out``) and ``--quiet`` (nothing on
    stderr but errors and warnings).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser.
    """
    p.add_argument("--json", action="store_true", help=JSON_HELP)
    p.add_argument("--quiet", action="store_true", help=QUIET_HELP)


def show_bar(args: argparse.Namespace) -> bool:
    """Whether to show a progress bar: stderr is a terminal and ``--quiet`` is not given.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (``quiet`` may be absent: not quiet).

    Returns
    -------
    bool
    """
    return not getattr(args, "quiet", False) and sys.stderr.isatty()


def note(args: argparse.Namespace, text: str) -> None:
    """Print ``dubins-defense COMMAND: text`` on stderr when no bar is shown and not quiet.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (``command`` names the subcommand).
    text : str
        One line, e.g. ``"started: 100 trials x 200 arrivals"``.
    """
    if getattr(args, "quiet", False) or sys.stderr.isatty():
        return
    print(f"dubins-defense {getattr(args, 'command', '')}: {text}", file=sys.stderr,
          flush=True)


class Stages:
    """Named stages of unknown length on stderr (only when :func:`show_bar`): a spinner with
    the stage's number, name and elapsed time, and no ETA
    (:class:`experiments.io.progress.StageSpinner`).

    Call :meth:`start` with each stage's name as it begins and :meth:`close` at the end;
    without a terminal (or with ``--quiet``) both do nothing.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments.
    total : int
        Number of stages.
    desc : str
        The label (the subcommand).
    """

    def __init__(self, args: argparse.Namespace, total: int, desc: str) -> None:
        self._spinner = None
        if show_bar(args):  # tqdm, imported only when a spinner is shown
            self._spinner = heavy.progress.StageSpinner(desc, total)

    def start(self, name: str) -> None:
        """Stage ``name`` begins (the one before it is done).

        Parameters
        ----------
        name : str
            The stage's name, shown beside the counter.
        """
        if self._spinner is not None:
            self._spinner.start(name)

    def close(self) -> None:
        """The last stage is done; the spinner's line is erased."""
        if self._spinner is not None:
            self._spinner.close()
