"""One reader for parameter files (issue 31, items 4 to 6): the command line's ``--params``
and the explorer's upload read through :func:`reach.params_toml.params_from_toml`, which
bounds the size, the nesting and the key count before ``tomllib`` parses; the command line
reads only a regular file, with a timeout. Each hostile file gives one line and exit 2
(the explorer: the same line), never a traceback, a memory blow-up or a hang.
"""

from __future__ import annotations

import os
import resource
import subprocess
import sys
import tracemalloc

import pytest
from testkit.cli import ROOT

from reach.params import GameParams
from reach.params_toml import MAX_BYTES, MAX_DEPTH, params_from_toml, toml_shape

KEYS = tuple(GameParams.paper().as_dict())
QUADRATIC = b"a." * 30_000 + b"b = 1\n"  # 60 KB: passed 3 GiB in the CLI (item 4)
DEEP = b"nu = " + b"[" * 600 + b"]" * 600 + b"\n"  # a RecursionError traceback (item 5)


def cli_capped(*args: str, memory: int = 1 << 30):
    """The command line with its address space capped at ``memory`` bytes."""
    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))

    return subprocess.run([sys.executable, "-m", "experiments.cli", *args],
                          capture_output=True, text=True, timeout=120, preexec_fn=cap,
                          cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})


@pytest.mark.parametrize("content, words", [
    (QUADRATIC, f"nests 30001 levels deep (arrays, tables or dotted keys); at most {MAX_DEPTH}"),
    (DEEP, "nests 601 levels deep"),
    (b"".join(b"k%d = 1\n" % i for i in range(300)), "has 300 keys; at most 256"),
    (b"nu = 0.5\n" + b"#" * (MAX_BYTES + 1), f"more than the {MAX_BYTES} read"),
], ids=["quadratic", "deep", "keys", "size"])
def test_hostile_files_are_one_line_within_a_gib(tmp_path, content, words):
    f = tmp_path / "p.toml"
    f.write_bytes(content)
    r = cli_capped("analyze", "--params", str(f))
    assert r.returncode == 2, r.stderr[-2000:]
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("dubins-defense: error: --params: "), lines
    assert words in lines[0], lines[0]


@pytest.mark.parametrize("make, words", [
    (lambda d: "/dev/zero", "/dev/zero is a device"),  # read 3 GiB in 7 s (item 6)
    (lambda d: (os.mkfifo(d / "fifo"), d / "fifo")[1], "is a FIFO"),  # blocked forever
    (lambda d: d, "is a folder"),
], ids=["dev-zero", "fifo", "folder"])
def test_only_regular_files_are_read(tmp_path, make, words):
    r = cli_capped("analyze", "--params", str(make(tmp_path)))
    assert r.returncode == 2 and words in r.stderr and len(r.stderr.splitlines()) == 1


@pytest.mark.parametrize("content", [QUADRATIC, DEEP], ids=["quadratic", "deep"])
def test_the_explorer_reads_an_upload_through_the_same_bounds(content):
    """A 40 KB upload took the explorer from 260 MB to 1.78 GB; deep nesting gave nothing at
    all. The upload's reader is the CLI's: the same line, in bounded memory."""
    pytest.importorskip("panel")
    from explorer import text

    tracemalloc.start()
    try:
        with pytest.raises(ValueError, match="levels deep"):
            text.params_from_upload(content, "up.toml", GameParams.paper())
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak < 20 * 2**20, peak


def test_the_scan_counts_what_the_parser_would_build():
    assert toml_shape('nu = 0.8 # a.b.c.d\nr_T = "x.y.z"\n') == (1, 2)
    assert toml_shape("a.b.c = 1\n") == (3, 1)
    assert toml_shape("x = [[1, 2], [3]]\n") == (3, 1)
    assert toml_shape("t = {a = {b = 1}}\n") == (3, 3)
    assert toml_shape('s = """a.b\n[c]\n"""\nk = 1\n') == (1, 2)  # inside a string
    assert params_from_toml(b"nu = 0.7\nomega_D = 1\n", "p", KEYS) == {"nu": 0.7, "omega_D": 1}
    for bad, words in ((b"nu = 'a'\n", "nu must be a number"), (b"[g]\nnu = 1\n", "table"),
                       (b"\xff\n", "not UTF-8"), (b"nu = \n", "not valid TOML"),
                       (b"speed = 2\n", r"unknown key\(s\) speed")):
        with pytest.raises(ValueError, match=words):
            params_from_toml(bad, "p", KEYS)
