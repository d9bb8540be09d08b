"""Pydantic models of the case file.

Every field's description names its unit. Unknown keys are rejected everywhere
(``extra="forbid"``). Checks that need the whole case (water inside the tank, a
probe inside the domain, a panel naming an existing face) live in
:mod:`tsunamicase.scene`, which turns a :class:`CaseSpec` into a resolved scene.
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, field_validator, model_validator

from .schema_fem import FemOptions, Response
from .schema_waves import WaveSource

SCHEMA_VERSION = 1


class Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


Vec = Annotated[list[float], Field(min_length=2, max_length=3)]


class Resolution(Strict):
    dp: PositiveFloat = Field(..., description="initial particle spacing [m]; OpenFOAM cells derive from it")


class Time(Strict):
    end: PositiveFloat = Field(..., description="physical time simulated [s]")
    output_interval: PositiveFloat = Field(0.01, description="interval between sampled outputs [s]")
    checkpoint_wall_interval: PositiveFloat = Field(
        300.0, description="wall-clock interval between checkpoints of the full state [s]")


class Fluid(Strict):
    density: PositiveFloat = Field(1000.0, description="reference density rho0 [kg m-3]")
    gravity: PositiveFloat = Field(9.81, description="gravitational acceleration, acting along -z [m s-2]")
    kinematic_viscosity: float = Field(1.0e-6, ge=0, description="kinematic viscosity [m2 s-1]")


class Box(Strict):
    min: Vec = Field(..., description="lower corner (x, z) in 2-D or (x, y, z) in 3-D [m]")
    max: Vec = Field(..., description="upper corner [m]")

    @model_validator(mode="after")
    def _ordered(self):
        if len(self.min) != len(self.max):
            raise ValueError("min and max must have the same length")
        if any(b <= a for a, b in zip(self.min, self.max)):
            raise ValueError("every component of max must exceed min")
        return self


class Domain(Strict):
    tank: Box = Field(..., description="the tank: walls on every side, open roof [m]")
    periodic: Literal["x", "y"] | None = Field(None, description="axis along which the domain is periodic")


class Bathymetry(Strict):
    profile: list[Annotated[list[float], Field(min_length=2, max_length=2)]] = Field(
        ..., min_length=2, description="bed polyline (x, z) [m], x increasing; extruded across y in 3-D")

    @field_validator("profile")
    @classmethod
    def _increasing(cls, v):
        xs = [p[0] for p in v]
        if any(b <= a for a, b in zip(xs, xs[1:])):
            raise ValueError("profile x values must be strictly increasing")
        return v


class StillWater(Strict):
    level: float = Field(..., description="absolute elevation z of the still-water surface [m]")
    x_min: float | None = Field(None, description="still water starts at this x [m] (default: tank start)")
    x_max: float | None = Field(None, description="still water ends at this x [m] (default: tank end)")


class WaterBlock(Strict):
    block: Box | None = Field(None, description="a box of water [m]")
    still: StillWater | None = Field(None, description="still water over the bed up to a level [m]")

    @model_validator(mode="after")
    def _one(self):
        if (self.block is None) == (self.still is None):
            raise ValueError("give exactly one of 'block' or 'still'")
        return self


# ---------------------------------------------------------------- structures
class WallGeom(Strict):
    x: float = Field(..., description="x of the wall's front (seaward) face [m]")
    thickness: PositiveFloat = Field(..., description="wall thickness along x [m]")
    height: PositiveFloat = Field(..., description="height of the wall above its base [m]")
    base: float | None = Field(None, description="z of the wall's base [m] (default: the bed at x)")
    y_min: float | None = Field(None, description="3-D: wall starts at this y [m] (default: tank side)")
    y_max: float | None = Field(None, description="3-D: wall ends at this y [m] (default: tank side)")


class BoxGeom(Strict):
    center: Vec = Field(..., description="centre of the box's footprint at its base height: (x, z_base) in 2-D, "
                        "(x, y, z_base) in 3-D [m]")
    size: Vec = Field(..., description="edge lengths (along x, z) in 2-D or (x, y, z) in 3-D, before yaw [m]")
    yaw_deg: float = Field(0.0, description="rotation about the vertical axis, counter-clockwise [deg] (3-D)")

    @field_validator("size")
    @classmethod
    def _pos(cls, v):
        if any(s <= 0 for s in v):
            raise ValueError("sizes must be positive")
        return v


class CylinderGeom(Strict):
    center: Annotated[list[float], Field(min_length=3, max_length=3)] = Field(
        ..., description="centre of the base (x, y, z) [m] (3-D only)")
    radius: PositiveFloat = Field(..., description="radius [m]")
    height: PositiveFloat = Field(..., description="height [m]")


class ProfileGeom(Strict):
    points: list[Annotated[list[float], Field(min_length=2, max_length=2)]] = Field(
        ..., min_length=2, description="section polyline (x, z) of the structure's seaward surface, from toe to "
        "crest [m]; the solid lies behind/below it (x may fold back, e.g. a recurve)")
    faces: dict[str, Annotated[list[int], Field(min_length=2, max_length=2)]] = Field(
        default_factory=dict, description="named faces as [first, last] point indices (default: one face 'face' "
        "over the whole polyline)")
    y_min: float | None = Field(None, description="3-D: extrusion starts at this y [m] (default: tank side)")
    y_max: float | None = Field(None, description="3-D: extrusion ends at this y [m] (default: tank side)")


class StlGeom(Strict):
    path: str = Field(..., description="STL file (ASCII or binary), metres, relative to the case file (3-D only)")
    translate: Annotated[list[float], Field(min_length=3, max_length=3)] = Field(
        default_factory=lambda: [0.0, 0.0, 0.0], description="translation applied to the STL [m]")


class Structure(Strict):
    name: str = Field(..., pattern=r"^[A-Za-z_][A-Za-z0-9_\-]*$", description="unique structure name")
    wall: WallGeom | None = Field(None, description="a vertical wall across the flume")
    box: BoxGeom | None = Field(None, description="a box (cube, house), yawed in 3-D")
    cylinder: CylinderGeom | None = Field(None, description="a vertical circular cylinder (3-D)")
    profile: ProfileGeom | None = Field(None, description="a section profile such as a recurve seawall")
    stl: StlGeom | None = Field(None, description="a closed surface from an STL file (3-D)")
    response: Response | None = Field(None, description="ask for the structure's response (structure.response)")

    @model_validator(mode="after")
    def _one_geometry(self):
        kinds = [k for k in GEOMETRY_KINDS if getattr(self, k) is not None]
        if len(kinds) > 1:
            raise ValueError(f"give one geometry, not {kinds}")
        if not kinds and self.response is None:
            raise ValueError(f"give a geometry (one of {list(GEOMETRY_KINDS)}) or a response model")
        return self

    @property
    def kind(self) -> str | None:
        for k in GEOMETRY_KINDS:
            if getattr(self, k) is not None:
                return k
        return None


GEOMETRY_KINDS = ("wall", "box", "cylinder", "profile", "stl")


# ---------------------------------------------------------------- requests
class PointProbe(Strict):
    name: str = Field(..., description="probe name")
    at: Vec = Field(..., description="position [m]; on a wall or structure face it measures that face")


class PanelSpec(Strict):
    structure: str = Field(..., description="structure name, or 'tank' for the tank walls")
    face: str = Field(..., description="face name (box: front/back/left/right/top; wall: front/back/top; "
                      "tank: xmin/xmax/ymin/ymax/zmin; profile: as named)")
    spacing: PositiveFloat | None = Field(None, description="probe spacing on the face [m] (default dp)")


class PanelProbe(Strict):
    panel: PanelSpec


class Gauge(Strict):
    name: str = Field(..., description="gauge name")
    x: float = Field(..., description="x of the vertical gauge line [m]")
    y: float | None = Field(None, description="y of the gauge line [m] (3-D)")


class ForceRequest(Strict):
    structure: str = Field(..., description="structure name or 'tank'")
    faces: list[str] = Field(..., min_length=1, description="faces whose panel pressures are summed")
    spacing: PositiveFloat | None = Field(None, description="panel probe spacing [m] (default dp)")


class FrontRequest(Strict):
    axis: Literal["x", "y"] = Field("x", description="axis along which the surge front is tracked")


class SnapshotRequest(Strict):
    interval: PositiveFloat = Field(..., description="interval between VTK snapshots [s]")


DESIGN_CODE_NAMES = ("fema_hydrostatic", "fema_drag", "cross", "cross_dry", "osu", "asakura", "fujima",
                     "ocadi", "cch", "usace", "okada", "okada_breaking", "hiroi")


class DesignCodesRequest(Strict):
    codes: list[Literal[DESIGN_CODE_NAMES]] = Field(..., min_length=1, description="formulas to evaluate")
    structure: str | None = Field(None, description="structure whose face force is compared (default: first)")
    face: str = Field("front", description="face compared")
    gauge: str | None = Field(None, description="elevation gauge giving the bore height (default: nearest upstream)")
    velocity_probe: str | None = Field(None, description="velocity probe giving the bore velocity (default: nearest)")
    width: PositiveFloat | None = Field(None, description="loaded width b [m] (default: the face width; 1 in 2-D)")


class Requests(Strict):
    pressure: list[Union[PointProbe, PanelProbe]] = Field(default_factory=list, description="pressure probes [Pa]")
    elevation: list[Gauge] = Field(default_factory=list, description="free-surface gauges [m]")
    velocity: list[PointProbe] = Field(default_factory=list, description="velocity probes [m s-1]")
    force: list[ForceRequest] = Field(default_factory=list, description="forces on faces [N; N m-1 in 2-D]")
    front: FrontRequest | None = Field(None, description="surge front position [m]")
    snapshots: SnapshotRequest | None = Field(None, description="VTK snapshots for ParaView")
    crosscheck: list[Literal["openfoam"]] = Field(default_factory=list, description="reference solvers to run")
    design_codes: list[Literal[DESIGN_CODE_NAMES]] | DesignCodesRequest | None = Field(
        None, description="design-code formulas evaluated from the simulated bore")

    def design_codes_request(self) -> DesignCodesRequest | None:
        if self.design_codes is None:
            return None
        if isinstance(self.design_codes, list):
            return DesignCodesRequest(codes=self.design_codes) if self.design_codes else None
        return self.design_codes


# ---------------------------------------------------------------- solver options
class Viscosity(Strict):
    artificial: float | None = Field(0.01, ge=0, description="Monaghan artificial viscosity alpha [1]; null: off")
    laminar_sps: bool = Field(False, description="laminar + SPS turbulence (uses fluid.kinematic_viscosity)")
    boundary_factor: float = Field(1.0, ge=0, description="factor on the viscous terms between fluid and boundary "
                                   "particles (DualSPHysics' ViscoBoundFactor); 0: the walls exert no shear [1]")


class DensityDiffusion(Strict):
    kind: Literal["fourtakas", "molteni", "none"] = Field("fourtakas", description="delta-SPH variant")
    delta: float = Field(0.1, ge=0, description="delta coefficient [1]")


class SPHOptions(Strict):
    kernel: Literal["wendland", "cubic"] = Field("wendland", description="smoothing kernel")
    integrator: Literal["symplectic", "verlet"] = Field("symplectic", description="time integrator")
    verlet_steps: int = Field(20, ge=1, description="verlet: an Euler step every this many steps, which damps "
                              "the leapfrog's odd-even mode (DualSPHysics' VerletSteps) [steps]")
    cfl: PositiveFloat = Field(0.2, le=1.0, description="Courant number of the variable time step [1]")
    coef_sound: PositiveFloat = Field(10.0, description="c0 = coef_sound * sqrt(g h_max) [1]")
    sound_speed: PositiveFloat | None = Field(None, description="c0 given directly [m s-1] (overrides coef_sound)")
    coef_h: PositiveFloat = Field(1.0, description="h = coef_h * sqrt(dim) * dp [1]")
    viscosity: Viscosity = Field(default_factory=Viscosity, description="viscosity terms")
    density_diffusion: DensityDiffusion | float | None = Field(
        default_factory=DensityDiffusion, description="density diffusion: a delta (Fourtakas), an object, or null")
    shepard_every: int = Field(0, ge=0, description="Shepard density filter every N steps (0: off) [steps]")
    xsph: float | None = Field(None, ge=0, le=1, description="XSPH epsilon [1]; null: off")
    boundary: Literal["dbc", "mdbc"] = Field("dbc", description="boundary particles: 'dbc' (density by continuity, "
                                             "DualSPHysics' classic DBC) or 'mdbc' (density from a ghost node "
                                             "mirrored into the fluid, English et al. 2021)")
    mdbc_order: Literal[0, 1] = Field(0, description="mdbc ghost density: 0 the Shepard pressure plus the "
                                      "hydrostatic difference, 1 English et al.'s first-order (linearly "
                                      "extrapolated) density")
    mdbc_own_pressure: bool = Field(False, description="mdbc: no boundary particle's pressure under what its own "
                                    "fluid neighbours give (their Shepard pressure plus the hydrostatic "
                                    "difference, Adami et al. 2012), so that fluid reaching into a wall where "
                                    "the ghost nodes see none is pushed back (needs boundary: mdbc)")
    boundary_layers: int | None = Field(None, ge=1, description="boundary particle layers (default: enough for "
                                        "the kernel support)")
    probe_offset: float | None = Field(None, ge=0, description="wall probes sample this many dp into the fluid "
                                       "along the face normal [dp] (default: one smoothing length h)")
    probe_wet_threshold: float = Field(0.5, gt=0, le=1, description="kernel sum below which a probe reads dry "
                                       "(DualSPHysics' KClimit) [1]")
    dt_floor: PositiveFloat = Field(1e-4, description="stop as diverged when dt < dt_floor * starting dt [1]")
    wall_function: bool = Field(False, description="the walls' shear from the smooth-wall law of the wall (Spalding "
                                "1961) at mDBC's ghost nodes, in place of the viscous terms between fluid and "
                                "boundary particles (needs boundary: mdbc)")
    tensile_correction: float | None = Field(None, ge=0, description="Monaghan's (2000) artificial pressure "
                                             "against the tensile instability: epsilon of R = eps |P|/rho^2 for "
                                             "negative pressures, 0.2 in his paper [1]; null: off")

    @model_validator(mode="after")
    def _mdbc_options_need_mdbc(self):
        if self.wall_function and self.boundary != "mdbc":
            raise ValueError("wall_function: needs boundary: mdbc (the shear is applied at its ghost nodes), "
                             f"got boundary: {self.boundary}")
        if self.mdbc_own_pressure and self.boundary != "mdbc":
            raise ValueError(f"mdbc_own_pressure: needs boundary: mdbc, got boundary: {self.boundary}")
        return self

    def diffusion(self) -> DensityDiffusion | None:
        d = self.density_diffusion
        if d is None:
            return None
        if isinstance(d, (int, float)):
            return DensityDiffusion(kind="fourtakas", delta=float(d)) if d > 0 else None
        return None if d.kind == "none" or d.delta == 0 else d


class OpenFOAMOptions(Strict):
    cells_per_dp: PositiveFloat = Field(1.0, description="mesh cells per particle spacing dp [1]")
    max_co: PositiveFloat = Field(0.5, description="maximum Courant number [1]")
    max_alpha_co: PositiveFloat = Field(0.5, description="maximum interface Courant number [1]")
    threads: int = Field(1, ge=1, description="MPI processes (simple decomposition) [1]")
    keep_case: bool = Field(True, description="keep the OpenFOAM case directory in the run directory")
    mesh: Literal["auto", "blockmesh", "castellated"] = Field(
        "auto", description="mesh: blockmesh (box tank), castellated (stepped, orthogonal: beds and structures); "
        "auto picks blockmesh when nothing lies inside the tank")
    air_density: PositiveFloat = Field(1.2, description="density of the air phase [kg m-3]")
    surface_tension: float = Field(0.07, ge=0, description="water-air surface tension [N m-1]")
    wave_model: Literal["auto", "StokesI", "StokesII", "StokesV", "cnoidal", "streamFunction", "Boussinesq",
                        "Grimshaw", "McCowan"] = Field(
        "auto", description="v1912 wave model of the inlet for the case's wave maker (auto: chosen from H, T, depth; "
        "see docs/openfoam.md)")
    wave_absorption: bool = Field(True, description="active absorption at the wave inlet (v1912 activeAbsorption)")


class SolverOptions(Strict):
    sph: SPHOptions = Field(default_factory=SPHOptions, description="SPH plugin options")
    fem: FemOptions = Field(default_factory=FemOptions, description="FE plugin options")
    openfoam: OpenFOAMOptions = Field(default_factory=OpenFOAMOptions, description="OpenFOAM plugin options")
    fluid: Literal["sph", "openfoam"] = Field("sph", description="which plugin provides the fluid effects")


class CaseSpec(Strict):
    schema_version: Literal[1] = Field(..., description="case-file schema version")
    name: str = Field(..., pattern=r"^[A-Za-z0-9_.\-]+$", description="case name (run directory name)")
    description: str = Field("", description="free text")
    dimension: Literal[2, 3] = Field(..., description="2 (x, z) or 3 (x, y, z)")
    resolution: Resolution
    time: Time
    fluid: Fluid = Field(default_factory=Fluid)
    domain: Domain | None = Field(None, description="the fluid domain (required when there is water)")
    bathymetry: Bathymetry | None = Field(None, description="bed profile (default: flat bed at the tank floor)")
    water: list[WaterBlock] = Field(default_factory=list, description="initial water")
    wave: WaveSource | None = Field(None, description="wave maker")
    structures: list[Structure] = Field(default_factory=list, description="structures in the flow")
    requests: Requests = Field(default_factory=Requests, description="what to measure and compute")
    solver: SolverOptions = Field(default_factory=SolverOptions, description="options per plugin")

    @model_validator(mode="after")
    def _needs_domain(self):
        if self.water and self.domain is None:
            raise ValueError("domain: required when the case has water")
        names = [s.name for s in self.structures]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise ValueError(f"structures: duplicate names {sorted(dup)}")
        return self
