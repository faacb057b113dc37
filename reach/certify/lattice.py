"""Compiled kernels of the guaranteed-region search (:mod:`reach.certify.guaranteed`).

Frame: whatever frame the intruder and the defender share (the callers use the head-on local
frame). Lengths in the paper's units, times in its time units, angles in radians.

The margin m = t_D(x) - t of an intruder at x at time t is certified along a path piece by
events, not by dense samples, using one fact: outside the defender's two turning circles its
free-heading time t_D is continuous and 1/v_D-Lipschitz (its shortest path there is CS, and
the gradient of a CS length is the unit arrival heading), so along any intruder path with
speed nu < v_D the margin strictly *decreases* while the path stays outside the circles. The
minimum of m over a piece (made of up to three constant-turn segments) is therefore attained
at one of

- the end of the piece;
- an entry into, or a touch of, a turning circle (t_D jumps up across the circle; the lower,
  outside limit counts). Entries are computed analytically (line-circle and circle-circle
  intersections) and evaluated at the entry point pushed radially out by 1e-12 R_D. A piece
  through the defender's own position x_D, where the two circles touch, touches both there
  (t_D = 0);
- inside a circle, where t_D is not Lipschitz near the circle (gradient ~ 1/sqrt(distance)).
  There t_D > pi R_D / v_D (its infimum over the interior, approached at the far end of the
  circle; checked numerically on 4e6 points), and m is evaluated at ``n`` uniform samples of
  the piece wherever that bound does not already exceed the running minimum: not a rigorous
  bound between samples (reported paths are re-certified by
  :func:`reach.certify.certificate.path_margin`).

With a capture radius eps > 0 (``dfd.eps``), t_D is the time to come within eps
(``reach.dubins.disk.disk_length``) and the same events hold with the circles of radius
R_D + eps about the turning centres: outside them t_D,eps = t_D - eps / v_D (fact 3 of
:mod:`reach.dubins.disk`), so the margin decreases there as before; t_D,eps is continuous
across them; inside them it has no bound like pi R_D / v_D (it is 0 near x_D): an inside sample is
skipped only where the straight-line bound (|x - x_D| - eps) / v_D already exceeds the
running minimum. At eps = 0 every kernel runs the point-capture code as before.

The defender ``dfd`` is a :class:`reach.certify.defender.DefenderRecord`; a gate
pose on turning circle c (0 left, 1 right) sits at angle theta on it, pushed out by
:data:`GATE_OFFSET` R_D. Segments are (kind, length) with kind +1 L, -1 R, 0 S, integrated
by :func:`reach.dubins.kernels.advance`.

Why this module is long: its kernels are one call graph compiled together (the margin
events of :func:`piece_margin` under the sweep, the polishing of the anchors, the leg and
gate margins, the Nelder-Mead over a gate pose, and the two batched fields over them), and
it is one entry of numba's cache sources (:data:`reach.dubins.jit.KERNEL_SOURCES`); split,
each part would be read only with the others open.
"""

from __future__ import annotations

import math

import numpy as np

from reach.dubins import kernels as K
from reach.dubins.disk import disk_length
from reach.dubins.jit import compiled, in_threads

GATE_OFFSET = 1e-9
"""Relative push of a gate pose off the defender's turning circle (outside, where t_D is
the lower limit of its jump)."""


@compiled
def centre(dfd, c):
    """Centre of the defender's turning circle ``c``: 0 left, 1 right."""
    return (dfd.lx, dfd.ly) if c == 0 else (dfd.rx, dfd.ry)


@compiled
def t_D(dfd, px, py):
    """The defender's free-heading minimum time to (px, py) (to within eps of it when the
    capture radius dfd.eps is > 0)."""
    if dfd.eps > 0.0:
        return disk_length(dfd.x, dfd.y, dfd.heading, dfd.radius, dfd.eps, px, py)[0] / dfd.speed
    # K.point_length's length, without the arrival heading, from the record's sin and cos
    lx, ly = K.rotate_in(dfd.x, dfd.y, dfd.sin, dfd.cos, px, py, dfd.radius)
    return K.point_word(lx, ly)[0] * dfd.radius / dfd.speed


