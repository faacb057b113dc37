"""The validation's random cases: targets only, no solve (:mod:`experiments.studies.validate`).

Seven kinds, each with the paper's vehicles (defender speed 1, omega_D 0.5; intruder nu 0.8,
omega_A 1.5) or random ones, alternately:

- ``pose``: pose targets within 6 R;
- ``point_far`` (4-15 R), ``point_near`` (outside both turning circles, within 4 R),
  ``point_inside`` (inside one turning circle), ``point_behind`` (local x < 0);
- ``reach_boundary``: a point with closed-form time T, found by bisection along a random
  ray from the start (the boundary of R(xi0, T)); the OCP time must equal T;
- ``dominance_boundary``: a point where intruder and defender closed-form times are equal,
  found by bisection on the segment from the intruder to the defender (the boundary of the
  dominance region); both OCP times must agree.

Frames: global; time units as in :mod:`reach.params`. The boundary kinds are built with the
closed form of :mod:`reach.dubins` (the construction, not the check). Entry point
:func:`make_case_spec`; case ``i`` of a run has kind ``KINDS[i % 7]`` (:func:`case_kind`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from reach.dubins import solve_to_point as cf_point
from reach.params import GameParams

__all__ = ["KINDS", "CaseSpec", "Target", "case_kind", "make_case_spec"]

KINDS = ("pose", "point_far", "point_near", "point_inside", "point_behind",
         "reach_boundary", "dominance_boundary")
"""The seven case kinds (module docstring), in the order cases take them."""
_CONTINUITY_TOL = 1e-9  # bisection end accepted as a boundary point (relative time gap)


@dataclass(frozen=True)
class Target:
    """One target to solve: the vehicle (speed, turn rate), its start and the target point
    (x, y) or pose (x, y, heading), global frame.

    Attributes
    ----------
    role : str
        "vehicle", or "intruder" / "defender" on a dominance boundary.
    speed : float
        Forward speed (length / time).
    turn_rate : float
        Turn-rate bound (rad / time).
    start : tuple of float
        Start configuration (x, y, heading).
    target : tuple of float
        Target point (x, y) or pose (x, y, heading).
    """

    role: str
    speed: float
    turn_rate: float
    start: tuple[float, float, float]
    target: tuple[float, ...]


@dataclass(frozen=True)
class CaseSpec:
    """One case before any solve.

    Attributes
    ----------
    index : int
        The case's index in its run.
    kind : str
        One of :data:`KINDS`.
    params : {"paper", "random"}
        The vehicles' parameter set.
    targets : tuple of Target
        One target; two for ``dominance_boundary`` (intruder, defender).
    expected : float
        The time the construction asks for (time units): T on a reach boundary, the common
        closed-form time on a dominance boundary, NaN otherwise.
    """

    index: int
    kind: str
    params: str
    targets: tuple[Target, ...]
    expected: float


def case_kind(index: int) -> tuple[str, str]:
    """(kind, parameter set) of case ``index``: the kinds in turn, paper / random vehicles
    alternating every ``len(KINDS)`` cases.

    Parameters
    ----------
    index : int
        Case index, >= 0.

    Returns
    -------
    kind : str
        ``KINDS[index % 7]``.
    params : {"paper", "random"}
        The parameter set.
    """
    return KINDS[index % len(KINDS)], ("paper" if (index // len(KINDS)) % 2 == 0 else "random")


def _vehicle(rng, params: str) -> tuple[float, float]:
    if params == "paper":
        g = GameParams.paper()
        return (1.0, g.omega_D) if rng.random() < 0.5 else (g.nu, g.omega_A)
    return float(rng.uniform(0.3, 2.0)), float(rng.uniform(0.2, 3.0))


def _start(rng) -> np.ndarray:
    return np.r_[rng.uniform(-30.0, 30.0, 2), rng.uniform(-math.pi, math.pi)]


def _to_global(start, xl, yl, R) -> np.ndarray:
    c, s = math.cos(start[2]), math.sin(start[2])
    return np.array([start[0] + R * (c * xl - s * yl), start[1] + R * (s * xl + c * yl)])


def _outside_circles(xl, yl) -> bool:
    return math.hypot(xl, yl - 1.0) > 1.0 and math.hypot(xl, yl + 1.0) > 1.0


def _local_point(rng, kind: str) -> tuple[float, float]:
    """A point in the start's local frame at unit radius, of the given kind."""
    while True:
        if kind == "point_inside":
            r, a = math.sqrt(rng.random()) * 0.999, rng.uniform(-math.pi, math.pi)
            side = 1.0 if rng.random() < 0.5 else -1.0
            return r * math.cos(a), side + r * math.sin(a)
        if kind == "point_far":
            d, a = rng.uniform(4.0, 15.0), rng.uniform(-math.pi, math.pi)
        elif kind == "point_near":
            d, a = rng.uniform(0.2, 4.0), rng.uniform(-math.pi, math.pi)
        else:  # behind
            d, a = rng.uniform(0.5, 6.0), rng.uniform(0.5 * math.pi, 1.5 * math.pi)
        xl, yl = d * math.cos(a), d * math.sin(a)
        if _outside_circles(xl, yl) and not (kind == "point_behind" and xl >= 0):
            return xl, yl


