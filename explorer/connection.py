"""No silent failure: the page says when its connection to the server is lost, and every
exception raised in a session's callbacks is logged in full and shown on its page.

- :func:`watch_connection`: Bokeh's client fires ``connection_lost`` when the page's
  websocket closes (the server stopped, the machine slept, a proxy cut it); a banner then
  covers the top of the page with what happened and how to get a working page back. It is
  JavaScript run in the browser: the server is gone by then.
- :func:`report_exception`: Panel's ``exception_handler`` (one per process): the traceback
  goes to the ``explorer`` log, one line to the message bar of the session that raised it.
"""

from __future__ import annotations

import logging
import weakref

import panel as pn
from bokeh.models import CustomJS

from explorer import text

__all__ = ["LOST_LINE", "register_page", "report_exception", "watch_connection"]

LOG = logging.getLogger("explorer")

LOST_LINE = ("Connection to the explorer server lost: this page no longer updates. If "
             "dubins-defense explore stopped, start it again; then reload this page (F5).")
"""The banner's text (plain text; the page shows it literally)."""

_BANNER_JS = """
if (document.querySelector('.connection-lost') === null) {
  const div = document.createElement('div');
  div.className = 'connection-lost';
  div.setAttribute('role', 'alert');
  div.style.cssText = 'position:fixed;top:0;left:0;right:0;z-index:10000;padding:10px 16px;' +
    'background:#b00020;color:white;font:bold 15px sans-serif;';
  div.textContent = line;
  const again = document.createElement('button');
  again.textContent = 'Reload';
  again.style.cssText = 'margin-left:12px;font:inherit;color:#b00020;background:white;' +
    'border:0;padding:2px 10px;cursor:pointer';
  again.onclick = () => window.location.reload();
  div.appendChild(again);
  document.body.appendChild(div);
}
"""

_PAGES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # document -> page


def watch_connection(doc) -> None:
    """Show :data:`LOST_LINE` (and a reload button) when ``doc``'s connection is lost.

    Parameters
    ----------
    doc : bokeh.document.Document or None
        The session's document (None outside a server: nothing to watch).
    """
    if doc is not None:
        doc.js_on_event("connection_lost", CustomJS(args={"line": LOST_LINE},
                                                    code=_BANNER_JS))


def register_page(doc, page) -> None:
    """Make ``page`` (with a ``show_error(line)`` method) the one :func:`report_exception`
    tells about the exceptions raised under ``doc`` (kept weakly: a closed page is freed).

    Parameters
    ----------
    doc : bokeh.document.Document or None
        The session's document.
    page : object
        The session's page.
    """
    if doc is not None:
        _PAGES[doc] = weakref.ref(page)


def report_exception(exc: BaseException) -> None:
    """Panel's exception handler: log the traceback, show one line on the raising page.

    Parameters
    ----------
    exc : BaseException
        What a callback raised.
    """
    LOG.error("a callback of the page failed", exc_info=exc)
    ref = _PAGES.get(pn.state.curdoc) if pn.state.curdoc is not None else None
    page = ref() if ref is not None else None
    if page is not None:
        page.show_error(f"dubins-defense: internal error: {text.one_line(exc)} "
                        "(the traceback is in the server's log)")
