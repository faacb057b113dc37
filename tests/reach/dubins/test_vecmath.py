"""The hand-written atan2, acos and sincos against the C library, and the batches' fallbacks.

:mod:`reach.dubins.vecmath` replaces the C library's functions in the Dubins words so that
LLVM can vectorize the batch loops. These tests hold them to the C library (NumPy's ufuncs
call it) over wide ranges, at their special values, and check that the rows the vectorized
loops cannot do (headings beyond ``SINCOS_MAX``) are done right by the fallback, through a
property of the mathematics: a heading and the same heading plus 2 pi k give one length.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from reach.dubins import length_to_point, length_to_pose, path_to_point, path_to_pose, vecmath

ULP_PI = 4.5e-16  # two units in the last place of numbers near pi: the absolute bound used


@nb.njit
def _atan2_all(y, x, out):
    for i in range(y.shape[0]):
        out[i] = vecmath.atan2(y[i], x[i])


@nb.njit
def _acos_all(x, out):
    for i in range(x.shape[0]):
        out[i] = vecmath.acos(x[i])


@nb.njit
def _sincos_all(x, sin_out, cos_out):
    for i in range(x.shape[0]):
        sin_out[i], cos_out[i] = vecmath.sincos(x[i])


def _atan2(y, x):
    out = np.empty(len(y))
    _atan2_all(np.asarray(y, float), np.asarray(x, float), out)
    return out


def test_atan2_matches_the_c_library_over_twenty_decades():
    rng = np.random.default_rng(0)
    n = 10**6
    y = rng.normal(size=n) * 10.0 ** rng.uniform(-10, 10, n)
    x = rng.normal(size=n) * 10.0 ** rng.uniform(-10, 10, n)
    assert np.max(np.abs(_atan2(y, x) - np.arctan2(y, x))) <= ULP_PI


def test_atan2_on_the_axes_diagonals_and_signed_zeros():
    pts = [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0), (-0.0, -1.0), (1.0, 1.0),
           (-1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (1e-300, 1.0), (1.0, 1e-300),
           (-1e-300, -1.0), (5e-324, -1.0), (1e300, 1e-300), (0.0, 0.0), (-0.0, 0.0)]
    y, x = np.array(pts).T
    got, want = _atan2(y, x), np.arctan2(y, x)
    assert np.max(np.abs(got - want)) <= ULP_PI
    assert np.array_equal(np.signbit(got), np.signbit(want))  # -pi for (-0, -1), as libm


def test_acos_matches_the_c_library_on_its_domain_and_is_nan_outside():
    rng = np.random.default_rng(1)
    near_one = 1 - 10.0 ** -rng.uniform(1, 16, 1000)
    x = np.concatenate([rng.uniform(-1, 1, 10**6), [-1.0, -0.5, 0.0, 0.5, 1.0], near_one,
                        -near_one])
    out = np.empty(len(x))
    _acos_all(x, out)
    assert np.max(np.abs(out - np.arccos(x))) <= ULP_PI
    bad = np.array([1.0 + 1e-15, -1.0 - 1e-15, 2.0, np.nan])
    out = np.empty(len(bad))
    _acos_all(bad, out)
    assert np.all(np.isnan(out))


@pytest.mark.parametrize("span", [1.0, 10.0, 1e3, vecmath.SINCOS_MAX])
def test_sincos_matches_the_c_library_up_to_its_limit(span):
    rng = np.random.default_rng(2)
    x = np.concatenate([rng.uniform(-span, span, 10**6), np.arange(-8, 9) * math.pi / 4])
    s, c = np.empty(len(x)), np.empty(len(x))
    _sincos_all(x, s, c)
    assert np.max(np.abs(s - np.sin(x))) <= 2.3e-16
    assert np.max(np.abs(c - np.cos(x))) <= 2.3e-16


@settings(max_examples=200, deadline=None)
@given(st.floats(-1e6, 1e6, allow_nan=False))
def test_sincos_is_on_the_unit_circle_and_odd_even(x):
    s, c = vecmath.sincos(x)
    assert abs(s * s + c * c - 1.0) <= 4.5e-16
    s2, c2 = vecmath.sincos(-x)
    assert s2 == -s and c2 == c


@settings(max_examples=100, deadline=None)
@given(st.floats(1e6, 1e12))
def test_sin_cos_beyond_the_limit_is_the_c_library(x):
    assert vecmath.sin_cos(x) == (math.sin(x), math.cos(x))


def test_headings_beyond_the_vectorized_range_give_the_same_lengths():
    """Rows with a heading past SINCOS_MAX go to the fallback: a start and goal heading
    shifted by the same 2 pi k (or the goal's alone) leave every length unchanged."""
    rng = np.random.default_rng(3)
    n = 2000
    start = np.c_[rng.uniform(-5, 5, (n, 2)), rng.uniform(-np.pi, np.pi, n)]
    goal = np.c_[rng.uniform(-5, 5, (n, 2)), rng.uniform(-np.pi, np.pi, n)]
    shift = 2 * np.pi * rng.integers(10**6, 10**7, n)  # all beyond SINCOS_MAX
    both = start.copy(), goal.copy()
    both[0][:, 2] += shift
    both[1][:, 2] += shift
    # 2 pi k is not exact in floats: the headings move by up to ~1e-8 rad, the lengths
    # (at most ~15 radii here) by up to ~1e-7
    tol = 5e-7
    assert np.allclose(length_to_pose(*both, 1.0), length_to_pose(start, goal, 1.0), atol=tol)
    L, h = length_to_point(both[0], goal[:, :2], 1.0)
    L0, h0 = length_to_point(start, goal[:, :2], 1.0)
    assert np.allclose(L, L0, atol=tol)
    assert np.allclose(np.angle(np.exp(1j * (h - h0))), 0.0, atol=tol)


@settings(max_examples=60, deadline=None)
@given(st.floats(1e6, 1e300), st.floats(-np.pi, np.pi), st.floats(-8, 8), st.floats(-8, 8),
       st.sampled_from([1.0, -1.0]))
def test_paths_from_headings_near_the_float_limit_reach_their_goal(h0, b, gx, gy, sign):
    """A start heading of up to 1e300 rad (an angle only to its ulp, but a valid input):
    the path ends at the goal, its length is the batched one and at least the distance, the
    headings are in [-pi, pi). ``a - 2 pi floor(a / 2 pi)`` fails from |a| ~ 1e16 on, which
    gave negative lengths and paths that missed the goal before the reduction."""
    start, goal = (0.0, 0.0, sign * h0), (gx, gy, b)
    path = path_to_pose(start, goal, 1.0)
    assert np.allclose(path.end[:2], goal[:2], atol=1e-9)
    assert abs(math.remainder(path.end[2] - b, 2 * math.pi)) <= 1e-9
    L = float(length_to_pose(start, goal, 1.0))
    assert math.isclose(path.length, L, rel_tol=1e-12, abs_tol=1e-12)
    assert L >= math.hypot(gx, gy) - 1e-12
    to_point = path_to_point(start, goal[:2], 1.0)
    assert np.allclose(to_point.end[:2], goal[:2], atol=1e-9)
    length, heading = length_to_point(start, goal[:2], 1.0)
    assert math.isclose(to_point.length, float(length), rel_tol=1e-12, abs_tol=1e-12)
    assert -math.pi <= float(heading) < math.pi and -math.pi <= to_point.end[2] <= math.pi
    assert abs(math.remainder(to_point.end[2] - float(heading), 2 * math.pi)) <= 1e-9
