"""The bore in front of a face from the fluid plugin's own measurements: the face's geometry, the
gauge and velocity probe upstream of it, and the impact window (the rule is the plugin's module
docstring and docs/design_codes.md)."""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from tsunamicase.plugin_api import PluginError

from . import formulas as dc

THRESHOLD_FRACTION = 0.05  # wet threshold and force-rise threshold, fractions of the largest rise
WINDOW_FACTOR = 2.0  # window = WINDOW_FACTOR x the gauge-to-face travel time
METHOD = "max"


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
