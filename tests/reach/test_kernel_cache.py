"""The serial and parallel compilations of each batch kernel keep separate cache entries.

numba's on-disk cache keys an entry by qualified name, source line and signature, not by
the ``parallel`` flag; before the variants had names of their own, whichever variant was
cached first was loaded for both, and the "parallel" kernels of a run were silently serial
(or the serial ones parallel) depending on the order of an earlier process's calls.
"""

import pytest

from reach.certify import breach
from reach.certify import lattice as _lattice
from reach.dubins import kernels as _kernels

DISPATCHERS = {
    "pose_batch": _kernels.pose_batch,
    "pose_length_batch": _kernels.pose_length_batch,
    "point_batch": _kernels.point_batch,
    "gate_field": _lattice.gate_field,
    "anchor_field": _lattice.anchor_field,
    "score_poses": breach._score_poses,
    "score_points": breach._score_points,
    "score_gates": breach._score_gates,
}


@pytest.mark.parametrize("name", sorted(DISPATCHERS))
def test_serial_and_parallel_variants_have_distinct_cache_indexes(name):
    d = DISPATCHERS[name]
    assert d.parallel.targetoptions.get("parallel") is True
    assert not d.serial.targetoptions.get("parallel", False)
    serial_index = d.serial._cache._cache_file._index_name
    parallel_index = d.parallel._cache._cache_file._index_name
    assert serial_index != parallel_index
