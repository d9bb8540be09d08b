"""The ``design_codes`` plugin: semi-empirical loads from the simulated bore, beside the simulated force.

It provides ``reference.design_codes``. The planner runs it after the fluid plugin and
hands it the fluid dataset (``inputs["sph"]`` or ``inputs["openfoam"]``). From that
dataset's own measurements it extracts the bore in front of the requested face
(:func:`select_instruments`, :func:`extract_face_bore`), evaluates each requested formula
of :mod:`tsunamicase_design_codes.formulas` and writes them beside the simulated face force
(``design_codes.nc``) with a figure (``figures/design_codes.png``).

The extraction rule (also in ``docs/design_codes.md``):

* **Flow direction** ``e``: minus the area-weighted mean of the face's horizontal
  normals (the normals point into the fluid, so ``e`` points from the fluid onto the
  face); +x where that mean vanishes (a cylinder, a closed STL surface).
* **Face position** ``s_face``: the most upstream point of the face along ``e``.
  A point ``p`` is ``L = s_face - p . e`` upstream of the face (horizontal components).
* **Gauge**: the one the request names, else the nearest upstream gauge: smallest
  ``L > 0`` among the gauges in front of the face (lateral offset from the face's
  lateral extent at most ``dp``; in 2-D every gauge is in front), else, with a
  warning, the nearest upstream gauge at any lateral offset.
* **Velocity probe**: the same rule on the probes' horizontal positions; its velocity
  is projected on ``e``.
* **Standing water**: ``d_s = max(0, still_level - bed)`` at the gauge (the scene's bed
  under the gauge and the elevation's ``still_water_level``).
* **Wet threshold**: ``max(5 % of the largest rise, dp / 2)`` (a rise under half a
  particle spacing or cell is below the resolution).
* **Impact window** (keeps the bore reflected from the face out): the bore reaches the
  gauge at ``t_a`` (first rise above the threshold) and the face at ``t_f``, the first
  time after ``t_a`` that the simulated face force rises above its pre-bore level
  (median before ``t_a``) by more than 5 % of its largest rise. The window is
  ``2 (t_f - t_a)``: the reflected bore, travelling back against the flow, is no faster
  than the incident front. Without a usable force the window is ``2 L / sqrt(g h_b)``
  with ``h_b`` from the unwindowed record (an upper bound of ``h_b``: a shorter window).
  A named gauge that is not upstream (``L <= 0``) gets no window (warned).
* **Bore**: :func:`tsunamicase_design_codes.formulas.extract_bore` with ``method="max"`` in that
  window: ``h_j`` the largest rise above the standing water, ``v_j`` the largest
  velocity towards the face, independent maxima (as the reference study reports them).

Loaded width ``b``: the request's ``width``; else 1 m in 2-D (results per metre); else in
3-D ``area / height`` of a planar face, and the face's extent across ``e`` for a curved
one (cylinder side, STL). ``wall_height`` given to the codes is the face top above the
bed at the face. The simulated peak is the largest sample of the face force;
``ratio_simulated_to_code = peak / design_force``.

Range warnings of the formulas and of the extraction are logged (``ctx.log.warning``)
and kept: per code in ``range_warnings(code)`` / ``in_range(code)``, all of them in the
global attribute ``warnings``. :func:`design_code_table` turns the dataset into rows for
``tsunamicase compare``; :func:`design_code_rows` reads them from a run directory.
"""

from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass

import numpy as np
import xarray as xr

from tsunamicase.plugin_api import STATUS_COMPLETED, Plugin, PluginError, RunContext

from . import formulas as dc
from .face import METHOD, extract_face_bore, face_geometry, select_instruments, _force_series
from .table import plot_design_codes

FLUID_PLUGINS = ("sph", "openfoam")  # preferred order of the fluid dataset


def _fluid_dataset(inputs: dict) -> tuple[str, xr.Dataset]:
    order = [p for p in FLUID_PLUGINS if p in inputs] + [p for p in inputs if p not in FLUID_PLUGINS]
    for p in order:
        ds = inputs[p]
        if "elevation" in ds or "velocity" in ds or "force" in ds:
            return p, ds
    raise PluginError(f"design_codes needs the fluid plugin's results (elevation, velocity, force); got "
                      f"{sorted(inputs) or 'none'}")


