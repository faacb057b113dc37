"""The OCP's seeds are the closed form's candidates, unchanged by their move to
:mod:`reach.dubins.words`: against the plain-Python formulas :mod:`ocp.words` evaluated word
by word before (kept here as the oracle: other arithmetic, ``math``'s functions, no
tolerances), the same labels in the same order and the same segments to rounding, for
targets 1e-4 radii or more from every boundary where a word appears or degenerates (there
the old formulas cancelled digits, and a CCC middle arc of 2 pi was reduced to 0).
"""

from __future__ import annotations

import math

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from ocp.words import point_seeds, pose_seeds
from reach.dubins import DubinsPath

SETTINGS = settings(derandomize=True, max_examples=300, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])
coord = st.floats(-8.0, 8.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)
angle = st.floats(-7.0, 7.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)
radius = st.floats(0.2, 3.0, allow_nan=False, allow_infinity=False)

_TWO_PI = 2.0 * math.pi
_HALF_PI = 0.5 * math.pi


def _mod2pi(a: float) -> float:
    r = a - _TWO_PI * math.floor(a / _TWO_PI)
    return 0.0 if r >= _TWO_PI - 1e-10 else r


def _local(start, target, radius: float) -> tuple[float, float]:
    x0, y0, h0 = (float(v) for v in start)
    dx, dy = float(target[0]) - x0, float(target[1]) - y0
    c, s = math.cos(h0), math.sin(h0)
    return (c * dx + s * dy) / radius, (-s * dx + c * dy) / radius


def _point_words(x: float, y: float) -> list[tuple[str, str, tuple[float, float]]]:
    """(label, word, unit-radius segments) of every feasible word to the local point."""
    out = []
    for word, cy in (("LS", 1.0), ("RS", -1.0)):
        qy = y - cy
        r2 = x * x + qy * qy - 1.0
        if r2 < 0.0:
            continue  # the point is inside this turning circle: no tangent
        s = math.sqrt(r2)
        if cy > 0:
            t = _mod2pi(math.atan2(qy * s + x, x * s - qy))
        else:
            t = _mod2pi(-math.atan2(qy * s - x, x * s + qy))
        out.append((word, word, (t, s)))
    for word, cy in (("LR", 1.0), ("RL", -1.0)):
        qy = y - cy
        rho = math.hypot(x, qy)
        if rho < 1.0 or rho > 3.0:
            continue
        delta = math.acos(min((rho * rho + 3.0) / (4.0 * rho), 1.0))
        base = math.atan2(qy, x)
        for sgn, tag in ((-1.0, "-"), (1.0, "+")):
            a = base + sgn * delta
            c2x, c2y = 2.0 * math.cos(a), cy + 2.0 * math.sin(a)
            g = math.atan2(y - c2y, x - c2x)
            if cy > 0:
                t, u = _mod2pi(a + _HALF_PI), _mod2pi(a + math.pi - g)
            else:
                t, u = _mod2pi(_HALF_PI - a), _mod2pi(g - a - math.pi)
            out.append((word + tag, word, (t, u)))
    return out


def _pose_words(x: float, y: float, b: float) -> list[tuple[str, str, tuple[float, ...]]]:
    """(label, word, unit-radius segments) of every feasible word to the local pose."""
    sb, cb = math.sin(b), math.cos(b)
    lfx, lfy, rfx, rfy = x - sb, y + cb, x + sb, y - cb
    out = []
    vx, vy = lfx, lfy - 1.0  # LSL
    th = math.atan2(vy, vx)
    out.append(("LSL", "LSL", (_mod2pi(th), math.hypot(vx, vy), _mod2pi(b - th))))
    vx, vy = rfx, rfy + 1.0  # RSR
    th = math.atan2(vy, vx)
    out.append(("RSR", "RSR", (_mod2pi(-th), math.hypot(vx, vy), _mod2pi(th - b))))
    vx, vy = rfx, rfy - 1.0  # LSR
    d2 = vx * vx + vy * vy - 4.0
    if d2 >= 0.0:
        p = math.sqrt(d2)
        th = math.atan2(vy * p + 2.0 * vx, vx * p - 2.0 * vy)
        out.append(("LSR", "LSR", (_mod2pi(th), p, _mod2pi(th - b))))
    vx, vy = lfx, lfy + 1.0  # RSL
    d2 = vx * vx + vy * vy - 4.0
    if d2 >= 0.0:
        p = math.sqrt(d2)
        th = math.atan2(vy * p - 2.0 * vx, vx * p + 2.0 * vy)
        out.append(("RSL", "RSL", (_mod2pi(-th), p, _mod2pi(b - th))))
    for word, cy, fx, fy in (("RLR", -1.0, rfx, rfy), ("LRL", 1.0, lfx, lfy)):
        vx, vy = fx, fy - cy
        dist = math.hypot(vx, vy)
        if dist > 4.0:
            continue
        base = math.atan2(vy, vx)
        delta = math.acos(min(dist / 4.0, 1.0))
        for sgn, tag in ((-1.0, "-"), (1.0, "+")):
            a = base + sgn * delta
            c2x, c2y = 2.0 * math.cos(a), cy + 2.0 * math.sin(a)
            g = math.atan2(fy - c2y, fx - c2x)
            if word == "RLR":
                segs = (_mod2pi(_HALF_PI - a), _mod2pi(g - a - math.pi), _mod2pi(g + _HALF_PI - b))
            else:
                segs = (_mod2pi(a + _HALF_PI), _mod2pi(a + math.pi - g),
                        _mod2pi(b - g - 1.5 * math.pi))
            out.append((word + tag, word, segs))
    return out


