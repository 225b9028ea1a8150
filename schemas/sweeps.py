"""Sweeps: a base request and axes over its numeric fields."""

from __future__ import annotations

from typing import Self

from pydantic import Field, model_validator

from .points import AnyOutput, DesignPoint
from .requests import StrictModel

#: An output column, by its dotted response path (the quantity registry's), of any
#: analysis of the design point.
Output = AnyOutput

__all__ = ["Axis", "SweepRequest", "SweepPlotRequest"]


class Axis(StrictModel):
    """One swept parameter: explicit `values`, or `start`/`stop`/`num`."""

    parameter: str = Field(
        description="Dotted path of a numeric field of the base request, e.g. "
                    "'longitudinal.force_ratio' or 'suspension.front.instant_centre.height'; "
                    "'vehicle.wheelbase' moves a and b with it (a/L held), as in every study")
    values: list[float] | None = Field(
        None, min_length=1, description="The values, in the field's unit; or give start, "
                                        "stop and num instead [as the field]")
    start: float | None = Field(
        None, description="First value, inclusive; with stop and num, instead of values "
                          "[as the field]")
    stop: float | None = Field(None, description="Last value, inclusive [as the field]")
    num: int | None = Field(None, ge=1, description="Number of evenly spaced values [-]")

    @model_validator(mode="after")
    def _one_form(self) -> Self:
        linspace = [self.start, self.stop, self.num]
        if self.values is not None:
            if any(v is not None for v in linspace):
                raise ValueError("give values, or start, stop and num, not both")
        elif any(v is None for v in linspace):
            raise ValueError("give values, or all of start, stop and num")
        return self


class SweepRequest(StrictModel):
    """A Cartesian grid of steady states around a base request."""

    base: DesignPoint = Field(description="The request every grid point starts from: a "
                                          "steady-state request, with the other analyses' "
                                          "inputs where their outputs are asked")
    axes: list[Axis] = Field(
        min_length=1, max_length=8, description="Swept parameters; the first varies slowest")
    outputs: list[Output] | None = Field(
        None, min_length=1,
        description="Output columns to return, by dotted response path; default all")

    @model_validator(mode="after")
    def _distinct(self) -> Self:
        names = [axis.parameter for axis in self.axes]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise ValueError(f"each parameter may be swept once; repeated: {', '.join(repeated)}")
        return self


class SweepPlotRequest(SweepRequest):
    """A sweep drawn as curves of `y` against `x`, one per value of `series`."""

    x: str = Field(description="The axis parameter on the horizontal axis")
    y: Output = Field(description="The output column on the vertical axis")
    series: str | None = Field(None, description="Another axis parameter: one curve per value")
