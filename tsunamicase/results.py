"""Results conventions: variable names and units, netCDF I/O, the run-directory layout.

Every plugin writes the same names for the same things (see ``VARIABLES``) so that
``compare`` needs no special cases. Attributes are netCDF-safe: no bool, dict or
None (flags become integers, dicts become JSON text, None is dropped).
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

# name -> (dims, units, long_name)
VARIABLES: dict[str, tuple[tuple[str, ...], str, str]] = {
    "pressure": (("time", "probe"), "Pa", "gauge pressure at probes"),
    "probe_position": (("probe", "axis"), "m", "probe position"),
    "probe_normal": (("probe", "axis"), "1", "unit normal of the face at the probe, into the fluid"),
    "probe_tributary": (("probe",), "m2", "tributary area of a panel probe (m per metre of width in 2-D)"),
    "probe_surface": (("probe",), "1", "face the probe belongs to ('structure.face', empty for points)"),
    "sensor_pressure": (("sensor_time", "sensor"), "Pa", "gauge pressure read by sensors: averaged over the "
                        "sensor's face and over the sampling interval ending at each sample"),
    "sensor_diameter": (("sensor",), "m", "diameter of the sensor's face (a segment across the wall in 2-D)"),
    "sensor_position": (("sensor", "axis"), "m", "centre of the sensor's face"),
    "elevation": (("time", "gauge"), "m", "free-surface elevation above still water"),
    "inundation_depth": (("time", "gauge"), "m", "water depth above the local ground at the gauge, 0 when dry"),
    "gauge_ground": (("gauge",), "m", "elevation of the ground (bed) under the gauge"),
    "gauge_position": (("gauge", "haxis"), "m", "horizontal position of the gauge line"),
    "runup": (("time", "runup_line"), "m", "run-up: the top of the water standing up the face above still "
              "water, NaN where the line is dry"),
    "runup_max": (("runup_line",), "m", "the highest run-up over the run"),
    "runup_max_time": (("runup_line",), "s", "when the run-up was highest"),
    "runup_position": (("runup_line", "axis"), "m", "the foot of the run-up line on the face"),
    "velocity": (("time", "vprobe", "axis"), "m s-1", "fluid velocity at probes"),
    "vprobe_position": (("vprobe", "axis"), "m", "velocity probe position"),
    "force": (("time", "surface"), "N", "force on the face along its inward normal, sum of p*A"),
    "displacement": (("time", "node", "axis"), "m", "nodal displacement"),
    "stress_max_principal": (("time", "element"), "Pa", "maximum principal stress"),
    "frequency": (("mode",), "Hz", "natural frequency"),
    "front_position": (("time",), "m", "surge-front position along the requested axis"),
    "mass": (("time",), "kg", "fluid mass"),
    "kinetic_energy": (("time",), "J", "fluid kinetic energy"),
    "potential_energy": (("time",), "J", "fluid potential energy relative to z = 0"),
    "energy_total": (("time",), "J", "fluid kinetic plus potential energy (relative to z = 0)"),
    "work_boundaries": (("time",), "J", "work done on the fluid by the moving boundaries (a wave paddle) since t = 0"),
    "density_deviation_max": (("time",), "1", "max abs(rho/rho0 - 1) over fluid particles"),
    "n_outside": (("time",), "1", "fluid particles outside the domain"),
    "n_through_walls": (("time",), "1", "fluid particles past a tank wall or the floor by more than dp/2 (behind "
                        "the first boundary layer); splash above the open roof not counted"),
    "dt": (("time",), "s", "time step in use at each output"),
}

PER_METRE_2D = {"force": "N m-1", "mass": "kg m-1", "kinetic_energy": "J m-1", "potential_energy": "J m-1",
                "energy_total": "J m-1", "work_boundaries": "J m-1",
                "probe_tributary": "m"}


def units_for(name: str, dim: int) -> str:
    if dim == 2 and name in PER_METRE_2D:
        return PER_METRE_2D[name]
    return VARIABLES[name][1]


def variable(name: str, data, dim: int, dims: tuple[str, ...] | None = None, **attrs) -> xr.Variable:
    """An xarray Variable with the contract's dims, units and long_name."""
    cdims, _, long_name = VARIABLES[name]
    a = {"units": units_for(name, dim), "long_name": long_name}
    a.update(attrs)
    return xr.Variable(dims or cdims, np.asarray(data), attrs=a)


