"""Sweeps: a base request and axes over its numeric fields."""

from __future__ import annotations

from typing import Literal

from pydantic import Field, model_validator

from service.model.quantities import OUTPUTS, TRACTION_OUTPUTS

from .requests import SteadyStateRequest, StrictModel

#: An output column, by its dotted response path (the quantity registry's).
_NAMES = OUTPUTS + TRACTION_OUTPUTS
Output = Literal[_NAMES]  # type: ignore[valid-type]  # built from the registry

__all__ = ["Axis", "SweepRequest", "SweepPlotRequest", "check_traction_outputs"]


def check_traction_outputs(base: SteadyStateRequest, names) -> None:
    """Raise ValueError where a traction output is asked of a base without traction."""
    asked = [name for name in names if name in TRACTION_OUTPUTS]
    if asked and base.traction is None:
        raise ValueError(f"{', '.join(asked)} need base.traction (drive and adhesion)")


class Axis(StrictModel):
    """One swept parameter: explicit ``values``, or ``start``/``stop``/``num``."""

    parameter: str = Field(
        description="Dotted path of a numeric field of the base request, e.g. "
                    "'longitudinal.force_ratio' or 'suspension.front.instant_centre.height'")
    values: list[float] | None = Field(
        None, min_length=1, description="The values, in the field's unit; or give start, "
                                        "stop and num instead [as the field]")
    start: float | None = Field(
        None, description="First value, inclusive; with stop and num, instead of values "
                          "[as the field]")
    stop: float | None = Field(None, description="Last value, inclusive [as the field]")
    num: int | None = Field(None, ge=1, description="Number of evenly spaced values [-]")

    @model_validator(mode="after")
    def _one_form(self):
        linspace = [self.start, self.stop, self.num]
        if self.values is not None:
            if any(v is not None for v in linspace):
                raise ValueError("give values, or start, stop and num, not both")
        elif any(v is None for v in linspace):
            raise ValueError("give values, or all of start, stop and num")
        return self


class SweepRequest(StrictModel):
    """A Cartesian grid of steady states around a base request."""

    base: SteadyStateRequest = Field(description="The request every grid point starts from")
    axes: list[Axis] = Field(
        min_length=1, max_length=8, description="Swept parameters; the first varies slowest")
    outputs: list[Output] | None = Field(
        None, min_length=1,
        description="Output columns to return, by dotted response path; default all")

    @model_validator(mode="after")
    def _distinct(self):
        names = [axis.parameter for axis in self.axes]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise ValueError(f"each parameter may be swept once; repeated: {', '.join(repeated)}")
        check_traction_outputs(self.base, [*(self.outputs or ()), getattr(self, "y", None)])
        return self


class SweepPlotRequest(SweepRequest):
    """A sweep drawn as curves of ``y`` against ``x``, one per value of ``series``."""

    x: str = Field(description="The axis parameter on the horizontal axis")
    y: Output = Field(description="The output column on the vertical axis")
    series: str | None = Field(None, description="Another axis parameter: one curve per value")