def _bisect_crossing(f: Callable[[np.ndarray], np.ndarray], rng,
                     n_grid=256) -> Iterator[float]:
    """Roots of f on [0, 1] by grid bracketing then bisection, brackets in random order.

    ``f`` maps parameters (k,) to values (k,); the caller accepts a root when |f| is small
    there (a continuous crossing, not a jump of the time field).
    """
    s = np.linspace(0.0, 1.0, n_grid)
    v = f(s)
    idx = np.flatnonzero((v[:-1] < 0) & (v[1:] >= 0) | (v[:-1] >= 0) & (v[1:] < 0))
    for i in rng.permutation(idx):
        lo, hi, flo = s[i], s[i + 1], v[i]
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            fm = f(np.array([mid]))[0]
            if (fm < 0) == (flo < 0):
                lo, flo = mid, fm
            else:
                hi = mid
        yield 0.5 * (lo + hi)


def _target(role, speed, turn_rate, start, target) -> Target:
    return Target(role, float(speed), float(turn_rate), tuple(float(v) for v in start),
                  tuple(float(v) for v in target))


def _dominance_boundary(params: str, rng) -> CaseSpec:
    while True:
        if params == "paper":
            g = GameParams.paper()
            va, wa, wd = g.nu, g.omega_A, g.omega_D
        else:
            va, wa, wd = rng.uniform(0.3, 0.95), rng.uniform(0.3, 3.0), rng.uniform(0.2, 2.0)
        sa = _start(rng)
        d, a = rng.uniform(2.0, 20.0), rng.uniform(-math.pi, math.pi)
        sd = np.r_[sa[:2] + d * np.array([math.cos(a), math.sin(a)]),
                   rng.uniform(-math.pi, math.pi)]

        def gap(s, sa=sa, sd=sd, va=va, wa=wa, wd=wd):
            pts = sa[:2] + s[:, None] * (sd[:2] - sa[:2])
            ta = cf_point(sa, pts, va / wa).length / va
            td = cf_point(sd, pts, 1.0 / wd).length
            return ta - td

        for s in _bisect_crossing(gap, rng):
            pt = sa[:2] + s * (sd[:2] - sa[:2])
            ta = float(cf_point(sa, pt, va / wa).length) / va
            if abs(gap(np.array([s]))[0]) <= _CONTINUITY_TOL * max(ta, 1.0):
                targets = (_target("intruder", va, wa, sa, pt),
                           _target("defender", 1.0, wd, sd, pt))
                return CaseSpec(-1, "dominance_boundary", params, targets, float(ta))


def make_case_spec(index: int, kind: str, params: str, rng: np.random.Generator) -> CaseSpec:
    """The targets of one case of ``kind`` with the ``params`` vehicles ("paper" or
    "random"), drawn from ``rng`` (module docstring).

    Parameters
    ----------
    index : int
        The case's index (recorded, not used to draw).
    kind : str
        One of :data:`KINDS`.
    params : {"paper", "random"}
        The vehicles' parameter set.
    rng : numpy.random.Generator
        The case's own generator.

    Returns
    -------
    CaseSpec
        Its targets, global frame, and the expected time.
    """
    if kind == "dominance_boundary":
        spec = _dominance_boundary(params, rng)
        return CaseSpec(index, kind, params, spec.targets, spec.expected)
    v, w = _vehicle(rng, params)
    R = v / w
    start = _start(rng)
    expected = math.nan
    if kind == "pose":
        d, a = rng.uniform(0.0, 6.0), rng.uniform(-math.pi, math.pi)
        target = np.r_[_to_global(start, d * math.cos(a), d * math.sin(a), R),
                       rng.uniform(-math.pi, math.pi)]
    elif kind == "reach_boundary":
        while True:
            T = rng.uniform(0.3, 12.0) / w
            a = rng.uniform(-math.pi, math.pi)
            ray = v * T * np.array([math.cos(a), math.sin(a)])

            def excess(s, start=start, ray=ray, T=T):
                return cf_point(start, start[:2] + s[:, None] * ray, R).length / v - T

            found = next((s for s in _bisect_crossing(excess, rng)
                          if abs(excess(np.array([s]))[0]) <= _CONTINUITY_TOL * T), None)
            if found is not None:
                break
        target = start[:2] + found * ray
        expected = float(T)
    else:
        target = _to_global(start, *_local_point(rng, kind), R)
    return CaseSpec(index, kind, params, (_target("vehicle", v, w, start, target),), expected)
