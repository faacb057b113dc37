"""The ``guaranteed`` reading, computed in the background: its lattice search takes seconds,
so it never runs on the interaction path nor on the worker of the cheap details.

Each session has one thread for it (:class:`GuaranteedReading`); a request superseded by a
newer parameter change before it starts is dropped, one that finishes late is discarded by
the page. The results are remembered for the last parameter sets of every session
(:data:`CACHE_SIZE`): a shared link, an undo or a slide back shows them at once.
Frame: the head-on local frame (:func:`reach.game.analyze_guaranteed`).
"""

from __future__ import annotations

import logging
import threading
from collections import OrderedDict
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor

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
    current : callable
        Returns the page's generation (a counter of parameter changes): a request whose
        generation is no longer current is dropped before it starts.
    """

    def __init__(self, current: Callable[[], int]) -> None:
        self.current = current
        self.worker = ThreadPoolExecutor(max_workers=1, thread_name_prefix="explorer-guaranteed")

    def request(self, scene: QuickScene, gen: int,
                deliver: Callable[[int, ReadingResult | None, str | None], None]) -> None:
        """Compute the reading at ``scene``'s parameters, then call ``deliver``.

        Parameters
        ----------
        scene : QuickScene
            The parameters and their head-on engagement at r = 0 (its time fields reused).
        gen : int
            The page's generation at the request.
        deliver : callable
            Called on the worker thread as ``deliver(gen, result, None)``, or
            ``deliver(gen, None, line)`` with a one-line failure (logged in full).
        """
        self.worker.submit(self._run, scene, gen, deliver)

    def _run(self, scene: QuickScene, gen: int, deliver) -> None:
        if gen != self.current():
            return  # superseded before it started
        res = remembered(scene.params)
        if res is None:
            try:
                with kernel_guard():
                    res = analyze_guaranteed(scene.engagement)
            except Exception as exc:  # one line on the page, the traceback in the log
                LOG.exception("the guaranteed reading failed")
                deliver(gen, None, " ".join(f"{type(exc).__name__}: {exc}".split()))
                return
            _remember(scene.params, res)
        deliver(gen, res, None)

    def close(self) -> None:
        """Stop taking requests (one running finishes; its result is discarded)."""
        self.worker.shutdown(wait=False, cancel_futures=True)
