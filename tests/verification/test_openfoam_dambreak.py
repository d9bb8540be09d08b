"""interFoam (Debian's OpenFOAM v1912) on the project's scenes, against measurements and statics.

* Dam break on a wall (cases/dambreak_wall_2d.yaml; Zhou et al. 1999 / Buchner 2002): at
  2,910 cells (dp = 0.02 m, cells_per_dp = 0.6: h = 0.0333 m) the P1 pressure impulse
  over the first impact, [arrival, arrival + 0.5 s] with the arrival at 10 % of the
  experiment's 20 Hz-filtered peak, is within 20 % of Buchner's. Measured here: -13.0 %
  (1405 vs 1615 Pa s); -9.5 % at 8,050 cells; the remainder is the late arrival of the
  coarse front (0.67 s against 0.61 s) and the digitised trace. Reference:
  ../shared/data/buchner_2002_dambreak_wall_pressure/trixiparticles_exp_pressure_sensor_P1.csv
  (t sqrt(g/H), p / (rho g H), H = 0.6 m).
* Still water (cases/hydrostatic_2d.yaml): gauge pressure (rho_w - rho_a) g (h - z) within
  0.1 %, the free surface at rest within 1 mm.
* The plugin's run contract: an interrupted run returns what it has; a failing solver
  raises PluginError with its log's tail and keeps the case directory.

All need interFoam on PATH (skipped otherwise; CI installs Debian's openfoam).
"""

from __future__ import annotations

import shutil
import threading
from pathlib import Path

import numpy as np
import pytest

from tests.helpers.targets import tolerance

from tsunamicase import compare as C
from tsunamicase.caseio import load_case
from tsunamicase.plugin_api import PluginError, RunContext
from tsunamicase.runner import run_case
from tsunamicase.scene import resolve

pytestmark = [pytest.mark.openfoam,
              pytest.mark.skipif(shutil.which("interFoam") is None,
                                 reason="interFoam not on PATH (apt-get install openfoam)")]

ROOT = Path(__file__).resolve().parents[2]
CASES = ROOT / "cases"
BUCHNER_P1 = "buchner_2002_dambreak_wall_pressure/trixiparticles_exp_pressure_sensor_P1.csv"
H = 0.6
G = 9.81
IMPULSE_TOL = tolerance("openfoam_buchner_p1")  # 0.20
# measured on a 1 m high tank (the case's 2 m leaves room for SPH's run-up splash; the upper metre is
# air that doubles the cells but not the answer before t = 1.2 s)
TANK_1M = "domain.tank.max=[3.22, 1.0]"
CI_SETS = ["resolution.dp=0.02", "solver.openfoam.cells_per_dp=0.6", "time.end=1.2", TANK_1M]


@pytest.fixture(scope="module")
def dambreak(tmp_path_factory):
    out = tmp_path_factory.mktemp("dambreak_of")
    loaded = load_case(CASES / "dambreak_wall_2d.yaml", CI_SETS)
    outcome = run_case(loaded, out, only="openfoam", quiet=True, progress=False)
    assert outcome.exit_code == 0, outcome.messages
    from tsunamicase.results import read_dataset

    return read_dataset(out / "openfoam.nc"), out


@pytest.mark.xdist_group("openfoam_dambreak")
def test_dambreak_size(dambreak):
    # its cost is measured by `tsunamicase bench --plugin openfoam`, not here (a timed test fails on a loaded machine)
    ds, _ = dambreak
    assert ds.attrs["n_cells"] <= 3000
    assert ds.attrs["status"] == "completed"
    assert ds.attrs["n_steps"] > 100


@pytest.mark.xdist_group("openfoam_dambreak")
def test_dambreak_p1_impulse_vs_buchner(dambreak, data_dir):
    ds, out = dambreak
    ref = C.read_reference(data_dir / BUCHNER_P1, scale_time=np.sqrt(H / G), scale_value=1000.0 * G * H)[0]
    st = C.Settings(cutoff_hz=20.0, threshold=0.1, impulse_window_s=0.5)
    _, rf, _ = C.lowpass(ref.t, ref.v, st.cutoff_hz)
    level = st.threshold * rf.max()
    m_ref = C.series_metrics(ref, level, st)
    s = C.Series("openfoam", "pressure", "P1", ds.time.values, ds.pressure.sel(probe="P1").values)
    m = C.series_metrics(s, level, st)
    rel = m["impulse"] / m_ref["impulse"] - 1
    assert abs(rel) <= IMPULSE_TOL, f"P1 impulse {m['impulse']:.0f} vs Buchner {m_ref['impulse']:.0f} Pa s ({rel:+.1%})"
    # the bore arrives within 0.1 s of the experiment's
    assert abs(m["arrival_s"] - m_ref["arrival_s"]) < 0.1


