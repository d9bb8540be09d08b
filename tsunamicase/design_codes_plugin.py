"""The ``design_codes`` plugin: semi-empirical loads from the simulated bore, beside the simulated force.

It provides ``reference.design_codes``. The planner runs it after the fluid plugin and
hands it the fluid dataset (``inputs["sph"]`` or ``inputs["openfoam"]``). From that
dataset's own measurements it extracts the bore in front of the requested face
(:func:`select_instruments`, :func:`extract_face_bore`), evaluates each requested formula
of :mod:`tsunamicase.design_codes` and writes them beside the simulated face force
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
* **Bore**: :func:`tsunamicase.design_codes.extract_bore` with ``method="max"`` in that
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
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import xarray as xr

from . import design_codes as dc
from .plugin_api import STATUS_COMPLETED, Plugin, PluginError, RunContext

__all__ = [
    "DesignCodesPlugin",
    "FaceGeometry",
    "Instruments",
    "design_code_rows",
    "design_code_table",
    "extract_face_bore",
    "face_geometry",
    "select_instruments",
]

FLUID_PLUGINS = ("sph", "openfoam")  # preferred order of the fluid dataset
THRESHOLD_FRACTION = 0.05  # wet threshold and force-rise threshold, fractions of the largest rise
WINDOW_FACTOR = 2.0  # window = WINDOW_FACTOR x the gauge-to-face travel time
METHOD = "max"


# --------------------------------------------------------------------------------------
# Face geometry and instrument selection
# --------------------------------------------------------------------------------------


@dataclass
class FaceGeometry:
    """What the extraction needs of a face (horizontal vectors have dim - 1 components)."""

    label: str  # "struct.face"
    direction: np.ndarray  # unit horizontal flow direction onto the face
    direction_rule: str
    s_face: float  # most upstream point of the face along direction [m]
    lateral: tuple[float, float] | None  # extent across direction (3-D) [m]
    z_min: float
    z_max: float
    wall_height: float  # face top above the bed at the face [m]
    width: float  # loaded width b [m]
    width_rule: str
    area: float


def _face_points(face, dim: int) -> np.ndarray:
    """Points spanning the face (for extents): vertices, or samples of curved faces."""
    if face.kind in ("segment", "polyline", "quad"):
        return np.asarray(face.vertices, float)
    if face.kind == "mesh":
        return np.asarray(face.vertices, float).reshape(-1, 3)
    if face.kind == "strip":
        y0, y1 = face.extra["y"]
        v = np.asarray(face.vertices, float)
        return np.array([[x, y, z] for y in (y0, y1) for x, z in v])
    return face.sample(_sample_spacing(face)).points


def _sample_spacing(face) -> float | None:
    if face.kind in ("segment", "quad", "mesh"):
        return None
    if face.kind == "cylinder":
        return 2 * math.pi * float(face.extra["radius"]) / 64
    v = np.asarray(face.vertices, float)
    return float(np.ptp(v, axis=0).max()) / 32 or None


def face_geometry(scene, structure: str, face_name: str, width: float | None = None) -> FaceGeometry:
    """Direction, position, height and loaded width of a structure's face."""
    try:
        st = scene.structure(structure)
    except StopIteration:
        names = [s.name for s in scene.structures] + (["tank"] if scene.tank is not None else [])
        raise PluginError(f"requests.design_codes.structure: no structure named '{structure}' "
                          f"(have {names})") from None
    if face_name not in st.faces:
        raise PluginError(f"requests.design_codes.face: structure '{structure}' has no face '{face_name}' "
                          f"(faces: {sorted(st.faces)})")
    face = st.faces[face_name]
    dim = scene.dim
    smp = face.sample(_sample_spacing(face))
    nh = (smp.normals[:, :-1] * smp.weights[:, None]).sum(0)
    total = float(smp.weights.sum())
    if total > 0 and np.linalg.norm(nh) > 1e-6 * total:
        e = -nh / np.linalg.norm(nh)
        rule = "minus the area-weighted mean horizontal normal of the face"
    else:
        e = np.zeros(dim - 1)
        e[0] = 1.0
        rule = "+x (the face's horizontal normals cancel: a curved or closed face)"
    pts = _face_points(face, dim)
    ph = pts[:, :-1]
    s = ph @ e
    s_face = float(s.min())
    lateral = None
    if dim == 3:
        perp = np.array([-e[1], e[0]])
        q = ph @ perp
        lateral = (float(q.min()), float(q.max()))
    z_min, z_max = float(pts[:, -1].min()), float(pts[:, -1].max())
    toe = ph[int(np.argmin(s))]
    bed = float(scene.bed_z(np.array([toe[0]]))[0])
    wall_height = z_max - bed
    if wall_height <= 0:
        raise PluginError(f"requests.design_codes.face: face '{structure}.{face_name}' does not rise above "
                          f"the bed (top z = {z_max:g} m, bed {bed:g} m)")
    area = float(face.area)
    if width is not None:
        b, wrule = float(width), "requests.design_codes.width"
    elif dim == 2:
        b, wrule = 1.0, "1 m: 2-D, per metre of width"
    elif face.normal is not None:
        height = z_max - z_min
        if height <= 1e-12:
            raise PluginError(f"requests.design_codes.face: face '{structure}.{face_name}' is horizontal; name a "
                              "vertical face or give requests.design_codes.width")
        b, wrule = area / height, f"face area / height = {area:.6g} m2 / {height:.6g} m"
    else:
        b = lateral[1] - lateral[0]
        wrule = "extent of the face across the flow direction (curved face)"
    if not b > 0:
        raise PluginError(f"requests.design_codes.width: the loaded width of '{structure}.{face_name}' is {b:g} m; "
                          "give requests.design_codes.width")
    return FaceGeometry(f"{structure}.{face_name}", e, rule, s_face, lateral, z_min, z_max, wall_height, b, wrule,
                        area)


