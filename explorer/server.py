"""Serving the explorer: one Panel server on a local address.

Security: the server binds 127.0.0.1 unless told otherwise; the page reaches the machine's
files only through its explicit upload (a params file, read in memory) and download (the
current params file); it runs no command.
"""

from __future__ import annotations

import sys

import panel as pn

from explorer.app import build_page
from explorer.scene import agent_paths, engagement_r, quick_scene, reading_details
from reach.game.readings import PAPER_READINGS
from reach.params import GameParams

__all__ = ["LOCAL_HOST", "serve", "warm_up"]

LOCAL_HOST = "127.0.0.1"  #: the default address: this machine only


def warm_up() -> None:
    """Run one redraw at the paper's parameters, so that numba's kernels are loaded (or
    compiled, the first time) before the first page is asked for."""
    scene = quick_scene(GameParams.paper())
    for name in PAPER_READINGS:
        reading_details(scene, name)
    agent_paths(scene.params, engagement_r(scene, PAPER_READINGS[0]), (1.0, 1.0))


def serve(host: str = LOCAL_HOST, port: int = 5006, show: bool = True) -> None:
    """Serve the explorer until interrupted.

    Parameters
    ----------
    host : str
        The address to bind (default 127.0.0.1: this machine only).
    port : int
        The TCP port (0: any free one).
    show : bool
        Open the page in the default browser.
    """
    if host != LOCAL_HOST:
        print(f"dubins-defense explore: binding {host}, not {LOCAL_HOST}: the explorer is "
              "reachable from other machines on that address", file=sys.stderr)
    print("dubins-defense explore: loading the kernels (the first page is drawn now)",
          file=sys.stderr, flush=True)
    warm_up()
    origin = [f"{host}:{port}", f"localhost:{port}", f"{LOCAL_HOST}:{port}"]
    print(f"dubins-defense explore: serving http://{host}:{port}/ (Ctrl-C stops)",
          file=sys.stderr, flush=True)
    pn.serve({"/": build_page}, address=host, port=port, show=show,
             websocket_origin=origin if host not in ("0.0.0.0", "::") else "*",
             title="dubins-defense explorer", verbose=False)
