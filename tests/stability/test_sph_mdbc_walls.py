"""mDBC's walls in 3-D hold the water where three walls meet (``solver.sph.mdbc_own_pressure``).

cube_bore_3d at dp 0.2 m (h0/dp = 5) with mDBC: the water in the corner of the paddle, the floor and a
side wall is drawn into the corner from the start (as we read it, because the boundary particles there
take their pressure from ghost nodes that see little of that water). Without the floor on the boundary pressure the two
corner particles (one each side) leave the tank through the paddle and the floor at 0.56 s, measured;
with it, none leaves (docs/sph.md, mdbc).
"""

from __future__ import annotations

import pytest

from tests.helpers.sph_runs import run_cached

SETS = ("resolution.dp=0.2", "time.end=0.8", "solver.sph.boundary=mdbc", "solver.sph.mdbc_own_pressure=true",
        "requests.design_codes=null", "requests.pressure=[]", "requests.force=[]")


@pytest.mark.long(120)
def test_paddle_corner_water_stays_in_the_tank(tmp_path):
    code, ds = run_cached("cube_bore_3d.yaml", SETS, str(tmp_path))
    assert code == 0 and ds.attrs["mdbc_own_pressure"] == 1
    assert int(ds.n_outside.max()) == 0
    assert int(ds.n_through_walls.max()) == 0
    assert float(ds.mass.max() - ds.mass.min()) == 0.0
    assert float(ds.density_deviation_max.max()) < 0.03  # measured 1.05 % (0.88 % at rest, t = 0)