@dataclass
class Instruments:
    gauge: str
    gauge_distance: float  # L upstream of the face [m]
    gauge_rule: str
    vprobe: str
    vprobe_distance: float
    vprobe_rule: str
    notes: list[str] = field(default_factory=list)


def _pick(kind: str, key: str, names: list[str], pos_h: np.ndarray, geom: FaceGeometry, named: str | None,
          dp: float, notes: list[str]) -> tuple[str, float, str]:
    if not names:
        raise PluginError(f"requests.design_codes: the fluid results have no {kind}; the design codes need "
                          f"one upstream of {geom.label} (add it to requests.{key})")
    L = geom.s_face - pos_h @ geom.direction
    if geom.lateral is not None:
        perp = np.array([-geom.direction[1], geom.direction[0]])
        q = pos_h @ perp
        off = np.maximum(0.0, np.maximum(geom.lateral[0] - q, q - geom.lateral[1]))
    else:
        off = np.zeros(len(names))
    if named is not None:
        if named not in names:
            raise PluginError(f"requests.design_codes.{'gauge' if kind == 'gauge' else 'velocity_probe'}: no {kind} "
                              f"named '{named}' in the fluid results (have {names})")
        i = names.index(named)
        if not L[i] > 0:
            notes.append(f"{kind} '{named}' is not upstream of {geom.label} (L = {L[i]:.4g} m along the flow)")
        return named, float(L[i]), f"named in requests.design_codes ({L[i]:.4g} m upstream)"
    up = np.flatnonzero(L > 0)
    if up.size == 0:
        raise PluginError(f"requests.design_codes: no {kind} lies upstream of {geom.label} (face at "
                          f"{geom.s_face:.4g} m along the flow; {kind}s at {np.round(L, 4).tolist()} m upstream); "
                          f"add one in front of the face (requests.{key})")
    front = up[off[up] <= dp]
    if front.size:
        i = int(front[np.argmin(L[front])])
        rule = f"nearest upstream {kind} in front of the face ({L[i]:.4g} m upstream)"
    else:
        i = int(up[np.argmin(np.hypot(L[up], off[up]))])
        rule = f"nearest upstream {kind}, {off[i]:.4g} m to the side of the face ({L[i]:.4g} m upstream)"
        notes.append(f"no {kind} lies in front of {geom.label}; using '{names[i]}', {off[i]:.4g} m to its side")
    return names[i], float(L[i]), rule


