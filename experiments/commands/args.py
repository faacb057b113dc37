"""What the subcommands share: argument types that name the faulty flag, the game-parameter
flags and ``--params FILE.toml``, ``--reading`` from the readings registry, and printing a
result as JSON or text.

Invalid input raises :class:`UsageError` (or ``ValueError``, or argparse's
``ArgumentTypeError``); :func:`experiments.cli.main` turns each into one line on stderr and
exit status 2.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import sys
from collections.abc import Callable, Sequence

from experiments.commands import heavy
from experiments.commands.runtime import output_begins
from experiments.io.files import read_regular_file
from experiments.io.provenance import provenance as provenance_record
from reach.game.readings import normalize_reading
from reach.params import HOLONOMIC, VEHICLE_MODELS, GameParams
from reach.params_toml import MAX_BYTES as MAX_PARAMS_BYTES
from reach.params_toml import params_from_toml

__all__ = [
    "PARAM_FLAGS",
    "UsageError",
    "add_param_args",
    "check_engagement_radius",
    "emit",
    "finite_float",
    "params_from_args",
    "positive_int",
    "print_json",
    "reading_arg",
    "result_json",
    "run_provenance",
    "seed_arg",
]


class UsageError(ValueError):
    """Invalid command-line input (reported on one line, exit status 2)."""


def finite_float(name: str) -> Callable[[str], float]:
    """An argparse type: a finite real number, the error naming ``name``.

    Parameters
    ----------
    name : str
        The flag's name, for the error message.

    Returns
    -------
    callable
        ``str -> float``; raises ``argparse.ArgumentTypeError`` for invalid text.
    """

    def parse(text: str) -> float:
        text = text.strip()  # the command line gives a negative number a leading space
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite, got {text!r}")
        return v

    return parse


def _int_at_least(name: str, low: int, what: str) -> Callable[[str], int]:
    """An argparse type: an integer >= ``low``, the errors naming ``name`` (``what`` follows
    the bound in the message)."""

    def parse(text: str) -> int:
        text = text.strip()  # the command line gives a negative number a leading space
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be an integer, got {text!r}") from None
        if v < low:
            raise argparse.ArgumentTypeError(f"{name} must be >= {low}{what}, got {v}")
        return v

    return parse


def positive_int(name: str) -> Callable[[str], int]:
    """An argparse type: an integer >= 1, the error naming ``name``.

    Parameters
    ----------
    name : str
        The flag's name, for the error message.

    Returns
    -------
    callable
        ``str -> int``; raises ``argparse.ArgumentTypeError`` for invalid text.
    """

    return _int_at_least(name, 1, "")


def seed_arg(name: str) -> Callable[[str], int]:
    """An argparse type: a random seed, an integer >= 0 (numpy's ``SeedSequence``), the error
    naming ``name``.

    Parameters
    ----------
    name : str
        The flag's name, for the error message.

    Returns
    -------
    callable
        ``str -> int``; raises ``argparse.ArgumentTypeError`` for invalid text.
    """

    return _int_at_least(name, 0, " (a seed)")


def reading_arg(allowed: Sequence[str]) -> Callable[[str], str]:
    """An argparse type for ``--reading``: one of ``allowed`` (names from
    :mod:`reach.game.readings`; ``head_on`` is read as ``head-on``), else an error that lists
    them.

    Parameters
    ----------
    allowed : sequence of str
        The readings (or group names) the subcommand accepts.

    Returns
    -------
    callable
        ``str -> str``; raises ``argparse.ArgumentTypeError`` for invalid text.
    """

    def parse(text: str) -> str:
        name = text
        if name not in allowed:
            try:
                name = normalize_reading(text)
            except ValueError:
                pass  # not a single reading's name (maybe a group): judged below
        if name not in allowed:
            raise argparse.ArgumentTypeError(
                f"must be one of {', '.join(allowed)}; got {text!r}")
        return name

    return parse


# ------------------------------------------------------------------------------ parameters

PARAM_FLAGS = {
    "r_T": "target radius",
    "rho_T": "width of the target sensing region",
    "rho_A": "intruder sensing radius",
    "nu": "intruder speed (defender speed is 1)",
    "omega_A": "intruder turn-rate bound",
    "omega_D": "defender turn-rate bound",
    "capture_radius": "defender capture radius eps, 0 <= eps < rho_A (default 0: point capture)",
}
"""The game parameters, each a flag ``--r-T`` ... ``--capture-radius`` and a key of
``--params``."""


def add_param_args(p: argparse.ArgumentParser) -> None:
    """--r-T ... --omega-D, --capture-radius and --params FILE.toml (defaults: the paper's values).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser; the flags are added to it in one group.
    """
    g = p.add_argument_group("game parameters (default: the paper's simulation values)")
    paper = GameParams.paper().as_dict()
    for name, text in PARAM_FLAGS.items():
        flag = "--" + name.replace("_", "-")
        label = name if name == "capture_radius" else flag  # the name for eps
        shown = f"{paper[name]:g}" if name in paper else "the paper's"
        g.add_argument(flag, dest=name, type=finite_float(label), default=None,
                       help=f"{text} (default: {shown})")
    for who, rate in (("intruder", "omega_A"), ("defender", "omega_D")):
        g.add_argument(f"--{who}", choices=VEHICLE_MODELS, default=None,
                       help=f"the {who}'s vehicle model: holonomic has no turn constraint "
                       f"({rate} = inf, as in a params file) (default: dubins, or the file's)")
    g.add_argument("--params", metavar="FILE.toml", default=None,
                   help="TOML file with any of: " + ", ".join(PARAM_FLAGS)
                   + ", at the top level (default: none; flags win over the file)")


def _params_file(path: str) -> tuple[dict, dict]:
    """The values of a ``--params`` file and its source record (path, SHA-256)."""
    try:
        data = read_regular_file(path, MAX_PARAMS_BYTES, "--params")
        values = params_from_toml(data, path, tuple(PARAM_FLAGS))
    except ValueError as exc:
        raise UsageError(str(exc)) from None
    return values, {"path": str(path), "sha256": hashlib.sha256(data).hexdigest()}


def params_from_args(args: argparse.Namespace) -> GameParams:
    """GameParams from --params FILE then the flags (flags win); ValueError names the fault.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments with the flags of :func:`add_param_args`.

    Returns
    -------
    GameParams
        The paper's values overridden by the file, then by the flags.
    """
    values: dict = {}
    args.params_source = None  # for the provenance of the outputs
    if args.params is not None:
        values, args.params_source = _params_file(args.params)
    for name in PARAM_FLAGS:
        v = getattr(args, name, None)
        if v is not None:
            values[name] = v
    for who, rate in (("intruder", "omega_A"), ("defender", "omega_D")):
        model = getattr(args, who, None)
        flag = "--" + rate.replace("_", "-")
        if model == HOLONOMIC:
            if getattr(args, rate, None) is not None:
                raise UsageError(f"--{who} holonomic and {flag}: a holonomic {who} has no "
                                 f"turn-rate bound; give one of them")
            values[rate] = math.inf
        elif model is not None and values.get(rate) == math.inf:
            raise UsageError(f"--{who} {model}: {args.params} sets {rate} = inf (holonomic); "
                             f"give a finite {flag}")
    return GameParams.from_mapping(values)


# ------------------------------------------------------------------------------ output


def check_engagement_radius(option: str, r: float | None, params: GameParams) -> None:
    """Refuse an engagement radius outside (r_T - rho_A, r_T + rho_T - rho_A] (the intruder,
    at r + rho_A, between the target and the TSR's edge); None passes (the default radius).

    Parameters
    ----------
    option : str
        The flag, for the message (e.g. ``"--r"``).
    r : float or None
        The radius given (length).
    params : GameParams
        The game's parameters.
    """
    if r is None:
        return
    lo, hi = max(params.r_T - params.rho_A, 0.0), params.r_max
    if not lo < r <= hi:
        raise UsageError(
            f"{option} must be in (r_T - rho_A, r_T + rho_T - rho_A] = ({lo:g}, {hi:g}] (the "
            f"intruder, at r + rho_A, between the target and the TSR's edge), got {r:g}")


def run_provenance(args: argparse.Namespace, params: GameParams | None = None,
                   seed: int | None = None) -> dict:
    """The provenance of this run's outputs (:func:`experiments.io.provenance.provenance`):
    the version, the command line, the parameters and their file, the seed, the start time.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments (``argv`` and ``started``, set by :func:`experiments.cli.main`).
    params : GameParams, optional
        The parameters used.
    seed : int, optional
        The run's seed.

    Returns
    -------
    dict
        JSON-ready.
    """
    return provenance_record(getattr(args, "argv", None),
                             None if params is None else params.as_dict(),
                             getattr(args, "params_source", None), seed,
                             getattr(args, "started", None))


def print_json(obj: object) -> None:
    """``obj`` as indented JSON on stdout; NaN and infinities are refused (ValueError).

    Parameters
    ----------
    obj : object
        A JSON-serializable value.
    """
    output_begins()
    json.dump(obj, sys.stdout, indent=2, allow_nan=False)
    sys.stdout.write("\n")


def result_json(result: object, provenance: dict | None = None) -> dict:
    """``result`` as JSON-ready data (:func:`experiments.present.to_json`), with
    ``provenance`` first when given: what ``--json`` prints and what a command writes to a
    JSON file.

    Parameters
    ----------
    result : object
        A result object :mod:`experiments.present` knows.
    provenance : dict, optional
        :func:`run_provenance`, put first under ``provenance``.

    Returns
    -------
    dict
    """
    data = heavy.present.to_json(result)
    return data if provenance is None else {"provenance": provenance, **data}


def emit(result: object, as_json: bool, provenance: dict | None = None) -> None:
    """Print ``result`` as JSON (:func:`result_json`) or as text
    (:func:`experiments.present.to_text`): the one way every subcommand prints its result.

    Parameters
    ----------
    result : object
        A result object :mod:`experiments.present` knows.
    as_json : bool
        JSON (:func:`print_json`) when True, else the text summary.
    provenance : dict, optional
        :func:`run_provenance`, put first in the JSON under ``provenance``.
    """
    output_begins()
    if as_json:
        print_json(result_json(result, provenance))
    else:
        print(heavy.present.to_text(result))
