"""The closed-form pieces of a Dubins reachable-set boundary, and its regimes.

Boundary (Cockayne & Hall 1975; optimal words from Bui, Soueres, Boissonnat & Laumond
1994). Write L = v T / R = omega T for the normalised path length and work in the vehicle's
frame at unit radius (start at the origin heading +x, turning circles centred at (0, +-1)).
Every boundary point is either the end of an optimal path of length exactly L, of the words
LS, RS (arc a, then straight L - a) or RL, LR (arc a, then the opposite arc L - a > pi, which
ends inside a turning circle), or a point of a turning circle reached by a plain arc shorter
than L, where t jumps (inside the circle the vehicle needs a loop) and the set stops although
t < T there. The set is symmetric about the start's heading line; in the upper half

- ``L <= pi``: LS front a in [0, L], then the left circle back to the start ("arc");
- ``pi < L <= L_FRONTS_MEET``: LS front, then the RL curve a in [0, a_M] into the left
  circle up to its second crossing M of the circle, then the circle back to the start
  ("notch");
- ``L_FRONTS_MEET < L < 2 pi``: the LS and RS fronts meet behind the start, which encloses one
  hole (region behind the start and the two notches); outer boundary LS a in [0, a_1], hole
  boundary LS a in [a_2, L], RL a in [0, a_M], circle arc ("hole");
- ``2 pi <= L < L_HOLES_END``: two holes, one in each turning circle, each bounded by an RL
  (LR) curve a in [a_P, a_M] and a circle arc ("two-holes");
- ``L >= L_HOLES_END``: simply connected, bounded by the LS and RS fronts ("simple").

Here a_1, a_2 are the roots of the LS front's crossing of the heading line,
``1 - cos a + (L - a) sin a = 0``, and a_P, a_M are the roots of
``2 sin(a / 2) + sin(L - 3 a / 2) = 0`` (the RL end point on the left circle). Every piece
is a closed form in its parameter (its points, arc length and the Green integral of its
area), so :func:`reach.sets.reachable.reachable_boundary` needs no grid and no contouring.

A piece is (word, p0, p1, ...): an upper-half word ``"LS"``, ``"RL"`` or ``"L"`` (the left
turning circle) with its parameter running from p0 to p1 in traversal order (LS, RL: the
first arc a; "L": the angle along the circle from the start). Lower-half pieces are their
mirror images (x, -y), words :data:`MIRROR_WORD`.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

__all__ = [
    "L_FRONTS_MEET",
    "L_HOLES_END",
    "MIRROR_WORD",
    "loop_pieces",
    "piece_green",
    "piece_length",
    "piece_parameter",
    "piece_points",
    "regime_loops",
]

TWO_PI = 2.0 * math.pi

#: Normalised length omega*T at which the LS and RS fronts first meet behind the start (at
#: (-R, 0) in the vehicle frame): 1 + 3 pi / 2. Beyond it the set has a hole.
L_FRONTS_MEET = 1.0 + 1.5 * math.pi

#: Normalised length omega*T from which the set is simply connected again (the two holes in
#: the turning circles close): the double root of 2 sin(a/2) + sin(L - 3a/2) in a.
L_HOLES_END = 6.59058035826409

_ROOT_XTOL = 1e-15



def _ls(a, L):
    """LS end points and the direction of increasing a, as (x, y, tx, ty)."""
    sgm = L - a
    ca, sa = np.cos(a), np.sin(a)
    return sa + sgm * ca, 1.0 - ca + sgm * sa, -sa, ca


def _rl(a, L):
    u = L - 2.0 * a
    ca, sa, cu, su = np.cos(a), np.sin(a), np.cos(u), np.sin(u)
    dx, dy = ca - cu, -(sa + su)
    norm = np.hypot(dx, dy)
    return 2.0 * sa + su, 2.0 * ca - 1.0 - cu, dx / norm, dy / norm


def _arc(phi, L):
    c, s = np.cos(phi), np.sin(phi)
    return s, 1.0 - c, c, s


def piece_length(word, p0, p1, L):
    """Exact arc length of an upper-half piece from p0 to p1 (unit radius).

    Parameters
    ----------
    word : str
        ``"LS"``, ``"RL"`` or ``"L"`` (an upper-half piece).
    p0, p1 : float
        The piece's parameter at its first and last point (rad; module docstring).
    L : float
        Normalised path length omega T (rad, unit turning radius).

    Returns
    -------
    float
        The arc length (in turning radii: multiply by R for a length).
    """
    if word == "LS":  # speed L - a
        return abs(0.5 * ((L - p0) ** 2 - (L - p1) ** 2))
    if word == "RL":  # speed 4 sin((L - a) / 2), second arc L - a in (pi, 2 pi)
        return abs(8.0 * (math.cos(0.5 * (L - p1)) - math.cos(0.5 * (L - p0))))
    return abs(p1 - p0)


def piece_parameter(word, p0, p1, L, sigma):
    """Parameter at arc length ``sigma`` from the piece's first point (towards p1).

    Parameters
    ----------
    word : str
        ``"LS"``, ``"RL"`` or ``"L"`` (an upper-half piece).
    p0, p1 : float
        The piece's parameter at its first and last point (rad; module docstring).
    L : float
        Normalised path length omega T (rad, unit turning radius).
    sigma : float or ndarray
        Arc length from the point at p0 (unit radius), in [0, :func:`piece_length`].

    Returns
    -------
    float or ndarray
        The parameter (rad) at ``sigma``, same shape as ``sigma``.
    """
    sgn = math.copysign(1.0, p1 - p0)
    if word == "LS":
        return L - np.sqrt(np.maximum((L - p0) ** 2 - sgn * 2.0 * sigma, 0.0))
    if word == "RL":
        c = np.clip(math.cos(0.5 * (L - p0)) + sgn * sigma / 8.0, -1.0, 1.0)
        return L - 2.0 * np.arccos(c)
    return p0 + sgn * sigma


def piece_green(word, p0, p1, L):
    """Closed-form integral of x dy - y dx along the upper piece from p0 to p1.

    Parameters
    ----------
    word : str
        ``"LS"``, ``"RL"`` or ``"L"`` (an upper-half piece).
    p0, p1 : float
        The piece's parameter at its first and last point (rad; module docstring).
    L : float
        Normalised path length omega T (rad, unit turning radius).

    Returns
    -------
    float
        The piece's share of the loop's x dy - y dx integral, which is twice the enclosed
        area (unit radius; vehicle frame).
    """
    if word == "LS":

        def F(a):
            s = L - a
            return -(s**3) / 3.0 - s * math.cos(a) - math.sin(a)

    elif word == "RL":

        def F(a):
            return -6.0 * a - 6.0 * math.sin(L - a) + 2.0 * math.sin(a) + math.sin(L - 2.0 * a)

    else:

        def F(p):
            return p - math.sin(p)

    return F(p1) - F(p0)


_EVAL = {"LS": _ls, "RL": _rl, "L": _arc}

MIRROR_WORD = {"LS": "RS", "RL": "LR", "L": "R"}
"""The word of each upper-half piece's mirror image."""


