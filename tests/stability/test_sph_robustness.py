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

from tsunamicase.caseio import load_case
from tsunamicase.plugin_api import RunContext
from tsunamicase.results import read_dataset
from tsunamicase.scene import resolve
from tsunamicase_sph.driver import SPHRun

ROOT = Path(__file__).resolve().parents[2]
EFFECTS = frozenset({"flow.free_surface", "flow.viscosity.artificial", "flow.density_diffusion", "probe.front"})


def make_run(tmp, sets, resume=False, stop_at=None):
    loaded = load_case(ROOT / "cases" / "dambreak_2d.yaml", sets)
    scene = resolve(loaded)
    ctx = RunContext(out_dir=Path(tmp), options=loaded.spec.solver.sph.model_dump(), resume=resume)
    if stop_at is not None:
        def progress(done, total, text="", _ctx=ctx):
            if done >= stop_at:
                _ctx.request_stop()
        ctx.progress = progress
    return SPHRun(scene, EFFECTS, ctx.options, ctx)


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
