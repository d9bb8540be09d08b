"""The FE plugin's part of the case file: ``structures[i].response`` (:class:`Response`, the
structural model) and ``solver.fem`` (:class:`FemOptions`).

The core reads a response only through four methods (``needs_fluid``, ``wants_response``,
``wants_modes``, ``loaded_faces``); the manifest names both models (``response``, ``options``).

The FE model has its own coordinates: a plate or stud wall stands in the y-z plane at
x = 0 with its loaded face ('front') towards -x, width along +y from 0, height along +z
from 0; a house spans x in [0, length], y in [0, width], z in [0, height] with faces
front (-x), back (+x), right (-y), left (+y) and top (the roof), like a scene box.
Fluid pressures are placed on the FE faces by matching face frames (bottom-centre
anchors, see docs/fem.md), scaled by Froude similarity when ``load.scale`` != 1.
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import Field, PositiveFloat, model_validator

from tsunamicase.plugin_api import Strict as _Strict


class MaterialSpec(_Strict):
    E: PositiveFloat | None = Field(None, description="Young's modulus (isotropic) [Pa]")
    nu: float | None = Field(None, ge=-0.99, lt=0.5, description="Poisson's ratio (isotropic) [1]")
    E1: PositiveFloat | None = Field(None, description="orthotropic modulus along 'direction' [Pa]")
    E2: PositiveFloat | None = Field(None, description="orthotropic in-plane modulus across 'direction' [Pa]")
    nu12: float | None = Field(None, ge=-0.99, lt=0.99, description="orthotropic in-plane Poisson's ratio [1]")
    G12: PositiveFloat | None = Field(None, description="in-plane shear modulus [Pa]")
    G13: PositiveFloat | None = Field(None, description="transverse shear modulus along 'direction' [Pa] "
                                      "(default G12)")
    G23: PositiveFloat | None = Field(None, description="transverse shear modulus across 'direction' [Pa] "
                                      "(default G12)")
    rho: PositiveFloat = Field(..., description="density [kg m-3]")
    direction: Annotated[list[float], Field(min_length=3, max_length=3)] = Field(
        default_factory=lambda: [0.0, 0.0, 1.0], description="material axis 1 (global vector, projected on each "
        "shell; grain direction) [1]")

    @model_validator(mode="after")
    def _kind(self):
        iso = self.E is not None or self.nu is not None
        ortho = any(v is not None for v in (self.E1, self.E2, self.nu12, self.G12))
        if iso == ortho:
            raise ValueError("give E and nu (isotropic) or E1, E2, nu12, G12 (orthotropic)")
        if iso and (self.E is None or self.nu is None):
            raise ValueError("an isotropic material needs both E and nu")
        if ortho and None in (self.E1, self.E2, self.nu12, self.G12):
            raise ValueError("an orthotropic material needs E1, E2, nu12 and G12")
        return self


class PlateGeom(_Strict):
    width: PositiveFloat = Field(..., description="plate width along y [m]")
    height: PositiveFloat = Field(..., description="plate height along z [m]")
    thickness: PositiveFloat = Field(..., description="plate thickness [m]")
    material: str = Field(..., description="name of a material in 'materials'")


class Studs(_Strict):
    width: PositiveFloat = Field(0.038, description="stud width along the wall [m]")
    depth: PositiveFloat = Field(0.140, description="stud depth through the wall [m]")
    spacing: PositiveFloat = Field(0.42, description="stud centre spacing, from one end [m]")
    material: str = Field(..., description="name of a material in 'materials'")


class Sheathing(_Strict):
    thickness: PositiveFloat = Field(0.013, description="sheathing thickness [m]")
    material: str = Field(..., description="name of a material in 'materials'")
    sides: Literal[1, 2] = Field(1, description="1: on the loaded face only; 2: both faces (sheath-stud-sheath)")


class StudWallGeom(_Strict):
    width: PositiveFloat = Field(..., description="wall width along y [m]")
    height: PositiveFloat = Field(..., description="wall height along z [m]")
    studs: Studs
    sheathing: Sheathing
    rails: list[float] | None = Field(None, description="heights of the horizontal members (same section as the "
                                      "studs) [m] (default: bottom plate, mid-height blocking, top plate)")
    double_ends: bool = Field(True, description="double studs at both side ends")
    double_top: bool = Field(True, description="double top plate")


class HouseGeom(_Strict):
    length: PositiveFloat = Field(..., description="plan size along x, the flow direction [m]")
    width: PositiveFloat = Field(..., description="plan size along y [m]")
    height: PositiveFloat = Field(..., description="wall height [m]")
    roof: bool = Field(True, description="a flat roof panel")
    studs: Studs
    sheathing: Sheathing


class GmshGeom(_Strict):
    path: str = Field(..., description="gmsh .msh file of 4-node quads, metres, relative to the case file")
    thickness: PositiveFloat = Field(..., description="shell thickness [m]")
    material: str = Field(..., description="name of a material in 'materials'")
    face: str = Field("front", description="face name given to all its elements")


class MeshSpec(_Strict):
    size: PositiveFloat = Field(..., description="element size [m]")
    loaded_size: PositiveFloat | None = Field(None, description="finer element size on the loaded zone [m] "
                                              "(house: the front wall's two directions, carried through the "
                                              "panels that share them; stud wall: the element height below "
                                              "'loaded_below')")
    loaded_below: PositiveFloat | None = Field(None, description="stud wall: height of the refined zone [m]")


class BoxSelect(_Strict):
    x: list[float] | float | None = Field(None, description="x range [lo, hi] or value [m]")
    y: list[float] | float | None = Field(None, description="y range [lo, hi] or value [m]")
    z: list[float] | float | None = Field(None, description="z range [lo, hi] or value [m]")


DofName = Literal["ux", "uy", "uz", "rx", "ry", "rz"]


class Support(_Strict):
    where: Union[str, list[str], BoxSelect] = Field(
        ..., description="node set: bottom, top, ymin, ymax, sides, edges (plate/wall); base (house); xmin..zmax "
        "(bounding box); a list of them; or a box {x, y, z} of coordinates [m]")
    kind: Union[Literal["fixed", "clamped", "pinned", "simply_supported", "free"], list[DofName]] = Field(
        "fixed", description="fixed/clamped (all DOFs), pinned/simply_supported (translations), free, or a list "
        "of DOFs")


class Damping(_Strict):
    ratio: float = Field(0.0, ge=0, lt=1, description="fraction of critical damping [1]")
    frequencies: list[PositiveFloat] = Field(default_factory=list, max_length=2, description="frequencies where "
                                             "the ratio holds [Hz] (empty: the first natural frequency)")
    kind: Literal["mass", "rayleigh"] = Field("mass", description="mass-proportional (one frequency; keeps the "
                                              "explicit step) or Rayleigh alpha M + beta K (one or two frequencies)")


class Pulse(_Strict):
    peak: float = Field(..., description="peak pressure [Pa]")
    duration: PositiveFloat = Field(..., description="time from start to the end of the pulse [s]")
    rise: float = Field(0.0, ge=0, description="rise time to the peak [s] (0: sudden)")


class DesignLoad(_Strict):
    code: Literal["cch"] = Field("cch", description="formula: CCH (2000) F = 4.5 rho g h^2 b as the pressure "
                                 "rho g (3h - z) on the loaded faces")
    bore_heights: list[PositiveFloat] = Field(..., min_length=1, description="bore heights h, one static load "
                                              "case each [m] (prototype scale)")
    density: PositiveFloat = Field(1000.0, description="water density [kg m-3]")
    gravity: PositiveFloat = Field(9.81, description="gravity [m s-2]")


class ResponseLoad(_Strict):
    source: Literal["fluid", "file", "pulse", "step", "design_code", "none"] = Field(
        "fluid", description="where the pressure load comes from: the fluid plugin's panels on the loaded faces "
        "('fluid'), a results or CSV file ('file'), a synthetic pulse, a suddenly applied pressure ('step'), a "
        "design-code formula (static), or none")
    scale: PositiveFloat = Field(1.0, description="Froude length ratio prototype/model: lengths x s, pressures x "
                                 "s, times x sqrt(s) [1]")
    face_map: dict[str, str] = Field(default_factory=dict, description="scene face -> FE face (default: same "
                                     "name)")
    layers: int | None = Field(None, ge=1, description="average the pressures over this many horizontal bands "
                               "of each wall face, each applied uniformly across the face (roofs keep their "
                               "probes) [1]")
    anchor: list[float] | None = Field(None, min_length=2, max_length=3, description="bottom-centre point of "
                                       "the loaded fluid face, fluid coordinates [m] (default: from the scene "
                                       "face or the probes)")
    path: str | None = Field(None, description="file: a results netCDF (pressure, probe_position, ...) or a CSV "
                             "(time, then one pressure column per height), relative to the case file")
    surface: str | list[str] | None = Field(None, description="file: probe surfaces to use ('structure.face', or "
                                            "a structure name for all its faces; default all)")
    heights: list[float] | None = Field(None, description="CSV: height of each pressure column above the base "
                                        "of the loaded face [m]")
    two_d: bool = Field(False, description="file: the pressures are 2-D (per metre of width), applied uniformly "
                        "across the FE face")
    time_shift: float = Field(0.0, description="subtract this from the fluid time before scaling [s]")
    auto_start: float | None = Field(None, ge=0, description="start the analysis this long before the applied "
                                     "force first exceeds 2 % of its peak, skipping the bore's approach [s, FE "
                                     "time]")
    pulse: Pulse | None = Field(None, description="source 'pulse': the pressure pulse on fe_faces")
    pressure: float | None = Field(None, description="source 'step': pressure applied at t = 0 and held [Pa]")
    design_code: DesignLoad | None = Field(None, description="source 'design_code': the static load")
    fe_faces: list[str] = Field(default_factory=lambda: ["front"], description="FE faces loaded by pulse, step "
                                "and design-code loads")

    @model_validator(mode="after")
    def _complete(self):
        need = {"pulse": "pulse", "step": "pressure", "design_code": "design_code", "file": "path"}
        k = need.get(self.source)
        if k and getattr(self, k) is None:
            raise ValueError(f"source '{self.source}' needs '{k}'")
        return self


class Response(_Strict):
    model: Literal["plate", "stud_wall", "house", "gmsh"] = Field(..., description="structural model")
    plate: PlateGeom | None = Field(None, description="model 'plate': a flat rectangular plate")
    stud_wall: StudWallGeom | None = Field(None, description="model 'stud_wall': sheathing on a stud frame")
    house: HouseGeom | None = Field(None, description="model 'house': four stud walls and a flat roof")
    gmsh: GmshGeom | None = Field(None, description="model 'gmsh': shells from a mesh file")
    materials: dict[str, MaterialSpec] = Field(..., min_length=1, description="materials by name")
    mesh: MeshSpec = Field(..., description="element sizes")
    supports: list[Support] = Field(default_factory=list, description="supports (default: plate none, stud wall "
                                    "pinned sides, house pinned base)")
    damping: Damping = Field(default_factory=Damping, description="Rayleigh damping")
    modes: int = Field(0, ge=0, description="number of natural modes to compute (structure.modes) [1]")
    faces: list[str] = Field(default_factory=list, description="faces of the scene structure whose pressures "
                             "load the model (source 'fluid')")
    load: ResponseLoad = Field(default_factory=ResponseLoad, description="load source")
    quasi_static: DesignLoad | None = Field(None, description="also solve these design-code loads statically on "
                                            "load.fe_faces (dynamic vs quasi-static comparison)")
    duration: PositiveFloat | None = Field(None, description="analysis duration [s] (default: time.end, or the "
                                           "load history's length)")
    output_interval: PositiveFloat | None = Field(None, description="FE output interval [s] (default "
                                                  "time.output_interval)")

    @model_validator(mode="after")
    def _geometry(self):
        if getattr(self, self.model) is None:
            raise ValueError(f"model '{self.model}' needs the '{self.model}' block")
        extra = [k for k in ("plate", "stud_wall", "house", "gmsh") if k != self.model and getattr(self, k)]
        if extra:
            raise ValueError(f"blocks {extra} do not belong to model '{self.model}'")
        if self.load.source == "fluid" and not self.faces:
            raise ValueError("load source 'fluid' needs 'faces' (the scene faces that load the model)")
        return self

    def needs_fluid(self) -> bool:
        return self.load.source == "fluid"

    def wants_response(self) -> bool:
        """A transient or static response is asked for (any load but 'none')."""
        return self.load.source != "none"

    def wants_modes(self) -> bool:
        return self.modes > 0

    def loaded_faces(self) -> list[str]:
        return list(self.faces)


class FemOptions(_Strict):
    dt: PositiveFloat | None = Field(None, description="requested time step [s]; reduced to the stable step if "
                                     "above it")
    safety: float = Field(0.9, gt=0, le=1, description="stable step = safety x critical step [1]")
    dt_bound: Literal["element", "power"] = Field("element", description="critical step from the element "
                                                  "eigenvalue bound (guaranteed) or from power iteration (the "
                                                  "assembled operator's estimate, often larger)")
    power_iterations: int = Field(300, ge=0, description="power iterations checking the critical step (0: off) "
                                  "[1]")
    drilling_stiffness: PositiveFloat = Field(1e-3, description="drilling penalty relative to the membrane shear "
                                              "stiffness [1]")
    rotary_inertia_scale: float = Field(1.0, ge=0, description="explicit runs: nodal rotary inertia raised by "
                                        "this x m A/12 so rotations do not limit the step (0: physical) [1]")
    modal_rotary_inertia: Literal["physical", "scaled"] = Field("physical", description="rotary inertia used "
                                                               "by the modal analysis")
    stresses: bool = Field(True, description="record element stresses at every output")
    output_nodes: Literal["all", "loaded"] = Field("all", description="nodes whose displacements are written")
    max_output_mb: PositiveFloat = Field(1024.0, description="coarsen the output interval when the outputs "
                                         "would exceed this [MB]")
