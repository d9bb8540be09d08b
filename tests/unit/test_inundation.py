"""Gauges on land: ``inundation_depth`` is the water depth above the local ground and reads 0 when
dry, where ``elevation`` (above still water) reads the ground itself (issue 30)."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from tsunamicase.caseio import load_text
from tsunamicase.results import add_inundation
from tsunamicase.runner import run_case

CASE = """
schema_version: 1
name: land_gauge
dimension: 2
resolution: {dp: 0.02}
time: {end: 0.1, output_interval: 0.05}
domain: {tank: {min: [0.0, 0.0], max: [2.0, 0.6]}}
bathymetry: {profile: [[0.0, 0.0], [1.0, 0.0], [1.5, 0.3], [2.0, 0.3]]}
water:
  - still: {level: 0.2}
requests:
  elevation:
    - {name: sea, x: 0.5}
    - {name: land, x: 1.8}
"""


def test_synthetic_dataset():
    ds = xr.Dataset({"elevation": (("time", "gauge"), np.array([[0.0, 0.1], [0.05, 0.13], [np.nan, 0.1]]))},
                    coords={"time": [0.0, 1.0, 2.0], "gauge": ["sea", "land"]}, attrs={"dimension": 2})
    out = add_inundation(ds, ground=[0.0, 0.3], still_level=0.2)
    d = out["inundation_depth"].values
    np.testing.assert_allclose(d[:, 0][:2], [0.2, 0.25])
    assert np.isnan(d[2, 0])  # unknown stays unknown
    np.testing.assert_allclose(d[:, 1], [0.0, 0.03, 0.0], atol=1e-12)  # dry, 3 cm of water, dry
    assert out["inundation_depth"].attrs["units"] == "m"


@pytest.mark.validation  # a scene of its own: 21 s of compiling on a fresh clone
def test_sph_gauge_on_dry_land_reads_zero(tmp_path):
    out = run_case(load_text(CASE), tmp_path / "run", quiet=True, progress=False)
    assert out.exit_code == 0
    ds = xr.open_dataset(tmp_path / "run" / "sph.nc")
    land = ds.inundation_depth.sel(gauge="land").values
    sea = ds.inundation_depth.sel(gauge="sea").values
    assert np.all(land == 0.0), land
    # the elevation of a dry gauge on land is the ground above still water: why the depth is needed
    np.testing.assert_allclose(ds.elevation.sel(gauge="land").values, 0.1, atol=1e-9)
    np.testing.assert_allclose(sea, 0.2, atol=0.5 * 0.02)  # still water 0.2 m deep, within dp/2
    assert float(ds.gauge_ground.sel(gauge="land")) == pytest.approx(0.3)
