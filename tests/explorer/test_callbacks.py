"""explorer.callbacks.weakly: a callback on the page's document holds the page weakly."""

from __future__ import annotations

import gc
import weakref

from explorer.callbacks import weakly


class Page:
    def __init__(self) -> None:
        self.shown: list = []

    def show(self, value) -> None:
        self.shown.append(value)


def test_the_callback_calls_its_method_while_the_page_lives():
    page = Page()
    cb = weakly(page.show, 3)
    cb()
    assert page.shown == [3]


def test_a_pending_callback_does_not_keep_a_closed_page_alive():
    """A session ended before its callback ran: Bokeh keeps the callback; the page goes."""
    page = Page()
    cb = weakly(page.show, [0.0] * 1000)
    ref = weakref.ref(page)
    del page
    gc.collect()
    assert ref() is None
    cb()  # after the page is freed: nothing, no error


def test_a_strong_callback_would_keep_it_the_check_can_fail():
    from functools import partial

    page = Page()
    cb = partial(page.show, 1)  # what the page scheduled before
    ref = weakref.ref(page)
    del page
    gc.collect()
    assert ref() is not None
    del cb


def test_a_plain_function_is_called_as_it_is():
    seen = []
    weakly(seen.append, 5)()
    assert seen == [5]
