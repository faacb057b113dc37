"""Breach candidates: intruder paths cut at their first entry into the target, certified
exactly, and the candidates a guaranteed region supplies.

A breach path counts up to its first entry point into the open target disk (the intruder
has breached there); :func:`certified_candidate` cuts it there (:func:`truncate_at_disk`)
and certifies the rest with :func:`reach.certify.certificate.path_margin` (exact along the
path). :func:`lattice_candidate` and :func:`field_candidate` search the paths of a
:class:`reach.certify.guaranteed.GuaranteedRegion` (its lattice paths, its anchor-field
paths) for the best breach. Frame: that of the configurations and the target centre;
lengths, times, radians.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.optimize import minimize, minimize_scalar

from reach.certify.certificate import Margin, path_margin
from reach.certify.guaranteed import GuaranteedRegion
from reach.dubins import DubinsPath, TimeField

__all__ = [
    "BreachCandidate",
    "certified_candidate",
    "concatenate_paths",
    "field_candidate",
    "lattice_candidate",
    "polished_candidate",
    "truncate_at_disk",
]


@dataclass(frozen=True)
class BreachCandidate:
    """One breach path and its exact certificate.

    Attributes
    ----------
    family : str
        ``point``, ``pose``, ``gate``, ``lattice`` or ``field``.
    parameters : tuple of float
        The family's parameters (point: phi; pose: phi, psi; gate: circle, theta, psi,
        phi; lattice: state index; field: phi), angles in rad.
    path : DubinsPath
        The path, truncated at its first entry into the target disk.
    margin : Margin
        Its certificate (exact along the path).
    """

    family: str
    parameters: tuple[float, ...]
    path: DubinsPath
    margin: Margin

    def __repr__(self) -> str:
        x, y = self.entry
        return (f"BreachCandidate({self.family!r}, margin={self.value:.6g}, entry=({x:.6g}, "
                f"{y:.6g}), path {self.path.word} of length {self.path.length:.6g})")

    @property
    def value(self) -> float:
        """The certified margin (time); > 0 proves the breach."""
        return self.margin.value

    @property
    def entry(self) -> tuple[float, float]:
        """Where the path enters the target (its end)."""
        x, y, _ = self.path.end
        return (x, y)


def truncate_at_disk(
    path: DubinsPath, centre: ArrayLike, radius: float, step: float | None = None
) -> DubinsPath | None:
    """``path`` cut at its first entry into the open disk (None when it never enters; a path
    ending on the circle, to 1e-9 relative, enters at its end).

    The entry is located on samples every ``step`` (default radius_path / 50) and refined
    by bisection to 1e-13.

    Parameters
    ----------
    path : DubinsPath
        The path (lengths; any frame).
    centre : array_like, shape (2,)
        Disk centre (same frame).
    radius : float
        Disk radius (length).
    step : float, optional
        Sampling step along the path (length).

    Returns
    -------
    DubinsPath or None
        The path up to its first entry, None when it never enters.

    See Also
    --------
    reach.certify.breach_search : Breach paths, cut where they enter the target.

    Examples
    --------
    >>> import math
    >>> from reach.certify import truncate_at_disk
    >>> from reach.dubins import path_to_point
    >>> path = path_to_point((15.0, 0.0, math.pi), (0.0, 0.0), 1.0)
    >>> round(truncate_at_disk(path, (0.0, 0.0), 10.0).length, 4)
    5.0
    """
    c = np.asarray(centre, float)
    step = path.radius / 50 if step is None else step
    n = max(int(math.ceil(path.length / step)), 1)
    u = np.linspace(0.0, path.length, n + 1)
    xy = path.at(u)[:, :2]
    ins = np.hypot(xy[:, 0] - c[0], xy[:, 1] - c[1]) < radius
    k = np.flatnonzero(ins)
    if k.size == 0:
        # a path that ends on the target circle enters there
        if math.hypot(xy[-1, 0] - c[0], xy[-1, 1] - c[1]) <= radius * (1 + 1e-9):
            return path
        return None
    k = int(k[0])
    if k == 0:
        return DubinsPath(path.start, path.radius, path.word[:1], (0.0,))
    a, b = float(u[k - 1]), float(u[k])
    while b - a > 1e-13 * max(1.0, path.length):
        m = 0.5 * (a + b)
        x, y = path.at(np.array([m]))[0, :2]
        if math.hypot(x - c[0], y - c[1]) < radius:
            b = m
        else:
            a = m
    word, segs, acc = [], [], 0.0
    for ch, sg in zip(path.word, path.segments, strict=True):
        take = min(sg, b - acc)
        if take <= 0:
            break
        word.append(ch)
        segs.append(take)
        acc += take
    return DubinsPath(path.start, path.radius, "".join(word), tuple(segs))


def concatenate_paths(a: DubinsPath, b: DubinsPath) -> DubinsPath:
    """``a`` followed by ``b`` (which must start where ``a`` ends; not checked).

    Parameters
    ----------
    a, b : DubinsPath
        Paths with the same turning radius.

    Returns
    -------
    DubinsPath
        From ``a``'s start, the words and segment lengths of ``a`` then ``b``.
    """
    return DubinsPath(a.start, a.radius, a.word + b.word, a.segments + b.segments)


def certified_candidate(
    family: str, parameters, path: DubinsPath, target: NDArray[np.float64], speed_A: float,
    field_D: TimeField, xi_D: tuple[float, float, float]
) -> BreachCandidate | None:
    """``path`` cut at its entry into the target disk ``target`` = (cx, cy, r) and certified
    exactly; None when it never enters.

    Parameters
    ----------
    family : str
        The candidate family (``point``, ``pose``, ``gate``, ``lattice``, ``field``).
    parameters : iterable of float
        The family's parameters (angles in rad; :class:`BreachCandidate`).
    path : DubinsPath
        The intruder path from its start.
    target : ndarray, shape (3,)
        The target disk (cx, cy, r) (lengths, frame of the path).
    speed_A : float
        Intruder's speed (nu; lengths per unit time).
    field_D : TimeField
        Defender's time field.
    xi_D : tuple of float
        Defender configuration (x, y, heading) at time 0, same frame.

    Returns
    -------
    BreachCandidate or None
        The path cut at its entry into the target with its exact certificate (margin in
        time); None when no candidate enters the target.
    """
    tr = truncate_at_disk(path, target[:2], target[2])
    if tr is None:
        return None
    return BreachCandidate(family, tuple(float(v) for v in parameters), tr,
                           path_margin(tr, speed_A, field_D, xi_D))


def lattice_candidate(region: GuaranteedRegion, target, speed_A, field_D, xi_D,
                      n_best: int) -> BreachCandidate | None:
    """The best of the ``n_best`` lattice paths with the largest running margin that enter
    the target (at their first state inside it).

    Parameters
    ----------
    region : GuaranteedRegion
        The lattice (G) whose settled states give the paths.
    target : ndarray, shape (3,)
        The target disk (cx, cy, r) (lengths, frame of the path).
    speed_A : float
        Intruder's speed (nu; lengths per unit time).
    field_D : TimeField
        Defender's time field.
    xi_D : tuple of float
        Defender configuration (x, y, heading) at time 0, same frame.
    n_best : int
        Lattice entries, by running margin, that are certified exactly.

    Returns
    -------
    BreachCandidate or None
        The path cut at its entry into the target with its exact certificate (margin in
        time); None when no candidate enters the target.
    """
    s = region.states
    r = np.hypot(s.x - target[0], s.y - target[1])
    ins = r < target[2]
    par = np.maximum(s.parent, 0)
    first = np.flatnonzero(ins & ~ins[par] & (s.parent >= 0))
    if first.size == 0:
        return None
    best = None
    for k in first[np.argsort(-s.margin[first], kind="stable")][:n_best]:
        cand = certified_candidate("lattice", (float(k),), s.path_to_state(int(k)), target,
                                   speed_A, field_D, xi_D)
        if cand is not None and (best is None or cand.value > best.value):
            best = cand
    return best


def field_candidate(region: GuaranteedRegion, target, speed_A, field_D, xi_D, phi,
                    n_best: int) -> BreachCandidate | None:
    """The best anchor-field path to a point of the target circle: the ``n_best`` best of
    the angles ``phi`` (rad), each refined by bounded Brent on the field.

    Parameters
    ----------
    region : GuaranteedRegion
        The lattice (G) whose anchor field gives the paths.
    target : ndarray, shape (3,)
        The target disk (cx, cy, r) (lengths, frame of the path).
    speed_A : float
        Intruder's speed (nu; lengths per unit time).
    field_D : TimeField
        Defender's time field.
    xi_D : tuple of float
        Defender configuration (x, y, heading) at time 0, same frame.
    phi : ndarray
        Evenly spaced angles on the target circle (rad, from +x counter-clockwise).
    n_best : int
        Best grid angles refined and certified exactly.

    Returns
    -------
    BreachCandidate or None
        The path cut at its entry into the target with its exact certificate (margin in
        time); None when no candidate enters the target.
    """
    tc = target
    pts = np.column_stack([tc[0] + tc[2] * np.cos(phi), tc[1] + tc[2] * np.sin(phi)])
    f, _ = region.certified_margin(pts)
    dphi = phi[1] - phi[0]
    best = None
    for i in np.argsort(-f, kind="stable")[:n_best]:
        def neg(a):
            q = np.array([[tc[0] + tc[2] * math.cos(a), tc[1] + tc[2] * math.sin(a)]])
            return -float(region.certified_margin(q)[0][0])

        res = minimize_scalar(neg, bounds=(phi[i] - dphi, phi[i] + dphi), method="bounded",
                              options={"xatol": 1e-10})
        a = res.x if -res.fun >= f[i] else phi[i]
        q = (tc[0] + tc[2] * math.cos(a), tc[1] + tc[2] * math.sin(a))
        try:
            path, _ = region.path_to(q)
        except ValueError:
            continue
        cand = certified_candidate("field", (float(a),), path, tc, speed_A, field_D, xi_D)
        if cand is not None and (best is None or cand.value > best.value):
            best = cand
    return best


def polished_candidate(cand: BreachCandidate, build, target, speed_A, field_D, xi_D,
                       max_evals: int) -> BreachCandidate:
    """``cand`` refined by Nelder-Mead on its exact certificate (a gate keeps its circle).

    Parameters
    ----------
    cand : BreachCandidate
        A certified candidate of the ``point``, ``pose`` or ``gate`` family.
    build : callable
        ``build(family, parameters) -> DubinsPath``, the family's path.
    target, speed_A, field_D, xi_D
        As :func:`certified_candidate`.
    max_evals : int
        Certificates evaluated at most.

    Returns
    -------
    BreachCandidate
        The better of ``cand`` and the polished candidate (margin in time).
    """
    name = cand.family
    fixed = cand.parameters[:1] if name == "gate" else ()

    def neg(z):
        prm = (*fixed, *z)
        c = certified_candidate(name, prm, build(name, prm), target, speed_A, field_D, xi_D)
        return math.inf if c is None else -c.value

    res = minimize(neg, cand.parameters[len(fixed):], method="Nelder-Mead",
                   options={"xatol": 1e-9, "fatol": 1e-12, "maxfev": int(max_evals)})
    if not -res.fun > cand.value:
        return cand
    prm = (*fixed, *res.x)
    return certified_candidate(name, prm, build(name, prm), target, speed_A, field_D, xi_D)
