"""Free final heading: length_to_point equals the minimum over final headings of length_to_pose.

The minimum over headings is found independently of the point solver: a dense grid of 721
headings, then ``scipy.optimize.minimize_scalar`` (bounded) around every grid local minimum
close to the grid minimum. Seeded random points of every kind (local frame of the start,
in radii; then placed at a random global start):

far; inside the left turning circle; inside the right one; within 1e-3 R of either circle
(both sides); behind the vehicle; the thin cusp between the two circles next to the start
(outside both, |y| < x^2 / 2R); anywhere within 4R.

Both directions are checked: free <= min + 1e-9 R (the point solver is never worse than a
heading) and free >= min - 1e-7 R (the minimizer's resolution), and the arrival heading it
reports gives a pose length equal to the free length (1e-9 R).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

import reach.dubins as D

N_GRID = 721
N_PER_KIND = 30


def _local_points(kind: str, rng: np.random.Generator, n: int) -> np.ndarray:
    """Points in the start's frame, unit radius."""
    if kind == "far":
        r, a = rng.uniform(5, 50, n), rng.uniform(-math.pi, math.pi, n)
        return np.column_stack([r * np.cos(a), r * np.sin(a)])
    if kind in ("inside_left", "inside_right"):
        cy = 1.0 if kind == "inside_left" else -1.0
        r, a = 0.999 * np.sqrt(rng.uniform(0, 1, n)), rng.uniform(-math.pi, math.pi, n)
        return np.column_stack([r * np.cos(a), cy + r * np.sin(a)])
    if kind == "near_circles":
        cy = rng.choice([-1.0, 1.0], n)
        r, a = 1.0 + rng.uniform(-1e-3, 1e-3, n), rng.uniform(-math.pi, math.pi, n)
        return np.column_stack([r * np.cos(a), cy + r * np.sin(a)])
    if kind == "behind":
        return np.column_stack([rng.uniform(-3, -0.01, n), rng.uniform(-2.5, 2.5, n)])
    if kind == "cusp":
        x = rng.uniform(-0.2, 0.2, n)
        return np.column_stack([x, rng.uniform(-1, 1, n) * (1 - np.sqrt(1 - x * x))])
    if kind == "tiny":  # 1e-9..1e-2 radii from the start, off the cusps ahead and behind
        r = 10 ** rng.uniform(-9, -2, n)
        a = rng.choice([-1.0, 1.0], n) * rng.uniform(0.1, math.pi - 0.1, n)
        return np.column_stack([r * np.cos(a), r * np.sin(a)])
    if kind == "within_4R":
        r, a = 4 * np.sqrt(rng.uniform(0, 1, n)), rng.uniform(-math.pi, math.pi, n)
        return np.column_stack([r * np.cos(a), r * np.sin(a)])
    raise ValueError(kind)


KINDS = ("far", "inside_left", "inside_right", "near_circles", "behind", "cusp", "within_4R",
         "tiny")


def _cases(kind: str, seed: int):
    rng = np.random.default_rng(seed)
    n = N_PER_KIND
    local = _local_points(kind, rng, n)
    R = rng.choice([0.5, 1.0, 2.5], n)
    start = np.column_stack(
        [rng.uniform(-20, 20, n), rng.uniform(-20, 20, n), rng.uniform(-math.pi, math.pi, n)]
    )
    c, s = np.cos(start[:, 2]), np.sin(start[:, 2])
    pts = np.column_stack(
        [
            start[:, 0] + R * (c * local[:, 0] - s * local[:, 1]),
            start[:, 1] + R * (s * local[:, 0] + c * local[:, 1]),
        ]
    )
    return start, pts, R, local


