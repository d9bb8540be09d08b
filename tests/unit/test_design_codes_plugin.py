"""The design_codes plugin: bore extraction at a face, the dataset it writes, the plan, end to end.

Synthetic records: time 0..4 s every 0.01 s, a 2-D wall whose front face is at x = 1.0 m,
gauge G_near 0.4 m upstream (x = 0.6 m), rho = 1000 kg/m3, g = 9.81 m/s2, dp = 0.02 m.
"""

from __future__ import annotations

import json
import logging
import math

import numpy as np
import pytest
import xarray as xr
import yaml

from tsunamicase.caseio import load_text
from tsunamicase_design_codes.face import extract_face_bore, face_geometry, select_instruments
from tsunamicase_design_codes.plugin import DesignCodesPlugin
from tsunamicase_design_codes.table import design_code_rows, design_code_table
from tsunamicase.plan import make_plan
from tsunamicase.plugin_api import PluginError, RunContext
from tsunamicase.results import read_dataset, variable, write_dataset
from tsunamicase.scene import resolve

T = np.linspace(0.0, 4.0, 401)  # s, dt = 0.01 s
DP = 0.02  # m
G = 9.81


def incident_rise(t):
    """The gauge record [m above still water]: dry until 1.0 s, the bore jumps to 0.1 m and
    grows 0.2 m/s to 0.2 m at 1.5 s, stays until 2.1 s; a reflected bore adds 0.3 m from 2.2 s."""
    eta = np.zeros_like(t)
    eta[(t >= 1.0) & (t < 1.5)] = 0.1 + 0.2 * (t[(t >= 1.0) & (t < 1.5)] - 1.0)
    eta[t >= 1.5] = 0.2
    eta[t >= 2.2] = 0.5  # reflected bore back at the gauge (must be excluded)
    eta[t >= 3.5] = 0.0
    return eta


def incident_velocity(t):
    """Velocity towards the face [m/s]: 2.0 m/s in the front (1.0..1.6 s), then 1.5 m/s;
    a 5 m/s splash at 2.5 s inside the reflected bore (must be excluded)."""
    u = np.zeros_like(t)
    u[(t >= 1.0) & (t < 1.6)] = 2.0
    u[(t >= 1.6) & (t < 3.5)] = 1.5
    u[np.isclose(t, 2.5)] = 5.0
    return u


def face_force(t):
    """Simulated face force [N/m]: zero until the bore reaches the face at 1.5 s, 1500 N/m peak at 1.6 s."""
    f = np.zeros_like(t)
    f[t >= 1.5] = 900.0
    f[np.isclose(t, 1.6)] = 1500.0
    f[t >= 3.5] = 0.0
    return f


# ------------------------------------------------------------------ extraction (known answers)


def test_window_from_force_impact_excludes_reflected_bore():
    ext = extract_face_bore(T, incident_rise(T), incident_velocity(T), bed_level=0.0, dp=DP,
                            upstream_distance=0.4, face_force=face_force(T))
    b = ext.bore
    # wet threshold = max(5 % of the largest rise 0.5 m, dp/2) = max(0.025, 0.01) = 0.025 m
    assert ext.wet_threshold == pytest.approx(0.025)
    # arrival at the gauge 1.0 s, force rises above 5 % of 1500 N/m at 1.5 s: travel 0.5 s, window 2 x 0.5 = 1.0 s
    assert b.t_arrival == pytest.approx(1.0) and ext.t_impact == pytest.approx(1.5)
    assert ext.window_length == pytest.approx(1.0, rel=1e-6)
    assert b.window == pytest.approx((1.0, 2.0))
    # in [1.0, 2.0] s: h_j = 0.2 m (not the reflected 0.5 m), v_j = 2.0 m/s (not the 5 m/s splash)
    assert b.h_j == pytest.approx(0.2) and b.v_j == pytest.approx(2.0)
    assert b.d_s == 0.0 and b.h_b == pytest.approx(0.2)
    assert "force impact" in ext.window_rule


