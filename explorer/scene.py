"""What the explorer shows, computed with the toolkit's API (never reimplemented here).

Frame: the head-on local frame of :mod:`reach.game.setting` (target at the
origin, the intruder arriving along +x) for the engagement; global for the game. Lengths in
the paper's units, times with the defender's speed 1, angles in radians.

The redraw on a parameter change is split in two so that the picture follows a slider:

- :func:`quick_scene` (on the interaction path): C at r = 0 (:func:`reach.game.base_boundary`,
  which moved by (r, 0) is C at radius r) and r_D* of the paper's two readings;
- :func:`reading_details` (right after, off the interaction path): the rest of the pipeline
  for one reading (capture point, guarding arcs, the chain), via
  :func:`reach.game.analyze_reading`.
"""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np
from numpy.typing import NDArray

from reach.certify import BreachSearch
from reach.dubins import DubinsPath, WordCandidate, path_to_point, point_words
from reach.game import (
    HeadOnEngagement,
    analyze_reading,
    base_boundary,
    engagement_radius,
    head_on,
    head_on_breach,
    head_on_guaranteed,
)
from reach.game.engagement import EngagementRadius
from reach.game.reading_result import ReadingResult
from reach.game.readings import PAPER_READINGS, POINTWISE
from reach.params import GameParams
from reach.sets.contour import Loop
from reach.sets.dominance import DominanceBoundary

__all__ = [
    "AgentPaths",
    "QuickScene",
    "agent_paths",
    "kernel_guard",
    "breach",
    "c_polygons",
    "engagement_r",
    "guaranteed_job",
    "quick_scene",
    "reading_details",
    "time_field_grid",
]


_SERIAL = threading.Lock()


def kernel_guard() -> contextlib.AbstractContextManager:
    """What a thread holds while it runs the toolkit's kernels: nothing where numba's
    threading layer is thread-safe (OpenMP, TBB), a process-wide lock where it is the
    workqueue layer (which aborts on parallel kernels launched from two threads at once) or
    where no parallel kernel has run yet to tell.

    Returns
    -------
    contextlib.AbstractContextManager
        The lock, or a context that does nothing.
    """
    try:
        layer = numba.threading_layer()
    except ValueError:  # no parallel kernel has run in this process yet
        return _SERIAL
    return _SERIAL if layer == "workqueue" else contextlib.nullcontext()


@dataclass(frozen=True)
class QuickScene:
    """C at r = 0 and r_D* under each of the paper's readings.

    Attributes
    ----------
    params : GameParams
        The parameters shown.
    engagement : HeadOnEngagement
        The head-on engagement at r = 0 (both time fields, built once per scene).
    base : DominanceBoundary
        C of the head-on engagement at r = 0, local frame (C at radius r is it moved by
        (r, 0)).
    radii : dict of str to EngagementRadius
        r_D* (length) and t_A* (time) per reading of :data:`PAPER_READINGS`.
    """

    params: GameParams
    engagement: HeadOnEngagement
    base: DominanceBoundary
    radii: dict[str, EngagementRadius]


def quick_scene(params: GameParams) -> QuickScene:
    """C and the readings' r_D* (the part of a redraw on the interaction path).

    Parameters
    ----------
    params : GameParams
        The game's parameters.

    Returns
    -------
    QuickScene
        C at r = 0 (local frame) and each reading's :class:`EngagementRadius`.

    Raises
    ------
    reach.sets.ResolutionError
        When the grid method cannot resolve C at these parameters.
    """
    engagement = head_on(params, 0.0)
    base = base_boundary(engagement)
    radii = {}
    for name in PAPER_READINGS:
        kw = {"boundary": base} if name == POINTWISE else {}
        radii[name] = engagement_radius(engagement, name, **kw)
    return QuickScene(params, engagement, base, radii)


def reading_details(scene: QuickScene, reading: str) -> ReadingResult:
    """The whole pipeline under ``reading`` (capture point, guarding arcs, p1*, p2*, chain).

    Parameters
    ----------
    scene : QuickScene
        From :func:`quick_scene`; its C is reused.
    reading : str
        One of :data:`PAPER_READINGS`.

    Returns
    -------
    ReadingResult
        As :func:`reach.game.analyze_reading` (head-on local frame at the engagement).
    """
    return analyze_reading(scene.engagement, reading, scene.base)


def engagement_r(scene: QuickScene, reading: str) -> float:
    """The radius at which the engagement is drawn.

    Parameters
    ----------
    scene : QuickScene
        The readings' r_D*.
    reading : str
        One of :data:`PAPER_READINGS`.

    Returns
    -------
    float
        r_D* of ``reading`` (length), or, when that is undefined, r_max = r_T + rho_T -
        rho_A (the intruder's first sensing).
    """
    r = scene.radii[reading].r_D
    return float(r) if r is not None else scene.params.r_max


def c_polygons(loops: Sequence[Loop], shift: float = 0.0) -> list[list[NDArray]]:
    """A set's boundary loops (of C or G) grouped as polygons with holes, moved by
    (shift, 0): for drawing.

    Parameters
    ----------
    loops : sequence of Loop
        Outer loops counter-clockwise, holes clockwise (local frame).
    shift : float
        Translation along +x (length): the engagement radius.

    Returns
    -------
    list of list of ndarray
        One entry per component: its outer loop's vertices (n, 2) first, then its holes'.
    """
    outers = [lp for lp in loops if not lp.is_hole]
    holes = [lp for lp in loops if lp.is_hole]
    groups: list[list[NDArray]] = [[lp.vertices + [shift, 0.0]] for lp in outers]
    for h in holes:
        p = h.vertices[0]
        owner = next((g for g, lp in zip(groups, outers, strict=True)
                      if _inside(lp.vertices, p)), None)
        if owner is not None:
            owner.append(h.vertices + [shift, 0.0])
    return groups