def min_over_headings(start, point, R):
    """Minimum over final headings of the pose length: grid, then bounded Brent."""
    grid = np.linspace(-math.pi, math.pi, N_GRID)
    goals = np.column_stack([np.broadcast_to(point, (N_GRID, 2)), grid])
    vals = D.length_to_pose(start, goals, R)
    best = float(vals.min())
    dh = grid[1] - grid[0]
    prev, nxt = np.roll(vals, 1), np.roll(vals, -1)
    cand = np.nonzero((vals <= prev) & (vals <= nxt) & (vals <= best + 0.05 * R))[0]
    cand = cand[np.argsort(vals[cand])][:6]

    def f(h):
        return float(D.length_to_pose(start, (point[0], point[1], h), R))

    for i in cand:
        res = minimize_scalar(
            f,
            bounds=(grid[i] - dh, grid[i] + dh),
            method="bounded",
            options={"xatol": 1e-11, "maxiter": 200},
        )
        best = min(best, float(res.fun))
    return best


@pytest.mark.parametrize("kind", KINDS)
def test_free_heading_is_min_over_headings(kind):
    start, pts, R, local = _cases(kind, seed=1000 + KINDS.index(kind))
    if kind.startswith("inside"):
        cy = 1.0 if kind == "inside_left" else -1.0
        assert np.all(np.hypot(local[:, 0], local[:, 1] - cy) < 1)
    if kind == "cusp":
        assert np.all(np.hypot(local[:, 0], np.abs(local[:, 1]) - 1) >= 1)
    L, h = D.length_to_point(start, pts, R)
    for i in range(len(R)):
        m = min_over_headings(start[i], pts[i], R[i])
        ctx = f"kind={kind} start={start[i]!r} point={pts[i]!r} R={R[i]} local={local[i]}"
        assert L[i] <= m + 1e-9 * R[i], f"free {L[i]!r} > min over headings {m!r}; {ctx}"
        assert L[i] >= m - 1e-7 * R[i], f"free {L[i]!r} < min over headings {m!r}; {ctx}"


@pytest.mark.parametrize("kind", KINDS)
def test_arrival_heading_realises_free_length(kind):
    """The pose (point, final_heading) has exactly the free length, and the path ends there."""
    start, pts, R, _ = _cases(kind, seed=2000 + KINDS.index(kind))
    L, h = D.length_to_point(start, pts, R)
    assert np.all((h >= -math.pi) & (h < math.pi))
    Lpose = D.length_to_pose(start, np.column_stack([pts, h]), R)
    assert np.all(np.abs(Lpose - L) <= 1e-9 * R), np.max(np.abs(Lpose - L) / R)
    for i in range(len(R)):
        p = D.path_to_point(start[i], pts[i], R[i])
        assert abs(p.length - L[i]) <= 1e-12 * R[i]
        x, y, psi = p.end
        assert math.hypot(x - pts[i, 0], y - pts[i, 1]) <= 1e-9 * R[i]
        assert abs(math.remainder(psi - h[i], 2 * math.pi)) <= 1e-9


def test_words_by_region():
    """Outside both circles the optimum is CS; strictly inside one it is CC, second arc > pi.

    (Bui, Soueres, Boissonnat & Laumond 1994.) Points within 1e-6 of a circle are skipped.
    """
    rng = np.random.default_rng(3000)
    local = np.column_stack([rng.uniform(-4, 4, 4000), rng.uniform(-4, 4, 4000)])
    dl = np.hypot(local[:, 0], local[:, 1] - 1)
    dr = np.hypot(local[:, 0], local[:, 1] + 1)
    keep = (np.abs(dl - 1) > 1e-6) & (np.abs(dr - 1) > 1e-6)
    local = local[keep]
    sol = D.solve_to_point(np.zeros(3), local, 1.0)
    inside = (dl[keep] < 1) | (dr[keep] < 1)
    words = np.asarray(D.POINT_WORDS)[sol.word]
    assert np.all(np.isin(words[~inside], ["LS", "RS"]))
    assert np.all(np.isin(words[inside], ["LR", "RL"]))
    assert np.all(sol.segments[inside, 1] > math.pi)
    # a point inside the left circle is reached by RL (right first), inside the right by LR
    assert np.all(words[dl[keep] < 1] == "RL")
    assert np.all(words[dr[keep] < 1] == "LR")
