"""Initial guesses of the minimum-time NLP: a Dubins word's path sampled, or a straight line.

Frame: the nondimensional frame of :mod:`ocp.transcription` (lengths / R, time * omega, start
at the origin); a guess is (phase durations, controls, states) as
:meth:`ocp.transcription.Transcription.pack` takes them.
"""

from __future__ import annotations

import math

import numpy as np

from reach.dubins.angles import wrap_to_pi

from .transcription import Transcription
from .words import Seed

__all__ = ["LETTER_CONTROL", "generic_guess", "seed_guess"]

LETTER_CONTROL = {"L": 1.0, "R": -1.0, "S": 0.0}
"""The nondimensional control of each letter of a word (turn rate / omega)."""


def seed_guess(tr: Transcription, seed: Seed, s0, R: float):
    """The guess sampled from a seed's path, one phase per segment.

    Parameters
    ----------
    tr : Transcription
        The NLP (its phases and mesh).
    seed : Seed
        The seed, its path in the global frame.
    s0 : array_like, shape (3,)
        The start (x, y, heading), global frame.
    R : float
        Turning radius (length).

    Returns
    -------
    durations : ndarray, shape (P,)
        Phase durations (nondimensional time, = length / R).
    controls : ndarray, shape (P, intervals)
        Controls per interval (turn rate / omega, in [-1, 1]).
    states : ndarray, shape (P, nodes, 3)
        (x, y, heading) at the collocation nodes (x, y / R, start at the origin).
    """
    P, n = tr.n_phase, tr.mesh.intervals
    segs = np.array(seed.path.segments) / R
    node = tr.mesh.node_tau()
    states = np.empty((P, len(node), 3))
    acc = 0.0
    for p in range(P):
        cfg = seed.path.at(R * (acc + node * segs[p]))
        states[p, :, 0] = (cfg[:, 0] - s0[0]) / R
        states[p, :, 1] = (cfg[:, 1] - s0[1]) / R
        states[p, :, 2] = cfg[:, 2]
        acc += segs[p]
    controls = np.array([[LETTER_CONTROL[c]] * n for c in seed.path.word])
    return segs, controls, states


def generic_guess(tr: Transcription, psi0: float, tgt_local):
    """Straight line to the target, heading turning evenly to the bearing, equal phases.

    The time guess is the distance plus the bearing change plus a full turn (2 pi), which
    converges far more often than the bare distance for targets behind or inside a turning
    circle.

    Parameters
    ----------
    tr : Transcription
        The NLP (its phases and mesh).
    psi0 : float
        The start heading (rad).
    tgt_local : array_like
        The target (x, y, ...) nondimensional, relative to the start.

    Returns
    -------
    durations, controls, states : ndarray
        As :func:`seed_guess`.
    """
    P, n = tr.n_phase, tr.mesh.intervals
    dist = math.hypot(tgt_local[0], tgt_local[1])
    bearing = math.atan2(tgt_local[1], tgt_local[0]) if dist > 0 else psi0
    bearing = psi0 + wrap_to_pi(bearing - psi0)
    total = dist + abs(bearing - psi0) + 2.0 * math.pi
    node = tr.mesh.node_tau()
    frac = (np.arange(P)[:, None] + node[None, :]) / P  # (P, pts) in [0, 1]
    states = np.stack([frac * tgt_local[0], frac * tgt_local[1],
                       psi0 + frac * (bearing - psi0)], axis=-1)
    controls = np.full((P, n), np.clip((bearing - psi0) / total, -1.0, 1.0))
    return np.full(P, total / P), controls, states
