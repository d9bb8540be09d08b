"""Case-file models of a structure's response (the FE plugin's inputs).

Owned by the FE plugin work; the core only relies on the three methods of
:class:`Response` (``needs_fluid``, ``wants_modes``, ``loaded_faces``) and on
:class:`FemOptions` being a pydantic model with ``extra="forbid"``.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class ResponseLoad(_Strict):
    source: Literal["fluid", "file", "pulse", "design_code", "none"] = Field(
        "fluid", description="where the pressure load comes from: the fluid plugin's panels on the "
        "loaded faces ('fluid'), a pressure history file, a synthetic pulse, a design-code formula, or none")


class Response(_Strict):
    model: str = Field(..., description="structural model (plate, timber_panel, timber_house)")
    modes: int = Field(0, ge=0, description="number of natural modes to compute (structure.modes) [1]")
    faces: list[str] = Field(default_factory=list, description="faces of the structure whose pressures load the model")
    load: ResponseLoad = Field(default_factory=ResponseLoad, description="load source")

    def needs_fluid(self) -> bool:
        return self.load.source == "fluid"

    def wants_modes(self) -> bool:
        return self.modes > 0

    def loaded_faces(self) -> list[str]:
        return list(self.faces)


class FemOptions(_Strict):
    dt: float | None = Field(None, gt=0, description="requested time step [s]; reduced to the critical step if above it")
