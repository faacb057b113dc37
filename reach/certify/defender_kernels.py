"""The defender's time field and turning circles as the certificate kernels read them.

Frame: that of the region (e.g. the head-on local frame); lengths, times, radians. The
defender ``dfd`` is a :class:`reach.certify.defender.DefenderRecord`; its turning circles are
numbered 0 (left) and 1 (right). With a capture radius eps (``dfd.eps`` > 0) t_D is the time
to come within eps (``reach.dubins.disk.disk_length``) and the circles that bound where the
margin decreases have radius R_D + eps (:mod:`reach.certify.piece_events`).
"""

from __future__ import annotations

import math

from reach.dubins import kernels as K
from reach.dubins.disk import disk_length
from reach.dubins.jit import compiled

GATE_OFFSET = 1e-9
"""Relative push of a gate pose off the defender's turning circle (outside, where t_D is
the lower limit of its jump)."""


@compiled
def centre(dfd, c):
    """Centre of the defender's turning circle ``c``: 0 left, 1 right."""
    return (dfd.lx, dfd.ly) if c == 0 else (dfd.rx, dfd.ry)


@compiled
def gate_point(dfd, c, theta):
    """The point at angle ``theta`` (rad) on turning circle ``c``, pushed out by
    :data:`GATE_OFFSET` R_D: where a gate pose sits."""
    RD = dfd.radius
    cx, cy = centre(dfd, c)
    return (cx + RD * (1.0 + GATE_OFFSET) * math.cos(theta),
            cy + RD * (1.0 + GATE_OFFSET) * math.sin(theta))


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