@compiled
def inside(dfd, px, py):
    """1 / 2 when (px, py) is strictly inside the defender's left / right turning circle
    (of radius R_D + eps with a capture radius eps)."""
    R2 = (dfd.radius + dfd.eps) ** 2 if dfd.eps > 0.0 else dfd.radius * dfd.radius
    if (px - dfd.lx) ** 2 + (py - dfd.ly) ** 2 < R2:
        return 1
    if (px - dfd.rx) ** 2 + (py - dfd.ry) ** 2 < R2:
        return 2
    return 0


@compiled
def deep_inside_bound(dfd, px, py):
    """pi R_D / v_D where the closed eps-disk about (px, py) lies inside one open turning
    circle (every point of it has t_D > pi R_D / v_D there), else 0: a lower bound of
    t_D,eps."""
    R = dfd.radius - dfd.eps
    if R > 0.0 and min((px - dfd.lx) ** 2 + (py - dfd.ly) ** 2,
                       (px - dfd.rx) ** 2 + (py - dfd.ry) ** 2) < R * R:
        return math.pi * dfd.radius / dfd.speed
    return 0.0


@compiled
def segment_starts(x, y, psi, R, k1, l1, k2, l2):
    """The configurations at the ends of the first two of up to three constant-turn
    segments: ((x2, y2, p2), (x3, y3, p3)), the starts of the second and the third."""
    x2, y2, p2 = K.advance(x, y, psi, k1, l1, R)
    return (x2, y2, p2), K.advance(x2, y2, p2, k2, l2, R)


@compiled
def point_from(x, y, psi, x2, y2, p2, x3, y3, p3, R, k1, l1, k2, l2, k3, l3, s):
    """(x, y, heading) at arc length s along up to three constant-turn segments from (x, y,
    psi), given the starts of the second and third (:func:`segment_starts`): at most one
    :func:`reach.dubins.kernels.advance` per point."""
    if s <= l1:
        return K.advance(x, y, psi, k1, s, R)
    r = s - l1
    if l2 + l3 <= 0.0:
        return x2, y2, p2
    if r <= l2:
        return K.advance(x2, y2, p2, k2, r, R)
    r -= l2
    if l3 <= 0.0:
        return x3, y3, p3
    return K.advance(x3, y3, p3, k3, min(r, l3), R)


@compiled
def circle_entries(x, y, psi, R, k, ln, cx, cy, RD):
    """Where one segment (k = +1 L, -1 R, 0 S, from (x, y, psi)) enters or touches the
    circle (cx, cy, RD): (count, s1, s2), count in 0..2 arc lengths in (0, ln], in order
    found (no array: the kernels call this for every primitive)."""
    tol = 1e-12 * (RD + R)
    if k == 0:
        ux = math.cos(psi)
        uy = math.sin(psi)
        wx = x - cx
        wy = y - cy
        b = ux * wx + uy * wy
        c = wx * wx + wy * wy - RD * RD
        disc = b * b - c
        if disc < -tol * RD:
            return 0, 0.0, 0.0
        sq = math.sqrt(max(disc, 0.0))
        s1 = -b - sq  # the entry (or the touching point when disc ~ 0)
        if 0.0 < s1 <= ln:
            return 1, s1, 0.0
        return 0, 0.0, 0.0
    # arc: intersect the path's own circle (centre ca, radius R) with the defender's
    ax = x - k * R * math.sin(psi)
    ay = y + k * R * math.cos(psi)
    dx = cx - ax
    dy = cy - ay
    d = math.hypot(dx, dy)
    if d > R + RD + tol or d < abs(RD - R) - tol or d == 0.0:
        return 0, 0.0, 0.0
    a = (R * R - RD * RD + d * d) / (2.0 * d)
    hh = math.sqrt(max(R * R - a * a, 0.0))
    ex = dx / d
    ey = dy / d
    phi0 = math.atan2(y - ay, x - ax)
    n = 0
    found = (0.0, 0.0)
    for sg in (-1.0, 1.0):
        qx = ax + a * ex - sg * hh * ey
        qy = ay + a * ey + sg * hh * ex
        th = math.atan2(qy - ay, qx - ax)
        sv = R * K.mod2pi(k * (th - phi0))
        if sv <= 0.0 or sv > ln:
            continue
        # entering when the velocity points into the defender's circle
        hd = psi + k * sv / R
        if (qx - cx) * math.cos(hd) + (qy - cy) * math.sin(hd) <= tol:
            found = (sv, 0.0) if n == 0 else (found[0], sv)
            n += 1
        if hh == 0.0:
            break
    return n, found[0], found[1]


