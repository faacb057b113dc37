"""The ``guaranteed`` reading, computed in the background: its lattice search takes seconds,
so it never runs on the interaction path nor on the worker of the cheap details.

Each session has one thread for it (:class:`GuaranteedReading`); a request superseded by a
newer parameter change before it starts is dropped, one that finishes late is discarded by
the page. The results are remembered for the last parameter sets of every session
(:data:`CACHE_SIZE`): a shared link, an undo or a slide back shows them at once. Its lattice
G(0) is the live layers' (:func:`explorer.live.base_region`): computed once for both.
Frame: the head-on local frame (:func:`reach.game.analyze_guaranteed`).
"""

from __future__ import annotations

import logging
import threading
import weakref
from collections import OrderedDict
from concurrent.futures import ThreadPoolExecutor

from explorer.live import FULL, base_region
from explorer.scene import QuickScene, kernel_guard
from reach.game import analyze_guaranteed
from reach.game.reading_result import ReadingResult
from reach.params import GameParams

__all__ = ["CACHE_SIZE", "GuaranteedReading", "remembered"]

LOG = logging.getLogger("explorer")

CACHE_SIZE = 32  #: parameter sets whose guaranteed reading is remembered (all sessions)

_CACHE: OrderedDict[GameParams, ReadingResult] = OrderedDict()
_CACHE_LOCK = threading.Lock()


def remembered(params: GameParams) -> ReadingResult | None:
    """The guaranteed reading at ``params`` if computed lately (by any session).

    Parameters
    ----------
    params : GameParams
        The game's parameters.

    Returns
    -------
    ReadingResult or None
    """
    with _CACHE_LOCK:
        res = _CACHE.get(params)
        if res is not None:
            _CACHE.move_to_end(params)
        return res


def _remember(params: GameParams, res: ReadingResult) -> None:
    with _CACHE_LOCK:
        _CACHE[params] = res
        while len(_CACHE) > CACHE_SIZE:
            _CACHE.popitem(last=False)


class GuaranteedReading:
    """One session's background computation of the guaranteed reading.

    Parameters
    ----------
    page : explorer.app.Explorer
        The session's page, held weakly (a closed page is freed while a search still runs):
        its ``generation`` (a counter of parameter changes; a request no longer current is
        dropped before it starts) and its ``deliver_guaranteed(gen, result, line)``, called
        on the worker thread with the result or a one-line failure (logged in full).
    """

    def __init__(self, page) -> None:
        self.page = weakref.ref(page)
        self.worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="explorer-guaranteed")

    def request(self, scene: QuickScene, gen: int) -> None:
        """Compute the reading at ``scene``'s parameters, then hand it to the page.

        Parameters
        ----------
        scene : QuickScene
            The parameters and their head-on engagement at r = 0 (its time fields reused).
        gen : int
            The page's generation at the request.
        """
        self.worker.submit(self._run, scene, gen)

    def _current(self, gen: int):
        page = self.page()
        return page if page is not None and page.generation == gen else None

    def _run(self, scene: QuickScene, gen: int) -> None:
        if self._current(gen) is None:
            return  # superseded (or the page closed) before it started
        res = remembered(scene.params)
        line = None
        if res is None:
            try:
                region = base_region(scene.params, FULL)  # takes the kernel guard itself
                with kernel_guard():
                    res = analyze_guaranteed(scene.engagement, FULL, region)
                _remember(scene.params, res)
            except Exception as exc:  # one line on the page, the traceback in the log
                if self._current(gen) is None:
                    return  # the page closed (or the process exits) while it ran: no reader
                LOG.exception("the guaranteed reading failed")
                res, line = None, " ".join(f"{type(exc).__name__}: {exc}".split())
        page = self._current(gen)
        if page is not None:
            page.deliver_guaranteed(gen, res, line)

    def close(self) -> None:
        """Stop taking requests (one running finishes; its result is discarded)."""
        self.worker.shutdown(wait=False, cancel_futures=True)
