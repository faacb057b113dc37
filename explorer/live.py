"""Live G and best breach path: recomputed in the background on every change, when enabled.

G at the head-on engagement at radius r is G at r = 0 moved by (r, 0) (the time fields are
translation invariant: :meth:`reach.certify.GuaranteedRegion.translated`), and G at r = 0
depends only on rho_A, the speeds, the turn rates and the capture radius
(:data:`G_FIELDS`), not on r_T, rho_T, the engagement radius or the reading. So the lattice
G(0) is remembered per those parameters and resolution (:func:`base_region`, the last
:data:`CACHE_SIZE`, shared by every session and by the guaranteed reading), and a change of
r alone, or of the reading, only moves it and searches the breach paths again.

On a change, the session's persistent worker thread (:class:`LiveWorker`), once the cheap
details of the change are computed, draws a coarse G
(:data:`COARSE`) and the best breach path searched with its lattice, then the same at
:data:`FULL`; a stage whose request has been superseded is skipped, and a result arriving
late is ignored by the page. Every stage is sound: a point drawn in G is certified at the
resolution drawn; a coarser lattice certifies fewer points, so a coarse G is smaller, never
wrong. Frame: the head-on local frame at the drawn engagement.
"""

from __future__ import annotations

import logging
import threading
import time
import weakref
from collections import OrderedDict
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

from explorer.scene import kernel_guard
from reach.certify import DEFAULT_RESOLUTION, BreachSearch, GuaranteedRegion, LatticeResolution
from reach.game import head_on, head_on_breach, head_on_guaranteed
from reach.params import GameParams

__all__ = ["CACHE_SIZE", "COARSE", "FULL", "G_FIELDS", "STAGES", "LiveLayers", "LiveWorker",
           "base_region", "g_key", "known_region"]

LOG = logging.getLogger("explorer")

COARSE = LatticeResolution(spacing=0.25, headings=32)
"""The first stage's lattice: G and the breach search on it in about a second."""
FULL = DEFAULT_RESOLUTION  #: the second stage's lattice (the command line's default)
STAGES = (("coarse", COARSE), ("full", FULL))  #: (name, resolution), in drawing order
G_FIELDS = ("rho_A", "nu", "omega_A", "omega_D", "capture_radius")
"""The parameters G at r = 0 depends on (the intruder starts at (rho_A, 0) heading -x)."""
CACHE_SIZE = 6  #: lattices G(0) remembered (every session, both resolutions)

_G0: OrderedDict[tuple, GuaranteedRegion] = OrderedDict()
_LOCK = threading.Lock()
_KEY_LOCKS: dict[tuple, threading.Lock] = {}


def g_key(params: GameParams) -> tuple[float, ...]:
    """The values of :data:`G_FIELDS` (what G at r = 0 is remembered by).

    Parameters
    ----------
    params : GameParams
        The game's parameters.

    Returns
    -------
    tuple of float
    """
    return tuple(getattr(params, name) for name in G_FIELDS)


def known_region(params: GameParams, resolution: LatticeResolution) -> GuaranteedRegion | None:
    """G at r = 0 for ``params`` at ``resolution`` if remembered, else None.

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    resolution : LatticeResolution
        The lattice's resolution.

    Returns
    -------
    GuaranteedRegion or None
        Head-on local frame at r = 0.
    """
    with _LOCK:
        return _G0.get((g_key(params), resolution))


def base_region(params: GameParams, resolution: LatticeResolution) -> GuaranteedRegion:
    """G at the head-on engagement at r = 0 (:func:`reach.game.head_on_guaranteed`),
    remembered; two threads asking for the same one compute it once.

    Parameters
    ----------
    params : GameParams
        The game's parameters (only :data:`G_FIELDS` matter).
    resolution : LatticeResolution
        The lattice's resolution.

    Returns
    -------
    GuaranteedRegion
        Head-on local frame at r = 0.
    """
    key = (g_key(params), resolution)
    with _LOCK:
        lock = _KEY_LOCKS.setdefault(key, threading.Lock())
    with lock:
        with _LOCK:
            found = _G0.get(key)
            if found is not None:
                _G0.move_to_end(key)
                return found
        with kernel_guard():
            region = head_on_guaranteed(head_on(params, 0.0), resolution)
        with _LOCK:
            _G0[key] = region
            while len(_G0) > CACHE_SIZE:
                old, _ = _G0.popitem(last=False)
                _KEY_LOCKS.pop(old, None)
    return region


