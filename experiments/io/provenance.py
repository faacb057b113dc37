"""Where a result came from: the toolkit's version, the command line, the parameters and the
file they were read from, the seed, and the time (UTC).

:func:`provenance` builds the record that every JSON output and every sweep manifest carries
under the key ``provenance``; :func:`toolkit_version` is the version checkpoints are keyed by.
"""

from __future__ import annotations

import math
import shlex
from collections.abc import Mapping, Sequence
from datetime import UTC, datetime
from importlib import metadata

__all__ = ["DISTRIBUTION", "param_json_value", "provenance", "toolkit_version", "utc_now"]

DISTRIBUTION = "dubins-defense"
"""The distribution's name (its version is the toolkit's)."""


def toolkit_version() -> str:
    """The installed version of the toolkit (``"unknown"`` when it is not installed).

    Returns
    -------
    str
    """
    try:
        return metadata.version(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        return "unknown"


def utc_now() -> str:
    """The current time, UTC, ISO 8601 to the second (e.g. ``2025-01-31T12:00:00Z``).

    Returns
    -------
    str
    """
    return datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def param_json_value(v: float) -> float | str:
    """A parameter's value as JSON stores it: the float, or the string ``"inf"`` for an
    infinite turn rate (a holonomic agent), as a params file spells it (JSON has no
    infinity).

    Parameters
    ----------
    v : float

    Returns
    -------
    float or str
    """
    v = float(v)
    return "inf" if v == math.inf else v


def provenance(
    argv: Sequence[str] | None,
    params: Mapping[str, float] | None = None,
    params_file: Mapping[str, str] | None = None,
    seed: int | None = None,
    started: str | None = None,
) -> dict:
    """The provenance record of a run.

    Parameters
    ----------
    argv : sequence of str or None
        The arguments after the program name (None: not run from the command line).
    params : mapping of str to float, optional
        The game parameters used (after the file and the flags); an infinite turn rate (a
        holonomic agent) is recorded as the string ``"inf"``, as a params file spells it
        (JSON has no infinity).
    params_file : mapping, optional
        The ``--params`` file they were read from: ``{"path": as given, "sha256": of the
        bytes read}``.
    seed : int, optional
        The run's random seed.
    started : str, optional
        When the run started (:func:`utc_now`; default: now).

    Returns
    -------
    dict
        ``toolkit``, ``version``, ``command_line`` (a shell-quoted string), ``argv``,
        ``params``, ``params_file`` (``{"path", "sha256"}`` or None), ``seed`` and
        ``time_utc``.
    """
    args = None if argv is None else [str(a) for a in argv]
    return {
        "toolkit": DISTRIBUTION,
        "version": toolkit_version(),
        "command_line": None if args is None else shlex.join([DISTRIBUTION, *args]),
        "argv": args,
        "params": None if params is None else {k: param_json_value(v) for k, v in params.items()},
        "params_file": None if params_file is None else dict(params_file),
        "seed": None if seed is None else int(seed),
        "time_utc": started or utc_now(),
    }
