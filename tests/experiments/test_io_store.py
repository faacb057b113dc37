"""experiments.io's storage (issues 30 and 31): records that round-trip results, checkpoints
that reuse only what verifies, atomic writes that fail in one line, a lock, bounded input
reads, provenance, raw-data tables and truthful progress."""

from __future__ import annotations

import errno
import io
import json
import math
import os
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from experiments.io import checkpoint, files, progress, provenance, records, tables
from experiments.io.checkpoint import MISSING, Checkpoint, CheckpointMismatch
from reach.params import GameParams


@dataclass(frozen=True)
class Outside:  # a dataclass outside the toolkit's packages: not rebuilt from a file
    x: float


# ------------------------------------------------------------------------------ records


def test_results_round_trip_exactly():
    from reach.sets.contour import Loop

    value = {"params": GameParams.paper(), "loops": (Loop(np.arange(6.0).reshape(3, 2),
                                                          np.zeros(3)),),
             "nan": math.nan, "inf": -math.inf, 3: "an int key", "t": (1, (2.5, None)),
             "flag": np.bool_(True), "n": np.int64(7), "list": [1, "a"]}
    data, arrays = records.encode(value)
    json.dumps(data, allow_nan=False)  # plain JSON, no NaN literal
    back = records.decode(json.loads(json.dumps(data)), arrays)
    assert back["params"] == GameParams.paper()
    assert np.array_equal(back["loops"][0].vertices, value["loops"][0].vertices)
    assert math.isnan(back["nan"]) and back["inf"] == -math.inf and back[3] == "an int key"
    assert back["t"] == (1, (2.5, None)) and isinstance(back["t"], tuple)
    assert back["flag"] is np.True_ and type(back["n"]) is np.int64 and back["list"] == [1, "a"]


@settings(max_examples=60, deadline=None)
@given(st.recursive(st.none() | st.booleans() | st.integers() | st.floats() | st.text(),
                    lambda kids: st.lists(kids, max_size=4) | st.tuples(kids, kids)
                    | st.dictionaries(st.text(max_size=5), kids, max_size=4), max_leaves=20))
def test_plain_values_round_trip(value):
    data, arrays = records.encode(value)
    back = records.decode(json.loads(json.dumps(data, allow_nan=False)), arrays)
    assert _same(back, value)


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float):
        return (math.isnan(a) and math.isnan(b)) or a == b
    if isinstance(a, list | tuple):
        return type(a) is type(b) and len(a) == len(b) and all(map(_same, a, b))
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return a == b


@pytest.mark.parametrize("value", [lambda: 0, Outside(1.0), np.array(["a"]), object()],
                         ids=["function", "foreign dataclass", "str array", "object"])
def test_what_cannot_be_stored_is_refused_when_encoded(value):
    with pytest.raises(records.NotStorable):
        records.encode(value)


@pytest.mark.parametrize("data", [
    {"$dataclass": "os:DirEntry", "fields": {}},  # a module outside the toolkit
    {"$dataclass": "reach.params:check_positive_finite", "fields": {}},  # not a dataclass
    {"$dataclass": "reach.params:GameParams", "fields": {"evil": 1}},
    {"$array": 3}, {"$float": "1e9"}, float("nan"),
], ids=["foreign module", "not a dataclass", "unknown field", "no array", "bad float", "nan"])
def test_malformed_data_is_refused_when_decoded(data):
    with pytest.raises(records.BadRecord):
        records.decode(data, [])


# ------------------------------------------------------------------------------ checkpoint


def test_a_unit_is_reused_only_while_it_verifies(tmp_path):
    warned: list[str] = []
    store = Checkpoint(tmp_path / "cp", "cmd", {"seed": 1}, warned.append)
    assert store.load("a") is MISSING
    calls = []
    assert store.unit("a", lambda: calls.append(1) or {"x": 1.5, "arr": np.ones(3)})["x"] == 1.5
    again = Checkpoint(tmp_path / "cp", "cmd", {"seed": 1}, warned.append)
    assert again.check_inputs() == 1
    assert np.array_equal(again.unit("a", lambda: calls.append(2))["arr"], np.ones(3))
    assert calls == [1] and again.reused == 1 and warned == []
    # an edited value (the digest no longer matches): computed again, with a warning
    path = tmp_path / "cp" / "a.json"
    rec = json.loads(path.read_text())
    rec["value"]["x"] = 2.5
    path.write_text(json.dumps(rec))
    assert again.load("a") is MISSING and "does not match its digest" in warned[-1]
    # valid JSON that is not a record, and a NaN where a number was
    path.write_text("[]")
    assert again.load("a") is MISSING and "not a unit record" in warned[-1]
    path.write_text(json.dumps({**rec, "value": {"x": float("nan")}}))
    assert again.load("a") is MISSING
    # the caller's own check
    store.save("b", {"x": 3.0})
    assert again.load("b", lambda v: "x too large" if v["x"] > 2 else None) is MISSING
    assert "x too large" in warned[-1]


