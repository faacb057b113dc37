"""The holonomic time field against the distance (its definition) and the TimeField contract
(issue 34): times, arrival headings, poses, the scalar path, a capture radius."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reach.dubins import HolonomicTimeField, TimeField

SETTINGS = settings(derandomize=True, max_examples=80, deadline=None, database=None)
coord = st.floats(-50, 50, allow_nan=False)


def test_it_meets_the_contract():
    f = HolonomicTimeField(0.8)
    assert isinstance(f, TimeField)
    assert f.turn_rate == math.inf and f.radius == 0.0 and f.capture_radius == 0.0
    with pytest.raises(ValueError, match="speed"):
        HolonomicTimeField(0.0)
    with pytest.raises(ValueError, match="capture_radius"):
        HolonomicTimeField(1.0, -0.1)


@SETTINGS
@given(coord, coord, st.floats(-4, 4), coord, coord, st.floats(0.1, 3), st.floats(0, 2))
def test_times_are_distance_over_speed(x0, y0, h0, x, y, v, eps):
    f = HolonomicTimeField(v, eps)
    d = math.hypot(x - x0, y - y0)
    t, h = f((x0, y0, h0), np.array([[x, y]]))
    assert t[0] == pytest.approx(max(d - eps, 0.0) / v, rel=1e-12, abs=1e-12)
    ts, hs = f.at_point((x0, y0, h0), x, y)
    assert ts == pytest.approx(t[0], rel=1e-12, abs=1e-12)
    # the pose's heading is free: the time to the pose is the time to its point
    assert f.to_pose((x0, y0, h0), np.array([[x, y, 1.234]]))[0] == t[0]
    if d > eps:
        assert math.cos(h[0] - math.atan2(y - y0, x - x0)) == pytest.approx(1.0)
        assert math.cos(hs - h[0]) == pytest.approx(1.0)
    else:
        assert h[0] == h0 and hs == h0  # no travel: the start's heading
    q = f.arrival_states((x0, y0, h0), np.array([[x, y]]))[0]
    # on arrival it is within eps of the point, having covered v t from the start
    assert math.hypot(q[0] - x, q[1] - y) == pytest.approx(min(eps, d), abs=1e-9)
    assert math.hypot(q[0] - x0, q[1] - y0) == pytest.approx(v * t[0], abs=1e-9)


def test_point_capture_arrives_at_the_point_and_broadcasts():
    f = HolonomicTimeField(1.0)
    pts = np.random.default_rng(3).uniform(-5, 5, (4, 7, 2))
    t, h = f((1.0, -2.0, 0.3), pts)
    assert t.shape == h.shape == (4, 7)
    np.testing.assert_allclose(t, np.hypot(pts[..., 0] - 1.0, pts[..., 1] + 2.0), rtol=1e-15)
    q = f.arrival_states((1.0, -2.0, 0.3), pts)
    np.testing.assert_allclose(q[..., :2], pts, atol=1e-12)
    np.testing.assert_array_equal(q[..., 2], h)