def test_window_without_force_uses_shallow_water_celerity():
    ext = extract_face_bore(T, incident_rise(T), incident_velocity(T), bed_level=0.0, dp=DP,
                            upstream_distance=0.4, face_force=None)
    # h_b of the unwindowed record = 0.5 m: c = sqrt(9.81 * 0.5) = 2.21472 m/s,
    # window = 2 * 0.4 / 2.21472 = 0.361218 s -> samples 1.00 .. 1.36 s
    assert ext.window_length == pytest.approx(2 * 0.4 / math.sqrt(G * 0.5), rel=1e-6)
    assert ext.bore.window == pytest.approx((1.0, 1.36))
    assert ext.bore.h_j == pytest.approx(0.1 + 0.2 * 0.36)  # 0.172 m at 1.36 s
    assert ext.bore.v_j == pytest.approx(2.0)
    assert "sqrt(g h_b)" in ext.window_rule


def test_standing_water_and_vector_velocity():
    # bed 0.1 m below still water: d_s = 0.1 m; the rise above it is the elevation itself
    vel = np.stack([incident_velocity(T), np.full_like(T, -0.7)], axis=1)  # (time, [x, z])
    ext = extract_face_bore(T, incident_rise(T), vel, bed_level=-0.1, dp=DP, upstream_distance=0.4,
                            face_force=face_force(T) + 49.05, direction=[1.0, 0.0])  # + hydrostatic 1/2 rho g 0.1^2
    assert ext.bore.d_s == pytest.approx(0.1)
    assert ext.bore.h_j == pytest.approx(0.2) and ext.bore.h_b == pytest.approx(0.3)
    assert ext.bore.v_j == pytest.approx(2.0)  # the x component
    assert ext.t_impact == pytest.approx(1.5)  # the force rise is measured from its pre-bore (hydrostatic) level


def test_gauge_not_upstream_gets_no_window():
    ext = extract_face_bore(T, incident_rise(T), incident_velocity(T), bed_level=0.0, dp=DP,
                            upstream_distance=-0.1, face_force=face_force(T))
    assert ext.window_length is None and ext.bore.h_j == pytest.approx(0.5)


# ------------------------------------------------------------------ a scene and a synthetic fluid dataset


def case_raw(**dc_request) -> dict:
    raw = {
        "schema_version": 1, "name": "dc_unit", "dimension": 2, "resolution": {"dp": DP},
        "time": {"end": 4.0, "output_interval": 0.01},
        "domain": {"tank": {"min": [0.0, 0.0], "max": [1.5, 1.0]}},
        "water": [{"block": {"min": [0.0, 0.0], "max": [0.3, 0.6]}}],
        "structures": [{"name": "wall", "wall": {"x": 1.0, "thickness": 0.2, "height": 0.5}}],
        "requests": {
            "elevation": [{"name": "G_far", "x": 0.2}, {"name": "G_near", "x": 0.6}, {"name": "G_behind", "x": 1.3}],
            "velocity": [{"name": "V_near", "at": [0.6, 0.05]}, {"name": "V_far", "at": [0.2, 0.05]}],
            "force": [{"structure": "wall", "faces": ["front"]}],
            "design_codes": dc_request or ["cch", "fujima"],
        },
    }
    return raw


def make_scene(raw: dict):
    return resolve(load_text(yaml.safe_dump(raw)))


