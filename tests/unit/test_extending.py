"""docs/extending.md's worked examples, run from the page itself: a case, a design formula, an SPH
boundary and a plugin, each one file outside the core, used end to end without editing tsunamicase/.

Every fenced block of the page whose info string names a file (```python file=held_wall.py) is
written to a temporary folder, which goes on sys.path; the plugin is installed there as a
distribution (an entry point in tsunamicase.plugins), so the registry finds it the way it finds an
installed one.
"""

from __future__ import annotations

import importlib
import re
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

from tsunamicase.cli import app
from tsunamicase.registry import discover

ROOT = Path(__file__).resolve().parents[2]
PAGE = ROOT / "docs" / "extending.md"
BLOCK = re.compile(r"^```(\w+) file=(\S+)\n(.*?)^```", re.S | re.M)


def page_files() -> dict[str, str]:
    return {name: body for _, name, body in BLOCK.findall(PAGE.read_text())}


@pytest.fixture(scope="module")
def examples(tmp_path_factory):
    """The page's files in a folder on sys.path, the hydrostatic plugin installed from there."""
    d = tmp_path_factory.mktemp("extending")
    for name, body in page_files().items():
        (d / name).write_text(body)
    info = d / "hydrostatic_wall-0.1.0.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: hydrostatic-wall\nVersion: 0.1.0\n")
    (info / "entry_points.txt").write_text("[tsunamicase.plugins]\nhydrostatic = hydrostatic_wall:HydrostaticPlugin\n")
    sys.path.insert(0, str(d))
    discover(refresh=True)
    yield d
    sys.path.remove(str(d))
    for mod in ("held_wall", "hydrostatic_wall", "goda_uniform"):
        sys.modules.pop(mod, None)
    from tsunamicase_sph.boundaries import BOUNDARIES

    BOUNDARIES.pop("held", None)
    discover(refresh=True)


def test_the_page_has_the_four_examples():
    assert sorted(page_files()) == ["goda_uniform.py", "held_wall.py", "hydrostatic_wall.py", "still_tank.yaml"]


def test_case_example_validates_plans_and_runs(examples, tmp_path):
    case = examples / "still_tank.yaml"
    runner = CliRunner()
    assert runner.invoke(app, ["validate", str(case)]).exit_code == 0
    plan = runner.invoke(app, ["plan", str(case)])
    assert plan.exit_code == 0 and "probe.pressure" in plan.output and "load.surface_force" in plan.output
    res = runner.invoke(app, ["run", str(case), "--out", str(tmp_path / "run"), "-q"])
    assert res.exit_code == 0, res.output
    ds = xr.open_dataset(tmp_path / "run" / "sph.nc")
    assert ds["pressure"].attrs["units"] == "Pa" and np.all(np.isfinite(ds["pressure"].values))


def test_design_formula_example(examples, monkeypatch):
    from tsunamicase_design_codes import formulas

    fn = importlib.import_module("goda_uniform").goda_uniform
    monkeypatch.setitem(formulas.CODES, "goda_uniform", fn)
    bore = formulas.BoreProperties(h_j=0.5, v_j=2.0, d_s=0.25)
    out = formulas.evaluate(["goda_uniform", "cross"], bore, 2.0)
    # p = 2.2 * 1000 * 9.81 * 0.5 = 10791 Pa over h_b = 0.75 m: 8093.25 N/m, 16186.5 N over b = 2 m
    assert out["goda_uniform"].force_per_width == pytest.approx(8093.25, rel=1e-12)
    assert out["goda_uniform"].total_force == pytest.approx(16186.5, rel=1e-12)
    assert out["goda_uniform"].pressure_at(0.5) == pytest.approx(10791.0)
    assert out["goda_uniform"].in_range


def test_boundary_and_plugin_examples_end_to_end(examples, tmp_path):
    importlib.import_module("held_wall")  # registers the boundary 'held'
    assert "hydrostatic" in discover()
    case = examples / "still_tank.yaml"
    sets = ["--set", "solver.sph.boundary=held", "--set", "solver.hydrostatic.enabled=true"]
    runner = CliRunner()
    plan = runner.invoke(app, ["plan", str(case), *sets])
    assert plan.exit_code == 0, plan.output
    assert re.search(r"reference\.hydrostatic\s+<- hydrostatic\s+because solver\.hydrostatic\.enabled = true",
                     plan.output), plan.output
    assert "2. hydrostatic: reference.hydrostatic" in plan.output
    bad = runner.invoke(app, ["validate", str(case), "--set", "solver.hydrostatic.gain=2"])
    assert bad.exit_code == 2 and "solver.hydrostatic.gain" in bad.output
    res = runner.invoke(app, ["run", str(case), "--out", str(tmp_path / "run"), "-q", *sets])
    assert res.exit_code == 0, res.output
    sph = xr.open_dataset(tmp_path / "run" / "sph.nc")
    hyd = xr.open_dataset(tmp_path / "run" / "hydrostatic.nc")
    assert sph.attrs["boundary"] == "held" and sph.attrs["held_wall"] == 1
    f_ref = 0.5 * 1000.0 * 9.81 * 0.3 ** 2  # 441.45 N/m
    assert float(hyd["hydrostatic_force"]) == pytest.approx(f_ref, rel=1e-12)
    # the SPH force on the same wall at the start against rho g h^2 / 2: measured -0.02 % (dp 0.05 m)
    f_sph = float(sph["force"].sel(surface="tank.xmax").values[0])
    assert f_sph == pytest.approx(f_ref, rel=0.01), f_sph


def test_held_wall_keeps_its_densities(examples, tmp_path):
    importlib.import_module("held_wall")
    from tsunamicase.caseio import load_case
    from tsunamicase.plugin_api import RunContext
    from tsunamicase.runner import prepare
    from tsunamicase_sph.driver import SPHRun

    runs = {}
    for boundary in ("held", "dbc"):
        loaded = load_case(examples / "still_tank.yaml", [f"solver.sph.boundary={boundary}"])
        scene, plan = prepare(loaded)
        run = SPHRun(scene, frozenset(plan.step("sph").effects), loaded.spec.solver.sph.model_dump(),
                     RunContext(out_dir=tmp_path / boundary))
        start = run.state.rho.copy()
        ids = run.state.extra["id"].copy()
        run.run()
        order = np.argsort(run.state.extra["id"])
        wall = run.state.kind[order] != 0
        runs[boundary] = np.abs(run.state.rho[order][wall] - start[np.argsort(ids)][wall]).max()
    assert runs["held"] == 0.0      # exactly the starting densities
    assert runs["dbc"] > 0.0        # where continuity moves them