def test_a_folder_of_other_inputs_is_refused_and_another_version_dropped(tmp_path, monkeypatch):
    Checkpoint(tmp_path, "validate", {"seed": 0, "n": 5}).save("case-0", 1.0)
    with pytest.raises(CheckpointMismatch, match=r"seed 0 there, 1 now"):
        Checkpoint(tmp_path, "validate", {"seed": 1, "n": 5}).check_inputs()
    warned: list[str] = []
    monkeypatch.setattr(checkpoint, "toolkit_version", lambda: "9.9")
    newer = Checkpoint(tmp_path, "validate", {"seed": 0, "n": 5}, warned.append)
    assert newer.check_inputs() == 0 and "version 0.1.0" in warned[0]
    assert newer.load("case-0") is MISSING  # its units are of the other version


def test_keys_are_file_names_only(tmp_path):
    store = Checkpoint(tmp_path, "c", {})
    for key in ("../x", "a/b", "", ".hidden", "x" * 200):
        with pytest.raises(ValueError, match="checkpoint key"):
            store.save(key, 1)


def test_partial_folder_is_named_after_the_inputs(tmp_path, monkeypatch):
    monkeypatch.setenv(checkpoint.STATE_ENV, str(tmp_path))
    a = checkpoint.partial_folder("analyze", {"p": 1})
    assert a.parent == tmp_path / "partial" and a.name.startswith("analyze-")
    assert a != checkpoint.partial_folder("analyze", {"p": 2})


# ------------------------------------------------------------------------------ files


def test_a_full_disk_is_one_line_and_leaves_nothing(tmp_path, monkeypatch):
    """Issue 31, item 14: ENOSPC while writing gave a traceback; now a WriteError naming the
    path and the errno, and the temporary file is gone."""
    def full(tmp):
        Path(tmp).write_text("half")
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(files.WriteError) as exc:
        files.atomic_write(tmp_path / "out.csv", full)
    line = str(exc.value)
    assert line == f"cannot write {tmp_path / 'out.csv'}: [ENOSPC] No space left on device"
    assert exc.value.errno == errno.ENOSPC and list(tmp_path.iterdir()) == []


def test_the_folder_lock_refuses_a_second_holder(tmp_path):
    with files.FolderLock(tmp_path / "out"):
        with pytest.raises(files.FolderBusy, match=rf"process {os.getpid()}"):
            files.FolderLock(tmp_path / "out").acquire()
    files.FolderLock(tmp_path / "out").acquire().release()  # free again once released


def test_input_files_are_read_within_bounds(tmp_path):
    """Issue 31, item 6: --params /dev/zero read 3 GiB, a FIFO blocked forever."""
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    big = tmp_path / "big.toml"
    big.write_bytes(b"#" * 2048)
    for path, words in ((fifo, "is a FIFO"), ("/dev/zero", "is a device"),
                        (tmp_path, "is a folder"), (big, "has 2048 bytes"),
                        (tmp_path / "none", "No such file"), ("  ", "file name is empty")):
        with pytest.raises(ValueError, match=words):
            files.read_regular_file(path, 1024, "--params")
    big.write_bytes(b"nu = 0.5\n")
    assert files.read_regular_file(big, 1024, "--params") == b"nu = 0.5\n"


# ------------------------------------------------------------------------------ provenance


def test_provenance_says_where_a_result_came_from():
    rec = provenance.provenance(["analyze", "--nu", "0.7"], {"nu": 0.7},
                                {"path": "p.toml", "sha256": "ab"}, 3)
    assert rec["version"] == provenance.toolkit_version() and rec["seed"] == 3
    assert rec["command_line"] == "dubins-defense analyze --nu 0.7"
    assert rec["params"] == {"nu": 0.7} and rec["params_file"]["sha256"] == "ab"
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", rec["time_utc"])


# ------------------------------------------------------------------------------ tables


def test_tables_keep_their_columns_in_order_and_full_precision(tmp_path):
    cols = {"b": [0.1 + 0.2, 1e-300], "a": ["x", "y"]}
    path = tables.write_columns(tmp_path / "t.csv", cols)
    lines = path.read_text().splitlines()
    assert lines == ["b,a", f"{0.1 + 0.2!r},x", "1e-300,y"]
    with pytest.raises(ValueError, match="suffix"):
        tables.table_format("t.txt")


# ------------------------------------------------------------------------------ progress


def test_a_stage_spinner_shows_the_elapsed_time_and_no_eta():
    out = io.StringIO()
    spin = progress.StageSpinner("guaranteed", 4, stream=out)
    spin.start("lattice of G")
    line = spin.line()
    assert re.fullmatch(r"guaranteed: stage 1 of 4, lattice of G . \d+ s", line), line
    spin.close()
    assert "ETA" not in out.getvalue() and "<" not in out.getvalue()
    assert out.getvalue().endswith("\r")  # the line is erased