@compiled
def piece_margin(x, y, psi, R, k1, l1, k2, l2, k3, l3, t0, nu, dfd, n, eps):
    """Certified lower margin over a piece of up to three segments entered at time t0.

    Events as in the module docstring: analytic circle entries and touches (outside limit),
    ``n`` uniform samples inside the circles where the bound pi R_D / v_D - t does not
    already exceed the running minimum, and the end. Returns (lower, end margin); stops
    early, returning the value, once lower <= eps.
    """
    RD = dfd.radius
    vD = dfd.speed
    t_in = math.pi * RD / vD
    eps_D = dfd.eps
    if eps_D > 0.0:  # capture radius: the circles where t_D,eps = t_D - eps / v_D ends
        RD = RD + eps_D
    L = l1 + l2 + l3
    (x2, y2, p2), (x3, y3, p3) = segment_starts(x, y, psi, R, k1, l1, k2, l2)
    # the end first: the minimum is the same in any order, and a small running minimum lets
    # the inside samples below be skipped by their bound
    px, py, _ = point_from(x, y, psi, x2, y2, p2, x3, y3, p3, R, k1, l1, k2, l2, k3, l3, L)
    v_end = t_D(dfd, px, py) - (t0 + L / nu)
    lower = v_end
    if lower <= eps:
        return lower, v_end
    off = 0.0
    for seg in range(3):
        k = k1 if seg == 0 else (k2 if seg == 1 else k3)
        ln = l1 if seg == 0 else (l2 if seg == 1 else l3)
        if ln <= 0.0:
            continue
        sx, sy, sp = (x, y, psi) if seg == 0 else ((x2, y2, p2) if seg == 1 else (x3, y3, p3))
        for cidx in range(2):
            ccx, ccy = centre(dfd, cidx)
            nh, e1, e2 = circle_entries(sx, sy, sp, R, k, ln, ccx, ccy, RD)
            for j in range(nh):
                sv = (e1 if j == 0 else e2) + off
                hx, hy, _ = point_from(x, y, psi, x2, y2, p2, x3, y3, p3, R, k1, l1, k2, l2, k3,
                                       l3, sv)
                for c2 in range(2):  # push out of the circle it lies on
                    cx, cy = centre(dfd, c2)
                    dd = math.hypot(hx - cx, hy - cy)
                    if abs(dd - RD) <= 1e-9 * RD and dd > 0.0:
                        sc = RD * (1.0 + 1e-12) / dd
                        hx = cx + (hx - cx) * sc
                        hy = cy + (hy - cy) * sc
                v = t_D(dfd, hx, hy) - (t0 + sv / nu)
                if v < lower:
                    lower = v
                    if lower <= eps:
                        return lower, v_end
        off += ln
    for q in range(1, n):
        sv = L * q / n
        if eps_D == 0.0 and t_in - (t0 + sv / nu) >= lower:
            continue
        px, py, _ = point_from(x, y, psi, x2, y2, p2, x3, y3, p3, R, k1, l1, k2, l2, k3, l3, sv)
        # with a capture radius: the straight-line bound (|x - x_D| - eps) / v_D, or pi R_D /
        # v_D where the whole eps-disk lies inside one turning circle
        if eps_D > 0.0 and max(deep_inside_bound(dfd, px, py), (math.hypot(
                px - dfd.x, py - dfd.y) - eps_D) / vD) - (t0 + sv / nu) >= lower:
            continue
        if inside(dfd, px, py) != 0:
            v = t_D(dfd, px, py) - (t0 + sv / nu)
            if v < lower:
                lower = v
                if lower <= eps:
                    return lower, v_end
    return lower, v_end


@compiled
def _grow(a, n):
    b = np.empty(n, a.dtype)
    b[: a.shape[0]] = a
    return b