def _seeds(start, target, radius, words) -> list[tuple[str, DubinsPath]]:
    start_t = tuple(float(v) for v in start)
    tgt = np.asarray(target, float)
    scale = max(1.0, float(np.hypot(tgt[0] - start_t[0], tgt[1] - start_t[1])) / radius)
    out = []
    for label, word, segs in words:
        path = DubinsPath(start_t, float(radius), word, tuple(radius * s for s in segs))
        end = np.asarray(path.at(path.length))
        miss = math.hypot(end[0] - tgt[0], end[1] - tgt[1]) / radius
        if len(tgt) == 3:
            miss = max(miss, abs(math.sin(0.5 * (end[2] - tgt[2]))))
        if miss <= 1e-6 * scale:  # drop words whose geometry degenerated at a bound
            out.append((label, path))
    return out


def reference_point_seeds(start, point, radius):
    return _seeds(start, point, radius, _point_words(*_local(start, point, radius)))


def reference_pose_seeds(start, goal, radius):
    x, y = _local(start, goal, radius)
    return _seeds(start, goal, radius, _pose_words(x, y, float(goal[2]) - float(start[2])))


def _centres(cfg, R):
    x, y, h = (float(v) for v in cfg)
    return ((x - R * math.sin(h), y + R * math.cos(h)),
            (x + R * math.sin(h), y - R * math.cos(h)))


def _generic(start, target, R) -> bool:
    """Whether ``target`` is 1e-4 R or more from every word's boundary."""
    (sl, sr), gap = _centres(start, R), 1e-4
    if math.dist(start[:2], target[:2]) < gap * R:
        return False
    if len(target) == 2:
        rho = [math.dist(c, target) / R for c in (sl, sr)]
        return all(min(abs(r - 1.0), abs(r - 3.0)) >= gap for r in rho)
    gl, gr = _centres(target, R)
    d = [math.dist(sl, gr) / R, math.dist(sr, gl) / R, math.dist(sl, gl) / R,
         math.dist(sr, gr) / R]
    return min(abs(d[0] - 2.0), abs(d[1] - 2.0), *(min(v, abs(v - 4.0)) for v in d[2:])) >= gap


def _same(new, ref, radius):
    assert [s.label for s in new] == [label for label, _ in ref]
    for s, (_, path) in zip(new, ref, strict=True):
        assert s.path.word == path.word and s.path.start == path.start
        assert np.allclose(s.path.segments, path.segments, rtol=0.0, atol=1e-9 * radius)


@SETTINGS
@given(st.tuples(coord, coord, angle), st.tuples(coord, coord, angle), radius)
def test_pose_seeds_unchanged(start, goal, R):
    assume(_generic(start, goal, R))
    _same(pose_seeds(start, goal, R), reference_pose_seeds(start, goal, R), R)


@SETTINGS
@given(st.tuples(coord, coord, angle), st.tuples(coord, coord), radius)
def test_point_seeds_unchanged(start, point, R):
    assume(_generic(start, point, R))
    _same(point_seeds(start, point, R), reference_point_seeds(start, point, R), R)
