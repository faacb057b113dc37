"""Every Dubins word's path to a point or a pose, optimal or not: the multi-start seeds.

:mod:`reach.dubins` returns only the shortest word; the seeds need each word's own geometry
(LS, RS, LR, RL to a point; LSL, LSR, RSL, RSR, RLR, LRL to a pose; both roots of the CC and
CCC words). The formulas are those of the closed form, evaluated word by word in plain
Python at unit radius in the start's local frame (start at the origin heading along +x),
then returned as :class:`reach.dubins.DubinsPath` objects in the global frame.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from reach.dubins import DubinsPath

__all__ = ["Seed", "point_seeds", "pose_seeds"]

_TWO_PI = 2.0 * math.pi
_HALF_PI = 0.5 * math.pi


@dataclass(frozen=True)
class Seed:
    """One word's path, labelled (e.g. ``"LR+"``: word LR, the ``+`` root).

    Attributes
    ----------
    label : str
        The word, with ``+`` or ``-`` naming the root of a CC or CCC word.
    path : DubinsPath
        That word's path (global frame, length units), optimal or not.
    """

    label: str
    path: DubinsPath


def _mod2pi(a: float) -> float:
    r = a - _TWO_PI * math.floor(a / _TWO_PI)
    return 0.0 if r >= _TWO_PI - 1e-10 else r


def _local(start: ArrayLike, target: ArrayLike, radius: float) -> tuple[float, float]:
    x0, y0, h0 = (float(v) for v in start)
    dx, dy = float(target[0]) - x0, float(target[1]) - y0
    c, s = math.cos(h0), math.sin(h0)
    return (c * dx + s * dy) / radius, (-s * dx + c * dy) / radius


def _point_words(x: float, y: float) -> list[tuple[str, str, tuple[float, float]]]:
    """(label, word, unit-radius segments) of every feasible word to the local point."""
    out = []
    for word, cy in (("LS", 1.0), ("RS", -1.0)):
        qy = y - cy
        r2 = x * x + qy * qy - 1.0
        if r2 < 0.0:
            continue  # the point is inside this turning circle: no tangent
        s = math.sqrt(r2)
        if cy > 0:
            t = _mod2pi(math.atan2(qy * s + x, x * s - qy))
        else:
            t = _mod2pi(-math.atan2(qy * s - x, x * s + qy))
        out.append((word, word, (t, s)))
    for word, cy in (("LR", 1.0), ("RL", -1.0)):
        qy = y - cy
        rho = math.hypot(x, qy)
        if rho < 1.0 or rho > 3.0:
            continue
        delta = math.acos(min((rho * rho + 3.0) / (4.0 * rho), 1.0))
        base = math.atan2(qy, x)
        for sgn, tag in ((-1.0, "-"), (1.0, "+")):
            a = base + sgn * delta
            c2x, c2y = 2.0 * math.cos(a), cy + 2.0 * math.sin(a)
            g = math.atan2(y - c2y, x - c2x)
            if cy > 0:
                t, u = _mod2pi(a + _HALF_PI), _mod2pi(a + math.pi - g)
            else:
                t, u = _mod2pi(_HALF_PI - a), _mod2pi(g - a - math.pi)
            out.append((word + tag, word, (t, u)))
    return out


def _pose_words(x: float, y: float, b: float) -> list[tuple[str, str, tuple[float, ...]]]:
    """(label, word, unit-radius segments) of every feasible word to the local pose."""
    sb, cb = math.sin(b), math.cos(b)
    lfx, lfy, rfx, rfy = x - sb, y + cb, x + sb, y - cb
    out = []
    vx, vy = lfx, lfy - 1.0  # LSL
    th = math.atan2(vy, vx)
    out.append(("LSL", "LSL", (_mod2pi(th), math.hypot(vx, vy), _mod2pi(b - th))))
    vx, vy = rfx, rfy + 1.0  # RSR
    th = math.atan2(vy, vx)
    out.append(("RSR", "RSR", (_mod2pi(-th), math.hypot(vx, vy), _mod2pi(th - b))))
    vx, vy = rfx, rfy - 1.0  # LSR
    d2 = vx * vx + vy * vy - 4.0
    if d2 >= 0.0:
        p = math.sqrt(d2)
        th = math.atan2(vy * p + 2.0 * vx, vx * p - 2.0 * vy)
        out.append(("LSR", "LSR", (_mod2pi(th), p, _mod2pi(th - b))))
    vx, vy = lfx, lfy + 1.0  # RSL
    d2 = vx * vx + vy * vy - 4.0
    if d2 >= 0.0:
        p = math.sqrt(d2)
        th = math.atan2(vy * p - 2.0 * vx, vx * p + 2.0 * vy)
        out.append(("RSL", "RSL", (_mod2pi(-th), p, _mod2pi(b - th))))
    for word, cy, fx, fy in (("RLR", -1.0, rfx, rfy), ("LRL", 1.0, lfx, lfy)):
        vx, vy = fx, fy - cy
        dist = math.hypot(vx, vy)
        if dist > 4.0:
            continue
        base = math.atan2(vy, vx)
        delta = math.acos(min(dist / 4.0, 1.0))
        for sgn, tag in ((-1.0, "-"), (1.0, "+")):
            a = base + sgn * delta
            c2x, c2y = 2.0 * math.cos(a), cy + 2.0 * math.sin(a)
            g = math.atan2(fy - c2y, fx - c2x)
            if word == "RLR":
                segs = (_mod2pi(_HALF_PI - a), _mod2pi(g - a - math.pi), _mod2pi(g + _HALF_PI - b))
            else:
                segs = (_mod2pi(a + _HALF_PI), _mod2pi(a + math.pi - g),
                        _mod2pi(b - g - 1.5 * math.pi))
            out.append((word + tag, word, segs))
    return out


def _seeds(start, target, radius, words) -> list[Seed]:
    start_t = tuple(float(v) for v in start)
    tgt = np.asarray(target, float)
    scale = max(1.0, float(np.hypot(tgt[0] - start_t[0], tgt[1] - start_t[1])) / radius)
    out = []
    for label, word, segs in words:
        path = DubinsPath(start_t, float(radius), word, tuple(radius * s for s in segs))
        end = np.asarray(path.at(path.length))
        miss = math.hypot(end[0] - tgt[0], end[1] - tgt[1]) / radius
        if len(tgt) == 3:
            miss = max(miss, abs(math.sin(0.5 * (end[2] - tgt[2]))))
        if miss <= 1e-6 * scale:  # drop words whose geometry degenerated at a bound
            out.append(Seed(label, path))
    return out


def point_seeds(start: ArrayLike, point: ArrayLike, radius: float) -> list[Seed]:
    """Paths of every feasible point word (LS, RS, LR+-, RL+-) from ``start`` to ``point``.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    point : array_like, shape (2,)
        Target point, global frame.
    radius : float
        Turning radius (length).

    Returns
    -------
    list of Seed
        One per feasible word and root (a word whose geometry degenerates is left out).
    """
    return _seeds(start, point, radius, _point_words(*_local(start, point, radius)))


def pose_seeds(start: ArrayLike, goal: ArrayLike, radius: float) -> list[Seed]:
    """Paths of every feasible pose word (CSC and both roots of CCC) to the pose ``goal``.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame.
    goal : array_like, shape (3,)
        Target pose (x, y, heading), global frame.
    radius : float
        Turning radius (length).

    Returns
    -------
    list of Seed
        One per feasible word and root (a word whose geometry degenerates is left out).
    """
    x, y = _local(start, goal, radius)
    return _seeds(start, goal, radius, _pose_words(x, y, float(goal[2]) - float(start[2])))