@compiled
def lattice_search(xA, yA, psiA, RA, nu, dfd, x0, y0, h, nx, ny, nk, m, n_sub, eps, max_states):
    """Breadth-first minimum-time sweep over the (cell, heading) lattice.

    Headings are exact: psi_A + k 2 pi / nk. Every primitive (right arc, straight, left arc)
    has length m R_A 2 pi / nk, so all edges cost the same time and a FIFO queue visits
    states in order of arrival time (Dijkstra with equal weights). A state (cell, heading) is
    settled by its first admissible arrival; its exact continuous position is kept
    (hybrid-A*-style). A primitive is admissible when :func:`piece_margin` over it is > eps.

    Returns the visited states in visiting (time) order: x, y, heading index, step count,
    parent (index into the same arrays, -1 for the start), the running certified margin of
    the path (min over all its pieces), the margin at the state, and ``truncated`` (True when
    ``max_states`` was reached).
    """
    dpsi = 2.0 * math.pi / nk
    ell = m * RA * dpsi
    dt = ell / nu
    cs = np.empty(nk)
    sn = np.empty(nk)
    for k in range(nk):
        cs[k] = math.cos(psiA + k * dpsi)
        sn[k] = math.sin(psiA + k * dpsi)
    visited = np.zeros(nx * ny * nk, np.uint8)
    cap = 1 << 16
    qx = np.empty(cap)
    qy = np.empty(cap)
    qk = np.empty(cap, np.int32)
    qs = np.empty(cap, np.int32)
    qp = np.empty(cap, np.int64)
    qm = np.empty(cap)
    qd = np.empty(cap)
    i0 = int(math.floor((xA - x0) / h))
    j0 = int(math.floor((yA - y0) / h))
    qx[0] = xA
    qy[0] = yA
    qk[0] = 0
    qs[0] = 0
    qp[0] = -1
    qd[0] = t_D(dfd, xA, yA)
    qm[0] = qd[0]
    truncated = False
    n = 0
    if qd[0] > eps and 0 <= i0 < nx and 0 <= j0 < ny:
        visited[(j0 * nx + i0) * nk] = 1
        n = 1
    head = 0
    while head < n:
        x = qx[head]
        y = qy[head]
        k = qk[head]
        s = qs[head]
        psi = psiA + k * dpsi
        t0 = s * dt
        for c in (-1, 0, 1):
            k2 = (k + c * m) % nk
            if c == 0:
                x2 = x + ell * cs[k]
                y2 = y + ell * sn[k]
            else:
                x2 = x + c * RA * (sn[k2] - sn[k])
                y2 = y - c * RA * (cs[k2] - cs[k])
            i = int(math.floor((x2 - x0) / h))
            j = int(math.floor((y2 - y0) / h))
            if i < 0 or j < 0 or i >= nx or j >= ny:
                continue
            sid = (j * nx + i) * nk + k2
            if visited[sid]:
                continue
            lower, m_end = piece_margin(x, y, psi, RA, c, ell, 0, 0.0, 0, 0.0, t0, nu, dfd,
                                       n_sub, eps)
            if lower <= eps:
                continue
            if n >= max_states:
                truncated = True
                break
            visited[sid] = 1
            if n >= cap:
                cap *= 2
                qx = _grow(qx, cap)
                qy = _grow(qy, cap)
                qk = _grow(qk, cap)
                qs = _grow(qs, cap)
                qp = _grow(qp, cap)
                qm = _grow(qm, cap)
                qd = _grow(qd, cap)
            qx[n] = x2
            qy[n] = y2
            qk[n] = k2
            qs[n] = s + 1
            qp[n] = head
            qm[n] = min(lower, qm[head])
            qd[n] = m_end
            n += 1
        if truncated:
            break
        head += 1
    return (qx[:n].copy(), qy[:n].copy(), qk[:n].copy(), qs[:n].copy(), qp[:n].copy(),
            qm[:n].copy(), qd[:n].copy(), truncated)


@compiled
def leg(ax, ay, apsi, RA, px, py):
    """The intruder's free-heading shortest path from (ax, ay, apsi) to (px, py) as two
    segments: (k1, l1, k2, l2, length)."""
    lx, ly = K.to_local(ax, ay, apsi, px, py, RA)
    L, w, t, u, _ = K.point_word(lx, ly)
    if w == 0:
        return 1, t * RA, 0, u * RA, L * RA
    if w == 1:
        return -1, t * RA, 0, u * RA, L * RA
    if w == 2:
        return 1, t * RA, -1, u * RA, L * RA
    return -1, t * RA, 1, u * RA, L * RA


POSE_KINDS = np.array([[1, 0, 1], [1, 0, -1], [-1, 0, 1], [-1, 0, -1], [-1, 1, -1], [1, -1, 1]],
                       dtype=np.int64)  # the order of reach.dubins.POSE_WORDS


