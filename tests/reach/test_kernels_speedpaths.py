"""The fast replacements inside :mod:`reach._kernels` against libm and the geometry they skip.

- ``atan2`` (table + short series, branch-free octants) within 2 ulp of ``math.atan2``.
- The octant bound that lets LSR / RSL skip their atan2 never exceeds t + q.
- The long CCC root is chosen by the sign of the root (``sgn``), not by a cross product:
  the cross product's sign is that of ``sgn`` wherever it is not rounding noise.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np
import pytest

from reach import _kernels as K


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
    # octant edges, axes and the table nodes
    k = np.arange(65) / 64.0
    y = np.concatenate([y, k, -k, np.ones(65), [1.0, -1.0, 0.0, 0.0, 1e-300, 5e-324]])
    x = np.concatenate([x, np.ones(65), np.ones(65), -k, [1.0, -1.0, 1.0, -1.0, -1.0, 1.0]])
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