def _default_structure(scene) -> str:
    for s in scene.structures:
        if s.kind is not None:
            return s.name
    raise PluginError("requests.design_codes.structure: the case has no structure in the flow; name the one "
                      "to compare (e.g. structure: tank, face: xmax)")


def _var(data, dims, units, long_name, **attrs) -> xr.Variable:
    a = {"units": units, "long_name": long_name}
    a.update({k: v for k, v in attrs.items() if v is not None})
    return xr.Variable(dims, np.asarray(data), attrs=a)


@dataclass
class _Records:
    """The fluid's records at the chosen gauge, probe and face (a repeated output time removed)."""

    t: np.ndarray
    eta: np.ndarray
    vel: np.ndarray
    force: np.ndarray | None
    still: float
    bed: float


def _records(ds: xr.Dataset, scene, inst, geom, messages: list[str]) -> _Records:
    t = np.asarray(ds["time"].values, float)
    t, keep = np.unique(t, return_index=True)  # a resumed run may repeat an output time
    gi = [str(n) for n in ds["gauge"].values].index(inst.gauge)
    vi = [str(n) for n in ds["vprobe"].values].index(inst.vprobe)
    eta = np.asarray(ds["elevation"].values, float)[keep, gi]
    vel = np.asarray(ds["velocity"].values, float)[keep, vi, :]
    still = float(ds["elevation"].attrs.get("still_water_level", scene.gauges.still_level))
    if inst.gauge in scene.gauges.names:
        bed = float(scene.gauges.bed[scene.gauges.names.index(inst.gauge)])
    else:
        x = np.asarray(ds["gauge_position"].values, float)[gi]
        bed = float(scene.bed_z(np.array([x[0]]))[0])
    force = _force_series(ds, geom.label)
    if force is not None:
        force = force[keep]
    else:
        messages.append(f"the fluid results have no force on {geom.label} (add it to requests.force): "
                        "no simulated peak, ratios are NaN, the impact window falls back to 2 L / sqrt(g h_b)")
    return _Records(t, eta, vel, force, still, bed)


def _evaluate(scene, req, geom, inst, rec: _Records, messages: list[str]):
    """The bore in front of the face and the codes' loads; every warning they raise joins ``messages``."""
    direction = np.zeros(scene.dim)
    direction[:-1] = geom.direction
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            ext = extract_face_bore(rec.t, rec.eta, rec.vel, bed_level=rec.bed - rec.still, dp=scene.dp,
                                    upstream_distance=inst.gauge_distance, face_force=rec.force, g=scene.g,
                                    direction=direction)
        except dc.NoBoreError as exc:
            raise PluginError(f"design_codes: gauge '{inst.gauge}' never rose above the standing water by more "
                              f"than the wet threshold before t = {rec.t[-1]:g} s: no bore reached "
                              f"{geom.label} ({exc}); extend time.end or move the gauge") from None
        except ValueError as exc:
            raise PluginError(f"design_codes: cannot extract the bore from gauge '{inst.gauge}' and velocity "
                              f"probe '{inst.vprobe}': {exc}") from None
        bore = ext.bore
        vz = None
        if inst.vprobe in scene.vprobe_names:
            p = scene.vprobe_position[scene.vprobe_names.index(inst.vprobe)]
            vz = float(p[-1] - scene.bed_z(np.array([p[0]]))[0])
        if bore.v_j == 0.0:
            messages.append(f"velocity probe '{inst.vprobe}' saw no flow towards the face in the window: "
                            "v_j = 0 (is it above the flow or behind the face?)")
        elif vz is not None and vz > bore.h_b:
            messages.append(f"velocity probe '{inst.vprobe}' is {vz:.4g} m above the bed, above the extracted "
                            f"flow depth h_b = {bore.h_b:.4g} m")
        loads = dc.evaluate(req.codes, bore, geom.width, scene.rho0, scene.g, wall_height=geom.wall_height)
    for w in caught:
        msg = str(w.message)
        if not issubclass(w.category, (dc.DesignCodeRangeWarning, dc.BoreExtractionWarning)):
            msg = f"{w.category.__name__}: {msg}"
        if msg not in messages:
            messages.append(msg)
    return ext, loads


