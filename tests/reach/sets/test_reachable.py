"""Tests for reach.sets.reachable (the exact Dubins reachable-set boundary, its pieces) and
reach.sets.holonomic (the baselines).

Every check of the boundary goes through the closed-form time field (reach.dubins), which is
tested against OMPL and brute force in its own tests: boundary vertices must have t = T,
points just off the boundary must fall on the right side, and a fine grid classified by
t <= T must agree with the polylines away from a band of the boundary's resolution.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq
from scipy.spatial import cKDTree

from reach.dubins import DubinsTimeField
from reach.sets.holonomic import apollonius_circle, holonomic_disk
from reach.sets.reachable import ReachableBoundary, in_reachable_set, reachable_boundary
from reach.sets.reachable_pieces import L_FRONTS_MEET, L_HOLES_END

TWO_PI = 2.0 * math.pi

# (speed, turn_rate, T): the paper's intruder, the Fig. 3 sets (T = 5), and one case per
# regime of omega * T (arc, notch, one hole, the 2 pi transition, two holes, simple).
PAPER = [(0.8, 1.5, 5.0)]
FIG3 = [(0.9, 1.0, 5.0), (0.9, 1.5, 5.0), (0.9, 2.0, 5.0), (0.3, 1.0, 5.0), (0.6, 1.0, 5.0)]
REGIMES = [
    (1.0, 1.0, 0.4),
    (2.0, 0.5, 4.0),
    (1.3, 1.0, 3.6),
    (1.0, 2.0, 2.95),
    (0.7, 1.0, 6.1),
    (1.0, 1.0, TWO_PI),
    (1.0, 0.5, 12.8),
    (1.0, 1.0, 9.0),
    (3.0, 0.25, 60.0),
]
CASES = PAPER + FIG3 + REGIMES


def _start(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.array([*rng.uniform(-5, 5, 2), rng.uniform(-math.pi, math.pi)])


def _times(b: ReachableBoundary, pts: np.ndarray) -> np.ndarray:
    return DubinsTimeField(b.speed, b.turn_rate)(b.start, pts)[0]


def _all_edges(b: ReachableBoundary) -> tuple[np.ndarray, np.ndarray]:
    p = np.concatenate([loop.vertices for loop in b.loops])
    q = np.concatenate([np.roll(loop.vertices, -1, axis=0) for loop in b.loops])
    return p, q


def _inside_polygons(b: ReachableBoundary, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Even-odd point-in-polygon over all loops, for a grid given by its axes px, py."""
    p, q = _all_edges(b)
    out = np.zeros((len(py), len(px)), dtype=bool)
    for i, y in enumerate(py):
        cross = (p[:, 1] > y) != (q[:, 1] > y)
        x1, y1, x2, y2 = p[cross, 0], p[cross, 1], q[cross, 0], q[cross, 1]
        xi = np.sort(x1 + (y - y1) * (x2 - x1) / (y2 - y1))
        # number of crossings to the right of each point
        right = len(xi) - np.searchsorted(xi, px, side="right")
        out[i] = right % 2 == 1
    return out


