"""Planner: only what the case asks for, closed over dependencies, with reasons and clear errors."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
import yaml

from tsunamicase.caseio import load_case, load_text
from tsunamicase.plan import PlanError, make_plan
from tsunamicase.registry import PluginInfo, discover


def test_dambreak_plan_has_no_fem_or_openfoam(cases_dir):
    plan = make_plan(load_case(cases_dir / "dambreak_2d.yaml").spec)
    names = plan.effect_names
    assert "structure.response" not in names and "reference.openfoam" not in names
    assert [s.plugin for s in plan.steps] == ["sph"]
    assert "probe.front" in names and "probe.pressure" not in names
    assert all(e.reason for e in plan.effects)


def test_force_request_pulls_in_panels(cases_dir):
    plan = make_plan(load_case(cases_dir / "dambreak_wall_2d.yaml").spec)
    why = {e.effect: e.reason for e in plan.effects}
    assert why["load.surface_pressure"] == "needed by load.surface_force"


def test_crosscheck_adds_openfoam_step(cases_dir):
    loaded = load_case(cases_dir / "dambreak_wall_2d.yaml", ["requests.crosscheck=[openfoam]"])
    plugins = discover()
    plugins["openfoam"].executables = []  # planning only: pretend it is installed
    plan = make_plan(loaded.spec, plugins)
    assert [s.plugin for s in plan.steps] == ["sph", "openfoam"]


def test_missing_provider_names_key_and_install(cases_dir):
    loaded = load_case(cases_dir / "dambreak_wall_2d.yaml", ["requests.crosscheck=[openfoam]"])
    plugins = discover()
    plugins["openfoam"].executables = ["interFoam-definitely-missing"]
    with pytest.raises(PlanError) as ei:
        make_plan(loaded.spec, plugins)
    assert ei.value.key == "requests.crosscheck"
    assert "apt-get install" in str(ei.value) and "openfoam" in str(ei.value)


def test_no_provider_at_all(cases_dir):
    loaded = load_case(cases_dir / "dambreak_wall_2d.yaml")
    plugins = {k: v for k, v in discover().items() if k != "sph"}
    plugins = {k: v for k, v in plugins.items() if k != "openfoam"}
    with pytest.raises(PlanError) as ei:
        make_plan(loaded.spec, plugins)
    assert ei.value.key == "water"


def test_design_codes_step_after_fluid():
    raw = yaml.safe_load((__import__("pathlib").Path(__file__).parents[2] / "cases" / "dambreak_wall_2d.yaml")
                         .read_text())
    raw["requests"]["design_codes"] = ["cch"]
    raw["requests"]["elevation"] = [{"name": "G", "x": 3.0}]
    raw["requests"]["velocity"] = [{"name": "V", "at": [3.0, 0.05]}]
    plan = make_plan(load_text(yaml.safe_dump(raw)).spec)
    assert [s.plugin for s in plan.steps] == ["sph", "design_codes"]
    assert plan.step("design_codes").inputs == ["sph"]


def test_fake_plugin_ordering():
    fake = {
        "fluid": PluginInfo("fluid", "1", "", "x:y", {"flow.free_surface": {}, "probe.pressure": {},
                                                        "load.surface_pressure": {}}),
        "solid": PluginInfo("solid", "1", "", "x:y", {"structure.response": {"uses": ["load.surface_pressure"]}}),
    }
    raw = {"schema_version": 1, "name": "f", "dimension": 2, "resolution": {"dp": 0.01}, "time": {"end": 1},
           "domain": {"tank": {"min": [0, 0], "max": [2, 1]}},
           "water": [{"block": {"min": [0, 0], "max": [0.5, 0.5]}}],
           "structures": [{"name": "w", "wall": {"x": 1.5, "thickness": 0.1, "height": 0.5},
                           "response": {"model": "plate", "faces": ["front"],
                                        "plate": {"width": 1.0, "height": 0.5, "thickness": 0.01,
                                                  "material": "steel"},
                                        "materials": {"steel": {"E": 2.0e11, "nu": 0.3, "rho": 7850.0}},
                                        "mesh": {"size": 0.1}, "load": {"source": "fluid"}}}],
           "solver": {"sph": {"viscosity": {"artificial": None}, "density_diffusion": None}, "fluid": "sph"}}
    raw["solver"]["fluid"] = "sph"
    spec = load_text(yaml.safe_dump(raw)).spec
    fake["fluid"].name = "sph"
    plan = make_plan(spec, {"sph": fake["fluid"], "solid": fake["solid"]})
    assert [s.plugin for s in plan.steps] == ["sph", "solid"]
    assert plan.step("solid").inputs == ["sph"]


def test_running_dambreak_does_not_import_fem_or_openfoam(tmp_path, cases_dir):
    code = f"""
