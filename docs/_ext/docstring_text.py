"""Docstring text the reST parser would misread, made literal before it is parsed.

The docstrings write plain-text mathematics: ``|theta_G|``, ``|x_A - x_D|``. In reST a
word between bars is a substitution reference, an error when nothing defines it. Bars are
escaped everywhere except inside inline literals (double backticks) and literal blocks,
where a backslash would be shown.
"""

from __future__ import annotations

import re

__all__ = ["escape_bars"]

_LITERAL = re.compile(r"(``.*?``)")
_BAR_PAIR = re.compile(r"(?<![\\|])\|(?=\S)([^|]*?\S)\|(?!\|)")


def _escape_line(line: str) -> str:
    parts = _LITERAL.split(line)
    for i in range(0, len(parts), 2):  # even parts: outside ``...``
        parts[i] = _BAR_PAIR.sub(r"\\|\1\\|", parts[i])
    return "".join(parts)


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def escape_bars(lines: list[str]) -> list[str]:
    """``lines`` with every ``|...|`` pair outside literals escaped as ``\\|...\\|``."""
    out = []
    block_indent = None  # indentation of the paragraph that opened a literal block
    for line in lines:
        if block_indent is not None:
            if not line.strip() or _indent(line) > block_indent:
                out.append(line)
                continue
            block_indent = None
        out.append(_escape_line(line))
        stripped = line.rstrip()
        if stripped.endswith("::") or stripped.startswith(".. math::"):
            block_indent = _indent(line)
    return out
