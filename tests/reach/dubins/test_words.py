"""The enumeration of every candidate word (:mod:`reach.dubins.words`).

- the closed form's path is one of the candidates (to the bit: the same word functions), and
  no candidate is shorter but to rounding (the closed form skips CC and CCC words where they
  cannot win, which decides ties at a vanishing length);
- every feasible candidate's path ends at its target (the segments are that word's own);
- which words are feasible agrees with the geometry of the turning circles (an independent
  oracle: tangents exist where circles are apart, a middle circle where they are close);
- bad input is refused as by the single-path functions.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import reach.dubins as D

SETTINGS = settings(derandomize=True, max_examples=200, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])

coord = st.floats(-20.0, 20.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)
angle = st.floats(-7.0, 7.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)
radius = st.floats(0.1, 5.0, allow_nan=False, allow_infinity=False)
config = st.tuples(coord, coord, angle)


def _miss(path, target) -> float:
    """Distance of the path's end from ``target`` (length), and its heading error (rad)."""
    end = path.end
    d = math.hypot(end[0] - target[0], end[1] - target[1])
    return max(d, abs(math.sin(0.5 * (end[2] - target[2])))) if len(target) == 3 else d


@SETTINGS
@given(config, config, radius, st.booleans())
def test_the_closed_form_is_the_shortest_candidate(start, goal, R, pose):
    target = goal if pose else goal[:2]
    words = (D.pose_words if pose else D.point_words)(start, target, R)
    labels = D.POSE_CANDIDATES if pose else D.POINT_CANDIDATES
    assert [w.label for w in words] == list(labels)
    closed = (D.path_to_pose if pose else D.path_to_point)(start, target, R)
    assert closed in [w.path for w in words]
    scale = max(R, *map(abs, start[:2]), *map(abs, goal[:2]))
    best = min(w.length for w in words)
    batched = D.length_to_pose(start, goal, R) if pose else D.length_to_point(start, target, R)[0]
    assert best == pytest.approx(closed.length, rel=0.0, abs=1e-12 * scale)
    assert best == pytest.approx(float(batched), rel=0.0, abs=1e-12 * scale)
    for w in words:
        if w.path is not None:
            assert w.path.word == w.word and _miss(w.path, target) <= 1e-8 * scale, w.label


def _centres(cfg, R):
    """The left and right turning-circle centres of a configuration (length)."""
    x, y, h = cfg
    return ((x - R * math.sin(h), y + R * math.cos(h)),
            (x + R * math.sin(h), y - R * math.cos(h)))


def test_feasible_words_agree_with_the_circles():
    """CSC inner tangents exist where the circles are >= 2R apart, a CCC middle circle where
    they are <= 4R apart; LS/RS where the point is outside the circle, LR/RL where it is 1R
    to 3R from the first centre (cases within 1e-6 R of a boundary skipped)."""
    rng = np.random.default_rng(29)
    checked = 0
    for _ in range(3000):
        R = float(rng.uniform(0.2, 3.0))
        s = (*rng.uniform(-5, 5, 2), rng.uniform(-4, 4))
        g = (*rng.uniform(-5, 5, 2), rng.uniform(-4, 4))
        (sl, sr), (gl, gr) = _centres(s, R), _centres(g, R)
        gap = {"LSR": math.dist(sl, gr), "RSL": math.dist(sr, gl),
               "RLR": math.dist(sr, gr), "LRL": math.dist(sl, gl)}
        rows = {w.label: w.path is not None for w in D.pose_words(s, g, R)}
        for word, d in gap.items():
            edge = 2.0 if word in ("LSR", "RSL") else 4.0
            if abs(d / R - edge) < 1e-6:
                continue
            expected = d / R > edge if edge == 2.0 else d / R < edge
            labels = [word] if edge == 2.0 else [word + "-", word + "+"]
            assert all(rows[lb] == expected for lb in labels), (s, g, R, word)
            checked += 1
        assert rows["LSL"] and rows["RSR"]
        p = g[:2]
        rows = {w.label: w.path is not None for w in D.point_words(s, p, R)}
        for word, c in (("LS", sl), ("RS", sr), ("LR", sl), ("RL", sr)):
            rho = math.dist(c, p) / R
            if min(abs(rho - 1.0), abs(rho - 3.0)) < 1e-6:
                continue
            expected = rho > 1.0 if word in ("LS", "RS") else 1.0 < rho < 3.0
            labels = [word] if word in ("LS", "RS") else [word + "-", word + "+"]
            assert all(rows[lb] == expected for lb in labels), (s, p, R, word)
            checked += 1
    assert checked > 20000


@pytest.mark.parametrize("call, args, match", [
    (D.pose_words, ((0, 0), (1, 1, 0), 1.0), "start"),
    (D.pose_words, ((0, 0, 0), (1, 1, math.nan), 1.0), "goal"),
    (D.point_words, ((0, 0, 0), (1, 1), 0.0), "radius"),
    (D.point_words, ((0, 0, 0), (1e160, 1), 1.0), "turning radii"),
])
def test_bad_input_is_refused(call, args, match):
    with pytest.raises(ValueError, match=match):
        call(*args)
