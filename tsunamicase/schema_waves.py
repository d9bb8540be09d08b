"""Case-file models of the wave maker (a piston paddle of boundary particles)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, PositiveFloat, model_validator


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class Paddle(_Strict):
    x0: float = Field(0.0, description="rest position of the piston face [m]")
    stroke_limit: PositiveFloat | None = Field(None, description="largest allowed paddle excursion [m]")
    start: float = Field(0.0, ge=0, description="time the paddle starts moving [s]")


class SolitaryPiston(Paddle):
    height: PositiveFloat = Field(..., description="target wave height H above still water [m]")
    depth: PositiveFloat = Field(..., description="still-water depth at the paddle h0 [m]")


class RegularPiston(Paddle):
    height: PositiveFloat = Field(..., description="target wave height H [m]")
    period: PositiveFloat = Field(..., description="wave period T [s]")
    depth: PositiveFloat = Field(..., description="still-water depth at the paddle h [m]")
    ramp: float = Field(2.0, ge=0, description="ramp-up duration in periods [1]")


class IrregularPiston(Paddle):
    spectrum: Literal["jonswap"] = Field("jonswap", description="spectrum shape")
    hm0: PositiveFloat = Field(..., description="significant wave height Hm0 [m]")
    tp: PositiveFloat = Field(..., description="peak period Tp [s]")
    gamma: PositiveFloat = Field(3.3, description="JONSWAP peak enhancement [1]")
    depth: PositiveFloat = Field(..., description="still-water depth at the paddle h [m]")
    duration: PositiveFloat = Field(..., description="duration of the generated sea state [s]")
    seed: int = Field(0, description="random seed of the component phases")
    n_components: int = Field(256, ge=8, description="number of frequency components [1]")
    ramp: float = Field(5.0, ge=0, description="ramp-up time [s]")


class FilePiston(Paddle):
    path: str = Field(..., description="two-column text file: time [s], displacement [m], relative to the case")


class WaveSource(_Strict):
    solitary_piston: SolitaryPiston | None = Field(None, description="solitary wave by Goring's (1978) method")
    regular_piston: RegularPiston | None = Field(None, description="regular waves by the piston transfer function")
    irregular_piston: IrregularPiston | None = Field(None, description="irregular waves from a JONSWAP spectrum")
    file_piston: FilePiston | None = Field(None, description="paddle trajectory replayed from a file")

    @model_validator(mode="after")
    def _one(self):
        given = [k for k in KINDS if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one wave maker of {list(KINDS)}")
        return self

    @property
    def kind(self) -> str:
        return next(k for k in KINDS if getattr(self, k) is not None)

    @property
    def spec(self) -> Paddle:
        return getattr(self, self.kind)


KINDS = ("solitary_piston", "regular_piston", "irregular_piston", "file_piston")
