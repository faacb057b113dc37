"""Oracles shared by the reach.dubins tests.

Three independent ways to get a Dubins length, none of which calls :mod:`reach`:

- :func:`ref_word_lengths`: the six pose words in the (d, alpha, beta) formulation of
  Shkel & Lumelsky / LaValle, numpy-vectorized, both CCC roots, every candidate checked by
  integrating its end point (a wrong formula gives ``inf``, never a plausible number).
- :func:`brute_force_pose`: shooting over the first arc. For each word the first arc ``t`` is
  scanned on a dense grid; the rest of the word is fixed by one tangency condition whose sign
  changes are refined by ``brentq``. Slow, for single cases.
- OMPL's ``DubinsStateSpace`` (:func:`ompl_space`, :func:`ompl_length`, :func:`ompl_letters`).

Frame: global, heading from +x counter-clockwise, lengths in the units of the radius.
"""

from __future__ import annotations

import functools
import math
from types import SimpleNamespace

import numpy as np
import pytest
from scipy.optimize import brentq

TWO_PI = 2.0 * math.pi
WORDS = ("LSL", "LSR", "RSL", "RSR", "RLR", "LRL")  # same order as reach.dubins.POSE_WORDS
SIGN = {"L": 1.0, "S": 0.0, "R": -1.0}


def wrap(a):
    """Angle to [-pi, pi)."""
    return (np.asarray(a, float) + math.pi) % TWO_PI - math.pi


def _m2p(a):
    return np.mod(a, TWO_PI)


def integrate(x, y, psi, letter, s, radius):
    """Move ``s`` (length) along one segment of ``letter``; arrays broadcast."""
    if letter == "S":
        return x + s * np.cos(psi), y + s * np.sin(psi), psi + 0.0 * s
    k = SIGN[letter]
    psi1 = psi + k * s / radius
    return (
        x + k * radius * (np.sin(psi1) - np.sin(psi)),
        y - k * radius * (np.cos(psi1) - np.cos(psi)),
        psi1,
    )


def endpoint(start, word, segments, radius):
    """End configuration (heading unwrapped) of ``word`` with ``segments`` from ``start``."""
    x, y, psi = (np.asarray(v, float) for v in np.moveaxis(np.asarray(start, float), -1, 0))
    segments = np.asarray(segments, float)
    for i, letter in enumerate(word):
        x, y, psi = integrate(x, y, psi, letter, segments[..., i], radius)
    return np.stack([x, y, psi], axis=-1)