@pytest.mark.xdist_group("openfoam_dambreak")
def test_dambreak_wall_force_matches_its_pressures(dambreak):
    """The forces object on the wall agrees with the sum of the panel pressures times their widths."""
    ds, _ = dambreak
    m = ds.probe_surface.values == "tank.xmax"
    panels = ds.pressure.values[:, m] @ ds.probe_tributary.values[m]
    force = ds.force.sel(surface="tank.xmax").values
    assert np.max(np.abs(force - panels)) < 0.01 * np.max(np.abs(force))


def test_hydrostatic_pressure_and_level(tmp_path):
    loaded = load_case(CASES / "hydrostatic_2d.yaml", ["resolution.dp=0.04", "time.end=0.5"])
    outcome = run_case(loaded, tmp_path, only="openfoam", quiet=True, progress=False)
    assert outcome.exit_code == 0, outcome.messages
    from tsunamicase.results import read_dataset

    ds = read_dataset(tmp_path / "openfoam.nc")
    rho_w, rho_a = 1000.0, 1.2
    for name, z in (("bottom", 0.0), ("mid", 0.2)):
        expected = (rho_w - rho_a) * G * (0.4 - z)
        assert ds.pressure.sel(probe=name).values[-1] == pytest.approx(expected, rel=1e-3)
    assert abs(ds.elevation.sel(gauge="G1").values[-1]) < 1e-3


def _ctx(out, **kw):
    return RunContext(out_dir=out, options={"cells_per_dp": 1.0}, **kw)


def test_interrupt_returns_what_it_has(tmp_path):
    from tsunamicase_openfoam.plugin import OpenFOAMPlugin

    scene = resolve(load_case(CASES / "dambreak_wall_2d.yaml", ["resolution.dp=0.04"]))
    seen = []

    def progress(done, total, text=""):
        seen.append(done)
        if done > 0.1:
            ctx.request_stop()

    ctx = _ctx(tmp_path, progress=progress)
    ds = OpenFOAMPlugin().run(scene, frozenset({"reference.openfoam"}), {}, ctx)
    assert ds.attrs["status"] == "interrupted"
    # stopped part-way (how far past 0.1 s interFoam gets before the stop lands depends on the load)
    assert 0.0 < ds.time.values[-1] < scene.t_end - 0.1
    assert len(ds.time) >= 2
    assert np.isfinite(ds.pressure.values).all()
    assert (tmp_path / "openfoam_case" / "log.interFoam").is_file()


def test_failure_raises_with_log_and_keeps_case(tmp_path, monkeypatch):
    from tsunamicase_openfoam import casewriter
    from tsunamicase_openfoam.plugin import OpenFOAMPlugin

    broken = casewriter.fv_schemes()
    broken["divSchemes"]["div(phi,alpha)"] = ("Gauss", "noSuchScheme")
    monkeypatch.setattr(casewriter, "fv_schemes", lambda: broken)
    scene = resolve(load_case(CASES / "dambreak_wall_2d.yaml", ["resolution.dp=0.08", "time.end=0.1"]))
    with pytest.raises(PluginError, match="interFoam failed") as exc:
        OpenFOAMPlugin().run(scene, frozenset({"reference.openfoam"}), {}, _ctx(tmp_path))
    assert "noSuchScheme" in str(exc.value)
    assert (tmp_path / "openfoam_case" / "system" / "controlDict").is_file()


def test_threaded_run_is_parallel(tmp_path):
    """--threads 2: decomposePar (simple) + mpirun; same results as serial before the impact."""
    sets = ["resolution.dp=0.08", "time.end=0.2"]
    a = run_case(load_case(CASES / "dambreak_wall_2d.yaml", sets), tmp_path / "par", only="openfoam", threads=2,
                 quiet=True, progress=False)
    b = run_case(load_case(CASES / "dambreak_wall_2d.yaml", sets), tmp_path / "ser", only="openfoam", quiet=True,
                 progress=False)
    assert a.exit_code == 0 and b.exit_code == 0, (a.messages, b.messages)
    from tsunamicase.results import read_dataset

    pa, pb = read_dataset(tmp_path / "par" / "openfoam.nc"), read_dataset(tmp_path / "ser" / "openfoam.nc")
    assert pa.attrs["n_processes"] == 2
    assert (tmp_path / "par" / "openfoam_case" / "processor1").is_dir()
    assert np.allclose(pa.force.values, pb.force.values, atol=1.0)


def test_crosscheck_plan_includes_openfoam():
    from tsunamicase.plan import make_plan

    loaded = load_case(CASES / "dambreak_wall_2d.yaml", ["requests.crosscheck=[openfoam]"])
    plan = make_plan(loaded.spec)
    assert plan.step("openfoam") is not None and "reference.openfoam" in plan.step("openfoam").effects
    assert threading.current_thread() is threading.main_thread()
