"""FEMPlugin.run on small fake scenes: the results contract, coupling to fluid data, statuses."""

import logging
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import xarray as xr
from pydantic import ValidationError

from tsunamicase.geometry import quad_face, segment_face
from tsunamicase.plugin_api import RunContext
from tsunamicase.results import read_dataset, write_dataset
from tsunamicase_fem.options import FemOptions, Response
from tsunamicase_fem.plugin import FEMPlugin

STEEL = {"steel": {"E": 180e9, "nu": 0.3, "rho": 7850.0}}
TIMBER = {"fir": {"E": 7.0e9, "nu": 0.22, "rho": 530.0}, "ply": {"E": 7.7e9, "nu": 0.22, "rho": 750.0}}


def _plate(**kw):
    base = dict(model="plate", plate={"width": 0.4, "height": 0.3, "thickness": 0.004, "material": "steel"},
                materials=STEEL, mesh={"size": 0.1}, supports=[{"where": "bottom", "kind": "fixed"}])
    base.update(kw)
    return Response(**base)


def _scene(resp, dim=3, faces=None, t_end=0.02, out=0.002, name="s"):
    st = SimpleNamespace(name=name, response=resp, faces=faces or {})
    return SimpleNamespace(structures=[st], dim=dim, t_end=t_end, output_interval=out,
                           case=SimpleNamespace(base_dir=Path(".")))


def _ctx(tmp_path, **opts):
    return RunContext(out_dir=tmp_path, options=FemOptions(**opts).model_dump(), log=logging.getLogger("t"))


def _check_contract(ds):
    for name, v in ds.variables.items():
        if name in ds.dims:
            continue
        assert "units" in v.attrs and "long_name" in v.attrs, name
    for k in ("plugin", "plugin_version", "n_elements", "n_steps", "wall_time_s", "status"):
        assert k in ds.attrs, k
    assert ds.attrs["plugin"] == "fem"


def test_modes_only(tmp_path):
    ds = FEMPlugin().run(_scene(_plate(modes=3, load={"source": "none"})), frozenset({"structure.modes"}), {},
                         _ctx(tmp_path))
    _check_contract(ds)
    assert ds["frequency"].shape == (3,) and np.all(np.diff(ds["frequency"].values) > 0)
    assert "displacement" not in ds and ds.attrs["status"] == "completed"
    write_dataset(ds, tmp_path / "fem.nc")
    back = read_dataset(tmp_path / "fem.nc")
    assert np.allclose(back["frequency"], ds["frequency"])


def test_step_load_transient_contract_and_equilibrium(tmp_path):
    resp = _plate(load={"source": "step", "pressure": 500.0}, damping={"ratio": 0.05})
    ds = FEMPlugin().run(_scene(resp, t_end=0.05), frozenset({"structure.response"}), {}, _ctx(tmp_path))
    _check_contract(ds)
    nt = ds.sizes["time"]
    assert ds["displacement"].dims == ("time", "node", "axis") and nt == 26
    assert ds["stress_max_principal"].dims == ("time", "element")
    assert ds["stress_top"].dims == ("time", "element", "component")
    F = ds["applied_force"].values
    assert np.allclose(F[:, 0], 500.0 * 0.4 * 0.3)          # pressure pushes along +x (into the plate)
    assert ds.attrs["n_steps"] > 0 and ds.attrs["peak_displacement"] > 0
    write_dataset(ds, tmp_path / "fem.nc")


def test_interrupted_returns_what_it_has(tmp_path):
    ctx = _ctx(tmp_path)
    ctx.request_stop()
    ds = FEMPlugin().run(_scene(_plate(load={"source": "step", "pressure": 1.0})), frozenset({"structure.response"}),
                         {}, ctx)
    assert ds.attrs["status"] == "interrupted" and ds.sizes["time"] == 2


def test_fluid_2d_pressures_load_a_stud_wall(tmp_path):
    """A 2-D wall face (per metre of width): the applied force is sum(p l) x the FE width."""
    resp = Response(model="stud_wall", stud_wall={"width": 0.84, "height": 0.6,
                                                  "studs": {"spacing": 0.42, "material": "fir"},
                                                  "sheathing": {"material": "ply"}, "rails": [0.0, 0.6]},
                    materials=TIMBER, mesh={"size": 0.1}, faces=["front"], load={"source": "fluid", "layers": 3},
                    duration=0.004)
    face = segment_face("front", [2.0, 0.0], [2.0, 0.6], [-1.0, 0.0])
    z = (np.arange(12) + 0.5) * 0.05
    t = np.linspace(0, 0.004, 5)
    p = 1e4 * (1 + t[:, None] * 100) * np.exp(-z[None])
    fluid = xr.Dataset(
        {"pressure": (("time", "probe"), p), "probe_position": (("probe", "axis"), np.c_[np.full(12, 2.0), z]),
         "probe_tributary": (("probe",), np.full(12, 0.05)),
         "probe_normal": (("probe", "axis"), np.tile([-1.0, 0], (12, 1))),
         "probe_surface": (("probe",), np.array(["w.front"] * 12))},
        coords={"time": t, "axis": ["x", "z"]})
    ds = FEMPlugin().run(_scene(resp, dim=2, faces={"front": face}, name="w", out=0.001),
                         frozenset({"structure.response"}), {"sph": fluid}, _ctx(tmp_path, power_iterations=50))
    _check_contract(ds)
    expect = (p * 0.05).sum(axis=1) * 0.84
    got = ds["applied_force"].values[:, 0]
    assert np.allclose(got, np.interp(ds["time"].values, t, expect), rtol=1e-10)
    assert set(ds["element_group"].values) == {"sheathing", "stud", "rail"}


