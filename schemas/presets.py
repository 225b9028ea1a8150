"""A preset: a published vehicle as a ready body for every analysis."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from .braking import BrakingRequest
from .design import DesignRequest
from .requests import ModesRequest, SteadyStateRequest
from .ride import RideRequest
from .simulation import TimeResponseRequest
from .studies import SamplesRequest, SensitivityRequest
from .sweeps import SweepRequest

__all__ = ["PresetBodies", "Preset"]

_READY = "ready to POST to {}, answered 200 as it is"


class PresetBodies(BaseModel):
    """The preset's vehicle as one ready body per endpoint."""

    model_config = ConfigDict(defer_build=True, populate_by_name=True)

    steady_state: SteadyStateRequest = Field(
        alias="steady-state", description=_READY.format("/v1/steady-state"))
    modes: ModesRequest = Field(description=_READY.format("/v1/modes"))
    ride: RideRequest = Field(description=_READY.format("/v1/ride"))
    response: TimeResponseRequest = Field(description=_READY.format("/v1/response"))
    braking: BrakingRequest = Field(description=_READY.format("/v1/braking"))
    design: DesignRequest = Field(description=_READY.format("/v1/design"))
    sweeps: SweepRequest = Field(description=_READY.format("/v1/sweeps"))
    samples: SamplesRequest = Field(description=_READY.format("/v1/samples"))
    sensitivity: SensitivityRequest = Field(description=_READY.format("/v1/sensitivity"))


class Preset(BaseModel):
    """A published vehicle as a ready-to-post steady-state request, and as a body for
    every analysis."""

    model_config = ConfigDict(defer_build=True)

    id: str = Field(description="Preset id")
    title: str = Field(description="Short title")
    description: str = Field(description="What the preset is and where it comes from")
    request: SteadyStateRequest = Field(description="Steady-state request body, ready to POST")
    bodies: PresetBodies = Field(
        description="The same vehicle as a body for each endpoint, by the endpoint's path "
                    "after /v1/")
