"""The ``dubins-defense`` command line: the only place that parses arguments.

``python -m paper_figures`` runs its ``figures`` subcommand. Each subcommand is declared and
run by a pair of functions in :mod:`experiments.commands`: ``add_<name>(sub)``, which also
sets ``run=run_<name>``, and ``run_<name>(args) -> int``; results print through
:mod:`experiments.present`. Invalid input raises :class:`UsageError` or ``ValueError``;
:func:`main` turns either into one line on stderr and exit status 2, before any output file
is written.
"""

from __future__ import annotations

import argparse
import errno
import os
import re
import signal
import sys
import threading
from collections.abc import Callable, Sequence

from experiments.commands import (
    capture,
    density,
    explore,
    game,
    guaranteed,
    heavy,
    holonomic,
    simulation,
    studies,
    sweep,
    validate,
)
from experiments.commands.args import UsageError, params_from_args
from experiments.commands.limits import SizeError
from experiments.commands.runtime import INTERRUPTED, Interrupted, release_output
from experiments.io.files import WriteError
from experiments.io.provenance import toolkit_version, utc_now

__all__ = ["EXIT_STATUSES", "SUBCOMMANDS", "UsageError", "build_parser", "main",
           "params_from_args"]


QUIET_ENV = "DUBINS_DEFENSE_QUIET"  # as reach.dubins.jit.QUIET_ENV (numba: not imported here)

EXIT_STATUSES = (
    "exit status: 0 done; 1 a check failed (check, validate) or a sweep point failed; 2 "
    "invalid input (one line naming the option); 3 valid input the method cannot resolve, "
    "a size beyond memory or time, or a file that cannot be written (one line); 130 "
    "interrupted (Ctrl-C: one line saying what was kept)"
)
"""The exit statuses, as every ``--help`` ends (and the README says)."""

# a negative number, also in scientific notation, or a negative infinity / nan (refused by
# the option's type with its name); argparse itself knows only "-2" and "-2.5"
_NEGATIVE = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$|^-(inf|infinity|nan)$", re.I)


def _negatives_as_values(argv: Sequence[str]) -> list[str]:
    """``argv`` with every negative number given a leading space, so that argparse reads it
    as a value, not as an unknown option (no flag here looks like a number); ``float`` and
    ``int`` ignore the space. Words after ``--`` are left alone."""
    out: list[str] = []
    rest = False
    for a in argv:
        rest = rest or a == "--"
        out.append(" " + a if not rest and _NEGATIVE.match(a) else a)
    return out


class _Parser(argparse.ArgumentParser):
    """The parser of the command and of each subcommand: errors raise :class:`UsageError`,
    and every ``--help`` ends with the exit statuses."""

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("epilog", EXIT_STATUSES)
        super().__init__(*args, **kwargs)

    def parse_known_args(self, args=None, namespace=None):
        # the main parser rewrites the whole command line; a subparser gets it rewritten
        argv = sys.argv[1:] if args is None else list(args)
        return super().parse_known_args(_negatives_as_values(argv), namespace)

    def error(self, message: str) -> None:  # one line, exit 2, no usage dump
        raise UsageError(message)


SUBCOMMANDS: tuple[Callable[..., None], ...] = (
    game.add_analyze,
    game.add_check,
    simulation.add_simulate,
    simulation.add_montecarlo,
    validate.add_validate,
    studies.add_bench,
    sweep.add_sweep,
    studies.add_figures,
    guaranteed.add_guaranteed,
    guaranteed.add_guaranteed_study,
    capture.add_capture_study,
    density.add_density_study,
    holonomic.add_holonomic_study,
    game.add_path,
    explore.add_explore,
)
"""Each declares one subcommand (its arguments, and ``run``: the function that runs it), in the
order ``--help`` lists them."""


