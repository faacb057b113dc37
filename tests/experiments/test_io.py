"""Tests for experiments.io: atomic writes, the job runner, workers, progress bars."""

from __future__ import annotations

import math
import os

import pytest
from testkit.waiting import wait_until

from experiments.io import atomic_write, default_workers, progress_bar, run_jobs, save_figure


def test_atomic_write_writes_the_file_and_nothing_else(tmp_path):
    out = atomic_write(tmp_path / "sub" / "a.txt", lambda tmp: tmp.write_text("hello"))
    assert out.read_text() == "hello"
    assert sorted(p.name for p in out.parent.iterdir()) == ["a.txt"]


def test_atomic_write_leaves_nothing_on_error_and_keeps_the_old_file(tmp_path):
    target = tmp_path / "a.txt"
    target.write_text("old")

    def fail(tmp):
        tmp.write_text("partial")
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError, match="boom"):
        atomic_write(target, fail)
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_save_figure_keeps_the_suffix_for_the_format(tmp_path):
    seen = []

    class Fig:  # the one method of a matplotlib figure that save_figure calls
        def savefig(self, path, **kw):
            seen.append((path.suffix, kw))
            path.write_bytes(b"x")

    out = save_figure(Fig(), tmp_path / "f.pdf", dpi=72)
    assert out.read_bytes() == b"x"
    assert seen == [(".pdf", {"dpi": 72})]


@pytest.mark.parametrize("workers", [1, 2])
def test_run_jobs_gives_every_result_with_its_index(workers):
    jobs = [1.0, 4.0, 9.0, 16.0]
    got = dict(run_jobs(math.sqrt, jobs, workers))
    assert got == {i: math.sqrt(j) for i, j in enumerate(jobs)}


def test_run_jobs_inline_keeps_the_order_and_raises():
    assert [i for i, _ in run_jobs(abs, [-1, 2, -3], 1)] == [0, 1, 2]
    with pytest.raises(TypeError):
        list(run_jobs(abs, ["x"], 1))
    with pytest.raises(ValueError, match="workers"):
        list(run_jobs(abs, [1], 0))


def test_default_workers():
    assert default_workers(None) == (os.cpu_count() or 1)
    assert default_workers(3) == 3
    with pytest.raises(ValueError, match="workers"):
        default_workers(0)


def test_disabled_progress_bar_prints_nothing(capsys):
    bar = progress_bar(3, "x", "step", enabled=False)
    for _ in range(3):
        bar.update(1)
    bar.close()
    assert capsys.readouterr() == ("", "")


def test_run_jobs_closed_early_ends_its_workers():
    """Stopping the iteration (as Ctrl-C does) cancels the rest and ends the pool's workers
    at once instead of waiting for the running jobs (sleeps of 30 s here)."""
    import multiprocessing
    import time

    gen = run_jobs(time.sleep, [0.0, 300.0, 300.0, 300.0], 2)
    next(gen)
    gen.close()
    # ended, not waited for: the sleeps of 300 s are longer than the hang guard's wait here
    wait_until(lambda: not multiprocessing.active_children(), "the workers' end", timeout=120)