def fluid_dataset(scene, force_scale=1.0) -> xr.Dataset:
    """A fluid result per the results contract; only G_near / V_near see the bore."""
    dim = scene.dim
    ng, nv = len(scene.gauges.names), len(scene.vprobe_names)
    elev = np.zeros((T.size, ng))
    elev[:, scene.gauges.names.index("G_near")] = incident_rise(T)
    elev[:, scene.gauges.names.index("G_far")] = np.roll(incident_rise(T), -20) * 0.5
    vel = np.zeros((T.size, nv, dim))
    vel[:, scene.vprobe_names.index("V_near"), 0] = incident_velocity(T)
    force = np.zeros((T.size, len(scene.surfaces)))
    force[:, list(scene.surfaces).index("wall.front")] = face_force(T) * force_scale
    return xr.Dataset(
        {
            "elevation": variable("elevation", elev, dim, still_water_level=scene.gauges.still_level),
            "gauge_position": variable("gauge_position", scene.gauges.position, dim),
            "velocity": variable("velocity", vel, dim),
            "vprobe_position": variable("vprobe_position", scene.vprobe_position, dim),
            "force": variable("force", force, dim),
        },
        coords={"time": ("time", T, {"units": "s"}), "gauge": scene.gauges.names, "haxis": scene.axes[:-1],
                "vprobe": scene.vprobe_names, "axis": scene.axes, "surface": list(scene.surfaces)},
        attrs={"plugin": "sph", "status": "completed"},
    )


def test_select_nearest_upstream_in_front():
    scene = make_scene(case_raw())
    geom = face_geometry(scene, "wall", "front")
    assert geom.direction == pytest.approx([1.0]) and geom.s_face == pytest.approx(1.0)
    assert geom.width == 1.0 and geom.wall_height == pytest.approx(0.5)
    inst = select_instruments(fluid_dataset(scene), scene, geom)
    # G_far 0.8 m and G_near 0.4 m upstream, G_behind 0.3 m downstream: G_near
    assert inst.gauge == "G_near" and inst.gauge_distance == pytest.approx(0.4)
    assert inst.vprobe == "V_near" and inst.vprobe_distance == pytest.approx(0.4)
    named = select_instruments(fluid_dataset(scene), scene, geom, gauge="G_far", vprobe="V_far")
    assert (named.gauge, named.vprobe) == ("G_far", "V_far") and named.gauge_distance == pytest.approx(0.8)
    with pytest.raises(PluginError, match="no gauge named 'nope'"):
        select_instruments(fluid_dataset(scene), scene, geom, gauge="nope")


def test_no_upstream_gauge_is_an_error():
    raw = case_raw()
    raw["requests"]["elevation"] = [{"name": "G_behind", "x": 1.3}]
    scene = make_scene(raw)
    with pytest.raises(PluginError, match="no gauge lies upstream of wall.front"):
        select_instruments(fluid_dataset_minimal(scene), scene, face_geometry(scene, "wall", "front"))


def fluid_dataset_minimal(scene):
    """Gauges and velocity probes only, all dry."""
    dim = scene.dim
    return xr.Dataset(
        {"elevation": variable("elevation", np.zeros((T.size, len(scene.gauges.names))), dim),
         "gauge_position": variable("gauge_position", scene.gauges.position, dim),
         "velocity": variable("velocity", np.zeros((T.size, len(scene.vprobe_names), dim)), dim),
         "vprobe_position": variable("vprobe_position", scene.vprobe_position, dim)},
        coords={"time": T, "gauge": scene.gauges.names, "vprobe": scene.vprobe_names})


def test_face_width_in_3d():
    raw = {
        "schema_version": 1, "name": "dc3", "dimension": 3, "resolution": {"dp": 0.05},
        "time": {"end": 1.0, "output_interval": 0.1},
        "domain": {"tank": {"min": [0, 0, 0], "max": [3, 1, 1]}},
        "water": [{"block": {"min": [0, 0, 0], "max": [0.5, 1, 0.5]}}],
        "structures": [{"name": "cube", "box": {"center": [2.0, 0.5, 0.0], "size": [0.6, 0.4, 0.3]}},
                       {"name": "pile", "cylinder": {"center": [1.0, 0.5, 0.0], "radius": 0.1, "height": 0.8}}],
    }
    scene = make_scene(raw)
    g = face_geometry(scene, "cube", "front")
    # front face 0.4 m wide, 0.3 m high: b = area / height = 0.12 m2 / 0.3 m = 0.4 m; face at x = 1.7 m
    assert g.width == pytest.approx(0.4) and g.s_face == pytest.approx(1.7)
    assert g.direction == pytest.approx([1.0, 0.0]) and g.lateral == pytest.approx((0.3, 0.7))
    p = face_geometry(scene, "pile", "side")
    # a cylinder's normals cancel: flow along +x, loaded width = its extent across the flow, 2 r = 0.2 m
    assert p.direction == pytest.approx([1.0, 0.0]) and p.width == pytest.approx(0.2, rel=2e-3)
    assert p.s_face == pytest.approx(0.9, abs=1e-3)
    assert face_geometry(scene, "cube", "front", width=2.5).width == 2.5


