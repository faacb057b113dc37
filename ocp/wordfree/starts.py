"""Generic starts of the word-free search, in the start frame (lengths in turning radii).

A start is a guess (L, k, states): the length, the N curvatures and the N + 1 node states,
built without any knowledge of Dubins words: a straight line, a left and a right loop,
random smooth curves and random smooth curvature profiles, each aimed at a point of the
target. For a capture disk the target is every point of the disk, so the starts aim at its
centre and at points of its rim (``rim_point``): a start aimed only at the centre
ends eps inside the disk, and IPOPT's first steps, pulled by the objective alone, cut the
length to its lower bound max(dist - eps, 0), where such starts end "locally infeasible"
(``validate`` pins such a case). Also the exact upsampling of a coarse solution and the
search's mesh and length bounds.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from .nlp import replay

__all__: list[str] = []


def blend(states: NDArray, tgt: NDArray) -> NDArray:
    """Shift the states linearly in the node index so that the last one is on the target
    position; the guess then meets the terminal condition, with small defects."""
    frac = np.linspace(0.0, 1.0, len(states))[:, None]
    out = states.copy()
    out[:, :2] += frac * (tgt[:2] - states[-1, :2])
    return out


def guess_straight(n: int, tgt: NDArray):
    """Straight line to the target, the heading turning evenly from 0 to the bearing."""
    dist = math.hypot(tgt[0], tgt[1])
    bearing = math.atan2(tgt[1], tgt[0]) if dist > 0 else 0.0
    L = dist + abs(bearing) + 1e-3
    frac = np.linspace(0.0, 1.0, n + 1)
    states = np.column_stack([frac * tgt[0], frac * tgt[1], frac * bearing])
    return L, np.full(n, np.clip(bearing / L, -1.0, 1.0)), states


def guess_loop(n: int, tgt: NDArray, sign: float):
    """A full turn at curvature ``sign`` (+1 left, -1 right), then straight. L = dist + 2 pi;
    the states are integrated exactly, then blended onto the target."""
    L = math.hypot(tgt[0], tgt[1]) + 2.0 * math.pi
    n_turn = max(1, round(n * 2.0 * math.pi / L))
    k = np.zeros(n)
    k[:n_turn] = sign * min(1.0, 2.0 * math.pi / (n_turn * L / n))
    return L, k, blend(replay(L, k), tgt)


def guess_profile(n: int, tgt: NDArray, rng: np.random.Generator):
    """Random smooth curvature profile: an offset plus three low-frequency sines of the
    normalised arc length, times 1.5, clipped to [-1, 1]. L = dist plus the profile's
    turning over a length of dist + pi. The states are integrated exactly, then blended
    onto the target."""
    dist = math.hypot(tgt[0], tgt[1])
    s = (np.arange(n) + 0.5) / n
    amp = rng.uniform(-1.0, 1.0, 3) / np.arange(1, 4)
    phase = rng.uniform(0.0, 2.0 * math.pi, 3)
    prof = rng.uniform(-0.5, 0.5) + sum(amp[m] * np.sin((m + 1) * math.pi * s + phase[m])
                                        for m in range(3))
    k = np.clip(1.5 * prof, -1.0, 1.0)
    L = dist + float(np.mean(np.abs(k))) * (dist + math.pi) + 0.1
    return L, k, blend(replay(L, k), tgt)


def guess_curve(n: int, tgt: NDArray, rng: np.random.Generator):
    """Random smooth curve through the target: the cubic Hermite curve from the start
    (heading 0) to the target. Its final heading is the goal heading for a pose and uniform
    random for a point, and its handle lengths are uniform in [0.3, 3] max(dist, 1). It is
    resampled at N + 1 nodes equally spaced in arc length, with k = heading change / h
    clipped to [-1, 1]. The guess meets both boundary conditions; its defects are where the
    curve turns tighter than R."""
    dist = math.hypot(tgt[0], tgt[1])
    a0, a1 = rng.uniform(0.3, 3.0, 2) * max(dist, 1.0)
    psi_end = (math.remainder(float(tgt[2]), 2.0 * math.pi) if len(tgt) == 3
               else rng.uniform(-math.pi, math.pi))
    t = np.linspace(0.0, 1.0, 40 * n + 1)[:, None]
    m0, p1 = np.array([a0, 0.0]), np.asarray(tgt[:2], float)
    m1 = a1 * np.array([math.cos(psi_end), math.sin(psi_end)])
    pts = (t**3 - 2 * t**2 + t) * m0 + (-2 * t**3 + 3 * t**2) * p1 + (t**3 - t**2) * m1
    der = (3 * t**2 - 4 * t + 1) * m0 + (-6 * t**2 + 6 * t) * p1 + (3 * t**2 - 2 * t) * m1
    psi = np.unwrap(np.arctan2(der[:, 1], der[:, 0]))
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))])
    L = float(s[-1])
    sn = np.linspace(0.0, L, n + 1)
    states = np.column_stack([np.interp(sn, s, pts[:, 0]), np.interp(sn, s, pts[:, 1]),
                              np.interp(sn, s, psi - psi[0])])
    return L, np.clip(np.diff(states[:, 2]) / (L / n), -1.0, 1.0), states


def rim_point(centre: NDArray, e: float, angle: float) -> NDArray:
    """The point of a disk (centre, radius ``e``; start frame, radii) at ``angle`` (rad, from
    +x) from its centre, just inside its circle (0.999 e: a guess ending there meets the
    terminal inequality)."""
    return centre + 0.999 * e * np.array([math.cos(angle), math.sin(angle)])


def rim_aims(centre: NDArray, e: float, n_aims: int) -> list[NDArray]:
    """``n_aims`` points of the disk's rim (``rim_point``), evenly spaced in angle from
    the one nearest the start (the origin of the start frame)."""
    near = math.atan2(-centre[1], -centre[0])
    return [rim_point(centre, e, near + 2.0 * math.pi * j / n_aims) for j in range(n_aims)]


def upsample(L: float, k: NDArray, n: int, tgt: NDArray | None):
    """A coarse solution on ``n`` intervals. Each fine interval takes the curvature of the
    coarse interval that holds its midpoint, which gives the same path exactly when ``n`` is
    a multiple of the coarse count. The states are replayed exactly, then blended onto the
    target; ``tgt`` None (a disk) keeps them as replayed: the path already ends in the disk,
    and blending it onto the centre moves it by up to eps, which can push a coarse minimum
    at the optimum out of its basin."""
    kf = k[np.minimum(((np.arange(n) + 0.5) * len(k) / n).astype(int), len(k) - 1)]
    states = replay(L, kf)
    return L, kf, states if tgt is None else blend(states, tgt)


def coarse_count(n: int) -> int:
    """Default search mesh: the divisor of ``n`` in [10, 30] nearest 20 (and below ``n``),
    so that a coarse solution is exactly a path of the fine mesh. Without one, ``n`` itself
    (a single level)."""
    divs = [d for d in range(10, min(30, n - 1) + 1) if n % d == 0]
    return min(divs, key=lambda d: (abs(d - 20), d)) if divs else n


def random_order(n_random: int, n_curves: int) -> list[str]:
    """Random curves ("c") and profiles ("p"), interleaved."""
    out = []
    for i in range(max(n_random, n_curves)):
        out += ["c"] * (i < n_curves) + ["p"] * (i < n_random)
    return out


def length_bound(dist: float) -> float:
    """Upper bound (radii) on the shortest path to any pose at ``dist`` radii, plus 1 %: a
    path made of a turn of at most 2 pi, a straight of at most dist + 2 and a second turn of
    at most 2 pi (circle to circle, same side) always exists."""
    return 1.01 * (dist + 4.0 * math.pi + 2.0) + 1e-3
