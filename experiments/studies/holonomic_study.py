"""What the turning constraints cost (issue 34): the Dubins game against the holonomic one.

Two tables, one study:

- **convergence**: omega_A = omega_D = omega for each omega of a grid (default 10, 100,
  1000 rad per time unit; the paper's speeds and geometry otherwise) against both agents
  holonomic (omega = inf): r_D* under the pointwise and head-on readings, p1*, p2*,
  percentage(inf) and the capture circle's radius, each value's error against the holonomic
  limit, and the fitted log-log slope of each error against omega;
- **pairings**: the four pairings of vehicle models (Dubins or holonomic intruder, Dubins or
  holonomic defender) at the paper's turn rates, the same quantities.

The predicted rate. A Dubins vehicle of turning radius R heading at angle theta off the
direction of a point at distance d >> R reaches it (free heading) after the length
d + R (theta - sin theta) + O(R^2 / d): a turn of theta, then a tangent. At the head-on
engagement the defender heads straight at the holonomic capture point (theta = 0, no
first-order excess) while the intruder must turn about (theta = pi, excess pi R_A), so the
capture point moves in by pi R_A / (1 - nu) + O(R^2) (the intruder's and the defender's
times, equal on C's boundary, solved for the distance) and p2*, percentage(inf), smooth
functions of the capture point and of pose times that carry O(R_D) excesses of their own,
move by O(R) too. R = v / omega: every error is first order in 1 / omega, a log-log slope
of -1 (:data:`PREDICTED_SLOPE`), the capture radius's with the coefficient
pi nu / (1 - nu) (:func:`predicted_capture_radius_gap`). r_D* is exact at every omega where
the readings' meeting is straight (the head-on reading always; its error is 0, no slope).

C is traced on a grid whose spacing is the default min(R_A, R_D) / 12 down to
:data:`SPACING_FLOOR` (finer grids would exceed the grid method's size at omega >= 100);
the boundary is refined onto C's edge and the capture point and guarding arcs come from the
closed-form time fields, so the quantities do not depend on the spacing beyond the
refinement's tolerances (the thin features of size R near the agents, which a coarse grid
can miss, are away from the capture point). Lengths in the paper's units, times with the
defender's speed 1, angles in radians.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from reach.game.analysis import paper_reading
from reach.game.readings import PAPER_READINGS
from reach.game.setting import engagement_of
from reach.params import GameParams, check_turn_rate

__all__ = ["FIELDS", "PAIRINGS", "PREDICTED_SLOPE", "SPACING_FLOOR", "HolonomicStudy",
           "fitted_slope", "pairing_params", "predicted_capture_radius_gap",
           "run_holonomic_study"]

FIELDS = ("r_D", "p1", "p2", "percentage_inf", "capture_circle_radius")
"""The quantities of each reading in a row, as ``<reading>.<field>``."""
PAIRINGS = ("dubins-dubins", "holonomic-dubins", "dubins-holonomic", "holonomic-holonomic")
"""The pairings, ``<intruder model>-<defender model>``."""
PREDICTED_SLOPE = -1.0
"""The log-log slope of every error against omega that R = v / omega predicts."""
SPACING_FLOOR = 0.02
"""Smallest grid spacing of C's boundary (length), for the small turning radii."""
DEFAULT_OMEGAS = (10.0, 100.0, 1000.0)


@dataclass(frozen=True, kw_only=True)
class HolonomicStudy:
    """The convergence table and the four pairings of :func:`run_holonomic_study`.

    Attributes
    ----------
    params : GameParams
        The base parameters (the paper's by default): the pairings' turn rates, the
        convergence table's speeds and geometry.
    omegas : tuple of float
        The convergence table's turn rates omega_A = omega_D (rad / time).
    limit : dict
        Both agents holonomic: ``<reading>.<field>`` for :data:`FIELDS` (None where
        undefined).
    convergence : tuple of dict
        Per omega: ``omega``, ``spacing`` (C's grid spacing, length), ``<reading>.<field>``
        and ``error.<reading>.<field>`` (value - limit).
    slopes : dict
        ``<reading>.<field>``: the least-squares slope of log |error| against log omega,
        None where an error is 0 (exact) or undefined.
    pairings : tuple of dict
        Per pairing of :data:`PAIRINGS`: ``pairing``, ``omega_A``, ``omega_D`` and
        ``<reading>.<field>``.
    """

    params: GameParams
    omegas: tuple[float, ...]
    limit: dict
    convergence: tuple[dict, ...]
    slopes: dict
    pairings: tuple[dict, ...]

    @property
    def predicted_slope(self) -> float:
        """:data:`PREDICTED_SLOPE`."""
        return PREDICTED_SLOPE

    @property
    def capture_radius_coefficient(self) -> float:
        """pi nu / (1 - nu): omega times the capture radius's predicted gap (length rad /
        time; :func:`predicted_capture_radius_gap`)."""
        return predicted_capture_radius_gap(self.params, 1.0)


