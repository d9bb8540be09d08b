"""Pydantic models of the case file: the scene and its measurements (the core's vocabulary).

Every field's description names its unit. Unknown keys are rejected everywhere
(``extra="forbid"``). Checks that need the whole case (water inside the tank, a
probe inside the domain, a panel naming an existing face) live in
:mod:`tsunamicase.scene`, which turns a :class:`CaseSpec` into a resolved scene.

What plugins own is validated by their own models through the registry
(:mod:`tsunamicase.sections`): ``solver.<plugin>``, plugin requests such as
``requests.design_codes``, and ``structures[i].response``. Where the line is drawn: the core keeps
what several plugins read the same way (geometry, water, wave makers, probes, gauges, forces);
a section whose content only one plugin interprets is that plugin's.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import AfterValidator, Discriminator, Field, PositiveFloat, Tag, field_validator, model_validator

from . import sections
from .plugin_api import Strict, Vec, Vec3
from .schema_waves import WaveSource

SCHEMA_VERSION = 1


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


class SolitaryInitial(Strict):
    height: PositiveFloat = Field(..., description="wave height H above the still water [m]")
    crest_x: float = Field(..., description="x of the crest at t = 0; the wave travels towards +x [m]")
    depth: PositiveFloat | None = Field(None, description="still-water depth h of the theory [m] (default: the "
                                        "level minus the bed under the crest)")


class StillWater(Strict):
    level: float = Field(..., description="absolute elevation z of the still-water surface [m]")
    x_min: float | None = Field(None, description="still water starts at this x [m] (default: tank start)")
    x_max: float | None = Field(None, description="still water ends at this x [m] (default: tank end)")
    solitary: SolitaryInitial | None = Field(None, description="a solitary wave on this water at t = 0 (surface "
                                             "and velocity from the paddle's theory, tsunamicase.waves), so "
                                             "that no flume need make it")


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
    center: Vec3 = Field(..., description="centre of the base (x, y, z) [m] (3-D only)")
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
    translate: Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0], description="translation applied to the STL [m]")


class Structure(Strict):
    name: str = Field(..., pattern=r"^[A-Za-z_][A-Za-z0-9_\-]*$", description="unique structure name")
    wall: WallGeom | None = Field(None, description="a vertical wall across the flume")
    box: BoxGeom | None = Field(None, description="a box (cube, house), yawed in 3-D")
    cylinder: CylinderGeom | None = Field(None, description="a vertical circular cylinder (3-D)")
    profile: ProfileGeom | None = Field(None, description="a section profile such as a recurve seawall")
    stl: StlGeom | None = Field(None, description="a closed surface from an STL file (3-D)")
    response: Any = Field(None, description="ask for the structure's response (structure.response): the "
                          "structural plugin's model (fem: docs/fem.md)")

    @field_validator("response", mode="before")
    @classmethod
    def _response(cls, v):
        return sections.validate_response(v)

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


class Sensor(Strict):
    """A pressure transducer: its face on the wall and its sampling rate (docs/sph.md, sensors)."""

    diameter: PositiveFloat = Field(..., description="diameter of the sensor's face [m]: a disc on the face in "
                                    "3-D, a segment across the wall in 2-D (Buchner's and Kleefsman's are ~0.009)")
    rate: PositiveFloat = Field(..., description="sampling rate [Hz]; each sample is the face-averaged pressure "
                                "averaged over the interval since the last (one rate for all the case's sensors)")


class PressurePoint(PointProbe):
    sensor: Sensor | None = Field(None, description="read as a sensor of this face and rate, besides the point "
                                  "(the variable sensor_pressure, on its own time axis sensor_time)")


class PanelSpec(Strict):
    structure: str = Field(..., description="structure name, or 'tank' for the tank walls")
    face: str = Field(..., description="face name (box: front/back/left/right/top; wall: front/back/top; "
                      "tank: xmin/xmax/ymin/ymax/zmin; profile: as named)")
    spacing: PositiveFloat | None = Field(None, description="probe spacing on the face [m] (default dp)")


class PanelProbe(Strict):
    panel: PanelSpec


def _probe_kind(v) -> str:
    """A pressure request is a face panel when it says 'panel', else a point (so that a bad key is
    reported against the one the user meant, not against both)."""
    return "<panel>" if isinstance(v, dict) and "panel" in v or isinstance(v, PanelProbe) else "<point>"


PressureRequest = Annotated[Union[Annotated[PressurePoint, Tag("<point>")], Annotated[PanelProbe, Tag("<panel>")]],
                            Discriminator(_probe_kind)]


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


def _reference_solver(name: str) -> str:
    known = sorted(n for n, p in sections.discover().items()
                   if f"reference.{n}" in p.provides and "flow.free_surface" in p.provides)
    if name not in known:
        raise ValueError(f"unknown cross-check {name!r}; the plugins found offer {known}")
    return name


class Requests(Strict):
    pressure: list[PressureRequest] = Field(default_factory=list, description="pressure probes [Pa]")
    elevation: list[Gauge] = Field(default_factory=list, description="free-surface gauges [m]")
    velocity: list[PointProbe] = Field(default_factory=list, description="velocity probes [m s-1]")
    force: list[ForceRequest] = Field(default_factory=list, description="forces on faces [N; N m-1 in 2-D]")
    front: FrontRequest | None = Field(None, description="surge front position [m]")
    snapshots: SnapshotRequest | None = Field(None, description="VTK snapshots for ParaView")
    crosscheck: list[Annotated[str, AfterValidator(_reference_solver)]] = Field(
        default_factory=list, description="reference solvers to run on the same scene (a fluid plugin N providing "
        "reference.N, e.g. openfoam)")

    def __getattr__(self, name: str):
        try:
            return super().__getattr__(name)
        except AttributeError:
            if not name.startswith("_") and name in sections.request_owners():
                return None  # a plugin's request the case does not give
            raise

    def __reduce__(self):
        # a case's Requests class is built at run time (create_model): pickle the data
        return sections.validate_requests, (Requests, self.model_dump(exclude_unset=True))



class ReferenceRecord(Strict):
    """A measured or published record that ``compare`` and ``report`` set beside the run."""

    file: str = Field(..., description="CSV: a time column, then one column per series (header names), relative "
                      "to the case file")
    kind: Literal["pressure", "sensor_pressure", "force", "elevation", "front_position"] = Field(
        "pressure", description="what the columns are: pressure at probes or sensors, face forces, gauge elevations "
        "or the surge-front position")
    series: str | None = Field(None, description="the probe, surface or gauge the file's single data column is "
                               "compared with (default: the column names; the front needs none)")
    time_scale: PositiveFloat = Field(1.0, description="seconds per unit of the file's time column (e.g. "
                                      "sqrt(a/2g) for Martin & Moyce's T) [s]")
    value_scale: float = Field(1.0, description="units of the series per unit of the file's values (e.g. the "
                               "column width a for Z = x/a) [SI unit of the kind]")
    time_offset: float = Field(0.0, description="added to the scaled time, to line the record up with the run's "
                               "t = 0 [s]")
    label: str | None = Field(None, description="name shown in tables and figures (default: the file name)")

    @field_validator("value_scale")
    @classmethod
    def _nonzero(cls, v):
        if v == 0:
            raise ValueError("must not be 0")
        return v


class SignalFilter(Strict):
    """The low-pass filter compare, bench and sweep apply for filtered peaks and arrivals: declared,
    never implied (a case without one is compared raw unless --cutoff says otherwise)."""

    lowpass_hz: PositiveFloat | None = Field(..., description="cutoff of a zero-phase Butterworth low-pass "
                                             "(filtfilt) [Hz]; null: none")
    order: int = Field(4, ge=1, le=8, description="the Butterworth filter's order (filtfilt doubles it)")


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
    requests: Requests = Field(default_factory=lambda: sections.validate_requests(Requests, {}), description="what to measure and compute (plugins may "
                               "own a request: requests.design_codes)")
    solver: sections.SolverOptions = Field(default_factory=lambda: sections.validate_solver({}),
                                           description="options per plugin (solver.<plugin>) and the fluid plugin")
    references: list[ReferenceRecord] = Field(default_factory=list, description="experiments or published "
                                              "records that compare and report set beside the run")
    filter: SignalFilter | None = Field(None, description="the low-pass filter of the filtered peaks and arrivals "
                                        "that compare, bench and sweep report beside the raw ones")

    @field_validator("requests", mode="before")
    @classmethod
    def _plugin_requests(cls, v):
        return sections.validate_requests(Requests, v)  # (None, an empty `requests:`, is refused)

    @field_validator("solver", mode="before")
    @classmethod
    def _plugin_options(cls, v):
        return sections.validate_solver(v)

    @model_validator(mode="after")
    def _needs_domain(self):
        if self.water and self.domain is None:
            raise ValueError("domain: required when the case has water")
        names = [s.name for s in self.structures]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise ValueError(f"structures: duplicate names {sorted(dup)}")
        return self
