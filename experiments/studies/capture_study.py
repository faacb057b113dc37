"""How the paper's conclusions change with a capture radius eps (issue 21).

For each eps of a grid: r_D* and t_A* of the paper's readings (``pointwise``, ``head-on``),
p1*, p2* and percentage(inf) of each, and the best certified breach margin (time units; > 0
proves a breach, :func:`reach.game.head_on_breach`) at the paper's engagement radius
r = r_T - rho_A / (1 + nu) (8.333 for the paper's values; point capture's head-on r_D*) and,
optionally, at another radius (e.g. point capture's guaranteed r_D*). Then the threshold:
the eps at which the paper's engagement stops being certifiably breachable, by bisection of
the best margin between the last grid eps with a certified breach and the first without.

The best margin is the breach search's, a lower bound on the best over all paths (the
search may miss a better path); the threshold is therefore a lower bound too. Lengths in
the paper's units, times with the defender's speed 1.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from experiments.io.checkpoint import Checkpoint, kept_or_computed
from reach.game import HEAD_ON, analyze, engagement_radius, head_on, head_on_breach
from reach.game.readings import PAPER_READINGS
from reach.params import GameParams

__all__ = ["READING_FIELDS", "CaptureStudy", "run_capture_study"]

READING_FIELDS = ("r_D", "t_A", "p1", "p2", "percentage_inf")
"""The fields of each paper reading in a row, as ``<reading>.<field>``."""


@dataclass(frozen=True, kw_only=True)
class CaptureStudy:
    """The curves of :func:`run_capture_study`.

    Attributes
    ----------
    params : GameParams
        The parameters (their capture_radius is replaced by each eps).
    r_engage : float
        The engagement radius of the breach margins (length).
    r_other : float or None
        The second radius of breach margins, if any (length).
    rows : tuple of dict
        Per eps: ``eps``; ``<reading>.<field>`` for the fields r_D, t_A, p1, p2,
        percentage_inf (None where undefined); ``margin`` (and ``margin_other``), the best
        certified margin and ``family`` of its path.
    threshold : float or None
        The eps where the best margin at ``r_engage`` crosses 0 (None when no sign change on
        the grid), to ``threshold_tol``.
    threshold_bracket : tuple of float or None
        The final (positive, non-positive) bracket of the bisection (eps values).
    """

    params: GameParams
    r_engage: float
    r_other: float | None
    rows: tuple[dict, ...]
    threshold: float | None
    threshold_bracket: tuple[float, float] | None


def _margin(params: GameParams, eps: float, r: float) -> tuple[float, str]:
    s = head_on_breach(head_on(params.replace(capture_radius=eps), r))
    return (s.margin, s.best.family) if s.best is not None else (-math.inf, "")


def _row(params: GameParams, e: float, r_engage: float, r_other: float | None) -> dict:
    """One eps: the paper's readings and the breach margin(s)."""
    a = analyze(params.replace(capture_radius=e), "both")  # the paper's readings
    row: dict = {"eps": e}
    for name in PAPER_READINGS:
        res = a[name]
        vals = (res.r_D, res.t_A, res.p1, res.p2, res.percentage_inf)
        for f, v in zip(READING_FIELDS, vals, strict=True):
            row[f"{name}.{f}"] = None if v is None else float(v)
    row["margin"], row["family"] = _margin(params, e, r_engage)
    if r_other is not None:
        row["margin_other"], row["family_other"] = _margin(params, e, r_other)
    return row


def run_capture_study(
    eps: Sequence[float],
    params: GameParams | None = None,
    r_engage: float | None = None,
    r_other: float | None = None,
    threshold_tol: float = 1e-3,
    progress=None,
    store: Checkpoint | None = None,
) -> CaptureStudy:
    """The readings, p1*, p2*, percentage(inf) and the best breach margin for each eps.

    Parameters
    ----------
    eps : sequence of float
        Capture radii (length), each valid for ``params`` (0 <= eps < rho_A).
    params : GameParams, optional
        Default: the paper's.
    r_engage : float, optional
        Radius of the breach margins (length); default the head-on r_D* of point capture,
        r_T - rho_A / (1 + nu).
    r_other : float, optional
        A second radius of breach margins (length), e.g. the guaranteed r_D*.
    threshold_tol : float
        Width of the final bisection bracket of the threshold (length).
    progress : callable, optional
        Called with a one-line message after each step.
    store : Checkpoint, optional
        Keeps each finished eps row (``row-<i>``) and bisection step (``bisect-<eps>``),
        and reuses those it holds (the inputs are the store's to check).

    Returns
    -------
    CaptureStudy
        The curves and the threshold.
    """
    params = GameParams.paper() if params is None else params
    if r_engage is None:
        r_engage = engagement_radius(params.replace(capture_radius=0.0), HEAD_ON).r_D
        if r_engage is None:
            raise ValueError("r_engage: the head-on r_D* of point capture is undefined for "
                             "these parameters; give the radius")
    say = progress or (lambda msg: None)
    rows = []
    for i, e in enumerate(eps):
        params.replace(capture_radius=float(e))  # validates eps
        row = kept_or_computed(store, f"row-{i}",
                               lambda e=e: _row(params, float(e), r_engage, r_other))
        rows.append(row)
        say(f"eps = {e:g}: margin {row['margin']:+.5f} at r = {r_engage:.4g}")
    threshold = bracket = None
    for lo, hi in zip(rows, rows[1:], strict=False):
        if lo["margin"] > 0.0 >= hi["margin"]:
            a, b = lo["eps"], hi["eps"]
            while b - a > threshold_tol:
                m = 0.5 * (a + b)
                v, _ = kept_or_computed(store, f"bisect-{m!r}",
                                        lambda m=m: _margin(params, m, r_engage))
                say(f"threshold bisection: eps = {m:.5f}, margin {v:+.5f}")
                a, b = (m, b) if v > 0.0 else (a, m)
            threshold, bracket = 0.5 * (a + b), (a, b)
            break
    return CaptureStudy(params=params, r_engage=float(r_engage), r_other=r_other,
                        rows=tuple(rows), threshold=threshold, threshold_bracket=bracket)
