"""The ``explore`` subcommand: the live explorer in the browser (the package ``explorer``).

The web framework (Panel) is the ``explore`` extra: the explorer is imported only when the
subcommand runs (:mod:`experiments.commands.heavy`), so ``dubins-defense --help`` stays fast
and no other command needs it.
"""

from __future__ import annotations

import importlib.util
import sys

from experiments.commands import heavy
from experiments.commands.args import UsageError, print_json, run_provenance
from experiments.commands.runtime import Interrupted, add_output_flags

__all__ = ["EXTRA_HINT", "add_explore", "run_explore"]

EXTRA_HINT = "the explorer needs the explore extra: pip install 'dubins-defense[explore]'"
"""The line printed (exit 2) when Panel is not installed."""


def add_explore(sub) -> None:
    """Declare the ``explore`` subcommand: serve the live explorer on a local port.

    Parameters
    ----------
    sub : argparse subparsers action
        What ``add_subparsers()`` of the main parser returned; the new parser's ``run`` is
        :func:`run_explore`.
    """
    p = sub.add_parser(
        "explore",
        help="the live explorer in the browser (needs the explore extra)",
        description="Serve a local web page to slide the game's parameters and see C, the "
        "readings, paths, the chain and the game. Binds 127.0.0.1 unless --host says "
        "otherwise.",
    )
    p.add_argument("--port", type=int, default=5006, help="TCP port (default 5006; 0: any)")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to bind (default 127.0.0.1: this machine only); on another "
                   "address the page works only when served under that address (see "
                   "--allow-origin)")
    p.add_argument("--allow-origin", action="append", default=[], metavar="HOST[:PORT]",
                   help="another origin whose pages may open the explorer's websocket, e.g. "
                   "the name the machine is reached by; repeatable, never * (default: the "
                   "--host given, and on 127.0.0.1 also localhost)")
    p.add_argument("--no-browser", action="store_true", help="do not open a browser")
    add_output_flags(p)
    p.set_defaults(run=run_explore)


def run_explore(args) -> int:
    """Run ``explore``: serve until interrupted. With ``--json``, first print the address
    served and the origins allowed as JSON on stdout (a script starting the explorer reads
    where it is); ``--quiet`` leaves out the start-up lines on stderr (not the warning of an
    address other than this machine's).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments of ``explore``.

    Returns
    -------
    int
        Exit status: 130 when stopped (Ctrl-C), 2 when the extra is missing, the port or
        an origin is invalid, or the address cannot be bound.
    """
    if not 0 <= args.port <= 65535:
        raise UsageError(f"--port must be in [0, 65535], got {args.port}")
    if "*" in args.allow_origin:
        raise UsageError("--allow-origin *: any origin would let any web page drive the "
                         "explorer from a visitor's browser; name the hosts")
    if importlib.util.find_spec("panel") is None:
        raise UsageError(EXTRA_HINT)
    server = heavy.explorer  # Panel (the explore extra), which no other subcommand needs
    if args.json:
        print_json({"provenance": run_provenance(args), "url": f"http://{args.host}:{args.port}/",
                    "host": args.host, "port": args.port,
                    "origins": server.allowed_origins(args.host, args.port, args.allow_origin)})
        sys.stdout.flush()
    try:
        server.serve(args.host, args.port, show=not args.no_browser, origins=args.allow_origin,
              quiet=args.quiet)
    except KeyboardInterrupt:
        pass  # Ctrl-C during the start-up; Panel's own handler stops a running server
    except OSError as exc:  # the address is taken or cannot be bound
        raise UsageError(f"--host/--port: cannot listen on {args.host}:{args.port}: "
                         f"{exc.strerror or exc}") from None
    # the server returns only once stopped (Ctrl-C): an interrupt, as every command's
    raise Interrupted("the explorer stopped; nothing was written")
