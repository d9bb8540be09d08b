"""The OpenFOAM parser on recorded output (tests/data/openfoam/wallbed, see record.py there).

The recording is a real interFoam run of tests/data/openfoam/wallbed.yaml (564 cells,
castellated mesh, 85 steps): patchProbes on the tank wall and on a structure face,
interior probes, two gauges, a surge front and two forces objects.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

from tsunamicase.caseio import load_case
from tsunamicase.results import VARIABLES
from tsunamicase.scene import resolve
from tsunamicase_openfoam.caseinfo import CaseInfo
from tsunamicase_openfoam.parser import output_times, parse_case, read_series

DATA = Path(__file__).resolve().parents[1] / "data" / "openfoam"
REC = DATA / "wallbed"


@pytest.fixture(scope="module")
def ds():
    return parse_case(REC)


@pytest.fixture(scope="module")
def scene():
    return resolve(load_case(DATA / "wallbed.yaml"))


def test_contract_names_and_units(ds, scene):
    for name in ("pressure", "probe_position", "probe_normal", "probe_tributary", "probe_surface", "elevation",
                 "force", "front_position", "dt"):
        assert name in ds, name
        assert ds[name].dims == VARIABLES[name][0], name
        assert "units" in ds[name].attrs and "long_name" in ds[name].attrs
    assert ds["force"].attrs["units"] == "N m-1"  # 2-D: per metre of width
    assert list(ds.probe.values) == scene.probes.names
    assert list(ds.gauge.values) == scene.gauges.names
    assert list(ds.surface.values) == list(scene.surfaces)
    assert np.allclose(ds.probe_position.values, scene.probes.position)
    assert np.allclose(ds.probe_normal.values, scene.probes.normal)
    assert np.allclose(ds.probe_tributary.values, scene.probes.weight)


def test_attributes(ds):
    assert ds.attrs["n_cells"] == 564
    assert ds.attrs["n_steps"] == int((REC / "n_steps.txt").read_text())
    assert ds.attrs["status"] == "completed"
    assert ds.attrs["mesh"] == "castellated"


def test_resampled_on_output_times(ds):
    assert np.allclose(ds.time.values, np.arange(41) * 0.01)
    assert np.isfinite(ds.pressure.values).all()


def test_initial_state(ds):
    # gauge G1 stands in the 0.5 m column; G2 on dry bed at z = 0.1 (still level 0: blocks only)
    assert ds.elevation.sel(gauge="G1").values[0] == pytest.approx(0.5, abs=1e-6)
    assert ds.elevation.sel(gauge="G2").values[0] == pytest.approx(0.1, abs=1e-6)
    # dry wall probe reads ~0 gauge pressure (no air weight)
    assert abs(ds.pressure.sel(probe="W1").values[0]) < 5.0
    # the front starts at the column's face and only advances
    f = ds.front_position.values
    assert f[0] == pytest.approx(0.6)
    assert np.all(np.diff(f) >= 0) and f[-1] > 1.0


def test_force_object_equals_panel_sum(ds):
    """The forces object (plus the air-weight correction) equals sum(p_i w_i) of the panels on the face."""
    surf = ds.probe_surface.values
    for label in ("wall.front", "tank.xmin"):
        m = surf == label
        panels = ds.pressure.values[:, m] @ ds.probe_tributary.values[m]
        fo = ds.force.sel(surface=label).values
        assert np.allclose(fo, panels, rtol=1e-5, atol=1e-3), label


def test_point_probe_interpolated_between_faces(ds):
    """W1 at z = 0.3 lies between the wall-face centres 0.275 and 0.325: their mean."""
    info = CaseInfo.load(REC)
    w1 = next(p for p in info.probes if p["name"] == "W1")
    assert [s[2] for s in w1["samples"]] == pytest.approx([0.5, 0.5])
    assert sorted(loc[2] for loc in w1["sampled"]) == pytest.approx([0.275, 0.325])
    assert np.allclose(ds.probe_sampled_position.sel(probe="W1").values, [1.7, 0.3])


def test_series_reader_merges_restarts(tmp_path):
    d0 = tmp_path / "postProcessing" / "pressure_x" / "0"
    d1 = tmp_path / "postProcessing" / "pressure_x" / "0.2"
    d0.mkdir(parents=True)
    d1.mkdir(parents=True)
    (d0 / "p").write_text("# Probe 0 (0 0 0)\n# Time p\n0.1 1.0\n0.2 2.0\n0.3 3.0\n0.4 4")  # cut by a kill
    (d1 / "p").write_text("# Time p\n0.3 30.0\n0.4 40.0\n")
    t, v = read_series(tmp_path, "pressure_x", "p")
    assert np.allclose(t, [0.1, 0.2, 0.3, 0.4])
    assert np.allclose(v[:, 0], [1.0, 2.0, 30.0, 40.0])


def test_interrupted_case_stops_at_the_last_time(tmp_path):
    """A run stopped early: the output times end at the last time written."""
    case = tmp_path / "case"
    shutil.copytree(REC, case)
    for f in (case / "postProcessing").rglob("*"):
        if f.is_file() and f.name in ("p", "alpha.water", "force.dat"):
            lines = f.read_text().splitlines()
            keep = [ln for ln in lines if ln.startswith("#") or float(ln.split()[0]) <= 0.2]
            f.write_text("\n".join(keep) + "\n")
    d = parse_case(case, status="interrupted")
    assert d.attrs["status"] == "interrupted"
    assert d.time.values[-1] <= 0.2 + 1e-12 and d.time.values[-1] >= 0.19


def test_output_times():
    assert np.allclose(output_times(1.0, 0.25), [0, 0.25, 0.5, 0.75, 1.0])
    assert np.allclose(output_times(1.0, 0.3), [0, 0.3, 0.6, 0.9])
    assert np.allclose(output_times(1.0, 0.25, t_last=0.6), [0, 0.25, 0.5])
