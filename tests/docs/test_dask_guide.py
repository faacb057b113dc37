"""The Dask guide starts no open scheduler (issue 31, item 3): it started ``dask scheduler``
on every interface without saying that anyone who reaches port 8786 can run code on the
workers. Every scheduler it starts is bound to the loopback address or protected by TLS,
and the guide says why.
"""

from __future__ import annotations

import re
from pathlib import Path

DOCS = Path(__file__).resolve().parents[2] / "docs"


def scheduler_commands(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines()
            if re.match(r"\s*dask[ -]scheduler\b", line)]


def test_every_scheduler_in_the_docs_is_loopback_or_tls():
    found = {p: scheduler_commands(p.read_text()) for p in DOCS.rglob("*.md")}
    commands = [(p, c) for p, cs in found.items() for c in cs]
    assert commands, "the guide shows how to start a scheduler"
    open_ = [f"{p.name}: {c}" for p, c in commands
             if not re.search(r"--host\s+127\.0\.0\.1|--host\s+localhost|tls", c)]
    assert not open_, open_


def test_the_guide_says_why():
    text = " ".join((DOCS / "guide" / "sweeps.md").read_text().split())
    assert "anyone who can reach its port (8786) can run any code on every worker" in text
    assert "ssh -L 8786:127.0.0.1:8786" in text and "tls://" in text


def test_the_check_can_fail():
    assert scheduler_commands("x\n    dask scheduler   # open\n") == ["dask scheduler   # open"]