def build_parser() -> argparse.ArgumentParser:
    """The ``dubins-defense`` argument parser with every subcommand of :data:`SUBCOMMANDS`.

    Returns
    -------
    argparse.ArgumentParser
        Its errors raise :class:`UsageError` instead of exiting; ``--help`` and
        ``--version`` print and exit (``SystemExit(0)``).
    """
    parser = _Parser(
        prog="dubins-defense",
        description="Target defense against sequentially arriving Dubins intruders.",
    )
    parser.add_argument("--version", action="version", version=f"%(prog)s {toolkit_version()}",
                        help="print the installed version of the toolkit and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for add in SUBCOMMANDS:
        add(sub)
    return parser


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (0 ok, 1 a check failed, 2 invalid input,
    3 valid input the method cannot resolve or a write error, 130 interrupted:
    :data:`EXIT_STATUSES`).

    Run as the program (``argv`` None), a Ctrl-C that comes after the command has finished
    (while the process ends) still prints one line and exits with status 130.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status.
    """
    as_program = argv is None
    argv = list(sys.argv[1:] if argv is None else argv)
    started = utc_now()
    try:
        status = _main(argv, started)
    finally:
        late = release_output()  # a Ctrl-C that came while the output was written
        if as_program and threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGINT, _late_interrupt)
    if late and status != INTERRUPTED:  # (an interrupted command has said its line)
        _say_late()
        return INTERRUPTED
    return status


LATE_LINE = ("dubins-defense: interrupted: after the command had finished (its output is "
             "complete)")
"""The line of a Ctrl-C that comes once the command's output is written."""


def _say_late() -> None:
    try:
        sys.stdout.flush()
    except (OSError, ValueError):
        pass  # stdout closed or full: the line below is what matters
    os.write(2, (LATE_LINE + "\n").encode())


def _late_interrupt(signum, frame) -> None:
    """Ctrl-C once the command is done (its output complete), while the process ends."""
    _say_late()
    os._exit(INTERRUPTED)


def _main(argv: list[str], started: str) -> int:
    """:func:`main` for parsed-to-be ``argv``: the exit status of the command."""
    try:
        args = build_parser().parse_args(argv)
        args.argv, args.started = argv, started  # for the outputs' provenance
        return _run_quietly(args) if getattr(args, "quiet", False) else args.run(args)
    except RuntimeError as exc:  # valid parameters, out of the method's reach?
        if not isinstance(exc, heavy.sets.ResolutionError):  # (loaded by the command)
            raise
        print(f"dubins-defense: cannot compute: {_one_line(exc)}", file=sys.stderr)
        return 3
    except SizeError as exc:  # valid, but a size beyond the memory or time budget
        print(f"dubins-defense: cannot compute: {_one_line(exc)}", file=sys.stderr)
        return 3
    except (OverflowError, MemoryError) as exc:  # valid, but beyond floats or memory
        print(f"dubins-defense: cannot compute: {type(exc).__name__}: {_one_line(exc)} "
              "(the parameters are outside the range the methods handle)", file=sys.stderr)
        return 3
    except (UsageError, ValueError, argparse.ArgumentTypeError) as exc:
        print(f"dubins-defense: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. head
        sys.stderr.close()
        return 0
    except OSError as exc:  # a full disk, a folder that went away, ...: nothing half-written
        print(f"dubins-defense: {_os_error_line(exc)}", file=sys.stderr)
        return 3
    except KeyboardInterrupt as exc:
        return _interrupted(exc)


def _os_error_line(exc: OSError) -> str:
    """One line for an operating-system error: the path and the errno's name."""
    if isinstance(exc, WriteError):
        return str(exc)
    code = errno.errorcode.get(exc.errno, str(exc.errno)) if exc.errno else "?"
    where = f" ({exc.filename})" if exc.filename else ""
    return f"system error{where}: [{code}] {_one_line(exc.strerror or exc)}"


def _run_quietly(args: argparse.Namespace) -> int:
    """``args.run(args)`` with the first-use compile notice silenced (in this process and
    its workers, through the environment, restored afterwards)."""
    old = os.environ.get(QUIET_ENV)
    os.environ[QUIET_ENV] = "1"
    try:
        return args.run(args)
    finally:
        if old is None:
            del os.environ[QUIET_ENV]
        else:
            os.environ[QUIET_ENV] = old


def _interrupted(exc: KeyboardInterrupt) -> int:
    """Ctrl-C: end the workers, print one line (what was kept), exit status 130."""
    main_thread = threading.current_thread() is threading.main_thread()
    old = signal.signal(signal.SIGINT, signal.SIG_IGN) if main_thread else None
    try:
        heavy.workers.stop_workers()  # a command may not have loaded them
        what = str(exc) if isinstance(exc, Interrupted) and str(exc) else (
            "nothing was written")
        print(f"dubins-defense: interrupted: {what}", file=sys.stderr, flush=True)
    finally:
        if old is not None:
            signal.signal(signal.SIGINT, old)
    return INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