def pose_error(a, b):
    """Position distance and heading distance mod 2*pi between configurations (..., 3)."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    dpos = np.hypot(a[..., 0] - b[..., 0], a[..., 1] - b[..., 1])
    return dpos, np.abs(wrap(a[..., 2] - b[..., 2]))


def ref_word_lengths(start, goal, radius, check_tol=1e-7):
    """Per-word shortest length (length units), shape (n, 6) in ``WORDS`` order, inf if none.

    (d, alpha, beta) formulas (Shkel & Lumelsky 2001; LaValle, Planning Algorithms 15.3); both
    CCC roots; each candidate is integrated and dropped unless it ends on the goal to
    ``check_tol`` (relative to the radius).
    """
    start = np.atleast_2d(np.asarray(start, float))
    goal = np.atleast_2d(np.asarray(goal, float))
    start, goal = np.broadcast_arrays(start, goal)
    R = np.broadcast_to(np.asarray(radius, float), start.shape[:-1])
    dx = (goal[:, 0] - start[:, 0]) / R
    dy = (goal[:, 1] - start[:, 1]) / R
    d = np.hypot(dx, dy)
    th = np.arctan2(dy, dx)
    a = _m2p(start[:, 2] - th)
    b = _m2p(goal[:, 2] - th)
    sa, ca, sb, cb = np.sin(a), np.cos(a), np.sin(b), np.cos(b)
    cab = np.cos(a - b)
    cand = {w: [] for w in WORDS}
    with np.errstate(invalid="ignore"):
        # LSL
        p2 = 2 + d * d - 2 * cab + 2 * d * (sa - sb)
        t1 = np.arctan2(cb - ca, d + sa - sb)
        cand["LSL"].append((_m2p(t1 - a), np.sqrt(p2), _m2p(b - t1)))
        # RSR
        p2 = 2 + d * d - 2 * cab + 2 * d * (sb - sa)
        t1 = np.arctan2(ca - cb, d - sa + sb)
        cand["RSR"].append((_m2p(a - t1), np.sqrt(p2), _m2p(t1 - b)))
        # LSR
        p2 = -2 + d * d + 2 * cab + 2 * d * (sa + sb)
        p = np.sqrt(p2)
        t2 = np.arctan2(-ca - cb, d + sa + sb) - np.arctan2(-2.0, p)
        cand["LSR"].append((_m2p(t2 - a), p, _m2p(t2 - b)))
        # RSL
        p2 = d * d - 2 + 2 * cab - 2 * d * (sa + sb)
        p = np.sqrt(p2)
        t2 = np.arctan2(ca + cb, d - sa - sb) - np.arctan2(2.0, p)
        cand["RSL"].append((_m2p(a - t2), p, _m2p(b - t2)))
        # RLR, both roots
        c = (6 - d * d + 2 * cab + 2 * d * (sa - sb)) / 8
        for p in (_m2p(TWO_PI - np.arccos(c)), np.arccos(c)):
            t = _m2p(a - np.arctan2(ca - cb, d - sa + sb) + p / 2)
            cand["RLR"].append((t, p, _m2p(a - b - t + p)))
        # LRL, both roots
        c = (6 - d * d + 2 * cab + 2 * d * (sb - sa)) / 8
        for p in (_m2p(TWO_PI - np.arccos(c)), np.arccos(c)):
            t = _m2p(-a - np.arctan2(ca - cb, d + sa - sb) + p / 2)
            cand["LRL"].append((t, p, _m2p(b - a - t + p)))
    out = np.full((len(d), 6), np.inf)
    # the formulas live in the frame rotated by th: start (0, 0, a), goal (d, 0, b)
    unit = np.zeros_like(start)
    unit[:, 2] = a
    unit_goal = np.stack([d, np.zeros_like(d), b], axis=-1)
    for j, w in enumerate(WORDS):
        for t, p, q in cand[w]:
            seg = np.stack([t, p, q], axis=-1)
            ok = np.all(np.isfinite(seg), axis=-1)
            seg = np.where(ok[:, None], seg, 0.0)
            end = endpoint(unit, w, seg, 1.0)
            dp, dh = pose_error(end, unit_goal)
            ok &= (dp < check_tol * np.maximum(1.0, d)) & (dh < check_tol)
            L = np.where(ok, (t + p + q) * R, np.inf)
            out[:, j] = np.minimum(out[:, j], np.where(np.isnan(L), np.inf, L))
    return out


def best_two(word_lengths):
    """(best length, best word index, second-best length over the other words)."""
    order = np.argsort(word_lengths, axis=-1)
    idx = np.arange(len(word_lengths))
    return word_lengths[idx, order[:, 0]], order[:, 0], word_lengths[idx, order[:, 1]]


def brute_force_pose(start, goal, radius, n_grid=100_001):
    """Shortest Dubins length found by shooting over the first arc; returns (length, word).

    For CSC words the straight must be tangent to the goal's final circle; for CCC words the
    middle circle must touch it. Both are one equation in the first arc ``t``, scanned on
    ``n_grid`` points of [0, 2*pi] and refined by ``brentq``. Every candidate is integrated
    and kept only if it ends on the goal (1e-8 relative).
    """
    x0, y0, h0 = (float(v) for v in start)
    gx, gy, gh = (float(v) for v in goal)
    R = float(radius)
    c, s = math.cos(h0), math.sin(h0)
    X = (c * (gx - x0) + s * (gy - y0)) / R
    Y = (-s * (gx - x0) + c * (gy - y0)) / R
    B = gh - h0
    goal_u = np.array([X, Y, B])
    t_grid = np.linspace(0.0, TWO_PI, n_grid)
    best = (math.inf, None)

    for w in WORDS:
        k1, k2, k3 = (SIGN[ch] for ch in w)
        C3 = np.array([X - k3 * math.sin(B), Y + k3 * math.cos(B)])

        def state(t, k1=k1):
            psi = k1 * t
            px = k1 * np.sin(psi)
            py = -k1 * (np.cos(psi) - 1.0)
            return px, py, psi

        if k2 == 0.0:

            def resid(t, k3=k3, C3=C3):
                px, py, psi = state(t)
                vx = C3[0] - px + k3 * np.sin(psi)
                vy = C3[1] - py - k3 * np.cos(psi)
                return np.cos(psi) * vy - np.sin(psi) * vx

            def finish(t, k3=k3, C3=C3):
                px, py, psi = state(t)
                vx = C3[0] - px + k3 * math.sin(psi)
                vy = C3[1] - py - k3 * math.cos(psi)
                p = math.cos(psi) * vx + math.sin(psi) * vy
                if p < -1e-9:
                    return None
                q = (k3 * (B - psi)) % TWO_PI
                return (t, max(p, 0.0), q)

        else:

            def resid(t, k2=k2, C3=C3):
                px, py, psi = state(t)
                mx = px - k2 * np.sin(psi)
                my = py + k2 * np.cos(psi)
                return np.hypot(C3[0] - mx, C3[1] - my) - 2.0

            def finish(t, k2=k2, k3=k3, C3=C3):
                px, py, psi = state(t)
                mx = px - k2 * math.sin(psi)
                my = py + k2 * math.cos(psi)
                phi = math.atan2(C3[1] - my, C3[0] - mx)
                psi_t = phi + k2 * math.pi / 2
                p = (k2 * (psi_t - psi)) % TWO_PI
                q = (k3 * (B - psi_t)) % TWO_PI
                return (t, p, q)

        r = resid(t_grid)
        flat = t_grid[np.abs(r) < 1e-13]
        if len(flat) > 64:  # a whole family (coincident circles): sample it
            flat = flat[np.linspace(0, len(flat) - 1, 64).astype(int)]
        roots = list(flat)
        for i in np.nonzero(np.sign(r[:-1]) * np.sign(r[1:]) < 0)[0]:
            roots.append(brentq(resid, t_grid[i], t_grid[i + 1], xtol=1e-15, rtol=1e-15))
        for t in roots:
            seg = finish(t)
            if seg is None:
                continue
            for seg_ in (seg, (seg[0], seg[1], 0.0 if seg[2] > TWO_PI - 1e-9 else seg[2])):
                end = endpoint(np.zeros(3), w, np.array(seg_), 1.0)
                dp, dh = pose_error(end, goal_u)
                if dp < 1e-8 * max(1.0, math.hypot(X, Y)) and dh < 1e-8:
                    L = sum(seg_) * R
                    if L < best[0]:
                        best = (L, w)
    return best


# --------------------------------------------------------------------------- OMPL


@functools.cache
def ompl_space(radius: float):
    from ompl import base as ob

    return ob.DubinsStateSpace(float(radius), False)


def _state(sp, cfg):
    st = sp.allocState()
    st.setX(float(cfg[0]))
    st.setY(float(cfg[1]))
    st.setYaw(float(cfg[2]))
    return st


def ompl_length(start, goal, radius):
    """OMPL's forward (non-symmetric) Dubins distance, one float per row."""
    start = np.atleast_2d(start)
    goal = np.atleast_2d(goal)
    start, goal = np.broadcast_arrays(start, goal)
    R = np.broadcast_to(np.asarray(radius, float), start.shape[:-1])
    out = np.empty(len(start))
    for i in range(len(start)):
        sp = ompl_space(float(R[i]))
        out[i] = sp.distance(_state(sp, start[i]), _state(sp, goal[i]))
    return out


