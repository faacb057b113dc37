"""Every Dubins word's path to a point, a pose or a disk, optimal or not: the multi-start seeds.

:mod:`reach.dubins`' shortest paths keep only the shortest word; the seeds need each word's
own path (LS, RS, LR, RL to a point; LSL, LSR, RSL, RSR, RLR, LRL to a pose; both roots of
the CC and CCC words): the closed form's own candidates, :func:`reach.dubins.point_words`
and :func:`reach.dubins.pose_words`, those that reach the target.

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

from reach.dubins import DubinsPath, point_words, pose_words, solve_to_disk
from reach.dubins.kernels import mod2pi

__all__ = ["Seed", "disk_seeds", "first_entry", "point_seeds", "pose_seeds"]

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


def _seeds(target, candidates) -> list[Seed]:
    """The feasible candidates whose path reaches ``target`` (a word whose geometry
    degenerated at a bound, within the closed form's tolerances, is left out)."""
    tgt = np.asarray(target, float)
    out = []
    for cand in candidates:
        path = cand.path
        if path is None:
            continue
        radius, start = path.radius, path.start
        scale = max(1.0, float(np.hypot(tgt[0] - start[0], tgt[1] - start[1])) / radius)
        end = np.asarray(path.at(path.length))
        miss = math.hypot(end[0] - tgt[0], end[1] - tgt[1]) / radius
        if len(tgt) == 3:
            miss = max(miss, abs(math.sin(0.5 * (end[2] - tgt[2]))))
        if miss <= 1e-6 * scale:
            out.append(Seed(cand.label, path))
    return out


def point_seeds(start: ArrayLike, point: ArrayLike, radius: float) -> list[Seed]:
    """Paths of every feasible point word (LS, RS, LR+-, RL+-) from ``start`` to ``point``.

    Parameters
    ----------
    start, point, radius
        As :func:`reach.dubins.point_words`.

    Returns
    -------
    list of Seed
        One per feasible word and root, in the order of
        :data:`reach.dubins.POINT_CANDIDATES` (a word whose geometry degenerates is left
        out).
    """
    return _seeds(point, point_words(start, point, radius))


def pose_seeds(start: ArrayLike, goal: ArrayLike, radius: float) -> list[Seed]:
    """Paths of every feasible pose word (CSC and both roots of CCC) to the pose ``goal``.

    Parameters
    ----------
    start, goal, radius
        As :func:`reach.dubins.pose_words`.

    Returns
    -------
    list of Seed
        One per feasible word and root, in the order of :data:`reach.dubins.POSE_CANDIDATES`
        (a word whose geometry degenerates is left out).
    """
    return _seeds(goal, pose_words(start, goal, radius))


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
    th = mod2pi(a - w - phi0) if sg > 0 else mod2pi(phi0 - a - w)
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
