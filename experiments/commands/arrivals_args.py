"""``--arrivals-density uniform | von-mises MEAN KAPPA | file PATH``: the law of the arrival
angle, for ``analyze``, ``simulate`` and ``montecarlo``.

The words are checked here (:func:`arrivals_from_args`), the file is read here (a regular
file of at most :data:`MAX_DENSITY_BYTES`), and the model is built by
:class:`reach.params.arrivals.ArrivalModel`, whose ``ValueError`` names the parameter; the
command line prints it on one line and exits 2 before any work.
"""

from __future__ import annotations

import argparse

from experiments.commands.args import UsageError
from experiments.io.files import read_regular_file
from reach.params.arrivals import UNIFORM, ArrivalModel, histogram_weights_from_text

__all__ = ["DENSITY_FLAG", "MAX_DENSITY_BYTES", "add_arrivals_arg", "arrivals_from_args"]

DENSITY_FLAG = "--arrivals-density"  #: The flag's name, as the messages spell it.
MAX_DENSITY_BYTES = 4 << 20
"""Largest histogram file read (bytes): 100 000 bins of 40 characters each."""
_FORMS = "uniform, von-mises MEAN KAPPA, or file PATH"


def add_arrivals_arg(p: argparse.ArgumentParser) -> None:
    """Declare ``--arrivals-density`` on a subcommand's parser.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser.
    """
    p.add_argument(DENSITY_FLAG, nargs="+", metavar="WORD", default=None,
                   help="the law of the arrival angle: uniform (the paper's), von-mises MEAN "
                   "KAPPA (MEAN in rad, KAPPA >= 0), or file PATH (a histogram: one weight "
                   "per equal-width bin over [0, 2 pi) from angle 0, one column or one row) "
                   "(default: uniform)")


def arrivals_from_args(args: argparse.Namespace) -> ArrivalModel:
    """The arrival model of ``--arrivals-density`` (uniform when it is not given).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with the flag of :func:`add_arrivals_arg`.

    Returns
    -------
    ArrivalModel

    Raises
    ------
    UsageError
        One line naming the flag and the fault: an unknown model name, the wrong number of
        words, a MEAN or KAPPA that is not a number or out of range, a file that cannot be
        read or holds bad weights.
    """
    words = getattr(args, "arrivals_density", None)
    if not words:
        return UNIFORM
    name, rest = words[0], words[1:]
    try:
        if name == "uniform" and not rest:
            return UNIFORM
        if name == "von-mises" and len(rest) == 2:
            mean, kappa = (_number(w, label) for w, label in zip(rest, ("MEAN", "KAPPA"),
                                                                 strict=True))
            return ArrivalModel.von_mises(mean, kappa)
        if name == "file" and len(rest) == 1:
            data = read_regular_file(rest[0], MAX_DENSITY_BYTES, DENSITY_FLAG)
            try:
                text = data.decode("utf-8")
            except UnicodeDecodeError:
                raise ValueError(f"{rest[0]}: not a text file") from None
            return ArrivalModel.histogram(histogram_weights_from_text(text, rest[0]),
                                          source=rest[0])
    except ValueError as exc:
        text = str(exc)
        raise UsageError(text if text.startswith(DENSITY_FLAG) else f"{DENSITY_FLAG}: {text}"
                         ) from None
    if name in ("uniform", "von-mises", "file"):
        raise UsageError(f"{DENSITY_FLAG} {name}: wrong number of values, got "
                         f"{' '.join(words)!r} (expected {_FORMS})")
    raise UsageError(f"{DENSITY_FLAG}: unknown model {name!r} (expected {_FORMS})")


def _number(text: str, label: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ValueError(f"{label} must be a number, got {text!r}") from None
