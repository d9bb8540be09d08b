"""Still water stays still: 60 s over a sloping beach, the level's drift under 0.02 dp.

A flume 8 m long: 2 m of flat bed, then a 1:10 beach to the far wall; still water 0.2 m deep, dp =
depth/10, the default formulation (DBC, symplectic, coef_sound 10, alpha 0.01, delta 0.1) with the
density diffusion ``fourtakas_pair`` (kernels/diffusion.py), no wave. Three gauges on the flat part.
With Fourtakas' own term, still the default, this water rises steadily at constant mass, 0.14 mm/s
(8.5 mm, 0.43 dp in 60 s: the breakage this test fails on). Measured with ``fourtakas_pair`` (this
machine, one thread, 469 s): the lattice settles by -1.1 mm in the first 5 s (the same without any
diffusion), then the level's trend over 10-60 s is +0.30 mm (0.015 dp), the level at 60 s 0.0045 dp
from t = 0, and |level| never over 1.45 mm (0.073 dp). Bounds: the trend under the issue's 0.02 dp;
|level| under 0.1 dp; the mass exact.
"""
from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached

DEPTH, DP = 0.2, 0.02
FLUME = (f"resolution.dp={DP}", "time.end=60.0", "time.output_interval=0.5", "wave=null",
         "domain.tank.min=[-4.0, 0.0]", "domain.tank.max=[4.0, 0.6]",
         "bathymetry.profile=[[-4.0, 0.0], [-2.0, 0.0], [4.0, 0.4]]", f"water=[{{still: {{level: {DEPTH}}}}}]",
         "requests.elevation=[{name: G1, x: -3.2}, {name: G2, x: -2.6}, {name: G3, x: -2.2}]",
         "solver.sph.density_diffusion={kind: fourtakas_pair, delta: 0.1}")


@pytest.mark.long(470)
def test_still_water_over_a_beach_keeps_its_level_for_60_s(tmp_path):
    code, ds = run_cached("runup_synolakis_2d.yaml", FLUME, str(tmp_path))
    assert code == 0
    t = ds.time.values
    level = ds.elevation.values.mean(axis=1)
    settled = t >= 10.0
    trend = np.polyfit(t[settled], level[settled], 1)[0] * (t[-1] - 10.0)
    assert abs(trend) < 0.02 * DP, f"level trend {trend * 1e3:.3f} mm over 10-60 s ({trend / DP:.4f} dp)"
    assert np.abs(level).max() < 0.1 * DP, np.abs(level).max()
    assert float(ds.mass[-1]) == float(ds.mass[0])
    assert int(ds.n_through_walls.max()) == 0
