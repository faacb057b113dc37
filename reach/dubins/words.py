"""Every candidate word of the closed forms, each with its own path: the words the shortest
path is chosen from, optimal or not.

Frame: global; a configuration is (x, y, heading), heading in radians from +x,
counter-clockwise positive; ``radius`` is the minimum turning radius (length).

The candidates are those of :mod:`reach.dubins.kernels`, evaluated by its own word
functions (the same arithmetic and tolerances): to a pose the four CSC words and both
roots of RLR and LRL (:data:`POSE_CANDIDATES`), to a point LS, RS and both roots of LR and
RL (:data:`POINT_CANDIDATES`). A root is named by the sign in the direction a = base -+
delta of its middle (second) circle's centre (:func:`~reach.dubins.kernels.rlr_roots`,
:func:`~reach.dubins.kernels.lr_roots`), ``-`` or ``+``. The closed form keeps the shortest
candidate, so the shortest feasible candidate's length is the closed form's (a test checks
it); the multi-start seeds of :mod:`ocp.words` start from every feasible one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from numpy.typing import ArrayLike

from reach.dubins import kernels as K
from reach.dubins.inputs import one_case
from reach.dubins.jit import compiled
from reach.dubins.path import DubinsPath
from reach.dubins.vecmath import reduced, sin_cos

__all__ = ["POINT_CANDIDATES", "POSE_CANDIDATES", "WordCandidate", "point_words",
           "pose_words"]

POSE_CANDIDATES = ("LSL", "RSR", "LSR", "RSL", "RLR-", "RLR+", "LRL-", "LRL+")
"""The labels of :func:`pose_words`' candidates, in its order."""
POINT_CANDIDATES = ("LS", "RS", "LR-", "LR+", "RL-", "RL+")
"""The labels of :func:`point_words`' candidates, in its order."""


@dataclass(frozen=True)
class WordCandidate:
    """One candidate word and its path.

    Attributes
    ----------
    label : str
        The word, with ``-`` or ``+`` naming the root of a CC or CCC word (e.g. ``"LR+"``).
    path : DubinsPath or None
        Its path (global frame, length units), None where the word has no path to the
        target.
    """

    label: str
    path: DubinsPath | None

    @property
    def word(self) -> str:
        """The word without its root (e.g. ``"LR"``)."""
        return self.label.rstrip("+-")

    @property
    def length(self) -> float:
        """Its length (length units; inf where infeasible)."""
        return math.inf if self.path is None else self.path.length


@compiled
def pose_candidates(x0, y0, psi0, radius, x, y, psi):
    """Every pose candidate, in :data:`POSE_CANDIDATES` order: (length, t, p, q) in radii,
    :data:`~reach.dubins.kernels.NONE` where infeasible (the frame and the heading
    reduction of :func:`~reach.dubins.kernels.pose_solve`)."""
    lx, ly = K.to_local(x0, y0, psi0, x, y, radius)
    b = reduced(reduced(psi) - reduced(psi0))
    sb, cb = sin_cos(b)
    r, m = K.rlr_roots(lx, ly, sb, cb, b), K.lrl_roots(lx, ly, sb, cb, b)  # LRL's 1st is +
    return (K.lsl(lx, ly, sb, cb, b), K.rsr(lx, ly, sb, cb, b), K.lsr(lx, ly, sb, cb, b),
            K.rsl(lx, ly, sb, cb, b), K.feasible(r[0], r[1]), K.feasible(r[0], r[2]),
            K.feasible(m[0], m[2]), K.feasible(m[0], m[1]))


@compiled
def point_candidates(x0, y0, psi0, radius, x, y):
    """Every point candidate, in :data:`POINT_CANDIDATES` order: (length, t, u, heading) in
    radii and the start's frame, :data:`~reach.dubins.kernels.NONE` where infeasible."""
    lx, ly = K.to_local(x0, y0, psi0, x, y, radius)
    a, c = K.lr_roots(lx, ly), K.rl_roots(lx, ly)
    return (K.ls(lx, ly), K.rs(lx, ly), K.feasible(a[0], a[1]), K.feasible(a[0], a[2]),
            K.feasible(c[0], c[1]), K.feasible(c[0], c[2]))


def _candidates(start, radius, labels, rows, width) -> tuple[WordCandidate, ...]:
    out = []
    for label, row in zip(labels, rows, strict=True):
        ok = math.isfinite(row[0])
        segs = tuple(radius * float(v) for v in row[1:width])
        out.append(WordCandidate(label, DubinsPath(start, radius, label.rstrip("+-"), segs)
                                 if ok else None))
    return tuple(out)


def pose_words(start: ArrayLike, goal: ArrayLike, radius: float) -> tuple[WordCandidate, ...]:
    """Every candidate word from ``start`` to the pose ``goal``, with its path.

    Parameters
    ----------
    start, goal, radius
        As :func:`reach.dubins.path_to_pose`.

    Returns
    -------
    tuple of WordCandidate
        One per label of :data:`POSE_CANDIDATES`, in that order (path None where
        infeasible); the shortest has the length of :func:`reach.dubins.path_to_pose` (to
        rounding).
        ``ValueError`` for bad input, as :func:`reach.dubins.path_to_pose`.

    Examples
    --------
    >>> import math
    >>> from reach.dubins import pose_words
    >>> words = pose_words((0.0, 0.0, 0.0), (4.0, 4.0, math.pi / 2), 1.0)
    >>> [(w.label, round(w.length, 4)) for w in words][:4]
    [('LSL', 5.8134), ('RSR', 18.0666), ('LSR', 11.9707), ('RSL', 11.9707)]
    """
    start, goal, radius = one_case(start, goal, radius, 3)
    return _candidates(start, radius, POSE_CANDIDATES,
                       pose_candidates(*start, radius, *goal), 4)


def point_words(start: ArrayLike, point: ArrayLike, radius: float
                ) -> tuple[WordCandidate, ...]:
    """Every candidate word from ``start`` to ``point`` (final heading free), with its path.

    Parameters
    ----------
    start, point, radius
        As :func:`reach.dubins.path_to_point`.

    Returns
    -------
    tuple of WordCandidate
        One per label of :data:`POINT_CANDIDATES`, in that order (path None where
        infeasible); the shortest has the length of :func:`reach.dubins.path_to_point` (to
        rounding).
        ``ValueError`` for bad input, as :func:`reach.dubins.path_to_point`.

    Examples
    --------
    >>> from reach.dubins import point_words
    >>> words = point_words((0.0, 0.0, 0.0), (0.5, 0.5), 1.0)  # inside the left circle
    >>> [(w.label, round(w.length, 4)) for w in words]
    [('LS', inf), ('RS', 6.9436), ('LR-', inf), ('LR+', inf), ('RL-', 6.2256), ('RL+', 6.9842)]
    """
    start, point, radius = one_case(start, point, radius, 2)
    return _candidates(start, radius, POINT_CANDIDATES,
                       point_candidates(*start, radius, *point), 3)
