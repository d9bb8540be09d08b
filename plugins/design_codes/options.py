"""The design-code plugin's request, ``requests.design_codes``: which formulas, at which face, from
which gauge and velocity probe. The formula names come from the formulas table (``formulas.CODES``)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import AfterValidator, Field, PositiveFloat

from tsunamicase.plugin_api import Strict

from .formulas import CODES

CodeName = Literal[tuple(CODES)]


class DesignCodesRequest(Strict):
    codes: list[CodeName] = Field(..., min_length=1, description="formulas to evaluate")
    structure: str | None = Field(None, description="structure whose face force is compared (default: first)")
    face: str = Field("front", description="face compared")
    gauge: str | None = Field(None, description="elevation gauge giving the bore height (default: nearest upstream)")
    velocity_probe: str | None = Field(None, description="velocity probe giving the bore velocity (default: nearest)")
    width: PositiveFloat | None = Field(None, description="loaded width b [m] (default: the face width; 1 in 2-D)")

    def target(self, spec) -> str | None:
        """The structure compared: the one named, else the first in the flow."""
        return self.structure or next((st.name for st in spec.structures if st.kind is not None), None)

    def panels(self, spec) -> list[tuple[str, str, str]]:
        """The face whose simulated force the codes are set beside (the scene samples it)."""
        target = self.target(spec)
        return [] if target is None else [(target, self.face, "requests.design_codes")]

    def problems(self, spec) -> list[tuple[str, str]]:
        key = "requests.design_codes"
        out = []
        if self.target(spec) is None:
            out.append((key, "design codes need a structure in the flow to compare with"))
        if not spec.requests.elevation:
            out.append((key, "design codes need an elevation gauge upstream of the face (requests.elevation)"))
        if not spec.requests.velocity:
            out.append((key, "design codes need a velocity probe upstream of the face (requests.velocity)"))
        if self.gauge is not None and self.gauge not in [g.name for g in spec.requests.elevation]:
            out.append((key + ".gauge", f"no elevation gauge named '{self.gauge}'"))
        if self.velocity_probe is not None and self.velocity_probe not in [v.name for v in spec.requests.velocity]:
            out.append((key + ".velocity_probe", f"no velocity probe named '{self.velocity_probe}'"))
        return out


def _shorthand(v):
    """``design_codes: [osu, cch]`` is ``{codes: [osu, cch]}``; an empty list asks for nothing."""
    if isinstance(v, list):
        return DesignCodesRequest(codes=v) if v else None
    return v


#: the type of ``requests.design_codes`` (the manifest's ``[requests.design_codes] type``): the list of
#: names or the request; errors in the list are reported at requests.design_codes.<i>
DesignCodes = Annotated[list[CodeName] | DesignCodesRequest | None, AfterValidator(_shorthand)]
