"""The SPH results as an xarray Dataset per the results contract, and VTK snapshots."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from tsunamicase.results import sensor_variables, variable
from tsunamicase.vtk_series import title


def build_dataset(scene, series: dict[str, list], attrs: dict, runup=None) -> xr.Dataset:
    """The run's dataset from its output series; ``runup`` the resolved run-up lines (runup.Lines)."""
    dim = scene.dim
    t = np.asarray(series.get("time", []), float)
    data_vars = {}
    coords = {"time": ("time", t, {"units": "s", "long_name": "time"}), "axis": scene.axes}

    def stack(name, shape_tail):
        vals = series.get(name, [])
        return np.asarray(vals, float).reshape((len(t),) + shape_tail)

    if "pressure" in series:
        pr = scene.probes
        coords["probe"] = list(pr.names)
        data_vars["pressure"] = variable("pressure", stack("pressure", (len(pr.names),)), dim)
        data_vars["probe_position"] = variable("probe_position", pr.position, dim)
        data_vars["probe_normal"] = variable("probe_normal", pr.normal, dim)
        data_vars["probe_tributary"] = variable("probe_tributary", pr.weight, dim)
        data_vars["probe_surface"] = variable("probe_surface", np.array(pr.surface, dtype=object), dim)
    if "sensor_pressure" in series:
        ss = scene.sensors
        c, v = sensor_variables(ss.names, series["sensor_time"], series["sensor_pressure"], ss.rate, ss.diameter,
                                scene.probes.position[ss.probe], dim)
        coords.update(c)
        data_vars.update(v)
    if "force" in series:
        coords["surface"] = list(scene.surfaces)
        data_vars["force"] = variable("force", stack("force", (len(scene.surfaces),)), dim)
    if "elevation" in series:
        coords["gauge"] = list(scene.gauges.names)
        coords["haxis"] = scene.axes[:-1]
        data_vars["elevation"] = variable("elevation", stack("elevation", (len(scene.gauges.names),)), dim,
                                          still_water_level=scene.gauges.still_level)
        data_vars["gauge_position"] = variable("gauge_position", scene.gauges.position, dim)
    if "runup" in series and runup is not None:
        from .runup import highest

        ln = runup
        coords["runup_line"] = list(ln.names)
        r = stack("runup", (len(ln.names),))
        data_vars["runup"] = variable("runup", r, dim, still_water_level=ln.still_level)
        top, when = highest(t, r)
        data_vars["runup_max"] = variable("runup_max", top, dim)
        data_vars["runup_max_time"] = variable("runup_max_time", when, dim)
        data_vars["runup_position"] = variable("runup_position", ln.foot, dim)
    if "velocity" in series:
        coords["vprobe"] = list(scene.vprobe_names)
        data_vars["velocity"] = variable("velocity", stack("velocity", (len(scene.vprobe_names), dim)), dim)
        data_vars["vprobe_position"] = variable("vprobe_position", scene.vprobe_position, dim)
    if "front_position" in series:
        data_vars["front_position"] = variable("front_position", stack("front_position", ()), dim,
                                               axis=scene.axes[scene.front_axis])
    for name in ("mass", "kinetic_energy", "potential_energy", "energy_total", "work_boundaries",
                 "density_deviation_max", "n_outside", "n_through_walls", "dt"):
        if name in series:
            data_vars[name] = variable(name, stack(name, ()), dim)
    return xr.Dataset(data_vars, coords=coords, attrs=attrs)


def write_vtk(path: Path, pos: np.ndarray, fields: dict[str, np.ndarray], t: float = 0.0) -> None:
    """Legacy binary VTK polydata of particles (ParaView reads it); 2-D (x, z) written as (x, 0, z).
    The time ``t`` [s] goes in the title line, where the .pvd collection reads it (tsunamicase.vtk_series)."""
    n, dim = pos.shape
    p3 = np.zeros((n, 3))
    if dim == 2:
        p3[:, 0], p3[:, 2] = pos[:, 0], pos[:, 1]
    else:
        p3[:] = pos
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "wb") as f:
        f.write(f"# vtk DataFile Version 3.0\n{title('sph particles', float(t))}\nBINARY\nDATASET POLYDATA\n"
                .encode())
        f.write(f"POINTS {n} double\n".encode())
        f.write(p3.astype(">f8").tobytes())
        f.write(f"\nVERTICES {n} {2 * n}\n".encode())
        f.write(np.stack([np.ones(n, np.int32), np.arange(n, dtype=np.int32)], 1).astype(">i4").tobytes())
        f.write(f"\nPOINT_DATA {n}\n".encode())
        for name, a in fields.items():
            a = np.asarray(a)
            if a.ndim == 2:
                v = np.zeros((n, 3))
                if dim == 2:
                    v[:, 0], v[:, 2] = a[:, 0], a[:, 1]
                else:
                    v[:] = a
                f.write(f"VECTORS {name} double\n".encode())
                f.write(v.astype(">f8").tobytes())
            else:
                f.write(f"SCALARS {name} double 1\nLOOKUP_TABLE default\n".encode())
                f.write(a.astype(">f8").tobytes())
            f.write(b"\n")