@compiled
def polish(xA, yA, psiA, RA, nu, dfd, ax, ay, apsi, at, am, n):
    """Replace anchors' lattice paths by the intruder's shortest path to the same pose.

    For each anchor (pose ax, ay, apsi, reached at time at with certified margin am) the
    shortest CSC/CCC path from the start is certified by :func:`piece_margin`; it replaces
    the lattice path when it is certified (> 0) and faster. Returns (times, margins, word
    index (-1: kept), segment lengths (m, 3)).
    """
    m = ax.shape[0]
    t_out = at.copy()
    m_out = am.copy()
    word = np.full(m, -1, np.int64)
    segs = np.zeros((m, 3))
    for i in range(m):
        lx, ly = K.to_local(xA, yA, psiA, ax[i], ay[i], RA)
        L, w, t, p, q = K.pose_word(lx, ly, apsi[i] - psiA)
        T = L * RA / nu
        if not T < at[i]:
            continue
        kk = POSE_KINDS[w]
        lower, _ = piece_margin(xA, yA, psiA, RA, kk[0], t * RA, kk[1], p * RA, kk[2], q * RA,
                                0.0, nu, dfd, n, 0.0)
        if lower > 0.0:
            t_out[i] = T
            m_out[i] = lower
            word[i] = w
            segs[i, 0] = t * RA
            segs[i, 1] = p * RA
            segs[i, 2] = q * RA
    return t_out, m_out, word, segs


@compiled
def leg_margin(ax, ay, apsi, t0, am, RA, nu, px, py, tdp, dfd, n_per_RD, floor):
    """min(am, certified margin of the shortest leg from an anchor state (reached at time t0
    along a path of certified margin am) to the point p, with tdp = t_D(p)); returns -1e300
    as soon as a bound shows it cannot beat ``floor``.

    Bounds: the end margin is tdp - (t0 + leg / nu) and the leg is at least the distance.
    ``n_per_RD``: inside samples per defender radius of leg length.
    """
    d = math.hypot(px - ax, py - ay)
    if min(am, tdp - (t0 + d / nu)) <= floor:
        return -1e300
    k1, l1, k2, l2, L = leg(ax, ay, apsi, RA, px, py)
    if min(am, tdp - (t0 + L / nu)) <= floor:
        return -1e300
    n = max(2, int(math.ceil(L / dfd.radius * n_per_RD)))
    lower, _ = piece_margin(ax, ay, apsi, RA, k1, l1, k2, l2, 0, 0.0, t0, nu, dfd, n, floor)
    return min(am, lower)


@compiled
def gate_value(xA, yA, psiA, RA, nu, dfd, c, theta, psi, px, py, tdp, n_per_RD, floor):
    """Certified margin of the two-leg path start -> gate pose -> p.

    The gate pose is the point at angle ``theta`` on the defender's turning circle ``c``
    (0 left, 1 right; pushed out by GATE_OFFSET R_D) with heading ``psi``; the first leg is the
    intruder's shortest path to that pose, the second its shortest path to p. Returns
    -1e300 when a bound shows it cannot beat ``floor``.
    """
    RD = dfd.radius
    cx, cy = centre(dfd, c)
    gx = cx + RD * (1.0 + GATE_OFFSET) * math.cos(theta)
    gy = cy + RD * (1.0 + GATE_OFFSET) * math.sin(theta)
    lx, ly = K.to_local(xA, yA, psiA, gx, gy, RA)
    L, w, t, p, q = K.pose_word(lx, ly, psi - psiA)
    T = L * RA / nu
    if tdp - (T + math.hypot(px - gx, py - gy) / nu) <= floor:
        return -1e300
    kk = POSE_KINDS[w]
    n = max(2, int(math.ceil(L * RA / RD * n_per_RD)))
    A, _ = piece_margin(xA, yA, psiA, RA, kk[0], t * RA, kk[1], p * RA, kk[2], q * RA, 0.0, nu,
                        dfd, n, floor)
    if A <= floor:
        return -1e300
    return leg_margin(gx, gy, psi, T, A, RA, nu, px, py, tdp, dfd, n_per_RD, floor)


