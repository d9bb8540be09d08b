"""netCDF round trip keeps units and attributes; attribute cleaning."""

from __future__ import annotations

import numpy as np
import xarray as xr

from tsunamicase.results import clean_attrs, read_dataset, variable, write_dataset


def test_netcdf_round_trip_keeps_units(tmp_path):
    ds = xr.Dataset({"pressure": variable("pressure", np.arange(6.0).reshape(3, 2), 2),
                     "force": variable("force", np.ones((3, 1)), 2)},
                    coords={"time": ("time", [0.0, 0.1, 0.2], {"units": "s"}), "probe": ["P1", "P2"],
                            "surface": ["tank.xmax"]},
                    attrs={"plugin": "sph", "status": "completed", "flag": True, "none": None, "d": {"a": 1}})
    write_dataset(ds, tmp_path / "x.nc")
    back = read_dataset(tmp_path / "x.nc")
    assert back["pressure"].attrs["units"] == "Pa"
    assert back["force"].attrs["units"] == "N m-1"  # per metre in 2-D
    assert back["pressure"].attrs["long_name"]
    assert back.attrs["flag"] == 1 and "none" not in back.attrs and back.attrs["d"] == '{"a": 1}'
    np.testing.assert_array_equal(back["pressure"].values, ds["pressure"].values)
    assert list(back["probe"].values) == ["P1", "P2"]


def test_clean_attrs_numbers_kept():
    assert clean_attrs({"a": [1.0, 2.0], "b": np.float64(2.5)}) == {"a": [1.0, 2.0], "b": 2.5}
