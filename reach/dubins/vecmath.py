"""atan2, acos and sincos in plain arithmetic, so that LLVM can vectorize a loop over them.

A loop that calls the C library's ``atan2`` (or ``sin``, ``cos``, ``acos``) cannot be
vectorized; these have no call and no branch (the conditional expressions become selects)
and are inlined by LLVM (numba's ``forceinline``). They are the rational and polynomial
approximations of Cephes (S. L. Moshier, *Methods and Programs for Mathematical Functions*,
1989; the coefficients as in Cephes' atan.c, asin.c and sin.c).

Accuracy, against the C library on 10^6 values per range (``tests/reach/dubins/test_vecmath.py``):
within 5e-16 for :func:`atan2` and :func:`acos`, and for :func:`sincos` on
|x| <= ``SINCOS_MAX``. Beyond that the reduction by pi / 2 in three parts loses digits:
:func:`sin_cos` falls back on the C library there, and a vectorized loop must send such
rows elsewhere.

Why hand-written: the C library's functions keep a numba loop scalar, NumPy's SIMD ufuncs
cannot be called from a numba loop, and Intel SVML is unusable with PyPI's llvmlite (numba
reports "Using SVML Patched LLVM: False"). The "function" lines of ``dubins-defense bench``
measure each against the C library's, per value in the same numba loop.
"""

from __future__ import annotations

import math

from reach.dubins.jit import inlined

PI = math.pi
PI_LO = 1.2246467991473531772e-16  # pi - PI
PIO2, PIO4 = 0.5 * math.pi, 0.25 * math.pi
PIO2_LO, PIO4_LO = 0.5 * PI_LO, 0.25 * PI_LO
TAN_PI_8 = 0.41421356237309504880  # tan(pi / 8)
SINCOS_MAX = 1e6
"""Largest |x| (rad) for which :func:`sincos` holds its accuracy."""
TWO_OVER_PI = 2.0 / math.pi
PIO2_1, PIO2_2, PIO2_3 = (1.57079625129699707031, 7.54978941586159635335e-8,
                          5.39030285815811905290e-15)  # pi / 2 in three parts


@inlined
def atan_small(u):
    """atan(u) for |u| <= tan(pi / 8): u + u^3 P(u^2) / Q(u^2) (Cephes atan.c)."""
    z = u * u
    p = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z
          - 7.500855792314704667340e1) * z - 1.228866684490136173410e2) * z \
        - 6.485021904942025371773e1
    q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z
          + 4.328810604912902668951e2) * z + 4.853903996359136964868e2) * z \
        + 1.945506571482613964425e2
    return u + u * z * (p / q)


@inlined
def atan2(y, x):
    """The angle of (x, y), in [-pi, pi], as ``math.atan2`` (but atan2(+-0, -0) = +-0).

    With m = min(|x|, |y|) and M = max(|x|, |y|): atan(m / M), or, where m / M > tan(pi / 8),
    pi / 4 + atan((m - M) / (m + M)); then folded to the octant of (x, y).
    """
    ax, ay = abs(x), abs(y)
    swap = ay > ax
    big, small = (ay, ax) if swap else (ax, ay)
    upper = small > TAN_PI_8 * big
    num = small - big if upper else small
    den = small + big if upper else (big if big > 0.0 else 1.0)
    a = atan_small(num / den)
    a = (a + PIO4_LO) + PIO4 if upper else a
    a = (PIO2_LO - a) + PIO2 if swap else a
    a = (PI_LO - a) + PI if x < 0.0 else a
    return math.copysign(a, y)


@inlined
def asin_small(a):
    """asin(a) for |a| <= 1 / 2: a + a^3 P(a^2) / Q(a^2) (Cephes asin.c)."""
    z = a * a
    p = ((((4.253011369004428248960e-3 * z - 6.019598008014123785661e-1) * z
           + 5.444622390564711410273e0) * z - 1.626247967210700244449e1) * z
         + 1.956261983317594739197e1) * z - 8.198089802484824371615e0
    q = ((((z - 1.474091372988853791896e1) * z + 7.049610280856842141659e1) * z
          - 1.471791292232726029859e2) * z + 1.395105614657485689735e2) * z \
        - 4.918853881490881290097e1
    return a + a * z * (p / q)


@inlined
def acos(x):
    """acos(x) for x in [-1, 1] (nan outside): 2 asin(sqrt((1 - |x|) / 2)) for |x| > 1 / 2,
    else pi / 2 - asin(|x|); then pi less that for x < 0."""
    ax = abs(x)
    near_one = ax > 0.5
    s = asin_small(math.sqrt(0.5 - 0.5 * ax) if near_one else ax)
    r = 2.0 * s if near_one else ((PIO4 - s) + PIO2_LO) + PIO4
    return (PI - r) + PI_LO if x < 0.0 else r


@inlined
def sincos(x):
    """(sin x, cos x) for |x| <= ``SINCOS_MAX``: x = n pi / 2 + r, |r| <= pi / 4, then the
    Cephes polynomials of r and the quadrant n mod 4."""
    n = math.floor(x * TWO_OVER_PI + 0.5)
    r = ((x - n * PIO2_1) - n * PIO2_2) - n * PIO2_3
    z = r * r
    s = r + r * z * (-1.66666666666666307295e-1 + z * (8.33333333332211858878e-3 + z * (
        -1.98412698295895385996e-4 + z * (2.75573136213857245213e-6 + z * (
            -2.50507477628578072866e-8 + z * 1.58962301576546568060e-10)))))
    c = 1.0 - 0.5 * z + z * z * (4.16666666666665929218e-2 + z * (
        -1.38888888888730564116e-3 + z * (2.48015872888517045348e-5 + z * (
            -2.75573141792967388112e-7 + z * (2.08757008419747316778e-9
                                              - z * 1.13585365213876817300e-11)))))
    q = int(n) & 3
    sn, cs = (c, s) if q & 1 else (s, c)
    return (-sn if q & 2 else sn), (-cs if (q + 1) & 2 else cs)


@inlined
def sin_cos(x):
    """(sin x, cos x) for any x: :func:`sincos`, or the C library beyond ``SINCOS_MAX``."""
    if abs(x) <= SINCOS_MAX:
        return sincos(x)
    return math.sin(x), math.cos(x)


@inlined
def reduced(a):
    """``a``, or where |a| > ``SINCOS_MAX`` the same angle in [-pi, pi] (from the C library's
    sine and cosine, which reduce exactly): ``a - 2 pi floor(a / 2 pi)`` is garbage from
    |a| ~ 1e16 on, and gave negative lengths."""
    return a if abs(a) <= SINCOS_MAX else atan2(math.sin(a), math.cos(a))
