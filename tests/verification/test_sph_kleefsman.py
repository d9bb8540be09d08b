"""SPHERIC Test 2 (Kleefsman et al. 2005, dam break with a box) at its CI setting.

cases/kleefsman_3d.yaml at dp = 0.05 m (the box is 3 particles wide, the column 11 deep; 5,280
fluid and 22,856 boundary particles) to 0.6 s: the column's release, the front over the tank
floor past the gauges H1 (x = 1.488 m) and H2 (0.992 m), and the first impact on the box face,
against the measured 1 kHz series of ../shared/data/kleefsman_2005_spheric_test2.

What this resolution can judge is when the water gets where: the arrival times at the gauges
(first depth above 0.02 m) and on the box face (first pressure above 1 kPa at P2-P4), and that
the face fills from the bottom up. Measured at dp = 0.05 m: the SPH front is late by 0.062 s at
H1 and 0.072 s at H2, and by 0.064 / 0.056 / 0.072 s at P2 / P3 / P4 (at dp = 0.04 m by 0.052,
0.052 and 0.039, 0.026, 0.042 s: the delay shrinks with dp; docs/validation/). Tolerance: no
earlier than 0.02 s before the measurement and no later than 0.09 s after it. P1 (z = 0.021 m,
under half a dp above the floor) is not resolved at this dp: it reads dry until 0.675 s. The
peak pressures are not judged here (the documented finer run is).
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached
from tests.helpers.targets import tolerance
from tsunamicase.compare import first_sample_above

_EARLY, LATE_MAX = tolerance("kleefsman_arrival")  # s: simulated - measured arrival, -0.02 to +0.09
EARLY_MAX = -_EARLY  # s

# the module-scoped run is computed once: its tests go to one xdist worker (pyproject: --dist loadgroup)
pytestmark = [pytest.mark.xdist_group("sph_kleefsman"), pytest.mark.long(260)]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    code, ds = run_cached("kleefsman_3d.yaml", ("resolution.dp=0.05", "time.end=0.6"),
                          str(tmp_path_factory.mktemp("kleefsman")))
    assert code == 0
    return ds


@pytest.fixture
def measured(data_dir):
    f = data_dir / "kleefsman_2005_spheric_test2/kleefsman_test2_experiment.csv"
    names = f.read_text().splitlines()[0].split(",")
    d = np.loadtxt(f, delimiter=",", skiprows=1)
    return {n.split("_")[0]: d[:, i] for i, n in enumerate(names)}


def test_kleefsman_is_stable(run):
    # measured: nothing left the tank or passed a wall; density deviation 1.7 % before the impact,
    # 10.1 % at it
    assert int(run.n_outside.max()) == 0
    assert int(run.n_through_walls.max()) == 0
    assert float(run.mass[-1]) == float(run.mass[0])
    dev = run.density_deviation_max.values
    assert dev[run.time.values < 0.35].max() < 0.02
    assert dev.max() < 0.15
    assert np.all(np.isfinite(run.pressure.values)) and np.all(np.isfinite(run.elevation.values))


@pytest.mark.parametrize("name", ["H1", "H2", "P2", "P3", "P4"])
def test_kleefsman_arrival(run, measured, name):
    t = run.time.values
    if name.startswith("H"):
        sim, level = run.elevation.sel(gauge=name).values, 0.02
    else:
        sim, level = run.pressure.sel(probe=name).values, 1e3
    t_sim = first_sample_above(t, sim, level)
    t_exp = first_sample_above(measured["time"], measured[name], level)
    assert -EARLY_MAX <= t_sim - t_exp <= LATE_MAX, (name, t_sim, t_exp)


def test_kleefsman_face_fills_from_the_bottom(run):
    t = run.time.values
    arrivals = [first_sample_above(t, run.pressure.sel(probe=p).values, 1e3) for p in ("P2", "P3", "P4")]
    assert arrivals == sorted(arrivals), arrivals
