"""Read an interFoam case's postProcessing output into a Dataset per the results contract.

Reads only files (numpy), so it works on a finished, an interrupted or a recorded
case directory alike. What each column means comes from ``tsunamicase.json``
(written by :func:`sampling.write_functions`):

* ``postProcessing/pressure_<patch>/<t0>/p`` (patchProbes) and
  ``postProcessing/pressure_interior/<t0>/p`` (probes): raw ``p`` per sampling
  location; a scene probe is the weighted sum of its samples (linear along a 2-D
  wall between the two faces around it, multilinear between cell centres inside the
  fluid) of the gauge pressure ``p + rho_air g z`` (see casewriter);
* ``postProcessing/elevation/<t0>/alpha.water``: alpha at every cell centre of each
  gauge's vertical column: elevation = column base + sum(alpha dz) - still level;
* ``postProcessing/force_<patch>/<t0>/force.dat`` (forces): the pressure force vector
  plus the air-weight correction, projected on the face's inward normal; in 2-D
  divided by the one-cell thickness (N per metre of width). Faces without a planar
  patch of their own use the contract's sum of panel pressures times tributary widths.

Every series is written at every solver step; they are resampled (linear
interpolation) onto the case's output times ``k * output_interval`` up to the last
time reached.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import xarray as xr

from tsunamicase.results import sensor_variables, variable
from tsunamicase.sensors import SensorRecorder

from .caseinfo import CaseInfo

_STEP = re.compile(r"^Time = ", re.M)


def _series_dirs(case_dir: Path, fo: str) -> list[Path]:
    root = Path(case_dir) / "postProcessing" / fo
    if not root.is_dir():
        return []
    dirs = []
    for d in root.iterdir():
        try:
            dirs.append((float(d.name), d))
        except ValueError:
            continue
    return [d for _, d in sorted(dirs)]


def _load_columns(path: Path) -> np.ndarray:
    """Whitespace columns after '#' comments; parentheses (vectors) become spaces."""
    text = path.read_text()
    rows = []
    for line in text.splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        rows.append(line.replace("(", " ").replace(")", " ").split())
    if not rows:
        return np.zeros((0, 0))
    n = min(len(r) for r in rows)
    if any(len(r) != n for r in rows):  # a line cut short by a kill: drop it
        rows = [r for r in rows if len(r) == max(len(x) for x in rows)]
    return np.array(rows, dtype=float)


def read_series(case_dir: Path, fo: str, filename: str) -> tuple[np.ndarray, np.ndarray]:
    """(times, values (n, k)) of one function object's file over its restart directories."""
    ts, vs = [], []
    for d in _series_dirs(case_dir, fo):
        f = d / filename
        if not f.is_file():
            continue
        a = _load_columns(f)
        if a.size == 0:
            continue
        ts.append(a[:, 0])
        vs.append(a[:, 1:])
    if not ts:
        return np.zeros(0), np.zeros((0, 0))
    t = np.concatenate(ts)
    v = np.concatenate(vs)
    # a restart repeats times: keep the last written value of each time
    _, idx = np.unique(t[::-1], return_index=True)
    keep = np.sort(len(t) - 1 - idx)
    return t[keep], v[keep]


def output_times(t_end: float, interval: float, t_last: float | None = None) -> np.ndarray:
    n = int(np.floor(t_end / interval + 1e-9))
    t = np.arange(n + 1) * interval
    if t_last is not None:
        t = t[t <= t_last + 1e-9 * max(1.0, t_last)]
    return t


def _resample(t_out: np.ndarray, t: np.ndarray, v: np.ndarray) -> np.ndarray:
    if len(t) == 0:
        return np.full((len(t_out), v.shape[1] if v.ndim == 2 else 0), np.nan)
    return np.stack([np.interp(t_out, t, v[:, k]) for k in range(v.shape[1])], 1) if v.shape[1] else \
        np.zeros((len(t_out), 0))