def _method_text(geom, inst, rec: _Records, ext) -> str:
    bore = ext.bore
    return (
        f"bore at {geom.label} from gauge '{inst.gauge}' ({inst.gauge_rule}) and velocity probe "
        f"'{inst.vprobe}' ({inst.vprobe_rule}), flow direction {np.round(geom.direction, 6).tolist()} "
        f"({geom.direction_rule}); d_s = max(0, still level {rec.still:g} m - bed {rec.bed:g} m); "
        f"extract_bore(method='{METHOD}'): h_j = max rise above the standing water, v_j = max velocity "
        f"towards the face, in the window [{bore.window[0]:.6g}, {bore.window[1]:.6g}] s from the first "
        f"rise above {ext.wet_threshold:.4g} m (max(5 % of the largest rise, dp/2)); window length "
        f"{ext.window_rule}"
    )


def _code_variables(loads, dim: int, total, f_units: str, ratio) -> dict:
    codes = list(loads)
    return {
        "design_force": _var(total, ("code",), f_units,
                             "design-code horizontal force on the face over the loaded width b"
                             + (" (per metre in 2-D)" if dim == 2 else "")),
        "design_force_per_width": _var([loads[c].force_per_width for c in codes], ("code",), "N m-1",
                                       "design-code force per metre of loaded width"),
        "centroid_height": _var([math.nan if loads[c].centroid_height is None else loads[c].centroid_height
                                 for c in codes], ("code",), "m",
                                "height of the design-code resultant above the bed (NaN: not given)"),
        "ratio_simulated_to_code": _var(ratio, ("code",), "1", "peak simulated face force / design-code force"),
        "in_range": _var(np.array([int(loads[c].in_range) for c in codes], dtype=np.int8), ("code",), "1",
                         "1 if the formula was evaluated inside its range of validity"),
        "range_warnings": _var(np.array(["; ".join(loads[c].range_warnings) for c in codes], dtype=object),
                               ("code",), "1", "range-of-validity warnings of the formula"),
        "code_name": _var(np.array([loads[c].name for c in codes], dtype=object), ("code",), "1",
                          "formula and source"),
        "code_note": _var(np.array([loads[c].note for c in codes], dtype=object), ("code",), "1",
                          "how the formula used the bore"),
    }


def _bore_variables(bore, ext, geom, inst, g: float) -> dict:
    return {
        "h_j": _var(bore.h_j, (), "m", "bore height above the standing water in front of the face",
                    time_of_max=bore.t_h, gauge=inst.gauge),
        "v_j": _var(bore.v_j, (), "m s-1", "bore velocity towards the face", time_of_max=bore.t_v,
                    velocity_probe=inst.vprobe),
        "d_s": _var(bore.d_s, (), "m", "standing-water depth in front of the face before the bore"),
        "h_b": _var(bore.h_b, (), "m", "total flow depth d_s + h_j"),
        "froude": _var(bore.froude(g), (), "1", "bore Froude number v_j / sqrt(g h_b)"),
        "loaded_width": _var(geom.width, (), "m", "loaded width b", rule=geom.width_rule),
        "wall_height": _var(geom.wall_height, (), "m", "face top above the bed at the face"),
        "gauge_elevation": _var(ext.elevation, ("time",), "m",
                                f"free-surface elevation above still water at gauge '{inst.gauge}'"),
        "probe_velocity": _var(ext.velocity, ("time",), "m s-1", f"velocity towards the face at probe '{inst.vprobe}'"),
    }