def select_instruments(ds: xr.Dataset, scene, geom: FaceGeometry, gauge: str | None = None,
                       vprobe: str | None = None) -> Instruments:
    """The elevation gauge and velocity probe in front of the face (see the module docstring)."""
    notes: list[str] = []
    hd = scene.dim - 1
    if "elevation" in ds:
        gnames = [str(n) for n in ds["gauge"].values]
        if "gauge_position" in ds:
            gpos = np.asarray(ds["gauge_position"].values, float).reshape(len(gnames), hd)
        else:
            gpos = np.array([scene.gauges.position[scene.gauges.names.index(n)] for n in gnames]).reshape(-1, hd)
    else:
        gnames, gpos = [], np.zeros((0, hd))
    if "velocity" in ds:
        vnames = [str(n) for n in ds["vprobe"].values]
        if "vprobe_position" in ds:
            vpos = np.asarray(ds["vprobe_position"].values, float)[:, :-1]
        else:
            vpos = np.array([scene.vprobe_position[scene.vprobe_names.index(n)] for n in vnames])[:, :-1]
    else:
        vnames, vpos = [], np.zeros((0, hd))
    g, gl, grule = _pick("gauge", "elevation", gnames, gpos, geom, gauge, scene.dp, notes)
    v, vl, vrule = _pick("velocity probe", "velocity", vnames, vpos, geom, vprobe, scene.dp, notes)
    if abs(gl - vl) > max(2 * scene.dp, 0.5 * max(gl, 0.0)):
        notes.append(f"gauge '{g}' ({gl:.4g} m upstream) and velocity probe '{v}' ({vl:.4g} m upstream) are far "
                     "apart: the bore height and velocity are not measured at the same place")
    return Instruments(g, gl, grule, v, vl, vrule, notes)


# --------------------------------------------------------------------------------------
# Bore extraction
# --------------------------------------------------------------------------------------


def _force_series(ds: xr.Dataset, label: str) -> np.ndarray | None:
    if "force" not in ds or "surface" not in ds.coords:
        return None
    labels = [str(s) for s in ds["surface"].values]
    if label not in labels:
        return None
    return np.asarray(ds["force"].isel(surface=labels.index(label)).values, float)


def _impact_time(t: np.ndarray, force: np.ndarray | None, t_arrival: float) -> float | None:
    """First time after ``t_arrival`` that the face force rises 5 % of its largest rise above the pre-bore level."""
    if force is None or not np.any(np.isfinite(force)):
        return None
    before = force[(t < t_arrival) & np.isfinite(force)]
    f0 = float(np.median(before)) if before.size else 0.0
    rise = force - f0
    peak = float(np.nanmax(rise))
    if not peak > 0:
        return None
    hit = np.flatnonzero((t > t_arrival) & (rise > THRESHOLD_FRACTION * peak))
    return float(t[hit[0]]) if hit.size else None


@dataclass
class ExtractedBore:
    bore: dc.BoreProperties
    wet_threshold: float
    t_impact: float | None
    window_length: float | None
    window_rule: str
    elevation: np.ndarray  # the gauge record used [m above still water]
    velocity: np.ndarray  # the probe's velocity towards the face [m s-1]
    bed_level: float


