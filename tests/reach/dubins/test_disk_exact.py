"""The exact capture-disk time (reach.dubins.disk_kernel) against brute force from below, the
path it returns, its scalar and batched forms, and its symmetries.

The brute force is the minimum of the free-heading point time (the closed form without eps,
validated against OMPL and a shooting method in tests/reach/test_dubins_*.py) over a dense
sampling of the disk's boundary and interior. Each sample is a point of the closed disk, so
the brute force is >= the true minimum: an exact time above it is overstated (the unsafe
direction for a breach certificate, which needs the defender's time from below). Samples
within ~5e-10 R of a turning circle are left out: there the point time is decided by the
closed form's 1e-10 snapping tolerance (``reach.dubins.CLIP_TOL``), which can put it below
the true time of the point, and the brute force would no longer bound the minimum from above.

Frame: the start at the origin heading +x, R = 1 (lengths in radii), unless a test says.
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from reach.dubins import path_to_point, solve_to_point
from reach.dubins.disk import DiskTimeField, solve_to_disk
from reach.dubins.disk_kernel import disk_solve

ORIGIN = np.zeros(3)
M_CIRCLE, N_RADII, N_ANGLES = 1000, 10, 100  # the brute force's samples per case


def near_cases(rng, n):
    """n disks (centres P (n, 2), radii e (n,)) whose centre is within 1 + e of a turning
    centre (0, +-1), e in [0.02, 1.5]: a sixth inside a circle, a sixth on it, a sixth at
    its centre, the rest in the annulus 1 - e <= |P - c| <= 1 + e."""
    e = rng.uniform(0.02, 1.5, n)
    side = rng.choice([-1.0, 1.0], n)
    ang = rng.uniform(0.0, 2.0 * np.pi, n)
    kind = rng.integers(0, 6, n)
    rad = np.select([kind == 0, kind == 1, kind == 2],
                    [rng.uniform(0.0, 1.0, n), np.ones(n), np.zeros(n)],
                    rng.uniform(np.maximum(0.0, 1.0 - e), 1.0 + e))
    return np.column_stack([rad * np.cos(ang), side + rad * np.sin(ang)]), e


def brute_force(P, e):
    """Per row, the minimum of the point time over ``M_CIRCLE`` points of the circle
    |q - P| = e, a polar grid of its interior and P itself (0 where the start is in the
    disk); samples within the snapping band of a turning circle left out (module doc)."""
    phi = np.linspace(0.0, 2.0 * np.pi, M_CIRCLE, endpoint=False)
    r, a = np.meshgrid(np.linspace(0.0, 1.0, N_RADII, endpoint=False)[1:],
                       np.linspace(0.0, 2.0 * np.pi, N_ANGLES, endpoint=False))
    unit = np.concatenate([np.column_stack([np.cos(phi), np.sin(phi)]),
                           np.column_stack([(r * np.cos(a)).ravel(), (r * np.sin(a)).ravel()]),
                           np.zeros((1, 2))])
    out = np.empty(len(P))
    for lo in range(0, len(P), 500):
        q = P[lo:lo + 500, None, :] + e[lo:lo + 500, None, None] * unit
        x, y = q[..., 0], q[..., 1]
        band = np.minimum(abs(x * x + y * (y - 2.0)), abs(x * x + y * (y + 2.0))) <= 1e-9
        t = solve_to_point(ORIGIN, q, 1.0).length
        out[lo:lo + 500] = np.where(band, np.inf, t).min(axis=1)
    return np.where(np.hypot(P[:, 0], P[:, 1]) <= e, 0.0, out)


def exact(P, e):
    """The kernel, one row at a time (e differs per row): (n, 4) length, heading, hit."""
    return np.array([disk_solve(0.0, 0.0, 0.0, 1.0, ei, *p) for p, ei in zip(P, e, strict=True)])


def test_never_above_the_brute_force_near_the_circles():
    P, e = near_cases(np.random.default_rng(2027), 10_000)
    sol = exact(P, e)
    bf = brute_force(P, e)
    above = sol[:, 0] - bf
    assert above.max() <= 1e-12, (P[above.argmax()], e[above.argmax()], above.max())
    # the other direction, where the point time is 1-Lipschitz about the hit (CS paths,
    # outside both circles by more than the spacing h of the circle's samples): the
    # nearest sample is within h of the hit, so the brute force is within h above
    h = np.pi * e / M_CIRCLE
    hx, hy = sol[:, 2], sol[:, 3]
    clear = np.minimum(np.hypot(hx, hy - 1.0), np.hypot(hx, hy + 1.0)) - 1.0 > h + 1e-6
    assert clear.sum() > 1000
    assert np.all(bf[clear] - sol[clear, 0] <= h[clear] + 1e-12)


def test_the_path_is_real_and_ends_on_the_boundary():
    P, e = near_cases(np.random.default_rng(7), 2000)
    sol = exact(P, e)
    out = sol[:, 0] > 0.0
    L, head, hit = sol[out, 0], sol[out, 1], sol[out, 2:]
    assert np.allclose(np.hypot(*(hit - P[out]).T), e[out], rtol=0.0, atol=1e-12)
    to_hit = solve_to_point(ORIGIN, hit, 1.0)  # the shortest path to the hit, from its arcs
    assert np.allclose(to_hit.length, L, rtol=0.0, atol=1e-9)
    assert np.allclose(np.cos(to_hit.heading - head), 1.0, rtol=0.0, atol=1e-12)
    for i in np.flatnonzero(out)[:300]:  # first contact: outside the disk before the end
        path = path_to_point(ORIGIN, sol[i, 2:], 1.0)
        xy = path.at(np.linspace(0.0, path.length, 4001))[:, :2]
        assert np.allclose(xy[-1], sol[i, 2:], atol=1e-12)
        assert np.hypot(*(xy[:-1] - P[i]).T).min() >= e[i] - 1e-9, (P[i], e[i])


def test_the_scalar_kernel_is_the_batch_row_for_row():
    rng = np.random.default_rng(11)
    P, _ = near_cases(rng, 3000)
    start = np.column_stack([rng.uniform(-3, 3, (3000, 2)), rng.uniform(-4, 4, 3000)])
    P = start[:, :2] + 1.7 * P  # radius 1.7, global frames
    for eps in (0.05, 0.4, 1.2):
        sol = solve_to_disk(start, P, 1.7, eps)
        one = np.array([disk_solve(*s, 1.7, eps, *p) for s, p in zip(start, P, strict=True)])
        assert np.array_equal(one[:, 0], sol.length)
        assert np.array_equal(one[:, 1], sol.heading)
        assert np.array_equal(one[:, 2:], sol.hit)
        f = DiskTimeField(1.0, 1.0 / 1.7, eps)
        assert f.at_point(tuple(start[5]), *P[5]) == (sol.length[5], sol.heading[5])


# ---------------------------------------------------------------- properties (hypothesis)

SETTINGS = settings(derandomize=True, max_examples=300, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])
coord = st.floats(-3.0, 3.0, allow_nan=False, allow_subnormal=False)
eps_st = st.floats(0.0, 2.0, allow_nan=False, allow_subnormal=False)


def _one(start, p, R, eps):
    return disk_solve(*start, R, eps, *p)


def _clear_of_ties(x, y, e, gap=1e-7):
    """The start is not within ``gap`` of the disk's boundary, nor a turning circle within
    ``gap`` of touching the disk (where the time jumps, and rounding may pick either side)."""
    d = math.hypot(x, y)
    r1, r2 = math.hypot(x, y - 1.0) - 1.0, math.hypot(x, y + 1.0) - 1.0
    return abs(d - e) > gap and abs(abs(r1) - e) > gap and abs(abs(r2) - e) > gap


@SETTINGS
@given(coord, coord, eps_st, st.floats(-30.0, 30.0), st.floats(-30.0, 30.0),
       st.floats(-math.pi, math.pi), st.floats(0.2, 5.0))
def test_rotation_and_translation_invariance(x, y, eps, tx, ty, psi, R):
    assume(_clear_of_ties(x, y, eps))
    L0, h0, _, _ = _one((0.0, 0.0, 0.0), (x, y), 1.0, eps)
    c, s = math.cos(psi), math.sin(psi)
    p = (tx + R * (c * x - s * y), ty + R * (s * x + c * y))
    L, h, qx, qy = _one((tx, ty, psi), p, R, eps * R)
    assert abs(L - R * L0) <= 1e-8 * R * (1.0 + L0)
    if L0 > 0.0:
        assert abs(math.dist((qx, qy), p) - eps * R) <= 1e-8 * R
        if abs(y) > 1e-6:  # (P on the start's axis: LS and RS can tie, with two headings)
            assert math.cos(h - h0 - psi) >= 1.0 - 1e-10


@SETTINGS
@given(coord, coord, eps_st)
def test_mirror_symmetry(x, y, eps):
    L, h, qx, qy = _one((0.0, 0.0, 0.0), (x, y), 1.0, eps)
    Lm, hm, mx, my = _one((0.0, 0.0, 0.0), (x, -y), 1.0, eps)
    assert abs(L - Lm) <= 1e-12 * (1.0 + L)
    if L > 0.0 and abs(y) > 1e-6:  # (on the axis LS and RS can tie, with two headings)
        assert math.dist((qx, -qy), (mx, my)) <= 1e-9 and math.cos(hm + h) >= 1.0 - 1e-12


@SETTINGS
@given(coord, coord, eps_st, eps_st)
def test_monotone_non_increasing_in_eps(x, y, e1, e2):
    lo, hi = min(e1, e2), max(e1, e2)
    assert _one(ORIGIN, (x, y), 1.0, hi)[0] <= _one(ORIGIN, (x, y), 1.0, lo)[0] + 1e-12


@SETTINGS
@given(st.tuples(coord, coord, st.floats(-math.pi, math.pi)), coord, coord,
       st.floats(0.2, 5.0))
def test_eps_zero_is_the_point_time(start, x, y, R):
    L, h, qx, qy = _one(start, (x, y), R, 0.0)
    ref = solve_to_point(start, (x, y), R)
    assert L == float(ref.length)
    assert math.dist((qx, qy), (x, y)) <= 1e-12 * (1.0 + abs(x) + abs(y) + R)
    assert math.cos(h - float(ref.heading)) >= 1.0 - 1e-12


@SETTINGS
@given(st.tuples(coord, coord, st.floats(-math.pi, math.pi)), st.floats(0.0, 0.999),
       st.floats(-math.pi, math.pi), st.floats(1e-3, 3.0), st.floats(0.2, 5.0))
def test_zero_inside_the_disk(start, frac, ang, eps, R):
    p = (start[0] + frac * eps * math.cos(ang), start[1] + frac * eps * math.sin(ang))
    L, _, qx, qy = _one(start, p, R, eps)
    assert L == 0.0 and (qx, qy) == start[:2]