def piece_points(word, p, L):
    """Points of an upper-half piece at parameters ``p`` and its unit tangent in the direction
    of increasing parameter, as (x, y, tx, ty) (unit radius, vehicle frame).

    Parameters
    ----------
    word : str
        ``"LS"``, ``"RL"`` or ``"L"`` (an upper-half piece).
    p : float or ndarray
        Parameters along the piece (rad).
    L : float
        Normalised path length omega T (rad, unit turning radius).

    Returns
    -------
    x, y, tx, ty : float or ndarray
        Points (unit radius; vehicle frame: start at the origin heading +x) and the unit
        tangent, each of the shape of ``p``.
    """
    return _EVAL[word](p, L)


# --------------------------------------------------------------------------- regimes


def _y_ls(a, L):
    return 1.0 - math.cos(a) + (L - a) * math.sin(a)


def _g_rl(a, L):
    return 2.0 * math.sin(0.5 * a) + math.sin(L - 1.5 * a)


def _dg_rl(a, L):
    return 0.5 * (2.0 * math.cos(0.5 * a) - 3.0 * math.cos(L - 1.5 * a))


def _rl_circle_angle(a, L, wrap_positive):
    x = 2.0 * math.sin(a) + math.sin(L - 2.0 * a)
    y = 2.0 * math.cos(a) - 1.0 - math.cos(L - 2.0 * a)
    phi = math.atan2(x, 1.0 - y)
    return phi % TWO_PI if wrap_positive else phi


