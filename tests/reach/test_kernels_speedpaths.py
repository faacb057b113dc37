"""The fast replacements inside :mod:`reach.dubins.kernels` against libm and the geometry they skip.

- ``atan2`` (Cephes's rational atan, branch-free octants) within 2 ulp of ``math.atan2``.
- The octant bound that lets LSR / RSL skip their atan2 never exceeds t + q.
- The long CCC root is chosen by the sign of the root (``sgn``), not by a cross product:
  the cross product's sign is that of ``sgn`` wherever it is not rounding noise.
- The acos-free bound that skips a long CCC root never exceeds its length, and the short
  CCC roots (tried only near degenerate configurations) never beat the result elsewhere;
  the long root's t + q decided by a wedge test (no atan2) agrees with atan2's.
- ``acos01`` (fdlibm's rational, no libm call) within 1 ulp of ``math.acos`` on [0, 1].
- The wedge test ``_ccw_within`` (one min / max, no short circuit) decides as the
  short-circuit form it replaced, on random vectors and at its tolerance edges.
- The long CCC root's wedge test run before its acos (``_wedge_sides``, with tq <= pi
  decided by sin(tq) > 1e-6) says "outside" only where ``_ccw_within`` does, and a root
  it skips is never shorter than ``_long_ccc_bound`` + 2 pi; a version that trusts the
  inner side for any tq fails both.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np
import pytest

from reach.dubins import kernels as K


@nb.njit
def _atan2_loop(y, x, out):
    for i in range(y.shape[0]):
        out[i] = K.atan2(y[i], x[i])


def _ulps(a, ref):
    return np.abs(a - ref) / np.spacing(np.abs(ref))


def test_atan2_within_2_ulp_of_libm():
    rng = np.random.default_rng(7)
    n = 10**6
    y = rng.standard_normal(n) * np.exp(rng.uniform(-20, 20, n))
    x = rng.standard_normal(n) * np.exp(rng.uniform(-20, 20, n))
    # octant edges, axes, a grid on [0, 1] and the edge of the reduction's two ranges
    k = np.concatenate([np.arange(65) / 64.0, 0.66 + np.arange(-4, 5) * 2.0**-52])
    one = np.ones(len(k))
    y = np.concatenate([y, k, -k, one, [1.0, -1.0, 0.0, 0.0, 1e-300, 5e-324]])
    x = np.concatenate([x, one, one, -k, [1.0, -1.0, 1.0, -1.0, -1.0, 1.0]])
    out = np.empty_like(y)
    _atan2_loop(y, x, out)
    ref = np.arctan2(y, x)
    assert _ulps(out, ref).max() <= 2.0


@pytest.mark.parametrize("y, x", [(0.0, 0.0), (-0.0, 0.0), (0.0, -0.0), (-0.0, -0.0),
                                  (0.0, -1.0), (-0.0, -1.0), (1.0, 0.0), (-1.0, -0.0)])
def test_atan2_signed_zeros_as_libm(y, x):
    got = K.atan2(y, x)
    ref = math.atan2(y, x)
    assert got == ref and math.copysign(1.0, got) == math.copysign(1.0, ref)


def _cross_rule(w, vx, vy):
    """The long root's sgn per CCC word by the cross product (as the kernel used to)."""
    D = math.hypot(vx, vy)
    cd = min(D / 4.0, 1.0)
    delta = math.acos(cd)
    sd = math.sin(delta)
    ux, uy = vx / D, vy / D
    longs = []
    for sgn in (-1.0, 1.0):
        ex = ux * cd - sgn * uy * sd
        ey = uy * cd + sgn * ux * sd
        cr = (-ex) * (vy / 2.0 - ey) - (-ey) * (vx / 2.0 - ex)
        longs.append(cr > 0.0 if w == 5 else cr < 0.0)
    return longs


def test_long_ccc_root_is_the_sign_rule():
    rng = np.random.default_rng(3)
    D = np.concatenate([np.exp(rng.uniform(math.log(1e-9), math.log(4.0), 20000)),
                        4.0 - np.exp(rng.uniform(-40, 0, 2000)), [4.0 * (1 - 1e-16)]])
    ang = rng.uniform(-math.pi, math.pi, D.size)
    for w in (4, 5):
        for d, a in zip(D, ang, strict=True):
            if d >= 4.0:
                continue
            longs = _cross_rule(w, d * math.cos(a), d * math.sin(a))
            assert longs == ([False, True] if w == 5 else [True, False])