def _inside(poly: NDArray, p: NDArray) -> bool:
    """Even-odd rule: is the point p inside the polygon (n, 2)? (a drawing helper)."""
    x, y = poly[:, 0], poly[:, 1]
    xn, yn = np.roll(x, -1), np.roll(y, -1)
    crosses = (y > p[1]) != (yn > p[1])
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = x + (p[1] - y) * (xn - x) / (yn - y)
    return bool(np.count_nonzero(crosses & (p[0] < xc)) % 2)


def time_field_grid(params: GameParams, r: float, agent: str, extent: float,
                    n: int = 500) -> NDArray[np.float64]:
    """Minimum free-heading time of one agent over an n x n grid (local frame).

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    r : float
        The engagement radius (length): the defender at (r, 0, 0), the intruder at
        (r + rho_A, 0, pi).
    agent : {"defender", "intruder", "margin"}
        Whose time (time units; the defender's to capture, within its capture radius);
        ``margin`` is t_D - t_A (>= 0 exactly on C).
    extent : float
        The grid covers [-extent, extent]^2 (length).
    n : int
        Points per side.

    Returns
    -------
    ndarray, shape (n, n)
        Row i is y = linspace(-extent, extent, n)[i].
    """
    e = head_on(params, r)
    g = np.linspace(-extent, extent, n)
    pts = np.stack(np.meshgrid(g, g), axis=-1)
    if agent == "defender":
        return e.field_D(e.xi_D_local, pts)[0]
    if agent == "intruder":
        return e.field_A(e.xi_A_local, pts)[0]
    if agent == "margin":
        return e.region("local").margin(pts)
    raise ValueError(f"agent must be defender, intruder or margin, got {agent!r}")


@dataclass(frozen=True)
class AgentPaths:
    """An agent's shortest free-heading Dubins path to a point and every candidate word.

    Attributes
    ----------
    agent : str
        ``defender`` or ``intruder``.
    speed : float
        Its speed (length / time).
    shortest : DubinsPath
        The shortest path (:func:`reach.dubins.path_to_point`).
    candidates : tuple of reach.dubins.WordCandidate
        Every candidate word of the closed form with its path, as
        :func:`reach.dubins.point_words` lists them (LS, RS and both roots of LR and RL).
    """

    agent: str
    speed: float
    shortest: DubinsPath
    candidates: tuple[WordCandidate, ...]

    @property
    def time(self) -> float:
        """Minimum time to the point (time)."""
        return self.shortest.time(self.speed)

    @property
    def shortest_label(self) -> str:
        """The label of the candidate that is the shortest path (its word, and of a CC
        word the root whose length is the shortest's)."""
        same = [c for c in self.candidates if c.word == self.shortest.word]
        return min(same, key=lambda c: abs(c.length - self.shortest.length)).label


def agent_paths(params: GameParams, r: float, point: tuple[float, float]) -> list[AgentPaths]:
    """Both agents' shortest paths to ``point`` and their candidate words (local frame).

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    r : float
        The engagement radius (length).
    point : tuple of float
        The goal (x, y), local frame.

    Returns
    -------
    list of AgentPaths
        The defender's, then the intruder's.

    Raises
    ------
    ValueError
        When the point is too many turning radii away (:func:`reach.dubins.path_to_point`).
    """
    e = head_on(params, r)
    out = []
    for agent, xi, speed, radius in (("defender", e.xi_D_local, 1.0, params.R_D),
                                     ("intruder", e.xi_A_local, params.nu, params.R_A)):
        out.append(AgentPaths(agent, speed, path_to_point(xi, point, radius),
                              point_words(xi, point, radius)))
    return out


def breach(params: GameParams, r: float) -> BreachSearch:
    """The best certified breach path at the head-on engagement at radius ``r``.

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    r : float
        The engagement radius (length).

    Returns
    -------
    BreachSearch
        As :func:`reach.game.head_on_breach` (local frame; about a second once compiled).
    """
    return head_on_breach(head_on(params, r))


def guaranteed_job(values: dict[str, float], r: float, conn) -> None:
    """Child-process entry: G at radius ``r`` (:func:`reach.game.head_on_guaranteed`,
    tens of seconds). A process so that the page can cancel it (terminate) and the session
    stays responsive.

    Parameters
    ----------
    values : dict of str to float
        The six game parameters.
    r : float
        The engagement radius (length).
    conn : multiprocessing.connection.Connection
        Receives ``("ok", loops, area, seconds)`` (G's boundary loops, local frame) or
        ``("error", line)``; closed afterwards.
    """
    try:
        g = head_on_guaranteed(head_on(GameParams(**values), r))
        conn.send(("ok", list(g.loops), float(g.area),
                   float(g.timings.total)))
    except Exception as exc:  # the page shows one line; the child's traceback stays here
        conn.send(("error", " ".join(f"{type(exc).__name__}: {exc}".split())))
    finally:
        conn.close()
