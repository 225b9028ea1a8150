"""Pydantic v2 models of the public contract: requests, results, problems."""

from .presets import Preset, PresetBodies
from .problems import ErrorItem, Problem
from .requests import (
    Axle,
    BatchRequest,
    InstantCentre,
    Longitudinal,
    ModesRequest,
    SteadyStateRequest,
    Suspension,
    Vehicle,
)
from .results import (
    AttitudePair,
    AxleResult,
    BatchResponse,
    Effectiveness,
    ModeResult,
    ModeShape,
    ModesResponse,
    OptionalAttitudePair,
    PitchComponents,
    Ride,
    SteadyStateResponse,
    Study,
    StudyCase,
    TimeResponse,
)
from .simulation import ForceProfile, Simulation, TimeResponseRequest

__all__ = [
    "Axle", "AxleResult", "BatchRequest", "BatchResponse", "Effectiveness", "ErrorItem",
    "InstantCentre", "Longitudinal", "PitchComponents",
    "Preset", "PresetBodies", "Problem", "SteadyStateRequest", "SteadyStateResponse",
    "Suspension", "Vehicle",
    "ModesRequest", "TimeResponseRequest", "Simulation", "AttitudePair", "ModeResult",
    "ModesResponse", "ModeShape", "OptionalAttitudePair", "Ride", "TimeResponse", "Study",
    "StudyCase", "ForceProfile",
]
