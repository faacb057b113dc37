"""A parameter sweep's grid and its outcome record.

:class:`SweepSpec` says what is swept (axes over fixed values; the paper's values for the
rest) and lists the grid points; :func:`point_key` names a point's file; :class:`SweepResult`
says where a run wrote its table and how many points it computed or reused. The runner is
:mod:`experiments.studies.sweep`.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from reach.game.readings import PAPER_READINGS, normalize_reading
from reach.params import GameParams

__all__ = ["PARAM_NAMES", "SWEEP_SEARCH", "SweepResult", "SweepSpec", "point_key"]

#: The sweepable parameters.
PARAM_NAMES = ("r_T", "rho_T", "rho_A", "nu", "omega_A", "omega_D", "capture_radius")
#: A lighter search behind assumption1_as_worded than check's default (12 shapes, not 48):
#: it costs most of a point otherwise. A point where it finds no witness says so in its note.
SWEEP_SEARCH = {"n_shapes": 12, "n_refine": 1, "max_evals": 15, "n_verify": 2, "seed": 0}


@dataclass(frozen=True)
class SweepSpec:
    """The grid: swept axes (name -> values) over fixed values of the other parameters.

    Parameters not named in ``axes`` or ``fixed`` take the paper's values.

    Attributes
    ----------
    axes : tuple of (str, tuple of float)
        Swept parameters (names of :data:`PARAM_NAMES`) and their values (the parameter's
        unit: length, speed ratio or rad / time).
    fixed : tuple of (str, float)
        Parameters held at a value other than the paper's.
    readings : tuple of str
        Readings of r_D* evaluated per point (``head_on`` is normalized to ``head-on``).
    checks : bool
        Whether the assumption checks run per point.
    """

    axes: tuple[tuple[str, tuple[float, ...]], ...]
    fixed: tuple[tuple[str, float], ...] = ()
    readings: tuple[str, ...] = PAPER_READINGS
    checks: bool = True  # run reach.game.assumptions per point (the costly part of a point)

    def __post_init__(self) -> None:
        names = [n for n, _ in self.axes] + [n for n, _ in self.fixed]
        for n in names:
            if n not in PARAM_NAMES:
                raise ValueError(f"unknown parameter {n!r}; sweepable: {', '.join(PARAM_NAMES)}")
        if len(set(names)) != len(names):
            raise ValueError("a parameter is given twice (swept and fixed, or swept twice)")
        for n, vals in self.axes:
            if len(vals) < 1:
                raise ValueError(f"axis {n} has no values")
            if not all(isinstance(v, int | float) and math.isfinite(v) for v in vals):
                raise ValueError(f"axis {n}: values must be finite numbers")
        readings = tuple(normalize_reading(r) for r in self.readings)  # head_on -> head-on
        if readings != self.readings:
            object.__setattr__(self, "readings", readings)

    def points(self) -> list[dict[str, float]]:
        """Every grid point as a full parameter mapping (paper values filled in)."""
        base = GameParams.paper().as_dict()
        base.update(dict(self.fixed))
        names = [n for n, _ in self.axes]
        out = []
        for combo in itertools.product(*(vals for _, vals in self.axes)):
            p = dict(base)
            p.update(dict(zip(names, (float(v) for v in combo), strict=True)))
            out.append(p)
        return out


def point_key(values: dict[str, float], readings: Sequence[str], checks: bool = True) -> str:
    """A stable file key for one grid point (its parameters, readings and checks flag).

    Parameters
    ----------
    values : dict of str to float
        The point's parameters (keys :data:`PARAM_NAMES`).
    readings : sequence of str
        The readings evaluated.
    checks : bool
        Whether the checks run.

    Returns
    -------
    str
        16 hex digits of the SHA-1 of the canonical JSON of the three.
    """
    p = {k: float(values.get(k, 0.0)) for k in PARAM_NAMES}
    if p["capture_radius"] == 0.0:  # point capture: the key of the sweeps before eps existed
        del p["capture_radius"]
    text = json.dumps({"p": p, "r": list(readings), "c": bool(checks)}, sort_keys=True)
    return hashlib.sha1(text.encode()).hexdigest()[:16]


@dataclass(frozen=True, kw_only=True)
class SweepResult:
    """Where a sweep wrote its outputs, and what it did.

    Attributes
    ----------
    spec : SweepSpec
    out_dir, table, manifest : Path
        The output folder, the tidy table (Parquet or CSV) and the JSON manifest in it.
    n_points, n_computed, n_reused : int
        Grid points; computed by this run; reused from an earlier run.
    rows : tuple of dict
        One record per point, in grid order (``status`` ``ok``, ``invalid`` or ``error``).
    """

    spec: SweepSpec
    out_dir: Path
    table: Path
    manifest: Path
    n_points: int
    n_computed: int
    n_reused: int
    rows: tuple[dict, ...]

    @property
    def n_invalid(self) -> int:
        return sum(r["status"] == "invalid" for r in self.rows)

    @property
    def n_errors(self) -> int:
        return sum(r["status"] == "error" for r in self.rows)

    def __repr__(self) -> str:
        return (f"SweepResult({self.n_points} points: {self.n_computed} computed, "
                f"{self.n_reused} reused, {self.n_invalid} invalid, {self.n_errors} errors; "
                f"table {self.table})")
