"""``python probe_cli.py MODULES.json ARGS...``: the command line with ARGS, then the names
of the modules imported written to MODULES.json (at exit, whatever the exit status)."""

import atexit
import json
import sys

OUT = sys.argv.pop(1)


def _dump() -> None:
    with open(OUT, "w") as fh:
        json.dump(sorted(sys.modules), fh)


atexit.register(_dump)

from experiments.cli import main  # noqa: E402  (after the hook, so every import is seen)

sys.exit(main())