def count_steps(log: Path) -> int:
    if not Path(log).is_file():
        return 0
    return len(_STEP.findall(Path(log).read_text(errors="replace")))


def parse_case(case_dir: Path, info: CaseInfo | None = None, *, status: str = "completed",
               wall_time_s: float | None = None, log: Path | None = None) -> xr.Dataset:
    case_dir = Path(case_dir)
    info = info or CaseInfo.load(case_dir)
    dim = info.dim
    axes = ["x", "z"] if dim == 2 else ["x", "y", "z"]
    width = info.thickness if dim == 2 else 1.0

    raw: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def series(fo, fname):
        if (fo, fname) not in raw:
            raw[(fo, fname)] = read_series(case_dir, fo, fname)
        return raw[(fo, fname)]

    # the time reached: the latest time any series has
    t_last = 0.0
    fos = {s[0] for pr in info.probes for s in pr["samples"]}
    for fo in fos:
        t, _ = series(fo, "p")
        if len(t):
            t_last = max(t_last, float(t[-1]))
    for fo, on in (("elevation", info.gauges), ("front", info.front)):
        if on:
            t, _ = series(fo, "alpha.water")
            if len(t):
                t_last = max(t_last, float(t[-1]))
    for s in info.surfaces:
        if s["method"] == "forces":
            t, _ = series(s["fo"], "force.dat")
            if len(t):
                t_last = max(t_last, float(t[-1]))
    t_out = output_times(info.t_end, info.output_interval, t_last)
    nt = len(t_out)

    data_vars: dict[str, xr.Variable] = {}
    coords: dict = {"time": ("time", t_out, {"units": "s", "long_name": "time"}), "axis": ("axis", axes)}

    # pressure
    step_t = np.zeros(0)
    if info.probes:
        P = np.zeros((nt, len(info.probes)))
        for k, pr in enumerate(info.probes):
            acc = np.zeros(nt)
            for (fo, col, w), loc in zip(pr["samples"], pr["sampled"]):
                t, v = series(fo, "p")
                if len(t) == 0:
                    acc[:] = np.nan
                    continue
                if len(t) > len(step_t):
                    step_t = t
                gauge = v[:, col] + info.rho_air * info.g * float(loc[2])
                acc += w * np.interp(t_out, t, gauge)
            P[:, k] = acc
        names = [pr["name"] for pr in info.probes]
        coords["probe"] = ("probe", names)
        data_vars["pressure"] = variable("pressure", P, dim)
        pos = np.array([pr["position"] for pr in info.probes])
        pos = pos[:, [0, 2]] if dim == 2 else pos
        data_vars["probe_position"] = variable("probe_position", pos, dim)
        if "normal" in info.probes[0]:
            data_vars["probe_normal"] = variable("probe_normal", np.array([pr["normal"] for pr in info.probes]), dim)
            data_vars["probe_tributary"] = variable("probe_tributary",
                                                    np.array([pr["weight"] for pr in info.probes]), dim)
            data_vars["probe_surface"] = variable("probe_surface",
                                                  np.array([pr["surface"] for pr in info.probes], dtype=object), dim)
        sampled = np.array([np.average(np.array(pr["sampled"]), axis=0, weights=[s[2] for s in pr["samples"]])
                            for pr in info.probes])
        data_vars["probe_sampled_position"] = xr.Variable(
            ("probe", "axis"), sampled[:, [0, 2]] if dim == 2 else sampled,
            {"units": "m", "long_name": "weighted centre of the mesh faces/cells sampled for the probe"})

    if info.sensors:  # the face average at every step, averaged over each sampling interval
        t, _ = series(info.sensors[0]["samples"][0][0], "p")
        face = np.zeros((len(t), len(info.sensors)))
        for k, sn in enumerate(info.sensors):
            for (fo, col, w), loc in zip(sn["samples"], sn["sampled"]):
                ts, v = series(fo, "p")
                face[:, k] += w * np.interp(t, ts, v[:, col] + info.rho_air * info.g * float(loc[2]))
        rec, samples = SensorRecorder(len(info.sensors), info.sensor_rate), []
        if len(t) and t[0] > 0.0:  # interFoam writes nothing before its first step: that reading stands for t = 0
            samples += rec.add(0.0, face[0])
        for i in range(len(t)):
            samples += rec.add(float(t[i]), face[i])
        pos = np.array([sn["position"] for sn in info.sensors])
        c, v = sensor_variables([sn["name"] for sn in info.sensors], [a for a, _ in samples],
                                [b for _, b in samples], info.sensor_rate, [sn["diameter"] for sn in info.sensors],
                                pos[:, [0, 2]] if dim == 2 else pos, dim)
        coords.update(c)
        data_vars.update(v)

    # elevation
    if info.gauges:
        t, v = series("elevation", "alpha.water")
        E = np.full((nt, len(info.gauges)), np.nan)
        if len(t):
            for k, g in enumerate(info.gauges):
                surf = np.zeros(len(t))
                for c in g["columns"]:  # linear between the cell columns around the gauge
                    depth = (np.clip(v[:, c["cols"]], 0.0, 1.0) * np.array(c["dz"])).sum(1)
                    surf += c["w"] * (c["base"] + depth)
                E[:, k] = np.interp(t_out, t, surf - g["still_level"])
            if len(t) > len(step_t):
                step_t = t
        coords["gauge"] = ("gauge", [g["name"] for g in info.gauges])
        data_vars["elevation"] = variable("elevation", E, dim)
        gp = np.array([g["position"] for g in info.gauges])
        data_vars["gauge_position"] = variable("gauge_position", gp, dim)
        coords["haxis"] = ("haxis", ["x"] if dim == 2 else ["x", "y"])

    # forces
    if info.surfaces:
        F = np.full((nt, len(info.surfaces)), np.nan)
        for k, s in enumerate(info.surfaces):
            if s["method"] == "forces":
                t, v = series(s["fo"], "force.dat")
                if len(t) == 0:
                    continue
                fp = v[:, 3:6] + np.array(s["air_correction"])  # pressure part, gauge
                fn = fp @ np.array(s["direction"]) / width
                F[:, k] = np.interp(t_out, t, fn)
            elif "pressure" in data_vars:
                F[:, k] = data_vars["pressure"].values[:, s["probes"]] @ np.array(s["weights"])
        coords["surface"] = ("surface", [s["label"] for s in info.surfaces])
        data_vars["force"] = variable("force", F, dim)

    # surge front
    if info.front:
        t, v = series("front", "alpha.water")
        if len(t):
            sign = float(info.front.get("sign", 1.0))
            along = sign * np.array(info.front["along"])
            wet = v >= 0.5
            pos = sign * np.where(wet.any(1), np.where(wet, along[None, :], -np.inf).max(1),
                                  sign * info.front["start"])
            data_vars["front_position"] = variable("front_position", np.interp(t_out, t, pos), dim)
            if len(t) > len(step_t):
                step_t = t

    # time step in use at each output
    if len(step_t) > 1:
        dts = np.diff(step_t)
        j = np.clip(np.searchsorted(step_t, t_out), 1, len(step_t) - 1)
        data_vars["dt"] = variable("dt", dts[j - 1], dim)

    attrs = {"plugin": "openfoam", "solver": "interFoam (OpenFOAM v1912)", "n_cells": int(info.n_cells),
             "n_steps": count_steps(log if log is not None else case_dir / "log.interFoam"), "status": status,
             "mesh": info.mesh_kind, "cell_size": float(info.h), "t_reached": float(t_last),
             "pressure_convention": "gauge: p + rho_air*g*z (0 in still air), positive in compression",
             "case_dir": str(case_dir)}
    if wall_time_s is not None:
        attrs["wall_time_s"] = float(wall_time_s)
    if attrs["n_steps"] == 0 and len(step_t):
        attrs["n_steps"] = int(len(step_t))
    return xr.Dataset(data_vars, coords=coords, attrs=attrs)
