"""The page's callbacks on its Bokeh document, holding the page weakly.

A worker thread hands its result to the page's event loop with
``doc.add_next_tick_callback(cb)`` (a redraw after a pause, with ``add_timeout_callback``).
When the session has ended by then, Bokeh keeps the callback, and a callback that holds the
page keeps the page, its figures and their data alive with it. :func:`weakly` makes the
callback hold its page weakly: run after the page is freed, it does nothing. :func:`later`
and :func:`after` are how a page schedules work on its document; once its session has ended
(``page.closed``) they schedule nothing, so no result is queued on a document nobody reads.
"""

from __future__ import annotations

import inspect
import weakref
from collections.abc import Callable
from typing import Any

__all__ = ["after", "later", "weakly"]


def weakly(method: Callable[..., Any], *args: Any) -> Callable[[], None]:
    """``method(*args)`` as a callback of no arguments that holds ``method``'s
    object weakly.

    Parameters
    ----------
    method : callable
        The page's (or one of its parts') method to call; any other callable is held as
        it is.
    *args
        Its arguments, held strongly (results, not the page).

    Returns
    -------
    callable
        Calls ``method`` if its object is still alive, else nothing.
    """
    if not inspect.ismethod(method):  # a plain function holds no page of its own
        return lambda: method(*args)
    ref = weakref.WeakMethod(method)

    def call() -> None:
        bound = ref()
        if bound is not None:
            bound(*args)

    return call


def later(page: Any, method: Callable[..., Any], *args: Any) -> None:
    """``method(*args)`` on ``page``'s event loop at its next tick (how a worker thread
    hands a result over), held weakly (:func:`weakly`); nothing once ``page.closed``.

    Parameters
    ----------
    page : explorer.app.Explorer
        The page: its ``doc`` (Bokeh's document) and ``closed`` (its session ended).
    method : callable
        What to run, usually a method of the page or of one of its tabs.
    *args
        Its arguments.
    """
    if not page.closed:
        page.doc.add_next_tick_callback(weakly(method, *args))


def after(page: Any, ms: float, method: Callable[..., Any], *args: Any) -> None:
    """``method(*args)`` on ``page``'s event loop after ``ms`` milliseconds, as
    :func:`later` (a redraw after a pause in the changes).

    Parameters
    ----------
    page : explorer.app.Explorer
        The page, as for :func:`later`.
    ms : float
        The delay (milliseconds).
    method : callable
        What to run.
    *args
        Its arguments.
    """
    if not page.closed:
        page.doc.add_timeout_callback(weakly(method, *args), ms)