class DesignCodesPlugin(Plugin):
    name = "design_codes"

    def run(self, scene, effects, inputs, ctx: RunContext) -> xr.Dataset:
        req = getattr(scene.spec.requests, "design_codes", None)
        if req is None:
            raise PluginError("design_codes runs only when the case lists requests.design_codes")
        log = ctx.log
        fluid_name, ds = _fluid_dataset(inputs)
        structure = req.structure or _default_structure(scene)
        geom = face_geometry(scene, structure, req.face, req.width)
        inst = select_instruments(ds, scene, geom, req.gauge, req.velocity_probe)
        messages: list[str] = list(inst.notes)
        rec = _records(ds, scene, inst, geom, messages)
        ext, loads = _evaluate(scene, req, geom, inst, rec, messages)
        bore = ext.bore
        for msg in messages:
            log.warning("design_codes: %s", msg)

        codes = list(loads)
        total = np.array([loads[c].total_force for c in codes])
        f_units = "N m-1" if scene.dim == 2 else "N"
        peak = t_peak = math.nan
        if rec.force is not None and np.any(np.isfinite(rec.force)):
            ip = int(np.nanargmax(rec.force))
            peak, t_peak = float(rec.force[ip]), float(rec.t[ip])
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(np.isfinite(total) & (total > 0), peak / total, math.nan)
        log.info("design_codes: h_j = %.4g m, v_j = %.4g m/s, d_s = %.4g m from gauge %s and probe %s, %.4g / %.4g m "
                 "upstream of %s, window %.4g..%.4g s", bore.h_j, bore.v_j, bore.d_s, inst.gauge, inst.vprobe,
                 inst.gauge_distance, inst.vprobe_distance, geom.label, bore.window[0], bore.window[1])
        for c, r in zip(codes, ratio):
            log.info("design_codes: %-16s %.5g %s (simulated peak / code = %.3g)", c,
                     loads[c].total_force, f_units, r)

        data = _code_variables(loads, scene.dim, total, f_units, ratio)
        data.update(_bore_variables(bore, ext, geom, inst, scene.g))
        data["force_peak"] = _var(peak, (), f_units, f"peak simulated force on {geom.label}", time=t_peak)
        data["force_peak_time"] = _var(t_peak, (), "s", "time of the peak simulated force")
        coords = {"code": ("code", codes, {"long_name": "design code (registry key)", "units": "1"}),
                  "time": ("time", rec.t, {"units": "s", "long_name": "time"})}
        if rec.force is not None:
            f_attrs = dict(ds["force"].attrs)
            f_attrs.setdefault("units", f_units)
            f_attrs.setdefault("long_name", "force on the face along its inward normal, sum of p*A")
            data["force"] = xr.Variable(("time", "surface"), rec.force[:, None], attrs=f_attrs)
            coords["surface"] = ("surface", [geom.label], {"long_name": "face ('structure.face')", "units": "1"})
        attrs = {
            "plugin": self.name,
            "status": STATUS_COMPLETED,
            "fluid_plugin": fluid_name,
            "fluid_status": ds.attrs.get("status", ""),
            "structure": structure,
            "face": req.face,
            "surface": geom.label,
            "codes": codes,
            "gauge": inst.gauge,
            "gauge_upstream_distance": inst.gauge_distance,
            "velocity_probe": inst.vprobe,
            "velocity_probe_upstream_distance": inst.vprobe_distance,
            "flow_direction": [float(x) for x in geom.direction],
            "extraction_method": _method_text(geom, inst, rec, ext),
            "extraction": METHOD,
            "gauge_bed_level": rec.bed - rec.still,
            "still_water_level": rec.still,
            "wet_threshold": ext.wet_threshold,
            "t_arrival": bore.t_arrival,
            "t_impact": ext.t_impact,
            "window_start": bore.window[0],
            "window_end": bore.window[1],
            "window_rule": ext.window_rule,
            "width_rule": geom.width_rule,
            "rho": scene.rho0,
            "g": scene.g,
            "n_warnings": len(messages),
            "warnings": json.dumps(messages),
        }
        out = xr.Dataset(data, coords=coords, attrs=attrs)
        try:
            path = plot_design_codes(out, ctx.figure_dir / "design_codes.png")
            out.attrs["figure"] = str(path.relative_to(ctx.out_dir)) if path.is_relative_to(ctx.out_dir) else str(path)
        except Exception as exc:  # a figure must never lose the numbers
            log.warning("design_codes: figure not written: %s", exc)
        return out