# ------------------------------------------------------------------ the plugin


def _ctx(tmp_path, name="dc-test"):
    log = logging.getLogger(f"tsunamicase.test.{name}")
    log.setLevel(logging.INFO)
    return RunContext(out_dir=tmp_path, log=log)


def test_plugin_on_synthetic_fluid_dataset(tmp_path, caplog):
    scene = make_scene(case_raw())
    ctx = _ctx(tmp_path)
    with caplog.at_level(logging.WARNING, logger=ctx.log.name):
        out = DesignCodesPlugin().run(scene, frozenset({"reference.design_codes"}), {"sph": fluid_dataset(scene)}, ctx)
    assert out.attrs["plugin"] == "design_codes" and out.attrs["status"] == "completed"
    assert out.attrs["gauge"] == "G_near" and out.attrs["velocity_probe"] == "V_near"
    assert "2 x the travel time" in out.attrs["extraction_method"]
    assert list(out["code"].values) == ["cch", "fujima"]
    # bore: h_j = 0.2 m, v_j = 2.0 m/s, d_s = 0 (dry bed: block water, still level = tank floor)
    assert float(out["h_j"]) == pytest.approx(0.2) and float(out["v_j"]) == pytest.approx(2.0)
    assert float(out["d_s"]) == 0.0
    # CCH: 4.5 rho g h^2 = 4.5 * 1000 * 9.81 * 0.2^2 = 1765.8 N/m
    # Fujima: 1.3 rho h v^2 = 1.3 * 1000 * 0.2 * 2^2 = 1040 N/m
    cch, fuj = 4.5 * 1000 * 9.81 * 0.04, 1.3 * 1000 * 0.2 * 4.0
    assert out["design_force"].values == pytest.approx([cch, fuj])
    assert out["design_force_per_width"].values == pytest.approx([cch, fuj])  # b = 1 m in 2-D
    assert out["design_force"].attrs["units"] == "N m-1"
    assert float(out["force_peak"]) == pytest.approx(1500.0) and float(out["force_peak_time"]) == pytest.approx(1.6)
    assert out["ratio_simulated_to_code"].values == pytest.approx([1500 / cch, 1500 / fuj])
    assert list(out["surface"].values) == ["wall.front"] and out["force"].shape == (T.size, 1)
    # CCH wants a wall >= 3 h = 0.6 m; this one is 0.5 m: warned, recorded, logged
    assert list(out["in_range"].values) == [0, 1]
    assert "3h" in str(out["range_warnings"].values[0]) or "3 h" in str(out["range_warnings"].values[0])
    warns = json.loads(out.attrs["warnings"])
    assert any(w.startswith("cch:") for w in warns)
    assert any("cch:" in r.getMessage() for r in caplog.records)
    for name, v in out.variables.items():
        assert "units" in v.attrs and "long_name" in v.attrs, name
    assert (tmp_path / "figures" / "design_codes.png").stat().st_size > 10_000
    # round trip through netCDF and the compare table
    write_dataset(out, tmp_path / "design_codes.nc")
    rows = design_code_rows(tmp_path)
    assert rows == design_code_table(read_dataset(tmp_path / "design_codes.nc"))
    assert [r["code"] for r in rows] == ["cch", "fujima"]
    assert rows[0]["force"] == pytest.approx(cch) and rows[1]["ratio"] == pytest.approx(1500 / fuj)
    assert rows[0]["in_range"] is False and rows[1]["in_range"] is True
    assert rows[0]["force_units"] == "N m-1" and "3" in rows[0]["warnings"]
    assert design_code_rows(tmp_path / "missing") == []


