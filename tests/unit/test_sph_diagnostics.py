"""The SPH run's wall diagnostics (tsunamicase_sph.measure): outside the tank and through a wall.

The tank [0, 1] x [0, 0.5] (2-D) has walls on every side and an open roof. A fluid particle is
outside when it is beyond a wall's surface or above the roof; it is through a wall when it is past
the centres of the wall's first boundary layer (half a dp behind the surface) below the walls' top.
A splash that flies over a wall's top is outside, not through.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from tsunamicase_sph.kernels import CellGrid
from tsunamicase_sph.measure import Measurements


def test_outside_and_through_walls():
    dp = 0.02
    lo, hi = np.array([0.0, 0.0]), np.array([1.0, 0.5])
    pos = np.array([
        [0.5, 0.2],           # inside
        [-0.005, 0.2],        # beyond the wall's surface, inside its first layer: outside only
        [-0.02, 0.2],         # past the first layer's centres: outside and through
        [1.02, 0.3],          # the same at the far wall
        [0.5, -0.02],         # through the floor
        [-0.05, 0.6],         # over the left wall's top: outside only
        [0.5, 0.7],           # above the roof: outside only
    ])
    n = len(pos)
    scene = SimpleNamespace(dim=2, dp=dp, rho0=1000.0, g=9.81, front_axis=None, water_blocks=[], surfaces={},
                            vprobe_names=[], probes=SimpleNamespace(names=[]))
    grid = CellGrid(lo - 0.2, hi + 0.4, 2 * dp)
    m = Measurements(scene, frozenset(), grid, dp, "wendland", probe_offset=0.0)
    state = SimpleNamespace(pos=pos, vel=np.zeros((n, 2)), rho=np.full(n, 1000.0), mass=np.ones(n),
                            kind=np.zeros(n, np.int8))
    out = m(state, np.zeros(n), SimpleNamespace(cell_start=None, cell_end=None), lo, hi)
    assert int(out["n_outside"]) == 6
    assert int(out["n_through_walls"]) == 3
    assert float(out["mass"]) == 1.0