def ompl_states(start, goal, radius, fracs):
    """OMPL's interpolated configurations at fractions ``fracs`` of the path; (k, 3)."""
    sp = ompl_space(float(radius))
    a, b, o = _state(sp, start), _state(sp, goal), sp.allocState()
    out = []
    for f in fracs:
        sp.interpolate(a, b, float(f), o)
        out.append((o.getX(), o.getY(), o.getYaw()))
    return np.array(out)


def ompl_letters(start, goal, radius, segments, length, min_seg=1e-6):
    """Letters OMPL's path has at the midpoint of each of ``segments`` (ours).

    At the midpoint ``m`` of each segment longer than ``min_seg * radius`` the heading of
    OMPL's interpolated state is read at ``m - h`` and ``m + h`` (``h`` a quarter of the
    segment): a turn of about ``+2h/R`` is L, ``-2h/R`` R, about 0 S. Shorter segments give
    ``"."`` (their letter is immaterial). Also returns OMPL's states at the midpoints.
    """
    letters, mids = [], []
    s0 = 0.0
    for seg in segments:
        if seg <= min_seg * radius:
            letters.append(".")
            s0 += seg
            continue
        m, h = s0 + 0.5 * seg, 0.25 * seg
        st = ompl_states(start, goal, radius, [(m - h) / length, m / length, (m + h) / length])
        turn = float(wrap(st[2, 2] - st[0, 2]))
        expect = 2 * h / radius
        if abs(turn) < 0.25 * expect:
            letters.append("S")
        elif abs(turn - expect) < 0.25 * expect:
            letters.append("L")
        elif abs(turn + expect) < 0.25 * expect:
            letters.append("R")
        else:
            letters.append("?")
        mids.append((m, st[1]))
        s0 += seg
    return "".join(letters), mids


def mask_word(word, segments, radius, min_seg=1e-6):
    pairs = zip(word, segments, strict=True)
    return "".join(ch if seg > min_seg * radius else "." for ch, seg in pairs)


ORACLES = SimpleNamespace(
    wrap=wrap,
    integrate=integrate,
    endpoint=endpoint,
    pose_error=pose_error,
    ref_word_lengths=ref_word_lengths,
    best_two=best_two,
    brute_force_pose=brute_force_pose,
    ompl_length=ompl_length,
    ompl_states=ompl_states,
    ompl_letters=ompl_letters,
    mask_word=mask_word,
)


@pytest.fixture(scope="session")
def oracles():
    """The oracles above, as one namespace."""
    return ORACLES