def sensor_variables(names, times, values, rate: float, diameter, position, dim: int) -> tuple[dict, dict]:
    """(coords, data_vars) of the sensors' readings: ``values`` (T, S) at ``times`` (T,) on the axis
    ``sensor_time``, the same for every plugin that reads sensors (tsunamicase/sensors.py)."""
    coords = {"sensor": ("sensor", list(names)),
              "sensor_time": ("sensor_time", np.asarray(times, float),
                              {"units": "s", "long_name": "time of the sensors' samples"})}
    data_vars = {
        "sensor_pressure": variable("sensor_pressure", np.asarray(values, float).reshape(-1, len(names)), dim,
                                    sampling_rate_hz=rate),
        "sensor_diameter": variable("sensor_diameter", np.asarray(diameter, float), dim),
        "sensor_position": variable("sensor_position", np.asarray(position, float), dim)}
    return coords, data_vars


def clean_attrs(attrs: dict) -> dict:
    out = {}
    for k, v in attrs.items():
        if v is None:
            continue
        if isinstance(v, bool):
            v = int(v)
        elif isinstance(v, (dict, list, tuple)) and not (isinstance(v, (list, tuple)) and v and all(
                isinstance(x, (int, float)) and not isinstance(x, bool) for x in v)):
            v = json.dumps(v)
        elif isinstance(v, Path):
            v = str(v)
        elif isinstance(v, np.generic):
            v = v.item()
        out[k] = v
    return out


def write_dataset(ds: xr.Dataset, path: Path) -> None:
    """Write atomically (temp file + rename) so a kill never leaves half a file."""
    ds = ds.copy()
    ds.attrs = clean_attrs(ds.attrs)
    for v in ds.variables.values():
        v.attrs = clean_attrs(v.attrs)
        if v.dtype == object:
            v.encoding.pop("dtype", None)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
    os.close(fd)
    try:
        ds.to_netcdf(tmp, engine="netcdf4")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def read_dataset(path: Path) -> xr.Dataset:
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return ds.load()


@dataclass
class RunDir:
    root: Path

    @property
    def case_yaml(self) -> Path:
        return self.root / "case.yaml"

    @property
    def plan_json(self) -> Path:
        return self.root / "plan.json"

    @property
    def log(self) -> Path:
        return self.root / "log.txt"

    @property
    def checkpoint(self) -> Path:
        return self.root / "checkpoint"

    @property
    def snapshots(self) -> Path:
        return self.root / "snapshots"

    @property
    def figures(self) -> Path:
        return self.root / "figures"

    def result(self, plugin: str) -> Path:
        return self.root / f"{plugin}.nc"

    def results(self) -> dict[str, Path]:
        return {p.stem: p for p in sorted(self.root.glob("*.nc"))}

    def write_text(self, path: Path, text: str) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(path.suffix + ".tmp")
        tmp.write_text(text)
        os.replace(tmp, path)

    def write_json(self, path: Path, data) -> None:
        self.write_text(path, json.dumps(data, indent=2) + "\n")


def add_inundation(ds: xr.Dataset, ground, still_level: float) -> xr.Dataset:
    """``inundation_depth(time, gauge)`` from ``elevation`` (above still water): the water depth above
    the ground at each gauge, 0 where the gauge is dry (on land, where ``elevation`` reads the ground
    above still water). Plugin-agnostic: every plugin's gauges report the surface the same way (a
    cell-based plugin's to within its cell: its column starts at the lowest wet cell's face)."""
    if "elevation" not in ds or "gauge" not in ds["elevation"].dims:
        return ds
    ground = np.asarray(ground, float)
    depth = ds["elevation"].values + float(still_level) - ground[None, :]
    depth = np.where(np.isnan(depth), np.nan, np.maximum(depth, 0.0))
    dim = int(ds.attrs.get("dimension", 2))
    ds = ds.copy()
    ds["inundation_depth"] = variable("inundation_depth", depth, dim)
    ds["gauge_ground"] = variable("gauge_ground", ground, dim)
    return ds

