"""reach.dubins public API: input validation and broadcasting.

Validation (DESIGN.md, "Errors"): a non-positive, NaN or infinite radius, non-finite
configurations and wrong trailing shapes raise ValueError naming the parameter.
Broadcasting: NumPy rules over the leading axes of start, goal/point and radius.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import reach.dubins as D

S = np.array([0.5, -1.0, 0.3])
G = np.array([3.0, 2.0, -1.0])
P = np.array([3.0, 2.0])


# --------------------------------------------------------------------------- validation

BAD_RADII = [0.0, -1.0, -1e-300, math.nan, math.inf, -math.inf, [1.0, 0.0], [1.0, math.nan]]


def _pose_calls(start, goal, radius):
    return [
        lambda: D.length_to_pose(start, goal, radius),
        lambda: D.solve_to_pose(start, goal, radius),
        lambda: D.path_to_pose(start, goal, radius),
    ]


def _point_calls(start, point, radius):
    return [
        lambda: D.length_to_point(start, point, radius),
        lambda: D.solve_to_point(start, point, radius),
        lambda: D.path_to_point(start, point, radius),
    ]


@pytest.mark.parametrize("radius", BAD_RADII, ids=repr)
def test_bad_radius_raises_naming_radius(radius):
    calls = _pose_calls(S, G, radius) + _point_calls(S, P, radius)
    if np.ndim(radius) > 0:  # the path functions take one radius (see the xfail below)
        calls = [c for i, c in enumerate(calls) if i not in (2, 5)]
    for call in calls:
        with pytest.raises(ValueError, match="radius"):
            call()


@pytest.mark.parametrize("which", ["start", "goal"])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_pose_inputs_raise_naming_parameter(which, bad):
    for k in range(3):
        s, g = S.copy(), G.copy()
        (s if which == "start" else g)[k] = bad
        for call in _pose_calls(s, g, 1.0):
            with pytest.raises(ValueError, match=which):
                call()


@pytest.mark.parametrize("which", ["start", "point"])
@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_non_finite_point_inputs_raise_naming_parameter(which, bad):
    for k in range(2):
        s, p = S.copy(), P.copy()
        (s if which == "start" else p)[k] = bad
        for call in _point_calls(s, p, 1.0):
            with pytest.raises(ValueError, match=which):
                call()


@pytest.mark.parametrize(
    "start, goal, name",
    [
        (S[:2], G, "start"),
        (np.append(S, 0.0), G, "start"),
        (0.0, G, "start"),
        (np.zeros((4, 2)), G, "start"),
        (S, G[:2], "goal"),
        (S, np.append(G, 1.0), "goal"),
        (S, 1.0, "goal"),
        (S, np.zeros((3, 4)), "goal"),
    ],
)
def test_wrong_pose_shapes_raise_naming_parameter(start, goal, name):
    for call in _pose_calls(start, goal, 1.0):
        with pytest.raises(ValueError, match=name):
            call()


@pytest.mark.parametrize(
    "start, point, name",
    [
        (S[:2], P, "start"),
        (0.0, P, "start"),
        (S, G, "point"),
        (S, P[:1], "point"),
        (S, 2.0, "point"),
        (S, np.zeros((5, 3)), "point"),
    ],
)
def test_wrong_point_shapes_raise_naming_parameter(start, point, name):
    for call in _point_calls(start, point, 1.0):
        with pytest.raises(ValueError, match=name):
            call()


def test_time_field_validates_speed_and_rate():
    for kw, name in [
        (dict(speed=0.0, turn_rate=1.0), "speed"),
        (dict(speed=-1.0, turn_rate=1.0), "speed"),
        (dict(speed=math.nan, turn_rate=1.0), "speed"),
        (dict(speed=1.0, turn_rate=0.0), "turn_rate"),
        (dict(speed=1.0, turn_rate=-2.0), "turn_rate"),
        (dict(speed=1.0, turn_rate=math.inf), "turn_rate"),
    ]:
        with pytest.raises(ValueError, match=name):
            D.DubinsTimeField(**kw)


def test_time_field_scalar_fast_path_matches_batch():
    field = D.DubinsTimeField(speed=1.5, turn_rate=0.6)
    pts = _rand(12, (50,), 2)
    T, H = field(S, pts)
    for i, (x, y) in enumerate(pts):
        t, h = field.at_point(tuple(S), float(x), float(y))
        assert abs(t - T[i]) <= 1e-12 * max(1.0, T[i])
        assert abs(math.remainder(h - H[i], 2 * math.pi)) <= 1e-12


@pytest.mark.parametrize(
    "speed, rate, name",
    [
        (-1.0, -1.0, "speed"),
        (1.0, 0.0, "turn_rate"),
        (0.0, 1.0, "speed"),
        (math.nan, 1.0, "speed"),
        (1.0, -1.0, "turn_rate"),
    ],
)
def test_time_forms_validate_speed_and_rate(speed, rate, name):
    with pytest.raises(ValueError, match=name):
        D.time_to_pose(S, G, speed, rate)
    with pytest.raises(ValueError, match=name):
        D.time_to_point(S, P, speed, rate)


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: D.path_to_pose(S, np.stack([G, G + 1]), 1.0), "goal"),
        (lambda: D.path_to_point(S, np.stack([P, P + 1]), 1.0), "point"),
        (lambda: D.path_to_pose(np.stack([S, S]), G, 1.0), "start"),
        (lambda: D.path_to_pose(S, G, [1.0, 2.0]), "radius"),
    ],
    ids=["batched goal", "batched point", "batched start", "radius array"],
)
def test_path_functions_reject_batches(call, name):
    with pytest.raises(ValueError, match=name):
        call()


@pytest.mark.parametrize(
    "call",
    [
        lambda: D.length_to_pose(np.zeros((3, 3)), np.zeros((4, 3)), 1.0),
        lambda: D.length_to_point(np.zeros((3, 3)), np.zeros((4, 2)), 1.0),
        lambda: D.length_to_pose(np.zeros((2, 3)), np.zeros((2, 3)), np.ones(3)),
    ],
    ids=["pose start/goal", "point start/point", "pose radius"],
)
def test_broadcast_mismatch_names_parameters(call):
    with pytest.raises(ValueError, match="start|goal|point|radius"):
        call()


def test_broadcast_mismatch_raises_value_error():
    with pytest.raises(ValueError):
        D.length_to_pose(np.zeros((3, 3)), np.zeros((4, 3)), 1.0)


# --------------------------------------------------------------------------- broadcasting


def _rand(seed, shape, width):
    rng = np.random.default_rng(seed)
    a = rng.uniform(-5, 5, shape + (width,))
    if width == 3:
        a[..., 2] = rng.uniform(-math.pi, math.pi, shape)
    return a


def test_scalar_case_returns_0d():
    L = D.length_to_pose(S, G, 1.0)
    assert isinstance(L, np.ndarray) and L.shape == ()
    Lp, h = D.length_to_point(S, P, 1.0)
    assert Lp.shape == () and h.shape == ()
    sol = D.solve_to_pose(S, G, 1.0)
    assert sol.word.shape == () and sol.segments.shape == (3,)
    psol = D.solve_to_point(S, P, 1.0)
    assert psol.word.shape == () and psol.segments.shape == (2,) and psol.heading.shape == ()


def test_many_starts_one_goal():
    s = _rand(1, (7,), 3)
    L = D.length_to_pose(s, G, 1.3)
    assert L.shape == (7,)
    np.testing.assert_array_equal(L, [D.length_to_pose(si, G, 1.3) for si in s])
    Lp, h = D.length_to_point(s, P, 1.3)
    assert Lp.shape == h.shape == (7,)
    for i in range(7):
        a, b = D.length_to_point(s[i], P, 1.3)
        assert Lp[i] == a and h[i] == b


def test_one_start_many_goals():
    g = _rand(2, (5,), 3)
    L = D.length_to_pose(S, g, 0.7)
    np.testing.assert_array_equal(L, [D.length_to_pose(S, gi, 0.7) for gi in g])


def test_outer_product_shape():
    s = _rand(3, (4, 1), 3)
    g = _rand(4, (6,), 3)
    L = D.length_to_pose(s, g, 2.0)
    assert L.shape == (4, 6)
    for i in range(4):
        for j in range(6):
            assert L[i, j] == D.length_to_pose(s[i, 0], g[j], 2.0)
    sol = D.solve_to_pose(s, g, 2.0)
    assert sol.length.shape == (4, 6) and sol.word.shape == (4, 6)
    assert sol.segments.shape == (4, 6, 3)
    np.testing.assert_array_equal(sol.length, L)
    assert sol.words.shape == (4, 6)
    p = _rand(5, (6,), 2)
    Lp, h = D.length_to_point(s, p, 2.0)
    assert Lp.shape == h.shape == (4, 6)
    psol = D.solve_to_point(s, p, 2.0)
    assert psol.segments.shape == (4, 6, 2) and psol.words.shape == (4, 6)


def test_radius_arrays_broadcast():
    s = _rand(6, (5,), 3)
    radii = np.array([0.25, 1.0, 4.0])
    L = D.length_to_pose(s[:, None, :], G, radii)
    assert L.shape == (5, 3)
    for k, r in enumerate(radii):
        np.testing.assert_array_equal(L[:, k], D.length_to_pose(s, G, r))
    # a radius per case
    r5 = np.linspace(0.5, 3.0, 5)
    L5 = D.length_to_pose(s, G, r5)
    np.testing.assert_array_equal(L5, [D.length_to_pose(s[i], G, r5[i]) for i in range(5)])
    Lp, h = D.length_to_point(s, P, r5[:, None, None] * np.ones((1, 2, 1)))
    assert Lp.shape == (5, 2, 5)


def test_empty_batch():
    L = D.length_to_pose(np.zeros((0, 3)), G, 1.0)
    assert L.shape == (0,)
    Lp, h = D.length_to_point(np.zeros((0, 3)), P, 1.0)
    assert Lp.shape == h.shape == (0,)


def test_large_batch_parallel_path_matches_serial():
    """Batches above the parallel threshold give the same numbers as one-by-one calls."""
    n = 25_000
    s = _rand(7, (n,), 3)
    g = _rand(8, (n,), 3)
    L = D.length_to_pose(s, g, 1.1)
    idx = np.random.default_rng(9).choice(n, 200, replace=False)
    np.testing.assert_array_equal(L[idx], D.length_to_pose(s[idx], g[idx], 1.1))
    Lp, h = D.length_to_point(s, g[:, :2], 1.1)
    Lp2, h2 = D.length_to_point(s[idx], g[idx, :2], 1.1)
    np.testing.assert_array_equal(Lp[idx], Lp2)
    np.testing.assert_array_equal(h[idx], h2)


def test_inputs_not_modified_and_lists_accepted():
    s = _rand(10, (3,), 3)
    g = _rand(11, (3,), 3)
    s0, g0 = s.copy(), g.copy()
    D.solve_to_pose(s, g, 1.0)
    np.testing.assert_array_equal(s, s0)
    np.testing.assert_array_equal(g, g0)
    np.testing.assert_array_equal(
        D.length_to_pose(s.tolist(), g.tolist(), 1.0), D.length_to_pose(s, g, 1.0)
    )