import sys
from tsunamicase.caseio import load_case
from tsunamicase.runner import run_case
loaded = load_case({str(cases_dir / 'dambreak_2d.yaml')!r}, ['resolution.dp=0.02', 'time.end=0.02'])
out = run_case(loaded, {str(tmp_path / 'run')!r}, quiet=True)
print(out.exit_code, 'tsunamicase_fem' in sys.modules, 'tsunamicase_openfoam' in sys.modules)
"""
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr
    assert res.stdout.split()[-3:] == ["0", "False", "False"], res.stdout + res.stderr
    plan = json.loads((tmp_path / "run" / "plan.json").read_text())
    assert [s["plugin"] for s in plan["steps"]] == ["sph"]


def test_only_drops_what_the_plugin_does_not_provide(cases_dir):
    loaded = load_case(cases_dir / "dambreak_wall_2d.yaml", ["requests.crosscheck=[openfoam]"])
    plan = make_plan(loaded.spec, only="sph")
    assert [s.plugin for s in plan.steps] == ["sph"]
    assert any("reference.openfoam" in n and "--only" in n for n in plan.notes)


def test_wall_function_only_when_asked(cases_dir):
    case = cases_dir / "runup_synolakis_2d.yaml"
    assert "flow.wall_function" not in make_plan(load_case(case).spec).effect_names
    plan = make_plan(load_case(case, ["solver.sph.boundary=mdbc", "solver.sph.wall_function=true"]).spec)
    why = {e.effect: e.reason for e in plan.effects}
    assert why["flow.wall_function"] == "solver.sph.wall_function = true"


def test_tensile_correction_only_when_asked(cases_dir):
    case = cases_dir / "runup_synolakis_2d.yaml"
    assert "flow.tensile_correction" not in make_plan(load_case(case).spec).effect_names
    plan = make_plan(load_case(case, ["solver.sph.tensile_correction=0.2"]).spec)
    why = {e.effect: e.reason for e in plan.effects}
    assert why["flow.tensile_correction"] == "solver.sph.tensile_correction = 0.2"


def test_riemann_and_sensor_are_planned_only_when_asked(cases_dir):
    sets = ["solver.sph.riemann={limiter: 2.0}",
            "requests.pressure=[{name: P1, at: [3.22, 0.16], sensor: {diameter: 0.009, rate: 1000}}]"]
    plan = make_plan(load_case(cases_dir / "dambreak_wall_2d.yaml", sets).spec)
    why = {e.effect: e.reason for e in plan.effects}
    assert why["flow.riemann"] == "solver.sph.riemann = {limiter: 2, hydrostatic: true}"
    assert why["probe.sensor"] == "requests.pressure.0.sensor"
    assert "flow.riemann" not in make_plan(load_case(cases_dir / "dambreak_wall_2d.yaml").spec).effect_names
    plain = make_plan(load_case(cases_dir / "dambreak_wall_2d.yaml", ["requests.pressure=[{name: P1, at: [3.22, "
                                                                       "0.16]}]"]).spec).effect_names
    assert "probe.sensor" not in plain and "probe.pressure" in plain
    # interFoam has no Riemann term: as the fluid plugin it leaves it out with a note, and reads the sensor
    of = make_plan(load_case(cases_dir / "dambreak_wall_2d.yaml", sets).spec, only="openfoam")
    assert "flow.riemann" not in of.effect_names and "probe.sensor" in of.effect_names
    assert any("flow.riemann" in n for n in of.notes)
