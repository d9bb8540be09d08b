"""The measurements of a scene, expanded: pressure probes (points and the samples of face panels),
elevation gauges and velocity probes, each checked against the domain and the structures.

Every plugin measures at the probes listed here, with the same names, positions, normals and
tributary weights (m² in 3-D, m per metre of width in 2-D), so a face force is ``F = sum(p_i w_i)``
whichever solver made ``p``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .resolving import Resolving, inside, vec
from .sections import plugin_requests
from .sensors import SAG_SHARE, Sensors, face_layout
from .structures import GeometryError, SceneStructure

MAX_PANEL_PROBES = 1e6  # probes on one face; the shipped cases' largest face holds ~2,000


@dataclass
class PressureProbes:
    names: list[str] = field(default_factory=list)
    position: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    normal: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    weight: np.ndarray = field(default_factory=lambda: np.zeros(0))
    surface: list[str] = field(default_factory=list)  # "struct.face" or "" for point probes


@dataclass
class Gauges:
    names: list[str] = field(default_factory=list)
    position: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))  # (x,) in 2-D, (x, y) in 3-D
    bed: np.ndarray = field(default_factory=lambda: np.zeros(0))  # bed elevation under the gauge [m]
    still_level: float = 0.0  # elevation of still water [m]; elevation is reported relative to it


class ProbeSet:
    """The pressure probes as they are added: named points and the samples of face panels."""

    def __init__(self, r: Resolving, by_name: dict[str, SceneStructure]):
        self.r, self.by_name = r, by_name
        self.probes = PressureProbes(position=np.zeros((0, r.dim)), normal=np.zeros((0, r.dim)))
        self.pos, self.nrm, self.wts = [], [], []
        self.surfaces: dict[str, list[int]] = {}
        self.sensors = Sensors(points=np.zeros((0, r.dim)), normals=np.zeros((0, r.dim)))
        self._spts, self._snrm, self._sown, self._swts, self._sdia = [], [], [], [], []

    def add_panel(self, struct, face, spacing, key):
        label = f"{struct}.{face}"
        if label in self.surfaces:
            return
        ss = self.by_name.get(struct)
        if ss is None:
            self.r.problems.append((key + ".structure", f"no structure named '{struct}' (have {sorted(self.by_name)})"))
            return
        if face not in ss.faces:
            self.r.problems.append((key + ".face", f"structure '{struct}' has no face '{face}' (faces: "
                                    f"{sorted(ss.faces)})"))
            return
        dp = self.r.dp
        with np.errstate(over="ignore", invalid="ignore"):
            n_probes = ss.faces[face].area / (spacing or dp) ** (self.r.dim - 1)
        if spacing is not None and spacing < 0.25 * dp:
            self.r.problems.append((key + ".spacing", f"panel spacing {spacing:g} m is under dp/4 ({0.25 * dp:g} m): "
                                    f"the solver resolves nothing finer than dp, and the panel would hold "
                                    f"{n_probes:.3g} probes"))
            return
        if not n_probes <= MAX_PANEL_PROBES:
            self.r.problems.append((key, f"face '{label}' would hold {n_probes:.3g} panel probes at a spacing of "
                                    f"{spacing or dp:g} m, more than {MAX_PANEL_PROBES:.0e}: check the structure's "
                                    "size and the spacing"))
            return
        smp = ss.faces[face].sample(spacing or dp)
        idx = []
        for k in range(len(smp.points)):
            idx.append(len(self.probes.names))
            self.probes.names.append(f"{label}.{k:03d}")
            self.probes.surface.append(label)
            self.pos.append(smp.points[k])
            self.nrm.append(smp.normals[k])
            self.wts.append(smp.weights[k])
        self.surfaces[label] = idx

    def face_of(self, p):
        """(label, face) of the face the point lies on (within 1e-6 of the domain scale), else None."""
        best, out = 1e-6 * max(1.0, float(np.abs(p).max())), None
        for ss in self.by_name.values():
            for fname, f in ss.faces.items():
                d = float(f.distance(p[None])[0])
                if d <= best:
                    best, out = d, (f"{ss.name}.{fname}", f)
        return out

    def snap_normal(self, p):
        """The normal of the face the point lies on, else zero."""
        on = self.face_of(p)
        return on[1].normal_at(p) if on is not None else np.zeros(self.r.dim)

    def add_sensor(self, name, p, sensor, key):
        """The point probe ``name`` read as a sensor too: its face's points on the face it lies on."""
        on = self.face_of(p)
        if on is None:
            self.r.problems.append((key, f"a sensor sits on a wall or a structure's face; probe '{name}' at "
                                    f"{p.tolist()} lies on none (put 'at' on the face)"))
            return
        label, face = on
        pts, wts = face_layout(p, face.normal_at(p), sensor.diameter, self.r.dp)
        off = face.distance(pts)
        if off.max() > SAG_SHARE * sensor.diameter + 1e-6 * max(1.0, float(np.abs(p).max())):
            self.r.problems.append((key + ".diameter", f"sensor '{name}' ({sensor.diameter:g} m across) reaches "
                                    f"{off.max():.3g} m off the face '{label}' it sits on: past an edge or its end, "
                                    "or on a face too curved for it"))
            return
        rates = {self.sensors.rate, float(sensor.rate)} - {None}
        if len(rates) > 1:
            self.r.problems.append((key + ".rate", f"all sensors of a case sample at one rate: {sensor.rate:g} Hz "
                                    f"here, {self.sensors.rate:g} Hz before"))
            return
        ss = self.sensors
        ss.rate = float(sensor.rate)
        ss.names.append(name)
        ss.probe.append(len(self.probes.names) - 1)
        self._sdia.append(float(sensor.diameter))
        self._spts.append(pts)
        self._snrm.append(np.array([face.normal_at(q) for q in pts]))
        self._sown.append(np.full(len(pts), len(ss.names) - 1))
        self._swts.append(wts)

    def add_point(self, name, p):
        self.probes.names.append(name)
        self.probes.surface.append("")
        self.pos.append(p)
        self.nrm.append(self.snap_normal(p))
        self.wts.append(0.0)

    def done(self) -> PressureProbes:
        if self.pos:
            self.probes.position, self.probes.normal = np.array(self.pos), np.array(self.nrm)
            self.probes.weight = np.array(self.wts)
        if self._spts:
            ss = self.sensors
            ss.points, ss.normals = np.concatenate(self._spts), np.concatenate(self._snrm)
            ss.owner, ss.weight, ss.diameter = np.concatenate(self._sown), np.concatenate(self._swts), \
                np.array(self._sdia)
        names = self.probes.names
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            self.r.problems.append(("requests.pressure", f"duplicate probe names {sorted(dup)}"))
        return self.probes


