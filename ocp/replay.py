"""The control of a solved minimum-time NLP, integrated exactly, and its trajectory in the
global frame.

Frame: the nondimensional frame of :mod:`ocp.transcription` (lengths / R, time * omega, start
at the origin) in, the global frame and physical units out. A piecewise-constant control is
integrated in closed form (arcs and straights), so the endpoint miss it reports is the
control's, not the collocation's.
"""

from __future__ import annotations

import math

import numpy as np

from .transcription import Transcription

__all__ = ["endpoint_miss", "replay_control", "to_global"]


def replay_control(tr: Transcription, durations, controls, psi0: float):
    """End state of the piecewise-constant control integrated exactly (nondimensional).

    Parameters
    ----------
    tr : Transcription
        The NLP (its mesh: intervals per phase).
    durations : ndarray, shape (P,)
        Phase durations (nondimensional time); negative ones count as 0.
    controls : ndarray, shape (P, intervals)
        Controls per interval (turn rate / omega).
    psi0 : float
        The start heading (rad); the start is at the origin.

    Returns
    -------
    ndarray, shape (3,)
        The end (x, y, heading), nondimensional.
    """
    n = tr.mesh.intervals
    h = np.repeat(np.maximum(durations, 0.0) / n, n)
    u = controls.ravel()
    dpsi = u * h
    psi_start = psi0 + np.concatenate([[0.0], np.cumsum(dpsi)[:-1]])
    mid = psi_start + 0.5 * dpsi
    chord = h * np.sinc(0.5 * dpsi / np.pi)
    return np.array([np.sum(chord * np.cos(mid)), np.sum(chord * np.sin(mid)),
                     psi0 + np.sum(dpsi)])


def endpoint_miss(kind: str, end, tgt_local) -> float:
    """How far the replayed end state misses the target.

    Parameters
    ----------
    kind : str
        "point", "pose" or "disk".
    end : array_like, shape (3,)
        The replayed end (x, y, heading), nondimensional.
    tgt_local : array_like
        The target, nondimensional: (x, y), (x, y, heading) or (x, y, radius).

    Returns
    -------
    float
        The distance to a point, plus the chord of the heading error for a pose, the
        distance outside a disk (turning radii).
    """
    miss = math.hypot(end[0] - tgt_local[0], end[1] - tgt_local[1])
    if kind == "disk":  # how far outside the disk
        return max(miss - tgt_local[2], 0.0)
    if kind == "pose":
        miss += abs(2.0 * math.sin(0.5 * (end[2] - tgt_local[2])))
    return miss


def to_global(tr: Transcription, dur, sts, s0, R: float, turn_rate: float):
    """A solution's trajectory in the global frame and physical units.

    Parameters
    ----------
    tr : Transcription
        The NLP (its phases and mesh).
    dur : ndarray, shape (P,)
        Phase durations (nondimensional time).
    sts : ndarray, shape (P, nodes, 3)
        States at the collocation nodes, nondimensional.
    s0 : array_like, shape (3,)
        The start (x, y, heading), global frame.
    R, turn_rate : float
        Turning radius (length) and turn-rate bound omega (rad / time).

    Returns
    -------
    t : ndarray
        Node times (time units), each phase boundary once.
    states : ndarray, shape (len(t), 3)
        (x, y, heading) there, global frame.
    control_t : ndarray
        Start time of each control interval (time units).
    """
    node = tr.mesh.node_tau()
    n = tr.mesh.intervals
    offsets = np.concatenate([[0.0], np.cumsum(dur)[:-1]])
    t = np.concatenate([off + node[: None if p == tr.n_phase - 1 else -1] * d
                        for p, (off, d) in enumerate(zip(offsets, dur, strict=True))])
    pts = np.concatenate([sts[p, : None if p == tr.n_phase - 1 else -1]
                          for p in range(tr.n_phase)])
    states = np.column_stack([s0[0] + R * pts[:, 0], s0[1] + R * pts[:, 1], pts[:, 2]])
    ct = (offsets[:, None] + np.arange(n)[None, :] / n * dur[:, None]).ravel()
    return t / turn_rate, states, ct / turn_rate