def extract_face_bore(time, elevation, velocity, *, bed_level: float, dp: float, upstream_distance: float,
                      face_force=None, g: float = dc.G, direction=None) -> ExtractedBore:
    """The bore at a face from a gauge and probe upstream, with the impact window of the module docstring.

    ``elevation`` [m above still water], ``velocity`` (n,) towards the face or (n, k)
    vectors projected on ``direction``, ``bed_level`` [m] the bed at the gauge relative to
    still water, ``upstream_distance`` L [m] of the gauge, ``face_force`` the simulated
    force on the face (or None). Warnings of :func:`design_codes.extract_bore` propagate.
    """
    t = np.asarray(time, float)
    eta = np.asarray(elevation, float)
    vel = np.asarray(velocity, float)
    if vel.ndim == 2:
        e = np.zeros(vel.shape[1])
        if direction is None:
            e[0] = 1.0
        else:
            e[: len(direction)] = direction
        u = vel @ (e / np.linalg.norm(e))
    else:
        u = vel
    d_s = max(0.0, -float(bed_level))
    depth = np.where(np.isfinite(eta), np.maximum(eta - bed_level, 0.0), 0.0)
    r_max = float(np.max(depth - d_s))
    if not r_max > 0:
        raise dc.NoBoreError("the gauge never rises above the standing-water level: no bore")
    thr = max(THRESHOLD_FRACTION * r_max, 0.5 * dp)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", dc.BoreExtractionWarning)  # the final call below warns
        first = dc.extract_bore(t, eta, u, method=METHOD, bed_level=bed_level, wet_threshold=thr)
    t_impact = None
    if not upstream_distance > 0:
        window, rule = None, "none: the gauge is not upstream of the face"
    else:
        t_impact = _impact_time(t, face_force, first.t_arrival)
        if t_impact is not None:
            travel = t_impact - first.t_arrival
            window = WINDOW_FACTOR * travel
            rule = (f"{WINDOW_FACTOR:g} x the travel time from the gauge to the face, {WINDOW_FACTOR:g} x "
                    f"({t_impact:.6g} - {first.t_arrival:.6g}) s (force impact - gauge arrival)")
        else:
            c = math.sqrt(g * max(first.h_b, 1e-12))
            window = WINDOW_FACTOR * upstream_distance / c
            rule = (f"{WINDOW_FACTOR:g} L / sqrt(g h_b) = {WINDOW_FACTOR:g} x {upstream_distance:.6g} m / "
                    f"{c:.6g} m/s (no usable face force; h_b of the unwindowed record)")
        # a sample exactly at the window's end stays in
        window = window * (1 + 1e-9) + 1e-12
    bore = dc.extract_bore(t, eta, u, method=METHOD, bed_level=bed_level, wet_threshold=thr, window=window)
    return ExtractedBore(bore, thr, t_impact, window, rule, eta, u, float(bed_level))


# --------------------------------------------------------------------------------------
# The plugin
# --------------------------------------------------------------------------------------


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


