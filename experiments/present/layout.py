"""The pieces every presenter shares: the JSON-number rule, aligned text tables, the
parameter line, notes wrapped to the terminal's width without repeats."""

from __future__ import annotations

import math
import shutil
import textwrap
from collections.abc import Iterable, Sequence
from numbers import Real

from experiments.io.provenance import param_json_value
from reach.params import GameParams

__all__ = ["json_number", "json_numbers", "note_lines", "params_json", "params_line", "table",
           "text_width"]


def json_number(x: Real | None) -> float | None:
    """A JSON-safe number: ``float(x)`` when finite, ``None`` for ``None``, NaN and +-inf.

    Accepts Python and NumPy real scalars; anything ``float()`` rejects raises as it does.

    Parameters
    ----------
    x : real or None
        A Python or NumPy real scalar.

    Returns
    -------
    float or None
        ``float(x)``, or None for None, NaN and +-inf.
    """
    if x is None:
        return None
    x = float(x)
    return x if math.isfinite(x) else None


def json_numbers(xs: Sequence[Real] | None) -> list[float | None] | None:
    """:func:`json_number` of each element (``None`` stays ``None``).

    Parameters
    ----------
    xs : sequence of real, or None
        Python or NumPy real scalars.

    Returns
    -------
    list of (float or None), or None
        One :func:`json_number` per element; None for None.
    """
    return None if xs is None else [json_number(x) for x in xs]


def table(rows: Sequence[Sequence[str]]) -> list[str]:
    """Left-aligned columns, two spaces apart, a dashed rule under the first (header) row.

    Parameters
    ----------
    rows : sequence of sequence of str
        The header row, then the body rows, all of one length.

    Returns
    -------
    list of str
        The table's lines (no trailing spaces).
    """
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip()
             for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return lines


def params_json(p: GameParams) -> dict[str, float | str]:
    """The parameters as a JSON-ready dict: an infinite turn rate (a holonomic agent) is the
    string ``"inf"``, as a params file spells it; every other value its float.

    Parameters
    ----------
    p : GameParams
        The game's parameters.

    Returns
    -------
    dict
        ``GameParams.as_dict()`` with ``inf`` as ``"inf"``.
    """
    return {k: param_json_value(v) for k, v in p.as_dict().items()}


def params_line(p: GameParams, *, radii: bool = False) -> str:
    """``parameters: r_T=... omega_D=...`` (with the turning radii R_A, R_D if ``radii``).

    Parameters
    ----------
    p : GameParams
        The game's parameters.
    radii : bool
        Also print the turning radii R_A = nu / omega_A, R_D = 1 / omega_D (length).

    Returns
    -------
    str
        The line.
    """
    def rate(w: float) -> str:
        return "inf (holonomic)" if w == math.inf else f"{w:g}"

    line = (f"parameters: r_T={p.r_T:g} rho_T={p.rho_T:g} rho_A={p.rho_A:g} nu={p.nu:g} "
            f"omega_A={rate(p.omega_A)} omega_D={rate(p.omega_D)}")
    return line + (f"  (R_A={p.R_A:.4g}, R_D={p.R_D:.4g})" if radii else "")


def text_width() -> int:
    """Columns for wrapped text: the terminal's width (``COLUMNS`` or the terminal itself),
    100 when there is none, at least 60.

    Returns
    -------
    int
        The width in characters.
    """
    return max(shutil.get_terminal_size((100, 24)).columns, 60)


def note_lines(notes: Iterable[tuple[str, str]], width: int | None = None, *,
               label: str = "[{}] ", indent: str = "") -> list[str]:
    """``[label] note`` lines, each note split at ``"; "`` into its parts, every part printed
    once (the first time it comes; a later label that would repeat it prints only its new
    parts, or nothing), wrapped to ``width`` with an indented continuation.

    Parameters
    ----------
    notes : iterable of (str, str)
        (label, note) pairs in the order to print; empty notes are skipped.
    width : int, optional
        Line width (default :func:`text_width`).
    label : str
        How a label is printed (``{}`` stands for it).
    indent : str
        Put before every line (continuations get four more spaces).

    Returns
    -------
    list of str
        The wrapped lines.
    """
    width = text_width() if width is None else width
    seen: set[str] = set()
    out: list[str] = []
    for name, text in notes:
        parts = []
        for part in " ".join(str(text).split()).split("; "):
            if part and part not in seen:
                seen.add(part)
                parts.append(part)
        if parts:
            out += textwrap.wrap(label.format(name) + "; ".join(parts), width=width,
                                 initial_indent=indent, subsequent_indent=indent + "    ",
                                 break_on_hyphens=False)
    return out
