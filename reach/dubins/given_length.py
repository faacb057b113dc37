"""Dubins paths of a prescribed length (a vehicle that cannot stop, arriving on time).

A Dubins vehicle that is early cannot wait. :func:`path_of_length` builds a path from a start
to a goal pose whose length is exactly the requested one: whole loiter circles, then a
loiter arc of angle alpha on a turning circle, then the shortest path from there, with alpha
found by bracketing g(alpha) = alpha R + L(alpha) - remaining. The shortest length L(alpha)
jumps in alpha, so every bracket is checked: a sign change that is a jump is skipped, and
the other loiter direction and a straight-first family are tried. Frame: global.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from reach.dubins import kernels as K
from reach.dubins.angles import wrap_to_pi
from reach.dubins.jit import compiled
from reach.dubins.path import DubinsPath
from reach.dubins.shortest import path_to_pose
from reach.params import check_positive_finite

__all__ = ["LengthPathResult", "path_of_length"]

TWO_PI = 2.0 * math.pi
N_SCAN = 256  # prefix lengths sampled to bracket the exact length (bisection refines)


@dataclass(frozen=True)
class LengthPathResult:
    """A path of prescribed length, or why none was found.

    Attributes
    ----------
    path : DubinsPath or None
        The path (global frame, length units); None when no family gives the length.
    error : float
        |path.length - length| (length units); NaN when no path.
    family : str
        The construction that worked: "shortest", "loiter-L", "loiter-R" or "straight"
        ("" when none did).
    message : str
        Why no path was found ("" on success).
    """

    path: DubinsPath | None
    error: float
    family: str
    message: str = ""

    @property
    def success(self) -> bool:
        return self.path is not None


@compiled
def _prefix_gap(x, y, psi, k, m, R, gx, gy, gpsi, target):
    """m + L(state after a prefix of length m of kind k (+1 L, -1 R, 0 S), goal) - target."""
    x1, y1, p1 = K.advance(x, y, psi, k, m, R)
    return m + K.pose_length(x1, y1, p1, R, gx, gy, gpsi) - target


@compiled
def _bisect_prefix(x, y, psi, k, a, b, R, gx, gy, gpsi, target, n_iter):
    """Bisection of _prefix_gap on [a, b] (negative at a, non-negative at b); returns b."""
    for _ in range(n_iter):
        m = 0.5 * (a + b)
        if _prefix_gap(x, y, psi, k, m, R, gx, gy, gpsi, target) < 0:
            a = m
        else:
            b = m
    return b


@compiled
def _scan_prefix_gaps(x, y, psi, k, amounts, R, gx, gy, gpsi, target, out):
    """_prefix_gap at every prefix length in ``amounts`` (the bracketing scan)."""
    for i in range(amounts.shape[0]):
        out[i] = _prefix_gap(x, y, psi, k, amounts[i], R, gx, gy, gpsi, target)


def _shortest(start, goal, radius) -> DubinsPath:
    """path_to_pose without its input checks (the caller's inputs are validated floats)."""
    _, w, t, p, q = K.pose_solve(*start, radius, *goal)
    return DubinsPath(start, radius, K.POSE_WORDS[w], (t, p, q))


def _ends_on(path: DubinsPath, goal, tol: float) -> bool:
    x, y, psi = path.end
    scale = max(1.0, path.length, abs(goal[0]), abs(goal[1]))
    return (math.hypot(x - goal[0], y - goal[1]) <= tol * scale
            and abs(wrap_to_pi(psi - goal[2])) <= tol * scale / path.radius)


def path_of_length(
    start: ArrayLike, goal: ArrayLike, radius: float, length: float, tol: float = 1e-9
) -> LengthPathResult:
    """A path from ``start`` to the pose ``goal`` of exactly ``length`` (to ``tol``).

    Families tried in turn: a loiter arc on the left (then right) turning circle of any
    length (whole loops included, which return to the start), then the shortest path; a
    straight prefix of up to the whole extra length, then the shortest path. Every
    candidate is checked by exact integration to end on the goal with the length asked.

    Parameters
    ----------
    start, goal : array_like, shape (3,)
        Configurations (x, y, heading), global frame.
    radius : float
        Turning radius (length), > 0.
    length : float
        Required path length (length); must be >= the shortest length.

    Returns
    -------
    LengthPathResult
        With ``path`` None and a message when no family gives the length (some lengths
        just above the shortest are infeasible for a Dubins vehicle).

    See Also
    --------
    reach.dubins.path_to_pose : The shortest path to the pose.

    Examples
    --------
    >>> from reach.dubins import path_of_length, path_to_pose
    >>> shortest = path_to_pose((0.0, 0.0, 0.0), (4.0, 0.0, 0.0), 1.0)
    >>> shortest.length
    4.0
    >>> res = path_of_length((0.0, 0.0, 0.0), (4.0, 0.0, 0.0), 1.0, 8.0)
    >>> res.path.word, round(res.path.length, 9), res.family
    ('LRSL', 8.0, 'loiter-L')
    """
    radius = check_positive_finite("radius", radius)
    if not math.isfinite(length):
        raise ValueError(f"length must be finite, got {length}")
    start = tuple(float(v) for v in np.asarray(start, float))
    goal = tuple(float(v) for v in np.asarray(goal, float))
    shortest = path_to_pose(start, goal, radius)
    extra = length - shortest.length
    if extra < -tol:
        return LengthPathResult(None, math.nan, "",
                                f"length {length} is below the shortest {shortest.length}")
    if extra <= tol:
        return LengthPathResult(shortest, abs(extra), "shortest")
    circle = TWO_PI * radius
    loops = math.floor(extra / circle)
    rem = extra - loops * circle
    for kind in ("L", "R", "S"):
        if kind == "S":
            base, span = 0.0, extra  # one straight prefix, no loops
        else:
            base, span = loops * circle, circle  # whole loops, then an arc of up to one more
            if rem <= tol:
                p = DubinsPath(start, radius, kind + shortest.word,
                               (base,) + shortest.segments)
                if _ends_on(p, goal, 1e-8):
                    return LengthPathResult(p, abs(p.length - length), f"loiter-{kind}")
        amounts = base + np.linspace(0.0, span, N_SCAN + 1)
        code = {"L": 1, "R": -1, "S": 0}[kind]
        g = np.empty(N_SCAN + 1)
        _scan_prefix_gaps(*start, code, amounts, radius, *goal, length, g)
        for k in np.flatnonzero((g[:-1] < 0) & (g[1:] >= 0)):
            s_ = _bisect_prefix(*start, code, amounts[k], amounts[k + 1], radius, *goal,
                                length, 80)
            mid = tuple(float(v) for v in K.advance(*start, code, s_, radius))
            tail = _shortest(mid, goal, radius)
            p = DubinsPath(start, radius, kind + tail.word, (float(s_),) + tail.segments)
            err = abs(p.length - length)
            if err <= tol * max(1.0, length) and _ends_on(p, goal, 1e-8):
                return LengthPathResult(p, err, f"loiter-{kind}" if kind != "S" else "straight")
    return LengthPathResult(None, math.nan, "", "no loiter or straight prefix gives the length")
