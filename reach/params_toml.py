"""The game's parameters from the bytes of a TOML file, within bounds fixed before parsing.

The one reader of a parameters file: the command line's ``--params`` and the explorer's
upload both call :func:`params_from_toml`. The raw bytes are checked first, against
:data:`MAX_BYTES`, then a linear scan of the text (strings and comments skipped) bounds the
nesting depth (arrays, inline tables and dotted-key parts, :data:`MAX_DEPTH`) and the number
of keys (:data:`MAX_KEYS`); only then does ``tomllib`` parse it. A file past a bound, or
with deep nesting that would still exhaust the parser, gives one ``ValueError`` line and
never a traceback, a memory blow-up or a recursion error. Reading the file (regular files
only, with a timeout) is the caller's; this module does no I/O.
"""

from __future__ import annotations

import re
import tomllib
from collections.abc import Sequence

__all__ = ["MAX_BYTES", "MAX_DEPTH", "MAX_KEYS", "params_from_toml", "toml_shape"]

MAX_BYTES = 1 << 20
"""Largest parameters file read (bytes); the parameters themselves take a few dozen."""
MAX_DEPTH = 8
"""Deepest nesting accepted before parsing (the parameters sit at depth 1)."""
MAX_KEYS = 256
"""Most keys (and table headers) accepted before parsing."""

_TOKEN = re.compile(r'"""|\'\'\'|["\'#\[\]{}=,.\n]')
_STRING_END = {
    '"': re.compile(r'"(?:[^"\\\n]|\\.)*"'),
    "'": re.compile(r"'[^'\n]*'"),
    '"""': re.compile(r'"""(?:[^\\]|\\.)*?"""', re.S),
    "'''": re.compile(r"'''.*?'''", re.S),
}


def toml_shape(text: str) -> tuple[int, int]:
    """The nesting depth and the key count of a TOML text, by a linear scan that skips
    strings and comments (no parse; an unterminated string ends the scan, and the parser
    reports it).

    Parameters
    ----------
    text : str
        The file's text.

    Returns
    -------
    depth : int
        The deepest nesting: open brackets and braces plus the parts of the dotted key
        being defined.
    keys : int
        Key-value pairs and table headers.
    """
    stack: list[str] = []
    in_key, dots, depth, keys = True, 0, 0, 0
    pos = 0
    while True:
        m = _TOKEN.search(text, pos)
        if m is None:
            return depth, keys
        tok, pos = m.group(), m.end()
        if tok in _STRING_END:
            end = _STRING_END[tok].match(text, m.start())
            if end is None:
                return depth, keys
            pos = end.end()
        elif tok == "#":
            nl = text.find("\n", pos)
            pos = len(text) if nl < 0 else nl
        elif tok == "." and in_key:
            dots += 1
            depth = max(depth, len(stack) + dots + 1)
        elif tok == "=":
            depth = max(depth, len(stack) + dots + 1)
            keys += 1
            in_key, dots = False, 0
        elif tok == "[" and in_key and not stack:  # a table header: its parts are a key
            keys += 1
            in_key, dots = True, 0
            close = text.find("\n", pos)
            header = text[pos:len(text) if close < 0 else close]
            depth = max(depth, header.count(".") + 1)
            pos = pos + len(header)
        elif tok in "[{":
            stack.append(tok)
            depth = max(depth, len(stack) + 1)
            in_key, dots = tok == "{", 0
        elif tok in "]}":
            if stack:
                stack.pop()
            in_key = False
        elif tok == ",":
            in_key, dots = bool(stack) and stack[-1] == "{", 0
        elif tok == "\n" and not stack:
            in_key, dots = True, 0


def params_from_toml(data: bytes, source: str, allowed: Sequence[str]) -> dict[str, float]:
    """The parameters a TOML file sets: its top-level keys, each one of ``allowed``, each a
    number.

    Parameters
    ----------
    data : bytes
        The file's content.
    source : str
        Its name, for the messages.
    allowed : sequence of str
        The keys a parameters file may set.

    Returns
    -------
    dict of str to float
        The values given (ints as given; the caller validates them as parameters).

    Raises
    ------
    ValueError
        One line, starting ``--params:``, naming the fault: too large, too deep, too many
        keys, not UTF-8, not TOML, a table, an unknown key or a value that is not a number.
    """
    if len(data) > MAX_BYTES:
        raise ValueError(f"--params: {source} has {len(data)} bytes, more than the "
                         f"{MAX_BYTES} a parameters file may have")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ValueError(f"--params: {source} is not UTF-8 text (TOML): {exc}") from None
    depth, keys = toml_shape(text)
    if depth > MAX_DEPTH:
        raise ValueError(f"--params: {source} nests {depth} levels deep (arrays, tables or "
                         f"dotted keys); at most {MAX_DEPTH} are read, and the parameters "
                         "sit at the top level (e.g. nu = 0.8)")
    if keys > MAX_KEYS:
        raise ValueError(f"--params: {source} has {keys} keys; at most {MAX_KEYS} are read")
    try:
        values = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"--params: {source} is not valid TOML: {exc}") from None
    except (RecursionError, MemoryError):  # bounded above; kept as a last line of defence
        raise ValueError(f"--params: {source} is too deeply nested to read") from None
    for k, v in values.items():
        if isinstance(v, dict):
            raise ValueError(f"--params: [{k}] is a table; put the parameters at the top "
                             f"level of {source} (e.g. nu = 0.8), without a table header")
        if isinstance(v, bool) or not isinstance(v, int | float):
            raise ValueError(f"--params: {k} must be a number, got {_short(v)}")
    unknown = sorted(set(values) - set(allowed))
    if unknown:
        names = ", ".join(_short(k, repr_=False) for k in unknown[:8])
        more = f" and {len(unknown) - 8} more" if len(unknown) > 8 else ""
        raise ValueError(f"--params: unknown key(s) {names}{more}; allowed: "
                         f"{', '.join(allowed)}")
    return values


def _short(v: object, repr_: bool = True, limit: int = 60) -> str:
    """``repr(v)`` (or ``str``) cut to ``limit`` characters, so a message stays one line."""
    text = " ".join((repr(v) if repr_ else str(v)).split())
    return text if len(text) <= limit else text[:limit - 3] + "..."
