"""Compiled gate poses of the anchor field: the two-leg path through a pose on a defender
turning circle, and its Nelder-Mead over the pose.

A gate pose is the point at angle theta on the defender's turning circle c (0 left, 1 right),
pushed out by :data:`reach.certify.defender_kernels.GATE_OFFSET` R_D, with a heading psi.
Frame: whatever frame the intruder and the defender share; lengths, times, radians. The
intruder ``ia`` is a :class:`reach.certify.kernel_records.IntruderRecord`, the defender
``dfd`` a :class:`reach.certify.defender.DefenderRecord`.
"""

from __future__ import annotations

import math

import numpy as np

from reach.certify.defender_kernels import gate_point
from reach.certify.legs import POSE_KINDS, leg_margin
from reach.certify.piece_events import piece_margin
from reach.dubins import kernels as K
from reach.dubins.jit import compiled


@compiled
def gate_value(ia, dfd, c, theta, psi, target, n_per_RD, floor):
    """Certified margin of the intruder's (``ia``) two-leg path start -> gate pose -> p,
    ``target`` = (px, py, tdp), tdp = t_D(p).

    The gate pose is the point at angle ``theta`` on the defender's turning circle ``c``
    (0 left, 1 right; pushed out by GATE_OFFSET R_D) with heading ``psi``; the first leg is the
    intruder's shortest path to that pose, the second its shortest path to p. Returns
    -1e300 when a bound shows it cannot beat ``floor``.
    """
    xA, yA, psiA, RA, nu = ia
    px, py, tdp = target
    RD = dfd.radius
    gx, gy = gate_point(dfd, c, theta)
    lx, ly = K.to_local(xA, yA, psiA, gx, gy, RA)
    L, w, t, p, q = K.pose_word(lx, ly, psi - psiA)
    T = L * RA / nu
    if tdp - (T + math.hypot(px - gx, py - gy) / nu) <= floor:
        return -1e300
    kk = POSE_KINDS[w]
    n = max(2, int(math.ceil(L * RA / RD * n_per_RD)))
    A, _ = piece_margin((xA, yA, psiA), (kk[0], t * RA, kk[1], p * RA, kk[2], q * RA), 0.0, ia,
                        dfd, n, floor)
    if A <= floor:
        return -1e300
    return leg_margin((gx, gy, psi, T, A), ia, target, dfd, n_per_RD, floor)


@compiled
def refine_gate(ia, dfd, c, theta, psi, target, search):
    """Nelder-Mead maximum of :func:`gate_value` over the gate pose (theta, psi), from the
    simplex (theta, psi), (theta + d_theta, psi), (theta, psi + d_psi) of ``search`` (a
    :class:`~reach.certify.kernel_records.GateSearch`); stops after ``search.max_eval``
    evaluations or when the simplex's values agree to 1e-13. Returns (value, theta, psi)."""
    n_per_RD, d_theta, d_psi, max_eval = search
    P = np.empty((3, 2))
    F = np.empty(3)
    P[0, 0], P[0, 1] = theta, psi
    P[1, 0], P[1, 1] = theta + d_theta, psi
    P[2, 0], P[2, 1] = theta, psi + d_psi
    for i in range(3):
        F[i] = gate_value(ia, dfd, c, P[i, 0], P[i, 1], target, n_per_RD, -1e300)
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
        fr = gate_value(ia, dfd, c, rx, ry, target, n_per_RD, -1e300)
        n_eval += 1
        if fr > F[0]:
            ex = cx + 2.0 * (cx - P[2, 0])
            ey = cy + 2.0 * (cy - P[2, 1])
            fe = gate_value(ia, dfd, c, ex, ey, target, n_per_RD, -1e300)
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
            fk = gate_value(ia, dfd, c, kx, ky, target, n_per_RD, -1e300)
            n_eval += 1
            if fk > max(fr, F[2]):
                P[2, 0], P[2, 1], F[2] = kx, ky, fk
            else:
                for i in (1, 2):
                    P[i, 0] = P[0, 0] + 0.5 * (P[i, 0] - P[0, 0])
                    P[i, 1] = P[0, 1] + 0.5 * (P[i, 1] - P[0, 1])
                    F[i] = gate_value(ia, dfd, c, P[i, 0], P[i, 1], target, n_per_RD, -1e300)
                n_eval += 2
    k = 0
    for i in range(1, 3):
        if F[i] > F[k]:
            k = i
    return F[k], P[k, 0], P[k, 1]