@compiled
def refine_gate(xA, yA, psiA, RA, nu, dfd, c, theta, psi, px, py, tdp, n_per_RD, d_theta,
                d_psi, max_eval):
    """Nelder-Mead maximum of :func:`gate_value` over the gate pose (theta, psi), from the
    simplex (theta, psi), (theta + d_theta, psi), (theta, psi + d_psi); stops after
    ``max_eval`` evaluations or when the simplex's values agree to 1e-13. Returns (value,
    theta, psi)."""
    P = np.empty((3, 2))
    F = np.empty(3)
    P[0, 0], P[0, 1] = theta, psi
    P[1, 0], P[1, 1] = theta + d_theta, psi
    P[2, 0], P[2, 1] = theta, psi + d_psi
    for i in range(3):
        F[i] = gate_value(xA, yA, psiA, RA, nu, dfd, c, P[i, 0], P[i, 1], px, py, tdp,
                          n_per_RD, -1e300)
    n_eval = 3
    while n_eval < max_eval:
        # order: 0 best (largest) ... 2 worst
        for i in range(2):
            for j in range(2 - i):
                if F[j] < F[j + 1]:
                    F[j], F[j + 1] = F[j + 1], F[j]
                    a0, a1 = P[j, 0], P[j, 1]
                    P[j, 0], P[j, 1] = P[j + 1, 0], P[j + 1, 1]
                    P[j + 1, 0], P[j + 1, 1] = a0, a1
        if F[0] - F[2] < 1e-13 and max(abs(P[0, 0] - P[2, 0]), abs(P[1, 0] - P[2, 0])) < 1e-9:
            break
        cx = 0.5 * (P[0, 0] + P[1, 0])
        cy = 0.5 * (P[0, 1] + P[1, 1])
        rx = cx + (cx - P[2, 0])
        ry = cy + (cy - P[2, 1])
        fr = gate_value(xA, yA, psiA, RA, nu, dfd, c, rx, ry, px, py, tdp, n_per_RD, -1e300)
        n_eval += 1
        if fr > F[0]:
            ex = cx + 2.0 * (cx - P[2, 0])
            ey = cy + 2.0 * (cy - P[2, 1])
            fe = gate_value(xA, yA, psiA, RA, nu, dfd, c, ex, ey, px, py, tdp, n_per_RD, -1e300)
            n_eval += 1
            if fe > fr:
                P[2, 0], P[2, 1], F[2] = ex, ey, fe
            else:
                P[2, 0], P[2, 1], F[2] = rx, ry, fr
        elif fr > F[1]:
            P[2, 0], P[2, 1], F[2] = rx, ry, fr
        else:
            if fr > F[2]:
                kx = cx + 0.5 * (rx - cx)
                ky = cy + 0.5 * (ry - cy)
            else:
                kx = cx + 0.5 * (P[2, 0] - cx)
                ky = cy + 0.5 * (P[2, 1] - cy)
            fk = gate_value(xA, yA, psiA, RA, nu, dfd, c, kx, ky, px, py, tdp, n_per_RD, -1e300)
            n_eval += 1
            if fk > max(fr, F[2]):
                P[2, 0], P[2, 1], F[2] = kx, ky, fk
            else:
                for i in (1, 2):
                    P[i, 0] = P[0, 0] + 0.5 * (P[i, 0] - P[0, 0])
                    P[i, 1] = P[0, 1] + 0.5 * (P[i, 1] - P[0, 1])
                    F[i] = gate_value(xA, yA, psiA, RA, nu, dfd, c, P[i, 0], P[i, 1], px, py,
                                      tdp, n_per_RD, -1e300)
                n_eval += 2
    k = 0
    for i in range(1, 3):
        if F[i] > F[k]:
            k = i
    return F[k], P[k, 0], P[k, 1]


@compiled
def _gate_field(px, py, c, theta, psi, xA, yA, psiA, RA, nu, dfd, n_per_RD, d_theta, d_psi,
                max_eval, out, th, ps, lo, hi):
    """:func:`refine_gate` at the points ``lo`` to ``hi``: (value, theta, psi) into ``out``,
    ``th``, ``ps``."""
    for q in range(lo, hi):
        tdp = t_D(dfd, px[q], py[q])
        out[q], th[q], ps[q] = refine_gate(xA, yA, psiA, RA, nu, dfd, c[q], theta[q], psi[q],
                                           px[q], py[q], tdp, n_per_RD, d_theta, d_psi,
                                           max_eval)


