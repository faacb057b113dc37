"""Output paths are checked before any work (issue 18, item 2): every ``--out`` and
``--plot`` (the studies' ``--out`` too) that cannot be written gives one line naming the
option, exit status 2, before any heavy import, and creates nothing.

Each case runs the real command as a subprocess; the old code ran the whole computation first
(or made folders, or failed with a traceback on a temporary name). "Before any work" is what
the process did (no heavy module imported), not how long it took (issue 30).
"""

from __future__ import annotations

import pytest
from testkit.cli import run_cli


def cli(*args, cwd):
    return run_cli(*args, cwd=cwd), None


CASES = [
    (["validate", "--out", "afile"], "--out"),
    (["validate", "--out", "/proc/nope"], "--out"),
    (["figures", "--out", "afile"], "--out"),
    (["figures", "--out", "afile/sub"], "--out"),
    (["sweep", "nu=0.5", "--out", "afile"], "--out"),
    (["simulate", "--plot", "/proc/x.png"], "--plot"),
    (["montecarlo", "--plot", "/proc/x.png"], "--plot"),
    (["simulate", "--plot", "afile"], "--plot"),
    (["simulate", "--plot", "x.txt"], "--plot"),
    (["simulate", "--plot", "missing_dir/x.png"], "--plot"),
    (["simulate", "--plot", "adir"], "--plot"),
    (["guaranteed", "--plot", "g.xyz"], "--plot"),
    (["guaranteed", "--plot", "/proc/g.png"], "--plot"),
    (["guaranteed-study", "--out", "/proc/s"], "--out"),
    (["guaranteed-study", "--out", "afile"], "--out"),
    # issue 31, item 12: empty or blank output paths were accepted (the working folder)
    (["validate", "--out", ""], "--out"),
    (["sweep", "nu=0.5", "--out", "  "], "--out"),
    (["simulate", "--plot", ""], "--plot"),
    (["capture-study", "--out", ""], "--out"),
    (["capture-study", "--out", "afile"], "--out"),
    (["simulate", "--table", "t.txt"], "--table"),
    (["montecarlo", "--table", "adir"], "--table"),
]


@pytest.mark.parametrize("argv, option", CASES, ids=lambda c: " ".join(c) if isinstance(c, list)
                         else c)
def test_bad_output_path_refused_at_once(tmp_path, argv, option):
    (tmp_path / "afile").write_text("")
    (tmp_path / "adir").mkdir()
    before = sorted(tmp_path.iterdir())
    r, _ = cli(*argv, cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith(f"dubins-defense: error: {option}"), lines[0]
    assert r.stdout == ""
    assert [m for m in r.heavy() if m != "matplotlib"] == [], r.heavy()  # --plot: formats
    assert sorted(tmp_path.iterdir()) == before  # nothing created, no folder made


def test_plot_extension_message_lists_matplotlib_formats(tmp_path):
    from matplotlib.backend_bases import FigureCanvasBase

    r, _ = cli("simulate", "--plot", "x.txt", cwd=tmp_path)
    for ext in FigureCanvasBase.get_supported_filetypes():
        assert f".{ext}" in r.stderr


def test_missing_out_folder_is_created_only_when_writing(tmp_path):
    """A missing --out folder passes the check (the help says it is created) and is made by
    the run that writes into it."""
    r, _ = cli("sweep", "nu=0.5", "--no-checks", "--reading", "head-on", "--workers", "1",
               "--out", "new/sweep", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "new" / "sweep" / "manifest.json").is_file()