def test_plugin_named_instruments_and_width(tmp_path):
    scene = make_scene(case_raw(codes=["usace"], structure="wall", face="front", gauge="G_near",
                                velocity_probe="V_near", width=2.0))
    out = DesignCodesPlugin().run(scene, frozenset({"reference.design_codes"}), {"sph": fluid_dataset(scene)},
                                  _ctx(tmp_path, "named"))
    # USACE 4.5 rho g h^2 per metre = 1765.8 N/m, x b = 2 m -> 3531.6 N (units stay those of 2-D: per metre)
    assert float(out["design_force_per_width"].sel(code="usace")) == pytest.approx(1765.8)
    assert float(out["design_force"].sel(code="usace")) == pytest.approx(3531.6)
    assert float(out["loaded_width"]) == 2.0


def test_plugin_without_face_force_warns_and_gives_nan_ratio(tmp_path):
    raw = case_raw()
    raw["requests"].pop("force")
    scene = make_scene(raw)
    ds = fluid_dataset(make_scene(case_raw())).drop_vars(["force", "surface"])
    out = DesignCodesPlugin().run(scene, frozenset({"reference.design_codes"}), {"sph": ds}, _ctx(tmp_path, "nof"))
    assert np.all(np.isnan(out["ratio_simulated_to_code"].values))
    assert any("no force on wall.front" in w for w in json.loads(out.attrs["warnings"]))
    assert "sqrt(g h_b)" in out.attrs["window_rule"]


def test_plugin_no_bore_is_a_plugin_error(tmp_path):
    scene = make_scene(case_raw())
    ds = fluid_dataset(scene)
    ds["elevation"][:] = 0.0
    with pytest.raises(PluginError, match="never rose"):
        DesignCodesPlugin().run(scene, frozenset({"reference.design_codes"}), {"sph": ds}, _ctx(tmp_path, "nob"))


def test_plugin_3d_prefers_the_gauge_in_front_and_uses_the_face_width(tmp_path):
    raw = {
        "schema_version": 1, "name": "dc3", "dimension": 3, "resolution": {"dp": 0.05},
        "time": {"end": 4.0, "output_interval": 0.01},
        "domain": {"tank": {"min": [0, 0, 0], "max": [3, 1, 1]}},
        "water": [{"block": {"min": [0, 0, 0], "max": [0.5, 1, 0.5]}}],
        "structures": [{"name": "cube", "box": {"center": [2.0, 0.5, 0.0], "size": [0.6, 0.4, 0.8]}}],
        "requests": {
            # cube front at x = 1.7 m spans y = 0.3..0.7 m: G_in (0.4 m upstream, in front) wins over
            # G_side (0.2 m upstream but 0.25 m to the side)
            "elevation": [{"name": "G_side", "x": 1.5, "y": 0.05}, {"name": "G_in", "x": 1.3, "y": 0.5}],
            "velocity": [{"name": "V_in", "at": [1.3, 0.5, 0.05]}],
            "force": [{"structure": "cube", "faces": ["front"]}],
            "design_codes": ["fujima"],
        },
    }
    scene = make_scene(raw)
    vel = np.zeros((T.size, 1, 3))
    vel[:, 0, 0] = incident_velocity(T)
    vel[:, 0, 1] = 0.3
    elev = np.zeros((T.size, 2))
    elev[:, 1] = incident_rise(T)
    ds = xr.Dataset(
        {"elevation": variable("elevation", elev, 3, still_water_level=0.0),
         "gauge_position": variable("gauge_position", scene.gauges.position, 3),
         "velocity": variable("velocity", vel, 3),
         "vprobe_position": variable("vprobe_position", scene.vprobe_position, 3),
         "force": variable("force", face_force(T)[:, None] * 0.4, 3)},
        coords={"time": T, "gauge": scene.gauges.names, "vprobe": scene.vprobe_names, "axis": scene.axes,
                "haxis": ["x", "y"], "surface": ["cube.front"]})
    out = DesignCodesPlugin().run(scene, frozenset({"reference.design_codes"}), {"sph": ds}, _ctx(tmp_path, "3d"))
    assert out.attrs["gauge"] == "G_in" and out.attrs["gauge_upstream_distance"] == pytest.approx(0.4)
    # b = 0.32 m2 / 0.8 m = 0.4 m; Fujima 1.3 * 1000 * 0.2 * 2.0^2 = 1040 N/m (the y velocity is ignored)
    assert float(out["loaded_width"]) == pytest.approx(0.4)
    assert float(out["design_force_per_width"][0]) == pytest.approx(1040.0)
    assert float(out["design_force"][0]) == pytest.approx(416.0) and out["design_force"].attrs["units"] == "N"
    assert float(out["ratio_simulated_to_code"][0]) == pytest.approx(600.0 / 416.0)


