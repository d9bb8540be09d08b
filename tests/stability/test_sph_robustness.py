"""Hard cases stay stable, a diverging run keeps what it had, an interrupted run resumes exactly."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from tests.helpers.sph_runs import run_cached, sph_run
from tsunamicase.results import read_dataset

ROOT = Path(__file__).resolve().parents[2]
EFFECTS = frozenset({"flow.free_surface", "flow.viscosity.artificial", "flow.density_diffusion", "probe.front"})


def make_run(tmp, sets, resume=False, stop_at=None):
    return sph_run("dambreak_2d.yaml", sets, EFFECTS, tmp, resume, stop_at)


SETS = ["resolution.dp=0.02", "time.end=0.1", "time.output_interval=0.01"]


# Verlet keeps a history (v^{n-1}, rho^{n-1}) and recouples on the step count: both must survive the
# checkpoint. verlet_steps 7 puts recouplings on both sides of the interruption.
@pytest.mark.parametrize("scheme", [[], ["solver.sph.integrator=verlet", "solver.sph.verlet_steps=7"]],
                         ids=["symplectic", "verlet"])
def test_resume_matches_uninterrupted_run(scheme, tmp_path):
    sets = SETS + scheme
    run = make_run(tmp_path / "a", sets)
    if scheme:
        assert run.integrator.recouple == 7
    full = run.run()
    first = make_run(tmp_path / "b", sets, stop_at=0.045).run()
    assert first.attrs["status"] == "interrupted"
    assert (tmp_path / "b" / "checkpoint" / "sph_state.npz").is_file()
    resumed = make_run(tmp_path / "b", sets, resume=True).run()
    assert resumed.attrs["status"] == "completed"
    np.testing.assert_array_equal(resumed.time.values, full.time.values)
    # same arithmetic in the same order: identical to round-off (here: bit for bit)
    np.testing.assert_allclose(resumed.front_position.values, full.front_position.values, rtol=1e-12, atol=0)
    np.testing.assert_allclose(resumed.kinetic_energy.values, full.kinetic_energy.values, rtol=1e-12, atol=0)


def test_nonfinite_value_stops_run_and_keeps_last_good_state(tmp_path):
    run = make_run(tmp_path, SETS)
    step = run.integrator.step

    def poisoned(state):
        dt = step(state)
        if state.step == 40:
            state.vel[7, 0] = np.nan
        return dt

    run.integrator.step = poisoned
    ds = run.run()
    assert ds.attrs["status"] == "diverged"
    assert "non-finite velocity" in ds.attrs["message"]
    t_bad = float(ds.attrs["t_reached"])
    assert ds.time.values[-1] <= t_bad  # only finite outputs kept
    assert np.all(np.isfinite(ds.kinetic_energy.values))
    ck = np.load(tmp_path / "checkpoint" / "sph_state.npz")
    assert np.all(np.isfinite(ck["vel"]))  # the last good state, not the poisoned one


@pytest.mark.heavy(25)
def test_ctrl_c_keeps_results_and_resume_completes(tmp_path):
    case = ROOT / "cases" / "dambreak_2d.yaml"
    out = tmp_path / "run"
    args = [sys.executable, "-m", "tsunamicase", "run", str(case), "--out", str(out), "-q",
            "--set", "resolution.dp=0.02", "--set", "time.end=0.3"]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 300
    log = out / "log.txt"
    while time.time() < deadline and not (log.is_file() and "sph:" in log.read_text()):
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=300)
    ds = read_dataset(out / "sph.nc")
    if ds.attrs["status"] == "completed":
        pytest.skip("the run finished before the interrupt arrived")
    assert proc.returncode == 1, stderr
    assert ds.attrs["status"] == "interrupted"
    assert len(ds.time) >= 1 and (out / "checkpoint" / "sph_state.npz").is_file()
    res = subprocess.run(args + ["--resume"], capture_output=True, text=True, timeout=600,
                         env={**os.environ})
    assert res.returncode == 0, res.stderr
    done = read_dataset(out / "sph.nc")
    assert done.attrs["status"] == "completed" and done.time.values[-1] == pytest.approx(0.3)


def test_density_guard_stops_the_run_naming_the_particle(tmp_path):
    # c0 = sqrt(g H): the column's hydrostatic compression alone is past the guard's window
    # (DualSPHysics' RhopOut, 0.3): measured +0.342 at the floor, stopped at the first step; the
    # default c0 = 10 sqrt(g H) keeps 1.2 %
    run = make_run(tmp_path, SETS + ["solver.sph.coef_sound=1"])
    ds = run.run()
    assert ds.attrs["status"] == "diverged"
    msg = ds.attrs["message"]
    assert "density of fluid particle" in msg and "solver.sph.density_guard 0.3" in msg, msg
    assert " x = " in msg and " z = " in msg and "t = " in msg, msg
    assert ds.time.values[-1] <= float(ds.attrs["t_reached"])


def test_dt_floor_stops_the_run(tmp_path):
    # the falling column accelerates, so the step shrinks from its first value: a floor of 0.99 of it
    # trips within the first outputs, the default 1e-4 never does on this case
    ds = make_run(tmp_path, SETS + ["solver.sph.dt_floor=0.99"]).run()
    assert ds.attrs["status"] == "diverged"
    assert "time step fell to" in ds.attrs["message"] and "under 0.99 of the starting" in ds.attrs["message"]
    assert ds.attrs["t_reached"] < 0.1


@pytest.mark.heavy(15)
def test_energy_budget_of_a_paddle_balances_its_work(tmp_path):
    # solitary_flat_2d's piston makes a wave: the fluid's kinetic + potential energy rises by the work
    # the paddle does on it (kernels/boundary_force.py), less what is dissipated. Measured at dp 0.04,
    # 2 s, the flume cut to 3 m, DBC (the case's mDBC compiles twice as long, same budget): W = 466.6
    # J/m, E - E0 = 471.6 J/m, |E - E0 - W| at most 5.0 J/m = 1.1 % of W (the settling of the initial
    # lattice, then the wave's elastic compression, which the budget does not hold)
    code, ds = run_cached("solitary_flat_2d.yaml", ("resolution.dp=0.04", "time.end=2.0", "time.output_interval=0.1",
                                                    "domain.tank.max=[3.0, 0.8]", "requests.elevation=[]",
                                                    "solver.sph.boundary=dbc"), str(tmp_path))
    assert code == 0
    e = ds.energy_total.values - ds.energy_total.values[0]
    w = ds.work_boundaries.values
    assert ds.work_boundaries.attrs["units"] == "J m-1"
    assert w[-1] > 0.0 and np.all(np.diff(w) > -1e-9 * w[-1])  # the piston pushes: work only grows
    assert np.abs(e - w).max() < 0.04 * w[-1], (np.abs(e - w).max(), w[-1])


def test_first_checkpoint_comes_early(tmp_path, monkeypatch):
    # a hard kill 300 s into a run (the default checkpoint interval) lost everything: the first
    # checkpoint now comes FIRST_CHECKPOINT_S (30 s) after the start, the others at the interval
    import tsunamicase_sph.driver as drv

    ckpt = tmp_path / "a" / "checkpoint" / drv.CHECKPOINT
    monkeypatch.setattr(drv, "FIRST_CHECKPOINT_S", 0.0)  # at the first output, whatever the wall time
    make_run(tmp_path / "a", SETS).run()
    assert ckpt.is_file()
    monkeypatch.setattr(drv, "FIRST_CHECKPOINT_S", 1e9)  # without it, 300 s: none in a short run
    make_run(tmp_path / "b", SETS).run()
    assert not (tmp_path / "b" / "checkpoint" / drv.CHECKPOINT).is_file()
