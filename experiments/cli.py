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
import re
import sys
from collections.abc import Callable, Sequence

from experiments.commands import capture, game, simulation, studies
from experiments.commands.args import UsageError, params_from_args

__all__ = ["SUBCOMMANDS", "UsageError", "build_parser", "main", "params_from_args"]


class _Parser(argparse.ArgumentParser):
    # argparse takes "-1e3" and "-inf" for options (its negative-number pattern has no
    # exponent); no flag here looks like a number, so read them as values
    _NEGATIVE = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$|^-(inf|infinity|nan)$", re.I)

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = self._NEGATIVE

    def error(self, message: str) -> None:  # one line, exit 2, no usage dump
        raise UsageError(message)


SUBCOMMANDS: tuple[Callable[..., None], ...] = (
    game.add_analyze,
    game.add_check,
    simulation.add_simulate,
    simulation.add_montecarlo,
    studies.add_validate,
    studies.add_bench,
    studies.add_sweep,
    studies.add_figures,
    studies.add_guaranteed,
    studies.add_guaranteed_study,
    capture.add_capture_study,
    game.add_path,
)
"""Each declares one subcommand (its arguments, and ``run``: the function that runs it), in the
order ``--help`` lists them."""


def build_parser() -> argparse.ArgumentParser:
    """The ``dubins-defense`` argument parser with every subcommand of :data:`SUBCOMMANDS`.

    Returns
    -------
    argparse.ArgumentParser
        Its errors raise :class:`UsageError` instead of exiting.
    """
    parser = _Parser(
        prog="dubins-defense",
        description="Target defense against sequentially arriving Dubins intruders.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for add in SUBCOMMANDS:
        add(sub)
    return parser


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split())


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point; returns the exit status (0 ok, 1 a check failed, 2 invalid input,
    3 valid input the grid method cannot resolve).

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit status.
    """
    try:
        args = build_parser().parse_args(argv)
        return args.run(args)
    except RuntimeError as exc:  # valid parameters, out of the method's reach?
        # heavy (numba kernels) at first import; here the subcommand has loaded it already
        from reach.sets import ResolutionError

        if not isinstance(exc, ResolutionError):
            raise
        print(f"dubins-defense: cannot compute: {_one_line(exc)}", file=sys.stderr)
        return 3
    except (UsageError, ValueError, argparse.ArgumentTypeError) as exc:
        print(f"dubins-defense: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # output piped into e.g. head
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