# ------------------------------------------------------------------ the planner


def test_plan_with_design_codes_has_the_step_after_sph():
    plan = make_plan(load_text(yaml.safe_dump(case_raw())).spec)
    assert [s.plugin for s in plan.steps] == ["sph", "design_codes"]
    assert plan.step("design_codes").inputs == ["sph"]
    assert "reference.design_codes" in plan.effect_names


def test_plan_without_design_codes_has_no_step():
    raw = case_raw()
    raw["requests"].pop("design_codes")
    plan = make_plan(load_text(yaml.safe_dump(raw)).spec)
    assert [s.plugin for s in plan.steps] == ["sph"]
    assert "reference.design_codes" not in plan.effect_names


# ------------------------------------------------------------------ end to end through the runner

E2E_CASE = """
schema_version: 1
name: dc_e2e
dimension: 2
resolution: {dp: 0.02}
time: {end: 0.45, output_interval: 0.01}
domain: {tank: {min: [0.0, 0.0], max: [1.0, 0.4]}}
water:
  - block: {min: [0.0, 0.0], max: [0.3, 0.2]}
structures:
  - name: wall
    wall: {x: 0.8, thickness: 0.2, height: 0.3}
requests:
  elevation: [{name: G1, x: 0.65}]
  velocity: [{name: V1, at: [0.65, 0.02]}]
  force: [{structure: wall, faces: [front]}]
  design_codes: [cch, fujima]
"""


@pytest.mark.slow
def test_run_case_writes_design_codes(tmp_path):
    from tsunamicase.runner import run_case

    outcome = run_case(load_text(E2E_CASE), tmp_path / "run", quiet=True, progress=False)
    assert outcome.exit_code == 0, outcome.messages
    assert [s.plugin for s in outcome.plan.steps] == ["sph", "design_codes"]
    ds = read_dataset(tmp_path / "run" / "design_codes.nc")
    assert ds.attrs["status"] == "completed" and ds.attrs["case_name"] == "dc_e2e"
    assert list(ds["code"].values) == ["cch", "fujima"]
    assert np.all(np.isfinite(ds["design_force"].values)) and np.all(ds["design_force"].values > 0)
    # a dam-break surge of a 0.2 m column: a few centimetres deep, 1-3 m/s
    assert 0.01 < float(ds["h_j"]) < 0.2 and 0.3 < float(ds["v_j"]) < 4.0
    assert np.isfinite(ds["ratio_simulated_to_code"].values).all()
    assert (tmp_path / "run" / "figures" / "design_codes.png").is_file()
    rows = design_code_rows(tmp_path / "run")
    assert [r["code"] for r in rows] == ["cch", "fujima"]