def predicted_capture_radius_gap(params: GameParams, omega: float) -> float:
    """The leading-order gap pi R_A / (1 - nu) = pi nu / ((1 - nu) omega) between the
    holonomic capture circle's radius and the Dubins one at omega_A = omega (length;
    module docstring).

    Parameters
    ----------
    params : GameParams
        The game's parameters (``nu``).
    omega : float
        The intruder's turn rate (rad / time).

    Returns
    -------
    float
        The gap (length).
    """
    return math.pi * params.nu / ((1.0 - params.nu) * omega)


def fitted_slope(omegas: Sequence[float], errors: Sequence[float | None]) -> float | None:
    """Least-squares slope of log |error| against log omega; None when an error is 0 or
    None (an exact value has no rate) or fewer than two omegas.

    Parameters
    ----------
    omegas : sequence of float
        Turn rates (rad / time), > 0.
    errors : sequence of float or None
        The errors at them (any unit).

    Returns
    -------
    float or None
        The slope (dimensionless).

    Examples
    --------
    >>> from experiments.studies.holonomic_study import fitted_slope
    >>> round(fitted_slope([10, 100, 1000], [0.3, 0.03, 0.003]), 12)
    -1.0
    """
    if len(omegas) < 2 or any(e is None or e == 0.0 for e in errors):
        return None
    x = np.log(np.asarray(omegas, float))
    y = np.log(np.abs(np.asarray(errors, float)))
    return float(np.polyfit(x, y, 1)[0])


def pairing_params(params: GameParams, pairing: str) -> GameParams:
    """``params`` with each agent named holonomic in ``pairing`` given omega = inf.

    Parameters
    ----------
    params : GameParams
        The base parameters.
    pairing : str
        One of :data:`PAIRINGS`.

    Returns
    -------
    GameParams
        The pairing's parameters.
    """
    if pairing not in PAIRINGS:
        raise ValueError(f"pairing must be one of {', '.join(PAIRINGS)}, got {pairing!r}")
    intruder, defender = pairing.split("-")
    return params.replace(omega_A=math.inf if intruder == "holonomic" else params.omega_A,
                          omega_D=math.inf if defender == "holonomic" else params.omega_D)


def _readings(params: GameParams, spacing: float | None) -> dict:
    """``<reading>.<field>`` of the paper's readings, C traced at ``spacing``."""
    engagement = engagement_of(params).at(0.0)
    base = engagement.region("local").boundary(spacing)
    out: dict = {}
    for name in PAPER_READINGS:
        res = paper_reading(engagement, name, base)
        cap = res.capture
        vals = (res.r_D, res.p1, res.p2, res.percentage_inf,
                None if cap is None else cap.capture_circle_radius)
        for f, v in zip(FIELDS, vals, strict=True):
            out[f"{name}.{f}"] = None if v is None else float(v)
    return out


def _spacing(params: GameParams) -> float:
    """C's grid spacing at these turn rates (module docstring)."""
    return max(min(params.R_A, params.R_D) / 12.0, SPACING_FLOOR)


def run_holonomic_study(omegas: Sequence[float] = DEFAULT_OMEGAS,
                        params: GameParams | None = None, progress=None) -> HolonomicStudy:
    """The convergence table at ``omegas`` and the four pairings at ``params``' turn rates.

    Parameters
    ----------
    omegas : sequence of float
        Finite turn rates omega_A = omega_D of the convergence table (rad / time), > 0,
        increasing.
    params : GameParams, optional
        The base parameters; default the paper's.
    progress : callable, optional
        Called with a one-line message after each analysis.

    Returns
    -------
    HolonomicStudy
        The two tables, the errors and their fitted slopes.

    Examples
    --------
    >>> from experiments.studies.holonomic_study import run_holonomic_study
    >>> st = run_holonomic_study([10.0, 100.0])
    >>> round(st.limit["head-on.p2"], 4), round(st.slopes["head-on.p2"], 2)
    (0.4429, -1.0)
    """
    params = GameParams.paper() if params is None else params
    omegas = tuple(float(check_turn_rate("omegas", w)) for w in omegas)
    if not omegas or any(not math.isfinite(w) for w in omegas):
        raise ValueError(f"omegas must be finite turn rates (> 0), got {omegas}")
    if any(b <= a for a, b in zip(omegas, omegas[1:], strict=False)):
        raise ValueError(f"omegas must increase, got {omegas}")
    say = progress or (lambda msg: None)
    limit = _readings(pairing_params(params, "holonomic-holonomic"), None)
    say("both agents holonomic: done")
    rows = []
    for w in omegas:
        p = params.replace(omega_A=w, omega_D=w)
        h = _spacing(p)
        vals = _readings(p, h)
        row: dict = {"omega": w, "spacing": h, **vals}
        for k, v in vals.items():
            lim = limit[k]
            row[f"error.{k}"] = None if v is None or lim is None else v - lim
        rows.append(row)
        say(f"omega = {w:g}: done")
    slopes = {k: fitted_slope(omegas, [r[f"error.{k}"] for r in rows]) for k in limit}
    pairings = []
    for name in PAIRINGS:
        p = pairing_params(params, name)
        pairings.append({"pairing": name, "omega_A": p.omega_A, "omega_D": p.omega_D,
                         **_readings(p, None)})
        say(f"pairing {name}: done")
    return HolonomicStudy(params=params, omegas=omegas, limit=limit, convergence=tuple(rows),
                          slopes=slopes, pairings=tuple(pairings))