def test_fluid_3d_froude_scaled_and_quasi_static(tmp_path):
    resp = _plate(plate={"width": 0.6, "height": 0.6, "thickness": 0.004, "material": "steel"}, faces=["front"],
                  load={"source": "fluid", "scale": 3.0}, duration=0.003,
                  quasi_static={"bore_heights": [0.1]})
    face = quad_face("front", [1.0, 0.0, 0.0], [0, 0.2, 0], [0, 0, 0.2], [-1.0, 0, 0])
    y, z = np.meshgrid((np.arange(4) + 0.5) * 0.05, (np.arange(4) + 0.5) * 0.05, indexing="ij")
    pos = np.c_[np.full(16, 1.0), y.ravel(), z.ravel()]
    t = np.linspace(0, 0.002, 3)
    p = np.outer(1 + t, np.linspace(1e3, 2e3, 16))
    fluid = xr.Dataset(
        {"pressure": (("time", "probe"), p), "probe_position": (("probe", "axis"), pos),
         "probe_tributary": (("probe",), np.full(16, 0.0025)),
         "probe_normal": (("probe", "axis"), np.tile([-1.0, 0, 0], (16, 1))),
         "probe_surface": (("probe",), np.array(["s.front"] * 16))},
        coords={"time": t, "axis": ["x", "y", "z"]})
    ds = FEMPlugin().run(_scene(resp, faces={"front": face}, out=0.001), frozenset({"structure.response"}),
                         {"sph": fluid}, _ctx(tmp_path, power_iterations=30))
    # Froude: forces x 27, times x sqrt(3)
    F0 = (p[0] * 0.0025).sum() * 27
    assert np.isclose(ds["applied_force"].values[0, 0], F0, rtol=1e-10)
    assert np.isclose(ds.attrs["duration"], 0.003)
    assert ds["static_displacement"].dims == ("load_case", "node", "axis")
    assert np.isclose(ds["static_applied_force"].values[0, 0], 4.5 * 1000 * 9.81 * 0.01 * 0.6, rtol=1e-9)
    write_dataset(ds, tmp_path / "fem.nc")


def test_schema_rejects_incomplete_responses():
    with pytest.raises(ValidationError, match="needs the 'plate' block"):
        Response(model="plate", materials=STEEL, mesh={"size": 0.1}, load={"source": "none"})
    with pytest.raises(ValidationError, match="needs 'path'"):
        _plate(load={"source": "file"})
    with pytest.raises(ValidationError, match="needs 'faces'"):
        _plate(load={"source": "fluid"})
    with pytest.raises(ValidationError):
        _plate(materials={"steel": {"E": 1e9, "rho": 1.0}})
    with pytest.raises(ValidationError):
        FemOptions(dt=-1.0)
    r = _plate(faces=["front"], modes=2)
    assert r.needs_fluid() and r.wants_modes() and r.loaded_faces() == ["front"]


def test_file_source_selects_a_structure_and_applies_the_force(tmp_path):
    """A results file with the cube's front and a tank wall: 'surface: cube' takes the cube's faces."""
    y, z = np.meshgrid((np.arange(4) + 0.5) * 0.1, (np.arange(3) + 0.5) * 0.1, indexing="ij")
    pos = np.c_[np.full(12, 2.0), y.ravel(), z.ravel()]
    pos = np.vstack([pos, [[5.0, 0.2, 0.1]]])
    t = np.array([0.0, 0.01])
    p = np.vstack([np.full(13, 100.0), np.full(13, 300.0)])
    surf = np.array(["cube.front"] * 12 + ["tank.xmax"])
    normal = np.vstack([np.tile([-1.0, 0, 0], (12, 1)), [[-1.0, 0, 0]]])
    ds_in = xr.Dataset({"pressure": (("time", "probe"), p), "probe_position": (("probe", "axis"), pos),
                        "probe_tributary": (("probe",), np.full(13, 0.01)),
                        "probe_normal": (("probe", "axis"), normal), "probe_surface": (("probe",), surf)},
                       coords={"time": t, "axis": ["x", "y", "z"]})
    path = tmp_path / "sph.nc"
    write_dataset(ds_in, path)
    resp = _plate(plate={"width": 0.4, "height": 0.3, "thickness": 0.004, "material": "steel"},
                  load={"source": "file", "path": str(path), "surface": "cube"})
    ds = FEMPlugin().run(_scene(resp, out=0.005, t_end=1.0), frozenset({"structure.response"}), {},
                         _ctx(tmp_path, power_iterations=20))
    assert np.isclose(ds.attrs["duration"], 0.01)                    # the file's length
    assert np.allclose(ds["applied_force"].values[:, 0], [12 * 0.01 * 100, 12 * 0.01 * 200, 12 * 0.01 * 300])
