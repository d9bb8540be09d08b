"""The SPH plugin's options (the case's ``solver.sph`` section) and the effects they ask for.

Importable without numba: validating or planning a case imports this module, never the solver.
"""
from __future__ import annotations

from typing import Literal

from pydantic import Field, PositiveFloat, field_validator, model_validator

from tsunamicase.plugin_api import Strict, Vec

from .boundaries import BOUNDARIES, boundary_names


class Viscosity(Strict):
    artificial: float | None = Field(0.01, ge=0, description="Monaghan artificial viscosity alpha [1]; null: off")
    laminar_sps: bool = Field(False, description="laminar + SPS turbulence (uses fluid.kinematic_viscosity)")
    boundary_factor: float = Field(1.0, ge=0, description="factor on the viscous terms between fluid and boundary "
                                   "particles (DualSPHysics' ViscoBoundFactor); 0: the walls exert no shear [1]")


class DensityDiffusion(Strict):
    kind: Literal["fourtakas", "fourtakas_pair", "molteni", "none"] = Field(
        "fourtakas", description="delta-SPH variant (kernels/diffusion.py: fourtakas_pair keeps still water level)")
    delta: float = Field(0.1, ge=0, description="delta coefficient [1]")


class Riemann(Strict):
    limiter: PositiveFloat = Field(3.0, description="eta of the dissipation limiter beta = min(eta max(dU, 0), c0), "
                                   "dU the pair's closing speed (Zhang, Hu & Adams 2017: 3) [1]")
    hydrostatic: bool = Field(True, description="the continuity flux's pressure difference without its hydrostatic "
                              "part (as Fourtakas et al. 2019 for delta-SPH), so still water keeps its density")


class DampingZone(Strict):
    start: Vec = Field(description="where the damping begins, a point of the zone's line [m]")
    end: Vec = Field(description="where it reaches full strength; the strength ramps as s^2 along start -> end "
                     "and stays full beyond end (damping.py) [m]")
    strength: PositiveFloat = Field(10.0, description="beta of the velocity factor 1 - dt beta s^2 each step "
                                    "(Altomare et al. 2017; DualSPHysics' redumax) [s-1]")


class Shifting(Strict):
    coefficient: PositiveFloat = Field(2.0, description="A of the shift -A h |v| dt grad C (Skillen et al. 2013; "
                                       "DualSPHysics' ShiftCoef -2) [1]")
    free_surface: float | None = Field(None, ge=0, description="threshold of the divergence of position under which "
                                       "a particle is at the free surface and is not shifted, with a linear ramp "
                                       "above it (DualSPHysics' ShiftTFS); null: 1.5 in 2-D, 2.75 in 3-D [1]")
    max_shift: PositiveFloat = Field(0.1, description="the longest shift in one step [dp]")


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
    boundary: str = Field("dbc", description="boundary particles: 'dbc' (density by continuity, "
                          "DualSPHysics' classic DBC) or 'mdbc' (density from a ghost node "
                          "mirrored into the fluid, English et al. 2021); any registered boundary")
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
    density_guard: PositiveFloat = Field(0.3, description="stop as diverged when a fluid particle's |rho/rho0 - 1| "
                                         "exceeds this (DualSPHysics' RhopOut window 700-1300 kg m-3 drops such "
                                         "particles; the verification impacts peak at 10 %) [1]")
    wall_function: bool = Field(False, description="the walls' shear from the smooth-wall law of the wall (Spalding "
                                "1961) at mDBC's ghost nodes, in place of the viscous terms between fluid and "
                                "boundary particles (needs boundary: mdbc)")
    riemann: Riemann | None = Field(None, description="pressure and continuity fluxes from a low-dissipation "
                                    "Riemann solver (Zhang, Hu & Adams 2017; kernels/riemann.py) in place of the "
                                    "pressure gradient and the continuity equation: {} for its defaults; null: off")
    damping: list[DampingZone] = Field(default_factory=list, description="passive wave absorption: zones "
                                       "where the fluid's velocity is reduced each step (damping.py); [] none")
    shifting: Shifting | None = Field(None, description="particle shifting after each step: fluid particles move "
                                      "down the gradient of the particle concentration (Lind et al. 2012, "
                                      "kernels/shifting.py): {} for its defaults; null: off")
    tensile_correction: float | None = Field(None, ge=0, description="Monaghan's (2000) artificial pressure "
                                             "against the tensile instability: epsilon of R = eps |P|/rho^2 for "
                                             "negative pressures, 0.2 in his paper [1]; null: off")

    @field_validator("boundary")
    @classmethod
    def _registered(cls, v):
        if v not in BOUNDARIES:
            raise ValueError(f"unknown boundary {v!r}; registered: {boundary_names()}")
        return v

    @model_validator(mode="after")
    def _options_need_their_boundary(self):
        options = dict.fromkeys(o for b in BOUNDARIES.values() for o in b.honours)
        for option in options:
            owners = [b for b in BOUNDARIES.values() if option in b.honours]
            if getattr(self, option, None) and self.boundary not in [b.name for b in owners]:
                why = "; ".join(b.honours[option] for b in owners if b.honours[option])
                raise ValueError(f"{option}: needs boundary: {' or '.join(b.name for b in owners)}"
                                 f"{f' ({why})' if why else ''}, got boundary: {self.boundary}")
        return self

    def diffusion(self) -> DensityDiffusion | None:
        d = self.density_diffusion
        if d is None:
            return None
        if isinstance(d, (int, float)):
            return DensityDiffusion(kind="fourtakas", delta=float(d)) if d > 0 else None
        return None if d.kind == "none" or d.delta == 0 else d


def effects_from(o: SPHOptions, spec) -> list[tuple[str, str]]:
    """The physical terms the options switch on, each with the setting that did (only for a scene
    with water: a case without any has no flow to add terms to)."""
    if not (spec.water or spec.wave is not None):
        return []
    out = []
    if o.viscosity.artificial:
        out.append(("flow.viscosity.artificial", f"solver.sph.viscosity.artificial = {o.viscosity.artificial}"))
    if o.viscosity.laminar_sps:
        out.append(("flow.viscosity.laminar_sps", "solver.sph.viscosity.laminar_sps = true"))
    if o.wall_function:
        out.append(("flow.wall_function", "solver.sph.wall_function = true"))
    if o.tensile_correction:
        out.append(("flow.tensile_correction", f"solver.sph.tensile_correction = {o.tensile_correction}"))
    if o.shifting is not None:
        out.append(("flow.particle_shifting", f"solver.sph.shifting = {{coefficient: {o.shifting.coefficient:g}, "
                                              f"max_shift: {o.shifting.max_shift:g}}}"))
    if o.riemann is not None:
        out.append(("flow.riemann", f"solver.sph.riemann = {{limiter: {o.riemann.limiter:g}, hydrostatic: "
                                    f"{str(o.riemann.hydrostatic).lower()}}}"))
    if o.damping:
        out.append(("flow.damping_zone", "solver.sph.damping = " + "; ".join(
            f"{z.start} -> {z.end} m, {z.strength:g} s-1" for z in o.damping)))
    d = o.diffusion()
    if d is not None:
        out.append(("flow.density_diffusion", f"solver.sph.density_diffusion = {d.kind} (delta {d.delta})"))
    return out
