"""The OpenFOAM plugin's options (the case's ``solver.openfoam`` section) and the mesh's cell size.

Importable without OpenFOAM or numba: validating a case imports this module only.
"""
from __future__ import annotations

from typing import Literal

from pydantic import Field, PositiveFloat

from tsunamicase.plugin_api import Strict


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


def cells_per_dp(options: dict | None) -> float:
    """``solver.openfoam.cells_per_dp`` of an options dict (the model's default when absent)."""
    options = options or {}
    v = options.get("cells_per_dp")
    return float(OpenFOAMOptions.model_fields["cells_per_dp"].default if v is None else v)


def cell_size(dp: float, per_dp: float) -> float:
    """The mesh's cell size [m]: the particle spacing over ``cells_per_dp``; every part of the plugin
    (mesh, time step, checks) takes it from here."""
    return dp / per_dp
