"""The serial and parallel compilations of a ``jit.by_size`` kernel keep separate cache entries.

numba's on-disk cache keys an entry by qualified name, source line and signature, not by
the ``parallel`` flag; before the variants had names of their own, whichever variant was
cached first was loaded for both, and the "parallel" kernels of a run were silently serial
(or the serial ones parallel) depending on the order of an earlier process's calls.

Checked through numba's public behaviour (the dispatchers' ``stats``), in fresh processes
that share one cache directory: a kernel module of its own, so that the test compiles in
about a second.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

MODULE = '''
import numba as nb
from reach.dubins.jit import by_size

def _double(x, out):
    for i in nb.prange(x.shape[0]):
        out[i] = 2.0 * x[i]

double = by_size(_double, 0, parallel_min=100)
'''

RUN = '''
import json, sys
import numpy as np
import cachetest
n = int(sys.argv[1])
out = np.empty(n)
cachetest.double(np.arange(n, dtype=float), out)
assert out[-1] == 2.0 * (n - 1)
stats = {v: getattr(cachetest.double, v).stats for v in ("serial", "parallel")}
print(json.dumps({v: [sum(s.cache_hits.values()), sum(s.cache_misses.values())]
                  for v, s in stats.items()}))
'''


def _run(tmp_path: Path, n: int) -> dict:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path / "cache"),
           "PYTHONPATH": os.pathsep.join([str(tmp_path), str(Path(__file__).parents[2])])}
    out = subprocess.run([sys.executable, "-c", RUN, str(n)], env=env, capture_output=True,
                         text=True, timeout=300, check=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def test_serial_and_parallel_variants_do_not_share_a_cache_entry(tmp_path):
    (tmp_path / "cachetest.py").write_text(MODULE)
    serial_first = _run(tmp_path, 10)  # compiles and caches the serial variant only
    assert serial_first == {"serial": [0, 1], "parallel": [0, 0]}
    parallel = _run(tmp_path, 1000)  # the serial entry must not be loaded for it
    assert parallel == {"serial": [0, 0], "parallel": [0, 1]}
    again = _run(tmp_path, 1000)  # and its own entry is
    assert again == {"serial": [0, 0], "parallel": [1, 0]}