@dataclass(frozen=True, kw_only=True)
class LiveLayers:
    """G and the best breach path at one engagement, at one resolution.

    Attributes
    ----------
    params : GameParams
        The parameters they were computed for.
    r : float
        The engagement radius (length).
    stage : str
        ``coarse`` or ``full`` (:data:`STAGES`).
    resolution : LatticeResolution
        The lattice of G and of the breach search.
    region : GuaranteedRegion
        G at radius r (head-on local frame).
    search : BreachSearch
        The breach search with G's lattice (:func:`reach.game.head_on_breach`).
    seconds : float
        Wall time of this stage (s; G's lattice is 0 when it was remembered).
    """

    params: GameParams
    r: float
    stage: str
    resolution: LatticeResolution
    region: GuaranteedRegion
    search: BreachSearch
    seconds: float


def live_layers(params: GameParams, r: float, stage: str,
                resolution: LatticeResolution) -> LiveLayers:
    """G (from the remembered G(0), moved to r) and the breach search with its lattice.

    Parameters
    ----------
    params : GameParams
        The game's parameters.
    r : float
        The engagement radius (length).
    stage : str
        The stage's name.
    resolution : LatticeResolution
        The lattice's resolution.

    Returns
    -------
    LiveLayers
    """
    t0 = time.perf_counter()
    region = base_region(params, resolution).translated(r, 0.0)
    with kernel_guard():
        search = head_on_breach(head_on(params, r), lattice=region)
    return LiveLayers(params=params, r=r, stage=stage, resolution=resolution, region=region,
                      search=search, seconds=time.perf_counter() - t0)


class LiveWorker:
    """One session's thread for live G and breach path.

    Parameters
    ----------
    deliver : callable
        ``deliver(request, layers, line)``, called on the worker thread after each stage with
        the :class:`LiveLayers` or a one-line failure (logged in full), held weakly through
        its object (a closed page is freed while a search runs).
    executor : concurrent.futures.Executor, optional
        Where the stages run: the session's worker, so that they queue behind the cheaper
        details of the same change (default: a thread of its own).
    """

    def __init__(self, deliver, executor=None) -> None:
        self.deliver = weakref.WeakMethod(deliver)
        self.request_id = 0
        self.owned = executor is None
        self.worker = executor or ThreadPoolExecutor(max_workers=1,
                                                     thread_name_prefix="explorer-live")

    def request(self, params: GameParams, r: float) -> int:
        """Compute the stages for ``params`` at radius ``r``; supersedes every earlier
        request.

        Parameters
        ----------
        params : GameParams
            The game's parameters.
        r : float
            The engagement radius (length).

        Returns
        -------
        int
            The request's number (the page ignores results of any other).
        """
        self.request_id += 1
        self.worker.submit(self._run, params, r, self.request_id)
        return self.request_id

    def _run(self, params: GameParams, r: float, rid: int) -> None:
        stages = STAGES[1:] if known_region(params, FULL) is not None else STAGES
        for stage, resolution in stages:
            if rid != self.request_id:
                return  # superseded before this stage started
            try:
                layers, line = live_layers(params, r, stage, resolution), None
            except Exception as exc:  # one line on the page, the traceback in the log
                LOG.exception("live G failed")
                layers, line = None, " ".join(f"{type(exc).__name__}: {exc}".split())
            deliver = self.deliver()
            if deliver is None or rid != self.request_id:
                return
            deliver(rid, layers, line)
            if line is not None:
                return

    def cancel(self) -> None:
        """Supersede every request (a stage running finishes; its result is ignored)."""
        self.request_id += 1

    def close(self) -> None:
        """Stop taking requests (and the thread, if its own)."""
        self.cancel()
        if self.owned:
            self.worker.shutdown(wait=False, cancel_futures=True)
