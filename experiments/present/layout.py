"""The pieces every presenter shares: the JSON-number rule, aligned text tables, the
parameter line."""

from __future__ import annotations

import math
from collections.abc import Sequence
from numbers import Real

from reach.params import GameParams

__all__ = ["json_number", "json_numbers", "params_line", "table"]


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
    line = (f"parameters: r_T={p.r_T:g} rho_T={p.rho_T:g} rho_A={p.rho_A:g} nu={p.nu:g} "
            f"omega_A={p.omega_A:g} omega_D={p.omega_D:g}")
    return line + (f"  (R_A={p.R_A:.4g}, R_D={p.R_D:.4g})" if radii else "")