@nb.njit
def _sincos_loop(a, s, c):
    for i in range(a.shape[0]):
        s[i], c[i] = K.sincos(a[i])


@pytest.mark.parametrize("span", [1.0, 10.0, 1e3, 1e5, 1e7])
def test_sincos_within_1_ulp_of_libm(span):
    rng = np.random.default_rng(11)
    a = rng.uniform(-span, span, 10**6)
    k = np.arange(-8, 9)
    edges = k * (math.pi / 4)
    a = np.concatenate([a, k * (math.pi / 2), edges, np.nextafter(edges, 9)])
    s = np.empty_like(a)
    c = np.empty_like(a)
    _sincos_loop(a, s, c)
    for got, ref in ((s, np.sin(a)), (c, np.cos(a))):
        assert np.all(np.abs(got - ref) <= np.spacing(np.abs(ref)) + 1e-20)


def test_sincos_special_values():
    s, c = K.sincos(-0.0)
    assert (s, c) == (0.0, 1.0) and math.copysign(1.0, s) == -1.0
    assert K.sincos(0.0) == (0.0, 1.0)
    for a in (math.inf, -math.inf, math.nan):
        assert all(math.isnan(v) for v in K.sincos(a))


@nb.njit
def _arc_pair_gap(wx, wy, m, out):
    for i in range(wx.shape[0]):
        t = K.mod2pi(K.atan2(wy[i], wx[i]))
        q = K.mod2pi(t - m[i])
        out[i] = t + q - K._arc_pair_bound(wx[i], wy[i], m[i])


