"""Every Dubins word's path to a point, a pose or a disk, optimal or not: the multi-start seeds.

:mod:`reach.dubins` returns only the shortest word; the seeds need each word's own geometry
(LS, RS, LR, RL to a point; LSL, LSR, RSL, RSR, RLR, LRL to a pose; both roots of the CC and
CCC words). The formulas are those of the closed form, evaluated word by word in plain
Python at unit radius in the start's local frame (start at the origin heading along +x),
then returned as :class:`reach.dubins.DubinsPath` objects in the global frame.

A disk target (the closed disk of radius eps about a point, heading free) is seeded by the
paths of every point word to its centre and to the closed form's arrival point
(:func:`reach.dubins.solve_to_disk`, ``hit``), each cut at its first entry into the disk
(:func:`disk_seeds`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from reach.dubins import DubinsPath, solve_to_disk

__all__ = ["Seed", "disk_seeds", "first_entry", "point_seeds", "pose_seeds"]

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


def first_entry(path: DubinsPath, centre: ArrayLike, eps: float) -> DubinsPath:
    """``path`` cut at its first point within ``eps`` of ``centre`` (the whole path if none).

    Each segment is intersected with the circle |q - centre| = eps in closed form: a
    straight by the quadratic in its arc length, an arc by the angle interval of its
    circle inside the disk.

    Parameters
    ----------
    path : DubinsPath
        Any path (global frame, length units).
    centre : array_like, shape (2,)
        Disk centre, global frame.
    eps : float
        Disk radius (length), >= 0.

    Returns
    -------
    DubinsPath
        The same word, its segments cut (a segment after the entry has length 0).
    """
    P = np.asarray(centre, float)
    R = path.radius
    starts = path.at(np.concatenate([[0.0], np.cumsum(path.segments)[:-1]]))
    segs = list(path.segments)
    for i, (letter, ell) in enumerate(zip(path.word, path.segments, strict=True)):
        x, y, psi = (float(v) for v in starts[i])
        t = _segment_entry(letter, x, y, psi, ell, R, P, float(eps))
        if t is not None:
            segs[i] = t
            segs[i + 1:] = [0.0] * (len(segs) - i - 1)
            break
    return DubinsPath(path.start, R, path.word, tuple(segs))


def _segment_entry(letter, x, y, psi, ell, R, P, eps) -> float | None:
    """Arc length in [0, ell] of the first point of one segment within eps of P, or None."""
    dx, dy = x - P[0], y - P[1]
    c = dx * dx + dy * dy - eps * eps
    if c <= 0.0:
        return 0.0
    if letter == "S":
        b = -(dx * math.cos(psi) + dy * math.sin(psi))  # |q0 + t u - P|^2 = t^2 - 2bt + c
        disc = b * b - c
        if disc < 0.0 or b <= 0.0:
            return None
        t = b - math.sqrt(disc)
        return t if t <= ell else None
    sg = 1.0 if letter == "L" else -1.0
    cx, cy = x - sg * R * math.sin(psi), y + sg * R * math.cos(psi)  # the arc's centre
    rho = math.hypot(cx - P[0], cy - P[1])
    if rho == 0.0:
        return None  # P at the arc's centre and the start outside the disk: never inside
    k = (R * R + rho * rho - eps * eps) / (2.0 * R * rho)  # inside where cos(phi - a) >= k
    if k > 1.0:
        return None
    a = math.atan2(P[1] - cy, P[0] - cx)
    phi0 = math.atan2(y - cy, x - cx)
    w = math.acos(max(k, -1.0))
    th = _mod2pi(a - w - phi0) if sg > 0 else _mod2pi(phi0 - a - w)
    return R * th if R * th <= ell else None


def disk_seeds(start: ArrayLike, point: ArrayLike, eps: float, radius: float) -> list[Seed]:
    """Seeds into the closed disk of radius ``eps`` about ``point`` (heading free).

    Every point word's path to the centre (labels as :func:`point_seeds`) and the closed
    form's own path, the shortest point word to its arrival point on the circle
    (:func:`reach.dubins.solve_to_disk`, ``hit``; label with ``@hit``, e.g. ``"LR+@hit"``),
    each cut at its first entry into the disk (:func:`first_entry`); a path equal to an
    earlier one (same word, segments within 1e-9 radii) is left out.

    Parameters
    ----------
    start : array_like, shape (3,)
        Start configuration (x, y, heading), global frame, outside the disk.
    point : array_like, shape (2,)
        Disk centre, global frame.
    eps : float
        Disk radius (length), >= 0.
    radius : float
        Turning radius (length).

    Returns
    -------
    list of Seed
        The cut paths, each ending on the circle (or at the centre when eps = 0).
    """
    P = np.asarray(point, float)
    hit = solve_to_disk(np.asarray(start, float), P, radius, eps).hit
    to_hit = point_seeds(start, hit, radius)
    closed = min(to_hit, key=lambda sd: sd.path.length, default=None)
    out: list[Seed] = []
    for sd in [*point_seeds(start, P, radius), *([] if closed is None else [closed])]:
        cut = first_entry(sd.path, P, eps)
        if not any(o.path.word == cut.word and np.allclose(
                o.path.segments, cut.segments, rtol=0.0, atol=1e-9 * radius) for o in out):
            out.append(Seed(sd.label + ("@hit" if sd is closed else ""), cut))
    return out