def _segments_intersect(p, q, r, s):
    """Proper intersection of segments p-q with r-s (broadcast), excluding shared ends."""

    def orient(a, b, c):
        return (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (
            c[..., 0] - a[..., 0]
        )

    d1, d2 = orient(r, s, p), orient(r, s, q)
    d3, d4 = orient(p, q, r), orient(p, q, s)
    return (d1 * d2 < 0) & (d3 * d4 < 0)


# --------------------------------------------------------------------------- the level set


@pytest.mark.parametrize("speed, turn_rate, T", CASES)
def test_boundary_vertices_have_time_T(speed, turn_rate, T):
    b = reachable_boundary(_start(1), T, speed, turn_rate, n_vertices=1000)
    assert len(b.vertices) == 1000
    for loop in b.loops:
        t = _times(b, loop.vertices)
        assert loop.level_set.any()
        np.testing.assert_allclose(t[loop.level_set], T, rtol=0, atol=1e-9)
        # turning-circle arcs: reached sooner than T, but t jumps above T just inside
        arc = ~loop.level_set
        assert np.all(t[arc] < T + 1e-12)


@pytest.mark.parametrize("speed, turn_rate, T", CASES)
def test_points_just_off_the_boundary_classify(speed, turn_rate, T):
    eps = 1e-6
    b = reachable_boundary(_start(2), T, speed, turn_rate, n_vertices=1000)
    R = b.radius
    for loop in b.loops:
        n = len(loop.vertices)
        keep = np.ones(n, dtype=bool)
        for piece in loop.pieces:  # corners and cusps (piece ends) have no normal
            keep[[(piece.start - 1) % n, piece.start, (piece.start + 1) % n]] = False
        # near the start the set is the cusp between the two turning circles, of width
        # ~ d^2 / R at distance d: keep the points where it is much wider than eps
        d = np.hypot(*(loop.vertices - b.start[:2]).T)
        keep &= d**2 > 40 * eps * R
        assert keep.sum() > 0.8 * n
        v, nr = loop.vertices[keep], loop.normals[keep]
        inside = in_reachable_set(b.start, v - eps * nr, T, speed, turn_rate)
        outside = in_reachable_set(b.start, v + eps * nr, T, speed, turn_rate)
        assert inside.all(), np.nonzero(~inside)[0][:10]
        assert not outside.any(), np.nonzero(outside)[0][:10]


@pytest.mark.parametrize("wT", np.linspace(0.02, 14.0, 351))
def test_sweep_over_omega_T(wT):
    """Every regime, every transition: t = T on the level set, the expected topology."""
    speed, turn_rate = 1.7, 0.6
    b = reachable_boundary(_start(3), wT / turn_rate, speed, turn_rate, n_vertices=200)
    for loop in b.loops:
        t = _times(b, loop.vertices)
        np.testing.assert_allclose(t[loop.level_set], b.T, rtol=0, atol=1e-9)
        assert np.all(t[~loop.level_set] < b.T + 1e-12)
    expected = (
        "arc"
        if wT <= math.pi
        else "notch"
        if wT <= L_FRONTS_MEET
        else "hole"
        if wT < TWO_PI
        else "two-holes"
        if wT < L_HOLES_END
        else "simple"
    )
    assert b.regime == expected
    assert len(b.holes) == {"hole": 1, "two-holes": 2}.get(expected, 0)


@settings(max_examples=60, derandomize=True, deadline=None)
@given(
    x=st.floats(-50, 50),
    y=st.floats(-50, 50),
    psi=st.floats(-10, 10),
    speed=st.floats(0.05, 20),
    turn_rate=st.floats(0.05, 20),
    wT=st.floats(0.01, 30),
)
def test_level_set_property(x, y, psi, speed, turn_rate, wT):
    b = reachable_boundary([x, y, psi], wT / turn_rate, speed, turn_rate, n_vertices=64)
    scale = max(1.0, b.path_length)
    for loop in b.loops:
        t = _times(b, loop.vertices)
        assert np.all(np.abs(t[loop.level_set] - b.T) <= 1e-9 * scale / speed + 1e-9)


# --------------------------------------------------------------------------- the polylines


@pytest.mark.parametrize("speed, turn_rate, T", PAPER + FIG3[:1] + REGIMES[:6])
def test_grid_agrees_with_polylines(speed, turn_rate, T):
    b = reachable_boundary(_start(4), T, speed, turn_rate, n_vertices=1000)
    p, q = _all_edges(b)
    h = np.hypot(*(q - p).T).max()
    lo = np.concatenate(b.polylines).min(axis=0) - 5 * h
    hi = np.concatenate(b.polylines).max(axis=0) + 5 * h
    # irrational offsets keep grid rows off vertex ordinates
    px = np.linspace(lo[0], hi[0], 401) + 1e-7 * math.sqrt(2)
    py = np.linspace(lo[1], hi[1], 401) + 1e-7 * math.sqrt(3)
    poly = _inside_polygons(b, px, py)
    X, Y = np.meshgrid(px, py)
    pts = np.stack([X, Y], axis=-1)
    exact = in_reachable_set(b.start, pts, T, speed, turn_rate)
    dist, _ = cKDTree(np.concatenate(b.polylines)).query(pts.reshape(-1, 2))
    far = dist.reshape(X.shape) > 1.5 * h
    assert far.mean() > 0.8
    assert np.array_equal(poly[far], exact[far])
    assert exact.any() and (~exact).any()


@pytest.mark.parametrize("speed, turn_rate, T", CASES)
def test_polylines_closed_simple_oriented(speed, turn_rate, T):
    b = reachable_boundary(_start(5), T, speed, turn_rate, n_vertices=1000)
    nominal = b.loops[0].length / 1000
    for loop in b.loops:
        v = loop.vertices
        steps = np.hypot(*(np.roll(v, -1, axis=0) - v).T)  # includes the closing edge
        assert steps.max() < 1.5 * nominal + 1e-12  # closed, no gaps between pieces
        assert steps.min() > 0
        x, y = v.T
        shoelace = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
        assert (shoelace < 0) == loop.hole
        assert math.isclose(shoelace, loop.signed_area, rel_tol=50 / len(v) ** 2)
        assert math.isclose(steps.sum(), loop.length, rel_tol=20 / len(v) ** 2)
        np.testing.assert_allclose(np.hypot(*loop.normals.T), 1.0, atol=1e-12)
    p, q = _all_edges(b)
    hits = _segments_intersect(p[:, None], q[:, None], p[None], q[None])
    assert not hits.any()
    outer_only = ReachableBoundary(start=b.start, T=T, speed=speed, turn_rate=turn_rate,
                                   regime=b.regime, loops=b.loops[:1])
    for hole in b.holes:  # holes lie inside the outer loop (no edge crossings, so one
        assert _inside_polygons(outer_only, hole[:1, 0], hole[:1, 1])[0, 0]  # vertex shows it)


def test_rigid_motion_and_scaling():
    wT = 5.9
    base = reachable_boundary([0, 0, 0], wT, 1.0, 1.0, n_vertices=300)
    x0, y0, psi = 2.0, -3.0, 2.2
    b = reachable_boundary([x0, y0, psi], wT / 0.4, 1.6, 0.4, n_vertices=300)  # R = 4
    c, s = math.cos(psi), math.sin(psi)
    for lb, lo in zip(b.loops, base.loops, strict=True):
        moved = np.array([x0, y0]) + 4.0 * lo.vertices @ np.array([[c, s], [-s, c]])
        np.testing.assert_allclose(lb.vertices, moved, atol=1e-12)
        assert lb.level_set.tolist() == lo.level_set.tolist()
    assert math.isclose(b.area, 16.0 * base.area, rel_tol=1e-13)
    assert math.isclose(b.perimeter, 4.0 * base.perimeter, rel_tol=1e-13)


def test_mirror_symmetry_about_heading():
    b = reachable_boundary([0, 0, 0], 6.0, 1.0, 1.0, n_vertices=400)
    for loop in b.loops:
        t = _times(b, loop.vertices * [1, -1])
        np.testing.assert_allclose(t[loop.level_set], b.T, rtol=0, atol=1e-12)
    assert [p.word for p in b.loops[0].pieces] == ["LS", "RS"]
    assert [p.word for p in b.loops[1].pieces] == ["LS", "RL", "L", "R", "LR", "RS"]


# --------------------------------------------------------------------------- area


@pytest.mark.parametrize("speed, turn_rate, T", PAPER + FIG3 + REGIMES[:6])
def test_area_against_monte_carlo(speed, turn_rate, T):
    b = reachable_boundary(_start(6), T, speed, turn_rate, n_vertices=1000)
    rng = np.random.default_rng(7)
    n = 400_000
    r = b.path_length * np.sqrt(rng.uniform(size=n))
    th = rng.uniform(0, TWO_PI, size=n)
    pts = b.start[:2] + np.stack([r * np.cos(th), r * np.sin(th)], axis=-1)
    inside = in_reachable_set(b.start, pts, T, speed, turn_rate)
    disk_area = math.pi * b.path_length**2
    p = inside.mean()
    est, se = disk_area * p, disk_area * math.sqrt(p * (1 - p) / n)
    assert abs(est - b.area) < 4 * se, (est, b.area, se)


@pytest.mark.parametrize("wT", [0.5, 2.0, 4.0, 5.9, 6.3, 8.0, 20.0])
def test_area_closed_form_against_fine_polygon(wT):
    b = reachable_boundary([0.3, 0.1, 0.2], wT / 1.3, 0.9, 1.3, n_vertices=200_000)
    shoelace = 0.0
    for v in b.polylines:
        x, y = v.T
        shoelace += 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    assert math.isclose(shoelace, b.area, rel_tol=1e-8)
    assert b.area > 0


# --------------------------------------------------------------------------- baselines


def test_dubins_set_inside_holonomic_disk_and_converges():
    speed, T = 1.0, 5.0
    start = np.array([1.0, -2.0, 0.4])
    disk = holonomic_disk(start[:2], T, speed)
    assert math.isclose(float(disk.radius), speed * T)
    distances = []
    for w in (0.5, 1.0, 2.0, 4.0, 8.0, 16.0):
        b = reachable_boundary(start, T, speed, w, n_vertices=2000)
        allv = np.concatenate(b.polylines)
        assert disk.contains(allv).all()
        assert np.all(np.hypot(*(allv - start[:2]).T) <= speed * T * (1 + 1e-14))
        assert b.area <= float(disk.area)
        # Hausdorff distance of the sets (the Dubins set is inside the disk): the largest
        # distance from a disk point to the set; a point outside the set is at its
        # boundary distance.
        rng = np.random.default_rng(8)
        m = 200_000
        r = speed * T * np.sqrt(rng.uniform(size=m))
        th = rng.uniform(0, TWO_PI, size=m)
        pts = start[:2] + np.stack([r * np.cos(th), r * np.sin(th)], axis=-1)
        circle = disk.boundary(4000)
        pts = np.concatenate([pts, circle])
        out = ~in_reachable_set(start, pts, T, speed, w)
        d, _ = cKDTree(allv).query(pts[out]) if out.any() else (np.zeros(1), None)
        distances.append(float(d.max()))
    assert all(a > b for a, b in zip(distances[:-1], distances[1:], strict=True)), distances
    assert distances[-1] < 0.1 * distances[0]
    # the gap is of the order of the turning radius (behind the vehicle)
    assert distances[-1] < 4.0 * speed / 16.0


def test_apollonius_circle_is_equal_time_set():
    rng = np.random.default_rng(9)
    x_A = rng.uniform(-20, 20, (50, 2))
    x_D = rng.uniform(-20, 20, (50, 2))
    nu = rng.uniform(0.05, 0.95, 50)
    c = apollonius_circle(x_A, x_D, nu)
    alpha = 1 / (1 - nu**2)
    np.testing.assert_allclose(c.center, alpha[:, None] * x_A - (nu**2 * alpha)[:, None] * x_D)
    np.testing.assert_allclose(c.radius, nu * alpha * np.hypot(*(x_A - x_D).T))
    th = rng.uniform(0, TWO_PI, (50, 64))
    on = c.center[:, None] + c.radius[:, None, None] * np.stack([np.cos(th), np.sin(th)], -1)
    t_A = np.hypot(*(on - x_A[:, None]).transpose(2, 0, 1)) / nu[:, None]
    t_D = np.hypot(*(on - x_D[:, None]).transpose(2, 0, 1))  # unit-speed defender
    np.testing.assert_allclose(t_A, t_D, rtol=1e-10)
    # the disk is the intruder's dominance region: it holds x_A, not x_D
    assert c.contains(x_A).all() and not c.contains(x_D).any()
    pts = rng.uniform(-60, 60, (50, 500, 2))
    t_A = np.hypot(*(pts - x_A[:, None]).transpose(2, 0, 1)) / nu[:, None]
    t_D = np.hypot(*(pts - x_D[:, None]).transpose(2, 0, 1))
    assert np.array_equal(c.contains(pts.transpose(1, 0, 2)).T, t_A <= t_D)


def test_pluggable_time_field():
    start = np.array([0.5, 0.5, 1.0])
    rng = np.random.default_rng(10)
    pts = rng.uniform(-6, 6, (5000, 2))
    closed = DubinsTimeField(0.9, 1.2)
    a = in_reachable_set(start, pts, 4.0, 0.9, 1.2)
    b = in_reachable_set(start, pts, 4.0, 0.9, 1.2, time_field=lambda s, p: closed(s, p))
    assert np.array_equal(a, b)

    def holonomic(s, p):  # heading-free agent: straight lines
        s = np.asarray(s)
        d = np.hypot(*(np.asarray(p) - s[:2]).T)
        return d / 0.9, np.zeros_like(d)

    c = in_reachable_set(start, pts, 4.0, 0.9, 1.2, time_field=holonomic)
    assert np.array_equal(c, holonomic_disk(start[:2], 4.0, 0.9).contains(pts))
    assert np.all(c | ~a)  # Dubins set inside the disk
    with pytest.raises(ValueError, match="speed"):
        in_reachable_set(start, pts, 4.0, 1.0, 1.2, time_field=closed)
    nan = in_reachable_set(
        start, pts[:3], 4.0, 0.9, 1.2, time_field=lambda s, p: (np.full(3, np.nan), np.zeros(3))
    )
    assert not nan.any()


def test_membership_broadcasts():
    starts = np.array([[0, 0, 0], [1, 1, 1.0]])
    pts = np.array([[[0.5, 0.0]], [[-0.5, 0.0]]])  # (2, 1, 2) against (2, 3)
    m = in_reachable_set(starts, pts, 1.0, 1.0, 1.0)
    assert m.shape == (2, 2)
    assert m[0, 0] and not m[1, 0]


# --------------------------------------------------------------------------- constants


def test_thresholds():
    def y(a, L):
        return 1 - math.cos(a) + (L - a) * math.sin(a)

    # fronts meet behind the start at (-R, 0): min over a of the LS front's y is 0
    assert abs(y(1.5 * math.pi, L_FRONTS_MEET)) < 1e-15

    def g(a, L):
        return 2 * math.sin(a / 2) + math.sin(L - 1.5 * a)

    def dg(a, L):
        return math.cos(a / 2) - 1.5 * math.cos(L - 1.5 * a)

    def gmin(L):
        return g(brentq(dg, 0.3, 1.5, args=(L,), xtol=1e-16), L)

    assert abs(brentq(gmin, 6.5, 6.7, xtol=1e-16) - L_HOLES_END) < 1e-13
    for L, holes in [
        (L_FRONTS_MEET - 1e-9, 0),
        (L_FRONTS_MEET + 1e-6, 1),
        (TWO_PI - 1e-9, 1),
        (TWO_PI, 2),
        (L_HOLES_END - 1e-6, 2),
        (L_HOLES_END + 1e-9, 0),
    ]:
        assert len(reachable_boundary([0, 0, 0], L, 1.0, 1.0).holes) == holes, L


# --------------------------------------------------------------------------- errors, speed


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"T": 0.0}, "T must be > 0"),
        ({"T": float("nan")}, "T must be finite"),
        ({"speed": -1.0}, "speed must be > 0"),
        ({"turn_rate": float("inf")}, "turn_rate must be finite"),
        ({"n_vertices": 8}, "n_vertices"),
        ({"n_vertices": 100.5}, "n_vertices"),
        ({"start": [0.0, 0.0]}, "start"),
    ],
)
def test_invalid_arguments(kwargs, match):
    args = {"start": [0.0, 0.0, 0.0], "T": 1.0, "speed": 1.0, "turn_rate": 1.0}
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        reachable_boundary(**args)


def test_invalid_baselines():
    with pytest.raises(ValueError, match="nu"):
        apollonius_circle([0, 0], [1, 1], 1.0)
    with pytest.raises(ValueError, match="speed"):
        holonomic_disk([0, 0], 1.0, 0.0)
    with pytest.raises(ValueError, match="T"):
        in_reachable_set([0, 0, 0], [1, 1], -1.0, 1.0, 1.0)
