"""Sweeps that cannot silently mix or lie (issues 30 and 31): the exit status tells the
truth, the axes are named exactly, a point file is reused only when it verifies, a second
sweep into a folder in use is refused, and the table's columns keep one order.

The command runs in-process through :func:`experiments.cli.main` (its stderr captured); a
grid of two points without the checks takes a few seconds.
"""

from __future__ import annotations

import csv
import json
import math

import pytest

from experiments.cli import main
from experiments.io.files import FolderLock
from experiments.studies.sweep_grid import PARAM_NAMES

BASE = ["--no-checks", "--workers", "1", "--quiet", "--reading", "head-on"]


def sweep(capsys, *argv):
    rc = main(["sweep", *argv, *BASE])
    out, err = capsys.readouterr()
    return rc, out, [x for x in err.splitlines() if "compiling kernels" not in x]


def header(out) -> list[str]:
    with open(out / "results.csv", newline="") as fh:
        return next(csv.reader(fh))


def table(out) -> list[dict]:
    with open(out / "results.csv", newline="") as fh:
        return list(csv.DictReader(fh))


def test_a_failing_point_exits_1_and_is_named(tmp_path, capsys):
    """Issue 30: a sweep exited 0 when points failed or were invalid."""
    rc, _, err = sweep(capsys, "nu=0.5,1.2", "--out", str(tmp_path / "s"))
    assert rc == 1
    assert err == ["dubins-defense sweep: point nu=1.2: invalid: nu must be < 1 (the defender "
                   "is faster), got 1.2"], err
    assert [r["status"] for r in table(tmp_path / "s")] == ["ok", "invalid"]


@pytest.mark.parametrize("argv, words", [
    (["nu=1.2:1.5:2"], "every one of the 2 grid point(s) is invalid"),
    (["nu=0.5:0.9:1"], "one value but two ends"),
    # issue 31, item 9: a mistyped axis was dropped, every point kept omega_D = 0.5
    (["nu=0.6,0.7", "omega_d=0.8"], "'omega_d': not a parameter (did you mean omega_D?)"),
    (["nu=0.6", "nu=0.7"], "axis nu given twice"),
], ids=["all invalid", "a:b:1", "omega_d", "twice"])
def test_a_grid_that_cannot_be_swept_is_refused_in_one_line(tmp_path, capsys, argv, words):
    rc, out, err = sweep(capsys, *argv, "--out", str(tmp_path / "s"))
    assert rc == 2 and out == ""
    assert len(err) == 1 and err[0].startswith("dubins-defense: error: ") and words in err[0]
    assert not (tmp_path / "s").exists()


@pytest.fixture
def swept(tmp_path, capsys):
    out = tmp_path / "s"
    rc, _, err = sweep(capsys, "nu=0.6,0.7,0.75", "--out", str(out))
    assert rc == 0, err
    return out, table(out), header(out)


def test_a_point_file_is_reused_only_when_it_verifies(swept, capsys):
    """Issue 31, item 10: an edited value or a NaN was reused with exit 0, and a point file
    holding [] crashed the resume with an AttributeError."""
    out, before, _ = swept
    files = sorted((out / "points").glob("[!.]*.json"))
    assert len(files) == 3
    edited = json.loads(files[0].read_text())
    edited["value"]["head-on.p2"] = 0.123  # a plausible number, edited by hand
    files[0].write_text(json.dumps(edited))
    nan = json.loads(files[1].read_text())
    files[1].write_text(json.dumps(nan).replace(str(nan["value"]["head-on.p2"]), "NaN"))
    files[2].write_text("[]")
    rc, stdout, err = sweep(capsys, "nu=0.6,0.7,0.75", "--out", str(out))
    assert rc == 0, err
    assert len(err) == 3 and all("not reused" in x and "computed again" in x for x in err), err
    assert "computed   3" in stdout and "reused     0" in stdout
    assert table(out) == before  # the edits are gone: the points were computed again


def test_a_second_sweep_into_a_folder_in_use_is_refused(swept, capsys):
    """Issue 31, item 11: two sweeps of different grids into one --out both exited 0 and
    overwrote each other's table and manifest."""
    out, before, _ = swept
    with FolderLock(out):  # another sweep at work in the folder
        rc, _, err = sweep(capsys, "nu=0.6,0.7,0.75", "--out", str(out), "--overwrite")
    assert rc == 2
    assert len(err) == 1 and "another run (process" in err[0] and f"--out {out}" in err[0]
    assert table(out) == before


def test_the_columns_keep_their_order_on_resume(swept, capsys):
    """Issue 31, item 13: a resumed sweep wrote results.csv in another column order."""
    out, _, fresh = swept
    (out / "results.csv").unlink()
    rc, stdout, _ = sweep(capsys, "nu=0.6,0.7,0.75", "--out", str(out))
    assert rc == 0 and "reused     3" in stdout
    assert header(out) == fresh
    assert fresh[:len(PARAM_NAMES) + 2] == [*PARAM_NAMES, "status", "reason"]
    assert fresh[len(PARAM_NAMES) + 2] == "head-on.r_D_star"


def test_the_manifest_carries_the_provenance(swept):
    out, _, _ = swept
    prov = json.loads((out / "manifest.json").read_text())["provenance"]
    assert prov["argv"][:2] == ["sweep", "nu=0.6,0.7,0.75"] and prov["version"]
    assert prov["params"]["nu"] == 0.8 and all(math.isfinite(v) for v in prov["params"].values())
    assert prov["time_utc"].endswith("Z")