def test_arc_pair_bound_is_a_lower_bound():
    rng = np.random.default_rng(5)
    n = 10**6
    ang = np.concatenate([rng.uniform(-math.pi, math.pi, n),
                          np.arange(-8, 9) * (math.pi / 4), [-1e-12, 1e-12, -1e-17]])
    wx = np.cos(ang) * np.exp(rng.uniform(-5, 5, ang.size))
    wy = np.sin(ang) * np.exp(rng.uniform(-5, 5, ang.size))
    m = rng.uniform(0.0, 2 * math.pi, ang.size)
    # m at, and within rounding of, the angle itself (q snapped to 0) and at 0
    m[: n // 10] = np.mod(ang[: n // 10], 2 * math.pi)
    m[n // 10: n // 5] = np.mod(ang[n // 10: n // 5] + 1e-12, 2 * math.pi)
    m[n // 5: n // 5 + 1000] = 0.0
    gap = np.empty(ang.size)
    _arc_pair_gap(wx, wy, m, gap)
    assert gap.min() >= 0.0


@nb.njit
def _long_root_gap(x, y, b, out):
    """Per CCC word, the long root's t + p + q and p + mod(t + q), less _long_ccc_bound."""
    for i in range(x.shape[0]):
        sb, cb = math.sin(b[i]), math.cos(b[i])
        for w in (4, 5):
            if w == 4:
                vx, vy = x[i] + sb, y[i] - cb + 1.0
            else:
                vx, vy = x[i] - sb, y[i] + cb - 1.0
            D = math.sqrt(vx * vx + vy * vy)
            if D > 4.0:
                out[i, w - 4] = np.nan
                out[i, w - 2] = np.nan
                continue
            cd = min(D / 4.0, 1.0)
            delta = math.acos(cd)
            p = math.pi + 2.0 * delta
            if w == 5:
                t = K.mod2pi(K.atan2(vy, vx) + delta + K.HALF_PI)
                q = K.mod2pi(b[i] - t + p)
                tq = K.mod2pi(b[i] + p)
                lb = K._long_ccc_bound(cd, b[i])
            else:
                t = K.mod2pi(K.HALF_PI - (K.atan2(vy, vx) - delta))
                q = K.mod2pi(p - b[i] - t)
                tq = K.mod2pi(p - b[i])
                lb = K._long_ccc_bound(cd, -b[i])
            out[i, w - 4] = t + p + q - lb
            out[i, w - 2] = p + tq - lb


@nb.njit
def _bound_gap(cd, c, out):
    for i in range(cd.shape[0]):
        p = math.pi + 2.0 * math.acos(cd[i])
        out[i] = p + K.mod2pi(c[i] + p) - K._long_ccc_bound(cd[i], c[i])


def test_long_ccc_bound_over_cd_and_the_wrap():
    rng = np.random.default_rng(13)
    n = 10**6
    cd = np.concatenate([rng.uniform(0.0, 1.0, n), 1.0 - np.exp(rng.uniform(-40, 0, n // 10)),
                         np.linspace(0.0, 1.0, 10001), [0.0, 1.0, np.nextafter(1.0, 0.0)]])
    p = math.pi + 2.0 * np.arccos(cd)
    # c puts c + p at, just before and just after a wrap, and anywhere
    k = rng.integers(-2, 3, cd.size) * 2 * math.pi
    off = rng.choice([0.0, 1e-16, -1e-16, 1e-11, -1e-11, 1e-9, -1e-9, 1e-3, -1e-3], cd.size)
    c = np.where(rng.uniform(size=cd.size) < 0.5, k - p + off, rng.uniform(-7, 7, cd.size))
    gap = np.empty_like(cd)
    _bound_gap(cd, c, gap)
    assert gap.min() >= 0.0
    far = np.abs(np.mod(c + p + math.pi, 2 * math.pi) - math.pi) > 0.1  # no wrap nearby
    assert gap[far].max() < 0.05  # and tight enough to prune


def _degenerate_poses(rng, n):
    """Goals on and near turning circles, co-located, b on multiples of 2 pi, D near 0 and 4."""
    a = rng.uniform(-math.pi, math.pi, n)
    k = rng.integers(-3, 4, n) * 2 * math.pi
    tiny = rng.choice([0.0, 1e-16, -1e-16, 5e-14, -5e-14, 1e-11, -1e-11, 1e-9, -1e-9], n)
    eps = np.exp(rng.uniform(math.log(1e-17), math.log(1e-1), n)) * rng.choice([0.0, 1.0], n)
    phi = rng.uniform(-math.pi, math.pi, n)
    r4 = 4 * (1 + rng.choice([-1, 1], n) * np.exp(rng.uniform(-40, -7, n)))
    r2 = 2 * (1 + rng.choice([-1, 1], n) * np.exp(rng.uniform(-40, -7, n)))
    sets = [
        (np.sin(a), 1 - np.cos(a), a + k + tiny),  # on the left start circle, tangent
        (np.sin(a), np.cos(a) - 1, -a + k + tiny),  # on the right start circle, tangent
        (np.sin(a), 1 - np.cos(a), rng.uniform(-7, 7, n)),
        (np.zeros(n), np.zeros(n), k + tiny),  # co-located
        (rng.uniform(-5, 5, n), np.zeros(n), k + tiny),  # on the x axis, b ~ 2 pi k
        (rng.uniform(-5, 5, n), rng.uniform(-5, 5, n), k),
        (np.sin(a) + eps * np.cos(phi), 1 - np.cos(a) + eps * np.sin(phi), a),  # LRL D ~ 0
        (-np.sin(a) + eps * np.cos(phi), np.cos(a) - 1 + eps * np.sin(phi), a),  # RLR D ~ 0
        (np.sin(a) + r4 * np.cos(phi), 1 - np.cos(a) + r4 * np.sin(phi), a),  # LRL D ~ 4
        (-np.sin(a) + r4 * np.cos(phi), np.cos(a) - 1 + r4 * np.sin(phi), a),  # RLR D ~ 4
        (-np.sin(a) + r2 * np.cos(phi), np.cos(a) + 1 + r2 * np.sin(phi), a),  # LSR d ~ 2
        (np.sin(a) + r2 * np.cos(phi), -1 - np.cos(a) + r2 * np.sin(phi), a),  # RSL d ~ 2
    ]
    return [np.ascontiguousarray(np.concatenate(c)) for c in zip(*sets, strict=True)]


def test_long_ccc_bound_never_exceeds_the_long_root():
    rng = np.random.default_rng(17)
    n = 10**5
    x, y, b = _degenerate_poses(rng, n)
    x = np.concatenate([x, rng.uniform(-5, 5, 10**6)])
    y = np.concatenate([y, rng.uniform(-5, 5, 10**6)])
    b = np.concatenate([b, rng.uniform(-math.pi, math.pi, 10**6)])
    gap = np.empty((x.size, 4))
    _long_root_gap(x, y, b, gap)
    assert np.nanmin(gap) >= 0.0


@nb.njit
def _short_root_gain(x, y, b, out):
    """How much both CCC roots improve on pose_word's result (> 0: pose_word missed one)."""
    for i in range(x.shape[0]):
        L, w, t, p, q = K.pose_word(x[i], y[i], b[i], True)
        sb, cb = K.sincos(b[i])
        both = K._ccc_both_roots(x[i] - sb, y[i] + cb, x[i] + sb, y[i] - cb, b[i],
                                 L, w, t, p, q)[0]
        out[i] = L - both


def test_short_ccc_roots_never_win_outside_their_gate():
    rng = np.random.default_rng(19)
    n = 10**5
    x, y, b = _degenerate_poses(rng, n)
    # around the gate (D, d^2 - 4 and the turn within 1e-6..1e-2 of degenerate)
    g = np.exp(rng.uniform(math.log(1e-6), math.log(1e-2), n))
    a = rng.uniform(-math.pi, math.pi, n)
    phi = rng.uniform(-math.pi, math.pi, n)
    rg = np.sqrt(4 + rng.choice([-1, 1], n) * g)
    xs = [x, np.sin(a) + g * np.cos(phi), -np.sin(a) + rg * np.cos(phi),
          rng.uniform(-2, 2, n) * g, rng.uniform(-5, 5, 10**6)]
    ys = [y, 1 - np.cos(a) + g * np.sin(phi), np.cos(a) + 1 + rg * np.sin(phi),
          np.zeros(n), rng.uniform(-5, 5, 10**6)]
    bs = [b, a, a, rng.choice([-1, 1], n) * g, rng.uniform(-math.pi, math.pi, 10**6)]
    x, y, b = (np.ascontiguousarray(np.concatenate(v)) for v in (xs, ys, bs))
    gain = np.empty(x.size)
    _short_root_gain(x, y, b, gain)
    assert gain.max() <= 1e-12


@pytest.mark.parametrize("x, y, b, length", [
    # LSR's centre distance 2 (1 - 5e-11), just outside CLIP_TOL: RL..R with a snapped arc
    (0.7813237627250895, 0.37586496789795487, 0.8920102020275653, 0.896776899686814),
    (0.6708732680942434, -0.2560600176620025, -0.6499908331656252, 0.7338735499960389),
    # b within ANGLE_SNAP of 0: mod2pi's snap makes RSR / LSL a full turn too long
    (-0.0011703853454105102, 0.0, -9.874831238243372e-11, 6.284355692344199),
    # goals on a start circle, heading tangent (pure arcs): LSL / RSR's straight ~1e-16
    (0.017489520148697382, 0.00015295335488019202, 6.300675719076335, 0.017490411896848856),
    (0.011261219675052635, -6.340954467010107e-05, -6.294446764873613, 0.011261457704025979),
])
def test_degenerate_pairs_the_short_ccc_roots_decide(x, y, b, length):
    assert K.pose_word(x, y, b, False)[0] == pytest.approx(length, rel=1e-14)
    assert K.pose_word(x, y, b, True)[0] == pytest.approx(length, rel=1e-14)


@nb.njit
def _ccc_wedge_vs_atan2(x, y, b, out):
    """For LRL / RLR winners: the length (no atan2), the long root's t + p + q by atan2, and
    the t + p + q of segments=True; nan for other winners."""
    for i in range(x.shape[0]):
        L, w, _, _, _ = K.pose_word(x[i], y[i], b[i], False)
        out[i, :] = np.nan
        if w < 4:
            continue
        _, _, t1, p1, q1 = K.pose_word(x[i], y[i], b[i], True)
        sb, cb = math.sin(b[i]), math.cos(b[i])
        if w == 4:
            vx, vy = x[i] + sb, y[i] - cb + 1.0
        else:
            vx, vy = x[i] - sb, y[i] + cb - 1.0
        delta = math.acos(min(math.sqrt(vx * vx + vy * vy) / 4.0, 1.0))
        p = math.pi + 2.0 * delta
        if w == 5:
            t = K.mod2pi(K.atan2(vy, vx) + delta + K.HALF_PI)
            q = K.mod2pi(b[i] - t + p)
        else:
            t = K.mod2pi(K.HALF_PI - (K.atan2(vy, vx) - delta))
            q = K.mod2pi(p - b[i] - t)
        out[i, 0] = L
        out[i, 1] = t + p + q
        out[i, 2] = t1 + p1 + q1


def test_long_ccc_wedge_test_agrees_with_atan2():
    rng = np.random.default_rng(23)
    n = 10**6
    x = np.concatenate([rng.uniform(-5, 5, n), rng.uniform(-1, 1, n)])
    y = np.concatenate([rng.uniform(-5, 5, n), rng.uniform(-1, 1, n)])
    b = np.concatenate([rng.uniform(-math.pi, math.pi, n), rng.uniform(-7, 7, n)])
    out = np.empty((x.size, 3))
    _ccc_wedge_vs_atan2(x, y, b, out)
    ccc = ~np.isnan(out[:, 0])
    assert ccc.sum() > n // 20
    L, ref, seg = out[ccc].T
    assert np.abs(L - ref).max() <= 1e-12 * L.max()
    assert np.abs(L - seg).max() <= 1e-12 * L.max()


@nb.njit
def _acos01_loop(x, out):
    for i in range(x.shape[0]):
        out[i] = K.acos01(x[i])


def test_acos01_within_1_ulp_of_libm():
    rng = np.random.default_rng(29)
    x = np.concatenate([rng.uniform(0.0, 1.0, 10**6), 1.0 - np.exp(rng.uniform(-40, 0, 10**5)),
                        np.exp(rng.uniform(-40, 0, 10**5)), np.linspace(0.0, 1.0, 100001),
                        np.nextafter(0.5, [0.0, 1.0]), [0.0, 0.5, 1.0, np.nextafter(1.0, 0.0)]])
    out = np.empty_like(x)
    _acos01_loop(x, out)
    ref = np.arccos(x)
    assert out[-2] == 0.0 and out[-4] == ref[-4]
    ok = ref > 0.0
    assert _ulps(out[ok], ref[ok]).max() <= 1.0


def _ccw_within_ref(vx, vy, norm, c, s, m):
    """The short-circuit form _ccw_within had before it was made branch-free."""
    tol = K.ANGLE_SNAP * norm
    cross_m = vx * s - vy * c
    if m <= math.pi:
        return vy >= -tol and cross_m >= -tol and vx * (1.0 + c) + vy * s >= -tol
    return not (vy < -tol and cross_m < -tol)


@nb.njit
def _ccw_within_loop(vx, vy, m, out):
    for i in range(vx.shape[0]):
        norm = math.sqrt(vx[i] * vx[i] + vy[i] * vy[i])
        s, c = math.sin(m[i]), math.cos(m[i])
        out[i] = K._ccw_within(vx[i], vy[i], norm, c, s, m[i])


def test_ccw_within_decides_as_the_short_circuit_form():
    rng = np.random.default_rng(31)
    n = 200000
    m = np.concatenate([rng.uniform(0.0, K.TWO_PI, n), np.full(n // 4, math.pi),
                        np.full(n // 4, 0.0), np.nextafter(math.pi, [0.0, 7.0]).repeat(n // 8),
                        rng.choice([1e-12, 1e-10, 1e-8], n // 4)])
    k = m.size
    th = rng.uniform(-math.pi, math.pi, k)
    # directions on and around the wedge's edges (0, m, their opposites) within ~tol
    edge = rng.integers(0, 5, k)
    base = np.choose(edge, [th, np.zeros(k), m, np.full(k, math.pi), m + math.pi])
    jit = rng.choice([0.0, 1.0], k) * rng.choice([-1, 1], k) * np.exp(rng.uniform(-30, -18, k))
    r = np.exp(rng.uniform(-3, 4, k))
    vx = r * np.cos(base + jit)
    vy = r * np.sin(base + jit)
    out = np.empty(k, np.bool_)
    _ccw_within_loop(vx, vy, m, out)
    norm = np.sqrt(vx * vx + vy * vy)
    ref = np.array([_ccw_within_ref(vx[i], vy[i], norm[i], math.cos(m[i]), math.sin(m[i]), m[i])
                    for i in range(k)])
    assert (out == ref).all()
    assert 0.2 < out.mean() < 0.8  # both outcomes, many near the edges


@nb.njit
def _wedge_sides_loop(vx, vy, m, thr, out):
    """_ccw_within, and the pre-acos rule's "outside" (selection by sin m > thr)."""
    for i in range(vx.shape[0]):
        norm = math.sqrt(vx[i] * vx[i] + vy[i] * vy[i])
        s, c = math.sin(m[i]), math.cos(m[i])
        inner, outer = K._wedge_sides(vx[i], vy[i], c, s)
        ntol = -K.ANGLE_SNAP * norm
        out[i, 0] = K._ccw_within(vx[i], vy[i], norm, c, s, m[i])
        out[i, 1] = (inner if m[i] <= math.pi else outer) >= ntol
        out[i, 2] = (inner if s > thr else outer) < ntol


@pytest.mark.parametrize("thr, sound", [(1e-6, True), (-2.0, False)])
def test_wedge_sides_before_acos_only_says_outside_where_ccw_within_does(thr, sound):
    rng = np.random.default_rng(37)
    n = 200000
    near_pi = np.nextafter(math.pi, [0.0, 7.0]).repeat(n // 8)
    m = np.concatenate([rng.uniform(0.0, K.TWO_PI, n), np.full(n // 4, math.pi), near_pi,
                        np.full(n // 4, 0.0), rng.choice([1e-12, 1e-10, 1e-8, 1e-7], n // 4),
                        K.TWO_PI - rng.choice([1e-8, 1e-7, 1e-6, 1e-3], n // 4),
                        math.pi + rng.choice([-1e-6, -1e-8, 1e-8, 1e-6], n // 4)])
    k = m.size
    th = rng.uniform(-math.pi, math.pi, k)
    edge = rng.integers(0, 5, k)
    base = np.choose(edge, [th, np.zeros(k), m, np.full(k, math.pi), m + math.pi])
    jit = rng.choice([0.0, 1.0], k) * rng.choice([-1, 1], k) * np.exp(rng.uniform(-30, -5, k))
    r = np.exp(rng.uniform(-3, 4, k))
    vx = r * np.cos(base + jit)
    vy = r * np.sin(base + jit)
    out = np.empty((k, 3), np.bool_)
    _wedge_sides_loop(vx, vy, m, thr, out)
    within, same, pre_out = out.T
    assert (within == same).all()  # the sides are _ccw_within's
    wrong = pre_out & within
    if sound:
        assert not wrong.any()
        assert pre_out.mean() > 0.2  # and it skips often
    else:
        assert wrong.any()


@nb.njit
def _pre_acos_skip_gap(x, y, b, thr, out):
    """Per CCC word whose long root the pre-acos rule skips (as in pose_word, selection by
    sin(tq) > thr): the root's t + p + q by atan2 less lb + 2 pi; nan where not skipped."""
    for i in range(x.shape[0]):
        sb, cb = K.sincos(b[i])
        for w in (4, 5):
            out[i, w - 4] = np.nan
            if w == 4:
                vx, vy = x[i] + sb, y[i] - cb + 1.0
            else:
                vx, vy = x[i] - sb, y[i] + cb - 1.0
            D = math.sqrt(vx * vx + vy * vy)
            if D > 4.0 or D < K._SHORT_CCC_NEAR:
                continue
            cd = min(D / 4.0, 1.0)
            sd = math.sqrt((1.0 - cd) * (1.0 + cd))
            c2 = (cd - sd) * (cd + sd)
            s2 = 2.0 * cd * sd
            if w == 5:
                stq = -(sb * c2 + cb * s2)
                inner, outer = K._wedge_sides(-(vy * cd + vx * sd), vx * cd - vy * sd,
                                              sb * s2 - cb * c2, stq)
            else:
                stq = c2 * sb - s2 * cb
                inner, outer = K._wedge_sides(vy * cd - vx * sd, vx * cd + vy * sd,
                                              -(c2 * cb + s2 * sb), stq)
            if (inner if stq > thr else outer) >= -K.ANGLE_SNAP * D:
                continue
            delta = math.acos(cd)
            p = math.pi + 2.0 * delta
            if w == 5:
                t = K.mod2pi(K.atan2(vy, vx) + delta + K.HALF_PI)
                q = K.mod2pi(b[i] - t + p)
                lb = K._long_ccc_bound(cd, b[i])
            else:
                t = K.mod2pi(K.HALF_PI - (K.atan2(vy, vx) - delta))
                q = K.mod2pi(p - b[i] - t)
                lb = K._long_ccc_bound(cd, -b[i])
            out[i, w - 4] = t + p + q - (lb + K.TWO_PI)


@pytest.mark.parametrize("thr, sound", [(1e-6, True), (-2.0, False)])
def test_pre_acos_skip_never_exceeds_the_long_root(thr, sound):
    rng = np.random.default_rng(41)
    n = 10**6
    x = np.concatenate([rng.uniform(-5, 5, n), rng.uniform(-1, 1, n)])
    y = np.concatenate([rng.uniform(-5, 5, n), rng.uniform(-1, 1, n)])
    b = np.concatenate([rng.uniform(-math.pi, math.pi, n), rng.uniform(-7, 7, n)])
    gap = np.empty((x.size, 2))
    _pre_acos_skip_gap(x, y, b, thr, gap)
    skipped = ~np.isnan(gap)
    assert skipped.sum() > n // 10
    if sound:
        assert gap[skipped].min() >= 0.0
    else:
        assert gap[skipped].min() < -1.0
