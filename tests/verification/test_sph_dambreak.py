"""SPH against analytic solutions and measurements: hydrostatic tank, dam-break front, wall impact.

References (../shared/data, see each PROVENANCE.txt):
* Koshizuka & Oka (1996) MPS solution of the same n^2 = 2 column collapse (an inviscid
  numerical reference: SPH must converge to it);
* Martin & Moyce (1952) experiment, a = 2.25 in, n^2 = 2;
* Buchner (2002) wall pressure P1 (Zhou et al. 1999 geometry).
Tolerances come from the measurements written next to each (docs/validation/ has the tables).
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached
from tests.helpers.targets import tolerance

G = 9.81


def front_errors(ds, ref, a=0.2, t_max=3.0, t_min=0.5):
    T = ds.time.values * np.sqrt(2 * G / a)
    Z = ds.front_position.values / a
    r = ref[(ref[:, 0] <= t_max) & (ref[:, 0] > t_min)]
    return (np.interp(r[:, 0], T, Z) - r[:, 1]) / r[:, 1]


@pytest.fixture(scope="module")
def fronts(tmp_path_factory):
    out = {}
    for dp in ("0.02", "0.01"):
        code, ds = run_cached("dambreak_2d.yaml", (f"resolution.dp={dp}",), str(tmp_path_factory.mktemp(f"db{dp}")))
        assert code == 0
        out[dp] = ds
    return out


@pytest.mark.xdist_group("sph_dambreak_fronts")
def test_front_converges_to_inviscid_reference(fronts, data_dir):
    ref = np.loadtxt(data_dir / "koshizuka_oka_1996_surge_front/pysph_koshizuka_oka_MPS_numerical.csv",
                     delimiter=",", skiprows=1)
    e_coarse = np.abs(front_errors(fronts["0.02"], ref)).max()
    e_ci = np.abs(front_errors(fronts["0.01"], ref)).max()
    # measured: a/dp = 10: 10.7 %, a/dp = 20 (CI): 4.7 %, a/dp = 40: 1.7 % (docs/validation/)
    assert e_ci <= tolerance("dambreak_front_inviscid")
    assert e_ci < 0.6 * e_coarse


@pytest.mark.xdist_group("sph_dambreak_fronts")
def test_front_against_martin_moyce_experiment(fronts, data_dir):
    ref = np.loadtxt(data_dir / "martin_moyce_1952_surge_front/pysph_martin_moyce_n2_a2.25in.csv",
                     delimiter=",", skiprows=1)
    e = front_errors(fronts["0.01"], ref)
    # The experiment lags every inviscid solution (gate release, bed friction): SPH runs ahead of it.
    # measured at a/dp = 20: +9.9, +14.3, +11.7, +9.8 % at the four points with T <= 3
    assert np.all(e > 0)
    assert e.max() <= tolerance("dambreak_front_experiment")


@pytest.mark.xdist_group("sph_dambreak_fronts")
def test_front_run_is_physical(fronts):
    ds = fronts["0.01"]
    assert int(ds.n_outside.max()) == 0
    assert float(ds.mass.max() - ds.mass.min()) == 0.0
    assert float(ds.density_deviation_max.max()) < 0.03  # weakly compressible: measured 1.2 %


@pytest.fixture(scope="module")
def hydrostatic(tmp_path_factory):
    code, ds = run_cached("hydrostatic_2d.yaml", (), str(tmp_path_factory.mktemp("hs")))
    assert code == 0
    return ds


# Beyond CI's 45 minutes (issue 29): .ci/run's validation tier took 3,356 s on 2 cores with it
# (2026-12-22, 15911e3, where it passed in 200 s); TSUNAMICASE_BEYOND_CI=1 runs it. CI keeps the
# same checks on the same tank at H/dp 10 to 4 s (the next test) and the unit tier's columns.
@pytest.mark.beyond_ci(200)
def test_hydrostatic_pressure_and_rest(hydrostatic):
    assert float(hydrostatic.time[-1]) >= 10.0
    assert_at_rest(hydrostatic)


@pytest.mark.long(45)
def test_mdbc_first_order_keeps_the_tank_at_rest(tmp_path):
    # mDBC's first-order ghost density (kernels/ghost.py) on the same tank, coarser and shorter.
    # Measured at H/dp = 10 to 4 s: bottom probe +0.97 % (zeroth order +1.29 %), rms speed 2e-4
    # sqrt(g H), level 0.022 dp; at the case's H/dp = 20 to 10 s +1.08 % (zeroth order +1.17 %)
    code, ds = run_cached("hydrostatic_2d.yaml", ("resolution.dp=0.04", "time.end=4.0", "solver.sph.boundary=mdbc",
                                                  "solver.sph.mdbc_order=1"), str(tmp_path))
    assert code == 0 and ds.attrs["mdbc_order"] == 1
    assert_at_rest(ds)


def assert_at_rest(ds):
    late = ds.time.values >= 2.0  # after settling
    z = ds.probe_position.sel(probe="bottom").values[-1] + ds.attrs["probe_offset_dp"] * ds.attrs["dp"]
    expect = 1000.0 * G * (0.4 - z)  # the probe samples one h above the floor
    p = ds.pressure.sel(probe="bottom").values[late]
    # the 2 %. Measured at H/dp = 20 with the case's coef_sound 20: +1.0 % (the column's pressure
    # gradient is 1.2 % steeper than rho0 g: lattice quadrature of the gradient ~0.7 % and a
    # compressibility term ~ g H / c0^2; with coef_sound 10 the reading is +2.7 %, docs/validation/)
    assert abs(p.mean() / expect - 1) < tolerance("hydrostatic_bottom_pressure")
    assert int(ds.n_outside.max()) == 0
    # at rest: rms particle speed from the kinetic energy, relative to sqrt(g H)
    m = float(ds.mass[0])
    v_rms = np.sqrt(2 * ds.kinetic_energy.values[late] / m)
    assert v_rms.max() < 0.01 * np.sqrt(G * 0.4)
    assert abs(float(ds.elevation.values[late].mean())) < 0.25 * ds.attrs["dp"]


def impact_metrics(T, P, window=2.0, threshold=0.1):
    i = int(np.argmax(P > threshold))
    ta = T[i]
    w = (T >= ta) & (T <= ta + window)
    return ta, P.max(), np.trapezoid(P[w], T[w])


@pytest.fixture(scope="module")
def wall(tmp_path_factory):
    code, ds = run_cached("dambreak_wall_2d.yaml", ("resolution.dp=0.02",), str(tmp_path_factory.mktemp("dw")))
    assert code == 0
    return ds


@pytest.mark.long(140)
@pytest.mark.xdist_group("sph_dambreak_wall")
def test_wall_impact_is_stable(wall):
    # the run-up jet may splash over the open roof (n_outside), but nothing passes through a wall
    assert int(wall.n_through_walls.max()) == 0
    m_particle = 1000.0 * wall.attrs["dp"] ** 2
    # mass inside the tank only drops by what splashes above the roof, and comes back
    assert float(wall.mass.min()) >= float(wall.mass[0]) - float(wall.n_outside.max()) * m_particle - 1e-9
    assert float(wall.mass[-1]) == pytest.approx(float(wall.mass[0]), abs=float(wall.n_outside[-1]) * m_particle + 1e-9)
    # bounded density: inside DualSPHysics' RhopOut window (700-1300 kg/m3, beyond which it drops a
    # particle as lost); measured peak 10.7 % at the impact (CI resolution; 10.1 % without particle
    # shifting), 1.3 % before it
    dev = wall.density_deviation_max.values
    assert dev.max() < 0.3
    assert dev[wall.time.values < 0.4].max() < 0.02
    assert np.all(np.isfinite(wall.pressure.values))


@pytest.mark.long(140)
@pytest.mark.xdist_group("sph_dambreak_wall")
def test_wall_pressure_against_buchner(wall, data_dir):
    H = 0.6
    ref = np.loadtxt(data_dir / "buchner_2002_dambreak_wall_pressure/trixiparticles_exp_pressure_sensor_P1.csv",
                     delimiter=",", skiprows=1)
    T = wall.time.values * np.sqrt(G / H)
    P = wall.pressure.sel(probe="P1").values / (1000 * G * H)
    ta_e, pk_e, imp_e = impact_metrics(ref[:, 0], ref[:, 1])
    ta_s, pk_s, imp_s = impact_metrics(T, P)
    # measured with mDBC and the case's particle shifting at H/dp = 30 (CI; 2026-12-25,
    # benchmarks/wall_pressure_signal.py): arrival 2.72 vs 2.49, raw peak 0.72 vs 0.88, impulse over
    # the first impact (2 time units after arrival) 0.74 vs 1.085 (-32 %); at H/dp = 60: 2.66, 0.80,
    # 0.85 (-22 %). Without shifting: 2.73, 0.71, 0.57 (-47 %) and 2.63, 0.77, 0.66 (-39 %).
    # SPH's run-up layer at P1 is too thin at these resolutions (docs/validation/).
    assert abs(ta_s - ta_e) <= 0.3  # 12 % of the arrival time
    assert 0.5 <= pk_s / pk_e <= 2.0  # raw impact peaks do not converge; only their order is checked
    lo, hi = tolerance("buchner_p1_impulse")
    assert lo <= imp_s / imp_e <= hi
