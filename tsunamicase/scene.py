"""The resolved, solver-agnostic scene: geometry as SI arrays and every probe expanded.

``resolve(case)`` turns a validated :class:`~tsunamicase.caseio.LoadedCase` into a
:class:`Scene`, checking what needs the whole case (water in the tank, probes in the
domain, panels naming existing faces) and collecting warnings for physically
doubtful input. The probes, gauges and velocity probes are expanded in
:mod:`tsunamicase.probes`; what the resolution steps share is :mod:`tsunamicase.resolving`.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from .caseio import CaseError, LoadedCase
from .files import data_file
from .probes import Gauges, PressureProbes, resolve_gauges, resolve_probes, resolve_velocity_probes
from .resolving import MAX_CELLS_PER_AXIS, Resolving, inside, vec
from .sensors import Sensors
from .structures import GeometryError, SceneStructure, build_structure, tank_structure
from .waves_check import check_wave

__all__ = ["Scene", "resolve", "emit_warnings", "Gauges", "PressureProbes"]


@dataclass
class Scene:
    name: str
    dim: int
    dp: float
    t_end: float
    output_interval: float
    checkpoint_wall_interval: float
    rho0: float
    g: float
    nu: float
    tank_lo: np.ndarray | None
    tank_hi: np.ndarray | None
    periodic_axis: int | None
    bed: np.ndarray | None  # (n, 2) polyline (x, z) or None (flat at the tank floor)
    water_blocks: list[tuple[np.ndarray, np.ndarray]]
    still_water: list[tuple[float, float, float]]  # (level, x_min, x_max)
    wave: object | None
    structures: list[SceneStructure]
    tank: SceneStructure | None
    probes: PressureProbes
    gauges: Gauges
    vprobe_names: list[str]
    vprobe_position: np.ndarray
    surfaces: dict[str, list[int]]  # "struct.face" -> indices into probes
    front_axis: int | None
    snapshot_interval: float | None
    case: LoadedCase
    paddle_motion: object | None = None  # tsunamicase.waves.PaddleMotion when the case has a wave maker
    initial_waves: dict = field(default_factory=dict)  # index into still_water -> waves.SolitaryProfile
    notes: list[str] = field(default_factory=list)  # what the resolved input implies (paddle stroke, ...)
    warnings: list[tuple[str, str]] = field(default_factory=list)
    sensors: Sensors = field(default_factory=Sensors)  # the point probes also read as sensors (sensors.py)

    @property
    def spec(self):
        return self.case.spec

    @property
    def axes(self) -> list[str]:
        return ["x", "z"] if self.dim == 2 else ["x", "y", "z"]

    @property
    def fluid(self):
        return self.spec.fluid

    @property
    def has_water(self) -> bool:
        return bool(self.water_blocks or self.still_water)

    def bed_z(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, float)
        floor = self.tank_lo[-1] if self.tank_lo is not None else 0.0
        if self.bed is None:
            return np.full(x.shape, floor)
        return np.maximum(np.interp(x, self.bed[:, 0], self.bed[:, 1]), floor)

    def structure(self, name: str) -> SceneStructure:
        if name == "tank" and self.tank is not None:
            return self.tank
        return next(s for s in self.structures if s.name == name)

    def inside_solid(self, pts: np.ndarray) -> np.ndarray:
        """True where a point lies inside a structure or below the bed."""
        m = np.zeros(len(pts), bool)
        for s in self.structures:
            if s.kind is not None:
                m |= s.contains(pts)
        if self.bed is not None:
            m |= pts[:, -1] < self.bed_z(pts[:, 0])
        return m

    def max_water_depth(self) -> float:
        """Largest initial water column height [m] (for the speed of sound)."""
        floor = self.tank_lo[-1] if self.tank_lo is not None else 0.0
        h = 0.0
        for lo, hi in self.water_blocks:
            h = max(h, hi[-1] - min(lo[-1], floor if self.bed is None else float(self.bed[:, 1].min())))
        for level, *_ in self.still_water:
            bed_min = floor if self.bed is None else max(floor, float(self.bed[:, 1].min()))
            h = max(h, level - bed_min)
        if self.wave is not None and hasattr(self.wave.spec, "depth"):
            h = max(h, self.wave.spec.depth)
        for prof in self.initial_waves.values():
            h = max(h, prof.depth + prof.height)
        return h


def resolve(case: LoadedCase) -> Scene:
    """Resolve a validated case into a scene; raise CaseError listing every problem."""
    problems: list[tuple[str, str]] = []
    warns: list[tuple[str, str]] = []
    try:
        scene = _resolve(case, problems, warns)
    except GeometryError as exc:
        problems.append((exc.key, str(exc)))
        scene = None
    if problems:
        raise CaseError(problems)
    scene.warnings = warns
    case.warnings = warns
    return scene


def _resolve_tank(r: Resolving) -> int | None:
    """The tank (r.lo, r.hi, r.tank), the periodic axis, the time and the bed."""
    s, dim, dp = r.s, r.dim, r.dp
    if s.domain is not None:
        lo = r.lo = vec(s.domain.tank.min, dim, "domain.tank.min", "the tank corner")
        hi = r.hi = vec(s.domain.tank.max, dim, "domain.tank.max", "the tank corner")
        n_axis = (hi - lo) / dp
        if np.any(n_axis > MAX_CELLS_PER_AXIS):
            raise GeometryError("domain.tank", f"the tank spans {n_axis.max():.3g} particle spacings along an axis; "
                                f"at most {MAX_CELLS_PER_AXIS:.0e} are supported (check the units: metres)")
        r.tank = tank_structure(lo, hi)
        for d in range(dim - 1):  # the particle lattice starts at the tank's min corner; the roof is open
            frac = n_axis[d] - math.floor(n_axis[d] + 1e-9)
            if 1e-6 < frac < 1 - 1e-6:
                axis = "xyz"[d] if dim == 3 else "x"
                r.warns.append(("domain.tank.max", f"the tank's {axis} extent ({hi[d] - lo[d]:.6g} m) is "
                                f"{n_axis[d]:.4g} dp, not a whole number: the SPH particle lattice puts its "
                                f"{axis}-max wall up to dp/2 ({0.5 * dp:.3g} m) from {hi[d]:.6g} m"))
    periodic = None
    if s.domain is not None and s.domain.periodic is not None:
        periodic = {"x": 0, "y": 1}[s.domain.periodic]
        if periodic == 1 and dim == 2:
            r.problems.append(("domain.periodic", "axis y needs dimension 3"))
    if s.time.output_interval > s.time.end:
        r.problems.append(("time.output_interval", f"must not exceed time.end ({s.time.end} s)"))
    r.bed = np.asarray(s.bathymetry.profile, float) if s.bathymetry is not None else None
    if r.bed is not None and r.lo is not None:
        if r.bed[:, 0].min() > r.lo[0] + r.tol or r.bed[:, 0].max() < r.hi[0] - r.tol:
            r.warns.append(("bathymetry.profile", "the profile does not span the tank; it is held flat beyond its "
                            "ends"))
    return periodic


def _resolve_water(r: Resolving):
    """(blocks, still water) of the case, each checked against the tank and the bed."""
    lo, hi, tol, problems = r.lo, r.hi, r.tol, r.problems
    blocks, still = [], []
    for i, w in enumerate(r.s.water):
        if w.block is not None:
            blo = vec(w.block.min, r.dim, f"water.{i}.block.min", "the block corner")
            bhi = vec(w.block.max, r.dim, f"water.{i}.block.max", "the block corner")
            if not (inside(blo, lo, hi, tol) and inside(bhi, lo, hi, tol)):
                problems.append((f"water.{i}.block", f"water block {blo.tolist()}..{bhi.tolist()} lies outside "
                                 f"the tank {lo.tolist()}..{hi.tolist()}"))
            blocks.append((blo, bhi))
        else:
            st = w.still
            x0 = st.x_min if st.x_min is not None else lo[0]
            x1 = st.x_max if st.x_max is not None else hi[0]
            if st.level > hi[-1] + tol or st.level < lo[-1] - tol:
                problems.append((f"water.{i}.still.level", f"level {st.level} m lies outside the tank height "
                                 f"{lo[-1]}..{hi[-1]} m"))
            if x0 < lo[0] - tol or x1 > hi[0] + tol or x1 <= x0:
                problems.append((f"water.{i}.still", f"x range {x0}..{x1} m must lie inside the tank "
                                 f"{lo[0]}..{hi[0]} m"))
            xs = np.linspace(x0, x1, 200)
            if np.all(r.bed_z(xs) >= st.level):
                problems.append((f"water.{i}.still.level", "the bed lies above this level everywhere: no water"))
            if st.solitary is not None:
                r.waves[len(still)] = _initial_solitary(r, st, i, x0, x1)
            still.append((float(st.level), float(x0), float(x1)))
    return blocks, still


def _initial_solitary(r: Resolving, st, i: int, x0: float, x1: float):
    """The solitary wave of ``water[i].still.solitary``, checked: inside its water, unbroken, whole."""
    from .waves import SolitaryProfile

    sw, key = st.solitary, f"water.{i}.still.solitary"
    depth = sw.depth if sw.depth is not None else float(st.level - r.bed_z(np.array([sw.crest_x]))[0])
    if depth <= 0:
        r.problems.append((key + ".crest_x", f"the bed at x = {sw.crest_x} m lies above the still water: no depth "
                           "for the wave"))
        return None
    prof = SolitaryProfile(sw.height, depth, sw.crest_x, r.s.fluid.gravity)
    if not x0 <= sw.crest_x <= x1:
        r.problems.append((key + ".crest_x", f"the crest x = {sw.crest_x} m lies outside its water {x0}..{x1} m"))
    if sw.height / depth > 0.78:
        r.problems.append((key + ".height", f"H/h = {sw.height / depth:.3g}: a solitary wave breaks above about "
                           "0.78 (McCowan); the theory gives no wave to start from"))
    elif sw.height / depth > 0.6:
        r.warns.append((key + ".height", f"H/h = {sw.height / depth:.3g}: first-order theory is poor this high; "
                        "the wave will reshape as it runs"))
    if sw.crest_x - prof.half_length < x0 or sw.crest_x + prof.half_length > x1:
        r.warns.append((key + ".crest_x", f"the wave's effective length ({2 * prof.half_length:.3g} m) does not fit "
                        f"in its water {x0}..{x1} m around the crest: the wave is cut off"))
    return prof


def _resolve_structures(r: Resolving) -> list[SceneStructure]:
    lo, hi, dp = r.lo, r.hi, r.dp
    structures = []
    for i, st in enumerate(r.s.structures):
        try:
            ss = build_structure(st, i, r.dim, lo, hi, r.bed_z, r.case.base_dir)
        except GeometryError as exc:
            r.problems.append((exc.key, str(exc)))
            continue
        if ss.kind is not None and lo is None:
            r.problems.append((f"structures.{i}", "a structure in the flow needs domain.tank"))
        elif ss.kind is not None and not (inside(ss.lo, lo, hi, 1e-6) and inside(ss.hi, lo, hi, 1e-6)):
            r.problems.append((f"structures.{i}.{ss.kind}", f"structure '{st.name}' extends outside the domain "
                               f"{lo.tolist()}..{hi.tolist()} (its bounds {np.round(ss.lo, 6).tolist()}.."
                               f"{np.round(ss.hi, 6).tolist()})"))
        if ss.kind is not None and ss.min_size < 10 * dp:
            r.warns.append((f"structures.{i}", f"dp = {dp} m is coarser than a tenth of the smallest dimension of "
                            f"'{st.name}' ({ss.min_size:.4g} m): fewer than 10 particles across it"))
        structures.append(ss)
    return structures


def _resolve_wave(r: Resolving):
    """The paddle's motion (None without a wave maker) and the notes it implies."""
    s, wave, notes = r.s, r.s.wave, []
    if wave is None:
        return None, notes
    motion = check_wave(wave, r.lo, r.hi, r.dim, r.problems, r.warns, s.fluid.gravity, r.case.base_dir, s.time.end)
    if motion is not None:
        notes.append(f"paddle ({wave.kind}): stroke {motion.stroke:.4g} m, peak velocity "
                     f"{motion.max_velocity:.4g} m/s, " + ", ".join(
                         f"{k} {v:.4g}" for k, v in motion.info.items() if isinstance(v, float)))
    return motion, notes


