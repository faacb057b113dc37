"""The anchor field f over the lattice's settled states, and the gate-pose refinement.

f(p) is the certified margin of the best path made of a path to an anchor followed by the
intruder's exact shortest leg to p, f(p) = max_a min(margin of the path to a, certified
margin of the leg a -> p) (:func:`reach.certify.fields.anchor_field`: the compiled kernel,
dispatched by batch size). The anchors are the start and every state that has just entered
a defender turning circle (the "gates" of the paths behind the defender; each gate's
lattice path is replaced by the intruder's exact shortest path to the same pose when that
one is certified too, :func:`global_anchors`), and the states in the cells around p. Where
the best anchor of a turning circle is a gate, :meth:`AnchorField.refine` optimizes the
gate pose continuously (Nelder-Mead over the angle on the circle and the heading,
:func:`reach.certify.gates.refine_gate`): the two-leg path start -> gate pose -> p, both
legs exact shortest paths. f > 0 certifies p in G (up to the sampled checks inside the
circles). Frame: that of the lattice; lengths, times, radians.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from reach.certify.fields import anchor_field, gate_field
from reach.certify.kernel_records import FieldRecord, GateSearch
from reach.certify.lattice_states import LatticeStates
from reach.certify.legs import leg, polish
from reach.dubins import POSE_WORDS, DubinsPath, path_to_pose

__all__ = ["Anchors", "AnchorField", "global_anchors"]

INSIDE_SAMPLES = 8
"""Samples of a leg per defender radius of length (the checks inside the turning circles)."""
GATE_EVALS = 300  # Nelder-Mead evaluations of one gate-pose refinement
GATE_DTHETA = 0.05  # its initial simplex: gate angle on the circle (rad) ...
GATE_DPSI = 0.2  # ... and heading (rad)
POLISH_SAMPLES = 64  # inside samples per piece when an anchor's shortest path is certified
GATE_SEARCH = GateSearch(INSIDE_SAMPLES, GATE_DTHETA, GATE_DPSI, GATE_EVALS)


@dataclass(frozen=True, kw_only=True, eq=False)
class Anchors:
    """The global anchors of the field (the start and every circle entry), by decreasing
    margin.

    Attributes
    ----------
    state : ndarray of int
        The lattice state each anchor is.
    circle : ndarray of int
        The defender turning circle it lies in: 0 left, 1 right, -1 none (the start).
    x, y, heading : ndarray
        Its pose (length, rad).
    time, margin : ndarray
        Arrival time and certified margin of the path to it, after polishing (time).
    word : ndarray of int
        Index into :data:`reach.dubins.POSE_WORDS` of the shortest path that replaced the
        lattice path, -1 where the lattice path was kept.
    segments : ndarray, shape (n, 3)
        That shortest path's segment lengths (length).
    """

    state: NDArray[np.int64]
    circle: NDArray[np.int64]
    x: NDArray[np.float64]
    y: NDArray[np.float64]
    heading: NDArray[np.float64]
    time: NDArray[np.float64]
    margin: NDArray[np.float64]
    word: NDArray[np.int64]
    segments: NDArray[np.float64]

    def __len__(self) -> int:
        return int(self.state.size)

    def translated(self, dx: float, dy: float) -> Anchors:
        """The same anchors moved by (dx, dy) (length)."""
        return dataclasses.replace(self, x=self.x + dx, y=self.y + dy)

    def __repr__(self) -> str:
        n_in = [int((self.circle == c).sum()) for c in (0, 1)]
        return (f"Anchors({len(self)}: {n_in[0]} in the left circle, {n_in[1]} in the right, "
                f"{int((self.word >= 0).sum())} polished)")


def global_anchors(states: LatticeStates) -> Anchors:
    """The start and every state that has just entered a defender turning circle, their
    paths polished (:func:`reach.certify.legs.polish`), by decreasing margin.

    Parameters
    ----------
    states : LatticeStates
        The states a lattice sweep settled (frame of the lattice).

    Returns
    -------
    Anchors
        The anchors' poses (length, rad), times and certified margins (time), best first.
    """
    defender = states.defender
    inside = defender.circle_of(states.x, states.y) >= 0
    entry = inside & ~inside[np.maximum(states.parent, 0)]
    entry[0] = True
    idx = np.flatnonzero(entry).astype(np.int64)
    ax, ay, ap = states.x[idx], states.y[idx], states.headings[idx]
    t, m, w, segs = polish(states.intruder_record, defender.record(), ax, ay, ap,
                           states.times[idx], states.margin[idx], POLISH_SAMPLES)
    order = np.argsort(-m, kind="stable")
    circle = defender.circle_of(ax, ay)
    return Anchors(state=idx[order], circle=circle[order], x=ax[order].copy(),
                   y=ay[order].copy(), heading=ap[order].copy(), time=t[order].copy(),
                   margin=m[order].copy(), word=w[order].copy(), segments=segs[order].copy())


@dataclass(frozen=True, kw_only=True, eq=False)
class AnchorField:
    """The anchor field over a lattice's settled states (module docstring).

    Attributes
    ----------
    states : LatticeStates
    anchors : Anchors
        Its global anchors (:func:`global_anchors`).
    """

    states: LatticeStates
    anchors: Anchors

    def __repr__(self) -> str:
        return f"AnchorField({self.states!r}, {self.anchors!r})"

    @classmethod
    def build(cls, states: LatticeStates) -> AnchorField:
        """The field over ``states``, with its global anchors polished."""
        return cls(states=states, anchors=global_anchors(states))

    def translated(self, dx: float, dy: float) -> AnchorField:
        """The field of the configurations moved by (dx, dy) (length): f moved with them."""
        return AnchorField(states=self.states.translated(dx, dy),
                           anchors=self.anchors.translated(dx, dy))

    @property
    def floor(self) -> float:
        """Clamp of the field from below (time): 8 (1/v_D + 1/v_A) h, several times what f
        changes over one cell, so the bilinear zero between nodes is unaffected."""
        s = self.states
        return 8.0 * (1.0 / s.field_D.speed + 1.0 / s.field_A.speed) * s.spacing

    @cached_property
    def record(self) -> FieldRecord:
        """The anchors and the lattice states as the kernels read them."""
        s, g = self.states, self.anchors
        start, order = s.cell_groups
        return FieldRecord(
            anchor_x=g.x, anchor_y=g.y, anchor_heading=g.heading, anchor_time=g.time,
            anchor_margin=g.margin, anchor_circle=g.circle, state_x=s.x, state_y=s.y,
            state_heading=np.ascontiguousarray(s.headings),
            state_time=np.ascontiguousarray(s.times), state_margin=s.margin,
            cell_start=start, cell_order=order, lattice=s.lattice_record,
            neighbourhood=s.resolution.neighbourhood, samples=INSIDE_SAMPLES,
            intruder=s.intruder_record, defender=s.defender.record(),
        )

    def evaluate(
        self, points: ArrayLike, floor: float | None = None
    ) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.int64]]:
        """Unrefined field at ``points`` (n, 2): f (clamped below at ``floor``, default
        -:attr:`floor`), the anchor realizing it (global anchor g >= 0, lattice state
        -(s + 2), -1 when nothing beats the floor) and, per turning circle, the best global
        anchor in it ((n, 2), -1: none)."""
        floor = -self.floor if floor is None else float(floor)
        flat = np.ascontiguousarray(np.asarray(points, float).reshape(-1, 2))
        return anchor_field((flat[:, 0].copy(), flat[:, 1].copy()), self.record, floor)

    def refine(
        self, points: ArrayLike, f: ArrayLike, best_in_circle: ArrayLike
    ) -> tuple[NDArray[np.float64], NDArray[np.int64], NDArray[np.float64],
               NDArray[np.float64]]:
        """Gate-pose refinement (Nelder-Mead) from the best global anchor in each turning
        circle (``best_in_circle``, (n, 2), as from :meth:`evaluate`).

        Returns the improved f and the gates: circle (-1 where not improved), angle on the
        circle theta and heading psi (rad).
        """
        flat = np.asarray(points, float).reshape(-1, 2)
        n = len(flat)
        gate = np.full(n, -1, np.int64)
        th = np.zeros(n)
        ps = np.zeros(n)
        f = np.array(f, float, copy=True)
        g, s = self.anchors, self.states
        defender = s.defender
        best_in_circle = np.asarray(best_in_circle).reshape(n, 2)
        for c in (0, 1):
            sel = np.flatnonzero(best_in_circle[:, c] >= 0)
            if sel.size == 0:
                continue
            a = best_in_circle[sel, c]
            cx, cy = defender.centre(c)
            th0 = np.arctan2(g.y[a] - cy, g.x[a] - cx)
            v, t1, p1 = gate_field(
                (np.ascontiguousarray(flat[sel, 0]), np.ascontiguousarray(flat[sel, 1])),
                (np.full(sel.size, c, np.int64), th0, g.heading[a].copy()),
                s.intruder_record, self.record.defender, GATE_SEARCH,
            )
            better = v > f[sel]
            idx = sel[better]
            f[idx] = v[better]
            gate[idx] = c
            th[idx] = t1[better]
            ps[idx] = p1[better]
        return f, gate, th, ps

    def certified_margin(
        self, points: ArrayLike, floor: float | None = None, refine: bool = True
    ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """f at ``points`` (..., 2) and the anchor realizing it.

        f(p) > 0 certifies p in G: it is the certified margin of a path to an anchor followed
        by the intruder's shortest leg to p (module docstring); with ``refine`` the gate pose
        is optimized wherever the best anchor is a gate (the returned anchor is then still
        the gate anchor the search started from). Values below ``floor`` (time; default
        -:attr:`floor`) are returned as ``floor``, with anchor -1. The anchor is a global
        anchor g >= 0 or the lattice state -(anchor + 2).
        """
        shape = np.shape(points)[:-1]
        f, arg, glob = self.evaluate(points, floor)
        if refine:
            f2, gate, _, _ = self.refine(points, f, glob)
            gi = np.take_along_axis(glob, np.maximum(gate, 0)[:, None], axis=1)[:, 0]
            arg = np.where(gate >= 0, gi, arg)
            f = f2
        return f.reshape(shape), arg.reshape(shape)

    # ---------------------------------------------------------------- paths
    def path_to_anchor(self, which: int) -> tuple[DubinsPath, tuple[float, float, float]]:
        """The path to an anchor as returned by :meth:`certified_margin` (global anchor
        g >= 0, or lattice state -(s + 2)), and the anchor's pose."""
        s = self.states
        if which >= 0:
            g = self.anchors
            pose = (float(g.x[which]), float(g.y[which]), float(g.heading[which]))
            w = int(g.word[which])
            if w >= 0:
                segs = tuple(float(v) for v in g.segments[which])
                return DubinsPath(s.xi_A, s.radius_A, POSE_WORDS[w], segs), pose
            return s.path_to_state(int(g.state[which])), pose
        if which <= -2:
            k = -(which + 2)
            return s.path_to_state(k), (float(s.x[k]), float(s.y[k]), float(s.headings[k]))
        raise ValueError("no anchor")

    def path_to(self, point: ArrayLike) -> tuple[DubinsPath, float]:
        """The field's path to ``point``: path to the best anchor (or refined gate pose) +
        shortest leg, and f there (its certified margin by the kernels' checks)."""
        s = self.states
        p = np.asarray(point, float).reshape(2)
        f, arg, glob = self.evaluate(p[None])
        f, gc, gth, gps = self.refine(p[None], f, glob)
        if int(arg[0]) == -1:
            raise ValueError(f"no anchor reaches {tuple(p)} with a margin above the floor")
        if gc[0] >= 0:
            pose = (*s.defender.gate_point(int(gc[0]), gth[0]), float(gps[0]))
            base = path_to_pose(s.xi_A, pose, s.radius_A)
        else:
            base, pose = self.path_to_anchor(int(arg[0]))
        k1, l1, k2, l2, _ = leg(pose[0], pose[1], pose[2], s.radius_A, p[0], p[1])
        letter = {1: "L", -1: "R", 0: "S"}
        word = base.word + letter[k1] + letter[k2]
        segs = base.segments + (float(l1), float(l2))
        return DubinsPath(s.xi_A, s.radius_A, word, segs), float(f[0])