@compiled
def far(dx, dy, slack, floor, nu):
    """True when a leg of at least the distance |(dx, dy)| cannot end above ``floor``:
    slack - |d| / nu <= floor, with slack = t_D(p) - (the anchor's time). Decided without a
    square root, and only where the squares leave no doubt, so :func:`leg_margin`'s own
    test prunes the rest (a conservative pre-test: it drops no leg that test keeps)."""
    if slack <= floor:
        return True
    # the radius, inflated past any rounding of slack - floor
    r = nu * (slack - floor + 1e-12 * (1.0 + abs(slack) + abs(floor)))
    return dx * dx + dy * dy > r * r * (1.0 + 1e-9)


@compiled
def _anchor_field(px, py, gx, gy, gpsi, gt, gm, gc, sx, sy, spsi, st, sm, cell_start,
                  cell_order, nx, ny, x0, y0, h, w, RA, nu, dfd, n_per_RD, floor, out, arg, glob,
                  lo, hi):
    """f(p) = max(floor, max over anchors a of min(margin of a, certified margin of the
    shortest leg a -> p)).

    Anchors: the global ones (``gx, gy, gpsi, gt, gm``: poses, times, certified margins,
    sorted by decreasing margin; ``gc``: the turning circle (0, 1) they lie in, or -1) and
    every lattice state (``sx, sy, spsi, st, sm``) in the cells within ``w`` cells of p's cell
    (``cell_start``/``cell_order``: states grouped by cell id j * nx + i). Returns f, which
    anchor (global anchor g >= 0, lattice state -(s + 2), or -1 when nothing beats
    ``floor``) and, per circle, the best global anchor in it (n, 2; -1: none), for the points
    ``lo`` to ``hi``, into ``out``, ``arg`` and ``glob``.
    """
    for q in range(lo, hi):
        b3 = np.full(3, floor)  # best per class: circle 0, circle 1, elsewhere
        i3 = np.full(3, -1, np.int64)
        tdp = t_D(dfd, px[q], py[q])
        for g in range(gx.shape[0]):
            k = gc[g] if gc[g] >= 0 else 2
            if gm[g] <= b3[k] or far(px[q] - gx[g], py[q] - gy[g], tdp - gt[g], b3[k], nu):
                continue
            v = leg_margin(gx[g], gy[g], gpsi[g], gt[g], gm[g], RA, nu, px[q], py[q], tdp, dfd,
                           n_per_RD, b3[k])
            if v > b3[k]:
                b3[k] = v
                i3[k] = g
        best = floor
        bi = -1
        for k in range(3):
            if b3[k] > best:
                best = b3[k]
                bi = i3[k]
        glob[q, 0] = i3[0]
        glob[q, 1] = i3[1]
        i0 = int(math.floor((px[q] - x0) / h))
        j0 = int(math.floor((py[q] - y0) / h))
        for j in range(max(j0 - w, 0), min(j0 + w + 1, ny)):
            for i in range(max(i0 - w, 0), min(i0 + w + 1, nx)):
                c = j * nx + i
                for r in range(cell_start[c], cell_start[c + 1]):
                    a = cell_order[r]
                    if far(px[q] - sx[a], py[q] - sy[a], tdp - st[a], best, nu):
                        continue
                    v = leg_margin(sx[a], sy[a], spsi[a], st[a], sm[a], RA, nu, px[q], py[q],
                                   tdp, dfd, n_per_RD, best)
                    if v > best:
                        best = v
                        bi = -(a + 2)
        out[q] = best
        arg[q] = bi


PARALLEL_MIN = 64
"""Batches at least this large run in threads on every core; smaller ones in one (a thread
hand-off costs tens of microseconds, a point of these fields about a millisecond)."""


def gate_field(px, *args):
    """:func:`refine_gate` at many points (threads from ``PARALLEL_MIN``): (value, theta, psi)."""
    out = (np.empty(px.shape[0]), np.empty(px.shape[0]), np.empty(px.shape[0]))
    in_threads(_gate_field, px.shape[0], px, *args, *out, parallel_min=PARALLEL_MIN)
    return out


def anchor_field(px, *args):
    """The anchor field f at many points (threads from ``PARALLEL_MIN``): (f, which anchor,
    the best global anchor per circle), as the kernel ``_anchor_field`` describes."""
    n = px.shape[0]
    out = (np.empty(n), np.empty(n, np.int64), np.full((n, 2), -1, np.int64))
    in_threads(_anchor_field, n, px, *args, *out, parallel_min=PARALLEL_MIN)
    return out
