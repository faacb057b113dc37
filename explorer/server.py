"""Serving the explorer: one Panel server on a local address.

Security: the server binds 127.0.0.1 unless told otherwise; the page reaches the machine's
files only through its explicit upload (a params file, read in memory, within the bounds
of :mod:`reach.params_toml`) and download (the current params file); it runs no command;
every text it shows is escaped (:func:`explorer.text.message_html`). The page's websocket
accepts only the origins of :func:`allowed_origins`, never any origin: on a non-loopback
address, the host given (and those named with ``--allow-origin``), so that a web page
elsewhere cannot drive the explorer from a visitor's browser. Each session runs at most one
G process (:class:`explorer.guaranteed_tab.OnDemand`).
"""

from __future__ import annotations

import ipaddress
import socket
import sys
from collections.abc import Sequence

import panel as pn

from explorer.app import build_page
from explorer.scene import agent_paths, engagement_r, quick_scene, reading_details
from reach.game.readings import PAPER_READINGS
from reach.params import GameParams

__all__ = ["IDLE_CONNECTION_TIMEOUT", "LOCAL_HOST", "allowed_origins", "free_port",
           "is_loopback", "serve", "server_options", "warm_up"]

LOCAL_HOST = "127.0.0.1"  #: the default address: this machine only
IDLE_CONNECTION_TIMEOUT = 10
"""Seconds an idle keep-alive HTTP connection stays open (tornado's default is an hour). The
timer of each page request keeps that request's context, and so its session's page, until
it would have fired, even when cancelled: an hour of every page loaded."""


def warm_up() -> None:
    """Run one redraw at the paper's parameters, so that numba's kernels are loaded (or
    compiled, the first time) before the first page is asked for."""
    scene = quick_scene(GameParams.paper())
    for name in PAPER_READINGS:
        reading_details(scene, name)
    agent_paths(scene.params, engagement_r(scene, PAPER_READINGS[0]), (1.0, 1.0))


def is_loopback(host: str) -> bool:
    """Whether ``host`` is this machine only (``localhost``, 127.0.0.0/8, ``::1``).

    Parameters
    ----------
    host : str
        An address or a host name.

    Returns
    -------
    bool
    """
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def allowed_origins(host: str, port: int, extra: Sequence[str] = ()) -> list[str]:
    """The origins (``HOST:PORT``) whose pages may open the explorer's websocket.

    Parameters
    ----------
    host : str
        The address bound.
    port : int
        The port.
    extra : sequence of str
        Origins named with ``--allow-origin`` (``HOST[:PORT]``).

    Returns
    -------
    list of str
        On a loopback address: it, ``localhost`` and 127.0.0.1 at ``port``; otherwise the
        host given at ``port``; then ``extra``. Never ``*``.
    """
    if "*" in extra:
        raise ValueError("--allow-origin *: any origin would let any web page drive the "
                         "explorer from a visitor's browser; name the hosts")
    own = ([f"{host}:{port}", f"localhost:{port}", f"{LOCAL_HOST}:{port}"]
           if is_loopback(host) else [f"{host}:{port}"])
    return list(dict.fromkeys([*own, *extra]))


def serve(host: str = LOCAL_HOST, port: int = 5006, show: bool = True,
          origins: Sequence[str] = (), quiet: bool = False) -> None:
    """Serve the explorer until interrupted (then return).

    The address is bound first: a port in use fails at once (``OSError``), before the
    kernels load; ``port`` 0 is resolved to a free port, and the port bound is printed.

    Parameters
    ----------
    host : str
        The address to bind (default 127.0.0.1: this machine only).
    port : int
        The TCP port (0: any free one).
    show : bool
        Open the page in the default browser.
    origins : sequence of str
        More origins allowed to open the websocket (:func:`allowed_origins`).
    quiet : bool
        Leave out the start-up lines on stderr (``explore --quiet``); the warning of a
        non-loopback address is printed all the same.

    Raises
    ------
    OSError
        When the address cannot be bound.
    """
    if port == 0:
        port = free_port(host)
    allowed = allowed_origins(host, port, origins)
    server = pn.serve({"/": build_page}, show=False, start=False,
                      **server_options(host, port, allowed))  # binds now
    if not is_loopback(host):
        print(f"dubins-defense explore: binding {host}, not {LOCAL_HOST}: anyone who can "
              f"reach port {port} there can open the page and start computations; the page "
              f"works only when served as {', '.join(allowed)} (--allow-origin adds hosts)",
              file=sys.stderr)
    if not quiet:
        print(f"dubins-defense explore: listening on {host}:{server.port}; loading the "
              "kernels (the first page is drawn now)", file=sys.stderr, flush=True)
    warm_up()
    if not quiet:
        print(f"dubins-defense explore: serving http://{host}:{server.port}/ (Ctrl-C stops)",
              file=sys.stderr, flush=True)
    server.start()
    if show:
        server.io_loop.add_callback(server.show, "/")
    try:  # Ctrl-C reaches the command line, which exits 130 like every command
        server.io_loop.start()
    finally:
        server.stop()


def free_port(host: str) -> int:
    """A TCP port free on ``host`` now (the system's choice for port 0).

    Parameters
    ----------
    host : str
        The address.

    Returns
    -------
    int
    """
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    with socket.socket(family, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def server_options(host: str, port: int, origins: Sequence[str]) -> dict:
    """The keyword arguments of ``panel.serve`` (besides the page and ``show``).

    Parameters
    ----------
    host : str
        The address to bind.
    port : int
        The port.
    origins : sequence of str
        The allowed websocket origins (:func:`allowed_origins`).

    Returns
    -------
    dict
    """
    return {"address": host, "port": port, "websocket_origin": list(origins),
            "title": "dubins-defense explorer", "verbose": False,
            "http_server_kwargs": {"idle_connection_timeout": IDLE_CONNECTION_TIMEOUT}}
