"""Path certificates: the margin by which a defender misses an intruder's trajectory.

The intruder follows a path x_A(u), u in [0, S] (arc length, length units), at constant speed
``speed_A``, starting at time ``t_offset``; it is at x_A(u) at time t(u) = t_offset + u /
speed_A. The defender starts at xi_D at time 0 and reaches a point x no earlier than t_D(x),
its free-heading minimum time (any time field with the call shape of
:class:`reach.dubins.DubinsTimeField`). The certificate is

    margin = inf over u in [0, S] of  m(u) = t_D(x_A(u)) - t(u).

A positive margin proves that no defender strategy, whatever it knows, is ever at the
intruder's position at the same time: the intruder on this path cannot be captured (point
capture). Frame: whatever frame the path and xi_D share (global, or the head-on local frame).

The infimum is computed exactly along the path, not from samples: samples every ``step``
locate the candidates, each candidate bracket is refined by bounded scalar minimization, and
the jumps of t_D (across arcs of the defender's turning circles, where its shortest path
changes from CS to CC) are located by bisection, the lower one-sided limit being kept.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize_scalar

from reach.dubins import TimeField

__all__ = [
    "Margin",
    "PathLike",
    "margin_profile",
    "path_margin",
]

JUMP_TOL = 1e-7
"""Smallest change of m across a located discontinuity (time units) that counts as a jump."""


class PathLike(Protocol):
    """What :func:`path_margin` needs of a path: its length and exact configurations."""

    @property
    def length(self) -> float: ...

    def at(self, s: ArrayLike) -> NDArray[np.float64]: ...


@dataclass(frozen=True, kw_only=True)
class Margin:
    """The certificate of one intruder path against one defender.

    Attributes
    ----------
    value : float
        inf over u of t_D(x_A(u)) - (t_offset + u / speed_A) (time units); > 0 proves the
        defender can never be at the intruder's position at the same time.
    arc_length : float
        u* where the infimum is attained (length), or the location of the jump of t_D
        whose lower one-sided limit it is.
    point : tuple of float
        x_A(u*) (frame of the path).
    time : float
        The intruder's time there, t_offset + u* / speed_A.
    t_D : float
        The defender's minimum time there (the lower one-sided value at a jump).
    at_jump : bool
        True when the infimum is a one-sided limit at a discontinuity of t_D.
    at_end : bool
        True when u* is the end of the path (the margin is that of the end point).
    path_length : float
        S (length).
    step : float
        Sampling step used to locate candidates (length).
    n_refined : int
        Candidate brackets refined by bounded minimization.
    jumps : tuple of float
        Arc lengths of the located discontinuities of t_D along the path.
    """

    value: float
    arc_length: float
    point: tuple[float, float]
    time: float
    t_D: float
    at_jump: bool
    at_end: bool
    path_length: float
    step: float
    n_refined: int
    jumps: tuple[float, ...] = ()

    def __repr__(self) -> str:
        x, y = self.point
        where = " (at a jump of t_D)" if self.at_jump else (" (at the end)" if self.at_end
                                                            else "")
        return (f"Margin(value={self.value:.6g} at u={self.arc_length:.6g}{where}, point=("
                f"{x:.6g}, {y:.6g}), t={self.time:.6g}, t_D={self.t_D:.6g}, "
                f"{len(self.jumps)} jumps)")

    @property
    def positive(self) -> bool:
        return self.value > 0.0


def _breakpoints(path) -> NDArray[np.float64]:
    segs = getattr(path, "segments", None)
    if segs is None:
        return np.empty(0)
    return np.cumsum(np.asarray(segs, float))


def margin_profile(
    path: PathLike,
    speed_A: float,
    t_D_field: TimeField,
    xi_D: tuple[float, float, float],
    u: ArrayLike,
    t_offset: float = 0.0,
) -> NDArray[np.float64]:
    """m(u) = t_D(x_A(u)) - (t_offset + u / speed_A) at arc lengths ``u`` (batched).

    Parameters
    ----------
    path : DubinsPath, CurvaturePath or any :class:`PathLike`
        The intruder's path, arc-length parametrized (length units).
    speed_A : float
        The intruder's speed (length / time), > 0.
    t_D_field : TimeField
        The defender's free-heading time field.
    xi_D : tuple of float
        The defender's configuration at time 0 (same frame as the path).
    u : array_like
        Arc lengths along the path (length), any shape.
    t_offset : float
        The intruder's time at u = 0 (time units).

    Returns
    -------
    ndarray
        The margin m(u) (time), shape of ``u``; > 0 where the intruder arrives first.

    See Also
    --------
    reach.certify.path_margin : The smallest margin along the whole path.

    Examples
    --------
    >>> import math
    >>> from reach.certify import margin_profile
    >>> from reach.dubins import DubinsTimeField, path_to_point
    >>> path = path_to_point((11.0, 0.0, math.pi), (9.5, 3.0), 1.0 / 1.875)
    >>> m = margin_profile(path, 0.8, DubinsTimeField(1.0, 0.5), (8.0, 0.0, 0.0), [0.0, 1.0])
    >>> m.round(4).tolist()
    [3.0, 1.2291]
    """
    u = np.asarray(u, dtype=float)
    pts = path.at(u)[..., :2]
    tD, _ = t_D_field(xi_D, pts)
    return tD - (t_offset + u / speed_A)


def path_margin(
    path: PathLike,
    speed_A: float,
    t_D_field: TimeField,
    xi_D: tuple[float, float, float],
    t_offset: float = 0.0,
    *,
    step: float | None = None,
    tol: float = 1e-10,
) -> Margin:
    """The certificate margin of ``path`` (module docstring), exact along the path.

    Parameters
    ----------
    path : DubinsPath, CurvaturePath or any :class:`PathLike`
        The intruder's path, arc-length parametrized (length units).
    speed_A : float
        The intruder's speed (length / time), > 0.
    t_D_field : TimeField
        The defender's free-heading time field; needs ``__call__`` and ``at_point``.
    xi_D : tuple of float
        The defender's configuration at time 0 (same frame as the path).
    t_offset : float
        The intruder's time at u = 0 (time units).
    step : float, optional
        Sampling step (length). Default: min(R_D, S) / 200, at least S / 200000.
    tol : float
        Accuracy of the minimizer u* (length).

    Returns
    -------
    Margin

    See Also
    --------
    reach.certify.margin_profile : The margin at chosen arc lengths.
    reach.certify.breach_search : The search for the path with the best margin.

    Notes
    -----
    m is Lipschitz with constant at most L = |grad t_D| + 1 / speed_A between the jumps of
    t_D; where the defender's shortest path is CS, |grad t_D| = 1 / v_D. Every sample within
    L_s * step of the smallest sample, L_s = 2 / v_D + 1 / speed_A, has its two-sample
    bracket refined by bounded Brent minimization; a consecutive pair whose difference
    exceeds L_s * step is bisected (to ~1e-13 relative) for a discontinuity, and both
    one-sided values of a jump are kept. The result is the smallest of all values evaluated,
    so it is exact (to ``tol`` in u) whenever m is unimodal at the scale of ``step`` between
    jumps.

    Examples
    --------
    >>> import math
    >>> from reach.certify import path_margin
    >>> from reach.dubins import DubinsTimeField, path_to_point
    >>> path = path_to_point((11.0, 0.0, math.pi), (9.5, 3.0), 1.0 / 1.875)
    >>> m = path_margin(path, 0.8, DubinsTimeField(1.0, 0.5), (8.0, 0.0, 0.0))
    >>> m.value > 0  # positive: no defender strategy meets the intruder on this path
    True
    """
    if not (math.isfinite(speed_A) and speed_A > 0):
        raise ValueError(f"speed_A must be > 0 and finite, got {speed_A}")
    S = float(path.length)
    if step is None:
        step = max(min(t_D_field.radius, S) / 200.0, S / 200_000.0)
        if step == 0.0:  # a path of length 0 (it starts on the target): one sample, u = 0
            step = 1.0
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f"step must be > 0 and finite, got {step}")
    xi_D = tuple(float(v) for v in xi_D)
    n = max(int(math.ceil(S / step)), 1)
    u = np.unique(np.concatenate([np.linspace(0.0, S, n + 1), _breakpoints(path)]))
    u = u[(u >= 0.0) & (u <= S)]
    g = margin_profile(path, speed_A, t_D_field, xi_D, u, t_offset)

    best = {"v": math.inf, "u": 0.0, "jump": False}

    def m(ui: float) -> float:
        x, y = path.at(np.array([ui]))[0, :2]
        v = t_D_field.at_point(xi_D, float(x), float(y))[0] - (t_offset + ui / speed_A)
        if v < best["v"]:
            best.update(v=v, u=ui, jump=False)
        return v

    k0 = int(np.argmin(g))
    best.update(v=float(g[k0]), u=float(u[k0]))
    L = 2.0 / t_D_field.speed + 1.0 / speed_A
    # discontinuities: consecutive samples farther apart than the Lipschitz bound allows
    jumps = []
    dg = np.abs(np.diff(g))
    du = np.diff(u)
    for k in np.flatnonzero(dg > L * du + JUMP_TOL):
        a, b = float(u[k]), float(u[k + 1])
        ga, gb = float(g[k]), float(g[k + 1])
        while b - a > 1e-13 * max(1.0, S):
            c = 0.5 * (a + b)
            gc = m(c)
            # keep the half whose change is the larger relative to its length bound
            if abs(gc - ga) - L * (c - a) >= abs(gb - gc) - L * (b - c):
                b, gb = c, gc
            else:
                a, ga = c, gc
        if abs(gb - ga) > JUMP_TOL:
            jumps.append(0.5 * (a + b))
            lo = min(ga, gb)
            if lo <= best["v"]:
                best.update(v=lo, u=a if ga <= gb else b, jump=True)
    # local refinement of every candidate bracket
    gmin = float(g.min())
    cand = np.flatnonzero(g <= gmin + L * step)
    n_ref = 0
    for k in cand:
        a = float(u[max(k - 1, 0)])
        b = float(u[min(k + 1, len(u) - 1)])
        if b <= a:
            continue
        n_ref += 1
        minimize_scalar(m, bounds=(a, b), method="bounded", options={"xatol": tol})
    m(S)  # the end point itself
    us = best["u"]
    x, y = path.at(np.array([us]))[0, :2]
    tA = t_offset + us / speed_A
    return Margin(
        value=float(best["v"]),
        arc_length=float(us),
        point=(float(x), float(y)),
        time=float(tA),
        t_D=float(best["v"] + tA),
        at_jump=bool(best["jump"]),
        at_end=bool(abs(us - S) <= max(tol, 1e-12 * S)),
        path_length=S,
        step=float(step),
        n_refined=n_ref,
        jumps=tuple(float(j) for j in jumps),
    )
