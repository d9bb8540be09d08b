"""The FE cases validate, plan fem only when they ask for a response, and the small ones run."""

from pathlib import Path

import numpy as np
import pytest

from tsunamicase.caseio import load_case
from tsunamicase.plan import make_plan
from tsunamicase.runner import run_case
from tsunamicase.results import read_dataset

CASES = Path(__file__).resolve().parents[2] / "cases"
FE_CASES = ["plate_a_modes", "plate_b_modes", "plate_b_pulse", "timber_wall", "timber_house"]


@pytest.mark.parametrize("name", FE_CASES)
def test_case_validates_and_plans_fem_alone(name):
    loaded = load_case(CASES / f"{name}.yaml")
    plan = make_plan(loaded.spec)
    assert [s.plugin for s in plan.steps] == ["fem"]
    assert "load.surface_pressure" not in plan.effect_names


def test_plate_b_modes_runs_end_to_end(tmp_path):
    loaded = load_case(CASES / "plate_b_modes.yaml", ["structures.0.response.mesh.size=0.075"])
    out = run_case(loaded, tmp_path / "run", quiet=True, progress=False)
    assert out.exit_code == 0
    ds = read_dataset(tmp_path / "run" / "fem.nc")
    assert ds.attrs["status"] == "completed" and ds.sizes["mode"] == 6
    assert abs(ds["frequency"].values[0] / 8.32 - 1) < 0.02


def test_timber_wall_runs_under_a_step_load(tmp_path):
    loaded = load_case(CASES / "timber_wall.yaml", [
        "structures.0.response.load.source=step", "structures.0.response.load.pressure=5000",
        "structures.0.response.mesh.size=0.2", "structures.0.response.mesh.loaded_size=0.2",
        "structures.0.response.duration=0.01", "structures.0.response.modes=0",
        "structures.0.response.damping.ratio=0", "solver.fem.power_iterations=20"])
    out = run_case(loaded, tmp_path / "run", quiet=True, progress=False)
    assert out.exit_code == 0, out.messages
    ds = read_dataset(tmp_path / "run" / "fem.nc")
    assert np.isclose(ds["applied_force"].values[-1, 0], 5000 * 3.58 * 2.44)
    assert ds.attrs["peak_stress_stud"] > 0