class DesignCodesPlugin(Plugin):
    name = "design_codes"

    def run(self, scene, effects, inputs, ctx: RunContext) -> xr.Dataset:
        req = scene.spec.requests.design_codes_request()
        if req is None:
            raise PluginError("design_codes runs only when the case lists requests.design_codes")
        log = ctx.log
        fluid_name, ds = _fluid_dataset(inputs)
        structure = req.structure or _default_structure(scene)
        geom = face_geometry(scene, structure, req.face, req.width)
        inst = select_instruments(ds, scene, geom, req.gauge, req.velocity_probe)
        messages: list[str] = list(inst.notes)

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

        direction = np.zeros(scene.dim)
        direction[:-1] = geom.direction
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            try:
                ext = extract_face_bore(t, eta, vel, bed_level=bed - still, dp=scene.dp,
                                        upstream_distance=inst.gauge_distance, face_force=force, g=scene.g,
                                        direction=direction)
            except dc.NoBoreError as exc:
                raise PluginError(f"design_codes: gauge '{inst.gauge}' never rose above the standing water by more "
                                  f"than the wet threshold before t = {t[-1]:g} s: no bore reached "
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
        for msg in messages:
            log.warning("design_codes: %s", msg)

        codes = list(loads)
        per_w = np.array([loads[c].force_per_width for c in codes])
        total = np.array([loads[c].total_force for c in codes])
        f_units = "N m-1" if scene.dim == 2 else "N"
        peak = t_peak = math.nan
        if force is not None and np.any(np.isfinite(force)):
            ip = int(np.nanargmax(force))
            peak, t_peak = float(force[ip]), float(t[ip])
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(np.isfinite(total) & (total > 0), peak / total, math.nan)

        method_text = (
            f"bore at {geom.label} from gauge '{inst.gauge}' ({inst.gauge_rule}) and velocity probe "
            f"'{inst.vprobe}' ({inst.vprobe_rule}), flow direction {np.round(geom.direction, 6).tolist()} "
            f"({geom.direction_rule}); d_s = max(0, still level {still:g} m - bed {bed:g} m); "
            f"extract_bore(method='{METHOD}'): h_j = max rise above the standing water, v_j = max velocity "
            f"towards the face, in the window [{bore.window[0]:.6g}, {bore.window[1]:.6g}] s from the first "
            f"rise above {ext.wet_threshold:.4g} m (max(5 % of the largest rise, dp/2)); window length "
            f"{ext.window_rule}"
        )
        log.info("design_codes: h_j = %.4g m, v_j = %.4g m/s, d_s = %.4g m from gauge %s and probe %s, %.4g / %.4g m "
                 "upstream of %s, window %.4g..%.4g s", bore.h_j, bore.v_j, bore.d_s, inst.gauge, inst.vprobe,
                 inst.gauge_distance, inst.vprobe_distance, geom.label, bore.window[0], bore.window[1])
        for c, r in zip(codes, ratio):
            log.info("design_codes: %-16s %.5g %s (simulated peak / code = %.3g)", c,
                     loads[c].total_force, f_units, r)

        data = {
            "design_force": _var(total, ("code",), f_units,
                                 "design-code horizontal force on the face over the loaded width b"
                                 + (" (per metre in 2-D)" if scene.dim == 2 else "")),
            "design_force_per_width": _var(per_w, ("code",), "N m-1", "design-code force per metre of loaded width"),
            "centroid_height": _var([math.nan if loads[c].centroid_height is None else loads[c].centroid_height
                                     for c in codes], ("code",), "m",
                                    "height of the design-code resultant above the bed (NaN: not given)"),
            "ratio_simulated_to_code": _var(ratio, ("code",), "1",
                                            "peak simulated face force / design-code force"),
            "in_range": _var(np.array([int(loads[c].in_range) for c in codes], dtype=np.int8), ("code",), "1",
                             "1 if the formula was evaluated inside its range of validity"),
            "range_warnings": _var(np.array(["; ".join(loads[c].range_warnings) for c in codes], dtype=object),
                                   ("code",), "1", "range-of-validity warnings of the formula"),
            "code_name": _var(np.array([loads[c].name for c in codes], dtype=object), ("code",), "1",
                              "formula and source"),
            "code_note": _var(np.array([loads[c].note for c in codes], dtype=object), ("code",), "1",
                              "how the formula used the bore"),
            "h_j": _var(bore.h_j, (), "m", "bore height above the standing water in front of the face",
                        time_of_max=bore.t_h, gauge=inst.gauge),
            "v_j": _var(bore.v_j, (), "m s-1", "bore velocity towards the face", time_of_max=bore.t_v,
                        velocity_probe=inst.vprobe),
            "d_s": _var(bore.d_s, (), "m", "standing-water depth in front of the face before the bore"),
            "h_b": _var(bore.h_b, (), "m", "total flow depth d_s + h_j"),
            "froude": _var(bore.froude(scene.g), (), "1", "bore Froude number v_j / sqrt(g h_b)"),
            "loaded_width": _var(geom.width, (), "m", "loaded width b", rule=geom.width_rule),
            "wall_height": _var(geom.wall_height, (), "m", "face top above the bed at the face"),
            "gauge_elevation": _var(ext.elevation, ("time",), "m",
                                    f"free-surface elevation above still water at gauge '{inst.gauge}'"),
            "probe_velocity": _var(ext.velocity, ("time",), "m s-1",
                                   f"velocity towards the face at probe '{inst.vprobe}'"),
            "force_peak": _var(peak, (), f_units, f"peak simulated force on {geom.label}", time=t_peak),
            "force_peak_time": _var(t_peak, (), "s", "time of the peak simulated force"),
        }
        coords = {"code": ("code", codes, {"long_name": "design code (registry key)", "units": "1"}),
                  "time": ("time", t, {"units": "s", "long_name": "time"})}
        if force is not None:
            f_attrs = dict(ds["force"].attrs)
            f_attrs.setdefault("units", f_units)
            f_attrs.setdefault("long_name", "force on the face along its inward normal, sum of p*A")
            data["force"] = xr.Variable(("time", "surface"), force[:, None], attrs=f_attrs)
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
            "extraction_method": method_text,
            "extraction": METHOD,
            "gauge_bed_level": bed - still,
            "still_water_level": still,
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


# --------------------------------------------------------------------------------------
# Figure and tables
# --------------------------------------------------------------------------------------


def plot_design_codes(out: xr.Dataset, path: Path) -> Path:
    """Simulated face force with each code's prediction as a horizontal line; the bore extraction below."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = Figure(figsize=(8.0, 7.5), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax_f, ax_h, ax_u = fig.subplots(3, 1, sharex=True, gridspec_kw={"height_ratios": [2.2, 1, 1]})
    t = out["time"].values
    units = out["design_force"].attrs["units"]
    label = out.attrs.get("surface", "")
    if "force" in out:
        ax_f.plot(t, out["force"].values[:, 0], color="k", lw=1.0, label=f"simulated ({out.attrs.get('fluid_plugin')})")
        if np.isfinite(out["force_peak"].values):
            ax_f.plot([float(out["force_peak_time"])], [float(out["force_peak"])], "kv", ms=6)
    colors = [f"C{i}" for i in range(10)]
    for i, c in enumerate(out["code"].values):
        f = float(out["design_force"].sel(code=c))
        if not np.isfinite(f):
            continue
        flag = "" if int(out["in_range"].sel(code=c)) else " (out of range)"
        ax_f.axhline(f, color=colors[i % 10], ls="--", lw=1.2, label=f"{c}: {f:.4g} {units}{flag}")
    ax_f.set_ylabel(f"force [{units}]")
    ax_f.set_title(f"{label}: simulated force and design-code predictions")
    ax_f.legend(fontsize=7, loc="upper left")
    w0, w1 = out.attrs["window_start"], out.attrs["window_end"]
    for ax in (ax_f, ax_h, ax_u):
        ax.axvspan(w0, w1, color="0.9", zorder=0)
        ax.grid(alpha=0.3)
    ax_h.plot(t, out["gauge_elevation"].values, color="C0", lw=1.0)
    # h_j is the rise above the standing water: on land (bed above still water) the gauge's
    # elevation at h_j is h_j + the bed's height above still water
    ax_h.axhline(float(out["h_j"]) + max(0.0, float(out.attrs.get("gauge_bed_level", 0.0))), color="C0", ls=":",
                 lw=1)
    ax_h.set_ylabel("elevation [m]")
    ax_h.set_title(f"gauge {out.attrs['gauge']}: h_j = {float(out['h_j']):.4g} m, d_s = {float(out['d_s']):.4g} m "
                   "(shaded: impact window)", fontsize=9)
    ax_u.plot(t, out["probe_velocity"].values, color="C1", lw=1.0)
    ax_u.axhline(float(out["v_j"]), color="C1", ls=":", lw=1)
    ax_u.set_ylabel("velocity [m/s]")
    ax_u.set_xlabel("time [s]")
    ax_u.set_title(f"velocity probe {out.attrs['velocity_probe']}: v_j = {float(out['v_j']):.4g} m/s", fontsize=9)
    fig.savefig(path, dpi=120)
    return path


def _str(v) -> str:
    v = v.item() if hasattr(v, "item") else v
    return v.decode() if isinstance(v, bytes) else str(v)


def design_code_table(ds: xr.Dataset) -> list[dict]:
    """One row per code of a ``design_codes.nc`` dataset, for compare's table.

    Keys: ``code``, ``name``, ``force`` (design force over the loaded width, in
    ``force_units``: N, N m-1 in 2-D), ``force_per_width`` [N m-1], ``ratio`` (simulated
    peak / code), ``simulated_peak`` (same units as ``force``), ``force_units``,
    ``in_range`` (bool), ``warnings`` (text).
    """
    if "design_force" not in ds:
        return []
    units = str(ds["design_force"].attrs.get("units", "N"))
    peak = float(ds["force_peak"].values) if "force_peak" in ds else math.nan
    rows = []
    for i, c in enumerate(ds["code"].values):
        rows.append({
            "code": _str(c),
            "name": _str(ds["code_name"].values[i]) if "code_name" in ds else _str(c),
            "force": float(ds["design_force"].values[i]),
            "force_per_width": float(ds["design_force_per_width"].values[i]),
            "ratio": float(ds["ratio_simulated_to_code"].values[i]),
            "simulated_peak": peak,
            "force_units": units,
            "in_range": bool(int(ds["in_range"].values[i])) if "in_range" in ds else True,
            "warnings": _str(ds["range_warnings"].values[i]) if "range_warnings" in ds else "",
        })
    return rows


def design_code_rows(run_dir) -> list[dict]:
    """:func:`design_code_table` of ``<run_dir>/design_codes.nc``; [] when the run has none."""
    from .results import RunDir, read_dataset

    path = RunDir(Path(run_dir)).result("design_codes")
    if not path.is_file():
        return []
    return design_code_table(read_dataset(path))