def _resolve(case, problems, warns) -> Scene:
    r = Resolving(case, problems, warns)
    s, dim = r.s, r.dim
    periodic = _resolve_tank(r)
    blocks, still = _resolve_water(r)
    structures = _resolve_structures(r)
    by_name = {ss.name: ss for ss in structures}
    if r.tank is not None:
        by_name.setdefault("tank", r.tank)
    ps = resolve_probes(r, by_name)
    probes = ps.done()
    gauges = resolve_gauges(r, blocks, still)
    vnames, vpos = resolve_velocity_probes(r)
    motion, notes = _resolve_wave(r)

    front_axis = None
    if s.requests.front is not None:
        front_axis = {"x": 0, "y": 1}[s.requests.front.axis]
        if front_axis == 1 and dim == 2:
            problems.append(("requests.front.axis", "axis y needs dimension 3"))
    for i, ref in enumerate(s.references):  # a record compare will read: it must be there
        _, why = data_file(case.base_dir, ref.file, "reference file", confine=False)
        if why:
            problems.append((f"references.{i}.file", why))
    if s.wave is not None and not (blocks or still):
        problems.append(("wave", "a wave maker needs water in front of it (water: still water over the bed)"))
    if (s.requests.pressure or s.requests.elevation or s.requests.velocity or s.requests.front
            or s.requests.force or s.requests.crosscheck) and not (blocks or still or s.wave):
        problems.append(("water", "the case requests fluid measurements but has no water"))

    return Scene(
        name=s.name, dim=dim, dp=r.dp, t_end=s.time.end, output_interval=s.time.output_interval,
        checkpoint_wall_interval=s.time.checkpoint_wall_interval, rho0=s.fluid.density, g=s.fluid.gravity,
        nu=s.fluid.kinematic_viscosity, tank_lo=r.lo, tank_hi=r.hi, periodic_axis=periodic, bed=r.bed,
        water_blocks=blocks, still_water=still, wave=s.wave, structures=structures, tank=r.tank, probes=probes,
        gauges=gauges, vprobe_names=vnames, vprobe_position=vpos, surfaces=ps.surfaces, front_axis=front_axis,
        paddle_motion=motion, notes=notes, initial_waves={k: v for k, v in r.waves.items() if v is not None},
        snapshot_interval=s.requests.snapshots.interval if s.requests.snapshots else None, case=case,
        sensors=ps.sensors)


def emit_warnings(scene: Scene) -> None:
    for key, msg in scene.warnings:
        warnings.warn(f"{key}: {msg}", stacklevel=2)
