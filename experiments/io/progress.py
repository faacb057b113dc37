"""Progress on stderr that says what is true: a bar where the steps are counted, a spinner
with the elapsed time where a stage's length is unknown.

- :func:`progress_bar`: a tqdm bar of ``total`` steps of a named unit (each ``update(k)``
  counts k of them, so a bar over trials counts trials, not chunks of them);
- :class:`StageSpinner`: "stage k of n: NAME" with a spinner and the stage's elapsed time,
  redrawn by a background thread, and no ETA (a stage's length is not known in advance).
"""

from __future__ import annotations

import sys
import threading
import time
from typing import TextIO

from tqdm import tqdm

__all__ = ["SPIN_PERIOD", "StageSpinner", "progress_bar"]

SPIN_PERIOD = 0.25
"""Seconds between two redraws of a :class:`StageSpinner` (s)."""


def progress_bar(total: int, desc: str, unit: str, enabled: bool = True) -> tqdm:
    """A progress bar of ``total`` steps on stderr (call ``update(k)``, then ``close()``);
    with ``enabled`` False it prints nothing.

    Parameters
    ----------
    total : int
        Number of steps.
    desc : str
        Label printed before the bar.
    unit : str
        Name of one step (e.g. ``"case"``), as ``update`` counts them.
    enabled : bool
        False for a silent bar.

    Returns
    -------
    tqdm
        The bar.
    """
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False,
                disable=not enabled)


class StageSpinner:
    """Stages of unknown length on one stderr line: ``DESC: stage k of n, NAME | T s``
    (T the seconds elapsed).

    Call :meth:`start` as each stage begins and :meth:`close` at the end (the line is
    erased). With ``enabled`` False both do nothing.

    Parameters
    ----------
    desc : str
        The label (the subcommand).
    total : int
        Number of stages.
    enabled : bool
        False: print nothing.
    stream : file, optional
        Where to draw (default ``sys.stderr``).
    """

    FRAMES = "|/-\\"

    def __init__(self, desc: str, total: int, enabled: bool = True,
                 stream: TextIO | None = None) -> None:
        self.desc, self.total, self.enabled = desc, total, enabled
        self.stream = sys.stderr if stream is None else stream
        self.k = 0
        self.name = ""
        self.t0 = time.monotonic()
        self.lock = threading.Lock()
        self.stop = threading.Event()
        self.thread: threading.Thread | None = None
        self.width = 0

    def start(self, name: str) -> None:
        """Stage ``name`` begins (the one before it is done).

        Parameters
        ----------
        name : str
            The stage's name, shown beside the counter.
        """
        if not self.enabled:
            return
        with self.lock:
            self.k += 1
            self.name = name
            self.t0 = time.monotonic()
        if self.thread is None:
            self.thread = threading.Thread(target=self._spin, daemon=True,
                                           name="stage-spinner")
            self.thread.start()
        self._draw(0)

    def line(self, frame: int = 0) -> str:
        """The line as drawn now (without the carriage return).

        Parameters
        ----------
        frame : int
            The spinner's frame.

        Returns
        -------
        str
        """
        with self.lock:
            elapsed = time.monotonic() - self.t0
            return (f"{self.desc}: stage {self.k} of {self.total}, {self.name} "
                    f"{self.FRAMES[frame % len(self.FRAMES)]} {elapsed:.0f} s")

    def _draw(self, frame: int) -> None:
        text = self.line(frame)
        pad = max(self.width - len(text), 0)
        self.width = len(text)
        try:
            self.stream.write("\r" + text + " " * pad)
            self.stream.flush()
        except (OSError, ValueError):
            self.stop.set()  # stderr closed or gone: stop drawing, never fail the run

    def _spin(self) -> None:
        frame = 0
        while not self.stop.wait(SPIN_PERIOD):
            frame += 1
            self._draw(frame)

    def close(self) -> None:
        """The last stage is done: stop the spinner and erase its line."""
        if self.thread is None:
            return
        self.stop.set()
        self.thread.join(2 * SPIN_PERIOD + 1.0)
        self.thread = None
        try:
            self.stream.write("\r" + " " * self.width + "\r")
            self.stream.flush()
        except (OSError, ValueError):
            pass  # stderr closed: nothing to erase