def resolve_probes(r: Resolving, by_name) -> ProbeSet:
    """Point probes, panels of the force requests, of loaded structures and of plugin requests, in that order."""
    s, lo, hi = r.s, r.lo, r.hi
    ps = ProbeSet(r, by_name)
    for i, pr in enumerate(s.requests.pressure):
        key = f"requests.pressure.{i}"
        if hasattr(pr, "panel"):
            ps.add_panel(pr.panel.structure, pr.panel.face, pr.panel.spacing, key + ".panel")
            continue
        try:
            p = vec(pr.at, r.dim, key + ".at")
        except GeometryError as exc:
            r.problems.append((exc.key, str(exc)))
            continue
        if lo is not None and not inside(p, lo, hi, 1e-6):
            r.problems.append((key + ".at", f"probe '{pr.name}' at {p.tolist()} lies outside the domain "
                               f"{lo.tolist()}..{hi.tolist()}"))
        ps.add_point(pr.name, p)
        if getattr(pr, "sensor", None) is not None:
            ps.add_sensor(pr.name, p, pr.sensor, key + ".sensor")
    for i, fr in enumerate(s.requests.force):
        for face in fr.faces:
            ps.add_panel(fr.structure, face, fr.spacing, f"requests.force.{i}")
    for i, st in enumerate(s.structures):
        if st.response is not None and st.response.needs_fluid():
            for face in st.response.loaded_faces():
                ps.add_panel(st.name, face, None, f"structures.{i}.response.faces")
    for key, value, _, _ in plugin_requests(s):  # what a plugin's request needs of the scene (its hooks)
        for struct, face, where in (value.panels(s) if hasattr(value, "panels") else []):
            ps.add_panel(struct, face, None, where)
        r.problems.extend(value.problems(s) if hasattr(value, "problems") else [])
    return ps


def resolve_gauges(r: Resolving, blocks, still) -> Gauges:
    dim, lo, hi = r.dim, r.lo, r.hi
    gauges = Gauges(position=np.zeros((0, dim - 1)))
    gpos = []
    for i, g in enumerate(r.s.requests.elevation):
        key = f"requests.elevation.{i}"
        if dim == 3 and g.y is None:
            r.problems.append((key + ".y", "a 3-D gauge needs y"))
            continue
        p = np.array([g.x] if dim == 2 else [g.x, g.y], float)
        if lo is not None and not inside(p, lo[:-1], hi[:-1], 1e-6):
            r.problems.append((key, f"gauge '{g.name}' at {p.tolist()} lies outside the domain"))
        gauges.names.append(g.name)
        gpos.append(p)
    if gpos:
        gauges.position = np.array(gpos)
        gauges.bed = r.bed_z(gauges.position[:, 0])
    levels = [lv for lv, *_ in still]
    if levels:
        gauges.still_level = float(max(levels))
    elif blocks:
        gauges.still_level = float(lo[-1]) if lo is not None else 0.0
    return gauges


def resolve_velocity_probes(r: Resolving):
    vnames, vpos = [], []
    for i, v in enumerate(r.s.requests.velocity):
        key = f"requests.velocity.{i}.at"
        try:
            p = vec(v.at, r.dim, key)
        except GeometryError as exc:
            r.problems.append((exc.key, str(exc)))
            continue
        if r.lo is not None and not inside(p, r.lo, r.hi, 1e-6):
            r.problems.append((key, f"velocity probe '{v.name}' at {p.tolist()} lies outside the domain"))
        vnames.append(v.name)
        vpos.append(p)
    return vnames, np.array(vpos) if vpos else np.zeros((0, r.dim))