def regime_loops(L):
    """Regime and loops as lists of upper-half pieces (word, p0, p1, first_on_level_set).

    Each loop is ``(upper pieces, mirrored)``: ``mirrored`` True means the loop continues with
    the mirror images of its upper pieces in reverse order (a loop symmetric about the
    heading line); False means the loop is made of its listed pieces alone; ``"lower"`` means
    it is made of the mirror images of its listed pieces, in the listed order.

    Parameters
    ----------
    L : float
        Normalised path length omega T (rad, unit turning radius).

    Returns
    -------
    regime : str
        ``"arc"``, ``"notch"``, ``"hole"``, ``"two-holes"`` or ``"simple"``.
    loops : list of (list of tuple, bool or str)
        Each loop's upper pieces (word, p0, p1, first_on_level_set) and its ``mirrored`` flag.
    """
    pi = math.pi
    if L >= 7.0:  # well past L_HOLES_END; below it the holes are found, not assumed
        a1 = brentq(_y_ls, pi, 1.5 * pi, args=(L,), xtol=_ROOT_XTOL)
        return "simple", [([("LS", 0.0, a1, True)], True)]
    if L >= TWO_PI:
        a1 = brentq(_y_ls, pi, 1.5 * pi, args=(L,), xtol=_ROOT_XTOL)
        # g is unimodal on [L - 2 pi, pi] with g' < 0 at the left end and g' > 0 at a = 2.
        lo, hi = L - TWO_PI, pi
        a_min = brentq(_dg_rl, lo, 2.0, args=(L,), xtol=_ROOT_XTOL)
        loops = [([("LS", 0.0, a1, True)], True)]
        if _g_rl(a_min, L) < 0.0:
            g_lo = _g_rl(lo, L)
            a_p = lo if g_lo <= 0.0 else brentq(_g_rl, lo, a_min, args=(L,), xtol=_ROOT_XTOL)
            a_m = brentq(_g_rl, a_min, hi, args=(L,), xtol=_ROOT_XTOL)
            phi_p = _rl_circle_angle(a_p, L, False)
            phi_m = _rl_circle_angle(a_m, L, False)
            loops.append(([("RL", a_p, a_m, False), ("L", phi_m, phi_p, False)], False))
            loops.append(([("L", phi_p, phi_m, False), ("RL", a_m, a_p, False)], "lower"))
            return "two-holes", loops
        return "simple", loops
    if L <= pi:
        return "arc", [([("LS", 0.0, L, True), ("L", L, 0.0, True)], True)]
    g0 = _g_rl(0.0, L)
    a_m = 0.0 if g0 >= 0.0 else brentq(_g_rl, 0.0, L - pi, args=(L,), xtol=_ROOT_XTOL)
    phi_m = _rl_circle_angle(a_m, L, True)
    inner = [("RL", 0.0, a_m, True), ("L", phi_m, 0.0, False)]
    if L <= L_FRONTS_MEET:
        return "notch", [([("LS", 0.0, L, True), *inner], True)]
    a1 = brentq(_y_ls, pi, 1.5 * pi, args=(L,), xtol=_ROOT_XTOL)
    a2 = brentq(_y_ls, 1.5 * pi, L, args=(L,), xtol=_ROOT_XTOL)
    return "hole", [([("LS", 0.0, a1, True)], True), ([("LS", a2, L, True), *inner], True)]


def loop_pieces(upper, mirrored):
    """Full piece list: (word_upper, p0, p1, first_on_level_set, mirror) in loop order.

    Parameters
    ----------
    upper : list of tuple
        A loop's upper pieces (word, p0, p1, first_on_level_set), from :func:`regime_loops`.
    mirrored : bool or str
        Its flag from :func:`regime_loops` (True, False or ``"lower"``).

    Returns
    -------
    list of tuple
        (word_upper, p0, p1, first_on_level_set, mirror) for every piece of the loop, in
        traversal order; ``mirror`` True for a mirror image (x, -y).
    """
    if mirrored == "lower":  # a loop made of mirror images only (the lower hole)
        return [(w, p0, p1, f, True) for (w, p0, p1, f) in upper]
    pieces = [(w, p0, p1, f, False) for (w, p0, p1, f) in upper]
    if mirrored:
        for w, p0, p1, _ in reversed(upper):
            # It starts at the upper piece's last point: for LS (J or X_1) t = T; for RL (M,
            # on the circle) and for a circle arc (the start) t < T.
            pieces.append((w, p1, p0, w == "LS", True))
    return pieces
