"""The kernels' disk cache (kernels/jit.py): configurations compiled in one process are loaded in
another, and two configurations of one factory (a 2-D and a 3-D rate kernel), compiled in two
processes, load side by side in a third and give what they gave alone. Before the kernels' names
carried their fingerprint the third process crashed (numba names a compiled function's symbols by
qualified name, types and a per-process counter: the two kernels' symbols collided)."""
from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

SCRIPT = """
import json, sys
import numpy as np
from tsunamicase_sph.kernels.cells import CellGrid
from tsunamicase_sph.kernels.rates import make_rates
out = {}
for dim in map(int, sys.argv[1:]):
    rng = np.random.default_rng(dim)
    n = 60
    pos = rng.random((n, dim)) * 0.3
    grid = CellGrid(np.full(dim, -0.1), np.full(dim, 0.5), 0.05)
    cells = grid.build(pos)
    pos = pos[cells.perm]
    rates = make_rates(dim, "wendland", 0.05, c0=10.0, alpha=0.01, diffusion="fourtakas", dp=0.03)
    rho = 1000.0 + rng.random(n)
    acc, drho, mu = np.zeros((n, dim)), np.zeros(n), np.zeros(n)
    rates(pos, np.zeros_like(pos), rho, (rho - 1000.0) * 100.0, np.full(n, 1000.0 * 0.03 ** dim),
          np.zeros(n, np.int8), cells.slot, cells.segs, acc, drho, mu, np.empty((0, dim)))
    out[dim] = (acc.tolist(), drho.tolist(), sum(rates.stats.cache_hits.values()))
print(json.dumps(out))
"""


def _run(cache_dir, *dims):
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache_dir), "TSUNAMICASE_NUMBA_CACHE": "1", "NUMBA_NUM_THREADS": "1"}
    res = subprocess.run([sys.executable, "-c", SCRIPT, *map(str, dims)], capture_output=True, text=True, env=env,
                         timeout=600)
    assert res.returncode == 0, f"exit {res.returncode}: {res.stderr[-2000:]}"
    return {int(k): v for k, v in json.loads(res.stdout.strip().splitlines()[-1]).items()}


@pytest.mark.heavy(15)
def test_two_configurations_cached_apart_load_together(tmp_path):
    alone = {**_run(tmp_path, 2), **_run(tmp_path, 3)}
    assert alone[2][2] == 0 and alone[3][2] == 0          # compiled (and written to the cache)
    both = _run(tmp_path, 3, 2)
    for dim in (2, 3):
        assert both[dim][2] == 1                          # loaded from the cache
        assert both[dim][:2] == alone[dim][:2]            # and the same numbers, bit for bit


PARALLEL_SCRIPT = """
import json
import numba
from tsunamicase_sph.kernels.eos import make_tait
from tsunamicase_sph.kernels.cells import make_cells
out = {}
for threads in (2, 1, 2):
    numba.set_num_threads(threads)
    press = make_tait(1000.0, 12.5)[2]
    segs = make_cells(2)[1]
    out[threads] = out.get(threads, []) + [[press.targetoptions.get("parallel", False),
                                             segs.targetoptions.get("parallel", False), id(press)]]
print(json.dumps(out))
"""


def test_kernels_compile_parallel_only_where_more_than_one_thread_runs(tmp_path):
    # a factory built under one thread makes serial kernels (half the compilation, the same speed), one
    # built under two makes parallel ones, and the memo gives each thread count its own
    env = {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path), "NUMBA_NUM_THREADS": "2"}
    res = subprocess.run([sys.executable, "-c", PARALLEL_SCRIPT], capture_output=True, text=True, env=env, timeout=300)
    assert res.returncode == 0, res.stderr[-2000:]
    out = json.loads(res.stdout.strip().splitlines()[-1])
    (p2, s2, id2), (p2b, s2b, id2b) = out["2"]
    (p1, s1, id1), = out["1"]
    assert (p2, s2, p2b, s2b) == (True, True, True, True) and (p1, s1) == (False, False)
    assert id2 == id2b != id1
