"""Properties of the Dubins lengths (hypothesis, derandomized, bounded example counts).

- length >= Euclidean distance (pose and point);
- mirror y -> -y, heading -> -heading: same length, L and R swapped in the word;
- rotation + translation invariance;
- scaling: length(k x, k R) = k length(x, R);
- pose length >= point length to the same point.

Tolerances are relative to the scale of the case (radius and coordinates).
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import reach.dubins as D

SETTINGS = settings(
    derandomize=True,
    max_examples=120,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)

coord = st.floats(-30.0, 30.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)
angle = st.floats(-math.pi, math.pi, allow_nan=False, allow_infinity=False, allow_subnormal=False)
radius = st.floats(0.05, 20.0, allow_nan=False, allow_infinity=False)
config = st.tuples(coord, coord, angle)
point = st.tuples(coord, coord)

SWAP = str.maketrans("LR", "RL")


def _tol(*cfgs, R):
    scale = max([R] + [abs(v) for c in cfgs for v in c[:2]])
    return 1e-9 * scale


@SETTINGS
@given(config, config, radius)
def test_pose_length_at_least_euclidean(s, g, R):
    L = float(D.length_to_pose(s, g, R))
    assert L >= math.dist(s[:2], g[:2]) - _tol(s, g, R=R)


@SETTINGS
@given(config, point, radius)
def test_point_length_at_least_euclidean(s, p, R):
    L, _ = D.length_to_point(s, p, R)
    assert float(L) >= math.dist(s[:2], p) - _tol(s, p, R=R)


@SETTINGS
@given(config, point, radius, angle)
def test_pose_length_at_least_point_length(s, p, R, h):
    Lpose = float(D.length_to_pose(s, (*p, h), R))
    Lpt, _ = D.length_to_point(s, p, R)
    assert Lpose >= float(Lpt) - _tol(s, p, R=R)


def _mirror(c):
    return (c[0], -c[1], -c[2]) if len(c) == 3 else (c[0], -c[1])


@SETTINGS
@given(config, config, radius)
def test_pose_mirror_swaps_left_and_right(s, g, R):
    """Mirrored problem: same length; its path, mirrored back, is an optimal path of ours."""
    p = D.path_to_pose(s, g, R)
    m = D.path_to_pose(_mirror(s), _mirror(g), R)
    tol = _tol(s, g, R=R)
    assert abs(m.length - p.length) <= tol
    back = D.DubinsPath(tuple(s), R, m.word.translate(SWAP), m.segments)
    x, y, psi = back.end
    assert math.hypot(x - g[0], y - g[1]) <= tol
    assert abs(math.remainder(psi - g[2], 2 * math.pi)) <= 1e-9
    if m.word.translate(SWAP) != p.word:
        # only a tie may pick a different word: both must be optimal for the original
        assert abs(back.length - p.length) <= tol


@SETTINGS
@given(config, point, radius)
def test_point_mirror_swaps_left_and_right(s, q, R):
    p = D.path_to_point(s, q, R)
    m = D.path_to_point(_mirror(s), _mirror(q), R)
    tol = _tol(s, q, R=R)
    assert abs(m.length - p.length) <= tol
    back = D.DubinsPath(tuple(s), R, m.word.translate(SWAP), m.segments)
    x, y, _ = back.end
    assert math.hypot(x - q[0], y - q[1]) <= tol


def _rigid(c, phi, tx, ty):
    x = c[0] * math.cos(phi) - c[1] * math.sin(phi) + tx
    y = c[0] * math.sin(phi) + c[1] * math.cos(phi) + ty
    return (x, y, c[2] + phi) if len(c) == 3 else (x, y)


@SETTINGS
@given(config, config, radius, angle, coord, coord)
def test_pose_rigid_motion_invariance(s, g, R, phi, tx, ty):
    L = float(D.length_to_pose(s, g, R))
    Lm = float(D.length_to_pose(_rigid(s, phi, tx, ty), _rigid(g, phi, tx, ty), R))
    assert abs(L - Lm) <= 4 * _tol(s, g, (tx, ty), R=R)


@SETTINGS
@given(config, point, radius, angle, coord, coord)
def test_point_rigid_motion_invariance(s, q, R, phi, tx, ty):
    L, h = D.length_to_point(s, q, R)
    s2, q2 = _rigid(s, phi, tx, ty), _rigid(q, phi, tx, ty)
    L2, h2 = D.length_to_point(s2, q2, R)
    tol = 4 * _tol(s, q, (tx, ty), R=R)
    assert abs(float(L) - float(L2)) <= tol
    # the original arrival heading, moved rigidly, realises the free length there too
    assert abs(float(D.length_to_pose(s2, (*q2, float(h) + phi), R)) - float(L2)) <= tol


@SETTINGS
@given(config, config, radius, st.floats(0.01, 100.0))
def test_pose_scaling_with_radius(s, g, R, k):
    L = float(D.length_to_pose(s, g, R))
    sk = (k * s[0], k * s[1], s[2])
    gk = (k * g[0], k * g[1], g[2])
    Lk = float(D.length_to_pose(sk, gk, k * R))
    assert abs(Lk - k * L) <= 4 * k * _tol(s, g, R=R)


@SETTINGS
@given(config, point, radius, st.floats(0.01, 100.0))
def test_point_scaling_with_radius(s, q, R, k):
    L, h = D.length_to_point(s, q, R)
    Lk, hk = D.length_to_point((k * s[0], k * s[1], s[2]), (k * q[0], k * q[1]), k * R)
    assert abs(float(Lk) - k * float(L)) <= 4 * k * _tol(s, q, R=R)


@settings(SETTINGS, max_examples=40)
@given(st.lists(st.tuples(config, config), min_size=1, max_size=10), radius)
def test_batched_equals_scalar(pairs, R):
    s = np.array([p[0] for p in pairs])
    g = np.array([p[1] for p in pairs])
    batch = D.length_to_pose(s, g, R)
    single = [float(D.length_to_pose(a, b, R)) for a, b in zip(s, g, strict=True)]
    assert np.array_equal(batch, single)
